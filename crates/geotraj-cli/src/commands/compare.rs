//! `geotraj compare`: the geodesic beside the traditional methods for the same start, goal and
//! duration: joint-space linear interpolation, the joint-space quintic (`jtraj`), and the
//! Cartesian straight line with IK at every sample (Pilz `LIN`, `ctraj` + `ikine`). One table
//! and overlay plots.

use crate::error::CliError;
use crate::planning::{describe_integrator, planning_error};
use crate::plot::{write_figure, Figure, Panel, Series};
use geotraj::baselines::{
    cartesian_line, joint_linear, joint_quintic, sampled_path_length, CartesianLineOptions,
};
use geotraj::kinematics::forward_kinematics;
use geotraj::metric::Metric;
use geotraj::planner::{Endpoint, PlanOptions, Planner};
use geotraj::time_law::TimeLaw;
use geotraj::trajectory::{cartesian_deviation, peak_joint_values, SamplingOptions, Trajectory};
use geotraj::JointVector;
use geotraj::Robot;
use std::fmt::Write as _;
use std::path::{Path, PathBuf};
use std::time::{Duration, Instant};

/// One method's outcome.
pub struct MethodRun {
    /// Its name.
    pub name: &'static str,
    /// The trajectory, or why it failed.
    pub trajectory: Result<Trajectory, CliError>,
    /// Wall time of planning and sampling.
    pub compute_time: Duration,
}

/// Every method's trajectory for one move.
pub struct Comparison {
    /// Geodesic first, then the baselines.
    pub methods: Vec<MethodRun>,
    /// The goal configuration (for pose goals, the geodesic's chosen branch).
    pub goal: JointVector,
    /// Description of the metric lengths are measured in.
    pub metric: String,
    /// Whether every method ran time-optimally under the same limits.
    pub optimal: bool,
}

fn timed<T>(f: impl FnOnce() -> T) -> (T, Duration) {
    let t0 = Instant::now();
    let value = f();
    (value, t0.elapsed())
}

/// Plans the move from the configuration `start` to `goal` with every method: the geodesic
/// by `planner` (for a pose goal it chooses the branch, and the joint-space methods go to that
/// configuration), the baselines over the planner's duration and rate.
pub fn compare(planner: &Planner, start: &[f64], goal: Endpoint) -> Result<Comparison, CliError> {
    if planner.options().time_law == TimeLaw::Optimal {
        return compare_optimal(planner, start, goal);
    }
    let robot = planner.robot();
    let options = planner.options();
    let sampling = SamplingOptions::uniform(options.duration, options.rate);
    sampling.validate()?;
    let start = robot.check_configuration("--from", start)?;
    if let Endpoint::Joints(q1) = &goal {
        robot.check_configuration("--to", q1)?;
    }
    let goal_pose = match &goal {
        Endpoint::Pose(pose) => Some(*pose),
        Endpoint::Joints(_) => None,
    };
    let (plan, geodesic_time) = timed(|| planner.plan(&start[..], goal));
    let plan = plan.map_err(|e| planning_error(e, options))?;
    let goal = JointVector::from_slice(plan.goal()).expect("the robot's joint count");
    let goal_pose = goal_pose.unwrap_or_else(|| forward_kinematics(robot, &goal));
    let (duration, rate) = (options.duration, options.rate);
    let metric = planner.metric().to_string();
    let mut methods = vec![MethodRun {
        name: "geodesic",
        trajectory: Ok(plan.trajectory),
        compute_time: geodesic_time,
    }];
    let (linear, t) = timed(|| joint_linear(robot, &start, &goal, duration, rate));
    methods.push(MethodRun {
        name: "joint linear",
        trajectory: linear.map_err(CliError::from),
        compute_time: t,
    });
    let (quintic, t) = timed(|| joint_quintic(robot, &start, &goal, duration, rate));
    methods.push(MethodRun {
        name: "joint quintic",
        trajectory: quintic.map_err(CliError::from),
        compute_time: t,
    });
    let (line, t) = timed(|| {
        cartesian_line(
            robot,
            &start,
            &goal_pose,
            &sampling,
            &CartesianLineOptions::default(),
        )
    });
    methods.push(MethodRun {
        name: "cartesian line+IK",
        trajectory: line.map_err(CliError::from),
        compute_time: t,
    });
    Ok(Comparison {
        methods,
        goal,
        metric,
        optimal: false,
    })
}

