//! The metric chosen per move (`PlanOptions::auto_metric`, `--metric auto`): on a small seeded
//! sample of random moves within the limits of every built-in arm, the share planned (every
//! one, so at least 99 %), each plan checked against its own samples (ends, position and
//! velocity limits), the pose choice against the straight line and the plain pose planner,
//! the regularized choice against its formula; a pose goal; the paper's move unchanged; the
//! `"auto"` text of `NamedOptions`.

#[path = "common/random_moves.rs"]
mod random_moves;

use geotraj::kinematics::forward_kinematics;
use geotraj::metric::Metric;
use geotraj::paper::{TABLE3_GOAL, TABLE3_START};
use geotraj::planner::{
    default_metric, joint_term_scale, regularized, MetricChoice, NamedOptions, Plan, PlanOptions,
    PlanSummary, Planner, LAMBDA_LADDER,
};
use geotraj::robot::builtin::{builtin_robot, rs06l, BUILTIN_ROBOTS};
use geotraj::trajectory::cartesian_deviation;
use geotraj::Robot;
use random_moves::random_moves;

/// Moves per arm in the sample.
const MOVES: usize = 6;

fn auto_options() -> PlanOptions {
    PlanOptions {
        auto_metric: true,
        duration: 2.0,
        rate: 100.0,
        ..Default::default()
    }
}

/// The checks every auto plan must pass, from its samples.
fn check_plan(robot: &Robot, plan: &Plan, q0: &[f64], q1: &[f64]) {
    let samples = &plan.trajectory.samples;
    let (first, last) = (&samples[0].q, &samples.last().unwrap().q);
    for j in 0..robot.dof() {
        assert!((first[j] - q0[j]).abs() < 1e-12, "start joint {j}");
        assert!(
            (last[j] - q1[j]).abs() < 1e-8,
            "goal joint {j}: {} vs {}",
            last[j],
            q1[j]
        );
    }
    for s in samples {
        for (j, joint) in robot.joints().iter().enumerate() {
            assert!(
                joint.limits.contains(s.q[j]),
                "joint {j} at {} s: {}",
                s.t,
                s.q[j]
            );
            if let Some(v) = joint.limits.velocity {
                assert!(
                    s.qd[j].abs() <= v,
                    "joint {j} speed {} at {} s over {v}",
                    s.qd[j],
                    s.t
                );
            }
        }
    }
    let deviation = cartesian_deviation(&plan.trajectory).line_distance;
    let summary = PlanSummary::of(robot, plan);
    assert_eq!(summary.metric_choice, plan.metric_choice);
    assert_eq!(summary.line_distance, deviation);
    match plan.metric_choice.expect("auto names its choice") {
        MetricChoice::Pose => {
            assert_eq!(plan.metric, default_metric(robot));
            if robot.dof() == 6 {
                assert!(
                    deviation < 1e-8,
                    "the pose geodesic is the line: {deviation}"
                );
            }
        }
        MetricChoice::Regularized {
            lambda,
            joint_weight,
        } => {
            assert!(LAMBDA_LADDER.contains(&lambda), "{lambda}");
            let c = joint_term_scale(robot, &default_metric(robot), q0, q1);
            assert!((joint_weight - lambda * c).abs() <= 1e-12 * joint_weight);
            assert_eq!(
                plan.metric,
                regularized(&default_metric(robot), robot, joint_weight)
            );
        }
        MetricChoice::Joint => assert_eq!(plan.metric, Metric::joint(robot.dof())),
    }
}

#[test]
fn auto_plans_every_seeded_move_of_every_builtin_arm() {
    let (mut planned, mut total, mut not_pose) = (0, 0, 0);
    for b in BUILTIN_ROBOTS {
        let robot = builtin_robot(b.name).unwrap();
        let planner = Planner::new(&robot, auto_options());
        for (q0, q1) in random_moves(&robot, 5, MOVES) {
            total += 1;
            let plan = match planner.plan(q0.clone(), q1.clone()) {
                Ok(p) => p,
                Err(e) => {
                    eprintln!("{}: {q0:?} -> {q1:?}: {e}", b.name);
                    continue;
                }
            };
            planned += 1;
            check_plan(&robot, &plan, &q0, &q1);
            not_pose += usize::from(plan.metric_choice != Some(MetricChoice::Pose));
        }
    }
    // At least 99 % of the sample: with 42 moves, every one.
    assert!(100 * planned >= 99 * total, "{planned} of {total} planned");
    // The sample has moves without a pose geodesic (random moves change branch often).
    assert!(not_pose > 0);
}

#[test]
fn auto_takes_the_pose_geodesic_exactly_where_the_pose_planner_plans_on_spherical_wrist_arms() {
    for name in ["rs06l", "puma560", "kr6r900", "irb120"] {
        let robot = builtin_robot(name).unwrap();
        let auto = Planner::new(&robot, auto_options());
        let pose = Planner::new(
            &robot,
            PlanOptions {
                auto_metric: false,
                ..auto_options()
            },
        );
        for (q0, q1) in random_moves(&robot, 9, MOVES) {
            let a = auto.plan(q0.clone(), q1.clone()).expect("auto plans");
            match pose.plan(q0.clone(), q1.clone()) {
                Ok(p) => {
                    assert_eq!(a.metric_choice, Some(MetricChoice::Pose), "{name} {q0:?}");
                    assert_eq!(a.trajectory.samples, p.trajectory.samples);
                }
                Err(_) => assert_ne!(a.metric_choice, Some(MetricChoice::Pose)),
            }
        }
    }
}

#[test]
fn the_papers_move_is_the_pose_geodesic_under_auto_sample_for_sample() {
    let robot = rs06l();
    let options = PlanOptions {
        duration: 5.0,
        ..Default::default()
    };
    let plain = Planner::new(&robot, options.clone())
        .plan(TABLE3_START, TABLE3_GOAL)
        .unwrap();
    let auto = Planner::new(
        &robot,
        PlanOptions {
            auto_metric: true,
            ..options
        },
    )
    .plan(TABLE3_START, TABLE3_GOAL)
    .unwrap();
    assert_eq!(auto.metric_choice, Some(MetricChoice::Pose));
    assert_eq!(plain.trajectory.samples, auto.trajectory.samples);
}

#[test]
fn a_pose_goal_on_another_branch_plans_with_auto() {
    let robot = rs06l();
    // A goal pose whose nearest branches from the start all differ from the start's: the
    // shoulder turned to the back (joint 1 by pi, the arm over the top).
    let q0 = [0.3, -0.4, -2.0, 0.3, -0.6, 0.2];
    let q1 = [0.5, -0.2, -1.7, 0.6, 0.7, -0.3];
    let goal = forward_kinematics(&robot, &q1);
    let plan = Planner::new(&robot, auto_options())
        .plan(q0, goal)
        .expect("auto plans a pose goal");
    let end = forward_kinematics(&robot, &plan.trajectory.samples.last().unwrap().q);
    let miss = (end.translation.vector - goal.translation.vector).norm();
    assert!(miss < 1e-8, "{miss} m from the goal pose");
    assert!(plan.metric_choice.is_some());
}

#[test]
fn named_options_take_auto_as_the_metric_text() {
    let robot = rs06l();
    let named = NamedOptions {
        metric: Some("auto".into()),
        ..Default::default()
    };
    let options = named.plan_options(&robot).unwrap();
    assert!(options.auto_metric);
    assert_eq!(options.metric, Some(default_metric(&robot)));
    let named = NamedOptions {
        metric: Some("pose".into()),
        ..Default::default()
    };
    assert!(!named.plan_options(&robot).unwrap().auto_metric);
}
