//! `geotraj batch JOBS.jsonl --out RESULTS.jsonl`: many moves on every core, one result line
//! per job line, in input order ([`geotraj::batch::plan_many`]).
//!
//! A job line is a JSON object: `robot` (a built-in name, a TOML or URDF file; `base` and `tip`
//! for a URDF), `from` (joint values), `to` (joint values) or `to_pose`
//! (`[x, y, z, qx, qy, qz, qw]`, or `[x, y, z, roll, pitch, yaw]` with `"rpy": true`), an
//! optional `id` copied to the result, and any plan option by its flag's name
//! ([`NamedOptions`]: `duration`, `rate`, `metric`, `time_law`, ...). A failing job (a line
//! that does not parse, a robot that does not load, a move that cannot be planned) gets its
//! error on its result line and never stops the others. Each distinct robot is loaded once.

use crate::error::CliError;
use crate::output::atomic::write_atomically;
use crate::output::trajectory_csv;
use crate::planning::planning_error;
use crate::robot_source::{load_robot, ChainSelection};
use geotraj::batch::{plan_many, thread_pool, Job};
use geotraj::planner::{Endpoint, NamedOptions, Plan, PlanSummary, Planner};
use geotraj::pose::{pose_from_quaternion, pose_from_rpy, QuaternionNorm};
use geotraj::Robot;
use indicatif::{ProgressBar, ProgressDrawTarget, ProgressStyle};
use serde_json::{json, Map, Value};
use std::collections::HashMap;
use std::io::IsTerminal;
use std::path::Path;
use std::time::Instant;

/// The keys of a job line that are not plan options.
const JOB_KEYS: [&str; 8] = ["id", "robot", "base", "tip", "from", "to", "to_pose", "rpy"];

/// The plan-option keys ([`NamedOptions`]'s fields).
const OPTION_KEYS: [&str; 14] = [
    "duration",
    "rate",
    "metric",
    "time_law",
    "integrator",
    "rk4_steps",
    "integration_tolerance",
    "tolerance",
    "method",
    "lambda",
    "length_scale",
    "all_branches",
    "allow_singular_goal",
    "allow_limit_violations",
];

/// The robot a job names: its file or name and the URDF chain.
#[derive(Clone, Debug, PartialEq, Eq, Hash)]
struct RobotKey {
    spec: String,
    base: Option<String>,
    tip: Option<String>,
}

/// A job line, read.
struct JobLine {
    id: Option<Value>,
    robot: RobotKey,
    from: Vec<f64>,
    to: Endpoint,
    options: NamedOptions,
}

/// How the batch went, for the closing line on stderr.
pub struct BatchOutcome {
    /// Jobs read.
    pub jobs: usize,
    /// Jobs that failed.
    pub failed: usize,
    /// Distinct robots loaded.
    pub robots: usize,
    /// Wall time (s).
    pub seconds: f64,
}

fn numbers(line: &Map<String, Value>, key: &str) -> Result<Option<Vec<f64>>, String> {
    match line.get(key) {
        None | Some(Value::Null) => Ok(None),
        Some(Value::Array(items)) => items
            .iter()
            .map(|v| {
                v.as_f64()
                    .ok_or_else(|| format!("{key}: expected an array of numbers, got {v}"))
            })
            .collect::<Result<Vec<f64>, String>>()
            .map(Some),
        Some(other) => Err(format!("{key}: expected an array of numbers, got {other}")),
    }
}

fn text(line: &Map<String, Value>, key: &str) -> Result<Option<String>, String> {
    match line.get(key) {
        None | Some(Value::Null) => Ok(None),
        Some(Value::String(s)) => Ok(Some(s.clone())),
        Some(other) => Err(format!("{key}: expected a string, got {other}")),
    }
}

