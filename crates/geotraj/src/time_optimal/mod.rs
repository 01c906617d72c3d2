//! The time-optimal rest-to-rest time law along a solved geodesic, under joint velocity,
//! acceleration and torque limits and tool speed, angular speed and linear acceleration
//! limits ([`crate::limits::Limits`]).
//!
//! The path `q(s)`, `s in [0, 1]`, is fixed; only the time law `s(t)` is chosen. With
//! `x = s_d^2` and `u = s_dd`, every limit is linear in `(u, x)` at each `s` (Bobrow, Dubowsky
//! and Gibson 1985, "Time-optimal control of robotic manipulators along specified paths", IJRR
//! 4(3); Shin and McKay 1985, IEEE TAC 30(6)): `qd = q' s_d`, `qdd = q' u + q'' x`, the torque
//! `M q' u + (M q'' + C(q, q') q') x + g`, the tool's twist `J q' s_d` and acceleration
//! `J q' u + (J q'' + Jdot q') x`; and `dx/ds = 2u`. The minimum-time `s(t)` is found by reachability analysis on a
//! grid (TOPP-RA: H. Pham and Q.-C. Pham 2018, "A new approach to time-optimal path
//! parameterization based on reachability analysis", IEEE T-RO 34(3)): a backward pass of
//! controllable sets and a greedy forward pass, each stage a two-variable linear program
//! solved exactly. docs/design.md section 6 explains the choice against numerical
//! integration of the switching structure (Pham 2014, "A general, fast, and robust
//! implementation of the time-optimal path parameterization algorithm", IEEE T-RO 30(6)).
//!
//! Zero-inertia directions (a joint with `q'_i = 0`) give constraints without `u`, which the
//! linear programs take as they are; near a singularity `|q'|` grows and the speed bound
//! `x <= (v_i / q'_i)^2` falls, so the law slows down instead of failing. Jerk limits are not
//! supported yet ([`crate::LimitsError::Unsupported`]).

mod constraints;
mod lp;
mod profile;
mod reachability;

pub use profile::{Profile, ProfilePhase};

use crate::dynamics::{inverse_dynamics, require_inertials};
use crate::error::{Error, LimitsError};
use crate::geodesic::{Geodesic, Guards};
use crate::limits::{LimitKind, Limits};
use crate::metric::Metric;
use crate::robot::Robot;
use crate::trajectory::{assemble, PathInterpolant, SamplingOptions, Trajectory};
use constraints::PointConstraints;
pub(crate) use constraints::{point_constraints, ConstraintLists};
use nalgebra::Vector3;

/// How the time-optimal law is computed.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct TimeOptimalOptions {
    /// Grid segments `N` on `s in [0, 1]` (uniform). The duration converges to the optimum
    /// from above as `N` grows, about linearly in `1 / N` (docs/design.md section 6): on the
    /// paper's move the default is 3e-4 above the extrapolated optimum. Default 2000.
    pub segments: usize,
    /// Gravitational acceleration in the world frame (m/s^2) for torque limits. Default
    /// `(0, 0, -9.81)`.
    pub gravity: Vector3<f64>,
    /// Relative margin: the grid solution meets every limit tightened by this factor
    /// (`limit (1 - margin)`), so that between the points where constraints are imposed
    /// (`O(h^2)` away from them) the samples still meet the limits themselves. When a sample
    /// still exceeds a limit, [`time_optimal_trajectory`] repeats with 10 times the margin, up
    /// to three times. Default `1e-6`.
    pub margin: f64,
}

impl Default for TimeOptimalOptions {
    fn default() -> Self {
        TimeOptimalOptions {
            segments: 2000,
            gravity: Vector3::new(0.0, 0.0, -9.81),
            margin: 1e-6,
        }
    }
}

impl TimeOptimalOptions {
    /// Checks the options.
    pub fn validate(&self) -> Result<(), Error> {
        if !(2..=1_000_000).contains(&self.segments) {
            return Err(Error::InvalidParameter {
                name: "time-optimal grid segments",
                requirement: "between 2 and 1e6",
                value: self.segments as f64,
            });
        }
        if !self.gravity.iter().all(|g| g.is_finite()) {
            return Err(Error::InvalidParameter {
                name: "gravity",
                requirement: "finite (m/s^2)",
                value: self.gravity.norm(),
            });
        }
        if !(0.0..0.01).contains(&self.margin) {
            return Err(Error::InvalidParameter {
                name: "time-optimal margin",
                requirement: "in [0, 0.01)",
                value: self.margin,
            });
        }
        Ok(())
    }
}

