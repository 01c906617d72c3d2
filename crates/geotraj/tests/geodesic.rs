//! The geodesic solver against the oracle of docs/design.md section 4, against itself (RK4 order,
//! metric identities) and against finite differences.

use geotraj::geodesic::{
    integrate_geodesic, solve_geodesic, BoundaryValueOptions, Guards, InitialGuess, Integrator,
};
use geotraj::kinematics::{chain_frames, forward_kinematics, SingularityKind};
use geotraj::metric::{
    christoffel_symbols, geodesic_acceleration, geodesic_jerk, geodesic_terms, metric_tensor,
    metric_tensor_derivative, JointMetric, Metric, MetricTerm,
};
use geotraj::paper::{DURATION, TABLE3_GOAL, TABLE3_START};
use geotraj::robot::builtin::rs06l;
use geotraj::trajectory::{cartesian_deviation, sample_trajectory, SamplingOptions};
use geotraj::{Error, Robot};
use rand::rngs::StdRng;
use rand::{RngExt, SeedableRng};

mod common;
use common::{paper_move, PaperMove};

const TH: f64 = 1e-12;

/// A random RS06L move away from the wrist (q5 = 0), elbow (q3 = -pi/2) and shoulder
/// singularities, with the goal within 0.25 rad per joint.
fn random_move(rng: &mut StdRng) -> ([f64; 6], [f64; 6]) {
    let sign = if rng.random_range(0.0..1.0) < 0.5 {
        -1.0
    } else {
        1.0
    };
    let q0 = [
        rng.random_range(-2.5..2.5),
        rng.random_range(-0.9..0.3),
        rng.random_range(-2.6..-2.0),
        rng.random_range(-1.5..1.5),
        sign * rng.random_range(0.5..1.2),
        rng.random_range(-2.0..2.0),
    ];
    let mut q1 = q0;
    for x in q1.iter_mut() {
        *x += rng.random_range(-0.25..0.25);
    }
    (q0, q1)
}

/// Solves, samples at 1 kHz, and checks the oracle to 1e-9 m, 1e-9 rad, and the endpoint to
/// 1e-10 rad.
fn check_oracle(robot: &Robot, metric: &Metric, q0: &[f64], q1: &[f64], what: &str) {
    let g = solve_geodesic(robot, metric, q0, q1, &BoundaryValueOptions::default())
        .unwrap_or_else(|e| panic!("{what}: {e}"));
    let traj = sample_trajectory(
        robot,
        metric,
        &g,
        &SamplingOptions::uniform(DURATION, 1000.0),
        &Guards::default(),
    )
    .unwrap_or_else(|e| panic!("{what}: {e}"));
    let last = traj.samples.last().unwrap();
    let endpoint = (0..6)
        .map(|i| (last.q[i] - q1[i]).abs())
        .fold(0.0, f64::max);
    assert!(endpoint <= 1e-10, "{what}: endpoint error {endpoint:e}");
    // The ideal line is between the FK poses of the given configurations.
    let p0 = forward_kinematics(robot, q0).translation.vector;
    let p1 = forward_kinematics(robot, q1).translation.vector;
    assert!((traj.samples[0].tool.position - p0).norm() < 1e-15);
    assert!((last.tool.position - p1).norm() < 1e-9);
    let dev = cartesian_deviation(&traj);
    assert!(
        dev.line_tracking < 1e-9,
        "{what}: line tracking {:e} m",
        dev.line_tracking
    );
    assert!(
        dev.orientation < 1e-9,
        "{what}: orientation {:e} rad",
        dev.orientation
    );
}

#[test]
fn the_paper_move_is_a_straight_line_with_uniform_rotation_for_both_length_scales() {
    let robot = rs06l();
    for l in [1e-3, 1.0] {
        check_oracle(
            &robot,
            &Metric::pose(l),
            &TABLE3_START,
            &TABLE3_GOAL,
            &format!("paper, L = {l}"),
        );
    }
}

#[test]
fn random_nonsingular_moves_are_straight_lines_with_uniform_rotation() {
    let robot = rs06l();
    let mut rng = StdRng::seed_from_u64(42);
    for k in 0..20 {
        let (q0, q1) = random_move(&mut rng);
        for l in [1e-3, 1.0] {
            check_oracle(
                &robot,
                &Metric::pose(l),
                &q0,
                &q1,
                &format!("move {k}, L = {l}: {q0:?} -> {q1:?}"),
            );
        }
    }
}

