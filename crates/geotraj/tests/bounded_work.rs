//! Bounded work: inputs that used to hang, panic or abort on a huge allocation each end at once
//! with their typed error, and a work budget ends a solve with an error naming what it tried.

mod common;
use common::load_urdf;
use geotraj::error::Attempt;
use geotraj::geodesic::{
    solve_geodesic, BoundaryValueMethod, BoundaryValueOptions, Deadline, Integrator, MAX_RK4_STEPS,
};
use geotraj::kinematics::{chain_frames, jacobian, weighted_singular_values, TwistWeights};
use geotraj::metric::{Metric, MetricTerm};
use geotraj::paper::{TABLE3_GOAL, TABLE3_START};
use geotraj::planner::{PlanOptions, Planner};
use geotraj::robot::builtin::rs06l;
use geotraj::trajectory::{SamplingOptions, MAX_SAMPLES};
use geotraj::Error;
use std::time::{Duration, Instant};

/// Runs `f`, checks it took under a second (these inputs once hung or aborted) and returns its
/// result.
fn at_once<T>(what: &str, f: impl FnOnce() -> T) -> T {
    let t0 = Instant::now();
    let value = f();
    assert!(
        t0.elapsed() < Duration::from_secs(1),
        "{what}: {:?}",
        t0.elapsed()
    );
    value
}

fn plan_paper_move(options: PlanOptions) -> Result<geotraj::planner::Plan, Error> {
    let robot = rs06l();
    Planner::new(&robot, options).plan(TABLE3_START, TABLE3_GOAL)
}

#[test]
fn a_length_scale_whose_weight_overflows_is_refused_up_front() {
    // 1 / L^2 is infinite below about 1e-154; the SVD of the weighted Jacobian never returned.
    for l in [1e-160, 1e-100, 1e100] {
        let e = at_once("tiny length scale", || {
            plan_paper_move(PlanOptions {
                metric: Some(Metric::pose(l)),
                ..Default::default()
            })
        })
        .unwrap_err();
        assert!(
            matches!(e, Error::InvalidParameter { name: "length scale", value, .. } if value == l),
            "{e:?}"
        );
        assert!(e.to_string().contains("1e-60 to 1e60 m"), "{e}");
    }
    // A weight that makes a term's entries overflow is refused too.
    let e = plan_paper_move(PlanOptions {
        metric: Some(Metric::pose(1e-3).plus(1e200, MetricTerm::Kinetic)),
        ..Default::default()
    })
    .unwrap_err();
    assert!(
        matches!(e, Error::InvalidParameter { value, .. } if value == 1e200),
        "{e:?}"
    );
}

#[test]
fn the_singular_values_of_a_non_finite_jacobian_are_an_error_not_a_hang() {
    let robot = rs06l();
    let jac = jacobian(&chain_frames(&robot, &TABLE3_START));
    for linear in [f64::INFINITY, f64::NAN] {
        let w = TwistWeights {
            linear,
            angular: 2.0,
        };
        let e = at_once("SVD", || weighted_singular_values(&jac, w)).unwrap_err();
        assert!(
            matches!(e, Error::SingularValuesFailed { finite: false, .. }),
            "{e:?}"
        );
    }
    assert!(weighted_singular_values(&jac, TwistWeights::pose(1e-3)).is_ok());
}

#[test]
fn allocation_sizes_are_checked_against_their_caps_before_allocating() {
    for steps in [usize::MAX, 10_000_000_000, MAX_RK4_STEPS + 1] {
        let e = at_once("RK4 steps", || {
            plan_paper_move(PlanOptions {
                integrator: Integrator::Rk4 { steps },
                ..Default::default()
            })
        })
        .unwrap_err();
        assert!(
            matches!(e, Error::InvalidParameter { name: "RK4 step count", value, .. }
                if value == steps as f64),
            "{e:?}"
        );
        assert!(e.to_string().contains("at most 100000"), "{e}");
    }
    // 1e8 samples (1e4 Hz for 1e4 s) once aborted on a 67 GB allocation.
    let e = at_once("samples", || {
        plan_paper_move(PlanOptions {
            duration: 1e4,
            rate: 1e4,
            ..Default::default()
        })
    })
    .unwrap_err();
    assert!(
        matches!(e, Error::InvalidParameter { value, .. } if value == 1e8),
        "{e:?}"
    );
    assert!(e.to_string().contains("at most 1000000"), "{e}");
    // The cap itself is allowed.
    let at_cap = SamplingOptions::uniform(MAX_SAMPLES as f64 / 1000.0, 1000.0);
    assert!(at_cap.validate().is_ok());
    // The collocation degree has its cap too.
    let robot = load_urdf("panda.urdf", "panda_link8");
    let mut options = BoundaryValueOptions {
        method: BoundaryValueMethod::Collocation,
        ..Default::default()
    };
    options.collocation.max_degree = 1 << 40;
    let q0 = [0.0, -0.3, 0.0, -2.0, 0.0, 1.8, 0.5];
    let q1 = [0.3, -0.2, 0.1, -1.8, 0.1, 1.6, 0.6];
    let e = solve_geodesic(&robot, &Metric::kinetic(), &q0, &q1, &options).unwrap_err();
    assert!(
        matches!(
            e,
            Error::InvalidParameter {
                name: "highest collocation degree",
                ..
            }
        ),
        "{e:?}"
    );
}

