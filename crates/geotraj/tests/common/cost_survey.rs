//! The cost survey of seeded random moves (issue 22, floor 6): the arms, metrics and moves of
//! `examples/cost_survey.rs`, kept with the tests' shared code so that a test on a small
//! sample can use the same cases.
//!
//! An arm is a built-in robot, a vendored URDF or a seeded random DH chain of 7 to 12 joints;
//! each is surveyed in every metric that applies to it: `pose` (6 joints or fewer),
//! `pose+joint`, `kinetic`, `joint+kinetic` and `pose+1e-3*kinetic` (the last three where every
//! moving link has inertia). A move starts inside the limits (15 % of the range clear of them)
//! and moves every joint by up to 0.2, 1 or 2 rad (m for a prismatic joint: a tenth of that),
//! clamped 0.01 inside the limits.

use geotraj::geodesic::{solve_geodesic, BoundaryValueOptions, Deadline};
use geotraj::metric::{parse_metric, Metric};
use geotraj::robot::builtin::{builtin_robot, BUILTIN_ROBOTS};
use geotraj::robot::dh::{robot_from_dh, DhConvention, DhRow};
use geotraj::robot::urdf::robot_from_urdf;
use geotraj::robot::{JointKind, JointLimits};
use geotraj::Robot;
use nalgebra::IsometryMatrix3;
use rand::rngs::StdRng;
use rand::{RngExt, SeedableRng};
use std::time::{Duration, Instant};

/// The vendored URDFs and their tips.
const URDFS: [(&str, &str); 4] = [
    ("panda.urdf", "panda_link8"),
    ("ur5.urdf", "tool0"),
    ("kuka_iiwa.urdf", "lbr_iiwa_link_7"),
    ("kuka_kr16_2.urdf", "tool0"),
];

/// The metrics surveyed (`parse_metric` grammar, `L` = 1 mm, `lambda` = 1e-3).
pub const METRICS: [&str; 5] = [
    "pose",
    "pose+joint",
    "kinetic",
    "joint+kinetic",
    "pose+1e-3*kinetic",
];

/// The largest per-joint move of a case is drawn from these (rad).
const REACH: [f64; 3] = [0.2, 1.0, 2.0];

/// An arm of the survey.
pub struct Arm {
    /// Its name in the survey's table.
    pub name: String,
    /// The robot.
    pub robot: Robot,
}

/// A random DH chain of `n` revolute joints (its kinematics only: no inertia).
fn random_chain(n: usize, seed: u64) -> Robot {
    let mut rng = StdRng::seed_from_u64(seed);
    let rows: Vec<DhRow> = (0..n)
        .map(|i| DhRow {
            name: format!("j{}", i + 1),
            kind: JointKind::Revolute,
            alpha: [
                0.0,
                std::f64::consts::FRAC_PI_2,
                -std::f64::consts::FRAC_PI_2,
            ][rng.random_range(0..3)],
            a: rng.random_range(0.0..0.3),
            d: rng.random_range(0.0..0.3),
            theta_offset: rng.random_range(-1.0..1.0),
            limits: JointLimits::position(-2.9, 2.9),
        })
        .collect();
    robot_from_dh(
        &format!("chain-{n}-{seed}"),
        "random DH chain",
        DhConvention::Standard,
        &rows,
        IsometryMatrix3::identity(),
    )
    .expect("a valid random chain")
}

/// Every arm: the built-in robots, the vendored URDFs and `chains` random chains (7 to 12
/// joints, the last always 12).
pub fn arms(chains: usize) -> Vec<Arm> {
    let dir = concat!(env!("CARGO_MANIFEST_DIR"), "/tests/data/robots/");
    let mut arms: Vec<Arm> = BUILTIN_ROBOTS
        .iter()
        .map(|b| Arm {
            name: b.name.to_string(),
            robot: builtin_robot(b.name).expect("a built-in robot"),
        })
        .collect();
    for (file, tip) in URDFS {
        let text = std::fs::read_to_string(format!("{dir}{file}")).expect("a vendored URDF");
        arms.push(Arm {
            name: file.to_string(),
            robot: robot_from_urdf(&text, None, Some(tip)).expect("a vendored URDF"),
        });
    }
    for k in 0..chains {
        let n = if k + 1 == chains { 12 } else { 7 + k % 6 };
        let robot = random_chain(n, 100 + k as u64);
        arms.push(Arm {
            name: robot.name().to_string(),
            robot,
        });
    }
    arms
}

/// `text` as a metric for `robot`, or `None` where it does not apply (a pose-only metric on a
/// redundant arm, a kinetic term without inertia).
pub fn metric_for(robot: &Robot, text: &str) -> Option<Metric> {
    let metric = parse_metric(text, robot.dof(), 1e-3, 1e-3).ok()?;
    if metric.as_pure_pose().is_some() && robot.dof() > 6 {
        return None;
    }
    metric.validate(robot).ok()?;
    Some(metric)
}

/// The `count` moves of `robot` from `seed`.
pub fn moves(robot: &Robot, seed: u64, count: usize) -> Vec<(Vec<f64>, Vec<f64>)> {
    let mut rng = StdRng::seed_from_u64(seed);
    (0..count)
        .map(|_| {
            let reach = REACH[rng.random_range(0..REACH.len())];
            let q0: Vec<f64> = robot
                .joints()
                .iter()
                .map(|j| {
                    let (lo, hi) = (j.limits.lower.max(-3.0), j.limits.upper.min(3.0));
                    let margin = 0.15 * (hi - lo);
                    rng.random_range(lo + margin..hi - margin)
                })
                .collect();
            let q1: Vec<f64> = q0
                .iter()
                .zip(robot.joints())
                .map(|(x, j)| {
                    let d = if j.kind == JointKind::Prismatic {
                        0.1 * reach
                    } else {
                        reach
                    };
                    (x + rng.random_range(-d..d))
                        .clamp(j.limits.lower + 0.01, j.limits.upper - 0.01)
                })
                .collect();
            (q0, q1)
        })
        .collect()
}

/// One solve of the survey.
#[derive(Clone, Debug)]
pub struct Solve {
    /// The wall time of the solve.
    pub time: Duration,
    /// Right-hand-side (or residual) evaluations of a solved geodesic; `None` for an error.
    pub evaluations: Option<usize>,
    /// The error's message, if it failed.
    pub error: Option<String>,
}

/// Solves the move with `options` within `budget` (a move that takes longer counts as failed,
/// with [`geotraj::Error::SolveTimeExceeded`]), timing it.
pub fn solve(
    robot: &Robot,
    metric: &Metric,
    q0: &[f64],
    q1: &[f64],
    options: &BoundaryValueOptions,
    budget: Option<Duration>,
) -> Solve {
    let start = Instant::now();
    let mut options = *options;
    options.guards.deadline = budget.and_then(Deadline::after);
    let result = solve_geodesic(robot, metric, q0, q1, &options);
    let time = start.elapsed();
    match result {
        Ok(g) => Solve {
            time,
            evaluations: Some(g.report.evaluations),
            error: None,
        },
        Err(e) => Solve {
            time,
            evaluations: None,
            error: Some(e.to_string()),
        },
    }
}

/// The value at quantile `p` (0 to 1) of `x` (sorted in place; the nearest rank).
pub fn quantile<T: Copy + PartialOrd>(x: &mut [T], p: f64) -> T {
    x.sort_by(|a, b| a.partial_cmp(b).expect("comparable"));
    let k = ((p * x.len() as f64).ceil() as usize).clamp(1, x.len()) - 1;
    x[k]
}
