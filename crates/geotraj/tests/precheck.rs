//! The pre-check of pose-metric moves ([`geotraj::planner::precheck_move`],
//! `PlanOptions::precheck`) against the solver alone: on seeded random moves within the
//! limits of the built-in spherical-wrist arms, the same outcome with and without it, and for
//! a failure the same error (kind, path parameter, tool position) where the pre-check reports
//! a singularity; a branch change where the solver fails at a singularity between the two
//! branches. Then the branch message on a constructed elbow flip, and the remedies it names.

#[path = "common/random_moves.rs"]
mod random_moves;

use geotraj::ik::{analytic_ik, AnalyticIkOptions, Elbow, SphericalWristArm};
use geotraj::kinematics::{forward_kinematics, SingularityKind};
use geotraj::metric::Metric;
use geotraj::planner::{configuration_branch, MetricChoice, Plan, PlanOptions, Planner};
use geotraj::robot::builtin::{builtin_robot, rs06l};
use geotraj::{Error, Robot};
use random_moves::random_moves;

/// Stated tolerance on the path parameter and the tool position (m) of a singularity that the
/// pre-check and the solver both report: both integrate the same straight line with the same
/// integrator, so they agree to rounding.
const SAME_STOP: f64 = 1e-9;

fn planner(robot: &Robot, precheck: bool) -> Planner<'_> {
    Planner::new(
        robot,
        PlanOptions {
            metric: Some(Metric::pose(1e-3)),
            duration: 2.0,
            rate: 100.0,
            precheck,
            ..Default::default()
        },
    )
}

/// The singularity kinds between the postures in which `q0` and `q1` differ.
fn differing_kinds(robot: &Robot, q0: &[f64], q1: &[f64]) -> Vec<SingularityKind> {
    let arm = SphericalWristArm::new(robot, &AnalyticIkOptions::default()).expect("spherical");
    let a = configuration_branch(&arm, robot, q0).expect("decided");
    let b = configuration_branch(&arm, robot, q1).expect("decided");
    let mut kinds = Vec::new();
    if a.elbow != b.elbow {
        kinds.push(SingularityKind::Elbow);
    }
    if a.shoulder != b.shoulder {
        kinds.push(SingularityKind::Shoulder);
    }
    if a.wrist != b.wrist {
        kinds.push(SingularityKind::Wrist);
    }
    kinds
}

/// Compares one move planned with and without the pre-check; returns true for a branch change.
fn compare(
    robot: &Robot,
    q0: &[f64],
    q1: &[f64],
    with: Result<Plan, Error>,
    without: Result<Plan, Error>,
) -> bool {
    match (with, without) {
        (Ok(a), Ok(b)) => {
            assert_eq!(a.trajectory.samples.len(), b.trajectory.samples.len());
            let (ea, eb) = (
                a.trajectory.samples.last().unwrap(),
                b.trajectory.samples.last().unwrap(),
            );
            assert_eq!(ea.q, eb.q, "{q0:?} -> {q1:?}: the same solve");
            false
        }
        (
            Err(Error::Singularity {
                kind,
                s,
                tool_position,
                straight_line,
                ..
            }),
            Err(Error::Singularity {
                kind: kind_solver,
                s: s_solver,
                tool_position: p_solver,
                ..
            }),
        ) => {
            assert!(straight_line);
            assert_eq!(kind, kind_solver, "{q0:?} -> {q1:?}");
            assert!(
                (s - s_solver).abs() <= SAME_STOP,
                "{q0:?} -> {q1:?}: s {s} vs {s_solver}"
            );
            let d = (0..3)
                .map(|i| (tool_position[i] - p_solver[i]).abs())
                .fold(0.0, f64::max);
            assert!(
                d <= SAME_STOP,
                "{q0:?} -> {q1:?}: tool {tool_position:?} vs {p_solver:?}"
            );
            false
        }
        (Err(Error::BranchChange { kind, .. }), Err(solver)) => {
            let kinds = differing_kinds(robot, q0, q1);
            assert_eq!(kinds.first(), Some(&kind));
            // The solver fails too, at a singularity met by a later Newton iterate, not by the
            // straight line (which reaches the goal pose on the start's branch). Where that
            // iterate stops is Newton's, not the move's: its kind is the nearest singularity
            // there (not always one between the two branches), its s and tool position vary
            // from move to move, so only the outcome is compared.
            let Error::Singularity { straight_line, .. } = solver else {
                panic!("{q0:?} -> {q1:?}: the solver fails otherwise: {solver}");
            };
            assert!(!straight_line, "{q0:?} -> {q1:?}: the line stopped");
            true
        }
        (Err(a), Err(b)) => {
            assert_eq!(a.to_string(), b.to_string(), "{q0:?} -> {q1:?}");
            false
        }
        (a, b) => panic!(
            "{q0:?} -> {q1:?}: with the pre-check {:?}, without {:?}",
            a.err(),
            b.err()
        ),
    }
}

