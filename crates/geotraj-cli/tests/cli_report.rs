//! `--report FILE.html`: one self-contained file (no external URL), small enough for the paper's
//! move, whose embedded data parse back and put the tool where forward kinematics does.

mod common;
use common::{succeeds, temp_dir};
use geotraj::kinematics::forward_kinematics;
use geotraj::paper::{TABLE3_GOAL, TABLE3_START};
use geotraj::robot::builtin::rs06l;
use serde_json::Value;

const DATA_OPEN: &str = r#"<script type="application/json" id="geotraj-data">"#;

/// The data object embedded in a report.
fn embedded_data(html: &str) -> Value {
    let start = html.find(DATA_OPEN).expect("the data element") + DATA_OPEN.len();
    let end = start + html[start..].find("</script>").expect("its end");
    serde_json::from_str(&html[start..end]).expect("the embedded data is JSON")
}

/// Every value of `attribute=` (quoted or not) and of CSS `url(` in `html`, lower-cased.
fn references(html: &str, attribute: &str) -> Vec<String> {
    let lower = html.to_ascii_lowercase();
    lower
        .match_indices(attribute)
        .map(|(i, _)| {
            let rest = lower[i + attribute.len()..].trim_start_matches(['"', '\'', ' ']);
            rest.chars().take(12).collect()
        })
        .collect()
}

fn assert_self_contained(html: &str) {
    for attribute in ["src=", "href=", "url(", "@import"] {
        for value in references(html, attribute) {
            assert!(
                !value.starts_with("http") && !value.starts_with("//"),
                "{attribute}{value}: an external reference"
            );
        }
    }
    // No element loads anything: every script is inline, no stylesheet link, no image.
    let lower = html.to_ascii_lowercase();
    assert!(!lower.contains("<link"), "a <link> element");
    assert!(!lower.contains("<img"), "an <img> element");
    assert!(!lower.contains("<iframe"), "an <iframe> element");
    for (i, _) in lower.match_indices("<script") {
        let tag = &lower[i..i + lower[i..].find('>').unwrap()];
        assert!(!tag.contains("src"), "a script with a source: {tag}");
    }
}

fn position(v: &Value) -> [f64; 3] {
    let a = v.as_array().expect("a position");
    [0, 1, 2].map(|k| a[k].as_f64().expect("a number"))
}

