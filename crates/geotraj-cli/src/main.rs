//! `geotraj`: geodesic trajectory planning for robot arms, from the command line.
//!
//! The library (`geotraj`) never prints; this crate owns flags, files and exit codes.

mod branch_table;
mod commands;
mod error;
mod figures;
mod limit_args;
mod output;
mod planning;
mod plot;
mod pose_arg;
mod program_figure;
mod report;
mod robot_source;
mod summary;
mod values;

use clap::{Parser, Subcommand};
use error::CliError;
use geotraj::planner::{
    pose_metric_for, Endpoint, LimitPolicy, PlanOptions, Planner, PoseEndOptions, DEFAULT_LAMBDA,
    DEFAULT_LENGTH_SCALE,
};
use geotraj::time_law::TimeLaw;
use limit_args::LimitArgs;
use planning::{integrator_named, method_named, time_law_named};
use robot_source::{load_robot, ChainSelection};
use std::io::Write;
use std::path::PathBuf;
use std::process::ExitCode;
use std::time::Duration;
use values::{parse_joints, positive};

/// The `--metric` grammar, printed after `plan --help` and `compare --help`.
const METRIC_GRAMMAR: &str = "\
The --metric grammar:
  METRIC = TERM ('+' TERM)*        TERM = [WEIGHT '*'] NAME
  NAME   = pose | joint | kinetic  (lower case, each at most once)
  WEIGHT = a positive finite decimal: 0.1, 1e-3, 1e+3 (the '+' of an exponent belongs to the
           number); spaces around terms, weights and names are ignored.
  pose     |dP|^2 / L^2 + |dn|^2 + |do|^2 + |da|^2, L = --length-scale (m): the tool's
           straight line at constant speed (the paper's metric)
  joint    |qd|^2 (rad^2/s^2); its weight defaults to --lambda
  kinetic  qd^T M(q) qd, twice the kinetic energy (J); needs every moving link's inertial
  A weight multiplies its term's squared length, so it carries the units that make the terms
  comparable (1/J for a kinetic term beside a pose term).
  Examples: pose, kinetic, pose+joint, pose+0.01*joint, pose+1e-3*kinetic.
  auto (plan only) is not a metric but a choice per move: the default metric's geodesic
  where it plans; else pose + lambda c joint (c scales the joint term to the move's pose
  length) with the smallest lambda of 1, 0.1, ..., 1e-4 that keeps every joint within its
  position and velocity limits; else the joint metric.
  Errors: an empty term, a repeated name, a weight after its name, more than one '*', and a
  weight that is not positive or rounds to 0 or infinity.";

#[derive(Parser)]
#[command(
    name = "geotraj",
    version,
    about = "Geodesic trajectory planning for robot arms"
)]
struct Cli {
    #[command(subcommand)]
    command: Command,
}

#[derive(clap::Args)]
struct RobotArgs {
    /// Built-in robot name (see `geotraj robots`), a TOML robot file or a URDF file.
    #[arg(long)]
    robot: String,
    /// URDF: the chain's base link (default: the root).
    #[arg(long)]
    base: Option<String>,
    /// URDF: the chain's tip link (default: the single leaf).
    #[arg(long)]
    tip: Option<String>,
}

impl RobotArgs {
    fn load(&self) -> Result<geotraj::Robot, CliError> {
        load_robot(
            &self.robot,
            &ChainSelection {
                base: self.base.clone(),
                tip: self.tip.clone(),
            },
        )
    }
}

/// The default of `--max-solve-time` (s).
const DEFAULT_MAX_SOLVE_TIME: f64 = geotraj::planner::DEFAULT_MAX_SOLVE_TIME;

#[derive(clap::Args)]
struct BudgetArgs {
    /// Work budget (s, wall clock) of the boundary-value solves of the move, every branch of
    /// a pose end included: a solve still running then stops with an error naming the
    /// methods tried.
    #[arg(long, value_name = "SECONDS", default_value_t = DEFAULT_MAX_SOLVE_TIME, allow_hyphen_values = true)]
    max_solve_time: f64,
}

impl BudgetArgs {
    fn duration(&self) -> Result<Duration, CliError> {
        let seconds = positive("--max-solve-time", self.max_solve_time)?;
        Duration::try_from_secs_f64(seconds).map_err(|_| {
            CliError::argument(
                "--max-solve-time",
                format!("{seconds} s is too long to represent"),
            )
        })
    }
}

