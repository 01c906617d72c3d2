//! Seeded random planning cases and their oracle, shared by `tests/random_suite.rs` (a few
//! hundred cases in `cargo test`) and `examples/random_suite.rs` (as many as asked for).
//!
//! A case is a robot (a random DH chain of 2 to 12 joints, a built-in arm or a vendored URDF),
//! two ends inside the limits (the goal sometimes as the tool pose of a configuration), a
//! metric in the `parse_metric` grammar and random options. [`run_case`] plans it under
//! `catch_unwind` and judges the outcome: a success must have finite samples, the exact sample
//! count, both ends met and, for a 6-joint arm in the pure pose metric (any integrator, RK4
//! included), the tool on the straight line to 1e-8 m; a failure must be a typed error; nothing may
//! panic.
#![allow(dead_code)] // The test and the example use different parts.

use geotraj::geodesic::{BoundaryValueMethod, Dopri5Options, Integrator};
use geotraj::kinematics::forward_kinematics;
use geotraj::planner::{Endpoint, LimitPolicy, PlanOptions, Planner, PoseEndOptions};
use geotraj::robot::builtin::{builtin_robot, BUILTIN_ROBOTS};
use geotraj::robot::dh::{robot_from_dh, DhConvention, DhRow};
use geotraj::robot::urdf::robot_from_urdf;
use geotraj::robot::{JointKind, JointLimits};
use geotraj::time_law::TimeLaw;
use geotraj::trajectory::{cartesian_deviation, Trajectory};
use geotraj::Robot;
use nalgebra::IsometryMatrix3;
use rand::rngs::StdRng;
use rand::{RngExt, SeedableRng};
use std::panic::{catch_unwind, AssertUnwindSafe};
use std::time::{Duration, Instant};

/// The vendored URDFs and their tips.
const URDFS: [(&str, &str); 4] = [
    ("panda.urdf", "panda_link8"),
    ("ur5.urdf", "tool0"),
    ("kuka_iiwa.urdf", "lbr_iiwa_link_7"),
    ("kuka_kr16_2.urdf", "tool0"),
];

/// The metric texts a case draws from (`parse_metric` grammar).
const METRICS: [&str; 9] = [
    "pose",
    "joint",
    "pose+joint",
    "pose+0.01*joint",
    "pose + 1e-4*joint",
    "kinetic",
    "pose+1e-3*kinetic",
    "joint+kinetic",
    "0.5*pose+2*joint",
];

/// The robots a case draws from, loaded once.
pub struct Robots {
    /// The built-in arms.
    pub builtin: Vec<Robot>,
    /// The vendored URDF arms.
    pub urdf: Vec<Robot>,
}

impl Robots {
    /// Loads the built-in arms and the vendored URDFs.
    pub fn load() -> Robots {
        let dir = concat!(env!("CARGO_MANIFEST_DIR"), "/tests/data/robots/");
        Robots {
            builtin: BUILTIN_ROBOTS
                .iter()
                .map(|b| builtin_robot(b.name).expect("a built-in robot"))
                .collect(),
            urdf: URDFS
                .iter()
                .map(|(file, tip)| {
                    let text = std::fs::read_to_string(format!("{dir}{file}")).expect("URDF");
                    robot_from_urdf(&text, None, Some(tip)).expect("a vendored URDF")
                })
                .collect(),
        }
    }
}

/// A random DH chain of 2 to 12 joints (revolute, one in five prismatic), random limits.
fn random_chain(rng: &mut StdRng, index: u64) -> Robot {
    let n = rng.random_range(2..=12usize);
    let rows: Vec<DhRow> = (0..n)
        .map(|i| {
            let prismatic = rng.random_range(0..5) == 0;
            let alpha = match rng.random_range(0..4) {
                0 => 0.0,
                1 => std::f64::consts::FRAC_PI_2,
                2 => -std::f64::consts::FRAC_PI_2,
                _ => rng.random_range(-3.0..3.0),
            };
            let span = if prismatic {
                rng.random_range(0.05..0.5)
            } else {
                rng.random_range(0.5..std::f64::consts::PI)
            };
            DhRow {
                name: format!("j{}", i + 1),
                kind: if prismatic {
                    JointKind::Prismatic
                } else {
                    JointKind::Revolute
                },
                alpha,
                a: rng.random_range(0.0..0.5),
                d: rng.random_range(0.0..0.4),
                theta_offset: rng.random_range(-1.0..1.0),
                limits: JointLimits::position(-span, span),
            }
        })
        .collect();
    let convention = if rng.random_range(0..2) == 0 {
        DhConvention::Modified
    } else {
        DhConvention::Standard
    };
    robot_from_dh(
        &format!("random-{index}"),
        "random DH chain",
        convention,
        &rows,
        IsometryMatrix3::identity(),
    )
    .expect("a valid random chain")
}

