//! The two-variable linear programs of one reachability stage, solved exactly.
//!
//! A stage is a set of half-planes `alpha u + beta x <= gamma` in `(u, x)`. Those with
//! `alpha != 0` bound `u` from above (`alpha > 0`) or below by a line in `x`,
//! `u <= (gamma - beta x) / alpha`; those without `u` bound `x`. Eliminating `u`
//! (Fourier-Motzkin): `x` is feasible when `L(x) <= U(x)`, with `U` the lowest upper line
//! (concave, piecewise linear) and `L` the highest lower line (convex), so the feasible `x` are
//! an interval where the concave `D = U - L` is non-negative, within the bounds on `x`. Its
//! ends are found by Newton's method on `D` with one-sided slopes: on a concave
//! piecewise-linear function each step from outside the interval lands on or before its end
//! and on a new linear piece, so the iteration is exact and ends after at most as many steps
//! as `D` has pieces (one to three in practice).

/// `u <= intercept + slope x` (an upper line) or `u >= intercept + slope x` (a lower line).
#[derive(Clone, Copy, Debug, PartialEq)]
pub(crate) struct Line {
    pub intercept: f64,
    pub slope: f64,
}

/// The constraints of one stage: upper and lower lines on `u` and bounds on `x`.
#[derive(Clone, Copy, Debug)]
pub(crate) struct Stage<'a> {
    pub upper: &'a [Line],
    pub lower: &'a [Line],
    pub x_lo: f64,
    pub x_hi: f64,
}

/// Sorts `alpha u + beta x <= gamma` into an upper line, a lower line, or a bound on `x`
/// (`x_range`); a constraint on neither variable that fails empties the range.
pub(crate) fn add_half_plane(
    alpha: f64,
    beta: f64,
    gamma: f64,
    upper: &mut Vec<Line>,
    lower: &mut Vec<Line>,
    x_range: &mut (f64, f64),
) {
    if alpha > 0.0 {
        upper.push(Line {
            intercept: gamma / alpha,
            slope: -beta / alpha,
        });
    } else if alpha < 0.0 {
        lower.push(Line {
            intercept: gamma / alpha,
            slope: -beta / alpha,
        });
    } else if beta > 0.0 {
        x_range.1 = x_range.1.min(gamma / beta);
    } else if beta < 0.0 {
        x_range.0 = x_range.0.max(gamma / beta);
    } else if gamma < 0.0 {
        x_range.1 = f64::NEG_INFINITY;
    }
}

/// The lowest of `lines` at `x` with its left and right slopes (the largest and smallest
/// slope of the lines that attain it).
#[inline]
fn lowest(lines: &[Line], extra: Line, x: f64) -> (f64, f64, f64) {
    let mut best = (extra.intercept + extra.slope * x, extra.slope, extra.slope);
    for l in lines {
        let v = l.intercept + l.slope * x;
        let tol = 1e-13 * (1.0 + v.abs());
        if v < best.0 - tol {
            best = (v, l.slope, l.slope);
        } else if v <= best.0 + tol {
            best = (best.0.min(v), best.1.max(l.slope), best.2.min(l.slope));
        }
    }
    best
}

/// The highest of `lines` at `x` with its left and right slopes (the smallest and largest
/// slope of the lines that attain it).
#[inline]
fn highest(lines: &[Line], extra: Line, x: f64) -> (f64, f64, f64) {
    let mut best = (extra.intercept + extra.slope * x, extra.slope, extra.slope);
    for l in lines {
        let v = l.intercept + l.slope * x;
        let tol = 1e-13 * (1.0 + v.abs());
        if v > best.0 + tol {
            best = (v, l.slope, l.slope);
        } else if v >= best.0 - tol {
            best = (best.0.max(v), best.1.min(l.slope), best.2.max(l.slope));
        }
    }
    best
}

