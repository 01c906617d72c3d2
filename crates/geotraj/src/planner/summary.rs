//! [`PlanSummary`]: the figures of a planned move that the command line's summary prints.

use super::auto::MetricChoice;
use super::plan::Plan;
use crate::geodesic::{joint_line_length, path_length, SolvedBy};
use crate::robot::Robot;
use crate::trajectory::{cartesian_deviation, peak_joint_values};

/// Segments of the joint-line length's quadrature (as the command line's summary).
const JOINT_LINE_SEGMENTS: usize = 64;

/// The summary figures of a [`Plan`], in SI units and the metric's units.
#[derive(Clone, Debug, PartialEq)]
pub struct PlanSummary {
    /// Length of the geodesic in its metric ([`path_length`]).
    pub length: f64,
    /// Relative spread of the metric speed along the geodesic (constant on an exact one).
    pub speed_spread: f64,
    /// Length of the joint-space straight line in the same metric ([`joint_line_length`]).
    pub joint_line_length: f64,
    /// `|q(T) - goal|_inf` at the last sample (rad).
    pub endpoint_error: f64,
    /// Largest distance of the tool from the straight segment between its end positions (m).
    pub line_distance: f64,
    /// Largest `|p(t) - p0 - s(t) (p1 - p0)|` (m).
    pub line_tracking: f64,
    /// Largest angle from the interpolated orientation (rad).
    pub orientation_error: f64,
    /// Largest `|qd|` over joints and samples (rad/s).
    pub peak_speed: f64,
    /// Largest `|qdd|` (rad/s^2).
    pub peak_acceleration: f64,
    /// Largest `|qddd|` (rad/s^3).
    pub peak_jerk: f64,
    /// `"shooting"`, `"collocation"` or `"closed form"`.
    pub solved_by: &'static str,
    /// Newton or collocation iterations.
    pub iterations: usize,
    /// Integrator steps (shooting) or the polynomial degree (collocation).
    pub steps: usize,
    /// Evaluations of the geodesic equation's right-hand side (shooting) or of the
    /// collocation residual.
    pub evaluations: usize,
    /// Wall time of the boundary-value solve (s).
    pub solve_time: f64,
    /// Wall time of the sampling (s).
    pub sample_time: f64,
    /// Number of samples.
    pub samples: usize,
    /// With [`super::PlanOptions::auto_metric`]: the metric chosen (the tool's distance from
    /// the line is [`PlanSummary::line_distance`]).
    pub metric_choice: Option<MetricChoice>,
}

impl PlanSummary {
    /// The summary of `plan`, a move of `robot`.
    pub fn of(robot: &Robot, plan: &Plan) -> PlanSummary {
        let trajectory = &plan.trajectory;
        let (length, speed_spread) = path_length(robot, &plan.metric, &plan.geodesic.path);
        let joint_line_length = joint_line_length(
            robot,
            &plan.metric,
            plan.start(),
            plan.goal(),
            JOINT_LINE_SEGMENTS,
        );
        let endpoint_error = trajectory
            .samples
            .last()
            .map_or(0.0, |s| s.q.sub(&plan.geodesic.goal).max_abs());
        let deviation = cartesian_deviation(trajectory);
        let peaks = peak_joint_values(trajectory);
        let report = plan.report();
        PlanSummary {
            length,
            speed_spread,
            joint_line_length,
            endpoint_error,
            line_distance: deviation.line_distance,
            line_tracking: deviation.line_tracking,
            orientation_error: deviation.orientation,
            peak_speed: peaks.velocity.0,
            peak_acceleration: peaks.acceleration.0,
            peak_jerk: peaks.jerk.0,
            solved_by: match report.method {
                SolvedBy::Shooting => "shooting",
                SolvedBy::Collocation { .. } => "collocation",
                SolvedBy::ClosedForm { .. } => "closed form",
            },
            iterations: report.iterations,
            steps: report.steps,
            evaluations: report.evaluations,
            solve_time: plan.solve_time.as_secs_f64(),
            sample_time: plan.sample_time.as_secs_f64(),
            samples: trajectory.samples.len(),
            metric_choice: plan.metric_choice,
        }
    }
}
