//! `geotraj plan`: a geodesic trajectory between two ends, either of which may be a pose.
//!
//! The samples stream ([`crate::output::stream`]): to a file (atomically, one pass that also
//! gathers the summary and checks the limits) or to stdout (two passes: the first checks the
//! limits and gathers the summary, so that a violation is an error before any output, the
//! second writes). With `--report` or the optimal time law the trajectory is held in memory
//! instead, under [`geotraj::trajectory::MAX_SAMPLES`].

use crate::branch_table::branch_report;
use crate::error::CliError;
use crate::output::atomic::{write_atomically_with, StreamError, TrajectoryFormat};
use crate::output::stream::{
    available_space, check_free_space, estimate_size, stdout_available_space, SampleWriter,
};
use crate::planning::{describe_integrator, planning_error};
use crate::summary::{plan_summary, PlanFacts, SampleStats, SampleStatsTracker};
use geotraj::planner::{BranchChoice, Endpoint, PlannedPath, Planner};
use geotraj::time_law::TimeLaw;
use geotraj::trajectory::{Sampler, TrajectorySample};
use std::io::Write;
use std::path::Path;
use std::time::Instant;

/// What `plan` produced besides the trajectory: the summary and warnings.
pub struct PlanOutput {
    /// The summary, for stdout; `None` when the trajectory went to stdout (the summary then
    /// went to stderr before it).
    pub summary: Option<String>,
    /// Limit warnings (with `--allow-limit-violations`), not yet printed.
    pub warnings: Vec<String>,
}

/// Plans from `from` to `to`, writes `out` atomically (CSV or JSON by its extension) or the
/// CSV to `stdout` (with the warnings and the summary to stderr first), writes the HTML
/// `report`, and summarises; with `all_branches` the summary has the table of every branch
/// of a pose end.
pub fn run(
    planner: &Planner,
    from: Endpoint,
    to: Endpoint,
    time_law: &str,
    out: Option<&Path>,
    report: Option<&Path>,
    stdout: &mut dyn Write,
) -> Result<PlanOutput, CliError> {
    if let (Endpoint::Pose(_), Endpoint::Pose(_)) = (&from, &to) {
        return Err(CliError::argument(
            "--from-pose",
            "planning between two poses needs a configuration at one end: give --from or --to \
             as joint values (the branch of the other end is then chosen as the shortest)",
        ));
    }
    let format = match out {
        Some(path) => TrajectoryFormat::of("--out", path)?,
        None => TrajectoryFormat::Csv,
    };
    if report.is_none() && planner.options().time_law != TimeLaw::Optimal {
        return run_streamed(planner, from, to, time_law, out, format, stdout);
    }
    run_in_memory(planner, from, to, time_law, out, format, report, stdout)
}

/// The branch table of a pose end, for the summary.
fn branch_text(planner: &Planner, branches: Option<&BranchChoice>) -> String {
    let options = planner.options();
    branches
        .map(|choice| {
            let table = options.pose_end.all_branches;
            let report = branch_report(choice.selection(), options.duration, table);
            match choice {
                BranchChoice::Goal(_) => report,
                BranchChoice::Start(_) => {
                    report.replacen("goal branch        ", "start branch       ", 1)
                }
            }
        })
        .unwrap_or_default()
}