#[test]
fn rk4_is_fourth_order_on_the_paper_move() {
    let PaperMove {
        robot,
        metric,
        geodesic: g,
    } = paper_move();
    let v0 = g.initial_velocity;
    let reference = g.path.end().q;
    let end_error = |steps: usize| {
        let run = integrate_geodesic(
            &robot,
            &metric,
            &TABLE3_START,
            &v0,
            &Integrator::Rk4 { steps },
            Guards::default(),
        )
        .unwrap();
        run.path.end().q.sub(&reference).max_abs()
    };
    // Pre-asymptotic at 10 steps (ratio 20); 17.5 and 16.8 from 40 steps on.
    let (e1, e2, e3) = (end_error(40), end_error(80), end_error(160));
    for (coarse, fine) in [(e1, e2), (e2, e3)] {
        let ratio = coarse / fine;
        assert!(
            (13.0..19.0).contains(&ratio),
            "halving the step cut the error {ratio} times ({coarse:e} -> {fine:e})"
        );
    }
}

#[test]
fn rk4_boundary_value_solve_reaches_the_goal() {
    let robot = rs06l();
    let metric = Metric::pose(1e-3);
    // 400 steps: at 200 the path's own error (about 4e-10 rad) exceeds the tolerance 1e-10,
    // which is `Error::Rk4StepsTooFew` (tests/rk4_error.rs).
    let options = BoundaryValueOptions {
        integrator: Integrator::Rk4 { steps: 400 },
        ..Default::default()
    };
    let g = solve_geodesic(&robot, &metric, &TABLE3_START, &TABLE3_GOAL, &options).unwrap();
    assert!(g.report.residual <= 1e-10);
    assert!(g.report.rk4_error_estimate.is_some_and(|e| e <= 1e-10));
}

#[test]
fn metric_identities_hold_at_random_configurations() {
    let robot = rs06l();
    let mut rng = StdRng::seed_from_u64(7);
    let metrics = [
        Metric::pose(1e-3),
        Metric::pose(1.0),
        Metric::pose(0.5).plus(0.3, MetricTerm::Joint(JointMetric::identity(6))),
    ];
    for metric in &metrics {
        for _ in 0..20 {
            let (q, _) = random_move(&mut rng);
            let qd: Vec<f64> = (0..6).map(|_| rng.random_range(-1.0..1.0)).collect();
            let gamma = christoffel_symbols(&robot, metric, &q).unwrap();
            // Gamma^i_kj = Gamma^i_jk.
            for i in 0..6 {
                for k in 0..6 {
                    for j in 0..6 {
                        let (a, b) = (gamma.get(i, k, j), gamma.get(i, j, k));
                        assert!((a - b).abs() <= 1e-12 * (1.0 + a.abs()), "Gamma^{i}_{k}{j}");
                    }
                }
            }
            // G Gamma(qd, qd) = b(q, qd).
            let terms = geodesic_terms(&robot, metric, &q, &qd);
            let gg = terms.g.mul_vector(&gamma.contract(&qd, &qd));
            let scale = terms.b.max_abs().max(1e-300);
            assert!(
                gg.sub(&terms.b).max_abs() <= 1e-9 * scale,
                "G Gamma(qd, qd) != b"
            );
            // The analytic dG/dq against central differences of G.
            let dg = metric_tensor_derivative(&robot, metric, &q);
            // Central differences of G carry rounding of about eps |G| / h.
            let g_scale = metric_tensor(&robot, metric, &q).max_abs();
            let h = 1e-6;
            for k in 0..6 {
                let mut qp = q;
                let mut qm = q;
                qp[k] += h;
                qm[k] -= h;
                let fd = metric_tensor(&robot, metric, &qp)
                    .add_scaled(-1.0, &metric_tensor(&robot, metric, &qm));
                let scale = dg[k].max_abs().max(g_scale);
                let err = dg[k].add_scaled(-1.0 / (2.0 * h), &fd).max_abs();
                assert!(
                    err <= 1e-6 * scale,
                    "dG/dq_{k}: error {err:e}, scale {scale:e}"
                );
            }
        }
    }
}

