//! Hermite interpolation on one integrator step from exact end values and derivatives.
//!
//! On a step `[s0, s0 + h]` with `theta = (s - s0) / h`, the septic Hermite polynomial matches
//! a value and its first three derivatives at both ends (error `O(h^8)` in the value, `O(h^5)`
//! in the third derivative); the quintic one matches a value and two derivatives. The
//! coefficients of `theta^k` follow from the end conditions; the upper ones solve a constant
//! linear system whose inverse is written out below.

/// Coefficients of the septic Hermite polynomial in `theta` through `a = (y, y', y'', y''')` at
/// `theta = 0` and `b` at `theta = 1`, derivatives taken with respect to `s` (step length `h`).
pub fn septic(h: f64, a: [f64; 4], b: [f64; 4]) -> [f64; 8] {
    let (h2, h3) = (h * h, h * h * h);
    let c0 = a[0];
    let c1 = h * a[1];
    let c2 = h2 * a[2] / 2.0;
    let c3 = h3 * a[3] / 6.0;
    let r0 = b[0] - (c0 + c1 + c2 + c3);
    let r1 = h * b[1] - (c1 + 2.0 * c2 + 3.0 * c3);
    let r2 = h2 * b[2] - (2.0 * c2 + 6.0 * c3);
    let r3 = h3 * b[3] - 6.0 * c3;
    [
        c0,
        c1,
        c2,
        c3,
        35.0 * r0 - 15.0 * r1 + 2.5 * r2 - r3 / 6.0,
        -84.0 * r0 + 39.0 * r1 - 7.0 * r2 + r3 / 2.0,
        70.0 * r0 - 34.0 * r1 + 6.5 * r2 - r3 / 2.0,
        -20.0 * r0 + 10.0 * r1 - 2.0 * r2 + r3 / 6.0,
    ]
}

/// Coefficients of the quintic Hermite polynomial through `a = (y, y', y'')` at `theta = 0` and
/// `b` at `theta = 1` (derivatives with respect to `s`, step length `h`).
pub fn quintic(h: f64, a: [f64; 3], b: [f64; 3]) -> [f64; 6] {
    let h2 = h * h;
    let c0 = a[0];
    let c1 = h * a[1];
    let c2 = h2 * a[2] / 2.0;
    let r0 = b[0] - (c0 + c1 + c2);
    let r1 = h * b[1] - (c1 + 2.0 * c2);
    let r2 = h2 * b[2] - 2.0 * c2;
    [
        c0,
        c1,
        c2,
        10.0 * r0 - 4.0 * r1 + 0.5 * r2,
        -15.0 * r0 + 7.0 * r1 - r2,
        6.0 * r0 - 3.0 * r1 + 0.5 * r2,
    ]
}

/// The polynomial `sum c_k theta^k` and its first `D - 1` derivatives with respect to `s`
/// (`d/ds = (1/h) d/dtheta`), by Horner's scheme: the reference for [`evaluate_many`].
#[cfg(test)]
pub fn evaluate<const K: usize, const D: usize>(c: &[f64; K], theta: f64, h: f64) -> [f64; D] {
    let mut out = [0.0; D];
    // Derivative d of the polynomial: sum_k k (k-1) ... (k-d+1) c_k theta^(k-d).
    let mut scale = 1.0;
    for (d, slot) in out.iter_mut().enumerate() {
        let mut acc = 0.0;
        for k in (d..K).rev() {
            acc = acc * theta + falling(k, d) * c[k];
        }
        *slot = acc * scale;
        scale /= h;
    }
    out
}

/// `k (k-1) ... (k-d+1)`, the factor of `theta^(k-d)` in the `d`-th derivative of `theta^k`.
#[inline(always)]
const fn falling(k: usize, d: usize) -> f64 {
    let mut out = 1.0;
    let mut m = 0;
    while m < d {
        out *= (k - m) as f64;
        m += 1;
    }
    out
}