/// With `--report` or the optimal time law: the whole trajectory in memory.
#[allow(clippy::too_many_arguments)]
fn run_in_memory(
    planner: &Planner,
    from: Endpoint,
    to: Endpoint,
    time_law: &str,
    out: Option<&Path>,
    format: TrajectoryFormat,
    report: Option<&Path>,
    stdout: &mut dyn Write,
) -> Result<PlanOutput, CliError> {
    let options = planner.options();
    let plan = planner
        .plan(from, to)
        .map_err(|e| planning_error(e, options))?;
    let warnings: Vec<String> = plan
        .limit_violation
        .iter()
        .map(|e| format!("warning: {e}"))
        .collect();
    let optimal = plan.profile.as_ref().map(|p| (p, planner.limits()));
    let torque = optimal.as_ref().is_some_and(|(_, l)| l.has_torque());
    let summary = branch_text(planner, plan.branches.as_ref())
        + &plan_summary(&PlanFacts {
            robot: planner.robot(),
            metric: &plan.metric,
            integrator: describe_integrator(&options.integrator),
            geodesic: &plan.geodesic,
            samples: &SampleStats::of(planner.robot(), &plan.trajectory, torque),
            solve_time: plan.solve_time,
            sample_time: plan.sample_time,
            time_law: time_law.to_string(),
            optimal,
        });
    let deviation = geotraj::trajectory::cartesian_deviation(&plan.trajectory).line_distance;
    let summary = summary + &metric_choice_line(plan.metric_choice.as_ref(), deviation);
    if let Some(path) = report {
        crate::report::write_plan_report(path, planner, &plan, &summary)?;
    }
    let names = &plan.trajectory.joint_names;
    let write = |w: &mut dyn Write| -> Result<(), StreamError> {
        let mut writer = SampleWriter::new(format, w, names)?;
        for s in &plan.trajectory.samples {
            writer.write_sample(s)?;
        }
        writer.finish()?;
        Ok(())
    };
    match out {
        Some(path) => {
            write_atomically_with(path, write)?;
            Ok(PlanOutput {
                summary: Some(summary),
                warnings,
            })
        }
        None => {
            print_before_stdout(&warnings, &summary);
            write_stdout(stdout, write)?;
            Ok(PlanOutput {
                summary: None,
                warnings: Vec::new(),
            })
        }
    }
}

/// The warnings and the summary to stderr, before a trajectory goes to stdout.
fn print_before_stdout(warnings: &[String], summary: &str) {
    for w in warnings {
        eprintln!("{w}");
    }
    eprint!("{summary}");
}

/// Writes to stdout through a buffer; a closed pipe (e.g. `| head`) ends the output quietly.
fn write_stdout(
    stdout: &mut dyn Write,
    write: impl FnOnce(&mut dyn Write) -> Result<(), StreamError>,
) -> Result<(), CliError> {
    let mut buffered =
        std::io::BufWriter::with_capacity(crate::output::atomic::WRITE_BUFFER, stdout);
    let result = write(&mut buffered).and_then(|()| buffered.flush().map_err(StreamError::Io));
    match result {
        Ok(()) => Ok(()),
        Err(StreamError::Io(e)) if e.kind() == std::io::ErrorKind::BrokenPipe => Ok(()),
        Err(StreamError::Io(e)) => Err(CliError::Io {
            action: "cannot write",
            path: "stdout".into(),
            source: e,
        }),
        Err(StreamError::Cli(e)) => Err(e),
    }
}

/// One pass over the samples: each checked against the limits (the first violation kept in
/// `warning` under the report policy, an error under enforcement), taken into `tracker` when
/// given, and handed to `sink`.
fn pass(
    planner: &Planner,
    sampler: Sampler,
    mut tracker: Option<&mut SampleStatsTracker>,
    warning: &mut Option<geotraj::Error>,
    mut sink: impl FnMut(&TrajectorySample) -> std::io::Result<()>,
) -> Result<(), StreamError> {
    sampler
        .try_for_each_sample(|s| {
            if let Some(v) = planner.check_sample(s)? {
                warning.get_or_insert(v);
            }
            if let Some(t) = tracker.as_deref_mut() {
                t.observe(s);
            }
            sink(s).map_err(PassError::Io)
        })
        .map_err(|e| match e {
            PassError::Io(e) => StreamError::Io(e),
            PassError::Library(e) => StreamError::Cli(planning_error(e, planner.options())),
        })
}

/// Why a pass stopped: the library (a sample, a limit) or the output.
enum PassError {
    Library(geotraj::Error),
    Io(std::io::Error),
}

impl From<geotraj::Error> for PassError {
    fn from(e: geotraj::Error) -> Self {
        PassError::Library(e)
    }
}