/// A configuration inside the limits (infinite limits clipped to +-pi).
fn random_q(robot: &Robot, rng: &mut StdRng) -> Vec<f64> {
    robot
        .joints()
        .iter()
        .map(|j| {
            let lo = j.limits.lower.max(-std::f64::consts::PI);
            let hi = j.limits.upper.min(std::f64::consts::PI);
            rng.random_range(lo..=hi)
        })
        .collect()
}

/// One case.
pub struct Case {
    /// Seed of the case (it is rebuilt from this alone).
    pub seed: u64,
    /// The robot.
    pub robot: Robot,
    /// The start configuration.
    pub start: Vec<f64>,
    /// The goal configuration (for a pose goal: the configuration whose tool pose it is).
    pub goal: Vec<f64>,
    /// The goal given as the tool pose of `goal`.
    pub pose_goal: bool,
    /// The metric's text.
    pub metric: &'static str,
    /// Length scale `L` (m).
    pub length_scale: f64,
    /// Default joint weight.
    pub lambda: f64,
    /// Everything else.
    pub options: PlanOptions,
}

impl Case {
    /// The case of `seed`, drawing robots from `robots`.
    pub fn new(seed: u64, robots: &Robots, budget: Duration) -> Case {
        let mut rng = StdRng::seed_from_u64(seed);
        let robot = match rng.random_range(0..10) {
            0..=3 => random_chain(&mut rng, seed),
            4..=6 => robots.builtin[rng.random_range(0..robots.builtin.len())].clone(),
            _ => robots.urdf[rng.random_range(0..robots.urdf.len())].clone(),
        };
        let start = random_q(&robot, &mut rng);
        // A short move, a long one, or anything in between: the goal moves toward a random
        // configuration by a random fraction.
        let far = random_q(&robot, &mut rng);
        let fraction = 10f64.powf(rng.random_range(-2.0..0.0));
        let goal: Vec<f64> = start
            .iter()
            .zip(&far)
            .map(|(a, b)| a + fraction * (b - a))
            .collect();
        let pose_goal = rng.random_range(0..5) == 0;
        let metric = METRICS[rng.random_range(0..METRICS.len())];
        let length_scale = [1e-3, 1e-2, 1.0][rng.random_range(0..3)];
        let lambda = 10f64.powf(rng.random_range(-4.0..0.0));
        let duration = [0.5, 1.0, 2.5, 5.0, 7.3][rng.random_range(0..5)];
        let rate = [10.0, 33.0, 100.0, 250.0][rng.random_range(0..4)];
        let time_law =
            [TimeLaw::Uniform, TimeLaw::Quintic, TimeLaw::Septic][rng.random_range(0..3)];
        let integrator = match rng.random_range(0..4) {
            0 => Integrator::Rk4 {
                steps: rng.random_range(500..3000),
            },
            1 => Integrator::Dopri5(Dopri5Options {
                rtol: 1e-10,
                atol: 1e-10,
                ..Default::default()
            }),
            _ => Integrator::default(),
        };
        let method = [
            BoundaryValueMethod::Auto,
            BoundaryValueMethod::Auto,
            BoundaryValueMethod::Shooting,
            BoundaryValueMethod::Collocation,
        ][rng.random_range(0..4)];
        let options = PlanOptions {
            metric: None,
            duration,
            rate,
            time_law,
            integrator,
            tolerance: 1e-10,
            method,
            pose_end: PoseEndOptions {
                regularization: Some(lambda),
                ..Default::default()
            },
            limit_policy: LimitPolicy::Report,
            max_solve_time: Some(budget),
            ..Default::default()
        };
        Case {
            seed,
            robot,
            start,
            goal,
            pose_goal,
            metric,
            length_scale,
            lambda,
            options,
        }
    }
}

/// How a case ended.
#[derive(Debug)]
pub enum Outcome {
    /// Planned, and every check of the oracle held.
    Success,
    /// A typed error: its variant's name and message.
    Error {
        /// The variant (`Singularity`, `SolveTimeExceeded`, ...).
        kind: String,
        /// The message.
        message: String,
    },
    /// The oracle found a wrong answer.
    Wrong(String),
    /// The planner panicked.
    Panic(String),
}

/// The variant name of an error (the first word of its `Debug` form).
fn variant(e: &geotraj::Error) -> String {
    let debug = format!("{e:?}");
    let end = debug
        .find(|c: char| !c.is_alphanumeric() && c != '_')
        .unwrap_or(debug.len());
    let name = &debug[..end];
    match e {
        geotraj::Error::Robot(r) => format!("Robot({})", variant_of_debug(&format!("{r:?}"))),
        geotraj::Error::Ik(i) => format!("Ik({})", variant_of_debug(&format!("{i:?}"))),
        _ => name.to_string(),
    }
}

fn variant_of_debug(debug: &str) -> String {
    let end = debug
        .find(|c: char| !c.is_alphanumeric() && c != '_')
        .unwrap_or(debug.len());
    debug[..end].to_string()
}

