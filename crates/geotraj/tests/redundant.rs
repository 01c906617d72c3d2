//! Redundant arms: the Panda (7 joints) with the default regularized metric
//! `pose (L = 1 mm) + 1e-3 * joint` (docs/redundancy.md). Seeded random moves reach the goal,
//! keep the tool on the straight line and stay within the joint limits; the pose metric alone
//! is refused; the line distance scales like `lambda` as documented; and the limit check names
//! the joint, the time and the value.

use geotraj::geodesic::{solve_geodesic, BoundaryValueOptions, Guards};
use geotraj::metric::Metric;
use geotraj::robot::builtin::builtin_robot;
use geotraj::trajectory::{
    cartesian_deviation, check_limits, peak_joint_values, sample_trajectory, SamplingOptions,
    Trajectory,
};
use geotraj::{Error, Robot};
use rand::rngs::StdRng;
use rand::{RngExt, SeedableRng};

mod common;
use common::pose_plus_joint;

/// The stated bound on the tool's distance from the straight segment (m).
const LINE_DISTANCE_BOUND: f64 = 1e-6;

fn panda() -> Robot {
    builtin_robot("panda").unwrap()
}

/// An ordinary move: a start 20 % inside every joint range, a goal up to 0.3 rad away per joint
/// and 10 % inside the range.
fn random_move(robot: &Robot, rng: &mut StdRng) -> (Vec<f64>, Vec<f64>) {
    let mut q0 = Vec::new();
    let mut q1 = Vec::new();
    for j in robot.joints() {
        let (lo, hi) = (j.limits.lower, j.limits.upper);
        let span = hi - lo;
        let a = rng.random_range(lo + 0.2 * span..hi - 0.2 * span);
        let b = (a + rng.random_range(-0.3..0.3)).clamp(lo + 0.1 * span, hi - 0.1 * span);
        q0.push(a);
        q1.push(b);
    }
    (q0, q1)
}

fn plan(robot: &Robot, metric: &Metric, q0: &[f64], q1: &[f64]) -> Trajectory {
    let g = solve_geodesic(robot, metric, q0, q1, &BoundaryValueOptions::default())
        .unwrap_or_else(|e| panic!("{q0:?} -> {q1:?}: {e}"));
    assert!(g.report.residual <= 1e-10, "{:?}", g.report);
    sample_trajectory(
        robot,
        metric,
        &g,
        &SamplingOptions::uniform(5.0, 100.0),
        &Guards::default(),
    )
    .unwrap()
}

#[test]
fn random_panda_moves_reach_the_goal_on_the_line_within_the_limits() {
    let robot = panda();
    let metric = pose_plus_joint(7, 1e-3);
    let mut rng = StdRng::seed_from_u64(2024);
    let mut worst_line: f64 = 0.0;
    for _ in 0..8 {
        let (q0, q1) = random_move(&robot, &mut rng);
        let traj = plan(&robot, &metric, &q0, &q1);
        let last = traj.samples.last().unwrap();
        for i in 0..7 {
            assert!((last.q[i] - q1[i]).abs() <= 1e-10, "joint {}", i + 1);
        }
        assert_eq!(traj.samples[0].q.to_vec(), q0);
        let dev = cartesian_deviation(&traj);
        assert!(
            dev.line_distance < LINE_DISTANCE_BOUND,
            "{q0:?} -> {q1:?}: {dev:?}"
        );
        worst_line = worst_line.max(dev.line_distance);
        // Position and velocity limits at every sample.
        check_limits(&robot, &traj).unwrap();
        // The self-motion is modest: the joint term keeps the joints near their straight line
        // (no joint moves faster than 3x the fastest joint of the joint-space line).
        let joint_line_speed = q0
            .iter()
            .zip(&q1)
            .map(|(a, b)| (b - a).abs() / 5.0)
            .fold(0.0, f64::max);
        let peak = peak_joint_values(&traj).velocity.0;
        assert!(peak <= 3.0 * joint_line_speed.max(0.01), "{peak} rad/s");
    }
    assert!(worst_line > 0.0, "a redundant arm leaves the line a little");
}

