//! Inputs that once hung, panicked or aborted on a huge allocation each end at once with one
//! error line naming the flag and the size; `--max-solve-time` bounds the solve.

mod common;
use common::fails_with_one_line;
use std::time::{Duration, Instant};

const FROM: &str = "-1.73173,-0.43816,-1.93838,0.06514,-0.53183,-0.65825";
const TO: &str = "-1.33122,-0.38488,-1.89743,0.05567,-0.52889,-0.55279";

/// Fails with one line within a second (process start included); returns the line.
fn fails_at_once(extra: &[&str]) -> String {
    let mut args = vec!["plan", "--robot", "rs06l", "--from", FROM, "--to", TO];
    args.extend_from_slice(extra);
    let t0 = Instant::now();
    let e = fails_with_one_line(&args);
    assert!(
        t0.elapsed() < Duration::from_secs(1),
        "{extra:?}: {:?}",
        t0.elapsed()
    );
    e
}

#[test]
fn a_tiny_length_scale_is_refused_instead_of_hanging() {
    let e = fails_at_once(&["--length-scale", "1e-160"]);
    assert!(e.contains("length scale") && e.contains("1e-160"), "{e}");
    let t0 = Instant::now();
    let e = fails_with_one_line(&[
        "compare",
        "--robot",
        "rs06l",
        "--from",
        FROM,
        "--to",
        TO,
        "--duration",
        "5",
        "--length-scale",
        "1e-160",
        "--out",
        "/dev/null",
    ]);
    assert!(t0.elapsed() < Duration::from_secs(1));
    assert!(e.contains("length scale"), "{e}");
}

#[test]
fn huge_step_and_sample_counts_are_refused_with_their_size() {
    let e = fails_at_once(&["--integrator", "rk4", "--rk4-steps", "18446744073709551615"]);
    assert!(
        e.contains("RK4 step count") && e.contains("at most 100000"),
        "{e}"
    );
    assert!(
        e.contains("18446744073709552000") || e.contains("1.8446744073709552e19"),
        "{e}"
    );
    let e = fails_at_once(&["--integrator", "rk4", "--rk4-steps", "10000000000"]);
    assert!(e.contains("10000000000"), "{e}");
    // Streamed to stdout, the cap is MAX_STREAMED_SAMPLES (tests/cli_stream.rs checks the
    // in-memory cap and the free space).
    let e = fails_at_once(&["--rate", "1e5", "--duration", "1e5"]);
    assert!(
        e.contains("number of samples") && e.contains("10000000000"),
        "{e}"
    );
    assert!(e.contains("at most 1000000000"), "{e}");
}

#[test]
fn the_solve_budget_is_a_flag_and_spending_it_names_the_method() {
    let e = fails_at_once(&["--max-solve-time", "1e-9"]);
    assert!(
        e.contains("time budget of 0.000000001 s") || e.contains("time budget of 1e-9 s"),
        "{e}"
    );
    assert!(e.contains("during shooting"), "{e}");
    for bad in ["0", "-1", "nan", "1e300"] {
        let e = fails_at_once(&["--max-solve-time", bad]);
        assert!(e.contains("--max-solve-time"), "{bad}: {e}");
    }
    let help = common::succeeds(&["plan", "--help"]).0;
    assert!(
        help.contains("--max-solve-time <SECONDS>") && help.contains("[default: 5]"),
        "{help}"
    );
}