/// [`compare`] with the time-optimal law: every method that follows a path runs it
/// time-optimally under the planner's limits. The geodesic in the planner's metric; the joint
/// line as the geodesic of the joint metric (the joint-space straight line; the joint quintic
/// is the same path, so it has no row of its own); the Cartesian line as the geodesic of the
/// pose metric (`L` 1 mm), which is the tool's straight line with uniformly turning orientation
/// (docs/design.md section 4) solved by the geodesic solver instead of IK at every sample.
fn compare_optimal(
    planner: &Planner,
    start: &[f64],
    goal: Endpoint,
) -> Result<Comparison, CliError> {
    let robot = planner.robot();
    let options = planner.options();
    let start = robot.check_configuration("--from", start)?;
    if let Endpoint::Joints(q1) = &goal {
        robot.check_configuration("--to", q1)?;
    }
    let (plan, geodesic_time) = timed(|| planner.plan(&start[..], goal));
    let plan = plan.map_err(|e| planning_error(e, options))?;
    let goal = JointVector::from_slice(plan.goal()).expect("the robot's joint count");
    let mut methods = vec![MethodRun {
        name: "geodesic",
        trajectory: Ok(plan.trajectory),
        compute_time: geodesic_time,
    }];
    for (name, metric) in [
        ("joint line", Metric::joint(robot.dof())),
        ("cartesian line", Metric::pose(1e-3)),
    ] {
        let baseline = Planner::new(
            robot,
            PlanOptions {
                metric: Some(metric),
                ..options.clone()
            },
        );
        let (run, t) = timed(|| baseline.plan(&start[..], &goal[..]));
        methods.push(MethodRun {
            name,
            trajectory: run
                .map(|p| p.trajectory)
                .map_err(|e| planning_error(e, options)),
            compute_time: t,
        });
    }
    Ok(Comparison {
        methods,
        goal,
        metric: planner.metric().to_string(),
        optimal: true,
    })
}

/// The table: one row per method.
pub fn comparison_table(robot: &Robot, metric: &Metric, c: &Comparison) -> String {
    let mut s = String::new();
    let _ = writeln!(
        s,
        "Comparison (same start, goal and {}; lengths in the {} metric; line = straight \
         segment between the end poses, orientation vs SLERP)",
        if c.optimal { "limits" } else { "duration" },
        c.metric
    );
    let _ = writeln!(
        s,
        "{:<18} {:>14} {:>10} {:>10} {:>10} {:>10} {:>10} {:>12} {:>10} {:>10}",
        "method",
        "length",
        "line (m)",
        "orient",
        "peak qd",
        "peak qdd",
        "peak qddd",
        "int jerk^2",
        "end (rad)",
        "time (ms)"
    );
    for m in &c.methods {
        let ms = m.compute_time.as_secs_f64() * 1e3;
        match &m.trajectory {
            Ok(traj) => {
                let dev = cartesian_deviation(traj);
                let peaks = peak_joint_values(traj);
                let last = traj.samples.last().expect("samples");
                let _ = writeln!(
                    s,
                    "{:<18} {:>14.9e} {:>10.3e} {:>10.3e} {:>10.4} {:>10.4} {:>10.4} {:>12.4e} {:>10.1e} {:>10.3}",
                    m.name,
                    sampled_path_length(robot, metric, traj),
                    dev.line_distance,
                    dev.orientation,
                    peaks.velocity.0,
                    peaks.acceleration.0,
                    peaks.jerk.0,
                    peaks.integrated_squared_jerk,
                    last.q.sub(&c.goal).max_abs(),
                    ms
                );
            }
            Err(e) => {
                let _ = writeln!(s, "{:<18} failed after {ms:.3} ms: {e}", m.name);
            }
        }
    }
    if c.optimal {
        let _ = writeln!(
            s,
            "time-optimal under the same limits (each method's path, the fastest rest-to-rest \
             law along it):"
        );
        for m in &c.methods {
            if let Ok(traj) = &m.trajectory {
                let _ = writeln!(s, "  {:<16} T = {:.6} s", m.name, traj.duration);
            }
        }
    }
    let _ = writeln!(
        s,
        "units: peak qd rad/s, qdd rad/s^2, qddd rad/s^3, int jerk^2 = integral |qddd|^2 dt \
         (rad^2/s^5), orient rad; joint linear has velocity steps at t = 0 and T (not samples); \
         the Cartesian line's derivatives are finite differences of its IK samples"
    );
    if let (Some(Ok(geo)), Some(Ok(line))) = (
        c.methods.first().map(|m| &m.trajectory),
        c.methods
            .iter()
            .find(|m| m.name == "cartesian line+IK")
            .map(|m| &m.trajectory),
    ) {
        let gap = geo
            .samples
            .iter()
            .zip(&line.samples)
            .map(|(a, b)| a.q.sub(&b.q).max_abs())
            .fold(0.0, f64::max);
        let _ = writeln!(
            s,
            "geodesic vs Cartesian line+IK: largest joint difference at the samples {gap:.3e} rad \
             (the pose-metric geodesic is the straight line at constant speed, \
             docs/design.md section 4)"
        );
    }
    s
}

