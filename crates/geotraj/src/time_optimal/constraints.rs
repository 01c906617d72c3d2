//! The limits at one point of the path as constraints on `(u, x) = (s_dd, s_d^2)`.
//!
//! Along `q(s)` with `q' = dq/ds`, `q'' = d2q/ds2` (Bobrow, Dubowsky and Gibson 1985; Shin and
//! McKay 1985; Pham 2018, section II):
//! - joint velocity `qd = q' s_d`: `x <= (v_i / |q'_i|)^2`;
//! - tool speed `|J_v q'| s_d <= v_tool` and angular speed `|J_w q'| s_d <= w_tool`:
//!   `x <= (v_tool / |J_v q'|)^2`;
//! - joint acceleration `qdd = q' u + q'' x`: `-a_i <= q'_i u + q''_i x <= a_i`;
//! - torque `tau = M q' u + (M q'' + C(q, q') q') x + g(q)`, linear in `(u, x)` because `C qd`
//!   is quadratic in `qd`: with `ID(q, qd, qdd)` the inverse dynamics, the coefficients are
//!   `c = ID(q, 0, 0) = g`, `a = ID(q, 0, q') - g`, `b = ID(q, q', q'') - g`;
//! - tool linear acceleration `J_v q' u + (J_v q'' + Jdot_v q') x`, per world axis.

use crate::dynamics::inverse_dynamics;
use crate::error::Error;
use crate::limits::{LimitKind, Limits};
use crate::linalg::JointVector;
use crate::robot::Robot;
use crate::trajectory::PathPoint;
use nalgebra::Vector3;

/// Which limit a constraint comes from: its kind and joint (0-based; `None` for the tool).
pub(crate) type Source = (LimitKind, Option<usize>);

/// `|a u + b x + c| <= limit * (1 - margin)` at one point.
#[derive(Clone, Copy, Debug)]
pub(crate) struct Bound {
    pub a: f64,
    pub b: f64,
    pub c: f64,
    /// The limit itself, without margin.
    pub limit: f64,
    pub source: Source,
}

/// `k s_d <= limit * (1 - margin)`, `k >= 0`: a speed limit, `x <= (limit / k)^2`.
#[derive(Clone, Copy, Debug)]
pub(crate) struct SpeedBound {
    pub k: f64,
    pub limit: f64,
    pub source: Source,
}

/// `|a u + b x + c| <= 1 - margin` at one point: a [`Bound`] divided by its limit.
#[derive(Clone, Copy, Debug)]
pub(crate) struct Scaled {
    pub a: f64,
    pub b: f64,
    pub c: f64,
}

/// Every limit at one point of the path, compactly: the bounds divided by their limits, in
/// the order of `table` (the limits and sources, the same at every point), and the speed
/// limits as one bound `x <= x_max` with the source of the tightest.
#[derive(Clone, Copy, Debug)]
pub(crate) struct PointConstraints<'a> {
    pub bounds: &'a [Scaled],
    pub table: &'a [(f64, Source)],
    /// `min (limit / k)^2` over the speed limits, without margin (infinite without one).
    pub x_max: f64,
    pub speed_source: Source,
}

impl PointConstraints<'_> {
    /// The largest `x` the speed limits allow, with the margin.
    pub fn x_max(&self, margin: f64) -> f64 {
        (1.0 - margin) * (1.0 - margin) * self.x_max
    }

    /// The largest ratio of a quantity to its limit at `(u, x)`, and its source: the limit
    /// that binds there.
    pub fn binding(&self, u: f64, x: f64) -> (f64, Source) {
        let mut best = (0.0, (LimitKind::Velocity, None));
        if self.x_max.is_finite() {
            best = ((x.max(0.0) / self.x_max).sqrt(), self.speed_source);
        }
        for (b, (_, source)) in self.bounds.iter().zip(self.table) {
            let r = (b.a * u + b.b * x + b.c).abs();
            if r > best.0 {
                best = (r, *source);
            }
        }
        best
    }
}

/// The constraints of every point of a path, [`PointConstraints`] one after the other.
#[derive(Clone, Debug, Default)]
pub(crate) struct PathTable {
    pub bounds: Vec<Scaled>,
    pub table: Vec<(f64, Source)>,
    pub speeds: Vec<(f64, Source)>,
    /// Per point, per joint with a jerk limit `j_i`: `(|q'_i|, |q''_i|, |q'''_i|) / j_i`.
    pub jerks: Vec<[f64; 3]>,
    /// The joints of `jerks`' entries, the same at every point.
    pub jerk_sources: Vec<Source>,
}

