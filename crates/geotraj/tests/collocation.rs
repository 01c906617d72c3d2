//! The collocation solver held against shooting (an independent algorithm: adaptive DOPRI5
//! integration and Newton on the initial velocity) on the real URDFs of `tests/data/robots`, its
//! exact special case (the joint metric), its residual against `G a + b`, and its failures.

use geotraj::geodesic::{
    solve_geodesic, Attempt, BoundaryValueMethod, BoundaryValueOptions, Geodesic, SolvedBy,
};
use geotraj::metric::{
    geodesic_residual, geodesic_terms, JointMetric, Metric, MetricTerm, ResidualGeometry,
};
use geotraj::{Error, JointVector, Robot};
use rand::rngs::StdRng;
use rand::{RngExt, SeedableRng};

mod common;
use common::load_urdf;

fn with_method(method: BoundaryValueMethod) -> BoundaryValueOptions {
    BoundaryValueOptions {
        method,
        ..Default::default()
    }
}

/// The geodesic by `method`; a failure panics with `what`.
fn solve_by(
    robot: &Robot,
    metric: &Metric,
    (q0, q1): (&[f64], &[f64]),
    method: BoundaryValueMethod,
    what: &str,
) -> Geodesic {
    solve_geodesic(robot, metric, q0, q1, &with_method(method))
        .unwrap_or_else(|e| panic!("{what} ({method:?}): {e}"))
}

/// A random configuration inside the limits (15% margin) and a goal up to `reach` (> 0) rad
/// away.
fn random_move(robot: &Robot, rng: &mut StdRng, reach: f64) -> (Vec<f64>, Vec<f64>) {
    let q0: Vec<f64> = robot
        .joints()
        .iter()
        .map(|j| {
            let (lo, hi) = (j.limits.lower.max(-3.0), j.limits.upper.min(3.0));
            let margin = 0.15 * (hi - lo);
            rng.random_range(lo + margin..hi - margin)
        })
        .collect();
    let q1 = q0
        .iter()
        .zip(robot.joints())
        .map(|(q, j)| {
            (q + rng.random_range(-reach..reach))
                .clamp(j.limits.lower + 0.01, j.limits.upper - 0.01)
        })
        .collect();
    (q0, q1)
}

/// Largest difference of `q` and of `dq/ds` between two paths, on 201 points.
fn path_difference(a: &Geodesic, b: &Geodesic) -> (f64, f64) {
    (0..=200).fold((0.0_f64, 0.0_f64), |(dq, dv), k| {
        let s = k as f64 / 200.0;
        let (ya, yb) = (a.path.eval(s), b.path.eval(s));
        (
            dq.max(ya.q.sub(&yb.q).max_abs()),
            dv.max(ya.v.sub(&yb.v).max_abs()),
        )
    })
}

fn assert_collocated(g: &Geodesic, what: &str) {
    assert!(
        matches!(g.report.method, SolvedBy::Collocation { .. }),
        "{what}: solved by {:?}",
        g.report.method
    );
}

#[test]
fn kinetic_collocation_matches_shooting_on_every_vendored_arm() {
    let mut rng = StdRng::seed_from_u64(11);
    let metric = Metric::kinetic();
    for (file, tip) in [
        ("panda.urdf", "panda_link8"),
        ("ur5.urdf", "tool0"),
        ("kuka_iiwa.urdf", "lbr_iiwa_link_7"),
        ("kuka_kr16_2.urdf", "tool0"),
    ] {
        let robot = load_urdf(file, tip);
        for k in 0..3 {
            let (q0, q1) = random_move(&robot, &mut rng, 0.5);
            let what = format!("{} move {k}", robot.name());
            let ends = (&q0[..], &q1[..]);
            let c = solve_by(
                &robot,
                &metric,
                ends,
                BoundaryValueMethod::Collocation,
                &what,
            );
            assert_collocated(&c, &what);
            let s = solve_by(&robot, &metric, ends, BoundaryValueMethod::Shooting, &what);
            let (dq, dv) = path_difference(&c, &s);
            assert!(dq < 1e-10 && dv < 1e-9, "{what}: |dq| {dq:e}, |dv| {dv:e}");
            // The endpoints are exact by construction.
            assert_eq!(c.path.start().q.to_vec(), q0, "{what}");
            assert_eq!(c.path.end().q.to_vec(), q1, "{what}");
        }
    }
}

