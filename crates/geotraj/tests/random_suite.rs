//! The random-input suite: seeded random planning cases (random DH chains of 2 to 12 joints,
//! the built-in arms and the vendored URDFs; random ends, metrics and options), each of which
//! must either succeed and pass the oracle of `common/random_cases.rs` (finite samples, the
//! exact sample count, both ends met, the straight tool line for 6-joint arms in the pose
//! metric, whatever the integrator) or return a typed error, never panic, and finish within
//! its work budget.
//! `cargo run --release --example random_suite -- CASES` runs as many as asked for.

mod common;
use common::random_cases::{run_case, Case, Outcome, Robots};
use std::collections::BTreeMap;
use std::time::Duration;

/// The work budget of each case's solve.
const BUDGET: Duration = Duration::from_millis(250);

/// A case's wall time may exceed its solve budget by the sampling and the inverse kinematics,
/// both bounded by their own caps: this much.
const SLACK: Duration = Duration::from_secs(3);

#[test]
fn random_cases_succeed_with_correct_samples_or_fail_with_a_typed_error() {
    let robots = Robots::load();
    let mut outcomes: BTreeMap<String, usize> = BTreeMap::new();
    let mut problems = Vec::new();
    for seed in 0..160 {
        let case = Case::new(seed, &robots, BUDGET);
        let run = run_case(&case);
        let key = match &run.outcome {
            Outcome::Success => "success".to_string(),
            Outcome::Error { kind, .. } => format!("error {kind}"),
            Outcome::Wrong(why) => {
                problems.push(format!("seed {seed} ({}): wrong: {why}", case.robot.name()));
                "wrong".into()
            }
            Outcome::Panic(why) => {
                problems.push(format!("seed {seed} ({}): panic: {why}", case.robot.name()));
                "panic".into()
            }
        };
        if run.elapsed > BUDGET + SLACK {
            problems.push(format!(
                "seed {seed} ({}): {:?}, over the budget",
                case.robot.name(),
                run.elapsed
            ));
        }
        *outcomes.entry(key).or_default() += 1;
    }
    assert!(problems.is_empty(), "{problems:#?}\noutcomes: {outcomes:?}");
    // The suite is worth running only if most cases exercise the oracle.
    let successes = outcomes.get("success").copied().unwrap_or(0);
    assert!(successes >= 60, "only {successes} successes: {outcomes:?}");
}

/// The two cases on which fixed-step RK4 once returned a path off the straight line (a wrist
/// singularity passed too fast for its steps): now on the line or `Rk4StepsTooFew`.
#[test]
fn rk4_cases_once_off_the_line_are_on_it_or_a_typed_error() {
    let robots = Robots::load();
    for seed in [51551, 76054] {
        let case = Case::new(seed, &robots, BUDGET);
        match run_case(&case).outcome {
            Outcome::Success => {}
            Outcome::Error { message, .. } => {
                assert!(message.contains("RK4 with"), "seed {seed}: {message}")
            }
            other => panic!("seed {seed}: {other:?}"),
        }
    }
}
