//! The step-doubling error estimate of fixed-step RK4 (`SolveReport::rk4_error_estimate`):
//! too few steps for the tolerance is `Error::Rk4StepsTooFew`, whose suggested count then
//! succeeds, and the estimate is checked against the true error (DOPRI5 at 1e-12 from the
//! same initial velocity, at every RK4 step boundary).

mod common;
use geotraj::geodesic::{
    integrate_geodesic, solve_geodesic, BoundaryValueMethod, BoundaryValueOptions, Dopri5Options,
    Geodesic, Guards, Integrator,
};
use geotraj::metric::{JointMetric, Metric, MetricTerm};
use geotraj::paper::{TABLE3_GOAL, TABLE3_START};
use geotraj::robot::builtin::rs06l;
use geotraj::{Error, Robot};

fn rk4_solve(
    robot: &Robot,
    metric: &Metric,
    q0: &[f64],
    q1: &[f64],
    steps: usize,
    tolerance: f64,
) -> Result<Geodesic, Error> {
    let options = BoundaryValueOptions {
        integrator: Integrator::Rk4 { steps },
        method: BoundaryValueMethod::Shooting,
        tolerance,
        ..Default::default()
    };
    solve_geodesic(robot, metric, q0, q1, &options)
}

#[test]
fn too_few_rk4_steps_fail_with_a_suggested_count_that_succeeds() {
    let robot = rs06l();
    let metric = Metric::pose(1e-3);
    let tolerance = 1e-10;
    let e = rk4_solve(&robot, &metric, &TABLE3_START, &TABLE3_GOAL, 20, tolerance).unwrap_err();
    let Error::Rk4StepsTooFew {
        steps,
        estimated_error,
        tolerance: t,
        suggested_steps,
    } = e
    else {
        panic!("expected Rk4StepsTooFew, got {e:?}");
    };
    assert_eq!((steps, t), (20, tolerance));
    assert!(estimated_error > tolerance, "{estimated_error:e}");
    assert!(suggested_steps > 20, "{suggested_steps}");
    let message = e.to_string();
    assert!(
        message.contains(&format!("about {suggested_steps} RK4 steps"))
            && message.contains("--integrator dopri5"),
        "{message}"
    );
    let g = rk4_solve(
        &robot,
        &metric,
        &TABLE3_START,
        &TABLE3_GOAL,
        suggested_steps,
        tolerance,
    )
    .unwrap_or_else(|e| panic!("{suggested_steps} steps: {e}"));
    let estimate = g.report.rk4_error_estimate.expect("an RK4 estimate");
    assert!(estimate > 0.0 && estimate <= tolerance, "{estimate:e}");
}

#[test]
fn a_step_count_beyond_the_cap_points_to_dopri5() {
    let e = Error::Rk4StepsTooFew {
        steps: 50_000,
        estimated_error: 1e-6,
        tolerance: 1e-10,
        suggested_steps: 500_000,
    };
    let message = e.to_string();
    assert!(
        message.contains("more than the cap 100000") && message.contains("--integrator dopri5"),
        "{message}"
    );
}

/// The largest `|q_rk4(s_k) - q_ref(s_k)|_inf` over the RK4 step boundaries `s_k`, `q_ref` from
/// DOPRI5 at 1e-12 with the same initial velocity.
fn true_error(robot: &Robot, metric: &Metric, q0: &[f64], g: &Geodesic) -> f64 {
    let reference = integrate_geodesic(
        robot,
        metric,
        q0,
        &g.initial_velocity,
        &Integrator::Dopri5(Dopri5Options {
            rtol: 1e-12,
            atol: 1e-12,
            ..Default::default()
        }),
        Guards::default(),
    )
    .unwrap()
    .path;
    g.path
        .grid()
        .iter()
        .map(|&s| g.path.eval(s).q.sub(&reference.eval(s).q).max_abs())
        .fold(0.0, f64::max)
}

#[test]
fn the_estimate_is_within_a_factor_of_two_of_the_true_error() {
    let robot = rs06l();
    let pose_joint = Metric::pose(0.5).plus(0.3, MetricTerm::Joint(JointMetric::identity(6)));
    let moves: [(Metric, [f64; 6], [f64; 6]); 4] = [
        (Metric::pose(1e-3), TABLE3_START, TABLE3_GOAL),
        (
            Metric::pose(1e-3).plus(1e-3, MetricTerm::Joint(JointMetric::identity(6))),
            [-1.2, 0.3, 0.2, 2.0, 0.4, -1.5],
            [1.1, -0.5, 1.0, -1.8, 1.3, 1.9],
        ),
        (
            Metric::pose(1e-3),
            [0.3, -0.4, 0.9, 0.2, 0.8, -0.5],
            [-0.6, 0.2, 0.5, -0.7, 1.2, 0.4],
        ),
        (
            pose_joint,
            [0.1, 0.5, -0.3, 1.0, -0.9, 0.2],
            [0.9, -0.2, 0.4, -0.5, 0.6, 1.1],
        ),
    ];
    let mut ratios = Vec::new();
    for (k, (metric, q0, q1)) in moves.iter().enumerate() {
        for steps in [40, 81, 160] {
            let g = rk4_solve(&robot, metric, q0, q1, steps, 1e-2)
                .unwrap_or_else(|e| panic!("move {k}, {steps} steps: {e}"));
            let estimate = g.report.rk4_error_estimate.expect("an RK4 estimate");
            let truth = true_error(&robot, metric, q0, &g);
            // Far above the reference's own error (about 1e-12), so that the ratio means something.
            assert!(
                truth > 1e-10,
                "move {k}, {steps} steps: true error {truth:e}"
            );
            // Observed: 0.87 to 1.8 (the largest on the long move 1 at 40 steps, an error of 5e-4 rad
            // before the asymptotic regime; 0.96 to 1.09 elsewhere).
            let ratio = estimate / truth;
            ratios.push((k, steps, estimate, truth, ratio));
        }
    }
    let bad: Vec<_> = ratios
        .iter()
        .filter(|r| !(0.5..=2.0).contains(&r.4))
        .collect();
    assert!(bad.is_empty(), "outside [0.5, 2]: {bad:?}\nall: {ratios:?}");
}
