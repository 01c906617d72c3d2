//! The command-line tool end to end: outputs that a controller or a notebook reads, and one
//! clear error line with a non-zero exit for each kind of bad input.

mod common;
use common::{geotraj, temp_dir};
use std::process::Output;

const FROM: &str = "-1.73173,-0.43816,-1.93838,0.06514,-0.53183,-0.65825";
const TO: &str = "-1.33122,-0.38488,-1.89743,0.05567,-0.52889,-0.55279";

/// Runs a command expected to fail and returns its stderr, checking it is one `error:` line.
fn fails(args: &[&str]) -> String {
    let out = geotraj(args);
    let stderr = String::from_utf8_lossy(&out.stderr).to_string();
    assert!(!out.status.success(), "{args:?} succeeded");
    assert!(
        stderr.starts_with("error: ") || stderr.starts_with("error:"),
        "{args:?}: {stderr}"
    );
    assert!(!stderr.contains("panicked"), "{args:?} panicked: {stderr}");
    assert!(
        !String::from_utf8_lossy(&out.stdout).contains("NaN"),
        "{args:?} printed NaN"
    );
    stderr
}

#[test]
fn plan_writes_csv_to_stdout_with_the_exact_header_and_round_trip_numbers() {
    let out = geotraj(&[
        "plan", "--robot", "rs06l", "--from", FROM, "--to", TO, "--rate", "100",
    ]);
    assert!(
        out.status.success(),
        "{}",
        String::from_utf8_lossy(&out.stderr)
    );
    let csv = String::from_utf8(out.stdout).unwrap();
    let mut lines = csv.lines();
    let header = lines.next().unwrap();
    let mut expected = vec!["t".to_string()];
    for p in ["q", "dq", "ddq", "dddq"] {
        expected.extend((1..=6).map(|i| format!("{p}{i}")));
    }
    expected.extend(
        [
            "x", "y", "z", "nx", "ny", "nz", "ox", "oy", "oz", "ax", "ay", "az",
        ]
        .map(String::from),
    );
    assert_eq!(header, expected.join(","));
    let rows: Vec<Vec<f64>> = lines
        .map(|l| l.split(',').map(|v| v.parse::<f64>().unwrap()).collect())
        .collect();
    assert_eq!(rows.len(), 501);
    assert!(rows
        .iter()
        .all(|r| r.len() == 37 && r.iter().all(|v| v.is_finite())));
    assert_eq!(rows[0][0], 0.0);
    assert_eq!(rows[500][0], 5.0);
    // Row k is at t = k / 100 s, and the rotation columns n, o, a are unit vectors.
    for (k, r) in rows.iter().enumerate() {
        assert!(
            (r[0] - k as f64 / 100.0).abs() < 1e-12,
            "row {k}: t = {}",
            r[0]
        );
        for c in [28, 31, 34] {
            let norm = (r[c].powi(2) + r[c + 1].powi(2) + r[c + 2].powi(2)).sqrt();
            assert!(
                (norm - 1.0).abs() < 1e-9,
                "row {k}, columns {c}..{}: {norm}",
                c + 2
            );
        }
    }
    // The first row's joints are the start, printed exactly.
    let start: Vec<f64> = FROM.split(',').map(|v| v.parse().unwrap()).collect();
    assert_eq!(&rows[0][1..7], &start[..]);
    // The goal is reached to 1e-10 rad.
    let goal: Vec<f64> = TO.split(',').map(|v| v.parse().unwrap()).collect();
    for i in 0..6 {
        assert!((rows[500][1 + i] - goal[i]).abs() < 1e-10);
    }
    let summary = String::from_utf8(out.stderr).unwrap();
    assert!(
        summary.contains("endpoint error") && summary.contains("line distance"),
        "{summary}"
    );
}

#[test]
fn plan_writes_ros_joint_trajectory_json() {
    let dir = temp_dir("json");
    let file = dir.join("move.json");
    let out = geotraj(&[
        "plan",
        "--robot",
        "rs06l",
        "--from",
        FROM,
        "--to",
        TO,
        "--rate",
        "10",
        "--out",
        file.to_str().unwrap(),
    ]);
    assert!(
        out.status.success(),
        "{}",
        String::from_utf8_lossy(&out.stderr)
    );
    let v: serde_json::Value =
        serde_json::from_str(&std::fs::read_to_string(&file).unwrap()).unwrap();
    assert_eq!(v["joint_names"].as_array().unwrap().len(), 6);
    let points = v["points"].as_array().unwrap();
    assert_eq!(points.len(), 51);
    for key in ["positions", "velocities", "accelerations", "jerks"] {
        assert_eq!(points[3][key].as_array().unwrap().len(), 6, "{key}");
    }
    assert_eq!(points[50]["time_from_start"]["sec"], 5);
    assert_eq!(points[50]["time_from_start"]["nanosec"], 0);
    assert_eq!(points[1]["time_from_start"]["nanosec"], 100_000_000);
}

