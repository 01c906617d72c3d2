//! `geotraj plan`: a geodesic trajectory between two ends, either of which may be a pose.

use crate::branch_table::branch_report;
use crate::error::CliError;
use crate::output::atomic::{write_atomically, TrajectoryFormat};
use crate::output::{trajectory_csv, trajectory_json};
use crate::planning::{describe_integrator, planning_error};
use crate::summary::{plan_summary, PlanFacts};
use geotraj::planner::{BranchChoice, Endpoint, Planner};
use std::path::Path;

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

/// Plans from `from` to `to`, writes `out` atomically (CSV or JSON by its extension) or returns
/// the CSV for stdout, writes the HTML `report`, and summarises; with `all_branches` the summary
/// has the table of every branch of a pose end.
pub fn run(
    planner: &Planner,
    from: Endpoint,
    to: Endpoint,
    time_law: &str,
    out: Option<&Path>,
    report: Option<&Path>,
) -> Result<PlanOutput, CliError> {
    if let (Endpoint::Pose(_), Endpoint::Pose(_)) = (&from, &to) {
        return Err(CliError::argument(
            "--from-pose",
            "planning between two poses needs a configuration at one end: give --from or --to \
             as joint values (the branch of the other end is then chosen as the shortest)",
        ));
    }
    let options = planner.options();
    let plan = planner
        .plan(from, to)
        .map_err(|e| planning_error(e, options))?;
    let warnings = plan
        .limit_violation
        .iter()
        .map(|e| format!("warning: {e}"))
        .collect();
    let branches = plan.branches.as_ref().map(|choice| {
        let table = options.pose_end.all_branches;
        let report = branch_report(choice.selection(), options.duration, table);
        match choice {
            BranchChoice::Goal(_) => report,
            BranchChoice::Start(_) => {
                report.replacen("goal branch        ", "start branch       ", 1)
            }
        }
    });
    let summary = branches.unwrap_or_default()
        + &plan_summary(&PlanFacts {
            robot: planner.robot(),
            metric: &plan.metric,
            integrator: describe_integrator(&options.integrator),
            geodesic: &plan.geodesic,
            trajectory: &plan.trajectory,
            solve_time: plan.solve_time,
            sample_time: plan.sample_time,
            time_law: time_law.to_string(),
            optimal: plan.profile.as_ref().map(|p| (p, planner.limits())),
        });
    let summary = match &plan.metric_choice {
        Some(choice) => format!(
            "{summary}metric choice       auto: {choice}; the tool leaves the straight line by \
             at most {:.3e} m\n",
            geotraj::trajectory::cartesian_deviation(&plan.trajectory).line_distance
        ),
        None => summary,
    };
    if let Some(path) = report {
        crate::report::write_plan_report(path, planner, &plan, &summary)?;
    }
    let stdout = match out {
        None => Some(trajectory_csv(&plan.trajectory)),
        Some(path) => {
            let text = match TrajectoryFormat::of("--out", path)? {
                TrajectoryFormat::Json => trajectory_json(&plan.trajectory),
                TrajectoryFormat::Csv => trajectory_csv(&plan.trajectory),
            };
            write_atomically(path, text.as_bytes())?;
            None
        }
    };
    Ok(PlanOutput {
        stdout,
        summary,
        warnings,
    })
}