#[test]
fn geodesic_jerk_is_the_derivative_of_the_acceleration_along_the_geodesic() {
    let PaperMove {
        robot,
        metric,
        geodesic: g,
    } = paper_move();
    let accel = |s: f64| {
        let y = g.path.eval(s);
        geodesic_acceleration(&robot, &metric, &y.q, &y.v, TH).unwrap()
    };
    for s in [0.1, 0.5, 0.9] {
        let y = g.path.eval(s);
        let jerk = geodesic_jerk(&robot, &metric, &y.q, &y.v, TH).unwrap();
        let h = 1e-4;
        let fd = accel(s + h).sub(&accel(s - h)).scaled(0.5 / h);
        assert!(
            jerk.sub(&fd).max_abs() <= 1e-6 * jerk.max_abs().max(1e-3),
            "s = {s}: {jerk:?} vs {fd:?}"
        );
    }
}

#[test]
fn the_naive_start_runs_into_the_elbow_singularity_and_says_so() {
    let robot = rs06l();
    let metric = Metric::pose(1e-3);
    let options = BoundaryValueOptions {
        initial_guess: InitialGuess::JointLine,
        ..Default::default()
    };
    match solve_geodesic(&robot, &metric, &TABLE3_START, &TABLE3_GOAL, &options) {
        Err(Error::Singularity {
            kind,
            closeness,
            s,
            straight_line,
            cause,
            ..
        }) => {
            assert_eq!(kind, SingularityKind::Elbow);
            assert!(closeness < 1e-3, "{closeness} m from the elbow singularity");
            assert!(s > 0.0 && s < 1.0);
            assert!(
                !straight_line,
                "the joint-line start is not the straight tool line"
            );
            match *cause {
                Error::Runaway { joint, .. } => assert!(joint >= 1),
                Error::SingularMetric { .. } => {}
                other => panic!("expected a runaway or singular-metric cause, got {other:?}"),
            }
        }
        other => panic!("expected an elbow singularity, got {other:?}"),
    }
    // The closed-form start converges without a single Newton step.
    assert_eq!(paper_move().geodesic.report.iterations, 0);
}

#[test]
fn newton_converges_from_a_perturbed_start() {
    let PaperMove {
        robot,
        metric,
        geodesic: exact,
    } = paper_move();
    let v = exact
        .initial_velocity
        .add_scaled(0.01, &exact.initial_velocity.scaled(1.0));
    let options = BoundaryValueOptions {
        initial_guess: InitialGuess::Given(v),
        ..Default::default()
    };
    let g = solve_geodesic(&robot, &metric, &TABLE3_START, &TABLE3_GOAL, &options).unwrap();
    assert!(
        g.report.iterations >= 1 && g.report.residual <= 1e-10,
        "{:?}",
        g.report
    );
    assert!(g.initial_velocity.sub(&exact.initial_velocity).max_abs() < 1e-8);
}

#[test]
fn the_joint_metric_gives_the_joint_space_straight_line() {
    let robot = rs06l();
    let metric = Metric::joint(6);
    let g = solve_geodesic(
        &robot,
        &metric,
        &TABLE3_START,
        &TABLE3_GOAL,
        &BoundaryValueOptions::default(),
    )
    .unwrap();
    for s in [0.25, 0.5, 0.75] {
        let y = g.path.eval(s);
        for i in 0..6 {
            let line = TABLE3_START[i] + s * (TABLE3_GOAL[i] - TABLE3_START[i]);
            assert!((y.q[i] - line).abs() < 1e-14);
        }
    }
}

