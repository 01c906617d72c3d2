//! Starting velocities for the boundary-value problem.

use crate::dynamics::mass_matrix;
use crate::kinematics::{chain_frames, jacobian};
use crate::linalg::{JointMatrix, JointVector};
use crate::metric::{geodesic_acceleration, metric_tensor, solve_metric, Metric, MetricTerm};
use crate::robot::Robot;

/// The closed-form start of docs/design.md section 4: the joint velocity that moves the tool along
/// the straight line with constant angular velocity,
/// `v0 = argmin |J v - xi|_W^2 + sum_k w_k |v - (q1 - q0)|_{G_k}^2` over the joint and kinetic
/// terms `G_k` (`K` or `M(q0)`) with the unit-path twist
/// `xi = [p1 - p0; log(R1 R0^T)]`, i.e. `v0 = G^{-1} (J^T W xi + sum w_k G_k (q1 - q0))`.
/// For a non-singular 6-joint arm and the pose metric this is exactly `J(q0)^{-1} xi`, the
/// geodesic's initial velocity. `None` when `G(q0)` is singular.
pub fn closed_form_initial_velocity(
    robot: &Robot,
    metric: &Metric,
    q0: &[f64],
    q1: &[f64],
) -> Option<JointVector> {
    let n = robot.dof();
    let f0 = chain_frames(robot, q0);
    let f1 = chain_frames(robot, q1);
    let dp = f1.tool_position() - f0.tool_position();
    let dr = (f1.tool.rotation * f0.tool.rotation.inverse()).scaled_axis();
    let jac = jacobian(&f0);
    let dq = JointVector::from_fn(n, |i| q1[i] - q0[i]);
    let mut rhs = JointVector::zeros(n);
    for t in metric.terms() {
        let part = match &t.term {
            MetricTerm::Pose(p) => {
                jac.weighted_transpose_mul(p.linear_weight(), &dp, p.angular_weight(), &dr)
            }
            MetricTerm::Joint(k) => JointMatrix::from_diagonal(&k.weights).mul_vector(&dq),
            MetricTerm::Kinetic => match mass_matrix(robot, q0) {
                Ok(m) => m.mul_vector(&dq),
                Err(_) => return None,
            },
        };
        rhs = rhs.add_scaled(t.weight, &part);
    }
    let g = metric_tensor(robot, metric, q0);
    let v = solve_metric(&g, &rhs, 0.0).ok().filter(|v| v.is_finite())?;
    if metric
        .terms()
        .iter()
        .any(|t| matches!(t.term, MetricTerm::Pose(_)))
    {
        return Some(v);
    }
    // No pose term: the joint line bends by about a/2 over the move, a = -G^{-1} b at the
    // midpoint; start with the velocity that cancels it to second order.
    let mid = JointVector::from_fn(n, |i| q0[i] + 0.5 * dq[i]);
    let a = geodesic_acceleration(robot, metric, &mid, &dq, 0.0).ok()?;
    Some(v.add_scaled(-0.5, &a)).filter(|v| v.is_finite())
}

/// The joint-space straight line `v0 = q1 - q0`: exact for the joint metric, the naive start
/// otherwise.
pub fn joint_line_velocity(q0: &[f64], q1: &[f64]) -> JointVector {
    JointVector::from_fn(q0.len(), |i| q1[i] - q0[i])
}