/// [`evaluate`] for `L` polynomials at once, coefficients stored by power (`c[k][i]` is the
/// coefficient of `theta^k` of polynomial `i`), the first `n` of them rounded up to a multiple
/// of four (the others are left zero): `out[d][i]` is the `d`-th derivative of polynomial `i`.
/// Each value is computed by the same operations in the same order as [`evaluate`] (so to the
/// same bits); the work goes in fixed chunks of four polynomials, which vectorize.
#[inline(always)]
pub fn evaluate_many<const K: usize, const D: usize, const L: usize>(
    c: &[[f64; L]; K],
    n: usize,
    theta: f64,
    h: f64,
) -> [[f64; L]; D] {
    const W: usize = 4;
    let chunks = n.div_ceil(W).min(L / W);
    let mut out = [[0.0; L]; D];
    let mut scale = 1.0;
    for (d, slot) in out.iter_mut().enumerate() {
        for chunk in 0..chunks {
            let lanes = chunk * W..chunk * W + W;
            let mut acc = [0.0; W];
            for k in (d..K).rev() {
                let f = falling(k, d);
                let ck: &[f64; W] = c[k][lanes.clone()].try_into().expect("four lanes");
                for i in 0..W {
                    acc[i] = acc[i] * theta + f * ck[i];
                }
            }
            let o: &mut [f64; W] = (&mut slot[lanes]).try_into().expect("four lanes");
            for i in 0..W {
                o[i] = acc[i] * scale;
            }
        }
        scale /= h;
    }
    out
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn septic_reproduces_a_degree_seven_polynomial_and_its_end_conditions() {
        // p(s) = sum a_k s^k on [0.3, 0.55].
        let a = [0.2, -1.0, 0.7, 0.3, -0.9, 0.4, 1.1, -0.6];
        let p = |s: f64, d: usize| -> f64 {
            (d..8)
                .map(|k| {
                    let falling: f64 = (0..d).map(|m| (k - m) as f64).product();
                    falling * a[k] * s.powi((k - d) as i32)
                })
                .sum()
        };
        let (s0, h) = (0.3, 0.25);
        let ends = |s: f64| [p(s, 0), p(s, 1), p(s, 2), p(s, 3)];
        let c = septic(h, ends(s0), ends(s0 + h));
        for theta in [0.0, 0.17, 0.5, 0.93, 1.0] {
            let v: [f64; 4] = evaluate(&c, theta, h);
            let s = s0 + theta * h;
            for d in 0..4 {
                assert!(
                    (v[d] - p(s, d)).abs() < 1e-12 * (1.0 + p(s, d).abs()),
                    "d = {d} at {theta}"
                );
            }
        }
    }

    #[test]
    fn many_at_once_gives_the_bits_of_one_at_a_time() {
        let polys: [[f64; 8]; 3] = [
            [0.2, -1.0, 0.7, 0.3, -0.9, 0.4, 1.1, -0.6],
            [1e-3, 2.5, -3.1, 0.0, 7.7, -0.01, 0.5, 9.0],
            [-4.0, 0.125, 1.0 / 3.0, -2.0, 0.0, 6.0, -1e5, 3.3],
        ];
        let mut by_power = [[0.0; 4]; 8];
        for (i, p) in polys.iter().enumerate() {
            for k in 0..8 {
                by_power[k][i] = p[k];
            }
        }
        for theta in [0.0, 0.37, 0.999, 1.0] {
            let many: [[f64; 4]; 4] = evaluate_many(&by_power, 3, theta, 0.013);
            for (i, p) in polys.iter().enumerate() {
                let one: [f64; 4] = evaluate(p, theta, 0.013);
                for d in 0..4 {
                    assert_eq!(many[d][i].to_bits(), one[d].to_bits(), "{i} {d} {theta}");
                }
            }
            assert_eq!(many[0][3], 0.0);
        }
    }

    #[test]
    fn quintic_reproduces_a_degree_five_polynomial() {
        let a = [1.0, 0.5, -2.0, 0.25, 3.0, -1.5];
        let p = |s: f64, d: usize| -> f64 {
            (d..6)
                .map(|k| {
                    let falling: f64 = (0..d).map(|m| (k - m) as f64).product();
                    falling * a[k] * s.powi((k - d) as i32)
                })
                .sum()
        };
        let (s0, h) = (-0.2, 0.4);
        let ends = |s: f64| [p(s, 0), p(s, 1), p(s, 2)];
        let c = quintic(h, ends(s0), ends(s0 + h));
        for theta in [0.0, 0.31, 0.77, 1.0] {
            let v: [f64; 3] = evaluate(&c, theta, h);
            for d in 0..3 {
                let e = p(s0 + theta * h, d);
                assert!((v[d] - e).abs() < 1e-12 * (1.0 + e.abs()), "d = {d}");
            }
        }
    }
}
