//! `cargo bench --bench rk4`: fixed-step RK4 boundary-value solves (which include the
//! step-doubling error estimate of the final path, half an integration) beside one RK4
//! integration of the same step count, on the paper's move and a pose + joint move.

use criterion::{criterion_group, criterion_main, Criterion};
use geotraj::geodesic::{
    integrate_geodesic, solve_geodesic, BoundaryValueMethod, BoundaryValueOptions, Guards,
    Integrator,
};
use geotraj::metric::{JointMetric, Metric, MetricTerm};
use geotraj::paper::{TABLE3_GOAL, TABLE3_START};
use geotraj::robot::builtin::rs06l;
use std::hint::black_box;

fn bench_rk4(c: &mut Criterion) {
    let robot = rs06l();
    let moves = [
        ("paper pose", Metric::pose(1e-3), TABLE3_START, TABLE3_GOAL),
        (
            "pose+joint",
            Metric::pose(0.5).plus(0.3, MetricTerm::Joint(JointMetric::identity(6))),
            [0.1, 0.5, -0.3, 1.0, -0.9, 0.2],
            [0.9, -0.2, 0.4, -0.5, 0.6, 1.1],
        ),
    ];
    let steps = 2000;
    let options = BoundaryValueOptions {
        integrator: Integrator::Rk4 { steps },
        method: BoundaryValueMethod::Shooting,
        ..Default::default()
    };
    let mut group = c.benchmark_group("rk4");
    for (name, metric, q0, q1) in &moves {
        let solve = || solve_geodesic(&robot, metric, q0, q1, &options).unwrap();
        let v0 = solve().initial_velocity;
        group.bench_function(format!("{name} solve, {steps} steps"), |b| {
            b.iter(|| black_box(solve()))
        });
        group.bench_function(format!("{name} one integration, {steps} steps"), |b| {
            b.iter(|| {
                black_box(
                    integrate_geodesic(
                        &robot,
                        metric,
                        q0,
                        &v0,
                        &options.integrator,
                        Guards::default(),
                    )
                    .unwrap(),
                )
            })
        });
    }
    group.finish();
}

criterion_group!(benches, bench_rk4);
criterion_main!(benches);