#[test]
fn a_spent_budget_ends_the_solve_naming_the_attempt_and_the_failures_before_it() {
    // Shooting (the pose metric).
    let e = at_once("budget", || {
        plan_paper_move(PlanOptions {
            max_solve_time: Some(Duration::from_nanos(1)),
            ..Default::default()
        })
    })
    .unwrap_err();
    match &e {
        Error::SolveTimeExceeded {
            budget,
            during,
            failed,
        } => {
            assert_eq!(*budget, 1e-9);
            assert_eq!(*during, Some(Attempt::Shooting));
            assert!(failed.is_empty());
        }
        other => panic!("{other:?}"),
    }
    assert!(e.to_string().contains("during shooting"), "{e}");
    // Collocation (the kinetic metric), through solve_geodesic with a deadline already past.
    let robot = load_urdf("panda.urdf", "panda_link8");
    let mut options = BoundaryValueOptions::default();
    options.guards.deadline = Deadline::after(Duration::ZERO);
    let q0 = [0.0, -0.3, 0.0, -2.0, 0.0, 1.8, 0.5];
    let q1 = [0.3, -0.2, 0.1, -1.8, 0.1, 1.6, 0.6];
    let e = solve_geodesic(&robot, &Metric::kinetic(), &q0, &q1, &options).unwrap_err();
    assert!(
        matches!(
            e,
            Error::SolveTimeExceeded {
                during: Some(Attempt::Collocation),
                ..
            }
        ),
        "{e:?}"
    );
    // A pose goal: the budget is the whole plan's, so no other branch is tried after it.
    let robot = rs06l();
    let pose = geotraj::kinematics::forward_kinematics(&robot, &TABLE3_GOAL);
    let planner = Planner::new(
        &robot,
        PlanOptions {
            max_solve_time: Some(Duration::from_nanos(1)),
            ..Default::default()
        },
    );
    let e = at_once("budget, pose goal", || planner.plan(TABLE3_START, pose)).unwrap_err();
    assert!(matches!(e, Error::SolveTimeExceeded { .. }), "{e:?}");
    // A zero budget is not a budget.
    let e = plan_paper_move(PlanOptions {
        max_solve_time: Some(Duration::ZERO),
        ..Default::default()
    })
    .unwrap_err();
    assert!(matches!(e, Error::InvalidParameter { .. }), "{e:?}");
    // A generous budget changes nothing.
    let plan = plan_paper_move(PlanOptions {
        max_solve_time: Some(Duration::from_secs(60)),
        ..Default::default()
    })
    .unwrap();
    assert_eq!(plan.trajectory.samples.len(), 5001);
}

#[test]
fn joints_with_limits_of_many_turns_list_the_nearest_turn_only() {
    use geotraj::ik::{analytic_ik, AnalyticIkOptions, SphericalWristArm};
    // Limits of +-1e6 rad (and +-1e20, where a step of one turn is below the rounding) used
    // to list every equivalent: a product of 10^5 per joint.
    for span in [1e6, 1e20] {
        let robot = common::rs06l_with_limits([(-span, span); 6]);
        let arm = SphericalWristArm::new(&robot, &AnalyticIkOptions::default()).unwrap();
        let pose = geotraj::kinematics::forward_kinematics(&robot, &TABLE3_GOAL);
        let result = at_once("turn equivalents", || analytic_ik(&arm, &pose)).unwrap();
        assert_eq!(result.solutions.len(), 8, "{span}");
        assert!(result.solutions.iter().all(|s| s.within_limits));
    }
    // Limits of +-2 pi still list every equivalent: 2 per joint on most joints.
    let robot = common::rs06l_with_limits([(-6.2, 6.2); 6]);
    let arm = SphericalWristArm::new(&robot, &AnalyticIkOptions::default()).unwrap();
    let pose = geotraj::kinematics::forward_kinematics(&robot, &TABLE3_GOAL);
    assert!(analytic_ik(&arm, &pose).unwrap().solutions.len() > 8);
}
