//! Planning to a pose goal: the shortest-branch choice (the start's branch for regular moves,
//! never a longer one), the length bound it prunes with, and every error of a bad pose goal.

use geotraj::geodesic::{
    path_length, solve_geodesic, BoundaryValueMethod, BoundaryValueOptions, Integrator,
};
use geotraj::goal::{
    goal_candidates, length_lower_bound, solve_to_pose, BranchOutcome, CandidateLabel, GoalOptions,
    MetricUsed,
};
use geotraj::ik::{analytic_ik, AnalyticIkOptions, Branch, IkError, ReachSide, SphericalWristArm};
use geotraj::kinematics::{chain_frames, forward_kinematics, jacobian};
use geotraj::metric::{JointMetric, Metric, MetricTerm};
use geotraj::paper::{TABLE3_GOAL, TABLE3_START};
use geotraj::robot::builtin::{builtin_robot, rs06l};
use geotraj::{Error, Robot};
use nalgebra::{IsometryMatrix3, Matrix6, Rotation3, Translation3};
use rand::rngs::StdRng;
use rand::{RngExt, SeedableRng};
use std::f64::consts::PI;

mod common;
use common::{paper_move, rs06l_with_limits, PaperMove};

fn jacobian_determinant(robot: &Robot, q: &[f64]) -> f64 {
    let rows = jacobian(&chain_frames(robot, q)).to_rows();
    Matrix6::from_fn(|r, c| rows[r][c]).determinant()
}

/// The analytic branch of configuration `q`.
fn branch_of(robot: &Robot, q: &[f64]) -> Branch {
    let arm = SphericalWristArm::new(robot, &AnalyticIkOptions::default()).unwrap();
    let solutions = analytic_ik(&arm, &forward_kinematics(robot, q)).unwrap();
    solutions
        .solutions
        .iter()
        .find(|s| s.q.iter().zip(q).all(|(a, b)| (a - b).abs() < 1e-9))
        .expect("q is among the solutions of its own pose")
        .branch
}

#[test]
fn the_start_branch_is_chosen_for_moves_away_from_singularities() {
    let robot = rs06l();
    let metric = Metric::pose(1e-3);
    let mut rng = StdRng::seed_from_u64(31);
    let mut cases = 0;
    while cases < 6 {
        let q0: Vec<f64> = (0..6).map(|_| rng.random_range(-2.5..2.5)).collect();
        let q1: Vec<f64> = q0.iter().map(|v| v + rng.random_range(-0.3..0.3)).collect();
        let mid: Vec<f64> = q0.iter().zip(&q1).map(|(a, b)| 0.5 * (a + b)).collect();
        if [&q0, &q1, &mid]
            .iter()
            .any(|q| jacobian_determinant(&robot, q).abs() < 2e-2)
            || branch_of(&robot, &q0) != branch_of(&robot, &q1)
        {
            continue;
        }
        cases += 1;
        let pose = forward_kinematics(&robot, &q1);
        let plan = solve_to_pose(&robot, &metric, &q0, &pose, &GoalOptions::default()).unwrap();
        let chosen = plan.chosen();
        assert_eq!(
            chosen.candidate.label,
            CandidateLabel::Analytic(branch_of(&robot, &q0)),
            "q0 = {q0:?}"
        );
        assert!(chosen.candidate.q.sub(&plan.goal()).max_abs() == 0.0);
        assert!(
            chosen
                .candidate
                .q
                .iter()
                .zip(&q1)
                .all(|(a, b)| (a - b).abs() < 1e-9),
            "{:?} vs {q1:?}",
            chosen.candidate.q
        );
        let solved = plan.chosen_solution();
        assert_eq!(solved.metric, MetricUsed::Given);
        assert_eq!(plan.comparison, MetricUsed::Given);
        // The tool moves on the straight line: the geodesic is as short as the bound allows.
        assert!(
            (solved.length - chosen.bound_given).abs() < 1e-9 * solved.length,
            "{} vs bound {}",
            solved.length,
            chosen.bound_given
        );
        // Hence every other branch is skipped without being solved.
        for (k, b) in plan.branches.iter().enumerate() {
            if k != plan.chosen {
                assert!(matches!(b.outcome, BranchOutcome::Skipped), "{k}: {b:?}");
            }
        }
    }
}