#[derive(clap::Args)]
struct PoseFormatArgs {
    /// Poses are x,y,z,roll,pitch,yaw (rad) instead of x,y,z,qx,qy,qz,qw.
    #[arg(long)]
    rpy: bool,
    /// Normalise a quaternion whose norm is not 1 (by default it is an error).
    #[arg(long)]
    normalize: bool,
}

impl PoseFormatArgs {
    fn format(&self) -> pose_arg::PoseFormat {
        pose_arg::PoseFormat {
            rpy: self.rpy,
            normalize: self.normalize,
        }
    }
}

/// Exactly one of a joint list and a pose for one end of a move.
fn endpoint(
    joints: (&str, Option<&String>),
    pose: (&str, Option<&String>),
    deg: bool,
    format: pose_arg::PoseFormat,
) -> Result<Endpoint, CliError> {
    match (joints.1, pose.1) {
        (Some(q), None) => Ok(Endpoint::Joints(parse_joints(joints.0, q, deg)?)),
        (None, Some(p)) => Ok(Endpoint::Pose(pose_arg::parse_pose(pose.0, p, format)?)),
        (Some(_), Some(_)) => Err(CliError::argument(
            joints.0,
            format!("give {} or {}, not both", joints.0, pose.0),
        )),
        (None, None) => Err(CliError::argument(
            joints.0,
            format!(
                "give {} (joint values) or {} (a tool pose)",
                joints.0, pose.0
            ),
        )),
    }
}

