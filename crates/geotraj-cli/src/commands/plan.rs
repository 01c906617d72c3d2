//! `geotraj plan`: a geodesic trajectory between two configurations.

use crate::error::CliError;
use crate::output::{trajectory_csv, trajectory_json};
use crate::planning::{describe_integrator, plan, PlanRequest, Planned};
use crate::pose_planning::{branch_report, plan_to_pose, select_branch, PoseGoalRequest};
use crate::summary::{plan_summary, PlanFacts};
use geotraj::geodesic::Integrator;
use geotraj::metric::Metric;
use geotraj::trajectory::check_limits;
use geotraj::Robot;
use nalgebra::IsometryMatrix3;
use std::path::Path;

/// One end of a move: a configuration (`--from`, `--to`) or a tool pose (`--from-pose`,
/// `--to-pose`).
pub enum Endpoint {
    /// Joint values.
    Joints(Vec<f64>),
    /// A tool pose (world frame).
    Pose(IsometryMatrix3<f64>),
}

/// What to do with a pose end.
pub struct PoseChoice {
    /// Print the table of every branch (`--all-branches`: solves them all).
    pub all_branches: bool,
    /// Accept a goal on a singularity.
    pub allow_singular_goal: bool,
    /// Weight of the regularizing joint term.
    pub lambda: f64,
}

/// What `plan` produced: the trajectory text (when it goes to stdout), the summary and
/// warnings.
pub struct PlanOutput {
    /// CSV for stdout (when no `--out`).
    pub stdout: Option<String>,
    /// The summary.
    pub summary: String,
    /// Limit warnings (with `--allow-limit-violations`).
    pub warnings: Vec<String>,
}

/// Plans, checks limits along the path, and writes `out` (CSV, or JSON when it ends in
/// `.json`) or returns the CSV for stdout.
pub fn run(
    req: &PlanRequest,
    time_law: &str,
    out: Option<&Path>,
    allow_limit_violations: bool,
) -> Result<PlanOutput, CliError> {
    let planned = plan(req)?;
    finish(
        req.robot,
        req.metric,
        &req.integrator,
        planned,
        time_law,
        out,
        allow_limit_violations,
    )
}

/// Plans between two ends, either of which may be a pose (not both): to a pose goal by branch
/// selection from the start; from a pose start by branch selection from the goal (the geodesic
/// is the same path reversed), then the move from the chosen start.
pub fn run_endpoints(
    req: &PlanRequest,
    from: &Endpoint,
    to: &Endpoint,
    choice: &PoseChoice,
    time_law: &str,
    out: Option<&Path>,
    allow_limit_violations: bool,
) -> Result<PlanOutput, CliError> {
    fn pose_request<'a>(
        req: &PlanRequest<'a>,
        choice: &PoseChoice,
        start: &'a [f64],
        pose: &'a IsometryMatrix3<f64>,
    ) -> PoseGoalRequest<'a> {
        PoseGoalRequest {
            robot: req.robot,
            metric: req.metric,
            start,
            pose,
            integrator: req.integrator,
            tolerance: req.tolerance,
            method: req.method,
            lambda: choice.lambda,
            all_branches: choice.all_branches,
            allow_singular_goal: choice.allow_singular_goal,
        }
    }
    let duration = req.sampling.duration;
    match (from, to) {
        (Endpoint::Joints(a), Endpoint::Joints(b)) => run(
            &PlanRequest {
                start: a,
                goal: b,
                ..*req
            },
            time_law,
            out,
            allow_limit_violations,
        ),
        (Endpoint::Joints(a), Endpoint::Pose(pose)) => {
            let (planned, goal_plan) =
                plan_to_pose(&pose_request(req, choice, a, pose), &req.sampling)?;
            let mut output = finish(
                req.robot,
                goal_plan.chosen_metric(),
                &req.integrator,
                planned,
                time_law,
                out,
                allow_limit_violations,
            )?;
            output.summary =
                branch_report(&goal_plan, duration, choice.all_branches) + &output.summary;
            Ok(output)
        }
        (Endpoint::Pose(pose), Endpoint::Joints(b)) => {
            let start_plan = select_branch(&pose_request(req, choice, b, pose))?;
            let start = start_plan.goal().to_vec();
            let metric = start_plan.chosen_metric().clone();
            let mut output = run(
                &PlanRequest {
                    metric: &metric,
                    start: &start,
                    goal: b,
                    ..*req
                },
                time_law,
                out,
                allow_limit_violations,
            )?;
            let report = branch_report(&start_plan, duration, choice.all_branches).replacen(
                "goal branch        ",
                "start branch       ",
                1,
            );
            output.summary = report + &output.summary;
            Ok(output)
        }
        (Endpoint::Pose(_), Endpoint::Pose(_)) => Err(CliError::argument(
            "--from-pose",
            "planning between two poses needs a configuration at one end: give --from or --to \
             as joint values (the branch of the other end is then chosen as the shortest)",
        )),
    }
}

/// Checks limits along the path, writes `out` or returns the CSV, and summarises.
pub fn finish(
    robot: &Robot,
    metric: &Metric,
    integrator: &Integrator,
    planned: Planned,
    time_law: &str,
    out: Option<&Path>,
    allow_limit_violations: bool,
) -> Result<PlanOutput, CliError> {
    let mut warnings = Vec::new();
    if let Err(e) = check_limits(robot, &planned.trajectory) {
        if allow_limit_violations {
            warnings.push(format!("warning: {e}"));
        } else {
            return Err(e.into());
        }
    }
    let summary = plan_summary(&PlanFacts {
        robot,
        metric,
        integrator: describe_integrator(integrator),
        geodesic: &planned.geodesic,
        trajectory: &planned.trajectory,
        solve_time: planned.solve_time,
        sample_time: planned.sample_time,
        time_law: time_law.to_string(),
    });
    let stdout = match out {
        None => Some(trajectory_csv(&planned.trajectory)),
        Some(path) => {
            let text = if path.extension().is_some_and(|e| e == "json") {
                trajectory_json(&planned.trajectory)
            } else {
                trajectory_csv(&planned.trajectory)
            };
            write_file(path, &text)?;
            None
        }
    };
    Ok(PlanOutput {
        stdout,
        summary,
        warnings,
    })
}

/// Writes `text` to `path`, creating its directory.
pub fn write_file(path: &Path, text: &str) -> Result<(), CliError> {
    if let Some(dir) = path.parent().filter(|d| !d.as_os_str().is_empty()) {
        std::fs::create_dir_all(dir).map_err(|source| CliError::Io {
            action: "cannot create directory",
            path: dir.to_path_buf(),
            source,
        })?;
    }
    std::fs::write(path, text).map_err(|source| CliError::Io {
        action: "cannot write",
        path: path.to_path_buf(),
        source,
    })
}