#[test]
fn a_longer_branch_is_never_chosen() {
    // L = 1 m and lambda = 1: a scale at which the regularized geodesic reaches every branch of
    // the paper's goal, so that all eight lengths are compared.
    let robot = rs06l();
    let metric = Metric::pose(1.0);
    let pose = forward_kinematics(&robot, &TABLE3_GOAL);
    // A coarse fixed-step integrator keeps the eight solves quick; every branch is solved and
    // measured the same way, so the comparison is unaffected. 120 steps keep the path error
    // within the tolerance 1e-8 rad (40 give 2.6e-7 rad: `Error::Rk4StepsTooFew`).
    let options = GoalOptions {
        regularization: Some(1.0),
        boundary_value: BoundaryValueOptions {
            max_iterations: 10,
            tolerance: 1e-8,
            integrator: Integrator::Rk4 { steps: 120 },
            ..Default::default()
        },
        ..Default::default()
    };
    let all = solve_to_pose(
        &robot,
        &metric,
        &TABLE3_START,
        &pose,
        &GoalOptions {
            all_branches: true,
            ..options
        },
    )
    .unwrap();
    let solved: Vec<_> = all.branches.iter().filter_map(|b| b.solved()).collect();
    assert!(solved.len() >= 4, "only {} branches solved", solved.len());
    assert_eq!(all.comparison, MetricUsed::Regularized);
    let best = all.chosen_solution().length;
    for s in &solved {
        assert!(
            best <= s.length,
            "chose {best}, branch of length {}",
            s.length
        );
        assert_eq!(s.length, s.length_regularized.unwrap());
    }
    assert_eq!(
        all.chosen().candidate.label,
        CandidateLabel::Analytic(branch_of(&robot, &TABLE3_START))
    );
    // The pruned search picks the same branch, and what it skipped could not be shorter.
    let pruned = solve_to_pose(&robot, &metric, &TABLE3_START, &pose, &options).unwrap();
    assert_eq!(
        pruned.chosen().candidate.label,
        all.chosen().candidate.label
    );
    let chosen = pruned.chosen_solution();
    let skipped: Vec<_> = pruned
        .branches
        .iter()
        .filter(|b| matches!(b.outcome, BranchOutcome::Skipped))
        .collect();
    assert!(!skipped.is_empty());
    for b in skipped {
        let bound = match pruned.comparison {
            MetricUsed::Given => b.bound_given,
            MetricUsed::Regularized => b.bound_regularized.unwrap(),
        };
        assert!(
            bound >= chosen.length * (1.0 - 1e-9),
            "{bound} < {}",
            chosen.length
        );
    }
}

#[test]
fn the_length_bound_holds_and_is_attained_by_the_pose_geodesic() {
    let robot = rs06l();
    let mut rng = StdRng::seed_from_u64(5);
    let mixed = Metric::pose(0.1).plus(0.05, MetricTerm::Joint(JointMetric::identity(6)));
    for _ in 0..6 {
        let q0: Vec<f64> = (0..6).map(|_| rng.random_range(-2.0..2.0)).collect();
        let q1: Vec<f64> = q0.iter().map(|v| v + rng.random_range(-0.4..0.4)).collect();
        let Ok(g) = solve_geodesic(&robot, &mixed, &q0, &q1, &Default::default()) else {
            continue;
        };
        let (length, _) = path_length(&robot, &mixed, &g.path);
        let bound = length_lower_bound(&robot, &mixed, &q0, &q1);
        assert!(bound <= length * (1.0 + 1e-12), "{bound} > {length}");
        assert!(
            bound > 0.5 * length,
            "the bound is not vacuous: {bound} vs {length}"
        );
    }
    // Pose metric, regular move: equality (the straight line at constant speed).
    let PaperMove {
        metric: pose,
        geodesic: g,
        ..
    } = paper_move();
    let (length, _) = path_length(&robot, &pose, &g.path);
    let bound = length_lower_bound(&robot, &pose, &TABLE3_START, &TABLE3_GOAL);
    assert!(
        (length - bound).abs() < 1e-10 * length,
        "{length} vs {bound}"
    );
    // Joint metric: the straight line, |q1 - q0|.
    let joint = Metric::joint(6);
    let expected = TABLE3_START
        .iter()
        .zip(&TABLE3_GOAL)
        .map(|(a, b)| (a - b).powi(2))
        .sum::<f64>()
        .sqrt();
    assert!(
        (length_lower_bound(&robot, &joint, &TABLE3_START, &TABLE3_GOAL) - expected).abs() < 1e-15
    );
}

