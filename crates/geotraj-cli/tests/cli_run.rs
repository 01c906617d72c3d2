//! `geotraj run PROGRAM.toml`: the whole program as one CSV or JSON trajectory with a `move`
//! column, and each malformed program one clear error naming its move, exit 1, nothing written.

mod common;
use common::{geotraj, temp_dir};
use std::path::Path;

const PROGRAM: &str = r#"robot = "rs06l"
start = [-1.73173, -0.43816, -1.93838, 0.06514, -0.53183, -0.65825]
[limits]
max_velocity = 1.0
max_acceleration = 2.0
[[move]]
kind = "joint"
to = [-1.5, -0.4, -1.9, 0.06, -0.55, -0.6]
blend = 0.01
[[move]]
kind = "line"
to = [-1.33122, -0.38488, -1.89743, 0.05567, -0.52889, -0.55279]
[[move]]
kind = "joint"
to_pose = [0.6752746035226822, -1.3267522985659448, -0.42009567519394286, 0.38170397117625693, 0.8812891218173688, -0.12113835107231263, 0.2509124589455996]
"#;

fn write(dir: &Path, name: &str, text: &str) -> String {
    let path = dir.join(name);
    std::fs::write(&path, text).unwrap();
    path.to_string_lossy().to_string()
}

#[test]
fn a_program_is_one_csv_with_a_move_column() {
    let dir = temp_dir("run_csv");
    let program = write(&dir, "p.toml", PROGRAM);
    let csv = dir.join("out.csv");
    let out = geotraj(&["run", &program, "--out", csv.to_str().unwrap()]);
    assert!(
        out.status.success(),
        "{}",
        String::from_utf8_lossy(&out.stderr)
    );
    let text = std::fs::read_to_string(&csv).unwrap();
    let mut lines = text.lines();
    let header: Vec<&str> = lines.next().unwrap().split(',').collect();
    assert_eq!(header.last(), Some(&"move"));
    let rows: Vec<Vec<f64>> = lines
        .map(|l| l.split(',').map(|v| v.parse().unwrap()).collect())
        .collect();
    let moves: Vec<i64> = rows.iter().map(|r| *r.last().unwrap() as i64).collect();
    // Every move appears, in order; the blend after move 1 is labelled -1; no blend at the
    // stop after move 2.
    let mut seen: Vec<i64> = moves.clone();
    seen.dedup();
    assert_eq!(seen, vec![1, -1, 2, 3]);
    // Starts and ends at rest; time increases; the last target is reached.
    let (first, last) = (&rows[0], rows.last().unwrap());
    assert_eq!(first[0], 0.0);
    for i in 7..13 {
        assert_eq!(first[i], 0.0);
        assert!(last[i].abs() < 1e-12);
    }
    assert!(rows.windows(2).all(|w| w[1][0] > w[0][0]));
    let target = [
        0.6752746035226822,
        -1.3267522985659448,
        -0.42009567519394286,
    ];
    for k in 0..3 {
        assert!((last[25 + k] - target[k]).abs() < 1e-10, "{}", last[25 + k]);
    }
    // Within the limits.
    for r in &rows {
        assert!(r[7..13].iter().all(|v| v.abs() <= 1.0));
        assert!(r[13..19].iter().all(|v| v.abs() <= 2.0));
    }
}

#[test]
fn an_arc_between_blended_moves_runs() {
    let dir = temp_dir("run_arc");
    let text = PROGRAM.replacen(
        "kind = \"line\"",
        "kind = \"arc\"\nvia = [0.2, -1.25, -0.84]",
        1,
    );
    let program = write(&dir, "arc.toml", &text);
    let out = geotraj(&["run", &program, "--rate", "200"]);
    assert!(
        out.status.success(),
        "{}",
        String::from_utf8_lossy(&out.stderr)
    );
    let csv = String::from_utf8(out.stdout).unwrap();
    assert!(csv.lines().next().unwrap().ends_with(",move"));
    assert!(csv.lines().skip(1).any(|l| l.ends_with(",2")));
}

#[test]
fn json_points_carry_the_move() {
    let dir = temp_dir("run_json");
    let program = write(&dir, "p.toml", PROGRAM);
    let json = dir.join("out.json");
    let out = geotraj(&[
        "run",
        &program,
        "--out",
        json.to_str().unwrap(),
        "--rate",
        "100",
    ]);
    assert!(
        out.status.success(),
        "{}",
        String::from_utf8_lossy(&out.stderr)
    );
    let v: serde_json::Value =
        serde_json::from_str(&std::fs::read_to_string(&json).unwrap()).unwrap();
    let points = v["points"].as_array().unwrap();
    assert_eq!(points[0]["move"], 1);
    assert_eq!(points.last().unwrap()["move"], 3);
    assert!(points.iter().any(|p| p["move"] == -1));
    assert_eq!(points[0]["positions"].as_array().unwrap().len(), 6);
}