#[test]
fn summed_metrics_collocate_to_the_shooting_geodesic() {
    let robot = load_urdf("panda.urdf", "panda_link8");
    let n = robot.dof();
    let q0 = [0.0, -0.5, 0.0, -2.0, 0.0, 1.5, 0.5];
    let q1 = [0.5, -0.2, 0.3, -1.8, 0.2, 1.8, 0.8];
    for metric in [
        Metric::kinetic().plus(0.1, MetricTerm::Joint(JointMetric::identity(n))),
        Metric::pose(1.0)
            .plus(1e-3, MetricTerm::Joint(JointMetric::identity(n)))
            .plus(1.0, MetricTerm::Kinetic),
    ] {
        let what = format!("{metric:?}");
        let c = solve_geodesic(&robot, &metric, &q0, &q1, &BoundaryValueOptions::default())
            .unwrap_or_else(|e| panic!("{what}: {e}"));
        assert_collocated(&c, &what);
        let s = solve_by(
            &robot,
            &metric,
            (&q0, &q1),
            BoundaryValueMethod::Shooting,
            &what,
        );
        let (dq, dv) = path_difference(&c, &s);
        assert!(dq < 1e-10 && dv < 1e-9, "{what}: |dq| {dq:e}, |dv| {dv:e}");
    }
}

#[test]
fn the_joint_metric_collocates_to_the_joint_line() {
    let robot = load_urdf("ur5.urdf", "tool0");
    let metric = Metric::joint(robot.dof());
    let q0 = [0.3, -1.2, 1.0, -0.5, 0.8, 0.1];
    let q1 = [-0.4, -0.9, 1.6, 0.2, 0.3, -0.7];
    let ends = (&q0[..], &q1[..]);
    let g = solve_by(
        &robot,
        &metric,
        ends,
        BoundaryValueMethod::Collocation,
        "joint",
    );
    assert_collocated(&g, "joint metric");
    // The joint line has zero residual: one correction (of zero) ends it.
    assert!(g.report.iterations <= 2, "{:?}", g.report);
    for k in 0..=50 {
        let s = k as f64 / 50.0;
        let y = g.path.eval(s);
        for i in 0..6 {
            assert!((y.q[i] - (q0[i] + s * (q1[i] - q0[i]))).abs() < 1e-14);
            assert!((y.v[i] - (q1[i] - q0[i])).abs() < 1e-12);
        }
    }
}

#[test]
fn the_residual_is_g_times_the_acceleration_plus_b() {
    let robot = load_urdf("panda.urdf", "panda_link8");
    let n = robot.dof();
    let metric = Metric::pose(0.5)
        .plus(0.3, MetricTerm::Joint(JointMetric::identity(n)))
        .plus(2.0, MetricTerm::Kinetic);
    let mut rng = StdRng::seed_from_u64(3);
    for _ in 0..20 {
        let (q, _) = random_move(&robot, &mut rng, 0.1);
        let v: Vec<f64> = (0..n).map(|_| rng.random_range(-1.0..1.0)).collect();
        let a: Vec<f64> = (0..n).map(|_| rng.random_range(-2.0..2.0)).collect();
        let t = geodesic_terms(&robot, &metric, &q, &v);
        let expected =
            t.g.mul_vector(&JointVector::from_slice(&a).unwrap())
                .add_scaled(1.0, &t.b);
        let r = geodesic_residual(&robot, &metric, &q, &v, &a);
        let scale = expected.max_abs().max(1.0);
        assert!(
            r.sub(&expected).max_abs() < 1e-12 * scale,
            "{r:?} vs {expected:?}"
        );
        // One geometry, several velocities and accelerations; and G from it.
        let geometry = ResidualGeometry::new(&robot, &metric, &q);
        for k in [0.0, 1.0, -2.5] {
            let (vk, ak): (Vec<f64>, Vec<f64>) = v
                .iter()
                .zip(&a)
                .map(|(x, y)| (k * x + y, x - k * y))
                .unzip();
            let once = geodesic_residual(&robot, &metric, &q, &vk, &ak);
            assert_eq!(geometry.residual(&vk, &ak), once);
        }
        let g = geometry.metric_tensor();
        assert!(
            g.add_scaled(-1.0, &t.g).max_abs() < 1e-13 * t.g.max_abs(),
            "{g:?} vs {:?}",
            t.g
        );
    }
}