#[test]
fn a_singular_start_is_reported_with_its_configuration() {
    // q5 = 0 aligns the axes of joints 4 and 6: the 6-joint pose metric is singular there.
    let robot = rs06l();
    let q0 = [0.1, -0.4, -2.2, 0.3, 0.0, 0.2];
    let q1 = [0.2, -0.3, -2.1, 0.2, 0.3, 0.1];
    match solve_geodesic(
        &robot,
        &Metric::pose(1e-3),
        &q0,
        &q1,
        &BoundaryValueOptions::default(),
    ) {
        Err(Error::Singularity {
            kind,
            closeness,
            s,
            q,
            cause,
            ..
        }) => {
            assert_eq!(kind, SingularityKind::Wrist);
            assert!(closeness < 1e-12, "q5 = 0 is exactly singular: {closeness}");
            assert_eq!(s, 0.0);
            assert_eq!(q, q0.to_vec());
            match *cause {
                Error::SingularMetric {
                    s,
                    q,
                    reciprocal_condition,
                    ..
                } => {
                    assert_eq!(s, 0.0);
                    assert_eq!(q, q0.to_vec());
                    assert!(reciprocal_condition < 1e-12);
                }
                other => panic!("expected a singular-metric cause, got {other:?}"),
            }
        }
        other => panic!("expected a wrist singularity, got {other:?}"),
    }
    // The frames at the start are still fine: the kinematics is not the problem. The tool is
    // where the paper's position expressions put it, p = (c1 r, s1 r, a2 s2 + d4 c23) with
    // r = a2 c2 - d4 s23 (the wrist centre: this arm has no flange offset).
    let (a2, d4) = (0.650, 0.900);
    let (t1, t2, t23) = (q0[0], q0[1], q0[1] + q0[2]);
    let r = a2 * t2.cos() - d4 * t23.sin();
    let p = chain_frames(&robot, &q0).tool_position();
    let expected = [t1.cos() * r, t1.sin() * r, a2 * t2.sin() + d4 * t23.cos()];
    for k in 0..3 {
        assert!((p[k] - expected[k]).abs() < 1e-14, "{p:?} vs {expected:?}");
    }
}

#[test]
fn bad_inputs_get_their_errors() {
    let robot = rs06l();
    let metric = Metric::pose(1e-3);
    let opts = BoundaryValueOptions::default();
    assert!(matches!(
        solve_geodesic(&robot, &metric, &TABLE3_START[..5], &TABLE3_GOAL, &opts),
        Err(Error::JointCount {
            expected: 6,
            got: 5,
            ..
        })
    ));
    let mut nan = TABLE3_GOAL;
    nan[2] = f64::NAN;
    assert!(matches!(
        solve_geodesic(&robot, &metric, &TABLE3_START, &nan, &opts),
        Err(Error::NotFinite { joint: 3, .. })
    ));
    assert!(matches!(
        solve_geodesic(
            &robot,
            &Metric::pose(-1.0),
            &TABLE3_START,
            &TABLE3_GOAL,
            &opts
        ),
        Err(Error::InvalidParameter {
            name: "length scale",
            ..
        })
    ));
    let tight = BoundaryValueOptions {
        tolerance: 0.0,
        ..Default::default()
    };
    assert!(matches!(
        solve_geodesic(&robot, &metric, &TABLE3_START, &TABLE3_GOAL, &tight),
        Err(Error::InvalidParameter { .. })
    ));
    let g = solve_geodesic(&robot, &metric, &TABLE3_START, &TABLE3_GOAL, &opts).unwrap();
    for (duration, rate) in [
        (0.0, 1000.0),
        (-1.0, 1000.0),
        (5.0, 0.0),
        (f64::INFINITY, 1.0),
        (5.0, f64::NAN),
    ] {
        let r = sample_trajectory(
            &robot,
            &metric,
            &g,
            &SamplingOptions::uniform(duration, rate),
            &Guards::default(),
        );
        assert!(
            matches!(r, Err(Error::InvalidParameter { .. })),
            "{duration} s at {rate} Hz: {r:?}"
        );
    }
    let mut outside = TABLE3_START;
    outside[0] = 4.0;
    assert!(matches!(
        robot.check_configuration("start", &outside),
        Err(Error::OutsideLimits { joint: 1, .. })
    ));
    // One Newton iteration is not enough from a poor start: the error carries the residual.
    let v = g.initial_velocity.scaled(1.05);
    let few = BoundaryValueOptions {
        initial_guess: InitialGuess::Given(v),
        max_iterations: 1,
        ..Default::default()
    };
    match solve_geodesic(&robot, &metric, &TABLE3_START, &TABLE3_GOAL, &few) {
        Err(Error::NoConvergence {
            iterations: 1,
            residual,
            ..
        }) => assert!(residual > 1e-10 && residual.is_finite()),
        other => panic!("expected non-convergence, got {other:?}"),
    }
}