impl PathTable {
    /// Appends one point's constraints (`lists`, from [`point_constraints`]).
    pub fn push(&mut self, lists: &ConstraintLists) {
        if self.table.is_empty() {
            self.table = lists.bounds.iter().map(|b| (b.limit, b.source)).collect();
        }
        self.bounds.extend(lists.bounds.iter().map(|b| Scaled {
            a: b.a / b.limit,
            b: b.b / b.limit,
            c: b.c / b.limit,
        }));
        let speed = lists
            .speeds
            .iter()
            .filter(|sb| sb.k > 0.0)
            .map(|sb| ((sb.limit / sb.k).powi(2), sb.source))
            .fold((f64::INFINITY, (LimitKind::Velocity, None)), |a, b| {
                if b.0 < a.0 {
                    b
                } else {
                    a
                }
            });
        self.speeds.push(speed);
    }

    /// Appends one point's jerk rows for the joints with a jerk limit in `limits`.
    pub fn push_jerks(&mut self, limits: &Limits, p: &PathPoint) {
        let first = self.jerks.is_empty();
        for i in 0..p.v.len() {
            if let Some(j) = limits.jerk(i) {
                self.jerks
                    .push([p.v[i].abs() / j, p.a[i].abs() / j, p.j[i].abs() / j]);
                if first {
                    self.jerk_sources.push((LimitKind::Jerk, Some(i)));
                }
            }
        }
    }

    /// Point `k`.
    pub fn point(&self, k: usize) -> PointConstraints<'_> {
        let m = self.table.len();
        PointConstraints {
            bounds: &self.bounds[k * m..(k + 1) * m],
            table: &self.table,
            x_max: self.speeds[k].0,
            speed_source: self.speeds[k].1,
        }
    }
}

/// Where [`point_constraints`] writes: the bounds and speed bounds of every point, each point
/// with the same number of each (they depend on the limits only).
#[derive(Clone, Debug, Default)]
pub(crate) struct ConstraintLists {
    pub bounds: Vec<Bound>,
    pub speeds: Vec<SpeedBound>,
}

/// Evaluates every limit of `limits` at the path point `p` (torques under `gravity`), appending
/// to `out`.
pub(crate) fn point_constraints(
    robot: &Robot,
    limits: &Limits,
    gravity: Vector3<f64>,
    p: &PathPoint,
    out: &mut ConstraintLists,
) -> Result<(), Error> {
    let n = robot.dof();
    for i in 0..n {
        if let Some(v) = limits.velocity(i) {
            out.speeds.push(SpeedBound {
                k: p.v[i].abs(),
                limit: v,
                source: (LimitKind::Velocity, Some(i)),
            });
        }
        if let Some(a) = limits.acceleration(i) {
            out.bounds.push(Bound {
                a: p.v[i],
                b: p.a[i],
                c: 0.0,
                limit: a,
                source: (LimitKind::Acceleration, Some(i)),
            });
        }
    }
    if limits.has_torque() {
        let zero = JointVector::zeros(n);
        let g = inverse_dynamics(robot, &p.q, &zero, &zero, gravity)?;
        let a = inverse_dynamics(robot, &p.q, &zero, &p.v, gravity)?;
        let b = inverse_dynamics(robot, &p.q, &p.v, &p.a, gravity)?;
        for i in 0..n {
            if let Some(t) = limits.torque(i) {
                out.bounds.push(Bound {
                    a: a[i] - g[i],
                    b: b[i] - g[i],
                    c: g[i],
                    limit: t,
                    source: (LimitKind::Torque, Some(i)),
                });
            }
        }
    }
    let tool = &p.tool;
    if let Some(v) = limits.max_tool_speed {
        out.speeds.push(SpeedBound {
            k: tool.velocity.linear.norm(),
            limit: v,
            source: (LimitKind::ToolSpeed, None),
        });
    }
    if let Some(w) = limits.max_tool_angular_speed {
        out.speeds.push(SpeedBound {
            k: tool.velocity.angular.norm(),
            limit: w,
            source: (LimitKind::ToolAngularSpeed, None),
        });
    }
    if let Some(acc) = limits.max_tool_acceleration {
        for k in 0..3 {
            out.bounds.push(Bound {
                a: tool.velocity.linear[k],
                b: tool.acceleration.linear[k],
                c: 0.0,
                limit: acc,
                source: (LimitKind::ToolAcceleration, None),
            });
        }
    }
    Ok(())
}