#[test]
fn an_arm_without_a_spherical_wrist_uses_numerical_candidates() {
    let robot = builtin_robot("ur5").unwrap();
    // UR's wrist axes 4, 5 and 6 do not meet in one point (the offsets d5, d6).
    let e = SphericalWristArm::new(&robot, &AnalyticIkOptions::default()).unwrap_err();
    assert!(
        matches!(e, IkError::NotSphericalWrist { distance, tolerance, .. } if distance > 1e3 * tolerance),
        "{e:?}"
    );
    let q0 = [0.3, -1.2, 1.4, -1.7, -1.5, 0.4];
    let q1 = [0.5, -1.1, 1.3, -1.6, -1.4, 0.6];
    let pose = forward_kinematics(&robot, &q1);
    let candidates = goal_candidates(&robot, &q0, &pose, &GoalOptions::default()).unwrap();
    assert!(candidates.len() >= 2, "{candidates:?}");
    for c in &candidates {
        let fk = forward_kinematics(&robot, &c.q);
        assert!((fk.translation.vector - pose.translation.vector).norm() < 1e-9);
        assert!(
            geotraj::trajectory::rotation_angle(&(fk.rotation.inverse() * pose.rotation)) < 1e-9
        );
    }
    for (i, a) in candidates.iter().enumerate() {
        for b in &candidates[i + 1..] {
            assert!(a.q.sub(&b.q).max_abs() > 1e-6, "duplicates {a:?} {b:?}");
        }
    }
    let plan = solve_to_pose(
        &robot,
        &Metric::pose(1e-3),
        &q0,
        &pose,
        &GoalOptions::default(),
    )
    .unwrap();
    assert_eq!(
        plan.chosen().candidate.label,
        CandidateLabel::Numerical { seed: 0 }
    );
    assert!(plan
        .goal()
        .iter()
        .zip(&q1)
        .all(|(a, b)| (a - b).abs() < 1e-8));
}

#[test]
fn a_pose_out_of_reach_says_how_far() {
    let robot = rs06l();
    // Wrist centre 0.5 m beyond the stretched arm (0.65 + 0.9 m from the shoulder at the
    // origin), on a line through the shoulder; tool flange at the wrist centre for RS06L.
    let rotation = Rotation3::from_euler_angles(0.3, -0.2, 0.9);
    let direction = nalgebra::Vector3::new(0.6, 0.8, 0.0);
    let pose = IsometryMatrix3::from_parts(Translation3::from(direction * 2.05), rotation);
    let err = solve_to_pose(
        &robot,
        &Metric::pose(1e-3),
        &TABLE3_START,
        &pose,
        &GoalOptions::default(),
    )
    .unwrap_err();
    match &err {
        Error::Ik(ik) => match **ik {
            IkError::Unreachable { distance, side } => {
                assert_eq!(side, ReachSide::Outside);
                assert!((distance - 0.5).abs() < 1e-9, "{distance}");
            }
            ref other => panic!("{other:?}"),
        },
        other => panic!("{other:?}"),
    }
    assert!(err.to_string().contains("0.500000 m outside"), "{err}");
}

#[test]
fn a_pose_reachable_only_outside_the_limits_names_the_joint() {
    let mut limits = [(-PI, PI); 6];
    limits[1] = (-0.1, 0.1);
    let robot = rs06l_with_limits(limits);
    let pose = forward_kinematics(&robot, &[0.0, 1.0, -2.0, 0.3, 0.8, 0.2]);
    let err = solve_to_pose(
        &robot,
        &Metric::pose(1e-3),
        &[0.0; 6],
        &pose,
        &GoalOptions::default(),
    )
    .unwrap_err();
    match &err {
        Error::Ik(ik) => assert_eq!(ik.violated_joints(), vec![2]),
        other => panic!("{other:?}"),
    }
    assert!(err.to_string().contains("joint 2 (JT2)"), "{err}");
}