/// `D = U - L` at `x` with its left and right slopes and the magnitude `|U| + |L|` it is the
/// difference of. `ctrl` are the controllability lines (one upper, one lower), which every
/// stage has, so both sides are bounded.
#[inline]
fn gap(stage: &Stage, ctrl: [Line; 2], x: f64) -> (f64, f64, f64, f64) {
    let u = lowest(stage.upper, ctrl[0], x);
    let l = highest(stage.lower, ctrl[1], x);
    (u.0 - l.0, u.1 - l.1, u.2 - l.2, u.0.abs() + l.0.abs())
}

/// Whether a gap `d` is feasible up to rounding of the values `scale` it is the difference of
/// (a relative `1e-12` in `u`, far below the margin the limits are tightened by).
fn nonnegative(d: f64, scale: f64) -> bool {
    d >= -1e-12 * (1.0 + scale)
}

/// `x_lo <= x + 2 h u <= x_hi`: the lines on `u` that end a segment of length `h` in the
/// next controllable set `[x_lo, x_hi]`.
pub(crate) fn controllability(h: f64, next: (f64, f64)) -> [Line; 2] {
    let k = 0.5 / h;
    [
        Line {
            intercept: next.1 * k,
            slope: -k,
        },
        Line {
            intercept: next.0 * k,
            slope: -k,
        },
    ]
}

/// The `x >= 0` range where some `u` satisfies the stage and ends in `next` (a segment of
/// length `h`); `None` when it is empty.
pub(crate) fn feasible_x(stage: &Stage, h: f64, next: (f64, f64)) -> Option<(f64, f64)> {
    let ctrl = controllability(h, next);
    let xa = stage.x_lo.max(0.0);
    let xb = stage.x_hi;
    if xa > xb || xa.is_nan() || xb.is_nan() {
        return None;
    }
    let lo = smallest(stage, ctrl, xa, xb)?;
    let hi = largest(stage, ctrl, lo, xb);
    Some((lo, hi))
}

/// The smallest feasible `x` in `[xa, xb]`: Newton to the right from `xa`.
fn smallest(stage: &Stage, ctrl: [Line; 2], xa: f64, xb: f64) -> Option<f64> {
    let mut x = xa;
    for _ in 0..200 {
        let (d, _, right, scale) = gap(stage, ctrl, x);
        if nonnegative(d, scale) {
            return Some(x);
        }
        if right <= 0.0 {
            // Concave D cannot rise to the right: empty, unless x sits on a kink where
            // rounding hides the rising piece.
            return (d >= -1e-9 * (1.0 + scale)).then_some(x);
        }
        let next = x - d / right;
        if next > xb || next <= x {
            return None;
        }
        x = next;
    }
    None
}

/// The largest feasible `x` in `[xa, xb]`, given that `xa` is feasible: Newton to the left
/// from `xb` (or, when `xb` is infinite, from where the controllability lines, which have the
/// steepest slopes, leave the others behind).
fn largest(stage: &Stage, ctrl: [Line; 2], xa: f64, xb: f64) -> f64 {
    let mut x = if xb.is_finite() {
        xb
    } else {
        // For large x, U follows its line of smallest slope and L its line of largest; D lies
        // below their difference, whose root therefore bounds the answer.
        let up = stage.upper.iter().chain([&ctrl[0]]).fold(ctrl[0], |a, &l| {
            if l.slope < a.slope {
                l
            } else {
                a
            }
        });
        let low = stage.lower.iter().chain([&ctrl[1]]).fold(ctrl[1], |a, &l| {
            if l.slope > a.slope {
                l
            } else {
                a
            }
        });
        let slope = up.slope - low.slope;
        if slope >= 0.0 {
            return f64::INFINITY;
        }
        ((low.intercept - up.intercept) / slope).max(xa)
    };
    for _ in 0..200 {
        let (d, left, _, scale) = gap(stage, ctrl, x);
        if nonnegative(d, scale) {
            return x;
        }
        if left >= 0.0 {
            // With xa feasible and D concave this is a kink where rounding hides the falling
            // piece: x is the end up to rounding.
            return if d >= -1e-9 * (1.0 + scale) { x } else { xa };
        }
        // Each Newton step from the right stays at or right of the end.
        let next = x - d / left;
        if next <= xa {
            return xa;
        }
        if next >= x {
            return x;
        }
        x = next;
    }
    xa
}

