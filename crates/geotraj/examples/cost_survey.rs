//! The cost of the boundary-value solve over seeded random moves on every arm (the built-in
//! robots, the vendored URDFs and random chains of 7 to 12 joints) in every metric that
//! applies (issue 22, floor 6; the arms, metrics and moves of `tests/common/cost_survey.rs`):
//! per arm and metric, the moves planned and failed, the median, 99th percentile and largest
//! solve time, the largest time over the median, and the same ratio of right-hand-side
//! evaluations over the planned moves.
//!
//! `cargo run --release -p geotraj --example cost_survey [-- MOVES [CHAINS]] [--full]`
//! (default 100 moves per arm and metric, 4 chains; each solve within 1 s). `--full` turns off the closed-form check
//! ([`geotraj::geodesic::BoundaryValueOptions::check_closed_form`]). `VERBOSE=1` prints the
//! slowest move of each row.

#[path = "../tests/common/cost_survey.rs"]
mod cost_survey;

use cost_survey::{arms, metric_for, moves, quantile, solve, METRICS};
use geotraj::geodesic::BoundaryValueOptions;
use std::time::Duration;

/// The time budget of one solve: a move that takes longer counts as failed and costs this much.
const BUDGET: Duration = Duration::from_secs(1);

fn main() {
    let args: Vec<String> = std::env::args().skip(1).collect();
    let full = args.iter().any(|a| a == "--full");
    let numbers: Vec<usize> = args.iter().filter_map(|a| a.parse().ok()).collect();
    let count = numbers.first().copied().unwrap_or(100);
    let chains = numbers.get(1).copied().unwrap_or(4);
    let verbose = std::env::var_os("VERBOSE").is_some();
    let options = BoundaryValueOptions {
        check_closed_form: !full,
        ..Default::default()
    };
    println!(
        "{:<22} {:<18} {:>7} {:>6}  {:>10} {:>10} {:>10} {:>8}  {:>9}",
        "arm",
        "metric",
        "planned",
        "failed",
        "median ms",
        "p99 ms",
        "max ms",
        "max/med",
        "evals max/med"
    );
    for arm in arms(chains) {
        for (m, text) in METRICS.iter().enumerate() {
            let Some(metric) = metric_for(&arm.robot, text) else {
                continue;
            };
            let seed = 1000 * m as u64 + arm.robot.dof() as u64;
            let solves: Vec<_> = moves(&arm.robot, seed, count)
                .iter()
                .map(|(q0, q1)| {
                    (
                        solve(&arm.robot, &metric, q0, q1, &options, Some(BUDGET)),
                        q0.clone(),
                        q1.clone(),
                    )
                })
                .collect();
            let mut times: Vec<f64> = solves
                .iter()
                .map(|s| s.0.time.as_secs_f64() * 1e3)
                .collect();
            let mut evals: Vec<usize> = solves.iter().filter_map(|s| s.0.evaluations).collect();
            let failed = solves.len() - evals.len();
            let median = quantile(&mut times, 0.5);
            let p99 = quantile(&mut times, 0.99);
            let max = quantile(&mut times, 1.0);
            let eval_ratio = if evals.is_empty() {
                f64::NAN
            } else {
                let med = quantile(&mut evals, 0.5) as f64;
                quantile(&mut evals, 1.0) as f64 / med
            };
            println!(
                "{:<22} {:<18} {:>7} {:>6}  {median:>10.3} {p99:>10.3} {max:>10.3} {:>8.1}  {eval_ratio:>9.1}",
                arm.name,
                text,
                evals.len(),
                failed,
                max / median
            );
            if verbose {
                let slowest = solves
                    .iter()
                    .max_by(|a, b| a.0.time.cmp(&b.0.time))
                    .expect("a move");
                let s = &slowest.0;
                println!(
                    "    slowest: {:?} -> {:?}: {:.3} ms, {}",
                    slowest.1,
                    slowest.2,
                    s.time.as_secs_f64() * 1e3,
                    match (&s.error, s.evaluations) {
                        (Some(e), _) => e.clone(),
                        (None, Some(k)) => format!("{k} evaluations"),
                        (None, None) => String::new(),
                    }
                );
            }
        }
    }
}
