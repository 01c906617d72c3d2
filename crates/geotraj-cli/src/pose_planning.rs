//! Planning to a pose goal: the library's branch selection, then sampling of the chosen
//! geodesic, and the table of branches.

use crate::error::CliError;
use crate::planning::{boundary_value_options, Planned};
use crate::summary::describe_metric;
use geotraj::geodesic::{BoundaryValueMethod, Guards, Integrator};
use geotraj::goal::{solve_to_pose, BranchOutcome, GoalOptions, MetricUsed, PoseGoalPlan};
use geotraj::metric::Metric;
use geotraj::trajectory::{sample_trajectory, SamplingOptions};
use geotraj::Robot;
use nalgebra::IsometryMatrix3;
use std::fmt::Write as _;
use std::time::Instant;

/// A request to plan from a configuration to a pose.
pub struct PoseGoalRequest<'a> {
    /// The robot.
    pub robot: &'a Robot,
    /// The metric.
    pub metric: &'a Metric,
    /// Start configuration.
    pub start: &'a [f64],
    /// Goal pose.
    pub pose: &'a IsometryMatrix3<f64>,
    /// Integrator.
    pub integrator: Integrator,
    /// Endpoint tolerance.
    pub tolerance: f64,
    /// Shooting, collocation or the library's choice.
    pub method: BoundaryValueMethod,
    /// Weight of the joint term of the regularized metric.
    pub lambda: f64,
    /// Solve every branch.
    pub all_branches: bool,
    /// Accept a goal on a singularity.
    pub allow_singular_goal: bool,
}

/// Selects the branch (no sampling).
pub fn select_branch(req: &PoseGoalRequest) -> Result<PoseGoalPlan, CliError> {
    req.robot.check_configuration("start", req.start)?;
    let options = GoalOptions {
        boundary_value: boundary_value_options(req.integrator, req.tolerance, req.method),
        regularization: Some(req.lambda),
        all_branches: req.all_branches,
        allow_singular_goal: req.allow_singular_goal,
        ..Default::default()
    };
    Ok(solve_to_pose(
        req.robot, req.metric, req.start, req.pose, &options,
    )?)
}

/// Selects the branch and samples the chosen geodesic.
pub fn plan_to_pose(
    req: &PoseGoalRequest,
    sampling: &SamplingOptions,
) -> Result<(Planned, PoseGoalPlan), CliError> {
    sampling.validate()?;
    let t0 = Instant::now();
    let plan = select_branch(req)?;
    let solve_time = t0.elapsed();
    let t1 = Instant::now();
    let trajectory = sample_trajectory(
        req.robot,
        plan.chosen_metric(),
        plan.geodesic(),
        sampling,
        &Guards::default(),
    )?;
    let sample_time = t1.elapsed();
    Ok((
        Planned {
            geodesic: plan.geodesic().clone(),
            trajectory,
            solve_time,
            sample_time,
        },
        plan,
    ))
}

fn metric_name(plan: &PoseGoalPlan, used: MetricUsed) -> String {
    match used {
        MetricUsed::Given => "given".into(),
        MetricUsed::Regularized => {
            format!("regularized ({})", describe_metric(plan.metric_of(used)))
        }
    }
}

/// One line on the choice, and with `table` the table of every branch: bound, metric, outcome,
/// length in the comparison metric, peak joint speed for `duration` s (uniform law).
pub fn branch_report(plan: &PoseGoalPlan, duration: f64, table: bool) -> String {
    let mut s = String::new();
    let solved = plan
        .branches
        .iter()
        .filter(|b| b.solved().is_some())
        .count();
    let skipped = plan
        .branches
        .iter()
        .filter(|b| matches!(b.outcome, BranchOutcome::Skipped))
        .count();
    let chosen = plan.chosen();
    let _ = writeln!(
        s,
        "goal branch         {} (shortest of {} inverse-kinematics solutions: {solved} solved, {} \
         failed, {skipped} skipped because their length bound exceeds a solved length); q = {:?}",
        chosen.candidate.label,
        plan.branches.len(),
        plan.branches.len() - solved - skipped,
        chosen.candidate.q
    );
    let _ = writeln!(
        s,
        "branch comparison   lengths in the {} metric{}",
        metric_name(plan, plan.comparison),
        if plan.comparison == MetricUsed::Regularized {
            " (some branches needed it; every solved path re-measured in it)"
        } else {
            ""
        }
    );
    if !table {
        return s;
    }
    let _ = writeln!(
        s,
        "  #  branch                                    bound          outcome  metric        length          peak speed (rad/s)"
    );
    for (k, b) in plan.branches.iter().enumerate() {
        let bound = match plan.comparison {
            MetricUsed::Regularized => b.bound_regularized.unwrap_or(b.bound_given),
            MetricUsed::Given => b.bound_given,
        };
        let mark = if k == plan.chosen { "*" } else { " " };
        let line = match &b.outcome {
            BranchOutcome::Solved(r) => format!(
                "solved   {:<13} {:<15.9e} {:.6}",
                match r.metric {
                    MetricUsed::Given => "given",
                    MetricUsed::Regularized => "regularized",
                },
                r.length,
                r.peak_joint_speed(duration)
            ),
            BranchOutcome::Failed { error, .. } => format!("FAILED   {error}"),
            BranchOutcome::Skipped => "skipped  (bound >= a solved length)".to_string(),
        };
        let _ = writeln!(
            s,
            "{mark}{:>2}  {:<41} {bound:<14.9e} {line}",
            k + 1,
            b.candidate.label.to_string()
        );
    }
    s
}