#[test]
fn the_papers_report_is_one_small_self_contained_file_whose_tool_is_at_the_fk_position() {
    let dir = temp_dir("report-paper");
    let (stdout, _) = succeeds(&["paper", "--out", dir.to_str().unwrap()]);
    let path = dir.join("report.html");
    assert!(
        stdout.contains(&format!("wrote {}", path.display())),
        "{stdout}"
    );
    let html = std::fs::read_to_string(&path).unwrap();
    assert!(html.len() < 3_000_000, "{} bytes", html.len());
    assert!(
        html.len() > 500_000,
        "{} bytes: the scripts are missing",
        html.len()
    );
    assert_self_contained(&html);
    // No file beside it but what `paper` always writes (the temporary file was renamed).
    for entry in std::fs::read_dir(&dir).unwrap() {
        let name = entry.unwrap().file_name().to_string_lossy().to_string();
        assert!(!name.ends_with(".tmp"), "{name} left behind");
    }

    let data = embedded_data(&html);
    assert_eq!(data["robot"]["name"], "rs06l");
    assert_eq!(data["duration"].as_f64(), Some(5.0));
    let methods = data["methods"].as_array().unwrap();
    let names: Vec<&str> = methods
        .iter()
        .map(|m| m["name"].as_str().unwrap())
        .collect();
    assert_eq!(
        names,
        [
            "geodesic",
            "joint linear",
            "joint quintic",
            "cartesian line+IK"
        ]
    );
    let robot = rs06l();
    for m in methods {
        assert!(m["error"].is_null(), "{}", m["error"]);
        let frames = m["frames"].as_array().unwrap();
        assert!(
            frames.len() > 100 && frames.len() <= 301,
            "{}",
            frames.len()
        );
        let (first, last) = (&frames[0], &frames[frames.len() - 1]);
        assert_eq!(first["t"].as_f64(), Some(0.0));
        assert_eq!(last["t"].as_f64(), Some(5.0));
        // Every method starts at Table 3's t = 0 and ends at its t = 5 s.
        for (frame, q) in [(first, TABLE3_START), (last, TABLE3_GOAL)] {
            let fk = forward_kinematics(&robot, &q).translation.vector;
            let p = position(&frame["tool_p"]);
            for k in 0..3 {
                assert!(
                    (p[k] - fk[k]).abs() < 1e-6,
                    "{}: {p:?} vs FK {fk:?}",
                    m["name"]
                );
            }
            // The chain's last point is the tool, its first the base (at the origin).
            let points = frame["points"].as_array().unwrap();
            assert_eq!(points.len(), 2 + 2 * 6);
            let tip = position(&points[points.len() - 1]);
            assert!(
                (0..3).all(|k| (tip[k] - p[k]).abs() <= 5e-7),
                "{tip:?} vs {p:?}"
            );
            assert_eq!(position(&points[0]), [0.0; 3]);
        }
        let charts = &m["charts"];
        let t = charts["t"].as_array().unwrap();
        assert_eq!(t.len(), 501);
        assert_eq!(charts["q"].as_array().unwrap().len(), 6);
        assert_eq!(charts["line_mm"].as_array().unwrap().len(), 501);
    }
    // The geodesic is the straight line: at most a micrometre from it at every chart point.
    let line = methods[0]["charts"]["line_mm"].as_array().unwrap();
    let worst = line.iter().map(|v| v.as_f64().unwrap()).fold(0.0, f64::max);
    assert!(worst < 1e-3, "{worst} mm");
    // The joint-space methods leave it by millimetres.
    let linear = methods[1]["charts"]["line_mm"].as_array().unwrap();
    let worst = linear
        .iter()
        .map(|v| v.as_f64().unwrap())
        .fold(0.0, f64::max);
    assert!(worst > 1.0, "{worst} mm");
}

#[test]
fn plan_and_compare_write_reports_with_the_robot_metric_and_limits() {
    let dir = temp_dir("report-plan");
    let plan = dir.join("plan.html");
    let (_, stderr) = succeeds(&[
        "plan",
        "--robot",
        "ur5",
        "--from",
        "0,-1.2,1.5,-1.8,-1.57,0",
        "--to",
        "0.6,-1.0,1.3,-1.9,-1.57,0.3",
        "--rate",
        "200",
        "--report",
        plan.to_str().unwrap(),
    ]);
    let html = std::fs::read_to_string(&plan).unwrap();
    assert_self_contained(&html);
    let data = embedded_data(&html);
    assert_eq!(data["methods"].as_array().unwrap().len(), 1);
    assert!(data["metric"].as_str().unwrap().contains("pose"));
    assert!(data["limits"].as_str().unwrap().contains("enforced"));
    assert_eq!(data["robot"]["joints"].as_array().unwrap().len(), 6);
    // The summary the command printed is the page's.
    let summary = data["summary"].as_str().unwrap();
    assert!(
        stderr.contains(summary.lines().next().unwrap()),
        "{summary}"
    );

    let compare = dir.join("compare.html");
    let (stdout, _) = succeeds(&[
        "compare",
        "--robot",
        "ur5",
        "--from",
        "0,-1.2,1.5,-1.8,-1.57,0",
        "--to",
        "0.6,-1.0,1.3,-1.9,-1.57,0.3",
        "--duration",
        "2",
        "--rate",
        "200",
        "--out",
        dir.join("figures").to_str().unwrap(),
        "--report",
        compare.to_str().unwrap(),
    ]);
    assert!(stdout.contains(&format!("wrote {}", compare.display())));
    let data = embedded_data(&std::fs::read_to_string(&compare).unwrap());
    assert_eq!(data["methods"].as_array().unwrap().len(), 4);
    assert!(data["limits"].as_str().unwrap().contains("reported"));
    assert!(data["summary"].as_str().unwrap().contains("Comparison"));
}

