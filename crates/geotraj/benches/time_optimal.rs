//! `cargo bench --bench time_optimal`: the time-optimal law of the paper's move (the RS06L
//! from Table 3 at t = 0 to Table 3 at t = 5 s, pose metric with L = 1 mm) under joint
//! velocity and acceleration limits: the default (second-order) grid, half and twice its size,
//! and beside it the first-order grid of 2000 segments (constant path acceleration per
//! segment) that reaches about the same accuracy; and the same law sampled at 1 kHz and
//! checked against every limit; and the jerk-limited law of the same move.

use criterion::{criterion_group, criterion_main, Criterion};
use geotraj::geodesic::{solve_geodesic, BoundaryValueOptions};
use geotraj::metric::Metric;
use geotraj::paper::{TABLE3_GOAL, TABLE3_START};
use geotraj::robot::builtin::rs06l;
use geotraj::time_optimal::{time_optimal_profile, time_optimal_trajectory, TimeOptimalOptions};
use geotraj::Limits;
use std::hint::black_box;

fn bench(c: &mut Criterion) {
    let robot = rs06l();
    let metric = Metric::pose(1e-3);
    let geodesic = solve_geodesic(
        &robot,
        &metric,
        &TABLE3_START,
        &TABLE3_GOAL,
        &BoundaryValueOptions::default(),
    )
    .expect("the paper's move");
    let limits = Limits {
        max_velocity: vec![
            Some(1.0),
            Some(1.0),
            Some(1.2),
            Some(2.0),
            Some(2.0),
            Some(3.0),
        ],
        max_acceleration: vec![
            Some(2.0),
            Some(2.0),
            Some(3.0),
            Some(5.0),
            Some(5.0),
            Some(8.0),
        ],
        ..Limits::default()
    };
    let default = TimeOptimalOptions::default();
    let first_order = TimeOptimalOptions {
        segments: 2000,
        second_order: false,
        ..default
    };
    for options in [
        first_order,
        TimeOptimalOptions {
            segments: default.segments / 2,
            ..default
        },
        default,
        TimeOptimalOptions {
            segments: default.segments * 2,
            ..default
        },
    ] {
        let (segments, order) = (
            options.segments,
            if options.second_order {
                "second"
            } else {
                "first"
            },
        );
        c.bench_function(
            &format!(
                "time-optimal profile, paper move, velocity + acceleration, {order}-order grid, {segments} segments"
            ),
            |b| {
                b.iter(|| {
                    time_optimal_profile(&robot, &metric, &geodesic, black_box(&limits), &options)
                        .expect("feasible")
                })
            },
        );
    }
    let with_jerk = Limits {
        max_jerk: vec![Some(20.0); 6],
        ..limits.clone()
    };
    c.bench_function(
        "time-optimal profile, paper move, velocity + acceleration + jerk 20",
        |b| {
            b.iter(|| {
                time_optimal_profile(&robot, &metric, &geodesic, black_box(&with_jerk), &default)
                    .expect("feasible")
            })
        },
    );
    c.bench_function(
        "time-optimal trajectory, paper move, velocity + acceleration, sampled at 1 kHz and checked",
        |b| {
            b.iter(|| {
                time_optimal_trajectory(&robot, &metric, &geodesic, black_box(&limits), &default, 1000.0)
                    .expect("feasible")
            })
        },
    );
}

criterion_group!(benches, bench);
criterion_main!(benches);
