//! The front door: `Planner::plan` against the algorithms it assembles (the same solve and
//! sampling done by hand), its policies (default metric, limits, pose ends) and its errors.

mod common;

use geotraj::geodesic::Guards;
use geotraj::kinematics::forward_kinematics;
use geotraj::metric::{Metric, MetricTerm};
use geotraj::paper::{DURATION, TABLE3_GOAL, TABLE3_START};
use geotraj::planner::{
    default_metric, BranchChoice, Endpoint, LimitPolicy, PlanOptions, Planner, DEFAULT_LAMBDA,
    DEFAULT_LENGTH_SCALE,
};
use geotraj::robot::builtin::{panda, rs06l, ur5};
use geotraj::trajectory::{sample_trajectory, SamplingOptions};
use geotraj::Error;

fn paper_options() -> PlanOptions {
    PlanOptions {
        duration: DURATION,
        ..Default::default()
    }
}

#[test]
fn a_joint_move_is_the_solve_and_the_sampling_done_by_hand_to_the_bit() {
    let common::PaperMove {
        robot,
        metric,
        geodesic,
    } = common::paper_move();
    let plan = Planner::new(&robot, paper_options())
        .plan(TABLE3_START, TABLE3_GOAL)
        .expect("the paper's move plans");
    assert_eq!(metric, Metric::pose(DEFAULT_LENGTH_SCALE));
    let by_hand = sample_trajectory(
        &robot,
        &metric,
        &geodesic,
        &SamplingOptions::uniform(DURATION, 1000.0),
        &Guards::default(),
    )
    .expect("samples");
    assert_eq!(plan.trajectory, by_hand);
    assert_eq!(plan.metric, metric);
    assert_eq!(plan.trajectory.samples.len(), 5001);
    assert_eq!(plan.start(), &TABLE3_START[..]);
    assert_eq!(plan.goal(), &TABLE3_GOAL[..]);
    assert!(plan.branches.is_none());
    assert!(plan.limit_violation.is_none());
    assert!(plan.report().residual <= 1e-10, "{:?}", plan.report());
}

#[test]
fn the_default_metric_is_the_pose_metric_up_to_six_joints_and_regularized_beyond() {
    let six = rs06l();
    assert_eq!(default_metric(&six), Metric::pose(DEFAULT_LENGTH_SCALE));
    let seven = panda();
    let m = default_metric(&seven);
    assert_eq!(m.terms().len(), 2);
    assert!(
        matches!(m.terms()[0].term, MetricTerm::Pose(p) if p.length_scale == DEFAULT_LENGTH_SCALE)
    );
    assert!(matches!(m.terms()[1].term, MetricTerm::Joint(_)));
    assert_eq!(m.terms()[1].weight, DEFAULT_LAMBDA);
    // The pose metric alone is rank-deficient on 7 joints; the default plans.
    let q0 = [0.0, -0.3, 0.0, -2.0, 0.0, 1.8, 0.8];
    let q1 = [0.3, -0.1, 0.2, -1.8, 0.1, 1.9, 0.6];
    let plan = Planner::new(&seven, PlanOptions::default())
        .plan(q0, q1)
        .expect("the regularized default plans on 7 joints");
    let last = plan.trajectory.samples.last().expect("samples");
    let err = last
        .q
        .iter()
        .zip(q1)
        .map(|(a, b)| (a - b).abs())
        .fold(0.0, f64::max);
    assert!(err <= 1e-9, "endpoint error {err}");
    let pose_only = PlanOptions {
        metric: Some(Metric::pose(DEFAULT_LENGTH_SCALE)),
        ..Default::default()
    };
    let e = Planner::new(&seven, pose_only).plan(q0, q1).unwrap_err();
    assert!(
        matches!(e, Error::RankDeficientMetric { joints: 7, rank: 6 }),
        "{e}"
    );
}

#[test]
fn a_pose_goal_chooses_the_starts_own_branch_and_reaches_the_pose() {
    let robot = rs06l();
    let pose = forward_kinematics(&robot, &TABLE3_GOAL);
    let plan = Planner::new(&robot, paper_options())
        .plan(TABLE3_START, pose)
        .expect("plans to the pose");
    let Some(BranchChoice::Goal(selection)) = &plan.branches else {
        panic!("a pose goal reports its branch selection");
    };
    assert!(selection.branches.len() >= 2, "several IK branches");
    let gap = plan
        .goal()
        .iter()
        .zip(TABLE3_GOAL)
        .map(|(a, b)| (a - b).abs())
        .fold(0.0, f64::max);
    assert!(gap < 1e-9, "the chosen branch is Table 3's goal: {gap}");
    let reached = forward_kinematics(&robot, &plan.trajectory.samples.last().unwrap().q);
    assert!((reached.translation.vector - pose.translation.vector).norm() < 1e-9);
}

