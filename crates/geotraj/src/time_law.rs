//! Time laws `s(t)`: how the path parameter advances over the duration `T`.
//!
//! A geodesic has constant metric speed; the paper traverses it uniformly. A rest-to-rest law
//! reparameterizes the same path so that the motion starts and stops at zero velocity
//! (docs/design.md section 6); the tool still follows the same straight line.

use crate::error::Error;

/// A time law on `[0, T]`.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Default)]
pub enum TimeLaw {
    /// `s = t / T`: the geodesic's own constant speed (the paper's motion).
    #[default]
    Uniform,
    /// `s = 10 tau^3 - 15 tau^4 + 6 tau^5`, `tau = t / T`: rest to rest with zero velocity and
    /// acceleration at both ends.
    Quintic,
    /// `s = 35 tau^4 - 84 tau^5 + 70 tau^6 - 20 tau^7`: rest to rest with zero velocity,
    /// acceleration and jerk at both ends.
    Septic,
    /// The time-optimal rest-to-rest law under the planner's limits
    /// ([`crate::planner::PlanOptions::limits`]): the duration is its result, not an input.
    /// It has no closed form in `t / T`, so the planner computes it
    /// ([`crate::time_optimal::time_optimal_trajectory`]) and [`crate::trajectory`]'s sampling
    /// refuses it; [`TimeLaw::phase`] and [`TimeLaw::time_at`] treat it as `Uniform`.
    Optimal,
}

impl std::str::FromStr for TimeLaw {
    type Err = Error;

    /// `uniform`, `quintic`, `septic` or `optimal` (the command line's `--time-law` names).
    fn from_str(name: &str) -> Result<TimeLaw, Error> {
        match name {
            "uniform" => Ok(TimeLaw::Uniform),
            "quintic" => Ok(TimeLaw::Quintic),
            "septic" => Ok(TimeLaw::Septic),
            "optimal" => Ok(TimeLaw::Optimal),
            other => Err(Error::UnknownName {
                what: "time law",
                name: other.to_string(),
                known: "uniform, quintic, septic or optimal",
            }),
        }
    }
}

/// `s` and its first three time derivatives at one instant.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Phase {
    /// Path parameter in `[0, 1]`.
    pub s: f64,
    /// `ds/dt` (1/s).
    pub ds: f64,
    /// `d2s/dt2` (1/s^2).
    pub dds: f64,
    /// `d3s/dt3` (1/s^3).
    pub ddds: f64,
}

impl TimeLaw {
    /// `s(t)` and derivatives for duration `duration`, `t` clamped to `[0, T]`.
    pub fn phase(&self, t: f64, duration: f64) -> Phase {
        let tau = (t / duration).clamp(0.0, 1.0);
        let (k1, k2, k3) = (
            1.0 / duration,
            1.0 / duration.powi(2),
            1.0 / duration.powi(3),
        );
        // Polynomial in tau: coefficients c[k] of tau^k.
        let c: &[f64] = match self {
            TimeLaw::Uniform | TimeLaw::Optimal => &[0.0, 1.0],
            TimeLaw::Quintic => &[0.0, 0.0, 0.0, 10.0, -15.0, 6.0],
            TimeLaw::Septic => &[0.0, 0.0, 0.0, 0.0, 35.0, -84.0, 70.0, -20.0],
        };
        let mut d = [0.0; 4];
        for (k, &ck) in c.iter().enumerate() {
            let kf = k as f64;
            d[0] += ck * tau.powi(k as i32);
            if k >= 1 {
                d[1] += ck * kf * tau.powi(k as i32 - 1);
            }
            if k >= 2 {
                d[2] += ck * kf * (kf - 1.0) * tau.powi(k as i32 - 2);
            }
            if k >= 3 {
                d[3] += ck * kf * (kf - 1.0) * (kf - 2.0) * tau.powi(k as i32 - 3);
            }
        }
        Phase {
            s: d[0],
            ds: d[1] * k1,
            dds: d[2] * k2,
            ddds: d[3] * k3,
        }
    }

    /// The time `t in [0, T]` at which the law reaches path parameter `s` (every law is
    /// increasing), by bisection to `1e-12 T`: where on the move a path event (a singularity
    /// at `s`) happens.
    pub fn time_at(&self, s: f64, duration: f64) -> f64 {
        let (mut lo, mut hi) = (0.0, duration);
        while hi - lo > 1e-12 * duration {
            let mid = 0.5 * (lo + hi);
            if self.phase(mid, duration).s < s {
                lo = mid;
            } else {
                hi = mid;
            }
        }
        0.5 * (lo + hi)
    }

    /// The largest `ds/dtau` over `[0, 1]` (1, 15/8, 35/16): how much faster than uniform the
    /// law moves at its peak (1 for `Optimal`, which has no fixed shape).
    pub fn peak_speed_factor(&self) -> f64 {
        match self {
            TimeLaw::Uniform | TimeLaw::Optimal => 1.0,
            TimeLaw::Quintic => 15.0 / 8.0,
            TimeLaw::Septic => 35.0 / 16.0,
        }
    }
}

/// Checks a duration: positive and finite (s).
pub fn check_duration(duration: f64) -> Result<(), Error> {
    Error::require_positive("duration", "positive and finite (s)", duration)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn laws_start_at_zero_end_at_one_and_their_derivatives_match_differences() {
        for law in [TimeLaw::Uniform, TimeLaw::Quintic, TimeLaw::Septic] {
            let t_total = 2.5;
            assert_eq!(law.phase(0.0, t_total).s, 0.0);
            assert!((law.phase(t_total, t_total).s - 1.0).abs() < 1e-15);
            let h = 1e-5;
            for k in 1..10 {
                let t = t_total * k as f64 / 10.0;
                let (p, a, b) = (
                    law.phase(t, t_total),
                    law.phase(t + h, t_total),
                    law.phase(t - h, t_total),
                );
                assert!(((a.s - b.s) / (2.0 * h) - p.ds).abs() < 1e-8, "{law:?}");
                assert!(((a.ds - b.ds) / (2.0 * h) - p.dds).abs() < 1e-7, "{law:?}");
                assert!(
                    ((a.dds - b.dds) / (2.0 * h) - p.ddds).abs() < 1e-6,
                    "{law:?}"
                );
            }
        }
        // Rest to rest.
        for law in [TimeLaw::Quintic, TimeLaw::Septic] {
            for t in [0.0, 3.0] {
                let p = law.phase(t, 3.0);
                assert!(
                    p.ds.abs() < 1e-14 && p.dds.abs() < 1e-13,
                    "{law:?} at {t}: {p:?}"
                );
            }
        }
        let p = TimeLaw::Septic.phase(0.0, 3.0);
        assert!(p.ddds.abs() < 1e-13);
        let peak = TimeLaw::Quintic.phase(1.5, 3.0).ds * 3.0;
        assert!((peak - TimeLaw::Quintic.peak_speed_factor()).abs() < 1e-14);
    }
}