/// Runs a broken program: exit 1, one error line naming the move, no output file.
fn fails_naming(text: &str, needle: &str) {
    let dir = temp_dir("run_bad");
    let program = write(&dir, "bad.toml", text);
    let csv = dir.join("out.csv");
    let out = geotraj(&["run", &program, "--out", csv.to_str().unwrap()]);
    let stderr = String::from_utf8_lossy(&out.stderr).to_string();
    assert_eq!(out.status.code(), Some(1), "{stderr}");
    assert!(stderr.starts_with("error: "), "{stderr}");
    assert!(stderr.contains(needle), "{needle:?} not in {stderr}");
    assert!(!stderr.contains("panicked"), "{stderr}");
    assert!(!csv.exists(), "{} was written", csv.display());
}

#[test]
fn malformed_programs_fail_naming_the_move_and_write_nothing() {
    fails_naming(
        &PROGRAM.replacen("blend = 0.01", "blend = 0.01\nspeed = 3", 1),
        "move 1: program does not parse: unknown field `speed`",
    );
    fails_naming(
        &PROGRAM.replacen(
            "to = [-1.33122, -0.38488, -1.89743, 0.05567, -0.52889, -0.55279]\n",
            "",
            1,
        ),
        "move 2: no target",
    );
    fails_naming(
        &PROGRAM.replacen(
            "to_pose = [0.67",
            "to = [0.0, 0.0, 0.0, 0.0, 0.0, 0.0]\nto_pose = [0.67",
            1,
        ),
        "move 3: both `to` and `to_pose`",
    );
    fails_naming(
        &format!("{PROGRAM}blend = 0.02\n"),
        "move 3: blend 0.02 m on the last move",
    );
    fails_naming(
        &PROGRAM.replacen("to_pose = [0.67", "to_pose = [4.67", 1),
        "move 3: the goal is out of reach",
    );
    fails_naming(
        &PROGRAM.replacen(
            "kind = \"line\"",
            "kind = \"line\"\nvia = [0.2, -1.25, -0.84]",
            1,
        ),
        "move 2: `via` belongs to arcs only",
    );
    fails_naming(
        "robot = \"rs06l\"\nstart = [0.0]\n",
        "program start has 1 joint values",
    );
    fails_naming("start = [0.0]\n", "the program names no robot");
}

#[test]
fn plot_writes_the_tool_path_figure() {
    let dir = temp_dir("run_plot");
    let program = write(&dir, "p.toml", PROGRAM);
    let stem = dir.join("path");
    let out = geotraj(&[
        "run",
        &program,
        "--out",
        dir.join("o.csv").to_str().unwrap(),
        "--plot",
        stem.to_str().unwrap(),
    ]);
    assert!(
        out.status.success(),
        "{}",
        String::from_utf8_lossy(&out.stderr)
    );
    let svg = std::fs::read_to_string(dir.join("path.svg")).unwrap();
    for text in [
        "x-y projection",
        "x-z projection",
        "y-z projection",
        "blend after move 1",
        "waypoints",
    ] {
        assert!(svg.contains(text), "{text} not in the figure");
    }
    assert!(std::fs::metadata(dir.join("path.png")).unwrap().len() > 1000);
}

#[test]
fn report_is_one_self_contained_page_whose_tool_follows_the_program() {
    let dir = temp_dir("run_report");
    let program = write(&dir, "p.toml", PROGRAM);
    let (csv, html) = (dir.join("o.csv"), dir.join("p.html"));
    let out = geotraj(&[
        "run",
        &program,
        "--out",
        csv.to_str().unwrap(),
        "--report",
        html.to_str().unwrap(),
    ]);
    assert!(
        out.status.success(),
        "{}",
        String::from_utf8_lossy(&out.stderr)
    );
    let page = std::fs::read_to_string(&html).unwrap();
    let lower = page.to_ascii_lowercase();
    assert!(!lower.contains("src=\"http") && !lower.contains("href=\"http"));
    assert!(!lower.contains("<link") && !lower.contains("<img"));
    // The embedded frames put the tool where the CSV does at the start and at the end.
    let open = r#"<script type="application/json" id="geotraj-data">"#;
    let start = page.find(open).expect("the data element") + open.len();
    let end = start + page[start..].find("</script>").unwrap();
    let data: serde_json::Value = serde_json::from_str(&page[start..end]).unwrap();
    let frames = data["methods"][0]["frames"].as_array().expect("frames");
    let rows: Vec<Vec<f64>> = std::fs::read_to_string(&csv)
        .unwrap()
        .lines()
        .skip(1)
        .map(|l| l.split(',').map(|v| v.parse().unwrap()).collect())
        .collect();
    for (frame, row) in [
        (&frames[0], &rows[0]),
        (frames.last().unwrap(), rows.last().unwrap()),
    ] {
        let p = frame["tool_p"].as_array().unwrap();
        for k in 0..3 {
            let drawn = p[k].as_f64().unwrap();
            assert!(
                (drawn - row[25 + k]).abs() < 1e-8,
                "{drawn} vs {}",
                row[25 + k]
            );
        }
    }
    let duration = data["duration"].as_f64().unwrap();
    assert!(
        (duration - rows.last().unwrap()[0]).abs() < 1e-12,
        "{duration}"
    );
}