#[derive(Subcommand)]
enum Command {
    /// Reproduce the paper's RS06L example: Table 2, the geodesic, CSV and figures.
    Paper {
        /// Output directory.
        #[arg(long, default_value = "out/paper")]
        out: PathBuf,
    },
    /// Plan a geodesic trajectory between two joint configurations.
    #[command(after_long_help = METRIC_GRAMMAR)]
    Plan {
        #[command(flatten)]
        robot: RobotArgs,
        /// Start configuration, comma-separated (rad, or degrees with --deg).
        #[arg(long, allow_hyphen_values = true)]
        from: Option<String>,
        /// Goal configuration, comma-separated.
        #[arg(long, allow_hyphen_values = true)]
        to: Option<String>,
        /// Start pose instead of --from: x,y,z,qx,qy,qz,qw (m, unit quaternion) or
        /// x,y,z,roll,pitch,yaw with --rpy; its branch is chosen as the shortest to --to.
        #[arg(long, allow_hyphen_values = true)]
        from_pose: Option<String>,
        /// Goal pose instead of --to (same forms); every IK branch is tried and the shortest
        /// geodesic chosen.
        #[arg(long, allow_hyphen_values = true)]
        to_pose: Option<String>,
        #[command(flatten)]
        pose_format: PoseFormatArgs,
        /// With a pose: solve every branch and print the table (length, success, peak speed).
        #[arg(long)]
        all_branches: bool,
        /// With a pose: accept a goal exactly on a singularity (planned in pose + lambda*joint).
        #[arg(long)]
        allow_singular_goal: bool,
        /// Joint values are in degrees.
        #[arg(long)]
        deg: bool,
        /// Duration of the move (s) [default: 5]; with --time-law optimal the duration is the
        /// result, and giving it is an error.
        #[arg(long, allow_hyphen_values = true)]
        duration: Option<f64>,
        /// Sample rate (Hz); duration x rate is at most 1000000000 samples written to a file or
        /// stdout (streamed), 1000000 with --report or --time-law optimal (held in memory);
        /// a file larger than the free space is refused before sampling (docs/cli.md).
        #[arg(long, default_value_t = 1000.0, allow_hyphen_values = true)]
        rate: f64,
        /// Integrator: dopri5 (adaptive, default) or rk4 (fixed step, the paper's).
        #[arg(long, default_value = "dopri5")]
        integrator: String,
        /// RK4 steps over the whole move (1 to 100000). A path whose error, estimated by step
        /// doubling, exceeds --tolerance is an error that suggests a step count.
        #[arg(long, default_value_t = 2000)]
        rk4_steps: usize,
        /// DOPRI5 relative and absolute tolerance.
        #[arg(long, default_value_t = 1e-12)]
        integration_tolerance: f64,
        /// Largest accepted endpoint error (rad); with rk4 also the largest estimated path error.
        #[arg(long, default_value_t = 1e-10)]
        tolerance: f64,
        /// Boundary-value method: auto (collocation for metrics with a kinetic term, falling
        /// back to shooting; shooting otherwise), shooting, or collocation (Chebyshev, exact
        /// endpoints, accurate to the integration tolerance).
        #[arg(long, default_value = "auto")]
        method: String,
        /// Metric: a sum TERM[+TERM...], TERM = NAME or WEIGHT*NAME (positive weight, each
        /// name once). Names: pose (tool pose, positions in units of --length-scale), joint
        /// (identity in joint space; default weight --lambda), kinetic (kinetic energy
        /// qd^T M(q) qd; needs every moving link's inertial). E.g. pose, kinetic, pose+joint,
        /// pose+0.01*joint, pose+1e-3*kinetic; or auto: the pose geodesic where it exists,
        /// else pose + lambda*joint with the smallest lambda within the joint limits, else
        /// joint (the summary says which) [default: pose for robots with up to 6 joints,
        /// pose+joint for more, where the pose metric alone is singular; see
        /// docs/redundancy.md].
        #[arg(long, allow_hyphen_values = true)]
        metric: Option<String>,
        /// Default weight of the joint term in a sum (with L = 1 mm it keeps the tool within
        /// about 1e-7 m of the line and bounds joint speeds at singularities).
        #[arg(long, default_value_t = DEFAULT_LAMBDA)]
        lambda: f64,
        /// Length scale L of the pose metric (m): positions count in units of L.
        #[arg(long, default_value_t = DEFAULT_LENGTH_SCALE)]
        length_scale: f64,
        /// Time law: uniform (the geodesic's constant speed), quintic or septic (rest to rest),
        /// or optimal (the fastest rest-to-rest law under the limits below and the robot's).
        #[arg(long, default_value = "uniform")]
        time_law: String,
        #[command(flatten)]
        limits: LimitArgs,
        /// Output file, by its extension (any case): .csv, or .json (ROS JointTrajectory
        /// fields); another extension is an error. Written atomically: a temporary file beside
        /// it, renamed over it when complete, so a failure or Ctrl-C keeps the previous file.
        /// Without it the CSV goes to stdout and the summary to stderr.
        #[arg(long)]
        out: Option<PathBuf>,
        /// Report joint-limit violations along the path as warnings instead of errors.
        #[arg(long)]
        allow_limit_violations: bool,
        /// Leave every move to the solver: no pre-check of the two configurations' branches
        /// and of the straight tool line (see docs/redundancy.md, "The pre-check").
        #[arg(long)]
        no_precheck: bool,
        #[command(flatten)]
        budget: BudgetArgs,
        /// Also write a self-contained HTML report: the arm moving in 3D, charts, summary.
        #[arg(long)]
        report: Option<PathBuf>,
    },
    /// Every inverse-kinematics solution of a tool pose (once up to whole turns, with its 2 pi
    /// equivalents), its branch and FK residual, in full precision.
    Ik {
        #[command(flatten)]
        robot: RobotArgs,
        /// The pose: x,y,z,qx,qy,qz,qw (m, unit quaternion) or x,y,z,roll,pitch,yaw with --rpy.
        #[arg(long, allow_hyphen_values = true)]
        pose: String,
        #[command(flatten)]
        pose_format: PoseFormatArgs,
        /// Seed of the numerical solver (arms without a spherical wrist; default: zeros).
        #[arg(long, allow_hyphen_values = true)]
        seed: Option<String>,
        /// Print JSON: {"solver", "solutions": [{"q", "label", "within_limits",
        /// "outside_limits", "singularities", "position_residual", "angle_residual",
        /// "turn_equivalents"}]} (rad, m; full precision).
        #[arg(long)]
        json: bool,
    },
    /// The geodesic beside joint-space linear, joint-space quintic and Cartesian line + IK.
    #[command(after_long_help = METRIC_GRAMMAR)]
    Compare {
        #[command(flatten)]
        robot: RobotArgs,
        /// Start configuration (rad).
        #[arg(long, allow_hyphen_values = true)]
        from: String,
        /// Goal configuration (rad).
        #[arg(long, allow_hyphen_values = true)]
        to: Option<String>,
        /// Goal pose instead of --to.
        #[arg(long, allow_hyphen_values = true)]
        to_pose: Option<String>,
        #[command(flatten)]
        pose_format: PoseFormatArgs,
        /// Duration of the move (s); required unless --time-law optimal, which makes the
        /// duration each method's result.
        #[arg(long, allow_hyphen_values = true)]
        duration: Option<f64>,
        /// Time law: uniform (every method over --duration) or optimal (each method that
        /// follows a path time-optimally under the limits below and the robot's).
        #[arg(long, default_value = "uniform")]
        time_law: String,
        #[command(flatten)]
        limits: LimitArgs,
        /// Sample rate (Hz).
        #[arg(long, default_value_t = 1000.0, allow_hyphen_values = true)]
        rate: f64,
        /// Metric of the geodesic and of every method's length: TERM[+TERM...], TERM = NAME or
        /// WEIGHT*NAME, names pose, joint, kinetic (as for `plan --metric`).
        #[arg(long, default_value = "pose", allow_hyphen_values = true)]
        metric: String,
        /// Weight of the joint term (in sums, and to regularize pose goals).
        #[arg(long, default_value_t = 1e-3)]
        lambda: f64,
        /// Length scale L of the pose metric (m).
        #[arg(long, default_value_t = 1e-3)]
        length_scale: f64,
        /// Directory for the overlay plots.
        #[arg(long, default_value = "out/compare")]
        out: PathBuf,
        #[command(flatten)]
        budget: BudgetArgs,
        /// Also write a self-contained HTML report: every method's arm in 3D, charts, table.
        #[arg(long)]
        report: Option<PathBuf>,
    },
    /// Print the tool pose at a configuration.
    Fk {
        #[command(flatten)]
        robot: RobotArgs,
        /// Joint values, comma-separated (rad, or degrees with --deg).
        #[arg(long, allow_hyphen_values = true)]
        q: String,
        /// Joint values are in degrees.
        #[arg(long)]
        deg: bool,
        /// Print {"position": [...], "rotation": [[...], ...]} (m; rows of R).
        #[arg(long)]
        json: bool,
    },
    /// Mass matrix, Coriolis, gravity and inverse-dynamics torques at one state.
    Dynamics {
        #[command(flatten)]
        robot: RobotArgs,
        /// Joint positions, comma-separated (rad, or degrees with --deg).
        #[arg(long, allow_hyphen_values = true)]
        q: String,
        /// Joint velocities (default zero; rad/s, or deg/s with --deg).
        #[arg(long, allow_hyphen_values = true)]
        qd: Option<String>,
        /// Joint accelerations (default zero; rad/s^2, or deg/s^2 with --deg).
        #[arg(long, allow_hyphen_values = true)]
        qdd: Option<String>,
        /// Values are in degrees.
        #[arg(long)]
        deg: bool,
        /// Print JSON: {"mass_matrix", "coriolis", "gravity", "tau"}.
        #[arg(long)]
        json: bool,
    },
    /// Plan many moves on every core: one JSON job per line in, one result line per job out
    /// (in input order); see docs/cli.md.
    Batch {
        /// The jobs: one JSON object per line with robot, from, to or to_pose, and plan options
        /// by their flag names (duration, rate, metric, time_law, ...).
        jobs: PathBuf,
        /// The results: one JSON object per job, in input order.
        #[arg(long)]
        out: PathBuf,
        /// Worker threads (default: one per core).
        #[arg(long)]
        threads: Option<usize>,
        /// Write each job's trajectory to DIR/job-NNNNNN.csv and its path to the result line.
        #[arg(long, value_name = "DIR")]
        samples: Option<PathBuf>,
    },
    /// List the built-in robots.
    Robots,
    /// Run a motion program (docs/programs.md): line, joint and circular moves with blended
    /// corners as one trajectory, with the move of each sample in a `move` column.
    Run {
        /// The program (TOML).
        program: PathBuf,
        /// Output file (.csv or .json); default: CSV on stdout.
        #[arg(long)]
        out: Option<PathBuf>,
        /// Sample rate (Hz).
        #[arg(long, default_value_t = 1000.0)]
        rate: f64,
        /// Also write the tool path in three projections with waypoints and blend spheres to
        /// STEM.svg and STEM.png.
        #[arg(long, value_name = "STEM")]
        plot: Option<PathBuf>,
        /// Also write one self-contained HTML page: the arm moving through the program in 3D,
        /// interactive charts and the summary.
        #[arg(long, value_name = "FILE.html")]
        report: Option<PathBuf>,
    },
}