#[test]
fn a_singular_goal_names_the_singularity() {
    let robot = rs06l();
    let metric = Metric::pose(1e-3);
    let q0 = [0.1, 0.2, -0.3, 0.4, 0.6, 0.5];
    // Wrist: q5 = 0 aligns axes 4 and 6.
    let wrist = forward_kinematics(&robot, &[0.2, 0.3, -0.4, 0.5, 0.0, 0.7]);
    let err = solve_to_pose(&robot, &metric, &q0, &wrist, &GoalOptions::default()).unwrap_err();
    match &err {
        Error::SingularGoal {
            singularities,
            branches,
        } => {
            assert!(singularities.wrist && !singularities.elbow && !singularities.shoulder);
            assert_eq!(branches.len(), 2, "{branches:?}");
        }
        other => panic!("{other:?}"),
    }
    assert!(err.to_string().contains("wrist singularity"), "{err}");
    // Elbow: the arm stretched (wrist centre 1.55 m from the shoulder).
    let rotation = Rotation3::from_euler_angles(0.3, -0.2, 0.9);
    let d = nalgebra::Vector3::new(0.9, 1.2, 0.4).normalize() * 1.55;
    let stretched = IsometryMatrix3::from_parts(Translation3::from(d), rotation);
    let err = solve_to_pose(&robot, &metric, &q0, &stretched, &GoalOptions::default()).unwrap_err();
    assert!(
        matches!(&err, Error::SingularGoal { singularities, .. } if singularities.elbow),
        "{err:?}"
    );
    assert!(err.to_string().contains("elbow singularity"), "{err}");
    // Shoulder: the wrist centre on axis 1.
    let on_axis = IsometryMatrix3::from_parts(Translation3::new(0.0, 0.0, 1.0), rotation);
    let err = solve_to_pose(&robot, &metric, &q0, &on_axis, &GoalOptions::default()).unwrap_err();
    assert!(
        matches!(&err, Error::SingularGoal { singularities, .. } if singularities.shoulder),
        "{err:?}"
    );
    assert!(err.to_string().contains("shoulder singularity"), "{err}");
    // Allowed: a singular candidate is solved in the regularized metric only. From a start
    // near the goal's own (singular) posture, that candidate is the nearest and is chosen.
    let near = [0.2, 0.3, -0.4, 0.5, 0.3, 0.7];
    let plan = solve_to_pose(
        &robot,
        &metric,
        &near,
        &wrist,
        &GoalOptions {
            allow_singular_goal: true,
            ..Default::default()
        },
    )
    .unwrap();
    let chosen = plan.chosen();
    assert!(chosen.candidate.singularities.wrist, "{chosen:?}");
    let solved = plan.chosen_solution();
    assert_eq!(solved.metric, MetricUsed::Regularized);
    assert!(solved.given_metric_failure.is_none());
    assert_eq!(plan.comparison, MetricUsed::Regularized);
    let end = forward_kinematics(&robot, &plan.geodesic().path.end().q);
    assert!((end.translation.vector - wrist.translation.vector).norm() < 1e-9);
}

#[test]
fn invalid_options_and_unreachable_branches_are_errors() {
    let robot = rs06l();
    let metric = Metric::pose(1e-3);
    let pose = forward_kinematics(&robot, &TABLE3_GOAL);
    let bad_lambda = GoalOptions {
        regularization: Some(-1.0),
        ..Default::default()
    };
    assert!(matches!(
        solve_to_pose(&robot, &metric, &TABLE3_START, &pose, &bad_lambda),
        Err(Error::InvalidParameter { value, .. }) if value == -1.0
    ));
    let bad_tie = GoalOptions {
        length_tie_tolerance: 2.0,
        ..Default::default()
    };
    assert!(matches!(
        solve_to_pose(&robot, &metric, &TABLE3_START, &pose, &bad_tie),
        Err(Error::InvalidParameter { .. })
    ));
    let outside = [4.0, 0.0, 0.0, 0.0, 0.0, 0.0];
    assert!(matches!(
        solve_to_pose(&robot, &metric, &outside, &pose, &GoalOptions::default()),
        Err(Error::OutsideLimits { joint: 1, .. })
    ));
    // Shooting with no Newton iteration allowed, a metric whose closed-form start is not
    // exact, and no regularized retry: no branch can be reached.
    let mixed = Metric::pose(1e-3).plus(1.0, MetricTerm::Joint(JointMetric::identity(6)));
    let none = GoalOptions {
        regularization: None,
        boundary_value: BoundaryValueOptions {
            max_iterations: 0,
            method: BoundaryValueMethod::Shooting,
            ..Default::default()
        },
        ..Default::default()
    };
    let err = solve_to_pose(&robot, &mixed, &TABLE3_START, &pose, &none).unwrap_err();
    match &err {
        Error::NoBranchReached { tried, error, .. } => {
            assert_eq!(*tried, 8);
            assert!(matches!(**error, Error::NoConvergence { .. }), "{error:?}");
        }
        other => panic!("{other:?}"),
    }
    // An invalid seed inside an IK error is the library error itself, not a nested one.
    let inner = Error::InvalidParameter {
        name: "x",
        requirement: "y",
        value: 1.0,
    };
    assert_eq!(Error::from(IkError::Input(inner.clone())), inner);
}