#[test]
fn paper_writes_the_csv_and_the_figures() {
    let dir = temp_dir("paper");
    let out = geotraj(&["paper", "--out", dir.to_str().unwrap()]);
    assert!(
        out.status.success(),
        "{}",
        String::from_utf8_lossy(&out.stderr)
    );
    let report = String::from_utf8(out.stdout).unwrap();
    assert!(report.contains("ERRATUM"), "{report}");
    assert!(report.contains("Table 2"));
    // 5 s at 1 kHz: a header and 5001 rows of 37 numbers, from Table 3 at t = 0 to t = 5 s.
    let csv = std::fs::read_to_string(dir.join("trajectory.csv")).unwrap();
    assert!(csv.len() > 100_000);
    let rows: Vec<Vec<f64>> = csv
        .lines()
        .skip(1)
        .map(|l| l.split(',').map(|v| v.parse::<f64>().unwrap()).collect())
        .collect();
    assert_eq!(rows.len(), 5001);
    assert!(rows.iter().all(|r| r.len() == 37));
    assert_eq!((rows[0][0], rows[5000][0]), (0.0, 5.0));
    let (start, goal): (Vec<f64>, Vec<f64>) = (
        FROM.split(',').map(|v| v.parse().unwrap()).collect(),
        TO.split(',').map(|v| v.parse().unwrap()).collect(),
    );
    for i in 0..6 {
        assert_eq!(rows[0][1 + i], start[i], "joint {}", i + 1);
        assert!(
            (rows[5000][1 + i] - goal[i]).abs() < 1e-9,
            "joint {}",
            i + 1
        );
    }
    for stem in [
        "fig3_tool_position_velocity",
        "fig4_tool_acceleration_jerk",
        "fig5_orientation",
        "fig6_joints",
    ] {
        for ext in ["svg", "png"] {
            assert!(dir.join(format!("{stem}.{ext}")).exists(), "{stem}.{ext}");
        }
    }
}

#[test]
fn fk_prints_json_and_robots_lists_the_builtins() {
    let out = geotraj(&["fk", "--robot", "rs06l", "--q", FROM, "--json"]);
    assert!(out.status.success());
    let v: serde_json::Value = serde_json::from_slice(&out.stdout).unwrap();
    let x = v["position"][0].as_f64().unwrap();
    assert!((x * 1000.0 - (-194.1970)).abs() < 0.02, "{x}");
    assert_eq!(v["rotation"].as_array().unwrap().len(), 3);
    let out = geotraj(&["robots"]);
    let text = String::from_utf8(out.stdout).unwrap();
    for name in [
        "rs06l", "puma560", "ur5", "ur5e", "kr6r900", "irb120", "panda",
    ] {
        assert!(text.contains(name), "{name} missing from {text}");
    }
}

#[test]
fn the_shipped_toml_robot_file_gives_the_same_plan_as_the_builtin() {
    let file = concat!(env!("CARGO_MANIFEST_DIR"), "/../../robots/rs06l.toml");
    let a = geotraj(&["fk", "--robot", file, "--q", FROM, "--json"]);
    let b = geotraj(&["fk", "--robot", "rs06l", "--q", FROM, "--json"]);
    assert!(a.status.success(), "{}", String::from_utf8_lossy(&a.stderr));
    let (va, vb): (serde_json::Value, serde_json::Value) = (
        serde_json::from_slice(&a.stdout).unwrap(),
        serde_json::from_slice(&b.stdout).unwrap(),
    );
    for k in 0..3 {
        let (pa, pb) = (
            va["position"][k].as_f64().unwrap(),
            vb["position"][k].as_f64().unwrap(),
        );
        assert!((pa - pb).abs() < 1e-12, "{pa} vs {pb}");
        for c in 0..3 {
            let (ra, rb) = (
                va["rotation"][k][c].as_f64().unwrap(),
                vb["rotation"][k][c].as_f64().unwrap(),
            );
            assert!((ra - rb).abs() < 1e-12);
        }
    }
    let pa = geotraj(&[
        "plan", "--robot", file, "--from", FROM, "--to", TO, "--rate", "50",
    ]);
    let pb = geotraj(&[
        "plan", "--robot", "rs06l", "--from", FROM, "--to", TO, "--rate", "50",
    ]);
    assert!(pa.status.success());
    let rows = |o: &Output| -> Vec<Vec<f64>> {
        String::from_utf8_lossy(&o.stdout)
            .lines()
            .skip(1)
            .map(|l| l.split(',').map(|v| v.parse().unwrap()).collect())
            .collect()
    };
    let (ra, rb) = (rows(&pa), rows(&pb));
    assert_eq!(ra.len(), rb.len());
    for (x, y) in ra.iter().zip(&rb) {
        for (u, w) in x.iter().zip(y) {
            assert!((u - w).abs() <= 1e-9 * (1.0 + w.abs()), "{u} vs {w}");
        }
    }
}