/// The range of `u` the stage allows at `x` when the segment must end in `next`.
pub(crate) fn u_range(stage: &Stage, h: f64, next: (f64, f64), x: f64) -> (f64, f64) {
    let ctrl = controllability(h, next);
    (
        highest(stage.lower, ctrl[1], x).0,
        lowest(stage.upper, ctrl[0], x).0,
    )
}

#[cfg(test)]
mod tests {
    use super::*;

    /// The stage of a list of `(alpha, beta, gamma)`.
    fn stage_of(planes: &[(f64, f64, f64)]) -> (Vec<Line>, Vec<Line>, (f64, f64)) {
        let (mut up, mut low, mut range) = (Vec::new(), Vec::new(), (0.0, f64::INFINITY));
        for &(a, b, c) in planes {
            add_half_plane(a, b, c, &mut up, &mut low, &mut range);
        }
        (up, low, range)
    }

    #[test]
    fn the_x_range_matches_a_scan() {
        // |u + 0.5 x| <= 1, |0.3 u - x| <= 2, x <= 10; the segment (h = 0.01) ends in
        // [0.1, 3].
        let (up, low, range) = stage_of(&[
            (1.0, 0.5, 1.0),
            (-1.0, -0.5, 1.0),
            (0.3, -1.0, 2.0),
            (-0.3, 1.0, 2.0),
            (0.0, 1.0, 10.0),
        ]);
        let stage = Stage {
            upper: &up,
            lower: &low,
            x_lo: range.0,
            x_hi: range.1,
        };
        let (h, next) = (0.01, (0.1, 3.0));
        let (lo, hi) = feasible_x(&stage, h, next).expect("feasible");
        let (mut slo, mut shi) = (f64::INFINITY, f64::NEG_INFINITY);
        for k in 0..=200_000 {
            let x = 10.0 * k as f64 / 200_000.0;
            let (a, b) = u_range(&stage, h, next, x);
            if a <= b {
                slo = slo.min(x);
                shi = shi.max(x);
            }
        }
        assert!(
            (lo - slo).abs() < 1e-4 && (hi - shi).abs() < 1e-4,
            "{lo} {hi} vs {slo} {shi}"
        );
        let (a, b) = u_range(&stage, h, next, hi);
        assert!(a <= b + 1e-12);
        // An equality x + 2 h u = 0 (the last segment) with |u| <= 1 - 1e-6: x <= 2 h (1 - 1e-6).
        let (up, low, range) = stage_of(&[(1.0, 0.0, 1.0 - 1e-6), (-1.0, 0.0, 1.0 - 1e-6)]);
        let stage = Stage {
            upper: &up,
            lower: &low,
            x_lo: range.0,
            x_hi: 25.0,
        };
        let (lo, hi) = feasible_x(&stage, 0.001, (0.0, 0.0)).expect("feasible");
        assert_eq!(lo, 0.0);
        // (To the gap's rounding tolerance, 1e-12 in u, which is 2e-15 in x here.)
        assert!((hi - 0.002 * (1.0 - 1e-6)).abs() < 1e-14, "{hi}");
        // An empty set: u >= 1 and u <= -1.
        let (up, low, _) = stage_of(&[(1.0, 0.0, -1.0), (-1.0, 0.0, -1.0)]);
        let stage = Stage {
            upper: &up,
            lower: &low,
            x_lo: 0.0,
            x_hi: 1.0,
        };
        assert_eq!(feasible_x(&stage, 0.1, (0.0, 10.0)), None);
    }
}
