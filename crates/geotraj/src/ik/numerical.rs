//! Numerical inverse kinematics for any chain: damped least squares with Levenberg-Marquardt
//! damping control on the 6-vector pose error (Wampler 1986; Nakamura and Hanafusa 1986;
//! Buss, *Introduction to Inverse Kinematics with Jacobian Transpose, Pseudoinverse and Damped
//! Least Squares methods*, 2004, section 5).
//!
//! Error `e = [p_goal - p(q); log(R_goal R(q)^T)]` (world frame; `log` the rotation vector),
//! geometric Jacobian `J` (world frame, linear part at the tool origin, so `e` changes by
//! `-J dq` to first order). Step `dq = J^T (J J^T + lambda I_6)^-1 e`: for a redundant chain
//! (7 joints) the damped minimal-norm step. Joint limits: a joint the step would push through
//! a limit is stopped at it and the step recomputed for the other joints (clamping loop), so
//! every iterate is inside the limits; a revolute joint whose step leaves its limits but whose
//! `2 pi` equivalent is inside them takes that equivalent instead (the same pose: without this
//! the box `[-pi, pi]` would trap the iteration at its faces). A step is accepted when it lowers `|e|`, and then `lambda` shrinks; otherwise
//! `lambda` grows and the step is retried (each try counts as an iteration).

use crate::error::ik::require_positive;
use crate::error::IkError;
use crate::kinematics::{chain_frames, jacobian};
use crate::linalg::{Cholesky, JointMatrix, JointVector};
use crate::robot::{Joint, JointKind, Robot};
use nalgebra::{IsometryMatrix3, Matrix3, Vector3};
use std::f64::consts::TAU;

/// Parameters of [`numerical_ik`].
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct NumericalIkOptions {
    /// Converged when the tool position is this close to the goal (m). Default 1e-10.
    pub position_tolerance: f64,
    /// ... and the rotation angle to the goal orientation is below this (rad). Default 1e-10.
    pub angle_tolerance: f64,
    /// Largest number of iterations (accepted or rejected steps). Default 200.
    pub max_iterations: usize,
    /// Initial damping `lambda` (m^2 for position rows, dimensionless for rotation rows; they
    /// share one value). Default 1e-3.
    pub initial_damping: f64,
}

impl Default for NumericalIkOptions {
    fn default() -> Self {
        NumericalIkOptions {
            position_tolerance: 1e-10,
            angle_tolerance: 1e-10,
            max_iterations: 200,
            initial_damping: 1e-3,
        }
    }
}

/// A converged numerical solution.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct NumericalIkSolution {
    /// The configuration (inside the joint limits).
    pub q: JointVector,
    /// Iterations used.
    pub iterations: usize,
    /// Final tool-position error (m).
    pub position_error: f64,
    /// Final tool-orientation error (rad).
    pub angle_error: f64,
}

/// The rotation vector `log(R)` (axis times angle, angle in `[0, pi]`), accurate at every angle:
/// the angle is `atan2(|v|, (tr R - 1) / 2)` with `v` the axial vector of `(R - R^T) / 2`; near
/// `pi` the axis comes from the symmetric part `(R + R^T)/2 - cos(angle) I = (1 - cos) n n^T`.
pub fn rotation_log(r: &Matrix3<f64>) -> Vector3<f64> {
    let v = Vector3::new(
        r[(2, 1)] - r[(1, 2)],
        r[(0, 2)] - r[(2, 0)],
        r[(1, 0)] - r[(0, 1)],
    ) * 0.5;
    let sin = v.norm();
    let cos = 0.5 * (r.trace() - 1.0);
    let angle = sin.atan2(cos);
    if angle < 1e-6 {
        // angle / sin(angle) = 1 + angle^2 / 6 + ...
        return v * (1.0 + angle * angle / 6.0);
    }
    if angle < std::f64::consts::PI - 1e-3 {
        return v * (angle / sin);
    }
    let s = (r + r.transpose()) * 0.5 - Matrix3::identity() * cos;
    let k = (0..3)
        .max_by(|&a, &b| s[(a, a)].total_cmp(&s[(b, b)]))
        .unwrap_or(0);
    let mut n = s.column(k).into_owned();
    let norm = n.norm();
    if norm == 0.0 {
        return Vector3::zeros();
    }
    n /= norm;
    if n.dot(&v) < 0.0 {
        n = -n;
    }
    n * angle
}