#[test]
fn a_pose_start_is_the_reversed_pose_goal() {
    let robot = rs06l();
    let planner = Planner::new(&robot, paper_options());
    let pose = forward_kinematics(&robot, &TABLE3_START);
    let plan = planner
        .plan(pose, TABLE3_GOAL)
        .expect("plans from the pose");
    assert!(matches!(plan.branches, Some(BranchChoice::Start(_))));
    let gap = plan
        .start()
        .iter()
        .zip(TABLE3_START)
        .map(|(a, b)| (a - b).abs())
        .fold(0.0, f64::max);
    assert!(gap < 1e-9, "the chosen start is Table 3's start: {gap}");
    assert_eq!(plan.goal(), &TABLE3_GOAL[..]);
    let mut outside = TABLE3_GOAL;
    outside[1] = -3.5;
    let e = planner.plan(pose, outside).unwrap_err();
    assert!(
        matches!(&e, Error::OutsideLimits { what, joint: 2, .. } if what == "goal"),
        "the goal of a pose start is named as the goal: {e}"
    );
    let e = planner.plan(pose, pose).unwrap_err();
    assert!(matches!(e, Error::PoseAtBothEnds), "{e}");
    assert!(
        e.to_string().contains("needs a configuration at one end"),
        "{e}"
    );
}

#[test]
fn limits_along_the_path_fail_the_plan_or_are_reported() {
    // UR5: 180 deg/s on every joint; a 3 rad move of joint 1 in 0.5 s needs 6 rad/s.
    let robot = ur5();
    let q0 = [0.0, -1.2, 1.2, -1.5, -1.5, 0.0];
    let q1 = [3.0, -1.2, 1.2, -1.5, -1.5, 0.0];
    let fast = PlanOptions {
        metric: Some(Metric::joint(6)),
        duration: 0.5,
        ..Default::default()
    };
    let e = Planner::new(&robot, fast.clone()).plan(q0, q1).unwrap_err();
    let Error::LimitViolation {
        kind,
        joint,
        value,
        limit,
        ..
    } = e
    else {
        panic!("expected a velocity violation, got {e}");
    };
    assert_eq!((kind, joint), ("velocity", 1));
    assert!((limit - std::f64::consts::PI).abs() < 1e-12, "{limit}");
    assert!(
        (value - 6.0).abs() < 1e-9,
        "the joint line at 3 rad / 0.5 s: {value}"
    );
    let reported = Planner::new(
        &robot,
        PlanOptions {
            limit_policy: LimitPolicy::Report,
            ..fast
        },
    )
    .plan(q0, q1)
    .expect("reported, not refused");
    assert!(matches!(
        reported.limit_violation,
        Some(Error::LimitViolation {
            kind: "velocity",
            joint: 1,
            ..
        })
    ));
}

#[test]
fn bad_options_and_ends_are_refused_before_any_work() {
    let robot = rs06l();
    let with = |o: PlanOptions| Planner::new(&robot, o).plan(TABLE3_START, TABLE3_GOAL);
    let e = with(PlanOptions {
        duration: -1.0,
        ..Default::default()
    })
    .unwrap_err();
    assert!(
        matches!(e, Error::InvalidParameter { name: "duration", value, .. } if value == -1.0),
        "{e}"
    );
    let e = with(PlanOptions {
        rate: f64::NAN,
        ..Default::default()
    })
    .unwrap_err();
    assert!(
        matches!(
            e,
            Error::InvalidParameter {
                name: "sample rate",
                ..
            }
        ),
        "{e}"
    );
    let e = with(PlanOptions {
        tolerance: 0.0,
        ..Default::default()
    })
    .unwrap_err();
    assert!(
        matches!(
            e,
            Error::InvalidParameter {
                name: "boundary-value tolerance",
                ..
            }
        ),
        "{e}"
    );
    let planner = Planner::new(&robot, PlanOptions::default());
    let e = planner.plan([0.0; 5], TABLE3_GOAL).unwrap_err();
    assert!(
        matches!(
            e,
            Error::JointCount {
                expected: 6,
                got: 5,
                ..
            }
        ),
        "{e}"
    );
    let mut outside = TABLE3_GOAL;
    outside[2] = 4.0;
    let e = planner.plan(TABLE3_START, outside).unwrap_err();
    assert!(
        matches!(e, Error::OutsideLimits { joint: 3, value, .. } if value == 4.0),
        "{e}"
    );
    let e = planner
        .plan(Endpoint::Joints(vec![f64::NAN; 6]), TABLE3_GOAL)
        .unwrap_err();
    assert!(matches!(e, Error::NotFinite { joint: 1, .. }), "{e}");
}