#[test]
fn collocation_that_does_not_contract_is_an_error_and_auto_falls_back_to_shooting() {
    // The pose metric in millimetres bends the Panda's geodesic far from the joint line:
    // collocation from the joint line does not contract on this move.
    let robot = load_urdf("panda.urdf", "panda_link8");
    let n = robot.dof();
    let q0 = [0.0, -0.5, 0.0, -2.0, 0.0, 1.5, 0.5];
    let q1 = [0.5, -0.2, 0.3, -1.8, 0.2, 1.8, 0.8];
    let pose = Metric::pose(1e-3).plus(1e-3, MetricTerm::Joint(JointMetric::identity(n)));
    match solve_geodesic(
        &robot,
        &pose,
        &q0,
        &q1,
        &with_method(BoundaryValueMethod::Collocation),
    ) {
        Err(e @ Error::CollocationNoConvergence { .. }) => {
            assert!(
                e.to_string().starts_with("collocation did not converge"),
                "{e}"
            )
        }
        other => panic!("{other:?}"),
    }
    // With a small kinetic term Auto chooses collocation, which fails the same way; shooting
    // then solves it and the report says why.
    let mixed = pose.plus(1e-3, MetricTerm::Kinetic);
    let g = solve_geodesic(&robot, &mixed, &q0, &q1, &BoundaryValueOptions::default()).unwrap();
    assert_eq!(g.report.method, SolvedBy::Shooting);
    // The collocation iteration and the continuation after it both failed to converge.
    let attempts: Vec<Attempt> = g.report.failures.iter().map(|f| f.attempt).collect();
    assert_eq!(
        attempts.get(..2),
        Some(&[Attempt::Collocation, Attempt::Continuation][..]),
        "{:?}",
        g.report.failures
    );
    for f in &g.report.failures[..2] {
        assert!(
            matches!(f.error, Error::CollocationNoConvergence { .. }),
            "{f:?}"
        );
    }
    assert!(g.report.residual <= 1e-10);
}

#[test]
fn fifty_seeded_panda_moves_collocate_with_exact_ends_and_constant_speed() {
    let robot = load_urdf("panda.urdf", "panda_link8");
    let metric = Metric::kinetic();
    let mut rng = StdRng::seed_from_u64(2026);
    let mut collocated = 0;
    for k in 0..50 {
        let (q0, q1) = random_move(&robot, &mut rng, 1.0);
        let what = format!("move {k}: {q0:?} -> {q1:?}");
        let g = solve_geodesic(&robot, &metric, &q0, &q1, &BoundaryValueOptions::default())
            .unwrap_or_else(|e| panic!("{what}: {e}"));
        let goal = JointVector::from_slice(&q1).unwrap();
        assert!(g.path.end().q.sub(&goal).max_abs() <= 1e-10, "{what}");
        let (_, spread) = geotraj::geodesic::path_length(&robot, &metric, &g.path);
        assert!(spread < 1e-9, "{what}: metric speed varies by {spread:e}");
        if let SolvedBy::Collocation {
            correction, tail, ..
        } = g.report.method
        {
            collocated += 1;
            assert!(
                correction <= 1e-12 && tail <= 1e-12,
                "{what}: {:?}",
                g.report
            );
        }
    }
    // Moves of up to 1 rad per joint are ordinary for collocation: shooting is the fallback,
    // not the rule.
    eprintln!("{collocated} of 50 collocated");
    assert!(collocated >= 45, "only {collocated} of 50 collocated");
}
