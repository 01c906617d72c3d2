//! `geotraj compare`: the geodesic beside the traditional methods for the same start, goal and
//! duration: joint-space linear interpolation, the joint-space quintic (`jtraj`), and the
//! Cartesian straight line with IK at every sample (Pilz `LIN`, `ctraj` + `ikine`). One table
//! and overlay plots.

use crate::error::CliError;
use crate::planning::{describe_integrator, plan, PlanRequest};
use crate::plot::{write_figure, Figure, Panel, Series};
use crate::pose_planning::{plan_to_pose, PoseGoalRequest};
use crate::summary::describe_metric;
use geotraj::baselines::{
    cartesian_line, joint_linear, joint_quintic, sampled_path_length, CartesianLineOptions,
};
use geotraj::geodesic::BoundaryValueMethod;
use geotraj::geodesic::Integrator;
use geotraj::kinematics::forward_kinematics;
use geotraj::linalg::JointVector;
use geotraj::metric::Metric;
use geotraj::trajectory::{cartesian_deviation, peak_joint_values, SamplingOptions, Trajectory};
use geotraj::Robot;
use nalgebra::IsometryMatrix3;
use std::fmt::Write as _;
use std::path::{Path, PathBuf};
use std::time::{Duration, Instant};

/// The goal of a comparison.
pub enum CompareGoal {
    /// A configuration.
    Joints(Vec<f64>),
    /// A tool pose (the geodesic chooses the branch; the joint-space methods go to it).
    Pose(IsometryMatrix3<f64>),
}

/// What to compare.
pub struct CompareRequest<'a> {
    /// The robot.
    pub robot: &'a Robot,
    /// The metric (of the geodesic, and of every method's length).
    pub metric: &'a Metric,
    /// Start configuration.
    pub start: &'a [f64],
    /// Goal.
    pub goal: CompareGoal,
    /// Duration (s).
    pub duration: f64,
    /// Sample rate (Hz).
    pub rate: f64,
    /// Integrator of the geodesic.
    pub integrator: Integrator,
    /// Endpoint tolerance of the geodesic.
    pub tolerance: f64,
    /// Weight of the regularizing joint term for pose goals.
    pub lambda: f64,
}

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
}

fn timed<T>(f: impl FnOnce() -> T) -> (T, Duration) {
    let t0 = Instant::now();
    let value = f();
    (value, t0.elapsed())
}

/// Plans the move with every method.
pub fn compare(req: &CompareRequest) -> Result<Comparison, CliError> {
    let sampling = SamplingOptions::uniform(req.duration, req.rate);
    sampling.validate()?;
    let start = req.robot.check_configuration("--from", req.start)?;
    let (geodesic, goal, goal_pose, geodesic_time) = match &req.goal {
        CompareGoal::Joints(q1) => {
            let q1 = req.robot.check_configuration("--to", q1)?;
            let planned = plan(&PlanRequest {
                robot: req.robot,
                metric: req.metric,
                start: &start,
                goal: &q1,
                sampling,
                integrator: req.integrator,
                tolerance: req.tolerance,
                method: BoundaryValueMethod::Auto,
            })?;
            let time = planned.solve_time + planned.sample_time;
            (
                planned.trajectory,
                q1,
                forward_kinematics(req.robot, &q1),
                time,
            )
        }
        CompareGoal::Pose(pose) => {
            let (planned, plan) = plan_to_pose(
                &PoseGoalRequest {
                    robot: req.robot,
                    metric: req.metric,
                    start: &start,
                    pose,
                    integrator: req.integrator,
                    tolerance: req.tolerance,
                    method: BoundaryValueMethod::Auto,
                    lambda: req.lambda,
                    all_branches: false,
                    allow_singular_goal: false,
                },
                &sampling,
            )?;
            let time = planned.solve_time + planned.sample_time;
            (planned.trajectory, plan.goal(), *pose, time)
        }
    };
    let mut methods = vec![MethodRun {
        name: "geodesic",
        trajectory: Ok(geodesic),
        compute_time: geodesic_time,
    }];
    let (linear, t) = timed(|| joint_linear(req.robot, &start, &goal, req.duration, req.rate));
    methods.push(MethodRun {
        name: "joint linear",
        trajectory: linear.map_err(CliError::from),
        compute_time: t,
    });
    let (quintic, t) = timed(|| joint_quintic(req.robot, &start, &goal, req.duration, req.rate));
    methods.push(MethodRun {
        name: "joint quintic",
        trajectory: quintic.map_err(CliError::from),
        compute_time: t,
    });
    let (line, t) = timed(|| {
        cartesian_line(
            req.robot,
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
        metric: describe_metric(req.metric),
    })
}

/// The table: one row per method.
pub fn comparison_table(robot: &Robot, metric: &Metric, c: &Comparison) -> String {
    let mut s = String::new();
    let _ = writeln!(
        s,
        "Comparison (same start, goal and duration; lengths in the {} metric; line = straight \
         segment between the end poses, orientation vs SLERP)",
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

/// Compares, and returns the table followed by the files written into `out_dir`.
pub fn run(req: &CompareRequest, out_dir: &Path) -> Result<String, CliError> {
    let c = compare(req)?;
    let mut report = format!(
        "robot {} ({} joints), T = {} s, {} Hz, geodesic integrator {}\n",
        req.robot.name(),
        req.robot.dof(),
        req.duration,
        req.rate,
        describe_integrator(&req.integrator)
    );
    report.push_str(&comparison_table(req.robot, req.metric, &c));
    for path in write_comparison_figures(&c, out_dir)? {
        let _ = writeln!(report, "wrote {}", path.display());
    }
    Ok(report)
}
