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
//! `x <= (v_i / q'_i)^2` falls, so the law slows down instead of failing.
//!
//! The grid is second order by default: the path acceleration varies linearly along each
//! segment with a slope from a solve on every other grid point, which keeps every constraint
//! linear in `(u_i, x_i)` (docs/time-optimal.md). With jerk limits the law is a double-S in
//! `s` whose bounds hold every limit along the whole path ([`JerkLimitedLaw`]): jerk-limited,
//! exact on paths with constant coefficients, not the jerk-limited optimum elsewhere.

mod constraints;
mod double_s;
mod jerk;
mod lp;
mod profile;
mod reachability;

pub use double_s::{AxisState, DoubleS};
pub use jerk::JerkLimitedLaw;
pub use profile::{Profile, ProfilePhase};

use crate::dynamics::{inverse_dynamics, require_inertials};
use crate::error::{Error, LimitsError};
use crate::geodesic::{Geodesic, Guards};
use crate::limits::{LimitKind, Limits};
use crate::linalg::JointVector;
use crate::metric::Metric;
use crate::robot::Robot;
use crate::trajectory::{assemble, PathInterpolant, PathPoint, SamplingOptions, Trajectory};
use constraints::{point_constraints, ConstraintLists, PathTable, PointConstraints};
use nalgebra::Vector3;

/// How the time-optimal law is computed.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct TimeOptimalOptions {
    /// Grid segments `N` on `s in [0, 1]` (uniform). The duration converges to the optimum
    /// from above as `N` grows: about as `1 / N` on a first-order grid, faster on the
    /// second-order one (docs/time-optimal.md): on the paper's move the default is 3e-4 above
    /// the extrapolated optimum. Default 256.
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
    /// Second-order grid: the path acceleration varies linearly along each segment, with a
    /// slope from a first solve on every other grid point, instead of being constant
    /// (docs/time-optimal.md). The duration then converges about as `1 / N^2`. Default true.
    pub second_order: bool,
}