/// Checks limits for the time-optimal law on `robot`: valid values, an acceleration or torque
/// limit on every joint, mass properties for torque limits, no jerk limit (not supported
/// yet).
pub fn check_limits_for_time_optimal(robot: &Robot, limits: &Limits) -> Result<(), Error> {
    limits.validate(robot.dof())?;
    if limits.has_jerk() {
        return Err(LimitsError::Unsupported {
            kind: LimitKind::Jerk,
        }
        .into());
    }
    limits.require_acceleration_or_torque(robot)?;
    if limits.has_torque() {
        require_inertials(robot)
            .map_err(|e| Error::from(LimitsError::TorqueWithoutInertials(e.to_string())))?;
    }
    Ok(())
}

/// The constraints at every grid point and segment midpoint of the path.
pub(crate) struct PathConstraints {
    s: Vec<f64>,
    h: f64,
    /// `2N + 1` points: grid point `i` at index `2i`, the midpoint of segment `i` at `2i + 1`;
    /// `per_point` bounds and `speeds_per_point` speed bounds each.
    lists: ConstraintLists,
    per_point: usize,
    speeds_per_point: usize,
}

impl PathConstraints {
    fn new(
        robot: &Robot,
        limits: &Limits,
        path: &PathInterpolant,
        options: &TimeOptimalOptions,
    ) -> Result<PathConstraints, Error> {
        PathConstraints::along(options.segments, &mut |s, lists| {
            point_constraints(robot, limits, options.gravity, &path.point(s)?, lists)
        })
    }

    /// The constraints of a path on `n` uniform segments of `s in [0, 1]`, each point's written
    /// by `constrain(s, lists)` (the same number of bounds at every point).
    pub(crate) fn along(
        n: usize,
        constrain: &mut dyn FnMut(f64, &mut ConstraintLists) -> Result<(), Error>,
    ) -> Result<PathConstraints, Error> {
        let h = 1.0 / n as f64;
        let s: Vec<f64> = (0..=n).map(|i| i as f64 * h).collect();
        let mut lists = ConstraintLists::default();
        for k in 0..=2 * n {
            let sk = if k == 2 * n { 1.0 } else { k as f64 * 0.5 * h };
            constrain(sk, &mut lists)?;
            if k == 0 {
                lists.bounds.reserve(2 * n * lists.bounds.len());
                lists.speeds.reserve(2 * n * lists.speeds.len());
            }
        }
        let points = 2 * n + 1;
        Ok(PathConstraints {
            s,
            h,
            per_point: lists.bounds.len() / points,
            speeds_per_point: lists.speeds.len() / points,
            lists,
        })
    }

    fn point(&self, k: usize) -> PointConstraints<'_> {
        let (m, q) = (self.per_point, self.speeds_per_point);
        PointConstraints {
            bounds: &self.lists.bounds[k * m..(k + 1) * m],
            speeds: &self.lists.speeds[k * q..(k + 1) * q],
        }
    }

    fn segment(&self, i: usize) -> [PointConstraints<'_>; 3] {
        [
            self.point(2 * i),
            self.point(2 * i + 1),
            self.point(2 * i + 2),
        ]
    }

    /// Reachability analysis with the limits tightened by `margin`.
    pub(crate) fn profile(&self, robot: &Robot, margin: f64) -> Result<Profile, Error> {
        let n = self.s.len() - 1;
        let x_max = |i: usize| {
            [
                self.point(2 * i).x_max(margin),
                self.point(2 * i + 1).x_max(margin),
            ]
        };
        let stage = |i: usize, out: &mut reachability::Stages| {
            out.push(self.segment(i), self.h, margin, x_max(i));
        };
        let solution = reachability::solve(n, self.h, stage).map_err(|failed| {
            // The first segment that is infeasible on its own (at any speed it may have), or
            // else the one where the backward pass failed.
            let mut one = reachability::Stages::default();
            let i = (0..n)
                .find(|&i| {
                    one.clear();
                    stage(i, &mut one);
                    let next = (0.0, if i + 1 == n { 0.0 } else { f64::INFINITY });
                    lp::feasible_x(&one.get(0), self.h, next).is_none()
                })
                .unwrap_or(failed);
            let next = (0.0, if i + 1 == n { 0.0 } else { f64::INFINITY });
            reachability::infeasible(
                robot,
                self.s[i],
                self.segment(i),
                self.h,
                margin,
                x_max(i),
                next,
            )
        })?;
        let binding = (0..n)
            .map(|i| {
                let [p0, _, p1] = self.segment(i);
                let (u, x0, x1) = (solution.u[i], solution.x[i], solution.x[i + 1]);
                let (r0, s0) = p0.binding(u, x0);
                let (r1, s1) = p1.binding(u, x1);
                if r0 >= r1 {
                    s0
                } else {
                    s1
                }
            })
            .collect();
        Profile::new(self.s.clone(), solution.x, solution.u, binding, margin).map_err(|i| {
            Error::InfeasibleLimits {
                kind: LimitKind::Velocity,
                joint: None,
                name: "the path".into(),
                s: self.s[i],
                value: 0.0,
                limit: 0.0,
            }
        })
    }
}