/// Reads one job line.
fn parse_job(text_line: &str) -> Result<JobLine, String> {
    let value: Value =
        serde_json::from_str(text_line).map_err(|e| format!("not a JSON object: {e}"))?;
    let Value::Object(line) = value else {
        return Err("not a JSON object".to_string());
    };
    if let Some(key) = line
        .keys()
        .find(|k| !JOB_KEYS.contains(&k.as_str()) && !OPTION_KEYS.contains(&k.as_str()))
    {
        return Err(format!(
            "unknown key {key:?}; a job has {} and the plan options {}",
            JOB_KEYS.join(", "),
            OPTION_KEYS.join(", ")
        ));
    }
    let robot = RobotKey {
        spec: text(&line, "robot")?.ok_or("robot: missing (a built-in name or a file)")?,
        base: text(&line, "base")?,
        tip: text(&line, "tip")?,
    };
    let from = numbers(&line, "from")?.ok_or("from: missing (the start's joint values)")?;
    let rpy = match line.get("rpy") {
        None | Some(Value::Null) => false,
        Some(Value::Bool(b)) => *b,
        Some(other) => return Err(format!("rpy: expected true or false, got {other}")),
    };
    let to = match (numbers(&line, "to")?, numbers(&line, "to_pose")?) {
        (Some(q), None) => Endpoint::Joints(q),
        (None, Some(p)) => Endpoint::Pose(job_pose(&p, rpy)?),
        (Some(_), Some(_)) => return Err("give to or to_pose, not both".to_string()),
        (None, None) => {
            return Err("give to (joint values) or to_pose (a tool pose)".to_string());
        }
    };
    let options: Map<String, Value> = line
        .iter()
        .filter(|(k, _)| OPTION_KEYS.contains(&k.as_str()))
        .map(|(k, v)| (k.clone(), v.clone()))
        .collect();
    let options: NamedOptions =
        serde_json::from_value(Value::Object(options)).map_err(|e| format!("options: {e}"))?;
    Ok(JobLine {
        id: line.get("id").cloned(),
        robot,
        from,
        to,
        options,
    })
}

fn job_pose(v: &[f64], rpy: bool) -> Result<nalgebra::IsometryMatrix3<f64>, String> {
    let pose = match (rpy, v) {
        (false, [x, y, z, qx, qy, qz, qw]) => pose_from_quaternion(
            [*x, *y, *z],
            [*qx, *qy, *qz, *qw],
            QuaternionNorm::RequireUnit,
        ),
        (true, [x, y, z, roll, pitch, yaw]) => pose_from_rpy([*x, *y, *z], [*roll, *pitch, *yaw]),
        (false, _) => {
            return Err(format!(
                "to_pose: expected 7 values x, y, z, qx, qy, qz, qw, got {}",
                v.len()
            ))
        }
        (true, _) => {
            return Err(format!(
                "to_pose: expected 6 values x, y, z, roll, pitch, yaw with rpy, got {}",
                v.len()
            ))
        }
    };
    pose.map_err(|e| format!("to_pose: {e}"))
}

/// The result line of a planned job.
fn success_line(robot: &Robot, plan: &Plan, samples: Option<&Path>) -> Map<String, Value> {
    let s = PlanSummary::of(robot, plan);
    let mut line = Map::new();
    line.insert("ok".into(), json!(true));
    line.insert("length".into(), json!(s.length));
    line.insert("joint_line_length".into(), json!(s.joint_line_length));
    line.insert("endpoint_error".into(), json!(s.endpoint_error));
    line.insert("line_deviation".into(), json!(s.line_distance));
    line.insert("orientation_error".into(), json!(s.orientation_error));
    line.insert("peak_speed".into(), json!(s.peak_speed));
    line.insert("peak_acceleration".into(), json!(s.peak_acceleration));
    line.insert("peak_jerk".into(), json!(s.peak_jerk));
    line.insert("solved_by".into(), json!(s.solved_by));
    line.insert("iterations".into(), json!(s.iterations));
    line.insert("evaluations".into(), json!(s.evaluations));
    line.insert("solve_time_s".into(), json!(s.solve_time));
    line.insert("samples".into(), json!(s.samples));
    line.insert("goal".into(), json!(plan.goal().to_vec()));
    if let Some(choice) = &s.metric_choice {
        line.insert("metric_choice".into(), json!(choice.to_string()));
        line.insert("metric".into(), json!(plan.metric.to_string()));
    }
    if let Some(e) = &plan.limit_violation {
        line.insert("limit_violation".into(), json!(e.to_string()));
    }
    if let Some(path) = samples {
        line.insert("samples_file".into(), json!(path.display().to_string()));
    }
    line
}

fn failure_line(message: String) -> Map<String, Value> {
    let mut line = Map::new();
    line.insert("ok".into(), json!(false));
    line.insert("error".into(), json!(message));
    line
}

