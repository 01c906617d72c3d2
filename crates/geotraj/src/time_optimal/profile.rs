//! [`Profile`]: a time-optimal `s(t)` as the grid solution of reachability analysis, with the
//! exact time of every grid point and the limit that binds on each phase.
//!
//! On segment `i` the path acceleration is `u(s) = u_i + k_i (s - s_mid)` (`k_i`, the slope,
//! is 0 on a first-order grid): `s_dd = u(s)` is linear, so with `tau = t - t_i`,
//! `v_0 = sqrt(x_i)` and `z_0 = u(s_i)`,
//! `s = s_i + v_0 S(tau) + z_0 D(tau)`, `s_d = v_0 C(tau) + z_0 S(tau)`,
//! `s_dd = z_0 C(tau) + k v_0 S(tau)`, `s_ddd = k s_d`, where `C = cosh(w tau)`,
//! `S = sinh(w tau) / w`, `D = (C - 1) / k = 2 sinh(w tau / 2)^2 / w^2` for `k = w^2 > 0`
//! (`cos`, `sin` for `k < 0`; `1, tau, tau^2 / 2` for `k = 0`). A segment with `k_i = 0`
//! takes `t_{i+1} - t_i = 2 h / (sqrt(x_i) + sqrt(x_{i+1}))` (the closed form of
//! `(sqrt(x_{i+1}) - sqrt(x_i)) / u_i`, also valid for `u_i = 0`); otherwise the time where
//! `s = s_{i+1}` is found by Newton's method from that value (`s_d > 0` on such a segment).

use super::jerk::JerkLimitedLaw;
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
    /// `u_i`, the path acceleration `s_dd` at the middle of `[s_i, s_{i+1}]` (1/s^2).
    pub u: Vec<f64>,
    /// `t_i`, the time at `s_i` (s); `t_N` is the duration.
    pub t: Vec<f64>,
    /// The limit binding on each segment: its kind and joint (0-based).
    pub binding: Vec<(LimitKind, Option<usize>)>,
    /// The relative margin the limits were tightened by.
    pub margin: f64,
    /// `k_i = d s_dd / ds` on `[s_i, s_{i+1}]` (1/s^2): `s_dd = u_i + k_i (s - s_mid)`.
    pub slope: Vec<f64>,
    /// With jerk limits: the jerk-limited law the motion follows (then `x`, `u` and `t` are
    /// its values at the grid points and segment middles, for reports; `slope` is 0).
    pub jerk_limited: Option<JerkLimitedLaw>,
}

/// `(S, C, D)` at `tau` for `s_dd' = k s_d`-motion (see the module documentation).
fn hyperbolic(k: f64, tau: f64) -> (f64, f64, f64) {
    if k > 0.0 {
        let w = k.sqrt();
        let a = w * tau;
        let half = (0.5 * a).sinh() / w;
        (a.sinh() / w, a.cosh(), 2.0 * half * half)
    } else if k < 0.0 {
        let w = (-k).sqrt();
        let a = w * tau;
        let half = (0.5 * a).sin() / w;
        (a.sin() / w, a.cos(), 2.0 * half * half)
    } else {
        (tau, 1.0, 0.5 * tau * tau)
    }
}

/// The `tau > 0` where `D(tau) = d` (`d > 0`): from rest, `s_dd = z` covers `z D(tau)`.
fn inverse_d(k: f64, d: f64) -> Option<f64> {
    let r = (0.5 * d).sqrt();
    let tau = if k > 0.0 {
        let w = k.sqrt();
        2.0 * (w * r).asinh() / w
    } else if k < 0.0 {
        let w = (-k).sqrt();
        if w * r > 1.0 {
            return None;
        }
        2.0 * (w * r).asin() / w
    } else {
        2.0 * r
    };
    (tau.is_finite() && tau > 0.0).then_some(tau)
}

