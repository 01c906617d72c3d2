//! `(sin x, cos x)` inlined, for the joint angles of forward kinematics: a call into libm
//! costs more than the polynomials themselves, and it makes the caller spill every live
//! floating-point register (all of them are caller-saved on x86-64).
//!
//! The method is fdlibm's (Sun Microsystems, 1993; as in musl's `__rem_pio2`, `__sin` and
//! `__cos`): Cody-Waite reduction `x = n pi/2 + r`, `|r| <= pi/4`, with `pi/2` split into three
//! 33-bit parts and their tails, then minimax polynomials for `sin` and `cos` on `[-pi/4, pi/4]`
//! with the reduction's tail folded in. fdlibm documents errors below 1 ulp; the tests compare
//! with the platform's libm. Beyond [`REDUCTION_BOUND`] and for non-finite input this defers to
//! [`f64::sin_cos`].
//!
//! The reduction constants and the kernel coefficients are fdlibm's, whose notice reads:
//! "Copyright (C) 1993 by Sun Microsystems, Inc. All rights reserved. Developed at SunSoft, a
//! Sun Microsystems, Inc. business. Permission to use, copy, modify, and distribute this
//! software is freely granted, provided that this notice is preserved."

use super::lanes::{F64x2, Lanes};

/// Largest `|x|` reduced here (larger values go to libm): small enough that `n pi/2`'s first
/// part is exact (`n < 2^20`), and far beyond any joint angle.
pub const REDUCTION_BOUND: f64 = 1e5;

/// First 33 bits of `pi/2`.
const PIO2_1: f64 = 1.570_796_326_734_125_6;
/// `pi/2 - PIO2_1`.
const PIO2_1T: f64 = 6.077_100_506_506_192e-11;
/// Second 33 bits of `pi/2`.
const PIO2_2: f64 = 6.077_100_506_303_966e-11;
/// `pi/2 - (PIO2_1 + PIO2_2)`.
const PIO2_2T: f64 = 2.022_266_248_795_950_6e-21;
/// Third 33 bits of `pi/2`.
const PIO2_3: f64 = 2.022_266_248_711_166_5e-21;
/// `pi/2 - (PIO2_1 + PIO2_2 + PIO2_3)`.
const PIO2_3T: f64 = 8.478_427_660_368_9e-32;
/// `1.5 / f64::EPSILON`: adding and subtracting it rounds to the nearest integer.
const TO_INT: f64 = 1.5 / f64::EPSILON;

/// fdlibm's `__kernel_sin` coefficients: `sin r ~ r + S1 r^3 + ... + S6 r^13` on `[-pi/4, pi/4]`.
const S1: f64 = -1.666_666_666_666_663_2e-1;
const S2: f64 = 8.333_333_333_322_49e-3;
const S3: f64 = -1.984_126_982_985_795e-4;
const S4: f64 = 2.755_731_370_707_006_8e-6;
const S5: f64 = -2.505_076_025_340_686_3e-8;
const S6: f64 = 1.589_690_995_211_55e-10;

/// fdlibm's `__kernel_cos` coefficients: `cos r ~ 1 - r^2/2 + C1 r^4 + ... + C6 r^14`.
const C1: f64 = 4.166_666_666_666_66e-2;
const C2: f64 = -1.388_888_888_887_411e-3;
const C3: f64 = 2.480_158_728_947_673e-5;
const C4: f64 = -2.755_731_435_139_066_3e-7;
const C5: f64 = 2.087_572_321_298_175e-9;
const C6: f64 = -1.135_964_755_778_819_5e-11;