/// `value` itself when inside the joint's limits; otherwise, for a revolute joint, its `2 pi`
/// equivalent inside the limits nearest to it, if any (the same pose); otherwise `None`.
fn into_limits(joint: &Joint, value: f64) -> Option<f64> {
    let l = &joint.limits;
    if l.contains(value) {
        return Some(value);
    }
    if joint.kind != JointKind::Revolute {
        return None;
    }
    let turns = if value > l.upper {
        -((value - l.upper) / TAU).ceil()
    } else {
        ((l.lower - value) / TAU).ceil()
    };
    let shifted = value + TAU * turns;
    l.contains(shifted).then_some(shifted)
}

/// The damped least-squares step `dq = J^T (J J^T + lambda I)^-1 e` with the joints it would
/// push through a limit clamped at that limit and taken out of `J` (their motion subtracted
/// from `e`), repeated until no free joint crosses a limit (the clamping loop of Baerlocher and
/// Boulic, *An inverse kinematics architecture enforcing an arbitrary number of strict priority
/// levels*, 2004). `None` when the damped matrix is not positive definite (non-finite input).
fn clamped_step(
    robot: &Robot,
    q: &JointVector,
    row: &impl Fn(usize, usize) -> f64,
    e: &[f64; 6],
    lambda: f64,
) -> Option<JointVector> {
    let n = q.len();
    let mut free = [true; crate::linalg::MAX_JOINTS];
    let mut step = JointVector::zeros(n);
    for _ in 0..=n {
        let mut residual = *e;
        for c in (0..n).filter(|&c| !free[c]) {
            for (r, value) in residual.iter_mut().enumerate() {
                *value -= row(r, c) * step[c];
            }
        }
        let mut a = JointMatrix::from_fn(6, |r, s| {
            (0..n)
                .filter(|&c| free[c])
                .map(|c| row(r, c) * row(s, c))
                .sum()
        });
        for k in 0..6 {
            a.add_to(k, k, lambda);
        }
        let y = Cholesky::new(&a)
            .ok()?
            .solve(&JointVector::from_slice(&residual).expect("6 <= MAX_JOINTS"));
        let mut clamped_any = false;
        for (c, joint) in robot.joints().iter().enumerate() {
            if !free[c] {
                continue;
            }
            step[c] = (0..6).map(|r| row(r, c) * y[r]).sum();
            let target = q[c] + step[c];
            if into_limits(joint, target).is_none() {
                let limited = target.clamp(joint.limits.lower, joint.limits.upper);
                free[c] = false;
                step[c] = limited - q[c];
                clamped_any = true;
            }
        }
        if !clamped_any {
            break;
        }
    }
    Some(step)
}

/// Pose error `(p_goal - p, log(R_goal R^T))`.
fn pose_error(
    goal: &IsometryMatrix3<f64>,
    tool: &IsometryMatrix3<f64>,
) -> (Vector3<f64>, Vector3<f64>) {
    let dp = goal.translation.vector - tool.translation.vector;
    let dr = rotation_log((goal.rotation * tool.rotation.inverse()).matrix());
    (dp, dr)
}