/// The samples streamed to `out` or stdout: the path solved, the size checked against the
/// free space, then the samples written as they are computed.
fn run_streamed(
    planner: &Planner,
    from: Endpoint,
    to: Endpoint,
    time_law: &str,
    out: Option<&Path>,
    format: TrajectoryFormat,
    stdout: &mut dyn Write,
) -> Result<PlanOutput, CliError> {
    let options = planner.options();
    let library = |e| planning_error(e, options);
    let path: PlannedPath = planner.plan_path(from, to).map_err(library)?;
    let t0 = Instant::now();
    let robot = planner.robot();
    let names = robot.joint_names();
    let mut sampler = planner.sampler(&path).map_err(library)?;
    let count = sampler.sample_count();
    let bytes = estimate_size(format, &mut sampler, &names).map_err(library)?;
    match out {
        Some(p) if !crate::output::atomic::is_stream(p) => {
            let available = available_space(p).map_err(|source| CliError::Io {
                action: "cannot find the free space for",
                path: p.to_path_buf(),
                source,
            })?;
            check_free_space(&p.display().to_string(), bytes, count, Some(available))?;
        }
        Some(_) => {}
        None => check_free_space("stdout", bytes, count, stdout_available_space())?,
    }
    let first = sampler.sample(0).map_err(library)?;
    let last = sampler.sample(count - 1).map_err(library)?;
    let mut tracker = SampleStatsTracker::new(robot, &first, &last, false);
    let mut warning = None;
    let summary_of = |tracker: SampleStatsTracker, sample_time| {
        let samples = tracker.finish(options.duration);
        branch_text(planner, path.branches.as_ref())
            + &plan_summary(&PlanFacts {
                robot,
                metric: &path.metric,
                integrator: describe_integrator(&options.integrator),
                geodesic: &path.geodesic,
                samples: &samples,
                solve_time: path.solve_time,
                sample_time,
                time_law: time_law.to_string(),
                optimal: None,
            })
            + &metric_choice_line(path.metric_choice.as_ref(), samples.deviation.line_distance)
    };
    let warning_lines = |w: &Option<geotraj::Error>| {
        w.iter()
            .map(|e| format!("warning: {e}"))
            .collect::<Vec<_>>()
    };
    match out {
        Some(p) => {
            write_atomically_with(p, |w| {
                let mut writer = SampleWriter::new(format, w, &names)?;
                pass(planner, sampler, Some(&mut tracker), &mut warning, |s| {
                    writer.write_sample(s)
                })?;
                writer.finish()?;
                Ok(())
            })?;
            let summary = summary_of(tracker, t0.elapsed());
            Ok(PlanOutput {
                summary: Some(summary),
                warnings: warning_lines(&warning),
            })
        }
        None => {
            pass(planner, sampler, Some(&mut tracker), &mut warning, |_| {
                Ok(())
            })
            .map_err(|e| match e {
                StreamError::Cli(e) => e,
                StreamError::Io(_) => unreachable!("the first pass writes nothing"),
            })?;
            let sample_time = t0.elapsed();
            print_before_stdout(&warning_lines(&warning), &summary_of(tracker, sample_time));
            let sampler = planner.sampler(&path).map_err(library)?;
            write_stdout(stdout, |w| {
                let mut writer = SampleWriter::new(format, w, &names)?;
                pass(planner, sampler, None, &mut None, |s| {
                    writer.write_sample(s)
                })?;
                writer.finish()?;
                Ok(())
            })?;
            Ok(PlanOutput {
                summary: None,
                warnings: Vec::new(),
            })
        }
    }
}

/// The summary's line for a metric chosen per move (`--metric auto`): which metric, and how far
/// the tool leaves the straight line between its end poses; nothing otherwise.
fn metric_choice_line(
    choice: Option<&geotraj::planner::MetricChoice>,
    line_distance: f64,
) -> String {
    match choice {
        Some(choice) => format!(
            "metric choice       auto: {choice}; the tool leaves the straight line by at most \
             {line_distance:.3e} m\n"
        ),
        None => String::new(),
    }
}