#[test]
fn a_report_into_a_folder_that_cannot_be_made_is_one_error_line() {
    let dir = temp_dir("report-bad");
    let blocker = dir.join("file");
    std::fs::write(&blocker, "not a folder").unwrap();
    let target = blocker.join("report.html");
    let stderr = common::fails_with_one_line(&[
        "plan",
        "--robot",
        "ur5",
        "--from",
        "0,-1.2,1.5,-1.8,-1.57,0",
        "--to",
        "0.6,-1.0,1.3,-1.9,-1.57,0.3",
        "--rate",
        "100",
        "--report",
        target.to_str().unwrap(),
    ]);
    assert!(stderr.contains("cannot create directory"), "{stderr}");
}

/// The Franka Panda URDF vendored in the library crate's `tests/data/robots/`.
const PANDA: &str = concat!(
    env!("CARGO_MANIFEST_DIR"),
    "/../geotraj/tests/data/robots/panda.urdf"
);

#[test]
fn a_seven_joint_urdf_arm_gets_a_report_with_its_chain_and_limits() {
    let dir = temp_dir("report-panda");
    let path = dir.join("panda.html");
    succeeds(&[
        "plan",
        "--robot",
        PANDA,
        "--tip",
        "panda_link8",
        "--from",
        "0,-0.3,0,-2,0,1.8,0.5",
        "--to",
        "0.6,0.2,-0.4,-1.5,0.5,1.4,1.0",
        "--rate",
        "100",
        "--report",
        path.to_str().unwrap(),
    ]);
    let html = std::fs::read_to_string(&path).unwrap();
    assert_self_contained(&html);
    let data = embedded_data(&html);
    let joints = data["robot"]["joints"].as_array().unwrap();
    assert_eq!(joints.len(), 7);
    assert_eq!(joints[3]["name"], "panda_joint4");
    assert_eq!(joints[3]["upper"].as_f64(), Some(-0.0698));
    assert_eq!(joints[3]["velocity"].as_f64(), Some(2.175));
    // Its visuals are meshes: counted, not drawn, and no link poses are embedded for them.
    let urdf_text = std::fs::read_to_string(PANDA).unwrap();
    assert_eq!(
        data["robot"]["undrawn_visuals"].as_u64(),
        Some(urdf_text.matches("<visual").count() as u64)
    );
    assert!(data["robot"]["visuals"].as_array().unwrap().is_empty());
    assert!(data["methods"][0]["frames"][0].get("links").is_none());
    let frames = data["methods"][0]["frames"].as_array().unwrap();
    // 501 samples, every second one kept (at most 301 frames).
    assert_eq!(frames.len(), 251);
    let urdf = std::fs::read_to_string(PANDA).unwrap();
    let robot = geotraj::robot::urdf::robot_from_urdf(&urdf, None, Some("panda_link8")).unwrap();
    for (frame, q) in [
        (&frames[0], [0.0, -0.3, 0.0, -2.0, 0.0, 1.8, 0.5]),
        (&frames[250], [0.6, 0.2, -0.4, -1.5, 0.5, 1.4, 1.0]),
    ] {
        assert_eq!(frame["points"].as_array().unwrap().len(), 2 + 2 * 7);
        assert_eq!(frame["axes"].as_array().unwrap().len(), 7);
        let fk = forward_kinematics(&robot, &q).translation.vector;
        let p = position(&frame["tool_p"]);
        assert!(
            (0..3).all(|k| (p[k] - fk[k]).abs() < 1e-6),
            "{p:?} vs {fk:?}"
        );
    }
}

/// The hand-written arm with primitive visuals in the library crate's `tests/data/robots/`.
const PRIMITIVES: &str = concat!(
    env!("CARGO_MANIFEST_DIR"),
    "/../geotraj/tests/data/robots/primitives.urdf"
);

/// `q` rotating `p`, with `q = [w, x, y, z]` unit: `p + 2 w (u x p) + 2 u x (u x p)`.
fn rotate(q: [f64; 4], p: [f64; 3]) -> [f64; 3] {
    let u = nalgebra::Vector3::new(q[1], q[2], q[3]);
    let p = nalgebra::Vector3::from(p);
    let t = u.cross(&p) * 2.0;
    let r = p + t * q[0] + u.cross(&t);
    [r.x, r.y, r.z]
}

