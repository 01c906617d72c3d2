//! Pose goals from the command line: `ik`, `plan --to-pose / --from-pose`, `compare`, and one
//! clear error line with a non-zero exit for each bad pose input.

mod common;
use common::{fails_with_one_line as fails, succeeds as ok, temp_dir};

const FROM: &str = "-1.73173,-0.43816,-1.93838,0.06514,-0.53183,-0.65825";
const TO: &str = "-1.33122,-0.38488,-1.89743,0.05567,-0.52889,-0.55279";

fn numbers(text: &str) -> Vec<f64> {
    text.split(',').map(|v| v.trim().parse().unwrap()).collect()
}

/// `x,y,z,qx,qy,qz,qw` of the RS06L tool at `q`, from `geotraj fk`.
fn pose_of(q: &str) -> String {
    let (text, _) = ok(&["fk", "--robot", "rs06l", "--q", q]);
    let field = |prefix: &str, count: usize| -> Vec<String> {
        let line = text.lines().find(|l| l.starts_with(prefix)).unwrap();
        line[prefix.len()..]
            .split_whitespace()
            .take(count)
            .map(String::from)
            .collect()
    };
    let mut v = field("position (m)", 3);
    v.extend(field("quaternion", 4));
    v.join(",")
}

#[test]
fn ik_lists_every_branch_with_its_residual_and_the_original_among_them() {
    let pose = pose_of(TO);
    let (text, _) = ok(&["ik", "--robot", "rs06l", "--pose", &pose]);
    assert!(text.contains("8 solutions, 8 inside the limits"), "{text}");
    let rows: Vec<&str> = text
        .lines()
        .filter(|l| l.starts_with(|c: char| c.is_ascii_digit()))
        .collect();
    assert_eq!(rows.len(), 8, "{text}");
    let to = numbers(TO);
    let mut found = false;
    for row in &rows {
        assert!(row.contains("shoulder ") && row.contains("elbow ") && row.contains("wrist "));
        let fields: Vec<&str> = row.split_whitespace().collect();
        let q = numbers(fields.last().unwrap());
        let residuals: Vec<f64> = fields[fields.len() - 3..fields.len() - 1]
            .iter()
            .map(|v| v.parse().unwrap())
            .collect();
        assert!(residuals.iter().all(|r| *r < 1e-12), "{row}");
        found |= q.iter().zip(&to).all(|(a, b)| (a - b).abs() < 1e-6);
    }
    assert!(
        found,
        "the configuration the pose came from is listed: {text}"
    );
    // The same pose as roll, pitch, yaw.
    let (fk, _) = ok(&["fk", "--robot", "rs06l", "--q", TO]);
    let rpy = fk.lines().find(|l| l.starts_with("rpy")).unwrap();
    let position = fk.lines().find(|l| l.starts_with("position")).unwrap();
    let mut v: Vec<&str> = position.split_whitespace().skip(2).collect();
    v.extend(rpy.split_whitespace().skip(2));
    let (text_rpy, _) = ok(&["ik", "--robot", "rs06l", "--rpy", "--pose", &v.join(",")]);
    assert!(text_rpy.contains("8 solutions"), "{text_rpy}");
}

#[test]
fn ik_on_an_arm_without_a_spherical_wrist_is_numerical() {
    let (fk, _) = ok(&["fk", "--robot", "ur5", "--q", "0.3,-1.2,1.4,-1.7,-1.5,0.4"]);
    let line = |p: &str| fk.lines().find(|l| l.starts_with(p)).unwrap().to_string();
    let mut v: Vec<String> = line("position")
        .split_whitespace()
        .skip(2)
        .map(String::from)
        .collect();
    v.extend(
        line("quaternion")
            .split_whitespace()
            .skip(1)
            .take(4)
            .map(String::from),
    );
    let (text, _) = ok(&[
        "ik",
        "--robot",
        "ur5",
        "--pose",
        &v.join(","),
        "--seed",
        "0.2,-1.1,1.3,-1.6,-1.4,0.3",
    ]);
    assert!(text.starts_with("numerical inverse kinematics"), "{text}");
    assert!(text.contains("numerical, from the start"), "{text}");
}