/// Solves `FK(q) = pose` for any chain from the configuration `seed` (moved into the joint limits
/// first: by a `2 pi` turn where that suffices, else clamped), by damped least squares (see the [module docs](self)).
///
/// Errors: [`IkError::Input`] for a seed of the wrong length or with a non-finite value,
/// [`IkError::InvalidParameter`] for a bad option, [`IkError::InvalidPose`] for a non-finite
/// goal, [`IkError::NoConvergence`] with the best residual when the tolerances are not met
/// within `max_iterations` (a goal out of reach, out of the limits, or a seed in the basin of a
/// local minimum).
pub fn numerical_ik(
    robot: &Robot,
    pose: &IsometryMatrix3<f64>,
    seed: &[f64],
    options: &NumericalIkOptions,
) -> Result<NumericalIkSolution, IkError> {
    require_positive("position_tolerance", options.position_tolerance)?;
    require_positive("angle_tolerance", options.angle_tolerance)?;
    require_positive("initial_damping", options.initial_damping)?;
    if !(pose.translation.vector.iter().all(|x| x.is_finite())
        && pose.rotation.matrix().iter().all(|x| x.is_finite()))
    {
        return Err(IkError::InvalidPose {
            reason: "it has a NaN or infinite entry".into(),
        });
    }
    let mut q = robot.check_joint_values("seed", seed)?;
    let n = q.len();
    for (value, joint) in q.iter_mut().zip(robot.joints()) {
        *value = into_limits(joint, *value)
            .unwrap_or_else(|| value.clamp(joint.limits.lower, joint.limits.upper));
    }
    let mut frames = chain_frames(robot, &q);
    let (mut dp, mut dr) = pose_error(pose, &frames.tool);
    let mut cost = dp.norm_squared() + dr.norm_squared();
    let mut lambda = options.initial_damping;
    let converged = |dp: &Vector3<f64>, dr: &Vector3<f64>| {
        dp.norm() <= options.position_tolerance && dr.norm() <= options.angle_tolerance
    };
    let mut iterations = 0;
    while !converged(&dp, &dr) {
        if iterations == options.max_iterations {
            return Err(IkError::NoConvergence {
                iterations,
                position_error: dp.norm(),
                angle_error: dr.norm(),
                position_tolerance: options.position_tolerance,
                angle_tolerance: options.angle_tolerance,
            });
        }
        iterations += 1;
        let jac = jacobian(&frames);
        let row = |r: usize, c: usize| {
            if r < 3 {
                jac.linear[c][r]
            } else {
                jac.angular[c][r - 3]
            }
        };
        let Some(step) = clamped_step(
            robot,
            &q,
            &row,
            &[dp.x, dp.y, dp.z, dr.x, dr.y, dr.z],
            lambda,
        ) else {
            lambda *= 10.0;
            continue;
        };
        let trial = JointVector::from_fn(n, |c| {
            let joint = &robot.joints()[c];
            let value = q[c] + step[c];
            into_limits(joint, value)
                .unwrap_or_else(|| value.clamp(joint.limits.lower, joint.limits.upper))
        });
        let trial_frames = chain_frames(robot, &trial);
        let (tp, tr) = pose_error(pose, &trial_frames.tool);
        let trial_cost = tp.norm_squared() + tr.norm_squared();
        if trial_cost < cost {
            (q, frames, dp, dr, cost) = (trial, trial_frames, tp, tr, trial_cost);
            lambda = (lambda * 0.3).max(1e-12);
        } else {
            lambda = (lambda * 4.0).min(1e12);
            if lambda >= 1e12 {
                // No descent even for a tiny gradient step: a local minimum (or the limits).
                return Err(IkError::NoConvergence {
                    iterations,
                    position_error: dp.norm(),
                    angle_error: dr.norm(),
                    position_tolerance: options.position_tolerance,
                    angle_tolerance: options.angle_tolerance,
                });
            }
        }
    }
    Ok(NumericalIkSolution {
        q,
        iterations,
        position_error: dp.norm(),
        angle_error: dr.norm(),
    })
}

#[cfg(test)]
mod tests {
    use super::*;
    use nalgebra::{Rotation3, Unit};
    use rand::rngs::StdRng;
    use rand::{RngExt, SeedableRng};

    #[test]
    fn rotation_log_inverts_the_exponential_at_every_angle() {
        let mut rng = StdRng::seed_from_u64(7);
        for k in 0..400 {
            let axis = Unit::new_normalize(Vector3::new(
                rng.random_range(-1.0..1.0),
                rng.random_range(-1.0..1.0),
                rng.random_range(-1.0..1.0),
            ));
            let angle = match k % 4 {
                0 => rng.random_range(0.0..1e-7),
                1 => std::f64::consts::PI - rng.random_range(0.0..1e-4),
                _ => rng.random_range(0.0..std::f64::consts::PI),
            };
            let r = Rotation3::from_axis_angle(&axis, angle);
            let log = rotation_log(r.matrix());
            assert!(
                (log - axis.into_inner() * angle).norm() < 1e-12,
                "{k}: {log} vs {angle}"
            );
        }
    }
}
