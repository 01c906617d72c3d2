//! `--time-law optimal` end to end: the duration is an output, the CSV runs from 0 to exactly
//! T at rest at both ends within the limits, the summary names the limit binding on each
//! phase, `compare` runs every path time-optimally, and each bad limit is one clear error.

mod common;
use common::{geotraj, temp_dir};

const FROM: &str = "-1.73173,-0.43816,-1.93838,0.06514,-0.53183,-0.65825";
const TO: &str = "-1.0,-0.3,-1.8,0.1,-0.6,-0.5";

fn fails(args: &[&str]) -> String {
    let out = geotraj(args);
    let stderr = String::from_utf8_lossy(&out.stderr).to_string();
    assert!(!out.status.success(), "{args:?} succeeded");
    assert_eq!(out.status.code(), Some(1), "{args:?}");
    assert!(stderr.starts_with("error: "), "{args:?}: {stderr}");
    assert!(!stderr.contains("panicked"), "{args:?}: {stderr}");
    stderr
}

fn rows(csv: &str) -> Vec<Vec<f64>> {
    csv.lines()
        .skip(1)
        .map(|l| l.split(',').map(|v| v.parse::<f64>().unwrap()).collect())
        .collect()
}

#[test]
fn plan_optimal_is_at_rest_at_both_ends_within_the_limits_and_names_the_binding_limits() {
    let out = geotraj(&[
        "plan",
        "--robot",
        "rs06l",
        "--from",
        FROM,
        "--to",
        TO,
        "--time-law",
        "optimal",
        "--max-velocity",
        "1",
        "--max-acceleration",
        "2,2,2,4,4,4",
        "--max-tool-speed",
        "0.3",
        "--rate",
        "250",
    ]);
    let stderr = String::from_utf8_lossy(&out.stderr).to_string();
    assert!(out.status.success(), "{stderr}");
    let rows = rows(&String::from_utf8(out.stdout).unwrap());
    let t_end = rows.last().unwrap()[0];
    assert_eq!(rows[0][0], 0.0);
    let duration: f64 = stderr
        .lines()
        .find(|l| l.starts_with("time law"))
        .and_then(|l| l.split("T = ").nth(1))
        .and_then(|l| l.split(' ').next())
        .unwrap()
        .parse()
        .unwrap();
    assert_eq!(t_end, duration, "the last sample is at T");
    for r in [&rows[0], rows.last().unwrap()] {
        assert!(
            r[7..13].iter().all(|v| v.abs() < 1e-12),
            "not at rest: {r:?}"
        );
    }
    let accel = [2.0, 2.0, 2.0, 4.0, 4.0, 4.0];
    for r in &rows {
        for j in 0..6 {
            assert!(r[7 + j].abs() <= 1.0, "velocity {r:?}");
            assert!(r[13 + j].abs() <= accel[j], "acceleration {r:?}");
        }
    }
    assert!(stderr.contains("tool speed limit binds"), "{stderr}");
    assert!(stderr.contains("acceleration of JT"), "{stderr}");
    assert!(stderr.contains("% of its tool speed limit 0.3"), "{stderr}");
}

#[test]
fn plan_optimal_with_a_jerk_limit_holds_it_and_ends_at_rest() {
    let out = geotraj(&[
        "plan",
        "--robot",
        "rs06l",
        "--from",
        FROM,
        "--to",
        TO,
        "--time-law",
        "optimal",
        "--max-velocity",
        "1",
        "--max-acceleration",
        "2",
        "--max-jerk",
        "10",
        "--rate",
        "500",
    ]);
    let stderr = String::from_utf8_lossy(&out.stderr).to_string();
    assert!(out.status.success(), "{stderr}");
    let rows = rows(&String::from_utf8(out.stdout).unwrap());
    for r in [&rows[0], rows.last().unwrap()] {
        assert!(
            r[7..19].iter().all(|v| v.abs() < 1e-9),
            "not at rest: {r:?}"
        );
    }
    let peak = rows
        .iter()
        .flat_map(|r| r[19..25].iter().map(|v| v.abs()))
        .fold(0.0, f64::max);
    assert!(
        peak <= 10.0 * (1.0 + 1e-9) && peak > 1.0,
        "peak jerk {peak}"
    );
    for r in &rows {
        for j in 0..6 {
            assert!(
                r[7 + j].abs() <= 1.0 + 1e-9 && r[13 + j].abs() <= 2.0 + 1e-9,
                "{r:?}"
            );
        }
    }
}