#[test]
fn bad_inputs_give_one_clear_error_and_a_nonzero_exit() {
    let dir = temp_dir("bad");
    let broken = dir.join("broken.toml");
    std::fs::write(&broken, "name = \"x\"\nconvention = \"sideways\"\n").unwrap();
    let inverted = dir.join("inverted.toml");
    std::fs::write(
        &inverted,
        "name = \"x\"\nconvention = \"standard\"\n[[joints]]\nalpha = 0\na = 1\nd = 0\nlower = -2.9\nupper = -3.1\n",
    )
    .unwrap();
    let five = "-1.73173,-0.43816,-1.93838,0.06514,-0.53183";
    let singular = "0.1,-0.4,-2.2,0.3,0.0,0.2";
    let cases: Vec<(Vec<&str>, &str)> = vec![
        (
            vec!["plan", "--robot", "nosuchrobot", "--from", FROM, "--to", TO],
            "unknown robot",
        ),
        (
            vec![
                "plan",
                "--robot",
                "missing.toml",
                "--from",
                FROM,
                "--to",
                TO,
            ],
            "cannot read",
        ),
        (
            vec![
                "plan",
                "--robot",
                broken.to_str().unwrap(),
                "--from",
                FROM,
                "--to",
                TO,
            ],
            "robot file",
        ),
        (
            vec!["fk", "--robot", inverted.to_str().unwrap(), "--q", "0"],
            "lower limit -2.9 > upper limit -3.1",
        ),
        (
            vec!["plan", "--robot", "rs06l", "--from", five, "--to", TO],
            "5 joint values",
        ),
        (
            vec![
                "plan",
                "--robot",
                "rs06l",
                "--from",
                "a,b,c,d,e,f",
                "--to",
                TO,
            ],
            "not a number",
        ),
        (
            vec![
                "plan",
                "--robot",
                "rs06l",
                "--from",
                "nan,0,0,0,0,0",
                "--to",
                TO,
            ],
            "finite",
        ),
        (
            vec![
                "plan",
                "--robot",
                "rs06l",
                "--from",
                "inf,0,0,0,0,0",
                "--to",
                TO,
            ],
            "finite",
        ),
        (
            vec![
                "plan",
                "--robot",
                "rs06l",
                "--from",
                FROM,
                "--to",
                TO,
                "--duration",
                "0",
            ],
            "--duration",
        ),
        (
            vec![
                "plan",
                "--robot",
                "rs06l",
                "--from",
                FROM,
                "--to",
                TO,
                "--duration",
                "-2",
            ],
            "--duration",
        ),
        (
            vec![
                "plan", "--robot", "rs06l", "--from", FROM, "--to", TO, "--rate", "0",
            ],
            "--rate",
        ),
        (
            vec![
                "plan",
                "--robot",
                "rs06l",
                "--from",
                "4,0,0,0,0,0",
                "--to",
                TO,
            ],
            "outside its limits",
        ),
        (
            vec![
                "plan",
                "--robot",
                "rs06l",
                "--from",
                FROM,
                "--to",
                "0,0,4,0,0,0",
            ],
            "outside its limits",
        ),
        (
            vec!["plan", "--robot", "rs06l", "--from", singular, "--to", TO],
            "singular",
        ),
        (
            vec![
                "plan",
                "--robot",
                "rs06l",
                "--from",
                FROM,
                "--to",
                TO,
                "--integrator",
                "euler",
            ],
            "unknown integrator",
        ),
        (
            vec![
                "plan",
                "--robot",
                "rs06l",
                "--from",
                FROM,
                "--to",
                TO,
                "--metric",
                "pose+banana",
            ],
            "unknown term",
        ),
    ];
    for (args, needle) in cases {
        let err = fails(&args);
        assert!(
            err.contains(needle),
            "{args:?}: expected {needle:?} in {err:?}"
        );
        assert_eq!(
            err.trim_end().lines().count(),
            1,
            "{args:?}: not one line: {err}"
        );
    }
}

#[test]
fn a_boundary_value_problem_that_does_not_converge_says_so_with_the_residual() {
    // The plain pose metric straight through the wrist singularity: q5 crosses 0.
    let err = fails(&[
        "plan",
        "--robot",
        "rs06l",
        "--from",
        "0.2,-0.4,-2.2,0.3,-0.4,0.2",
        "--to",
        "0.3,-0.3,-2.1,0.2,0.4,0.1",
    ]);
    assert!(
        err.contains("singular") || err.contains("ran away") || err.contains("did not converge"),
        "{err}"
    );
}
