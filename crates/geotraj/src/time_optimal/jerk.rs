//! The jerk-limited law: a double-S profile in the path parameter, `s(t)` rest to rest with
//! `0 <= s_d <= V`, `|s_dd| <= A`, `|s_ddd| <= J` ([`super::DoubleS`] with `d = 1`), the
//! three bounds chosen so that every limit holds along the whole path at once. This is
//! jerk-limited and near-optimal, not the jerk-limited optimum of the path (which would let
//! `V, A, J` vary along `s`, Pham and Pham 2017, "On the structure of the time-optimal path
//! parameterization problem with third-order constraints", ICRA); docs/time-optimal.md gives
//! its distance from the optimum, bounded below by the second-order optimum.
//!
//! At each point of the path, with `x = s_d^2 in [0, V^2]` and `s_dd in [-A, A]`:
//! - a speed bound `x <= x_max`: `V^2 <= x_max`;
//! - a bound `|a s_dd + b x + c| <= 1` (joint acceleration, torque, tool acceleration, divided
//!   by the limit): `|a| A + max(|b V^2 + c|, |c|) <= 1`, the worst case over the box, as the
//!   expression is linear in `(s_dd, x)`;
//! - a joint jerk `qddd = q' s_ddd + 3 q'' s_d s_dd + q''' s_d^3` (divided by the limit):
//!   `|q'| J + 3 |q''| V A + |q'''| V^3 <= 1`.
//!
//! For a given `V`, `A_max(V)` is the smallest bound over the points, and for given `V, A`,
//! `J_max(V, A)`; the duration of the double-S falls as each of `V, A, J` grows, so the search
//! is over `V = lambda V_max` and `A = mu A_max(V)` with `J = J_max(V, A)`: a 16 x 8 grid of
//! `(lambda, mu)` in `(0, 1]^2` that includes `(1, 1)`, refined three times around its best
//! point. On
//! a path whose coefficients are constant (a straight joint line, joint limits only) the
//! bounds do not depend on each other, `(1, 1)` is the optimum and the law is the one-joint
//! double-S of the joint that moves most, exactly.

use super::constraints::{PathTable, Source};
use super::double_s::DoubleS;
use crate::limits::LimitKind;

/// The jerk-limited law of a profile: its double-S in `s` and the limits that set its three
/// bounds.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct JerkLimitedLaw {
    /// The double-S of `s` over `[0, 1]`.
    pub double_s: DoubleS,
    /// The path speed bound `V` (1/s).
    pub max_speed: f64,
    /// The path acceleration bound `A` (1/s^2).
    pub max_acceleration: f64,
    /// The limit that sets `V` (the velocity-type limit tightest along the path).
    pub speed_limit: (LimitKind, Option<usize>),
    /// The limit that sets `A`.
    pub acceleration_limit: (LimitKind, Option<usize>),
    /// The limit that sets `J`.
    pub jerk_limit: (LimitKind, Option<usize>),
}

/// `A_max(V)` and its source; 0 when some bound fails at `V` whatever `A`.
fn max_acceleration(table: &PathTable, v2: f64, limit: f64) -> (f64, Source) {
    let mut best = (f64::INFINITY, (LimitKind::Acceleration, None));
    let m = table.table.len();
    if m == 0 {
        return best;
    }
    for point in table.bounds.chunks_exact(m) {
        for (b, (_, source)) in point.iter().zip(&table.table) {
            let rest = limit - (b.b * v2 + b.c).abs().max(b.c.abs());
            let a = b.a.abs();
            // value = rest / a < best, without the division where it cannot be.
            if rest < best.0 * a || rest < 0.0 {
                let value = if rest < 0.0 { 0.0 } else { rest / a };
                if value < best.0 {
                    best = (value, *source);
                }
            }
        }
    }
    best
}

/// `J_max(V, A)` and its source; 0 when some joint's jerk fails at `V, A` whatever `J`.
fn max_jerk(table: &PathTable, v: f64, a: f64, limit: f64) -> (f64, Source) {
    let mut best = (f64::INFINITY, (LimitKind::Jerk, None));
    let m = table.jerk_sources.len();
    if m == 0 {
        return best;
    }
    let (va, v3) = (3.0 * v * a, v * v * v);
    for point in table.jerks.chunks_exact(m) {
        for (r, source) in point.iter().zip(&table.jerk_sources) {
            let rest = limit - r[1] * va - r[2] * v3;
            // value = rest / r[0] < best, without the division where it cannot be.
            if rest < best.0 * r[0] || rest < 0.0 {
                let value = if rest < 0.0 { 0.0 } else { rest / r[0] };
                if value < best.0 {
                    best = (value, *source);
                }
            }
        }
    }
    best
}