/// The number of samples at `rate` over `[0, T]`: `k / rate` for every `k` with
/// `k / rate <= T`, and `T` itself when it is not one of them (to 1e-9 relative).
fn expected_samples(duration: f64, rate: f64) -> usize {
    let mut k = 0usize;
    while (k + 1) as f64 / rate <= duration * (1.0 + 1e-12) {
        k += 1;
    }
    let last = k as f64 / rate;
    if (duration - last).abs() <= 1e-9 * duration {
        k + 1
    } else {
        k + 2
    }
}

/// Checks a successful plan; `None` when every check holds, else what failed.
fn judge(case: &Case, traj: &Trajectory, target: Option<&IsometryMatrix3<f64>>) -> Option<String> {
    let o = &case.options;
    let expected = expected_samples(o.duration, o.rate);
    if traj.samples.len() != expected {
        return Some(format!(
            "{} samples, expected {expected}",
            traj.samples.len()
        ));
    }
    for s in &traj.samples {
        let finite = [&s.q, &s.qd, &s.qdd, &s.qddd]
            .iter()
            .all(|v| v.iter().all(|x| x.is_finite()))
            && s.tool.position.iter().all(|x| x.is_finite())
            && s.tool.rotation.iter().all(|x| x.is_finite());
        if !finite || !s.t.is_finite() {
            return Some(format!("a non-finite value in the sample at t = {}", s.t));
        }
    }
    let first = &traj.samples[0];
    let last = traj.samples.last().expect("samples");
    if first.t != 0.0 || last.t != o.duration {
        return Some(format!("times from {} to {}", first.t, last.t));
    }
    let start_error = first
        .q
        .iter()
        .zip(&case.start)
        .map(|(a, b)| (a - b).abs())
        .fold(0.0, f64::max);
    if start_error > 1e-12 {
        return Some(format!("start missed by {start_error:e}"));
    }
    match target {
        None => {
            let goal_error = last
                .q
                .iter()
                .zip(&case.goal)
                .map(|(a, b)| (a - b).abs())
                .fold(0.0, f64::max);
            // The boundary-value tolerance (1e-10) and the sampling's rounding.
            if goal_error > 1e-9 {
                return Some(format!("goal missed by {goal_error:e} rad"));
            }
        }
        Some(pose) => {
            let dp = (last.tool.position - pose.translation.vector).norm();
            let dr = (last.tool.rotation - pose.rotation.matrix()).abs().max();
            if dp > 1e-8 || dr > 1e-8 {
                return Some(format!("goal pose missed by {dp:e} m, {dr:e} in R"));
            }
        }
    }
    // The straight-line oracle holds for every integrator: fixed-step RK4 estimates its own
    // error and fails with `Rk4StepsTooFew` rather than return a path off the line.
    if case.robot.dof() == 6 && case.metric == "pose" {
        let line = cartesian_deviation(traj).line_distance;
        if line > 1e-8 {
            return Some(format!("the tool leaves the straight line by {line:e} m"));
        }
    }
    None
}

/// The result of one case.
pub struct Run {
    /// How it ended.
    pub outcome: Outcome,
    /// Wall time.
    pub elapsed: Duration,
}

/// Plans `case` under `catch_unwind` and judges it.
pub fn run_case(case: &Case) -> Run {
    let t0 = Instant::now();
    let result = catch_unwind(AssertUnwindSafe(|| {
        let metric = geotraj::metric::parse_metric(
            case.metric,
            case.robot.dof(),
            case.length_scale,
            case.lambda,
        )
        .map_err(|e| Outcome::Error {
            kind: "MetricSpec".into(),
            message: e.to_string(),
        })?;
        let options = PlanOptions {
            metric: Some(metric),
            ..case.options.clone()
        };
        let planner = Planner::new(&case.robot, options);
        let target = case
            .pose_goal
            .then(|| forward_kinematics(&case.robot, &case.goal));
        let goal = match target {
            Some(pose) => Endpoint::Pose(pose),
            None => Endpoint::Joints(case.goal.clone()),
        };
        let plan = planner
            .plan(case.start.clone(), goal)
            .map_err(|e| Outcome::Error {
                kind: variant(&e),
                message: e.to_string(),
            })?;
        Ok::<_, Outcome>(match judge(case, &plan.trajectory, target.as_ref()) {
            None => Outcome::Success,
            Some(why) => Outcome::Wrong(why),
        })
    }));
    let outcome = match result {
        Ok(Ok(o)) | Ok(Err(o)) => o,
        Err(payload) => Outcome::Panic(
            payload
                .downcast_ref::<String>()
                .cloned()
                .or_else(|| payload.downcast_ref::<&str>().map(|s| s.to_string()))
                .unwrap_or_default(),
        ),
    };
    Run {
        outcome,
        elapsed: t0.elapsed(),
    }
}