impl Default for TimeOptimalOptions {
    fn default() -> Self {
        TimeOptimalOptions {
            segments: 256,
            gravity: Vector3::new(0.0, 0.0, -9.81),
            margin: 1e-6,
            second_order: true,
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
/// limit on every joint, mass properties for torque limits.
pub fn check_limits_for_time_optimal(robot: &Robot, limits: &Limits) -> Result<(), Error> {
    limits.validate(robot.dof())?;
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
    /// `2N + 1` points: grid point `i` at index `2i`, the midpoint of segment `i` at `2i + 1`.
    table: PathTable,
    /// Whether every constraint coefficient is nearly the same at every point (joint limits
    /// only, on a path with constant `q'` and zero `q''`, `q'''` to 1e-6 of `|q'|`, as a
    /// straight joint line is up to its integration's rounding): then the limits at the points
    /// hold between them too, and the jerk-limited law takes no margin (the sample check still
    /// applies).
    constant: bool,
}

impl PathConstraints {
    fn new(
        robot: &Robot,
        limits: &Limits,
        path: &PathInterpolant,
        options: &TimeOptimalOptions,
    ) -> Result<PathConstraints, Error> {
        PathConstraints::along(robot, limits, options.gravity, options.segments, &mut |s| {
            path.point(s)
        })
    }

    /// The constraints of a path on `n` uniform segments of `s in [0, 1]`, with its point at
    /// `s` from `point` (a path known pointwise, such as a motion program's stretch of moves
    /// and blends).
    pub(crate) fn along(
        robot: &Robot,
        limits: &Limits,
        gravity: Vector3<f64>,
        n: usize,
        point: &mut dyn FnMut(f64) -> Result<PathPoint, Error>,
    ) -> Result<PathConstraints, Error> {
        let h = 1.0 / n as f64;
        let s: Vec<f64> = (0..=n).map(|i| i as f64 * h).collect();
        let mut lists = ConstraintLists::default();
        let mut table = PathTable::default();
        let mut first: Option<JointVector> = None;
        let (mut scale, mut change) = (0.0f64, 0.0f64);
        for k in 0..=2 * n {
            let sk = if k == 2 * n { 1.0 } else { k as f64 * 0.5 * h };
            lists.bounds.clear();
            lists.speeds.clear();
            let p = point(sk)?;
            point_constraints(robot, limits, gravity, &p, &mut lists)?;
            if k == 0 {
                table.bounds.reserve((2 * n + 1) * lists.bounds.len());
                table.speeds.reserve(2 * n + 1);
            }
            table.push(&lists);
            if limits.has_jerk() {
                table.push_jerks(limits, &p);
            }
            let v0 = *first.get_or_insert(p.v);
            scale = scale.max(p.v.max_abs());
            change = change
                .max(p.v.sub(&v0).max_abs())
                .max(p.a.max_abs())
                .max(p.j.max_abs());
        }
        let joint_only = !limits.has_torque()
            && limits.max_tool_speed.is_none()
            && limits.max_tool_angular_speed.is_none()
            && limits.max_tool_acceleration.is_none();
        let constant = joint_only && change <= 1e-6 * scale;
        Ok(PathConstraints {
            s,
            h,
            table,
            constant,
        })
    }

    fn point(&self, k: usize) -> PointConstraints<'_> {
        self.table.point(k)
    }

    /// Segment `i` of the grid with every `stride`-th point (segments of length `stride h`):
    /// the constraints at its start, middle and end.
    fn segment(&self, stride: usize, i: usize) -> [PointConstraints<'_>; 3] {
        let k = 2 * stride * i;
        [
            self.point(k),
            self.point(k + stride),
            self.point(k + 2 * stride),
        ]
    }

    /// The speed bounds at the start and middle of segment `i` of the `stride` grid.
    fn x_max(&self, stride: usize, i: usize, margin: f64) -> [f64; 2] {
        let k = 2 * stride * i;
        [
            self.point(k).x_max(margin),
            self.point(k + stride).x_max(margin),
        ]
    }

    /// Room for the stages of a solve on this grid.
    fn stages(&self) -> reachability::Stages {
        let n = self.s.len() - 1;
        reachability::Stages::with_capacity(n, 6 * self.table.table.len() + 4)
    }

    /// Reachability analysis on the grid of every `stride`-th point with the limits
    /// tightened by `margin` and the slopes `slope` (one per segment of that grid), in the
    /// memory of `stages`.
    fn solve(
        &self,
        stride: usize,
        slope: &[f64],
        margin: f64,
        stages: &mut reachability::Stages,
    ) -> Result<reachability::GridSolution, usize> {
        let h = stride as f64 * self.h;
        reachability::solve(slope.len(), h, stages, |i, out| {
            out.push(
                self.segment(stride, i),
                h,
                margin,
                self.x_max(stride, i, margin),
                slope[i],
            );
        })
    }

    /// The limit binding on each segment of a solution on the `stride` grid.
    fn binding(
        &self,
        stride: usize,
        solution: &reachability::GridSolution,
        slope: &[f64],
    ) -> Vec<(LimitKind, Option<usize>)> {
        let h = stride as f64 * self.h;
        (0..slope.len())
            .map(|i| {
                let [p0, _, p1] = self.segment(stride, i);
                let (u, x0, x1) = (solution.u[i], solution.x[i], solution.x[i + 1]);
                let du = 0.5 * slope[i] * h;
                let (r0, s0) = p0.binding(u - du, x0);
                let (r1, s1) = p1.binding(u + du, x1);
                if r0 >= r1 {
                    s0
                } else {
                    s1
                }
            })
            .collect()
    }

    /// The slopes `du/ds` for the segments of this grid from a solve on the grid of every
    /// other point. Inside a run of that grid's segments with the same binding limit where
    /// `u` is smooth (its two one-sided differences agree to half their size), the central
    /// difference of `u`; at the ends of a run, that of the neighbour inside it; 0 elsewhere
    /// (where the binding limit switches, `u` has a kink or a step, and a slope taken across
    /// it would be of order `u / h`) and where the coarse solve fails.
    fn slopes(&self, margin: f64, stages: &mut reachability::Stages) -> Vec<f64> {
        let n = self.s.len() - 1;
        let mut slope = vec![0.0; n];
        if n < 8 || n % 2 != 0 {
            return slope;
        }
        let nc = n / 2;
        let Ok(coarse) = self.solve(2, &vec![0.0; nc], margin, stages) else {
            return slope;
        };
        let binding = self.binding(2, &coarse, &vec![0.0; nc]);
        let hc = 2.0 * self.h;
        let u = &coarse.u;
        let smooth: Vec<Option<f64>> = (0..nc)
            .map(|k| {
                if k == 0 || k + 1 == nc {
                    return None;
                }
                if binding[k - 1] != binding[k] || binding[k + 1] != binding[k] {
                    return None;
                }
                let (back, ahead) = (u[k] - u[k - 1], u[k + 1] - u[k]);
                let central = (u[k + 1] - u[k - 1]) / (2.0 * hc);
                ((ahead - back).abs() <= 0.5 * (ahead.abs() + back.abs()) && central.is_finite())
                    .then_some(central)
            })
            .collect();
        for k in 0..nc {
            let inside = |j: Option<usize>| {
                j.filter(|&j| j < nc && binding[j] == binding[k])
                    .and_then(|j| smooth[j])
            };
            let sigma = smooth[k]
                .or_else(|| inside(k.checked_sub(1)))
                .or_else(|| inside(Some(k + 1)))
                .unwrap_or(0.0);
            slope[2 * k] = sigma;
            slope[2 * k + 1] = sigma;
        }
        slope
    }

    /// Reachability analysis with the limits tightened by `margin`; with `second_order`, the
    /// path acceleration varies linearly along each segment with the slopes of
    /// [`PathConstraints::slopes`].
    pub(crate) fn profile(
        &self,
        robot: &Robot,
        margin: f64,
        second_order: bool,
    ) -> Result<Profile, Error> {
        if !self.table.jerk_sources.is_empty() {
            return self.jerk_profile(robot, margin);
        }
        let n = self.s.len() - 1;
        let mut stages = self.stages();
        let mut slope = if second_order {
            self.slopes(margin, &mut stages)
        } else {
            vec![0.0; n]
        };
        let mut result = self.solve(1, &slope, margin, &mut stages);
        if let Ok(solution) = &result {
            // A segment whose x would dip to 0 inside (the motion would stop there) keeps a
            // constant path acceleration instead.
            let mut changed = false;
            for i in 0..n {
                if slope[i] != 0.0 && !positive_inside(self.h, solution, i, slope[i]) {
                    slope[i] = 0.0;
                    changed = true;
                }
            }
            if changed {
                result = self.solve(1, &slope, margin, &mut stages);
            }
        }
        if result.is_err() && slope.iter().any(|&k| k != 0.0) {
            slope = vec![0.0; n];
            result = self.solve(1, &slope, margin, &mut stages);
        }
        let solution = result.map_err(|failed| {
            let stage = |i: usize, out: &mut reachability::Stages| {
                out.push(
                    self.segment(1, i),
                    self.h,
                    margin,
                    self.x_max(1, i, margin),
                    0.0,
                );
            };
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
                self.segment(1, i),
                self.h,
                margin,
                self.x_max(1, i, margin),
                next,
            )
        })?;
        let binding = self.binding(1, &solution, &slope);
        Profile::new(
            self.s.clone(),
            solution.x,
            solution.u,
            binding,
            margin,
            slope,
        )
        .map_err(|i| Error::InfeasibleLimits {
            kind: LimitKind::Velocity,
            joint: None,
            name: "the path".into(),
            s: self.s[i],
            value: 0.0,
            limit: 0.0,
        })
    }
}

impl PathConstraints {
    /// The jerk-limited law ([`jerk::jerk_limited_law`]) with the limits tightened by `margin`
    /// (none on a path with constant coefficients), as a profile on this grid.
    fn jerk_profile(&self, robot: &Robot, margin: f64) -> Result<Profile, Error> {
        let margin = if self.constant { 0.0 } else { margin };
        let law = jerk::jerk_limited_law(&self.table, margin).ok_or_else(|| {
            // Infeasible at rest: the second-order analysis names the limit and the place.
            match self.profile_without_jerk(robot, margin) {
                Err(e) => e,
                Ok(_) => Error::InfeasibleLimits {
                    kind: LimitKind::Jerk,
                    joint: None,
                    name: "the path".into(),
                    s: 0.0,
                    value: 0.0,
                    limit: 0.0,
                },
            }
        })?;
        Ok(Profile::from_jerk_limited(self.s.clone(), law, margin))
    }