fn pose_of(v: &Value) -> ([f64; 3], [f64; 4]) {
    let q = v["q"].as_array().unwrap();
    (
        position(&v["p"]),
        [0, 1, 2, 3].map(|k| q[k].as_f64().unwrap()),
    )
}

fn apply(pose: ([f64; 3], [f64; 4]), p: [f64; 3]) -> [f64; 3] {
    let r = rotate(pose.1, p);
    [0, 1, 2].map(|k| r[k] + pose.0[k])
}

#[test]
fn urdf_primitive_visuals_are_embedded_with_link_poses_that_put_them_at_their_fk_positions() {
    let dir = temp_dir("report-primitives");
    let path = dir.join("primitives.html");
    let (from, to) = ([0.0, 0.0, 0.0], [1.2, -0.8, 0.08]);
    succeeds(&[
        "plan",
        "--robot",
        PRIMITIVES,
        "--tip",
        "tool0",
        "--from",
        "0,0,0",
        "--to",
        "1.2,-0.8,0.08",
        "--rate",
        "100",
        "--report",
        path.to_str().unwrap(),
    ]);
    let html = std::fs::read_to_string(&path).unwrap();
    assert_self_contained(&html);
    let data = embedded_data(&html);
    let visuals = data["robot"]["visuals"].as_array().unwrap();
    assert_eq!(visuals.len(), 7);
    assert_eq!(data["robot"]["undrawn_visuals"].as_u64(), Some(1));
    let shapes: Vec<&str> = visuals
        .iter()
        .map(|v| v["shape"].as_str().unwrap())
        .collect();
    assert_eq!(
        shapes,
        ["cylinder", "box", "sphere", "cylinder", "box", "box", "sphere"]
    );
    assert_eq!(visuals[1]["colour"], "#334dcc");
    assert!(visuals[3]["colour"].is_null());

    let urdf = std::fs::read_to_string(PRIMITIVES).unwrap();
    let robot = geotraj::robot::urdf::robot_from_urdf(&urdf, None, Some("tool0")).unwrap();
    let lib: Vec<_> = robot
        .visuals()
        .unwrap()
        .links
        .iter()
        .enumerate()
        .flat_map(|(i, l)| l.iter().map(move |v| (i, v)))
        .collect();
    let frames = data["methods"][0]["frames"].as_array().unwrap();
    for (frame, q, end) in [(&frames[0], from, 0), (&frames[frames.len() - 1], to, 1)] {
        let links = frame["links"].as_array().unwrap();
        assert_eq!(links.len(), 4);
        let f = geotraj::kinematics::chain_frames(&robot, &q);
        for (v, (link, lv)) in visuals.iter().zip(&lib) {
            let link = *link;
            assert_eq!(v["link"].as_u64(), Some(link as u64));
            // The box corner / cylinder rim / sphere point, from the embedded size.
            let s = position(&v["size"]);
            let local = match v["shape"].as_str().unwrap() {
                "box" => [s[0] / 2.0, -s[1] / 2.0, s[2] / 2.0],
                "cylinder" => [0.0, s[0], s[2] / 2.0],
                _ => [s[0], 0.0, 0.0],
            };
            // What the page composes: link pose, then visual origin, from the embedded data.
            let page = apply(pose_of(&links[link]), apply(pose_of(&v["origin"]), local));
            // The library's chain frames and visual origin.
            let body = if link == 0 { f.base } else { f.link[link - 1] };
            let fk = body * lv.origin * nalgebra::Point3::from(local);
            // The check points are at the samples' q, which reach the goal to the plan's
            // endpoint error (about 1e-10 rad here): 1e-9 m. The page's poses are rounded to
            // 1e-9: 1e-8 m.
            let check = position(&v["check"][0][end]);
            for k in 0..3 {
                assert!(
                    (page[k] - fk[k]).abs() < 1e-8,
                    "{}: {page:?} vs {fk:?}",
                    v["name"]
                );
                assert!(
                    (check[k] - fk[k]).abs() < 1e-9,
                    "{}: {check:?} vs {fk:?}",
                    v["name"]
                );
            }
        }
    }
}