fn run(cli: Cli) -> Result<(), CliError> {
    let mut stdout = std::io::stdout().lock();
    let mut print = |text: &str| {
        // A closed pipe (e.g. `| head`) is not an error worth a message.
        let _ = stdout.write_all(text.as_bytes());
    };
    match cli.command {
        Command::Paper { out } => print(&commands::paper::run(&out)?),
        Command::Robots => print(&commands::robots::run()),
        Command::Run {
            program,
            out,
            rate,
            plot,
            report,
        } => {
            let rate = positive("--rate", rate)?;
            let result = commands::run::run(
                &program,
                out.as_deref(),
                rate,
                plot.as_deref(),
                report.as_deref(),
            )?;
            match result.stdout {
                Some(csv) => {
                    eprint!("{}", result.summary);
                    print(&csv);
                }
                None => print(&result.summary),
            }
        }
        Command::Batch {
            jobs,
            out,
            threads,
            samples,
        } => {
            let outcome = commands::batch::run(&jobs, &out, threads, samples.as_deref())?;
            eprintln!(
                "{} jobs, {} failed, {} robots loaded, {:.3} s ({:.0} jobs/s)",
                outcome.jobs,
                outcome.failed,
                outcome.robots,
                outcome.seconds,
                outcome.jobs as f64 / outcome.seconds.max(1e-9)
            );
            if outcome.failed > 0 {
                return Err(CliError::BatchFailed {
                    failed: outcome.failed,
                    jobs: outcome.jobs,
                    out,
                });
            }
        }
        Command::Dynamics {
            robot,
            q,
            qd,
            qdd,
            deg,
            json,
        } => {
            let robot = robot.load()?;
            let q = parse_joints("--q", &q, deg)?;
            let zeros = vec![0.0; robot.dof()];
            let qd = qd.map_or(Ok(zeros.clone()), |t| parse_joints("--qd", &t, deg))?;
            let qdd = qdd.map_or(Ok(zeros), |t| parse_joints("--qdd", &t, deg))?;
            print(&commands::dynamics::run(&robot, &q, &qd, &qdd, json)?);
        }
        Command::Ik {
            robot,
            pose,
            pose_format,
            seed,
            json,
        } => {
            let robot = robot.load()?;
            let pose = pose_arg::parse_pose("--pose", &pose, pose_format.format())?;
            let seed = match seed {
                Some(text) => parse_joints("--seed", &text, false)?,
                None => robot
                    .joints()
                    .iter()
                    .map(|j| 0.0f64.clamp(j.limits.lower, j.limits.upper))
                    .collect(),
            };
            print(&commands::ik::run(&robot, &pose, &seed, json)?);
        }
        Command::Compare {
            robot,
            from,
            to,
            to_pose,
            pose_format,
            duration,
            time_law,
            limits,
            rate,
            metric,
            lambda,
            length_scale,
            out,
            budget,
            report,
        } => {
            let max_solve_time = budget.duration()?;
            let robot = robot.load()?;
            let start = parse_joints("--from", &from, false)?;
            let (time_law, duration, limits) =
                time_law_and_limits(&time_law, duration, None, &limits, &robot)?;
            if time_law == TimeLaw::Quintic || time_law == TimeLaw::Septic {
                return Err(CliError::argument(
                    "--time-law",
                    "compare runs uniform or optimal (the joint quintic is one of its methods)",
                ));
            }
            let goal = endpoint(
                ("--to", to.as_ref()),
                ("--to-pose", to_pose.as_ref()),
                false,
                pose_format.format(),
            )?;
            let rate = positive("--rate", rate)?;
            positive("--lambda", lambda)?;
            positive("--length-scale", length_scale)?;
            let metric = planning::metric_named(&metric, robot.dof(), length_scale, lambda)?;
            let options = PlanOptions {
                metric: Some(metric),
                duration,
                rate,
                time_law,
                pose_end: PoseEndOptions {
                    regularization: Some(lambda),
                    ..Default::default()
                },
                limit_policy: LimitPolicy::Report,
                limits,
                max_solve_time: Some(max_solve_time),
                ..Default::default()
            };
            let planner = Planner::new(&robot, options);
            print(&commands::compare::run(
                &planner,
                &start,
                goal,
                &out,
                report.as_deref(),
            )?);
        }
        Command::Fk {
            robot,
            q,
            deg,
            json,
        } => {
            let robot = robot.load()?;
            let q = parse_joints("--q", &q, deg)?;
            print(&commands::fk::run(&robot, &q, json)?);
        }
        Command::Plan {
            robot,
            from,
            to,
            from_pose,
            to_pose,
            pose_format,
            all_branches,
            allow_singular_goal,
            deg,
            duration,
            rate,
            integrator,
            rk4_steps,
            integration_tolerance,
            tolerance,
            method,
            metric,
            lambda,
            length_scale,
            time_law,
            limits,
            out,
            allow_limit_violations,
            no_precheck,
            budget,
            report,
        } => {
            let max_solve_time = budget.duration()?;
            if let Some(path) = &out {
                output::atomic::TrajectoryFormat::of("--out", path)?;
            }
            let robot = robot.load()?;
            let time_law_name = time_law.clone();
            let (time_law, duration, limits) =
                time_law_and_limits(&time_law, duration, Some(5.0), &limits, &robot)?;
            let format = pose_format.format();
            let from = endpoint(
                ("--from", from.as_ref()),
                ("--from-pose", from_pose.as_ref()),
                deg,
                format,
            )?;
            let to = endpoint(
                ("--to", to.as_ref()),
                ("--to-pose", to_pose.as_ref()),
                deg,
                format,
            )?;
            let rate = positive("--rate", rate)?;
            positive("--lambda", lambda)?;
            positive("--length-scale", length_scale)?;
            positive("--tolerance", tolerance)?;
            positive("--integration-tolerance", integration_tolerance)?;
            if rk4_steps == 0 {
                return Err(CliError::argument("--rk4-steps", "must be at least 1"));
            }
            let auto_metric = metric
                .as_deref()
                .is_some_and(geotraj::metric::is_auto_metric);
            let metric = match metric {
                Some(text) if !auto_metric => {
                    planning::metric_named(&text, robot.dof(), length_scale, lambda)?
                }
                _ => pose_metric_for(&robot, length_scale, lambda),
            };
            let options = PlanOptions {
                metric: Some(metric),
                auto_metric,
                duration,
                rate,
                time_law,
                integrator: integrator_named(&integrator, rk4_steps, integration_tolerance)?,
                tolerance,
                method: method_named(&method)?,
                pose_end: PoseEndOptions {
                    regularization: Some(lambda),
                    all_branches,
                    allow_singular_goal,
                },
                limit_policy: if allow_limit_violations {
                    LimitPolicy::Report
                } else {
                    LimitPolicy::Enforce
                },
                limits,
                max_solve_time: Some(max_solve_time),
                precheck: !no_precheck,
                ..Default::default()
            };
            let planner = Planner::new(&robot, options);
            let result = commands::plan::run(
                &planner,
                from,
                to,
                &time_law_name,
                out.as_deref(),
                report.as_deref(),
                &mut std::io::stdout().lock(),
            )?;
            for w in &result.warnings {
                eprintln!("{w}");
            }
            if let Some(summary) = result.summary {
                print(&summary);
            }
        }
    }
    Ok(())
}

