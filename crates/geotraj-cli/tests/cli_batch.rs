//! `geotraj batch`: one result line per job in input order, failing jobs that do not stop the
//! others, the exit code, each robot loaded once, trajectory files with `--samples`.

mod common;

use common::{geotraj, temp_dir};
use geotraj::kinematics::forward_kinematics;
use geotraj::paper::TABLE3_GOAL;
use geotraj::robot::builtin::rs06l;
use nalgebra::UnitQuaternion;
use serde_json::Value;

const FROM: &str = "[-1.73173, -0.43816, -1.93838, 0.06514, -0.53183, -0.65825]";
const TO: &str = "[-1.33122, -0.38488, -1.89743, 0.05567, -0.52889, -0.55279]";

fn results(path: &std::path::Path) -> Vec<Value> {
    std::fs::read_to_string(path)
        .unwrap()
        .lines()
        .map(|l| serde_json::from_str(l).unwrap())
        .collect()
}

#[test]
fn results_are_in_input_order_and_a_failing_job_does_not_stop_the_batch() {
    let dir = temp_dir("batch-order");
    let panda = concat!(
        env!("CARGO_MANIFEST_DIR"),
        "/../geotraj/tests/data/robots/panda.urdf"
    );
    let jobs = dir.join("jobs.jsonl");
    let lines = [
        format!(r#"{{"id": "a", "robot": "rs06l", "from": {FROM}, "to": {TO}, "rate": 50}}"#),
        format!(r#"{{"id": "b", "robot": "rs06l", "from": {FROM}, "to": [100, 0, 0, 0, 0, 0]}}"#),
        r#"{"robot": "rs06l", "from": [1, 2"#.to_string(),
        format!(r#"{{"robot": "no_such_robot", "from": {FROM}, "to": {TO}}}"#),
        format!(
            r#"{{"id": 5, "robot": "{panda}", "tip": "panda_link8", "from": [0, 0, 0, -1.5, 0, 1.5, 0], "to": [0.2, 0.1, 0, -1.4, 0, 1.6, 0.1], "duration": 2, "rate": 20, "metric": "kinetic"}}"#
        ),
        format!(r#"{{"robot": "rs06l", "from": {FROM}, "to": {TO}, "time_law": "cubic"}}"#),
        format!(r#"{{"robot": "rs06l", "from": {FROM}, "to": {TO}, "speed": 1}}"#),
        format!(
            r#"{{"robot": "rs06l", "from": {FROM}, "to": {TO}, "time_law": "septic", "rate": 10}}"#
        ),
    ];
    std::fs::write(&jobs, lines.join("\n") + "\n").unwrap();
    let out = dir.join("results.jsonl");
    let run = geotraj(&[
        "batch",
        jobs.to_str().unwrap(),
        "--out",
        out.to_str().unwrap(),
        "--threads",
        "2",
    ]);
    let stderr = String::from_utf8_lossy(&run.stderr);
    assert!(
        !run.status.success(),
        "a failed job makes the exit code non-zero"
    );
    assert!(stderr.contains("error: 5 of 8 jobs failed"), "{stderr}");
    assert!(!stderr.contains("panicked"), "{stderr}");
    let r = results(&out);
    assert_eq!(r.len(), 8);
    for (k, line) in r.iter().enumerate() {
        assert_eq!(line["job"], k + 1, "line {k} out of order");
    }
    let ok: Vec<bool> = r.iter().map(|l| l["ok"].as_bool().unwrap()).collect();
    assert_eq!(ok, [true, false, false, false, true, false, false, true]);
    assert_eq!(r[0]["id"], "a");
    assert_eq!(r[0]["samples"], 251);
    assert!(r[0]["line_deviation"].as_f64().unwrap() < 1e-9);
    assert_eq!(r[1]["id"], "b");
    assert!(
        r[1]["error"]
            .as_str()
            .unwrap()
            .contains("outside its limits"),
        "{}",
        r[1]
    );
    assert!(
        r[2]["error"]
            .as_str()
            .unwrap()
            .starts_with("line 3: not a JSON object"),
        "{}",
        r[2]
    );
    assert!(r[3]["error"]
        .as_str()
        .unwrap()
        .contains("unknown robot \"no_such_robot\""));
    assert_eq!(r[4]["id"], 5);
    assert_eq!(r[4]["solved_by"], "collocation");
    assert!(r[5]["error"]
        .as_str()
        .unwrap()
        .contains("unknown time law \"cubic\""));
    assert!(r[6]["error"]
        .as_str()
        .unwrap()
        .contains("unknown key \"speed\""));
    // rs06l, no_such_robot and panda: three distinct robots, each loaded once.
    assert!(
        stderr.contains("8 jobs, 5 failed, 3 robots loaded"),
        "{stderr}"
    );
}

#[test]
fn a_batch_that_succeeds_exits_zero_and_writes_trajectory_files() {
    let dir = temp_dir("batch-samples");
    let jobs = dir.join("jobs.jsonl");
    let goal = forward_kinematics(&rs06l(), &TABLE3_GOAL);
    let p = goal.translation.vector;
    let q = UnitQuaternion::from_rotation_matrix(&goal.rotation);
    let pose = format!(
        "[{}, {}, {}, {}, {}, {}, {}]",
        p.x, p.y, p.z, q.i, q.j, q.k, q.w
    );
    let lines = [
        format!(r#"{{"robot": "rs06l", "from": {FROM}, "to": {TO}, "rate": 10, "duration": 1}}"#),
        format!(
            r#"{{"robot": "rs06l", "from": {FROM}, "to_pose": {pose}, "rate": 20, "duration": 1}}"#
        ),
    ];
    std::fs::write(&jobs, lines.join("\n")).unwrap();
    let out = dir.join("results.jsonl");
    let samples = dir.join("samples");
    let run = geotraj(&[
        "batch",
        jobs.to_str().unwrap(),
        "--out",
        out.to_str().unwrap(),
        "--samples",
        samples.to_str().unwrap(),
    ]);
    assert!(
        run.status.success(),
        "{}",
        String::from_utf8_lossy(&run.stderr)
    );
    let stderr = String::from_utf8_lossy(&run.stderr);
    assert!(
        stderr.contains("2 jobs, 0 failed, 1 robots loaded"),
        "{stderr}"
    );
    let r = results(&out);
    for (line, rows) in r.iter().zip([11, 21]) {
        let file = line["samples_file"].as_str().unwrap();
        let csv = std::fs::read_to_string(file).unwrap();
        assert_eq!(
            csv.lines().count(),
            rows + 1,
            "a header and one row per sample"
        );
    }
    let reached = r[1]["goal"].as_array().unwrap();
    for (g, want) in reached.iter().zip(TABLE3_GOAL) {
        assert!((g.as_f64().unwrap() - want).abs() < 1e-6, "{}", r[1]);
    }
}