#[test]
fn fifty_random_panda_moves_all_converge_on_the_line() {
    // A solver that converges on most ordinary moves is not enough (with difference steps of
    // 1e-7 instead of 1e-5 in the shooting Jacobian, 7 of these 50 failed).
    let robot = panda();
    let metric = pose_plus_joint(7, 1e-3);
    let mut rng = StdRng::seed_from_u64(123);
    for k in 0..50 {
        let (q0, q1) = random_move(&robot, &mut rng);
        let traj = plan(&robot, &metric, &q0, &q1);
        let last = traj.samples.last().unwrap();
        for i in 0..7 {
            assert!(
                (last.q[i] - q1[i]).abs() <= 1e-10,
                "move {k}: joint {}",
                i + 1
            );
        }
        let dev = cartesian_deviation(&traj);
        assert!(dev.line_distance < LINE_DISTANCE_BOUND, "move {k}: {dev:?}");
    }
}

#[test]
fn the_pose_metric_alone_is_refused_for_seven_joints() {
    let robot = panda();
    let q0 = [0.0, -0.3, 0.0, -2.0, 0.0, 1.8, 0.5];
    let q1 = [0.2, -0.2, 0.1, -1.9, 0.1, 1.7, 0.4];
    let err = solve_geodesic(
        &robot,
        &Metric::pose(1e-3),
        &q0,
        &q1,
        &BoundaryValueOptions::default(),
    )
    .unwrap_err();
    assert_eq!(err, Error::RankDeficientMetric { joints: 7, rank: 6 });
    assert!(err.to_string().contains("pose + lambda * joint"));
    // With the joint term it solves.
    plan(&robot, &pose_plus_joint(7, 1e-3), &q0, &q1);
}

#[test]
fn the_line_distance_grows_like_lambda() {
    // docs/redundancy.md: the tool leaves the line by O(lambda L^2); ten times lambda gives
    // about ten times the distance.
    let robot = panda();
    let q0 = [0.3, -0.4, 0.2, -2.1, 0.3, 1.9, 0.6];
    let q1 = [0.5, -0.2, 0.0, -1.9, 0.5, 1.7, 0.4];
    let d = |lambda: f64| cartesian_deviation(&plan(&robot, &pose_plus_joint(7, lambda), &q0, &q1));
    let (small, large) = (d(1e-3), d(1e-2));
    let ratio = large.line_distance / small.line_distance;
    assert!(ratio > 5.0 && ratio < 20.0, "{small:?} {large:?}");
    let ratio = large.orientation / small.orientation;
    assert!(ratio > 5.0 && ratio < 20.0, "{small:?} {large:?}");
}

#[test]
fn limit_violations_name_the_joint_the_time_and_the_value() {
    let robot = panda();
    let metric = pose_plus_joint(7, 1e-3);
    let q0 = [0.0, -0.3, 0.0, -2.0, 0.0, 1.8, 0.5];
    let q1 = [0.2, -0.2, 0.1, -1.9, 0.1, 1.7, 0.4];
    let mut traj = plan(&robot, &metric, &q0, &q1);
    check_limits(&robot, &traj).unwrap();
    // A position beyond joint 4's upper limit (-0.0698 rad) at sample 30.
    let mut bad = traj.clone();
    bad.samples[30].q[3] = 0.1;
    match check_limits(&robot, &bad) {
        Err(Error::LimitViolation {
            kind: "position",
            joint: 4,
            name,
            t,
            value,
            limit,
        }) => {
            assert_eq!(name, "panda_joint4");
            assert_eq!(t, bad.samples[30].t);
            assert_eq!(value, 0.1);
            assert_eq!(limit, -0.0698);
        }
        other => panic!("expected a position violation, got {other:?}"),
    }
    // A speed beyond joint 6's 2.61 rad/s, the first in time of two.
    traj.samples[40].qd[5] = -3.0;
    traj.samples[45].qd[1] = 9.0;
    match check_limits(&robot, &traj) {
        Err(e @ Error::LimitViolation { .. }) => {
            let Error::LimitViolation {
                kind,
                joint,
                t,
                value,
                limit,
                ..
            } = &e
            else {
                unreachable!()
            };
            assert_eq!((*kind, *joint, *value, *limit), ("velocity", 6, -3.0, 2.61));
            assert_eq!(*t, traj.samples[40].t);
            let text = e.to_string();
            assert!(
                text.contains("joint 6 (panda_joint6)") && text.contains("-3"),
                "{text}"
            );
        }
        other => panic!("expected a velocity violation, got {other:?}"),
    }
}