/// The time-optimal profile of `geodesic` under `limits`, with the limits tightened by
/// `options.margin` (no check of the samples; [`time_optimal_trajectory`] adds it).
///
/// Errors: invalid limits or options, a joint with neither an acceleration nor a torque limit
/// ([`LimitsError::NoAccelerationOrTorque`]), a jerk limit ([`LimitsError::Unsupported`]),
/// and [`Error::InfeasibleLimits`] where no motion meets the limits (naming the limit, the
/// joint, the path position and the numbers).
pub fn time_optimal_profile(
    robot: &Robot,
    metric: &Metric,
    geodesic: &Geodesic,
    limits: &Limits,
    options: &TimeOptimalOptions,
) -> Result<Profile, Error> {
    options.validate()?;
    check_limits_for_time_optimal(robot, limits)?;
    let guards = Guards::default();
    let path = PathInterpolant::new(robot, metric, geodesic, &guards)?;
    PathConstraints::new(robot, limits, &path, options)?.profile(robot, options.margin)
}

/// The time-optimal trajectory of `geodesic` under `limits`, sampled at `rate` Hz from
/// `t = 0` to exactly `t = T` (the last sample at `T`), with the profile it follows.
///
/// Every sample is checked against every limit ([`check_samples`], torques by inverse
/// dynamics of the sampled `q, qd, qdd`); a violation repeats the computation with 10 times
/// the margin (at most three times), and one that remains is the error. Errors also as
/// [`time_optimal_profile`].
pub fn time_optimal_trajectory(
    robot: &Robot,
    metric: &Metric,
    geodesic: &Geodesic,
    limits: &Limits,
    options: &TimeOptimalOptions,
    rate: f64,
) -> Result<(Profile, Trajectory), Error> {
    options.validate()?;
    check_limits_for_time_optimal(robot, limits)?;
    Error::require_positive("sample rate", "positive and finite (Hz)", rate)?;
    let guards = Guards::default();
    let path = PathInterpolant::new(robot, metric, geodesic, &guards)?;
    let constraints = PathConstraints::new(robot, limits, &path, options)?;
    let mut margin = options.margin;
    let mut last_error = None;
    for _ in 0..4 {
        let profile = constraints.profile(robot, margin)?;
        let duration = profile.duration();
        let sampling = SamplingOptions::uniform(duration, rate);
        sampling.validate()?;
        let samples = sampling
            .times()
            .into_iter()
            .map(|t| {
                let phase = profile.phase(t);
                assemble(robot, t, duration, &phase, &path.point(phase.s)?, &guards)
            })
            .collect::<Result<Vec<_>, _>>()?;
        let trajectory = Trajectory {
            joint_names: robot.joint_names(),
            duration,
            samples,
        };
        match check_samples(robot, limits, &trajectory, options.gravity) {
            Ok(()) => return Ok((profile, trajectory)),
            Err(e) => last_error = Some(e),
        }
        margin = (margin * 10.0).max(1e-9);
    }
    Err(last_error.expect("four attempts"))
}

