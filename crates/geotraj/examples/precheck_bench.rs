//! Floor 1 of the failing-move work, measured side by side in one run: 40 seeded random RS06L
//! moves within the limits (`q1 = q0 + U(-1, 1)` per joint, 2 s, 1 kHz, the pose metric), each
//! planned with the pre-check ([`geotraj::planner::PlanOptions::precheck`]) and without it,
//! and in the metrics a user would try instead (`pose+joint` at the default lambda and at
//! lambda = 1, `joint`, `auto`). Prints every move, the outcome counts and error kinds, and
//! each failing move's time beside the time of the successful move of the nearest joint-space
//! length (median of alternating repetitions).
//!
//! `cargo run --release -p geotraj --example precheck_bench [-- REPEATS]` (default 5).

#[path = "../tests/common/random_moves.rs"]
mod random_moves;

use geotraj::metric::parse_metric;
use geotraj::planner::{Plan, PlanOptions, Planner};
use geotraj::robot::builtin::rs06l;
use geotraj::Error;
use random_moves::random_moves;
use std::collections::BTreeMap;
use std::time::{Duration, Instant};

fn kind(e: &Error) -> String {
    match e {
        Error::Singularity {
            kind,
            straight_line,
            ..
        } => format!(
            "{kind} singularity ({})",
            if *straight_line { "line" } else { "Newton" }
        ),
        Error::BranchChange { kind, .. } => format!("branch change ({kind})"),
        other => format!("{other:?}")
            .split([' ', '{', '('])
            .next()
            .unwrap_or("")
            .to_string(),
    }
}

fn timed(planner: &Planner, q0: &[f64], q1: &[f64]) -> (Duration, Result<Plan, Error>) {
    let t0 = Instant::now();
    let r = planner.plan(q0.to_vec(), q1.to_vec());
    (t0.elapsed(), r)
}

fn median(mut v: Vec<f64>) -> f64 {
    v.sort_by(f64::total_cmp);
    v[v.len() / 2]
}

fn main() {
    let repeats: usize = std::env::args()
        .nth(1)
        .map_or(5, |a| a.parse().expect("a whole number"));
    let robot = rs06l();
    let moves = random_moves(&robot, 22, 40);
    let options = |metric: &str, precheck: bool| PlanOptions {
        metric: (metric != "auto").then(|| parse_metric(metric, 6, 1e-3, 1e-3).unwrap()),
        auto_metric: metric == "auto",
        duration: 2.0,
        max_solve_time: Some(Duration::from_secs(5)),
        precheck,
        ..Default::default()
    };
    let with = Planner::new(&robot, options("pose", true));
    let without = Planner::new(&robot, options("pose", false));
    let others = [
        (
            "pose+joint",
            Planner::new(&robot, options("pose+joint", true)),
        ),
        (
            "pose+1*joint",
            Planner::new(&robot, options("pose+1*joint", true)),
        ),
        ("joint", Planner::new(&robot, options("joint", true))),
        ("auto", Planner::new(&robot, options("auto", true))),
    ];
    let mut kinds: BTreeMap<String, usize> = BTreeMap::new();
    let mut planned: BTreeMap<&str, usize> = BTreeMap::new();
    let mut failing = Vec::new();
    let mut succeeding = Vec::new();
    println!("move  with pre-check  without     outcome");
    for (i, (q0, q1)) in moves.iter().enumerate() {
        let (ta, a) = timed(&with, q0, q1);
        let (tb, b) = timed(&without, q0, q1);
        let outcome = match (&a, &b) {
            (Ok(_), Ok(_)) => "planned".to_string(),
            (Err(e), Err(f)) => format!("{} | without: {}", kind(e), kind(f)),
            _ => "OUTCOMES DIFFER".to_string(),
        };
        println!(
            "{i:>4} {:>12.3} ms {:>9.3} ms  {outcome}",
            ta.as_secs_f64() * 1e3,
            tb.as_secs_f64() * 1e3
        );
        let length: f64 = q0
            .iter()
            .zip(q1)
            .map(|(x, y)| (y - x) * (y - x))
            .sum::<f64>()
            .sqrt();
        match &a {
            Ok(_) => succeeding.push((length, i)),
            Err(e) => {
                *kinds.entry(kind(e)).or_default() += 1;
                failing.push((length, i));
            }
        }
        for (name, p) in &others {
            if p.plan(q0.clone(), q1.clone()).is_ok() {
                *planned.entry(name).or_default() += 1;
            }
        }
    }
    println!(
        "\npose metric: {} of 40 planned, {} failed",
        succeeding.len(),
        failing.len()
    );
    for (k, n) in &kinds {
        println!("  {n:>3}  {k}");
    }
    for (name, _) in &others {
        println!(
            "{name}: {} of 40 planned",
            planned.get(name).copied().unwrap_or(0)
        );
    }
    // Each failure beside the success of the nearest length, alternating repetitions.
    println!("\nfailing move (with / without pre-check) beside the success of the nearest length:");
    println!("fail  len   with ms  without ms | ok  len   ms   | with/ok  without/ok");
    let mut ratios = Vec::new();
    for &(length, i) in &failing {
        let Some(&(ok_length, j)) = succeeding
            .iter()
            .min_by(|a, b| (a.0 - length).abs().total_cmp(&(b.0 - length).abs()))
        else {
            break;
        };
        let (mut tw, mut tn, mut ts) = (Vec::new(), Vec::new(), Vec::new());
        for _ in 0..repeats {
            tw.push(timed(&with, &moves[i].0, &moves[i].1).0.as_secs_f64());
            ts.push(timed(&with, &moves[j].0, &moves[j].1).0.as_secs_f64());
            tn.push(timed(&without, &moves[i].0, &moves[i].1).0.as_secs_f64());
        }
        let (w, n, s) = (median(tw), median(tn), median(ts));
        ratios.push(w / s);
        println!(
            "{i:>4} {length:.2} {:>8.3} {:>10.3} | {j:>3} {ok_length:.2} {:>6.3} | {:>7.2} {:>10.1}",
            w * 1e3,
            n * 1e3,
            s * 1e3,
            w / s,
            n / s
        );
    }
    if !ratios.is_empty() {
        println!(
            "failure / success time with the pre-check: median {:.2}, max {:.2} (floor: at most 3)",
            median(ratios.clone()),
            ratios.iter().copied().fold(0.0, f64::max)
        );
    }
}