    /// The second-order law on the same points, ignoring jerk.
    fn profile_without_jerk(&self, robot: &Robot, margin: f64) -> Result<Profile, Error> {
        let table = PathTable {
            jerks: Vec::new(),
            jerk_sources: Vec::new(),
            ..self.table.clone()
        };
        PathConstraints {
            s: self.s.clone(),
            h: self.h,
            table,
            constant: self.constant,
        }
        .profile(robot, margin, true)
    }
}

/// Whether `x = s_d^2` stays positive inside segment `i` of length `h` with slope `k`:
/// `x(theta) = x_i + 2 h u_i theta + k h^2 (theta^2 - theta)` (see
/// [`reachability::segment_motion`]), at its minimum and at both ends, where it may be 0
/// only at rest with the path acceleration pointing inwards (`s_dd > 0` at a start, `< 0` at
/// an end).
fn positive_inside(h: f64, solution: &reachability::GridSolution, i: usize, k: f64) -> bool {
    let (x0, x1, u) = (solution.x[i], solution.x[i + 1], solution.u[i]);
    let starts = x0 > 0.0 || (x0 == 0.0 && u - 0.5 * k * h > 0.0);
    let stops = x1 > 0.0 || (x1 == 0.0 && u + 0.5 * k * h < 0.0);
    if !(starts && stops) {
        return false;
    }
    // x is convex in theta for k > 0, with its minimum at theta = 1/2 - u / (k h); concave
    // otherwise, with its minimum at an end.
    let theta = 0.5 - u / (k * h);
    if k < 0.0 || theta <= 0.0 || theta >= 1.0 {
        return true;
    }
    let (_, dx) = reachability::segment_motion(h, k, theta);
    x0 + 2.0 * h * u * theta + dx > 0.0
}

/// The time-optimal profile of `geodesic` under `limits`, with the limits tightened by
/// `options.margin` (no check of the samples; [`time_optimal_trajectory`] adds it).
///
/// Errors: invalid limits or options, a joint with neither an acceleration nor a torque limit
/// ([`LimitsError::NoAccelerationOrTorque`]), and [`Error::InfeasibleLimits`] where no motion meets the limits (naming the limit, the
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
    PathConstraints::new(robot, limits, &path, options)?.profile(
        robot,
        options.margin,
        options.second_order,
    )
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
        let profile = constraints.profile(robot, margin, options.second_order)?;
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
/// speed and per-axis linear acceleration), each up to a relative `1e-12` of rounding. The
/// first violation in time is an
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
                    if value.abs() > l * ROUNDING {
                        return Err(violation(kind, Some(i), smp.t, value, l));
                    }
                }
            }
        }
        if limits.has_torque() {
            let tau = inverse_dynamics(robot, &smp.q, &smp.qd, &smp.qdd, gravity)?;
            for i in 0..n {
                if let Some(l) = limits.torque(i) {
                    if tau[i].abs() > l * ROUNDING {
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
                if value > l * ROUNDING {
                    return Err(violation(kind, None, smp.t, value, l));
                }
            }
        }
    }
    Ok(())
}

/// What a sample may exceed a limit by, relatively: rounding of a motion that runs exactly at
/// the limit (a law without margin, [`PathConstraints::constant`]).
const ROUNDING: f64 = 1.0 + 1e-12;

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