#[test]
fn plan_to_a_pose_reaches_the_start_branch_and_writes_the_trajectory() {
    let dir = temp_dir("to-pose");
    let csv = dir.join("t.csv");
    let pose = pose_of(TO);
    let (summary, _) = ok(&[
        "plan",
        "--robot",
        "rs06l",
        "--from",
        FROM,
        "--to-pose",
        &pose,
        "--rate",
        "50",
        "--out",
        csv.to_str().unwrap(),
    ]);
    assert!(
        summary.contains("goal branch         shoulder front, elbow up, wrist flip"),
        "{summary}"
    );
    assert!(summary.contains("7 skipped"), "{summary}");
    let text = std::fs::read_to_string(&csv).unwrap();
    let last = numbers(text.lines().last().unwrap());
    assert_eq!(last[0], 5.0);
    for (a, b) in last[1..7].iter().zip(numbers(TO)) {
        assert!((a - b).abs() < 1e-9, "{a} vs {b}");
    }
    // From a pose start to a joint goal: the start's branch is chosen the same way.
    let (summary, _) = ok(&[
        "plan",
        "--robot",
        "rs06l",
        "--from-pose",
        &pose_of(FROM),
        "--to",
        TO,
        "--rate",
        "50",
        "--out",
        csv.to_str().unwrap(),
    ]);
    assert!(summary.contains("start branch"), "{summary}");
    let text = std::fs::read_to_string(&csv).unwrap();
    let first = numbers(text.lines().nth(1).unwrap());
    for (a, b) in first[1..7].iter().zip(numbers(FROM)) {
        assert!((a - b).abs() < 1e-9, "{a} vs {b}");
    }
}

#[test]
fn all_branches_prints_a_row_per_branch_with_the_chosen_one_shortest() {
    let (summary, _) = ok(&[
        "plan",
        "--robot",
        "rs06l",
        "--from",
        FROM,
        "--to-pose",
        &pose_of(TO),
        "--all-branches",
        "--length-scale",
        "1",
        "--lambda",
        "1",
        "--tolerance",
        "1e-8",
        "--integrator",
        "rk4",
        // 200 steps keep the path error within the tolerance on every branch that solves (40
        // give 2.6e-7 rad on the chosen one, 120 still 2.7e-8 rad on two others).
        "--rk4-steps",
        "200",
        "--rate",
        "10",
        "--out",
        temp_dir("all").join("t.csv").to_str().unwrap(),
    ]);
    let rows: Vec<&str> = summary
        .lines()
        .filter(|l| {
            let t = l.trim_start_matches('*').trim_start();
            t.starts_with(|c: char| c.is_ascii_digit()) && t.contains("shoulder")
        })
        .collect();
    assert_eq!(rows.len(), 8, "{summary}");
    let chosen: Vec<&&str> = rows.iter().filter(|r| r.starts_with('*')).collect();
    assert_eq!(chosen.len(), 1);
    assert!(
        chosen[0].contains("shoulder front, elbow up, wrist flip"),
        "{summary}"
    );
    let length = |row: &str| -> Option<f64> {
        let f: Vec<&str> = row.split_whitespace().collect();
        let k = f.iter().position(|w| *w == "solved")?;
        f[k + 2].parse().ok()
    };
    let best = length(chosen[0]).unwrap();
    let lengths: Vec<f64> = rows.iter().filter_map(|r| length(r)).collect();
    assert!(lengths.len() >= 4, "{summary}");
    // As many rows are solved as the goal-branch line counts.
    let counted: usize = summary
        .lines()
        .find(|l| l.starts_with("goal branch"))
        .and_then(|l| l.split(" solved,").next())
        .and_then(|l| l.rsplit(' ').next())
        .and_then(|n| n.parse().ok())
        .unwrap_or_else(|| panic!("no solved count in {summary}"));
    assert_eq!(lengths.len(), counted, "{summary}");
    assert!(lengths.iter().all(|l| *l >= best), "{lengths:?}");
}