/// `(sin x, cos x)`, within about 1 ulp of the exact values (fdlibm's bound) for
/// `|x| <= REDUCTION_BOUND`; libm's [`f64::sin_cos`] beyond it and for NaN and infinities.
#[inline(always)]
pub fn sin_cos(x: f64) -> (f64, f64) {
    let ax = x.abs();
    if ax <= std::f64::consts::FRAC_PI_4 {
        if ax < 7.450_580_596_923_828e-9 {
            // |x| < 2^-27: sin x = x and cos x = 1 to within half an ulp (keeps sin(-0) = -0).
            return (x, 1.0);
        }
        return (kernel_sin(x, 0.0), kernel_cos(x, 0.0));
    }
    if ax.is_nan() || ax > REDUCTION_BOUND {
        return libm_sin_cos(x);
    }
    let (n, r, tail) = reduce(x);
    let (s, c) = (kernel_sin(r, tail), kernel_cos(r, tail));
    match n & 3 {
        0 => (s, c),
        1 => (c, -s),
        2 => (-s, -c),
        _ => (-c, s),
    }
}

/// [`sin_cos`] of two angles at once, lane by lane (each operation on both, so the compiler
/// can pair them in one vector register): the medium-case reduction with `pi/2`'s first part
/// for both (for `|x| <= pi/4` it gives `n = 0`, `r = x` and no tail, the small case), then the
/// kernels and the quadrant's signs. An angle that needs more of the reduction (cancellation
/// near a multiple of `pi/2`), that is beyond [`REDUCTION_BOUND`] or not finite sends both to
/// [`sin_cos`]. Equal to [`sin_cos`] but for `|x| < 2^-27`, where it gives the kernels' value,
/// within half an ulp of `(x, 1)`.
#[inline(always)]
pub fn sin_cos_pair(x: [f64; 2]) -> ([f64; 2], [f64; 2]) {
    let exponent = |y: f64| ((y.to_bits() >> 52) & 0x7ff) as i32;
    let in_range = |x: f64| x.abs() <= REDUCTION_BOUND;
    if !(in_range(x[0]) && in_range(x[1])) {
        return single_sin_cos_pair(x);
    }
    let xl = F64x2(x);
    let f = (xl * std::f64::consts::FRAC_2_PI + F64x2::splat(TO_INT)) - F64x2::splat(TO_INT);
    let r = xl - f * PIO2_1;
    let w = f * PIO2_1T;
    let y = r - w;
    if exponent(x[0]) - exponent(y.0[0]) > 16 || exponent(x[1]) - exponent(y.0[1]) > 16 {
        return single_sin_cos_pair(x);
    }
    let tail = (r - y) - w;
    let (s, c) = (kernel_sin(y, tail), kernel_cos(y, tail));
    let mut out = ([0.0; 2], [0.0; 2]);
    for i in 0..2 {
        let n = f.0[i] as i32;
        // n odd swaps sin and cos; sin is negated for n = 2, 3 and cos for n = 1, 2 (mod 4).
        let (si, ci) = if n & 1 == 0 {
            (s.0[i], c.0[i])
        } else {
            (c.0[i], s.0[i])
        };
        out.0[i] = if n & 2 == 0 { si } else { -si };
        out.1[i] = if (n + 1) & 2 == 0 { ci } else { -ci };
    }
    out
}

/// [`sin_cos_pair`] by two calls of [`sin_cos`], kept out of line.
#[cold]
#[inline(never)]
fn single_sin_cos_pair(x: [f64; 2]) -> ([f64; 2], [f64; 2]) {
    let (a, b) = (sin_cos(x[0]), sin_cos(x[1]));
    ([a.0, b.0], [a.1, b.1])
}

/// [`f64::sin_cos`], kept out of line: large and non-finite angles are rare.
#[cold]
#[inline(never)]
fn libm_sin_cos(x: f64) -> (f64, f64) {
    x.sin_cos()
}

