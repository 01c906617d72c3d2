//! The random-input suite at scale: `cargo run --release --example random_suite -- CASES
//! [FIRST_SEED] [BUDGET_MS]` plans CASES seeded random cases (the generator and oracle of
//! `tests/common/random_cases.rs`: random DH chains of 2 to 12 joints, the built-in arms and
//! the vendored URDFs, random ends, metrics and options) and prints the count per outcome and
//! per error kind, every wrong answer or panic, and the slowest cases.

#[path = "../tests/common/random_cases.rs"]
mod random_cases;

use random_cases::{run_case, Case, Outcome, Robots};
use std::collections::BTreeMap;
use std::time::Duration;

fn main() {
    let args: Vec<String> = std::env::args().skip(1).collect();
    let number = |k: usize, default: u64| -> u64 {
        args.get(k).map_or(default, |a| {
            a.parse()
                .unwrap_or_else(|_| panic!("argument {}: {a:?} is not a whole number", k + 1))
        })
    };
    let cases = number(0, 1000);
    let first = number(1, 0);
    let budget = Duration::from_millis(number(2, 500));
    let robots = Robots::load();
    let mut outcomes: BTreeMap<String, usize> = BTreeMap::new();
    let mut errors: BTreeMap<String, usize> = BTreeMap::new();
    let mut slowest: Vec<(Duration, u64, String, String)> = Vec::new();
    let mut total = Duration::ZERO;
    for seed in first..first + cases {
        let case = Case::new(seed, &robots, budget);
        let run = run_case(&case);
        total += run.elapsed;
        let (key, what) = match &run.outcome {
            Outcome::Success => ("success".to_string(), "success".to_string()),
            Outcome::Error { kind, message } => {
                *errors.entry(kind.clone()).or_default() += 1;
                ("typed error".to_string(), format!("{kind}: {message}"))
            }
            Outcome::Wrong(why) => {
                println!("seed {seed} ({}): WRONG: {why}", case.robot.name());
                ("wrong".to_string(), why.clone())
            }
            Outcome::Panic(why) => {
                println!("seed {seed} ({}): PANIC: {why}", case.robot.name());
                ("panic".to_string(), why.clone())
            }
        };
        *outcomes.entry(key).or_default() += 1;
        slowest.push((run.elapsed, seed, case.robot.name().to_string(), what));
        slowest.sort_by_key(|b| std::cmp::Reverse(b.0));
        slowest.truncate(5);
    }
    println!("{cases} cases from seed {first}, solve budget {budget:?}, total {total:.2?}");
    for (k, v) in &outcomes {
        println!("  {k:<12} {v}");
    }
    println!("typed errors by kind:");
    for (k, v) in &errors {
        println!("  {k:<40} {v}");
    }
    println!("slowest cases:");
    for (t, seed, robot, what) in &slowest {
        let what: String = what.chars().take(160).collect();
        println!("  {t:>10.2?}  seed {seed:<8} {robot:<20} {what}");
    }
}