/// Runs the jobs of `jobs_path` on `threads` threads (default: one per core), writes one
/// result line per job to `out` and, with `samples`, each trajectory to
/// `samples/job-NNNNNN.csv`. Errors only for the files and the thread pool; failing jobs are
/// counted in the outcome.
pub fn run(
    jobs_path: &Path,
    out: &Path,
    threads: Option<usize>,
    samples: Option<&Path>,
) -> Result<BatchOutcome, CliError> {
    let t0 = Instant::now();
    if threads == Some(0) {
        return Err(CliError::argument("--threads", "must be at least 1"));
    }
    let text = std::fs::read_to_string(jobs_path).map_err(|source| CliError::Io {
        action: "cannot read",
        path: jobs_path.to_path_buf(),
        source,
    })?;
    let lines: Vec<&str> = text.lines().filter(|l| !l.trim().is_empty()).collect();
    let parsed: Vec<Result<JobLine, String>> = lines.iter().map(|l| parse_job(l)).collect();

    // Each distinct robot, loaded once, in the order of first use.
    let mut robots: HashMap<RobotKey, Result<Robot, String>> = HashMap::new();
    for job in parsed.iter().flatten() {
        robots.entry(job.robot.clone()).or_insert_with(|| {
            let chain = ChainSelection {
                base: job.robot.base.clone(),
                tip: job.robot.tip.clone(),
            };
            load_robot(&job.robot.spec, &chain).map_err(|e| e.to_string())
        });
    }

    // A planner per job whose line and robot are good; the other jobs keep their error.
    let mut results: Vec<Option<Map<String, Value>>> = vec![None; parsed.len()];
    let mut planners: Vec<(usize, Planner, &JobLine)> = Vec::new();
    for (k, job) in parsed.iter().enumerate() {
        let job = match job {
            Ok(job) => job,
            Err(e) => {
                results[k] = Some(failure_line(format!("line {}: {e}", k + 1)));
                continue;
            }
        };
        let robot = match &robots[&job.robot] {
            Ok(robot) => robot,
            Err(e) => {
                results[k] = Some(failure_line(e.clone()));
                continue;
            }
        };
        match job.options.plan_options(robot) {
            Ok(options) => planners.push((k, Planner::new(robot, options), job)),
            Err(e) => results[k] = Some(failure_line(e.to_string())),
        }
    }
    let batch: Vec<Job> = planners
        .iter()
        .map(|(_, planner, job)| Job {
            planner,
            from: Endpoint::Joints(job.from.clone()),
            to: job.to.clone(),
        })
        .collect();

    let progress = if std::io::stderr().is_terminal() {
        ProgressBar::with_draw_target(Some(batch.len() as u64), ProgressDrawTarget::stderr())
    } else {
        ProgressBar::hidden()
    };
    progress.set_style(
        ProgressStyle::with_template("{bar:40} {pos}/{len} jobs, {per_sec}, eta {eta}")
            .unwrap_or_else(|_| ProgressStyle::default_bar()),
    );
    let pool = thread_pool(threads)?;
    let planned = pool.install(|| {
        plan_many(&batch, |i, result| {
            let (k, planner, _) = &planners[i];
            let line = match result {
                Ok(plan) => {
                    let file = samples.map(|dir| dir.join(format!("job-{k:06}.csv")));
                    match file
                        .as_deref()
                        .map(|f| write_atomically(f, trajectory_csv(&plan.trajectory).as_bytes()))
                        .transpose()
                    {
                        Ok(_) => success_line(planner.robot(), &plan, file.as_deref()),
                        Err(e) => failure_line(e.to_string()),
                    }
                }
                Err(e) => failure_line(planning_error(e, planner.options()).to_string()),
            };
            progress.inc(1);
            line
        })
    });
    progress.finish_and_clear();
    for ((k, _, _), line) in planners.iter().zip(planned) {
        results[*k] = Some(line);
    }

    let mut text = String::new();
    let mut failed = 0;
    for (k, line) in results.into_iter().enumerate() {
        let mut line = line.unwrap_or_else(|| failure_line("not planned".to_string()));
        if line.get("ok") != Some(&Value::Bool(true)) {
            failed += 1;
        }
        let mut ordered = Map::new();
        ordered.insert("job".into(), json!(k + 1));
        if let Some(Ok(JobLine { id: Some(id), .. })) = parsed.get(k) {
            ordered.insert("id".into(), id.clone());
        }
        ordered.append(&mut line);
        text.push_str(&Value::Object(ordered).to_string());
        text.push('\n');
    }
    write_atomically(out, text.as_bytes())?;
    Ok(BatchOutcome {
        jobs: parsed.len(),
        failed,
        robots: robots.len(),
        seconds: t0.elapsed().as_secs_f64(),
    })
}