/// The time law, the duration and the limits of `--time-law`, `--duration` (with `default`
/// when it may be left out) and the limit flags: `--duration` with `optimal`, or a limit flag
/// without it, is an error that says so.
fn time_law_and_limits(
    name: &str,
    duration: Option<f64>,
    default: Option<f64>,
    limits: &LimitArgs,
    robot: &geotraj::Robot,
) -> Result<(TimeLaw, f64, geotraj::Limits), CliError> {
    let law = time_law_named(name)?;
    if law == TimeLaw::Optimal {
        if let Some(d) = duration {
            return Err(CliError::argument(
                "--duration",
                format!(
                    "--time-law optimal computes the duration (the shortest the limits allow); \
                     leave out --duration {d}"
                ),
            ));
        }
        return Ok((law, PlanOptions::default().duration, limits.limits(robot)?));
    }
    if let Some(flag) = limits.first_given() {
        return Err(CliError::argument(
            flag,
            format!("limits shape the time-optimal law only: add --time-law optimal ({name} runs over --duration)"),
        ));
    }
    let duration = match (duration, default) {
        (Some(d), _) | (None, Some(d)) => positive("--duration", d)?,
        (None, None) => {
            return Err(CliError::argument(
                "--duration",
                "give the duration of the move (s), or --time-law optimal",
            ))
        }
    };
    Ok((law, duration, geotraj::Limits::default()))
}

fn main() -> ExitCode {
    let cli = Cli::parse();
    if let Err(e) = output::atomic::install_signal_cleanup() {
        eprintln!("error: cannot install the SIGINT/SIGTERM handler: {e}");
        return ExitCode::FAILURE;
    }
    match run(cli) {
        Ok(()) => ExitCode::SUCCESS,
        Err(e) => {
            eprintln!("error: {e}");
            ExitCode::FAILURE
        }
    }
}
