//! `cargo bench --bench batch`: throughput of [`geotraj::batch::plan_many`] on every core, and
//! the cost of one plan on one thread, for random non-singular moves with 100 samples each:
//! RS06L in the pose metric, the Panda (its URDF, with inertials) in the kinetic-energy metric.
//!
//! Each group reports elements (plans) per second; `plan_many` on the machine's cores beside
//! the same plans one after another on one thread, so the two are compared in one run.

use criterion::{criterion_group, criterion_main, BenchmarkId, Criterion, Throughput};
use geotraj::batch::{plan_many, thread_pool, Job};
use geotraj::metric::Metric;
use geotraj::planner::{PlanOptions, Planner};
use geotraj::robot::builtin::rs06l;
use geotraj::robot::urdf::robot_from_urdf;
use geotraj::Robot;
use rand::rngs::StdRng;
use rand::{RngExt, SeedableRng};

/// Moves per measured batch.
const MOVES: usize = 512;

/// 100 samples: `t = k / 100` for `k = 0..=99`, the last at `T = 0.99 s`.
fn options(metric: Metric) -> PlanOptions {
    PlanOptions {
        metric: Some(metric),
        duration: 0.99,
        rate: 100.0,
        ..Default::default()
    }
}

/// `count` random moves of `robot` that `planner` plans: starts uniform in the middle half of
/// each joint's range, goals within `step` rad of them; moves that fail (near a singularity
/// or a limit) are drawn again, so every measured plan succeeds.
fn random_moves(
    planner: &Planner,
    robot: &Robot,
    step: f64,
    count: usize,
) -> Vec<(Vec<f64>, Vec<f64>)> {
    let mut rng = StdRng::seed_from_u64(21);
    let mut moves = Vec::with_capacity(count);
    while moves.len() < count {
        let q0: Vec<f64> = robot
            .joints()
            .iter()
            .map(|j| {
                let (lo, hi) = (j.limits.lower.max(-3.0), j.limits.upper.min(3.0));
                let mid = 0.5 * (lo + hi);
                let half = 0.25 * (hi - lo);
                rng.random_range(mid - half..mid + half)
            })
            .collect();
        let q1: Vec<f64> = q0
            .iter()
            .map(|q| q + rng.random_range(-step..step))
            .collect();
        if let Ok(plan) = planner.plan(q0.clone(), q1.clone()) {
            assert_eq!(plan.trajectory.samples.len(), 100);
            moves.push((q0, q1));
        }
    }
    moves
}

fn bench_robot(c: &mut Criterion, name: &str, robot: &Robot, metric: Metric, step: f64) {
    let planner = Planner::new(robot, options(metric));
    let moves = random_moves(&planner, robot, step, MOVES);
    let jobs: Vec<Job> = moves
        .iter()
        .map(|(a, b)| Job {
            planner: &planner,
            from: a.clone().into(),
            to: b.clone().into(),
        })
        .collect();
    let pool = thread_pool(None).unwrap();
    let mut group = c.benchmark_group(name);
    group.sample_size(10);
    group.throughput(Throughput::Elements(MOVES as u64));
    group.bench_function(
        BenchmarkId::new(
            "plan_many",
            format!("{} threads", pool.current_num_threads()),
        ),
        |b| {
            b.iter(|| {
                let plans = pool.install(|| plan_many(&jobs, |_, r| r.is_ok()));
                assert!(plans.iter().all(|ok| *ok));
            })
        },
    );
    group.bench_function(BenchmarkId::new("one thread", "Planner::plan"), |b| {
        b.iter(|| {
            for job in &jobs {
                planner.plan(job.from.clone(), job.to.clone()).unwrap();
            }
        })
    });
    group.finish();
}

fn bench_batches(c: &mut Criterion) {
    bench_robot(
        c,
        "batch_rs06l_pose_100_samples",
        &rs06l(),
        Metric::pose(1e-3),
        0.5,
    );
    let urdf = include_str!("../tests/data/robots/panda.urdf");
    let panda = robot_from_urdf(urdf, None, Some("panda_link8")).unwrap();
    bench_robot(
        c,
        "batch_panda_kinetic_100_samples",
        &panda,
        Metric::kinetic(),
        0.5,
    );
}

criterion_group!(benches, bench_batches);
criterion_main!(benches);