/// `x = n pi/2 + (r + tail)` with `|r| <= ~pi/4` and `tail` below half an ulp of `r`, for
/// `pi/4 < |x| <= REDUCTION_BOUND` (fdlibm's `__ieee754_rem_pio2`, medium case): `n` rounds
/// `x 2/pi` to the nearest integer, and `n pi/2` is subtracted in one, two or three 33-bit parts
/// depending on how much cancellation the previous part left (the exponent drop).
#[inline(always)]
fn reduce(x: f64) -> (i32, f64, f64) {
    let f = (x * std::f64::consts::FRAC_2_PI + TO_INT) - TO_INT;
    let exponent = |y: f64| ((y.to_bits() >> 52) & 0x7ff) as i32;
    let ex = exponent(x);
    let mut r = x - f * PIO2_1;
    let mut w = f * PIO2_1T;
    let mut y = r - w;
    if ex - exponent(y) > 16 {
        // Cancellation: a second part of pi/2, good to 118 bits.
        let t = r;
        w = f * PIO2_2;
        r = t - w;
        w = f * PIO2_2T - ((t - r) - w);
        y = r - w;
        if ex - exponent(y) > 49 {
            // Rare: a third part, good to 151 bits.
            let t = r;
            w = f * PIO2_3;
            r = t - w;
            w = f * PIO2_3T - ((t - r) - w);
            y = r - w;
        }
    }
    (f as i32, y, (r - y) - w)
}

/// `sin(x + y)` for `|x| <= ~pi/4` and a tail `|y|` below half an ulp of `x` (fdlibm's
/// `__kernel_sin`).
#[inline(always)]
fn kernel_sin<L: Lanes>(x: L, y: L) -> L {
    let z = x * x;
    let w = z * z;
    let r = L::splat(S2) + z * (L::splat(S3) + z * S4) + z * w * (L::splat(S5) + z * S6);
    let v = z * x;
    x - ((z * (y * 0.5 - v * r) - y) - v * S1)
}

/// `cos(x + y)` for `|x| <= ~pi/4` and a tail `|y|` below half an ulp of `x` (fdlibm's
/// `__kernel_cos`).
#[inline(always)]
fn kernel_cos<L: Lanes>(x: L, y: L) -> L {
    let z = x * x;
    let w = z * z;
    let r = z * (L::splat(C1) + z * (L::splat(C2) + z * C3))
        + w * w * (L::splat(C4) + z * (L::splat(C5) + z * C6));
    let hz = z * 0.5;
    let one = L::splat(1.0);
    let w = one - hz;
    w + (((one - w) - hz) + (z * r - x * y))
}

#[cfg(test)]
mod tests {
    use super::*;
    use rand::{RngExt, SeedableRng};
    use std::f64::consts::{FRAC_PI_2, FRAC_PI_4, PI};

    /// Distance in units in the last place of `expected`, or 0 when within `2e-16` absolute.
    fn ulps(got: f64, expected: f64) -> f64 {
        if got == expected || (got - expected).abs() <= 2e-16 {
            return 0.0;
        }
        let ulp = f64::from_bits(expected.abs().to_bits() + 1) - expected.abs();
        (got - expected).abs() / ulp
    }

    fn check(x: f64) {
        let (s, c) = sin_cos(x);
        let (es, ec) = x.sin_cos();
        assert!(ulps(s, es) <= 2.0, "sin({x:e}) = {s:e}, libm {es:e}");
        assert!(ulps(c, ec) <= 2.0, "cos({x:e}) = {c:e}, libm {ec:e}");
    }

    #[test]
    fn matches_libm_on_random_angles() {
        let mut rng = rand::rngs::StdRng::seed_from_u64(0x5eed);
        let mut worst: f64 = 0.0;
        for k in 0..400_000 {
            // Joint-angle range, a wider range, and log-uniform magnitudes up to the bound.
            let x = match k % 3 {
                0 => rng.random_range(-2.0 * PI..2.0 * PI),
                1 => rng.random_range(-1e3..1e3),
                _ => {
                    let sign = if rng.random::<bool>() { 1.0 } else { -1.0 };
                    sign * 10f64.powf(rng.random_range(-12.0..5.0))
                }
            };
            check(x);
            let (s, c) = sin_cos(x);
            let (es, ec) = x.sin_cos();
            worst = worst.max(ulps(s, es)).max(ulps(c, ec));
        }
        assert!(worst <= 1.0, "worst {worst} ulp");
    }

