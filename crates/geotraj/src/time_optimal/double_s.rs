//! [`DoubleS`]: the time-optimal rest-to-rest motion of one axis over a distance `d` under
//! `|v| <= v_max`, `|a| <= a_max`, `|j| <= j_max` (the "double S" or seven-segment profile).
//!
//! Closed form (L. Biagiotti and C. Melchiorri 2008, "Trajectory Planning for Automatic
//! Machines and Robots", Springer, section 3.4, with zero boundary velocities and
//! accelerations; Ruckig computes the same profile for these inputs): the acceleration phase of
//! length `T_a` has jerk phases of length `T_j` at `+-j_max` around a plateau at
//! `a_lim = j_max T_j`; the peak velocity is `v_lim = a_lim (T_a - T_j)`; a cruise of `T_v` at
//! `v_lim` follows, then the mirror image of the acceleration phase. `T = 2 T_a + T_v`.
//! - `v_max` reached: `T_j = a_max / j_max`, `T_a = T_j + v_max / a_max` when
//!   `v_max j_max >= a_max^2`, else `T_j = sqrt(v_max / j_max)`, `T_a = 2 T_j`;
//!   `T_v = d / v_max - T_a >= 0`.
//! - otherwise `T_v = 0` and, when `a_max` is reached (`v_max j_max >= a_max^2` and
//!   `d >= 2 a_max^3 / j_max^2`), `T_j = a_max / j_max`, `T_a = (T_j + sqrt(T_j^2 + 4 d /
//!   a_max)) / 2` (from `d = a_max (T_a - T_j) T_a`); else `T_j = (d / (2 j_max))^(1/3)`,
//!   `T_a = 2 T_j` (from `d = 2 j_max T_j^3`).

/// A rest-to-rest double-S profile.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct DoubleS {
    /// Distance `d` (> 0).
    pub distance: f64,
    /// Jerk magnitude on the jerk phases.
    pub jerk: f64,
    /// Length of each jerk phase `T_j` (s).
    pub t_jerk: f64,
    /// Length of the acceleration phase `T_a` (s), the same as the deceleration phase.
    pub t_accel: f64,
    /// Length of the cruise `T_v` (s).
    pub t_cruise: f64,
}

/// Position, velocity, acceleration and jerk of one axis.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct AxisState {
    /// Position.
    pub p: f64,
    /// Velocity.
    pub v: f64,
    /// Acceleration.
    pub a: f64,
    /// Jerk.
    pub j: f64,
}

impl DoubleS {
    /// The time-optimal profile over `distance > 0` under positive finite limits (see the
    /// module documentation).
    pub fn new(distance: f64, v_max: f64, a_max: f64, j_max: f64) -> DoubleS {
        let (mut tj, mut ta) = if v_max * j_max >= a_max * a_max {
            (a_max / j_max, a_max / j_max + v_max / a_max)
        } else {
            let tj = (v_max / j_max).sqrt();
            (tj, 2.0 * tj)
        };
        let mut tv = distance / v_max - ta;
        if tv < 0.0 {
            tv = 0.0;
            if v_max * j_max >= a_max * a_max && distance >= 2.0 * a_max.powi(3) / (j_max * j_max) {
                tj = a_max / j_max;
                ta = 0.5 * (tj + (tj * tj + 4.0 * distance / a_max).sqrt());
            } else {
                tj = (0.5 * distance / j_max).cbrt();
                ta = 2.0 * tj;
            }
        }
        DoubleS {
            distance,
            jerk: j_max,
            t_jerk: tj,
            t_accel: ta,
            t_cruise: tv,
        }
    }

    /// The duration `T = 2 T_a + T_v` (s).
    pub fn duration(&self) -> f64 {
        2.0 * self.t_accel + self.t_cruise
    }

    /// The acceleration plateau `a_lim = j T_j`.
    pub fn peak_acceleration(&self) -> f64 {
        self.jerk * self.t_jerk
    }

    /// The peak velocity `v_lim = a_lim (T_a - T_j)`.
    pub fn peak_velocity(&self) -> f64 {
        self.peak_acceleration() * (self.t_accel - self.t_jerk)
    }

    /// The state at `t` in the acceleration phase, `0 <= t <= T_a`.
    fn accelerating(&self, t: f64) -> AxisState {
        let (j, tj, ta) = (self.jerk, self.t_jerk, self.t_accel);
        let (alim, vlim) = (self.peak_acceleration(), self.peak_velocity());
        if t < tj {
            AxisState {
                p: j * t * t * t / 6.0,
                v: 0.5 * j * t * t,
                a: j * t,
                j,
            }
        } else if t < ta - tj {
            let r = t - tj;
            AxisState {
                p: alim * tj * tj / 6.0 + 0.5 * alim * tj * r + 0.5 * alim * r * r,
                v: alim * (t - 0.5 * tj),
                a: alim,
                j: 0.0,
            }
        } else {
            // Mirror of the start about the end of the phase, where p = v_lim T_a / 2.
            let r = (ta - t).max(0.0);
            AxisState {
                p: 0.5 * vlim * ta - vlim * r + j * r * r * r / 6.0,
                v: vlim - 0.5 * j * r * r,
                a: j * r,
                j: -j,
            }
        }
    }

    /// The state at `t`, clamped to `[0, T]`.
    pub fn state(&self, t: f64) -> AxisState {
        let total = self.duration();
        let t = t.clamp(0.0, total);
        let ta = self.t_accel;
        if t <= ta {
            self.accelerating(t)
        } else if t < ta + self.t_cruise {
            let vlim = self.peak_velocity();
            AxisState {
                p: 0.5 * vlim * ta + vlim * (t - ta),
                v: vlim,
                a: 0.0,
                j: 0.0,
            }
        } else {
            let m = self.accelerating(total - t);
            AxisState {
                p: self.distance - m.p,
                v: m.v,
                a: -m.a,
                j: m.j,
            }
        }
    }
}