/// The time a segment of length `h` takes from `s_d = v0` to `s_d = v1`, with `s_dd = z0` at
/// its start and slope `k`. From rest (`v0 = 0`) or to rest (`v1 = 0`, with `s_dd = z0 + k h`
/// at the end; time runs the same way back) the time is the closed form of `D(tau) = h / |z|`.
fn segment_time(h: f64, v0: f64, v1: f64, z0: f64, k: f64) -> Option<f64> {
    let mut tau = 2.0 * h / (v0 + v1);
    if k == 0.0 {
        return Some(tau);
    }
    if v0 == 0.0 {
        return inverse_d(k, h / z0);
    }
    if v1 == 0.0 {
        return inverse_d(k, -h / (z0 + k * h));
    }
    for _ in 0..50 {
        let (sh, ch, d) = hyperbolic(k, tau);
        let f = v0 * sh + z0 * d - h;
        let speed = v0 * ch + z0 * sh;
        if speed.is_nan() || speed <= 0.0 {
            return None;
        }
        let step = f / speed;
        tau -= step;
        if step.abs() <= 1e-15 * tau {
            return Some(tau);
        }
    }
    (tau.is_finite() && tau > 0.0).then_some(tau)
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
        slope: Vec<f64>,
    ) -> Result<Profile, usize> {
        let mut t = Vec::with_capacity(s.len());
        t.push(0.0);
        for i in 0..u.len() {
            let (v0, v1) = (x[i].sqrt(), x[i + 1].sqrt());
            let speed = v0 + v1;
            if speed.is_nan() || speed <= 0.0 {
                return Err(i);
            }
            let h = s[i + 1] - s[i];
            let tau = segment_time(h, v0, v1, u[i] - 0.5 * slope[i] * h, slope[i]).ok_or(i)?;
            t.push(t[i] + tau);
        }
        Ok(Profile {
            s,
            x,
            u,
            t,
            binding,
            margin,
            slope,
            jerk_limited: None,
        })
    }

    /// The profile of a jerk-limited law on the grid `s`: the time at each grid point (by
    /// bisection of the increasing `s(t)`), `x` there, `u` at each segment's middle in time,
    /// and as binding limit the one that sets the bound of the double-S phase there (jerk on
    /// the jerk phases, acceleration on the plateaus, speed on the cruise).
    pub(crate) fn from_jerk_limited(s: Vec<f64>, law: JerkLimitedLaw, margin: f64) -> Profile {
        let d = law.double_s;
        let total = d.duration();
        let time_at = |target: f64| {
            let (mut lo, mut hi) = (0.0, total);
            for _ in 0..100 {
                let mid = 0.5 * (lo + hi);
                if d.state(mid).p < target {
                    lo = mid;
                } else {
                    hi = mid;
                }
                if hi - lo <= 1e-15 * total {
                    break;
                }
            }
            0.5 * (lo + hi)
        };
        let n = s.len() - 1;
        let mut t: Vec<f64> = s.iter().map(|&si| time_at(si)).collect();
        t[0] = 0.0;
        t[n] = total;
        let x = t.iter().map(|&ti| d.state(ti).v.powi(2)).collect();
        let mut u = Vec::with_capacity(n);
        let mut binding = Vec::with_capacity(n);
        for i in 0..n {
            let st = d.state(0.5 * (t[i] + t[i + 1]));
            u.push(st.a);
            binding.push(if st.j != 0.0 {
                law.jerk_limit
            } else if st.a != 0.0 {
                law.acceleration_limit
            } else {
                law.speed_limit
            });
        }
        Profile {
            s,
            x,
            u,
            t,
            binding,
            margin,
            slope: vec![0.0; n],
            jerk_limited: Some(law),
        }
    }

    /// The duration `T` (s).
    pub fn duration(&self) -> f64 {
        *self.t.last().expect("a profile has grid points")
    }

    /// `s(t)` and its derivatives; `t` is clamped to `[0, T]`, and at `T` the motion is at
    /// rest at `s = 1`. The third derivative is `k_i s_d` inside a segment (0 on a first-order
    /// grid) and has steps at the grid points.
    pub fn phase(&self, t: f64) -> Phase {
        if let Some(law) = &self.jerk_limited {
            let st = law.double_s.state(t);
            return Phase {
                s: st.p.clamp(0.0, 1.0),
                ds: st.v,
                dds: st.a,
                ddds: st.j,
            };
        }
        let duration = self.duration();
        if t >= duration {
            return Phase {
                s: 1.0,
                ds: 0.0,
                dds: self.u.last().expect("one segment")
                    + 0.5
                        * self.slope.last().expect("one segment")
                        * (1.0 - self.s[self.s.len() - 2]),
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
        let k = self.slope[i];
        let (v0, z0) = (
            self.x[i].sqrt(),
            self.u[i] - 0.5 * k * (self.s[i + 1] - self.s[i]),
        );
        let (sh, ch, d) = hyperbolic(k, tau);
        let ds = (v0 * ch + z0 * sh).max(0.0);
        Phase {
            s: (self.s[i] + v0 * sh + z0 * d).clamp(self.s[i], self.s[i + 1]),
            ds,
            dds: z0 * ch + k * v0 * sh,
            ddds: k * ds,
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