/// The jerk-limited law on the points of `table` with every limit tightened by `margin`;
/// `None` when no `V, A, J > 0` meet the limits.
pub(crate) fn jerk_limited_law(table: &PathTable, margin: f64) -> Option<JerkLimitedLaw> {
    let limit = 1.0 - margin;
    let (x_max, speed_source) =
        table
            .speeds
            .iter()
            .fold((f64::INFINITY, (LimitKind::Velocity, None)), |a, &b| {
                if b.0 < a.0 {
                    b
                } else {
                    a
                }
            });
    let a0 = max_acceleration(table, 0.0, limit).0;
    if a0.is_nan() || a0 <= 0.0 {
        return None;
    }
    let mut v_max = limit * x_max.sqrt();
    let mut speed_source = speed_source;
    if !v_max.is_finite() {
        // No speed limit: the largest V some acceleration bound allows (b x grows with V^2),
        // or else one above any peak speed a double-S over d = 1 reaches (at most
        // sqrt(A) + A^2 / J, which a bound at V = 0 bounds).
        let mut v = 1.0;
        while v < 1e12 && max_acceleration(table, v * v, limit).0 > 0.0 {
            v *= 2.0;
        }
        if v >= 1e12 {
            let j0 = max_jerk(table, 0.0, a0, limit).0.min(1e6 * a0);
            v = 4.0 * (a0.sqrt() + a0 * a0 / j0);
            speed_source = (LimitKind::Acceleration, None);
        } else {
            let (mut lo, mut hi) = (0.5 * v, v);
            if lo < 1.0 {
                lo = 0.0;
            }
            for _ in 0..60 {
                let mid = 0.5 * (lo + hi);
                if max_acceleration(table, mid * mid, limit).0 > 0.0 {
                    lo = mid;
                } else {
                    hi = mid;
                }
            }
            v = lo;
            speed_source = max_acceleration(table, hi * hi, limit).1;
        }
        v_max = v;
    }
    // A_max depends on V only: one evaluation per lambda, kept.
    let mut accelerations: Vec<(f64, (f64, Source))> = Vec::new();
    let mut a_at = |lambda: f64| -> (f64, Source) {
        if let Some((_, a)) = accelerations.iter().find(|(l, _)| *l == lambda) {
            return *a;
        }
        let v = lambda * v_max;
        let a = max_acceleration(table, v * v, limit);
        accelerations.push((lambda, a));
        a
    };
    let mut best: Option<(f64, JerkLimitedLaw, f64, f64)> = None;
    let mut consider =
        |lambda: f64, mu: f64, best: &mut Option<(f64, JerkLimitedLaw, f64, f64)>| {
            if !(lambda > 0.0 && lambda <= 1.0 && mu > 0.0 && mu <= 1.0) {
                return;
            }
            let v = lambda * v_max;
            let (a_full, a_source) = a_at(lambda);
            let a = mu * a_full;
            if !(v > 0.0 && a > 0.0 && a.is_finite()) {
                return;
            }
            let (j, j_source) = max_jerk(table, v, a, limit);
            // (Without a jerk bound on a moving joint, J is only kept finite.)
            let j = j.min(1e6 * a);
            if j.is_nan() || j <= 0.0 {
                return;
            }
            let law = DoubleS::new(1.0, v, a, j);
            let t = law.duration();
            if best.as_ref().is_none_or(|b| t < b.0) {
                let law = JerkLimitedLaw {
                    double_s: law,
                    max_speed: v,
                    max_acceleration: a,
                    speed_limit: speed_source,
                    acceleration_limit: if mu == 1.0 { a_source } else { j_source },
                    jerk_limit: j_source,
                };
                *best = Some((t, law, lambda, mu));
            }
        };
    let (nl, nm) = (16, 8);
    for i in 1..=nl {
        for k in 1..=nm {
            consider(i as f64 / nl as f64, k as f64 / nm as f64, &mut best);
        }
    }
    let (mut dl, mut dm) = (1.0 / nl as f64, 1.0 / nm as f64);
    for _ in 0..3 {
        let (_, _, l0, m0) = best?;
        dl *= 0.4;
        dm *= 0.4;
        for i in -2..=2 {
            for k in -2..=2 {
                if i != 0 || k != 0 {
                    consider(l0 + i as f64 * dl, m0 + k as f64 * dm, &mut best);
                }
            }
        }
    }
    best.map(|b| b.1)
}
