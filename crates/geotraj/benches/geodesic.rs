//! `cargo bench`: the geodesic right-hand side, the paper's boundary-value solve (with and
//! without the closed-form check), and sampling.

use criterion::{criterion_group, criterion_main, BatchSize, Criterion};
use geotraj::geodesic::{solve_geodesic, BoundaryValueOptions, Guards};
use geotraj::metric::{
    geodesic_acceleration, JointMetric, Metric, MetricTerm, DEFAULT_SINGULAR_THRESHOLD,
};
use geotraj::paper::{DURATION, TABLE3_GOAL, TABLE3_START};
use geotraj::robot::builtin::{builtin_robot, rs06l};
use geotraj::robot::dh::{robot_from_dh, DhConvention, DhRow};
use geotraj::robot::{JointKind, JointLimits};
use geotraj::trajectory::{sample_trajectory, SamplingOptions};
use geotraj::Robot;
use std::hint::black_box;

/// A 12-joint standard-DH chain with alternating twists, to show how the cost grows with n.
fn synthetic_chain(n: usize) -> Robot {
    let rows: Vec<DhRow> = (0..n)
        .map(|i| DhRow {
            name: format!("j{}", i + 1),
            kind: JointKind::Revolute,
            alpha: if i % 2 == 0 {
                std::f64::consts::FRAC_PI_2
            } else {
                -std::f64::consts::FRAC_PI_2
            },
            a: 0.05,
            d: 0.1,
            theta_offset: 0.0,
            limits: JointLimits::position(-3.0, 3.0),
        })
        .collect();
    robot_from_dh(
        "synthetic",
        "bench",
        DhConvention::Standard,
        &rows,
        Default::default(),
    )
    .unwrap()
}

fn bench_rhs(c: &mut Criterion) {
    let cases: Vec<(String, Robot, Metric)> = vec![
        ("rs06l pose".into(), rs06l(), Metric::pose(1e-3)),
        (
            "panda pose+joint".into(),
            builtin_robot("panda").unwrap(),
            Metric::pose(1e-3).plus(1e-3, MetricTerm::Joint(JointMetric::identity(7))),
        ),
        (
            "panda pose+kinetic".into(),
            builtin_robot("panda").unwrap(),
            Metric::pose(1e-3).plus(0.1, MetricTerm::Kinetic),
        ),
        (
            "synthetic-12 pose+joint".into(),
            synthetic_chain(12),
            Metric::pose(1e-3).plus(1e-3, MetricTerm::Joint(JointMetric::identity(12))),
        ),
    ];
    let mut group = c.benchmark_group("geodesic_acceleration");
    for (name, robot, metric) in &cases {
        let n = robot.dof();
        let q: Vec<f64> = (0..n).map(|i| 0.3 + 0.1 * i as f64).collect();
        let qd: Vec<f64> = (0..n).map(|i| 0.2 - 0.05 * i as f64).collect();
        group.bench_function(name.as_str(), |b| {
            b.iter(|| {
                geodesic_acceleration(
                    robot,
                    metric,
                    black_box(&q),
                    black_box(&qd),
                    DEFAULT_SINGULAR_THRESHOLD,
                )
            })
        });
    }
    group.finish();
}

fn bench_paper(c: &mut Criterion) {
    let robot = rs06l();
    let metric = Metric::pose(1e-3);
    let options = BoundaryValueOptions::default();
    c.bench_function("paper boundary-value solve", |b| {
        b.iter(|| {
            solve_geodesic(
                &robot,
                &metric,
                black_box(&TABLE3_START),
                &TABLE3_GOAL,
                &options,
            )
            .unwrap()
        })
    });
    // The same solve without the closed-form check: one DOPRI5 integration at 1e-12.
    let full = BoundaryValueOptions {
        check_closed_form: false,
        ..Default::default()
    };
    c.bench_function(
        "paper boundary-value solve (full, no closed-form check)",
        |b| {
            b.iter(|| {
                solve_geodesic(
                    &robot,
                    &metric,
                    black_box(&TABLE3_START),
                    &TABLE3_GOAL,
                    &full,
                )
                .unwrap()
            })
        },
    );
    let geodesic = solve_geodesic(&robot, &metric, &TABLE3_START, &TABLE3_GOAL, &options).unwrap();
    let sampling = SamplingOptions::uniform(DURATION, 1000.0);
    c.bench_function("paper trajectory 5 s at 1 kHz", |b| {
        b.iter_batched(
            || (),
            |_| {
                sample_trajectory(&robot, &metric, &geodesic, &sampling, &Guards::default())
                    .unwrap()
            },
            BatchSize::SmallInput,
        )
    });
}

criterion_group!(benches, bench_rhs, bench_paper);
criterion_main!(benches);