/// Overlay plots into `dir`: `compare_tool_path` (x-y projection, distance from the line,
/// x, y, z and the tool speed against t) and
/// `compare_joints` (each joint's position against t), SVG and PNG.
pub fn write_comparison_figures(c: &Comparison, dir: &Path) -> Result<Vec<PathBuf>, CliError> {
    let ok: Vec<(&str, &Trajectory)> = c
        .methods
        .iter()
        .filter_map(|m| m.trajectory.as_ref().ok().map(|t| (m.name, t)))
        .collect();
    let times: Vec<Vec<f64>> = ok
        .iter()
        .map(|(_, t)| t.samples.iter().map(|s| s.t).collect())
        .collect();
    let coordinate = |k: usize| -> Vec<Series> {
        ok.iter()
            .zip(&times)
            .map(|((name, traj), t)| {
                Series::new(
                    *name,
                    &t[..],
                    traj.samples
                        .iter()
                        .map(|s| s.tool.position[k])
                        .collect::<Vec<_>>(),
                )
            })
            .collect()
    };
    let xy: Vec<Series> = ok
        .iter()
        .map(|(name, traj)| {
            Series::new(
                *name,
                traj.samples
                    .iter()
                    .map(|s| s.tool.position.x)
                    .collect::<Vec<_>>(),
                traj.samples
                    .iter()
                    .map(|s| s.tool.position.y)
                    .collect::<Vec<_>>(),
            )
        })
        .collect();
    let speed: Vec<Series> = ok
        .iter()
        .zip(&times)
        .map(|((name, traj), t)| {
            Series::new(
                *name,
                &t[..],
                traj.samples
                    .iter()
                    .map(|s| s.tool.velocity.linear.norm())
                    .collect::<Vec<_>>(),
            )
        })
        .collect();
    let line_distance: Vec<Series> = ok
        .iter()
        .zip(&times)
        .map(|((name, traj), t)| {
            let p0 = traj.samples[0].tool.position;
            let d = traj.samples.last().expect("samples").tool.position - p0;
            let len2 = d.norm_squared();
            let y: Vec<f64> = traj
                .samples
                .iter()
                .map(|s| {
                    let r = s.tool.position - p0;
                    let u = if len2 > 0.0 {
                        (r.dot(&d) / len2).clamp(0.0, 1.0)
                    } else {
                        0.0
                    };
                    (r - d * u).norm() * 1e3
                })
                .collect();
            Series::new(*name, &t[..], y)
        })
        .collect();
    let panel = |title: &str, x: &str, y: &str, series| Panel {
        title: title.into(),
        x_label: x.into(),
        y_label: y.into(),
        series,
    };
    let tool = Figure {
        // Short enough for the figure's width; the geodesic and the Cartesian line coincide, as
        // do the paths of the two joint-space methods.
        title: "Tool path: geodesic vs joint-space and Cartesian methods".into(),
        columns: 2,
        panels: vec![
            panel("x-y projection", "x (m)", "y (m)", xy),
            panel(
                "distance from the straight line",
                "t (s)",
                "distance (mm)",
                line_distance,
            ),
            panel("x", "t (s)", "x (m)", coordinate(0)),
            panel("y", "t (s)", "y (m)", coordinate(1)),
            panel("z", "t (s)", "z (m)", coordinate(2)),
            panel("path speed", "t (s)", "|v| (m/s)", speed),
        ],
    };
    let n = c.goal.len();
    let names = ok
        .first()
        .map(|(_, t)| t.joint_names.clone())
        .unwrap_or_default();
    let joints = Figure {
        title: "Joint positions: geodesic vs joint-space and Cartesian methods".into(),
        columns: 3,
        panels: (0..n)
            .map(|j| {
                panel(
                    names.get(j).map_or("joint", |s| s.as_str()),
                    "t (s)",
                    "q (rad)",
                    ok.iter()
                        .zip(&times)
                        .map(|((name, traj), t)| {
                            Series::new(
                                *name,
                                &t[..],
                                traj.samples.iter().map(|s| s.q[j]).collect::<Vec<_>>(),
                            )
                        })
                        .collect(),
                )
            })
            .collect(),
    };
    let mut written = Vec::new();
    for (stem, figure) in [("compare_tool_path", &tool), ("compare_joints", &joints)] {
        let (svg, png) =
            write_figure(figure, &dir.join(stem)).map_err(|e| CliError::Plot(e.to_string()))?;
        written.push(svg);
        written.push(png);
    }
    Ok(written)
}

/// Compares, writes the figures into `out_dir` and the HTML report `html`, and returns the
/// table followed by the files written. Every
/// method's length is measured in the planner's metric.
pub fn run(
    planner: &Planner,
    start: &[f64],
    goal: Endpoint,
    out_dir: &Path,
    html: Option<&Path>,
) -> Result<String, CliError> {
    let c = compare(planner, start, goal)?;
    let (robot, options) = (planner.robot(), planner.options());
    let duration = if c.optimal {
        "time-optimal".to_string()
    } else {
        format!("T = {} s", options.duration)
    };
    let mut report = format!(
        "robot {} ({} joints), {duration}, {} Hz, geodesic integrator {}\n",
        robot.name(),
        robot.dof(),
        options.rate,
        describe_integrator(&options.integrator)
    );
    report.push_str(&comparison_table(robot, planner.metric(), &c));
    if let Some(path) = html {
        crate::report::write_comparison_report(path, planner, &c, &report)?;
    }
    for path in write_comparison_figures(&c, out_dir)?
        .iter()
        .map(|p| p.as_path())
        .chain(html)
    {
        let _ = writeln!(report, "wrote {}", path.display());
    }
    Ok(report)
}