#[test]
fn compare_prints_the_table_and_writes_the_overlay_plots() {
    let dir = temp_dir("compare");
    for goal in [["--to", TO], ["--to-pose", &pose_of(TO)]] {
        let (text, _) = ok(&[
            "compare",
            "--robot",
            "rs06l",
            "--from",
            FROM,
            goal[0],
            goal[1],
            "--duration",
            "5",
            "--rate",
            "100",
            "--out",
            dir.to_str().unwrap(),
        ]);
        let row = |name: &str| -> Vec<f64> {
            let line = text.lines().find(|l| l.starts_with(name)).unwrap();
            line[name.len()..]
                .split_whitespace()
                .map(|v| v.parse().unwrap())
                .collect()
        };
        let (geo, lin, quin, cart) = (
            row("geodesic "),
            row("joint linear"),
            row("joint quintic"),
            row("cartesian line+IK"),
        );
        assert_eq!(geo.len(), 9, "{text}");
        // Column 1: distance from the straight line (m).
        assert!(geo[1] < 1e-9 && cart[1] < 1e-9, "{text}");
        assert!(lin[1] > 1e-3 && quin[1] > 1e-3, "{text}");
        // The geodesic is the shortest in the metric (column 0).
        assert!(geo[0] < lin[0] && geo[0] < quin[0], "{text}");
        let gap_line = text
            .lines()
            .find(|l| l.contains("largest joint difference at the samples"))
            .unwrap();
        let gap: f64 = gap_line
            .split("samples ")
            .nth(1)
            .unwrap()
            .split_whitespace()
            .next()
            .unwrap()
            .parse()
            .unwrap();
        assert!(gap < 1e-8, "{gap_line}");
    }
    for stem in ["compare_tool_path", "compare_joints"] {
        for ext in ["svg", "png"] {
            let f = dir.join(format!("{stem}.{ext}"));
            let bytes = std::fs::read(&f).unwrap();
            assert!(bytes.len() > 1000, "{f:?}");
            if ext == "png" {
                assert!(bytes.starts_with(b"\x89PNG\r\n\x1a\n"), "{f:?}");
            } else {
                let text = String::from_utf8(bytes).unwrap();
                assert!(
                    text.contains("<svg") && text.trim_end().ends_with("</svg>"),
                    "{f:?}"
                );
            }
        }
    }
}

#[test]
fn bad_pose_inputs_fail_with_one_line_that_says_why() {
    let args = |pose: &str| {
        vec![
            "plan".to_string(),
            "--robot".into(),
            "rs06l".into(),
            "--from".into(),
            FROM.into(),
            "--to-pose".into(),
            pose.into(),
            "--rate".into(),
            "10".into(),
        ]
    };
    let run = |a: &[String]| fails(&a.iter().map(String::as_str).collect::<Vec<_>>());
    // A non-unit quaternion: rejected, accepted with --normalize.
    let e = run(&args("0.3,-1.2,-0.8,0,0,0,2"));
    assert!(e.contains("norm 2") && e.contains("--normalize"), "{e}");
    let e = fails(&["ik", "--robot", "rs06l", "--pose", "0.3,-1.2,-0.8,0,0,0,2"]);
    assert!(e.contains("norm 2"), "{e}");
    let (text, _) = ok(&[
        "ik",
        "--robot",
        "rs06l",
        "--normalize",
        "--pose",
        "0.3,-1.2,-0.8,0,0,0,2",
    ]);
    assert!(text.contains("solutions"), "{text}");
    // Wrong count.
    let e = run(&args("0.3,-1.2,-0.8,0,0,0"));
    assert!(
        e.contains("expected 7 values") && e.contains("--rpy"),
        "{e}"
    );
    // Out of reach: 0.5 m beyond the stretched arm (1.55 m).
    let e = run(&args("1.23,1.64,0,0,0,0,1"));
    assert!(
        e.contains("out of reach") && e.contains("0.500000 m outside"),
        "{e}"
    );
    // Singular: q5 = 0.
    let e = run(&args(&pose_of("0.2,0.3,-0.4,0.5,0,0.7")));
    assert!(e.contains("wrist singularity"), "{e}");
    // Both ends poses; both forms of one end.
    let e = fails(&[
        "plan",
        "--robot",
        "rs06l",
        "--from-pose",
        &pose_of(FROM),
        "--to-pose",
        &pose_of(TO),
    ]);
    assert!(e.contains("needs a configuration at one end"), "{e}");
    let e = fails(&[
        "plan",
        "--robot",
        "rs06l",
        "--from",
        FROM,
        "--to",
        TO,
        "--to-pose",
        &pose_of(TO),
    ]);
    assert!(e.contains("not both"), "{e}");
    let e = fails(&["plan", "--robot", "rs06l", "--from", FROM]);
    assert!(e.contains("--to-pose"), "{e}");
    // Reachable only outside the limits: JT2 limited to +-5.7 deg.
    let dir = temp_dir("limits");
    let file = dir.join("narrow.toml");
    let mut toml = String::from(
        "name = \"rs06l-narrow\"\nconvention = \"modified\"\nlength_unit = \"mm\"\nangle_unit = \"deg\"\n",
    );
    for (alpha, a, d, lim) in [
        (0, 0, 0, 180.0),
        (90, 0, 0, 5.7),
        (0, 650, 0, 180.0),
        (-90, 0, 900, 180.0),
        (90, 0, 0, 180.0),
        (-90, 0, 0, 180.0),
    ] {
        toml.push_str(&format!(
            "[[joints]]\nalpha = {alpha}\na = {a}\nd = {d}\nlower = {}\nupper = {lim}\n",
            -lim
        ));
    }
    std::fs::write(&file, toml).unwrap();
    let robot = file.to_str().unwrap();
    let (fk, _) = ok(&["fk", "--robot", robot, "--q", "0,0,0,0,0,0"]);
    assert!(fk.contains("position"), "{fk}");
    let e = fails(&[
        "ik",
        "--robot",
        robot,
        "--pose",
        &pose_of("0,1.0,-2.0,0.3,0.8,0.2"),
    ]);
    assert!(
        e.contains("outside its limits") && e.contains("joint 2 (j2)"),
        "{e}"
    );
    let e = fails(&[
        "plan",
        "--robot",
        robot,
        "--from",
        "0,0,0,0,0,0",
        "--to-pose",
        &pose_of("0,1.0,-2.0,0.3,0.8,0.2"),
    ]);
    assert!(e.contains("joint 2 (j2)"), "{e}");
}