    #[test]
    fn pairs_equal_single_angles() {
        let mut rng = rand::rngs::StdRng::seed_from_u64(0x9a12);
        let mut angles: Vec<f64> = (0..200_000)
            .map(|k| match k % 3 {
                0 => rng.random_range(-2.0 * PI..2.0 * PI),
                1 => rng.random_range(-1e3..1e3),
                _ => rng.random_range(-1e-6..1e-6),
            })
            .collect();
        // Multiples of pi/2 and their neighbours (the fallback), the bound, beyond it and
        // non-finite values.
        for k in -8..=8 {
            let x = k as f64 * FRAC_PI_2;
            angles.extend([x, f64::from_bits(x.to_bits() + 1), FRAC_PI_4 * k as f64]);
        }
        angles.extend([
            REDUCTION_BOUND,
            -1e6,
            1e-300,
            0.0,
            -0.0,
            f64::NAN,
            f64::INFINITY,
        ]);
        for pair in angles.chunks_exact(2) {
            let (s, c) = sin_cos_pair([pair[0], pair[1]]);
            for i in 0..2 {
                let (es, ec) = sin_cos(pair[i]);
                if es.is_nan() {
                    assert!(s[i].is_nan() && c[i].is_nan());
                    continue;
                }
                if pair[i].abs() < 7.450_580_596_923_828e-9 {
                    assert!(
                        ulps(s[i], es) <= 0.5 && ulps(c[i], ec) <= 0.5,
                        "{:e}",
                        pair[i]
                    );
                } else {
                    assert_eq!((s[i], c[i]), (es, ec), "{:e}", pair[i]);
                }
            }
        }
    }

    #[test]
    fn edge_cases() {
        assert_eq!(sin_cos(0.0), (0.0, 1.0));
        let (s, c) = sin_cos(-0.0);
        assert!(s == 0.0 && s.is_sign_negative() && c == 1.0);
        for k in -64..=64 {
            let x = k as f64 * FRAC_PI_2;
            // At 0.0 the step below wraps to a NaN, which is skipped (debug builds check overflow).
            for y in [
                x,
                f64::from_bits(x.to_bits().wrapping_add(1)),
                f64::from_bits(x.to_bits().wrapping_sub(1)),
            ] {
                if y.is_finite() {
                    check(y);
                }
            }
        }
        for x in [
            FRAC_PI_4,
            -FRAC_PI_4,
            f64::from_bits(FRAC_PI_4.to_bits() + 1),
            1e-300,
            -1e-300,
            f64::MIN_POSITIVE,
            7.450_580_596_923_828e-9,
            7.5e-9,
            // Close to multiples of pi/2 (maximal cancellation in the reduction).
            6381956970095103.0 * 2f64.powi(-39),
            5.0 * FRAC_PI_2,
            REDUCTION_BOUND,
            -REDUCTION_BOUND,
            f64::from_bits(REDUCTION_BOUND.to_bits() + 1),
            1e6,
            1e22,
            -1e300,
            f64::MAX,
        ] {
            check(x);
        }
        for x in [f64::NAN, f64::INFINITY, f64::NEG_INFINITY] {
            let (s, c) = sin_cos(x);
            assert!(s.is_nan() && c.is_nan(), "{x}");
        }
    }

    #[test]
    fn is_exact_near_multiples_of_half_pi() {
        // The nearest doubles to k pi/2: sin (or cos) is the tiny reduction remainder, whose
        // relative accuracy needs the second and third parts of pi/2.
        let mut near = 0.0f64;
        for k in 1..60_000 {
            let x = k as f64 * FRAC_PI_2;
            if x > REDUCTION_BOUND {
                break;
            }
            let (s, c) = sin_cos(x);
            let (es, ec) = x.sin_cos();
            let small = if k % 2 == 0 { (s, es) } else { (c, ec) };
            let rel = ((small.0 - small.1) / small.1).abs();
            near = near.max(rel);
        }
        assert!(near <= 2.5e-16, "{near:e}");
    }
}
