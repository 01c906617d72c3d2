//! `geotraj plan` at singularities, on a redundant arm and against joint limits: one clear
//! error line naming the singularity (with the time on the move) or the violated limit, and
//! the flags that avoid it.

mod common;
use common::{fails_with_one_line as fails, geotraj, succeeds, summary_value};

const CROSS_FROM: &str = "0.2,-0.4,-2.2,0.3,-0.4,0.2";
const CROSS_TO: &str = "0.3,-0.3,-2.1,0.2,0.4,0.1";

#[test]
fn the_wrist_crossing_fails_with_the_pose_metric_naming_the_wrist_and_the_time() {
    let err = fails(&[
        "plan", "--robot", "rs06l", "--from", CROSS_FROM, "--to", CROSS_TO, "--rate", "50",
    ]);
    for word in [
        "wrist singularity",
        "straight tool line",
        "tool at (",
        "--metric pose+joint",
    ] {
        assert!(err.contains(word), "{word:?} missing: {err}");
    }
    // t = s T with T = 5 s: the line meets it mid-move.
    let t: f64 = err
        .split("at t = ")
        .nth(1)
        .unwrap()
        .split(' ')
        .next()
        .unwrap()
        .parse()
        .unwrap();
    let s: f64 = err
        .split("path parameter s = ")
        .nth(1)
        .unwrap()
        .split(')')
        .next()
        .unwrap()
        .parse()
        .unwrap();
    assert!((t - 5.0 * s).abs() < 1e-3, "t = {t}, s = {s}");
    assert!(t > 1.5 && t < 3.5, "{t}");
    // With a rest-to-rest time law the same path parameter comes at another time.
    let err = fails(&[
        "plan",
        "--robot",
        "rs06l",
        "--from",
        CROSS_FROM,
        "--to",
        CROSS_TO,
        "--rate",
        "50",
        "--time-law",
        "quintic",
    ]);
    let tq: f64 = err
        .split("at t = ")
        .nth(1)
        .unwrap()
        .split(' ')
        .next()
        .unwrap()
        .parse()
        .unwrap();
    assert!((tq - t).abs() > 1e-3 && tq > 0.0 && tq < 5.0, "{tq} vs {t}");
}

#[test]
fn the_wrist_crossing_succeeds_with_the_regularized_metric() {
    let out = geotraj(&[
        "plan",
        "--robot",
        "rs06l",
        "--from",
        CROSS_FROM,
        "--to",
        CROSS_TO,
        "--rate",
        "50",
        "--metric",
        "pose+joint",
        "--out",
        "/dev/null",
    ]);
    let summary = String::from_utf8_lossy(&out.stdout).to_string();
    assert!(
        out.status.success(),
        "{}",
        String::from_utf8_lossy(&out.stderr)
    );
    assert!(summary_value(&summary, "line distance") < 1e-6, "{summary}");
    assert!(
        summary_value(&summary, "peak joint speed") < 0.5,
        "{summary}"
    );
    assert!(
        summary_value(&summary, "endpoint error") <= 1e-10,
        "{summary}"
    );
}

#[test]
fn the_panda_defaults_to_the_regularized_metric_and_refuses_the_pose_metric_alone() {
    let from = "0,-0.3,0,-2,0,1.8,0.5";
    let to = "0.2,-0.2,0.1,-1.9,0.1,1.7,0.4";
    let (summary, _) = succeeds(&[
        "plan",
        "--robot",
        "panda",
        "--from",
        from,
        "--to",
        to,
        "--rate",
        "50",
        "--out",
        "/dev/null",
    ]);
    assert!(
        summary.contains("metric              pose (L = 0.001 m) + 0.001 * joint"),
        "{summary}"
    );
    assert!(summary_value(&summary, "line distance") < 1e-6, "{summary}");
    let err = fails(&[
        "plan", "--robot", "panda", "--from", from, "--to", to, "--metric", "pose",
    ]);
    assert!(
        err.contains("rank at most 6") && err.contains("7 joints"),
        "{err}"
    );
    assert!(err.contains("--metric pose+joint"), "{err}");
}

#[test]
fn a_too_fast_move_names_the_joint_the_time_and_the_speed() {
    // Joint 1 moves 0.5 rad in 0.2 s: 2.5 rad/s on the joint line, above the Panda's 2.175.
    let from = "0,-0.3,0,-2,0,1.8,0.5";
    let to = "0.5,-0.3,0,-2,0,1.8,0.5";
    let args = [
        "plan",
        "--robot",
        "panda",
        "--from",
        from,
        "--to",
        to,
        "--duration",
        "0.2",
        "--rate",
        "100",
        "--metric",
        "joint",
    ];
    let err = fails(&args);
    assert!(err.contains("velocity limit violated"), "{err}");
    assert!(err.contains("joint 1 (panda_joint1) = 2.5"), "{err}");
    assert!(
        err.contains("at t = 0 s") && err.contains("(limit 2.175)"),
        "{err}"
    );
    // --allow-limit-violations turns it into a warning and writes the trajectory.
    let mut allowed = args.to_vec();
    allowed.push("--allow-limit-violations");
    let (csv, stderr) = succeeds(&allowed);
    assert!(
        stderr.starts_with("warning: velocity limit violated: joint 1 (panda_joint1)"),
        "{stderr}"
    );
    assert_eq!(csv.lines().count(), 1 + 21, "header and 21 samples");
}