#[test]
fn ik_prints_full_precision_json_and_each_solution_once_up_to_whole_turns() {
    let q = [0.3, -1.2, 1.4, -1.7, -1.5, 0.4];
    let q_text = q.map(|v| v.to_string()).join(",");
    let (fk, _) = ok(&["fk", "--robot", "ur5", "--q", &q_text, "--json"]);
    let fk: serde_json::Value = serde_json::from_str(&fk).unwrap();
    let p: Vec<f64> = (0..3)
        .map(|k| fk["position"][k].as_f64().unwrap())
        .collect();
    let r = |i: usize, j: usize| fk["rotation"][i][j].as_f64().unwrap();
    let rotation = nalgebra::Rotation3::from_matrix_unchecked(nalgebra::Matrix3::from_fn(r));
    let quat = nalgebra::UnitQuaternion::from_rotation_matrix(&rotation);
    let pose = [p[0], p[1], p[2], quat.i, quat.j, quat.k, quat.w].map(|v| v.to_string());
    let (json, _) = ok(&["ik", "--robot", "ur5", "--pose", &pose.join(","), "--json"]);
    let v: serde_json::Value = serde_json::from_str(&json).unwrap();
    assert_eq!(v["solver"], "numerical");
    let solutions = v["solutions"].as_array().unwrap();
    let as_q = |x: &serde_json::Value| -> Vec<f64> {
        x.as_array()
            .unwrap()
            .iter()
            .map(|c| c.as_f64().unwrap())
            .collect()
    };
    let turn_apart = |a: &[f64], b: &[f64]| {
        a.iter().zip(b).all(|(x, y)| {
            let d = x - y;
            (d - std::f64::consts::TAU * (d / std::f64::consts::TAU).round()).abs() < 1e-6
        })
    };
    // No two listed solutions are a whole number of turns apart; each equivalent is.
    for (i, a) in solutions.iter().enumerate() {
        let qa = as_q(&a["q"]);
        for b in &solutions[i + 1..] {
            assert!(!turn_apart(&qa, &as_q(&b["q"])), "{json}");
        }
        for e in a["turn_equivalents"].as_array().unwrap() {
            let qe = as_q(e);
            assert!(turn_apart(&qa, &qe) && qa != qe, "{json}");
        }
        assert!(a["position_residual"].as_f64().unwrap() < 1e-8);
    }
    // The seed's solution is found, to full precision (more than 6 decimals).
    let (text, _) = ok(&[
        "ik",
        "--robot",
        "ur5",
        "--pose",
        &pose.join(","),
        "--seed",
        "0.25,-1.15,1.35,-1.65,-1.45,0.35",
    ]);
    let first = text.lines().find(|l| l.starts_with("1 ")).unwrap();
    let found = numbers(first.split_whitespace().last().unwrap());
    let error = found
        .iter()
        .zip(&q)
        .map(|(a, b)| (a - b).abs())
        .fold(0.0, f64::max);
    assert!(error < 1e-9, "{first}");
    assert!(
        first
            .split_whitespace()
            .last()
            .unwrap()
            .split(',')
            .any(|v| v.len() > 12),
        "{first}"
    );
}
