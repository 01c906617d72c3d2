//! `--metric auto` ([`geotraj::planner::PlanOptions::auto_metric`]) on seeded random moves
//! within the limits of every built-in arm (`q1 = q0 + U(-1, 1)` per joint, 2 s, the uniform
//! time law, 1 kHz): per arm the share planned, the metric chosen, the largest distance of the
//! tool from the line among the regularized moves, and the plan times (median, 99th
//! percentile, max, max / median).
//!
//! `cargo run --release -p geotraj --example auto_survey [-- MOVES [SEED [ARM]]]` (default 200
//! moves, seed 22, every arm).

#[path = "../tests/common/random_moves.rs"]
mod random_moves;

use geotraj::planner::{MetricChoice, PlanOptions, Planner};
use geotraj::robot::builtin::{builtin_robot, BUILTIN_ROBOTS};
use geotraj::trajectory::cartesian_deviation;
use random_moves::random_moves;
use std::time::{Duration, Instant};

fn main() {
    let words: Vec<String> = std::env::args().skip(1).collect();
    let only = words.get(2).cloned();
    let args: Vec<u64> = words
        .iter()
        .take(2)
        .map(|a| a.parse().expect("a whole number"))
        .collect();
    let moves = args.first().copied().unwrap_or(200) as usize;
    let seed = args.get(1).copied().unwrap_or(22);
    println!(
        "{:<8} {:>7} {:>5} {:>5} {:>5} {:>10} {:>9} {:>9} {:>9} {:>7}",
        "arm", "planned", "pose", "reg", "joint", "reg dev m", "median", "p99", "max", "max/med"
    );
    for b in BUILTIN_ROBOTS {
        if only.as_ref().is_some_and(|name| name != b.name) {
            continue;
        }
        let robot = builtin_robot(b.name).expect("a built-in arm");
        let planner = Planner::new(
            &robot,
            PlanOptions {
                duration: 2.0,
                auto_metric: true,
                max_solve_time: Some(Duration::from_secs(5)),
                ..Default::default()
            },
        );
        let (mut planned, mut pose, mut reg, mut joint) = (0, 0, 0, 0);
        let mut deviation: f64 = 0.0;
        let mut times = Vec::with_capacity(moves);
        let mut failures = Vec::new();
        for (q0, q1) in random_moves(&robot, seed, moves) {
            let t0 = Instant::now();
            let result = planner.plan(q0.clone(), q1.clone());
            times.push(t0.elapsed().as_secs_f64());
            match result {
                Ok(plan) => {
                    planned += 1;
                    match plan.metric_choice {
                        Some(MetricChoice::Pose) => pose += 1,
                        Some(MetricChoice::Regularized { .. }) => {
                            reg += 1;
                            deviation =
                                deviation.max(cartesian_deviation(&plan.trajectory).line_distance);
                        }
                        Some(MetricChoice::Joint) | None => joint += 1,
                    }
                }
                Err(e) => failures.push(format!("  {q0:?} -> {q1:?}: {e}")),
            }
        }
        times.sort_by(f64::total_cmp);
        let at = |p: f64| times[((times.len() - 1) as f64 * p).round() as usize];
        let median = at(0.5);
        let max = *times.last().expect("moves");
        println!(
            "{:<8} {:>6.1}% {:>5} {:>5} {:>5} {:>10.2e} {:>7.2}ms {:>7.2}ms {:>7.2}ms {:>7.1}",
            b.name,
            100.0 * planned as f64 / moves as f64,
            pose,
            reg,
            joint,
            deviation,
            median * 1e3,
            at(0.99) * 1e3,
            max * 1e3,
            max / median
        );
        for f in failures {
            println!("{f}");
        }
    }
}
