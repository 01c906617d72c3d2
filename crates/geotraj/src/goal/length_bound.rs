//! A lower bound on the length of every path between two configurations in a metric
//! `G = sum_k w_k J^T W_k J + sum_k w_k K_k` (pose terms plus constant joint terms; a kinetic
//! term is left out, which keeps the bound valid).
//!
//! The squared speed splits as `v^T G v = a(s)^2 + b(s)^2` with `a^2` the pose part and `b^2` the
//! joint part, so by Minkowski's inequality
//! `L = int sqrt(a^2 + b^2) ds >= sqrt((int a)^2 + (int b)^2)`. The pose part of a path is the
//! length of the tool's path in `R^3 x SO(3)` with the metric `wl |dp|^2 + wa |w|^2`, at least
//! the distance `sqrt(wl |p1 - p0|^2 + wa theta^2)` (`theta` the angle of `R1 R0^T`: straight
//! line times rotation about a fixed axis is the geodesic of that product metric); the joint
//! part is at least the straight-line length `sqrt((q1 - q0)^T K (q1 - q0))`. So
//! `L >= sqrt(wl |dp|^2 + wa theta^2 + dq^T K dq)`, with equality for the pose-metric geodesic
//! of a regular 6-joint move (docs/design.md section 4) and for the joint metric.

use crate::kinematics::forward_kinematics;
use crate::metric::{Metric, MetricTerm};
use crate::robot::Robot;
use crate::trajectory::rotation_angle;
use nalgebra::IsometryMatrix3;

/// Position distance (m) and rotation angle (rad, in `[0, pi]`) between two poses.
pub fn pose_distance(a: &IsometryMatrix3<f64>, b: &IsometryMatrix3<f64>) -> (f64, f64) {
    let dp = (b.translation.vector - a.translation.vector).norm();
    let angle = rotation_angle(&(b.rotation * a.rotation.inverse()));
    (dp, angle)
}

/// `sqrt(wl |p1 - p0|^2 + wa theta^2 + (q1 - q0)^T K (q1 - q0))`: no path from `q0` to `q1` is
/// shorter in `metric` (see the module docs of `goal::length_bound`). `wl = sum w / L^2` and `wa = 2 sum w`
/// over the pose terms, `K = sum w K_k` over the joint terms.
///
/// # Panics
/// If `q0` or `q1` do not have `robot.dof()` entries, or a joint term has another length.
pub fn length_lower_bound(robot: &Robot, metric: &Metric, q0: &[f64], q1: &[f64]) -> f64 {
    let (mut linear, mut angular) = (0.0, 0.0);
    let mut joint = 0.0;
    for t in metric.terms() {
        match &t.term {
            MetricTerm::Pose(p) => {
                linear += t.weight * p.linear_weight();
                angular += t.weight * p.angular_weight();
            }
            MetricTerm::Joint(k) => {
                joint += t.weight
                    * (0..robot.dof())
                        .map(|i| k.weights[i] * (q1[i] - q0[i]).powi(2))
                        .sum::<f64>();
            }
            // A kinetic term only adds a non-negative part to the squared speed: leaving it
            // out keeps the bound valid (and weaker).
            MetricTerm::Kinetic => {}
        }
    }
    let pose = if linear > 0.0 || angular > 0.0 {
        let (dp, angle) = pose_distance(
            &forward_kinematics(robot, q0),
            &forward_kinematics(robot, q1),
        );
        linear * dp * dp + angular * angle * angle
    } else {
        0.0
    };
    (pose + joint).sqrt()
}