#[test]
fn compare_optimal_runs_the_geodesic_and_the_joint_line_under_the_same_limits() {
    let dir = temp_dir("cli_time_optimal_compare");
    let out = geotraj(&[
        "compare",
        "--robot",
        "rs06l",
        "--from",
        FROM,
        "--to",
        TO,
        "--time-law",
        "optimal",
        "--max-velocity",
        "1",
        "--max-acceleration",
        "2",
        "--out",
        dir.to_str().unwrap(),
    ]);
    let stdout = String::from_utf8_lossy(&out.stdout).to_string();
    assert!(
        out.status.success(),
        "{}",
        String::from_utf8_lossy(&out.stderr)
    );
    let duration = |name: &str| -> f64 {
        stdout
            .lines()
            .find(|l| l.trim_start().starts_with(name) && l.contains("T = "))
            .and_then(|l| l.split("T = ").nth(1))
            .and_then(|l| l.split(' ').next())
            .unwrap_or_else(|| panic!("{name}: {stdout}"))
            .parse()
            .unwrap()
    };
    let (geo, line) = (duration("geodesic"), duration("joint line"));
    // The joint line is the shortest path in joint space, so under joint limits it is at
    // least as fast as any other path between the same ends.
    assert!(line <= geo && line > 0.0, "{stdout}");
    assert!(stdout.contains("cartesian line"), "{stdout}");
}

#[test]
fn bad_limits_are_one_clear_error_each() {
    let base = [
        "plan",
        "--robot",
        "rs06l",
        "--from",
        FROM,
        "--to",
        TO,
        "--time-law",
        "optimal",
    ];
    let with = |extra: &[&str]| -> String {
        let mut args = base.to_vec();
        args.extend_from_slice(extra);
        fails(&args)
    };
    let e = with(&["--max-acceleration", "1", "--duration", "3"]);
    assert!(e.contains("--duration") && e.contains("optimal"), "{e}");
    let e = with(&["--max-acceleration", "1,2"]);
    assert!(e.contains("2 values given, the robot has 6 joints"), "{e}");
    let e = with(&["--max-acceleration", "-1"]);
    assert!(e.contains("is -1; a limit must be positive"), "{e}");
    let e = with(&["--max-acceleration", "0"]);
    assert!(e.contains("is 0"), "{e}");
    let e = with(&["--max-acceleration", "inf"]);
    assert!(e.contains("--max-acceleration"), "{e}");
    let e = with(&["--max-acceleration", "nan"]);
    assert!(e.contains("--max-acceleration"), "{e}");
    let e = with(&["--max-acceleration", "1", "--velocity-scaling", "0"]);
    assert!(e.contains("outside (0, 1]"), "{e}");
    let e = with(&["--max-acceleration", "1", "--acceleration-scaling", "1.5"]);
    assert!(e.contains("outside (0, 1]"), "{e}");
    let e = with(&["--max-velocity", "1"]);
    assert!(
        e.contains("neither an acceleration nor a torque limit"),
        "{e}"
    );
    let e = with(&["--max-acceleration", "1", "--max-jerk", "-10"]);
    assert!(e.contains("--max-jerk"), "{e}");
    let e = with(&["--max-acceleration", "1", "--max-tool-speed", "-0.1"]);
    assert!(e.contains("--max-tool-speed"), "{e}");
    // A limit flag without the optimal law would be ignored: an error instead.
    let e = fails(&[
        "plan",
        "--robot",
        "rs06l",
        "--from",
        FROM,
        "--to",
        TO,
        "--max-velocity",
        "1",
    ]);
    assert!(e.contains("--time-law optimal"), "{e}");
}

#[test]
fn a_torque_limit_below_gravity_is_an_error_naming_joint_place_and_numbers() {
    let ur5 = concat!(
        env!("CARGO_MANIFEST_DIR"),
        "/../geotraj/tests/data/robots/ur5.urdf"
    );
    let e = fails(&[
        "plan",
        "--robot",
        ur5,
        "--tip",
        "tool0",
        "--from",
        "0,-1.2,1,-1,-1.5,0",
        "--to",
        "1.5,-0.6,0.5,-1.8,-1.2,1",
        "--metric",
        "joint",
        "--time-law",
        "optimal",
        "--max-torque",
        "150,5,150,28,28,28",
    ]);
    assert!(e.contains("torque limit cannot be met at s = "), "{e}");
    assert!(e.contains("joint 2 (shoulder_lift_joint)"), "{e}");
    assert!(e.contains("above the limit 5"), "{e}");
}