#[test]
fn seeded_moves_have_the_same_outcome_and_error_with_and_without_the_precheck() {
    for (name, count) in [
        ("rs06l", 40),
        ("puma560", 12),
        ("kr6r900", 12),
        ("irb120", 12),
    ] {
        let robot = builtin_robot(name).expect("a built-in arm");
        let (with, without) = (planner(&robot, true), planner(&robot, false));
        let mut branch_changes = 0;
        for (q0, q1) in random_moves(&robot, 22, count) {
            let a = with.plan(q0.clone(), q1.clone());
            let b = without.plan(q0.clone(), q1.clone());
            branch_changes += usize::from(compare(&robot, &q0, &q1, a, b));
        }
        // Random moves of up to 1 rad per joint change branch often: the check is exercised.
        assert!(
            branch_changes > 0,
            "{name}: no branch change among {count} moves"
        );
    }
}

/// A goal on the start's branch but for the elbow, of the pose of `q` moved by `dq`.
fn elbow_flipped_goal(robot: &Robot, q: &[f64], dq: &[f64]) -> Vec<f64> {
    let arm = SphericalWristArm::new(robot, &AnalyticIkOptions::default()).unwrap();
    let start = configuration_branch(&arm, robot, q).unwrap();
    let moved: Vec<f64> = q.iter().zip(dq).map(|(a, b)| a + b).collect();
    let pose = forward_kinematics(robot, &moved);
    let solutions = analytic_ik(&arm, &pose).unwrap().within_limits().unwrap();
    let flipped = solutions
        .iter()
        .find(|s| {
            s.branch.elbow != start.elbow
                && s.branch.shoulder == start.shoulder
                && s.branch.wrist == start.wrist
        })
        .expect("the other elbow");
    flipped.q.to_vec()
}

#[test]
fn an_elbow_flip_is_named_in_the_issue_words_and_the_remedies_plan_it() {
    let robot = rs06l();
    let q0 = [-1.73173, -0.43816, -1.93838, 0.06514, -0.53183, -0.65825];
    let q1 = elbow_flipped_goal(&robot, &q0, &[0.2, 0.05, 0.05, 0.0, 0.0, 0.1]);
    let arm = SphericalWristArm::new(&robot, &AnalyticIkOptions::default()).unwrap();
    let (a, b) = (
        configuration_branch(&arm, &robot, &q0).unwrap(),
        configuration_branch(&arm, &robot, &q1).unwrap(),
    );
    assert_ne!(a.elbow, b.elbow);
    let err = planner(&robot, true).plan(q0, q1.clone()).unwrap_err();
    let words = |e: Elbow| {
        if e == Elbow::Up {
            "elbow up"
        } else {
            "elbow down"
        }
    };
    let expected = format!(
        "start is {}, goal is {}: a straight tool line cannot join them without crossing the \
         elbow singularity",
        words(a.elbow),
        words(b.elbow)
    );
    match &err {
        Error::BranchChange { kind, .. } => assert_eq!(*kind, SingularityKind::Elbow),
        Error::Singularity { kind, .. } => assert_eq!(*kind, SingularityKind::Elbow),
        other => panic!("{other}"),
    }
    if matches!(err, Error::BranchChange { .. }) {
        let message = err.to_string();
        assert!(message.starts_with(&expected), "{message}");
        assert!(message.contains("--metric auto") && message.contains("--metric joint"));
    }
    // The solver alone fails as well, at an elbow singularity.
    let solver = planner(&robot, false).plan(q0, q1.clone()).unwrap_err();
    assert!(
        matches!(
            solver,
            Error::Singularity {
                kind: SingularityKind::Elbow,
                ..
            }
        ),
        "{solver}"
    );
    // The remedies the message names plan the move and end at the goal.
    let joint = Planner::new(
        &robot,
        PlanOptions {
            metric: Some(Metric::joint(6)),
            duration: 2.0,
            rate: 100.0,
            ..Default::default()
        },
    );
    let auto = Planner::new(
        &robot,
        PlanOptions {
            auto_metric: true,
            duration: 2.0,
            rate: 100.0,
            ..Default::default()
        },
    );
    for planner in [joint, auto] {
        let plan = planner.plan(q0, q1.clone()).expect("the remedy plans");
        let end = &plan.trajectory.samples.last().unwrap().q;
        let miss = (0..6).map(|i| (end[i] - q1[i]).abs()).fold(0.0, f64::max);
        assert!(miss < 1e-8, "{miss}");
    }
    let plan = auto_plan(&robot, &q0, &q1);
    assert!(
        matches!(
            plan.metric_choice,
            Some(MetricChoice::Regularized { .. } | MetricChoice::Joint)
        ),
        "{:?}",
        plan.metric_choice
    );
}

fn auto_plan(robot: &Robot, q0: &[f64], q1: &[f64]) -> Plan {
    Planner::new(
        robot,
        PlanOptions {
            auto_metric: true,
            duration: 2.0,
            rate: 100.0,
            ..Default::default()
        },
    )
    .plan(q0.to_vec(), q1.to_vec())
    .expect("auto plans")
}