/// Checks every sample of `trajectory` against every limit in `limits` (joint velocity,
/// acceleration and jerk, torque by inverse dynamics under `gravity`, tool speed, angular
/// speed and per-axis linear acceleration). The first violation in time is an
/// [`Error::LimitViolation`] (joint 0 and name "tool" for a tool limit).
pub fn check_samples(
    robot: &Robot,
    limits: &Limits,
    trajectory: &Trajectory,
    gravity: Vector3<f64>,
) -> Result<(), Error> {
    let n = robot.dof();
    let violation = |kind: LimitKind, joint: Option<usize>, t: f64, value: f64, limit: f64| {
        Error::LimitViolation {
            kind: kind_name(kind),
            joint: joint.map_or(0, |j| j + 1),
            name: joint.map_or_else(|| "tool".to_string(), |j| robot.joints()[j].name.clone()),
            t,
            value,
            limit,
        }
    };
    for smp in &trajectory.samples {
        for i in 0..n {
            for (kind, value, limit) in [
                (LimitKind::Velocity, smp.qd[i], limits.velocity(i)),
                (LimitKind::Acceleration, smp.qdd[i], limits.acceleration(i)),
                (LimitKind::Jerk, smp.qddd[i], limits.jerk(i)),
            ] {
                if let Some(l) = limit {
                    if value.abs() > l {
                        return Err(violation(kind, Some(i), smp.t, value, l));
                    }
                }
            }
        }
        if limits.has_torque() {
            let tau = inverse_dynamics(robot, &smp.q, &smp.qd, &smp.qdd, gravity)?;
            for i in 0..n {
                if let Some(l) = limits.torque(i) {
                    if tau[i].abs() > l {
                        return Err(violation(LimitKind::Torque, Some(i), smp.t, tau[i], l));
                    }
                }
            }
        }
        let v = &smp.tool.velocity;
        for (kind, value, limit) in [
            (LimitKind::ToolSpeed, v.linear.norm(), limits.max_tool_speed),
            (
                LimitKind::ToolAngularSpeed,
                v.angular.norm(),
                limits.max_tool_angular_speed,
            ),
            (
                LimitKind::ToolAcceleration,
                smp.tool.acceleration.linear.amax(),
                limits.max_tool_acceleration,
            ),
        ] {
            if let Some(l) = limit {
                if value > l {
                    return Err(violation(kind, None, smp.t, value, l));
                }
            }
        }
    }
    Ok(())
}

/// The static name of a limit kind, for [`Error::LimitViolation`].
fn kind_name(kind: LimitKind) -> &'static str {
    match kind {
        LimitKind::Velocity => "velocity",
        LimitKind::Acceleration => "acceleration",
        LimitKind::Jerk => "jerk",
        LimitKind::Torque => "torque",
        LimitKind::ToolSpeed => "tool speed",
        LimitKind::ToolAngularSpeed => "tool angular speed",
        LimitKind::ToolAcceleration => "tool acceleration",
        LimitKind::VelocityScaling => "velocity scaling",
        LimitKind::AccelerationScaling => "acceleration scaling",
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::geodesic::{solve_geodesic, BoundaryValueOptions};
    use crate::robot::builtin::rs06l;

    #[test]
    fn a_two_segment_grid_still_ends_at_rest() {
        let robot = rs06l();
        let metric = Metric::joint(6);
        let g = solve_geodesic(
            &robot,
            &metric,
            &[0.0; 6],
            &[0.5, 0.0, 0.0, 0.0, 0.0, 0.0],
            &BoundaryValueOptions::default(),
        )
        .unwrap();
        let limits = Limits {
            max_acceleration: vec![Some(1.0); 6],
            ..Limits::default()
        };
        let options = TimeOptimalOptions {
            segments: 2,
            ..Default::default()
        };
        let p = time_optimal_profile(&robot, &metric, &g, &limits, &options).unwrap();
        assert_eq!(p.x[0], 0.0);
        assert_eq!(p.x[2], 0.0);
        // Bang-bang over 0.5 rad at 1 rad/s^2: T = 2 sqrt(0.5 / 1).
        assert!((p.duration() - 2.0 * 0.5f64.sqrt()).abs() < 1e-6 * p.duration());
    }
}
