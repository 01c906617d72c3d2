//! [`Profile`]: a time-optimal `s(t)` as the grid solution of reachability analysis, with the
//! exact time of every grid point and the limit that binds on each phase.
//!
//! On segment `i` the path acceleration `u_i` is constant, so with `tau = t - t_i`:
//! `s_d = sqrt(x_i) + u_i tau`, `s = s_i + sqrt(x_i) tau + u_i tau^2 / 2`, and the segment
//! takes `t_{i+1} - t_i = 2 h / (sqrt(x_i) + sqrt(x_{i+1}))` (the closed form of
//! `(sqrt(x_{i+1}) - sqrt(x_i)) / u_i`, also valid for `u_i = 0`).

use crate::limits::LimitKind;
use crate::time_law::Phase;

/// One phase of a profile: consecutive segments on which the same limit binds.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct ProfilePhase {
    /// Start time (s).
    pub t_start: f64,
    /// End time (s).
    pub t_end: f64,
    /// Path parameter at the start.
    pub s_start: f64,
    /// Path parameter at the end.
    pub s_end: f64,
    /// The limit that binds.
    pub kind: LimitKind,
    /// Its joint (0-based), `None` for a tool limit.
    pub joint: Option<usize>,
}

/// A time-optimal time law: `x = s_d^2` at grid points, a constant `s_dd` per segment.
#[derive(Clone, Debug, PartialEq)]
pub struct Profile {
    /// Grid points `0 = s_0 < ... < s_N = 1`.
    pub s: Vec<f64>,
    /// `x_i = s_d(s_i)^2` (1/s^2), `x_0 = x_N = 0`.
    pub x: Vec<f64>,
    /// `u_i = s_dd` on `[s_i, s_{i+1}]` (1/s^2).
    pub u: Vec<f64>,
    /// `t_i`, the time at `s_i` (s); `t_N` is the duration.
    pub t: Vec<f64>,
    /// The limit binding on each segment: its kind and joint (0-based).
    pub binding: Vec<(LimitKind, Option<usize>)>,
    /// The relative margin the limits were tightened by.
    pub margin: f64,
}

impl Profile {
    /// A profile from its grid solution; `None` when an inner grid point has `x = 0` on both
    /// sides of a segment (the motion would stop there forever).
    pub(crate) fn new(
        s: Vec<f64>,
        x: Vec<f64>,
        u: Vec<f64>,
        binding: Vec<(LimitKind, Option<usize>)>,
        margin: f64,
    ) -> Result<Profile, usize> {
        let mut t = Vec::with_capacity(s.len());
        t.push(0.0);
        for i in 0..u.len() {
            let speed = x[i].sqrt() + x[i + 1].sqrt();
            if speed.is_nan() || speed <= 0.0 {
                return Err(i);
            }
            t.push(t[i] + 2.0 * (s[i + 1] - s[i]) / speed);
        }
        Ok(Profile {
            s,
            x,
            u,
            t,
            binding,
            margin,
        })
    }

    /// The duration `T` (s).
    pub fn duration(&self) -> f64 {
        *self.t.last().expect("a profile has grid points")
    }

    /// `s(t)` and its derivatives; `t` is clamped to `[0, T]`, and at `T` the motion is at
    /// rest at `s = 1`. The third derivative is 0 inside a segment (it is a sum of steps at
    /// the grid points).
    pub fn phase(&self, t: f64) -> Phase {
        let duration = self.duration();
        if t >= duration {
            return Phase {
                s: 1.0,
                ds: 0.0,
                dds: *self.u.last().expect("one segment"),
                ddds: 0.0,
            };
        }
        let t = t.max(0.0);
        let i = self
            .t
            .partition_point(|&ti| ti <= t)
            .saturating_sub(1)
            .min(self.u.len() - 1);
        let tau = t - self.t[i];
        let (sd0, u) = (self.x[i].sqrt(), self.u[i]);
        Phase {
            s: (self.s[i] + sd0 * tau + 0.5 * u * tau * tau).clamp(0.0, 1.0),
            ds: (sd0 + u * tau).max(0.0),
            dds: u,
            ddds: 0.0,
        }
    }

    /// The phases: runs of segments with the same binding limit, where a run of one or two
    /// segments (where the binding limit switches within a segment) joins the run before it.
    pub fn phases(&self) -> Vec<ProfilePhase> {
        let mut runs: Vec<(ProfilePhase, usize)> = Vec::new();
        for (i, &(kind, joint)) in self.binding.iter().enumerate() {
            match runs.last_mut() {
                Some((p, count)) if p.kind == kind && p.joint == joint => {
                    p.t_end = self.t[i + 1];
                    p.s_end = self.s[i + 1];
                    *count += 1;
                }
                _ => runs.push((
                    ProfilePhase {
                        t_start: self.t[i],
                        t_end: self.t[i + 1],
                        s_start: self.s[i],
                        s_end: self.s[i + 1],
                        kind,
                        joint,
                    },
                    1,
                )),
            }
        }
        let mut merged: Vec<(ProfilePhase, usize)> = Vec::new();
        for (p, count) in runs {
            match merged.last_mut() {
                Some((last, c)) if count <= 2 => {
                    last.t_end = p.t_end;
                    last.s_end = p.s_end;
                    *c += count;
                }
                Some((last, c)) if *c <= 2 || (last.kind == p.kind && last.joint == p.joint) => {
                    *last = ProfilePhase {
                        t_start: last.t_start,
                        s_start: last.s_start,
                        ..p
                    };
                    *c += count;
                }
                _ => merged.push((p, count)),
            }
        }
        merged.into_iter().map(|(p, _)| p).collect()
    }
}
