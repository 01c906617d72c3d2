//! `geotraj dynamics` and the kinetic-energy metric end to end: the printed dynamics agree with
//! each other, overflow and bad mass properties are one clear error line, and every `--metric`
//! grammar error is the tool's own (exit code 1), not the argument parser's.

mod common;
use common::{geotraj, succeeds, summary_value, temp_dir};
use geotraj::geodesic::{path_length, solve_geodesic};
use geotraj::metric::Metric;
use geotraj::robot::urdf::robot_from_urdf;

/// The Franka Panda URDF vendored in the library crate's `tests/data/robots/`.
const PANDA: &str = concat!(
    env!("CARGO_MANIFEST_DIR"),
    "/../geotraj/tests/data/robots/panda.urdf"
);

const Q: &str = "0.1,-0.3,0.2,-1.5,0.1,1.2,0.3";
const FROM: &str = "0,-0.3,0,-2,0,1.8,0.5";
const TO: &str = "0.6,0.2,-0.4,-1.5,0.5,1.4,1.0";

/// Runs a command expected to fail with the tool's own error (exit code 1, not the argument
/// parser's 2) and returns its stderr, checking it is one `error:` line and stdout is empty.
fn fails(args: &[&str]) -> String {
    let out = geotraj(args);
    let stderr = String::from_utf8_lossy(&out.stderr).to_string();
    let stdout = String::from_utf8_lossy(&out.stdout).to_string();
    assert_eq!(out.status.code(), Some(1), "{args:?}: {stderr}");
    assert!(stderr.starts_with("error: "), "{args:?}: {stderr}");
    assert_eq!(stderr.trim_end().lines().count(), 1, "{stderr}");
    assert!(!stderr.contains("panicked"), "{args:?} panicked: {stderr}");
    assert!(stdout.is_empty(), "{args:?} printed {stdout}");
    stderr
}

fn list(text: &str) -> Vec<f64> {
    text.split(',').map(|v| v.parse().unwrap()).collect()
}

/// The dynamics of the Panda (to its flange) at `Q` as JSON: (M rows, coriolis, gravity, tau),
/// checking the fields, the shapes and that every number is finite.
fn dynamics_json(extra: &[&str]) -> (Vec<Vec<f64>>, Vec<f64>, Vec<f64>, Vec<f64>) {
    let mut args = vec![
        "dynamics",
        "--robot",
        PANDA,
        "--tip",
        "panda_link8",
        "--q",
        Q,
        "--json",
    ];
    args.extend_from_slice(extra);
    let (stdout, _) = succeeds(&args);
    let v: serde_json::Value = serde_json::from_str(&stdout).unwrap();
    let object = v.as_object().unwrap();
    let mut keys: Vec<&str> = object.keys().map(String::as_str).collect();
    keys.sort_unstable();
    assert_eq!(
        keys,
        ["coriolis", "gravity", "mass_matrix", "tau"],
        "{stdout}"
    );
    let vector = |key: &str| -> Vec<f64> {
        let values: Vec<f64> = v[key]
            .as_array()
            .unwrap()
            .iter()
            .map(|x| {
                x.as_f64()
                    .unwrap_or_else(|| panic!("{key}: {x} in {stdout}"))
            })
            .collect();
        assert_eq!(values.len(), 7, "{key}");
        assert!(values.iter().all(|x| x.is_finite()), "{key}");
        values
    };
    let rows = v["mass_matrix"].as_array().unwrap();
    assert_eq!(rows.len(), 7);
    let m: Vec<Vec<f64>> = rows
        .iter()
        .map(|row| {
            let row: Vec<f64> = row
                .as_array()
                .unwrap()
                .iter()
                .map(|x| x.as_f64().unwrap())
                .collect();
            assert_eq!(row.len(), 7);
            assert!(row.iter().all(|x| x.is_finite()));
            row
        })
        .collect();
    (m, vector("coriolis"), vector("gravity"), vector("tau"))
}

#[test]
fn dynamics_json_is_four_finite_fields_with_tau_equal_to_m_qdd_plus_c_plus_g() {
    let qd = "0.5,-0.4,0.3,0.8,-0.6,0.2,1.0";
    let qdd = "1.0,0.5,-0.7,0.2,0.9,-1.1,0.4";
    let (m, c, g, tau) = dynamics_json(&["--qd", qd, "--qdd", qdd]);
    for i in 0..7 {
        assert!(m[i][i] > 0.0, "M[{i}][{i}] = {}", m[i][i]);
        for j in 0..7 {
            assert!(
                (m[i][j] - m[j][i]).abs() <= 1e-12,
                "M not symmetric at ({i}, {j})"
            );
        }
    }
    let qdd = list(qdd);
    for i in 0..7 {
        let m_qdd: f64 = (0..7).map(|j| m[i][j] * qdd[j]).sum();
        let expected = m_qdd + c[i] + g[i];
        assert!(
            (tau[i] - expected).abs() <= 1e-9,
            "joint {}: tau {} vs M qdd + C qd + g {expected}",
            i + 1,
            tau[i]
        );
    }
    // Not a trivial answer: the arm moves and gravity pulls on it.
    assert!(c.iter().any(|x| x.abs() > 1e-3), "{c:?}");
    assert!(g.iter().any(|x| x.abs() > 1.0), "{g:?}");
    // C(q, qd) qd is quadratic in qd: doubling qd quadruples it.
    let (m2, c2, g2, _) = dynamics_json(&["--qd", "1.0,-0.8,0.6,1.6,-1.2,0.4,2.0"]);
    assert_eq!((m2, g2), (m, g));
    for i in 0..7 {
        assert!(
            (c2[i] - 4.0 * c[i]).abs() <= 1e-12 * (1.0 + c2[i].abs()),
            "joint {}",
            i + 1
        );
    }
}

#[test]
fn dynamics_at_rest_gives_tau_equal_to_gravity_and_zero_coriolis() {
    let zeros = "0,0,0,0,0,0,0";
    let (m, c, g, tau) = dynamics_json(&[]);
    let (m0, c0, g0, tau0) = dynamics_json(&["--qd", zeros, "--qdd", zeros]);
    assert_eq!(
        (&m, &c, &g, &tau),
        (&m0, &c0, &g0, &tau0),
        "defaults are zero"
    );
    assert!(c.iter().all(|&x| x == 0.0), "{c:?}");
    for i in 0..7 {
        assert!(
            (tau[i] - g[i]).abs() <= 1e-12,
            "joint {}: {} vs {}",
            i + 1,
            tau[i],
            g[i]
        );
    }
    // The text form prints the same state: 7 rows of M and no NaN.
    let (text, _) = succeeds(&[
        "dynamics",
        "--robot",
        PANDA,
        "--tip",
        "panda_link8",
        "--q",
        Q,
    ]);
    assert!(text.starts_with("mass matrix M(q)"), "{text}");
    assert_eq!(
        text.lines().filter(|l| l.starts_with("  ")).count(),
        7,
        "{text}"
    );
    assert!(!text.contains("NaN") && !text.contains("inf"), "{text}");
}

#[test]
fn dynamics_overflow_is_an_error_naming_the_quantity_the_joint_and_the_inputs() {
    let base = [
        "dynamics",
        "--robot",
        PANDA,
        "--tip",
        "panda_link8",
        "--q",
        Q,
    ];
    let cases: [(&[&str], &str); 4] = [
        (
            &["--qd", "1e200,0,0,0,0,0,0"],
            "C(q, qd) qd is not finite at joint 1 (panda_joint1): the velocities are too \
             large (largest |qd| = 1e200 rad/s)",
        ),
        (
            &["--json", "--qd", "1e300,0,0,0,0,0,0"],
            "C(q, qd) qd is not finite at joint 1 (panda_joint1): the velocities are too \
             large (largest |qd| = 1e300 rad/s)",
        ),
        (
            &["--json", "--qdd", "1e308,1e308,0,0,0,0,0"],
            "tau = M qdd + C qd + g is not finite at joint 1 (panda_joint1): the accelerations \
             are too large (largest |qdd| = 1e308 rad/s^2)",
        ),
        (
            &[
                "--qd",
                "1e150,0,0,0,0,0,0",
                "--qdd",
                "0,-1e308,0,1e308,0,0,0",
            ],
            "largest |qd| = 1e150 rad/s, largest |qdd| = 1e308 rad/s^2",
        ),
    ];
    for (extra, expected) in cases {
        let mut args = base.to_vec();
        args.extend_from_slice(extra);
        let err = fails(&args);
        assert!(err.contains(expected), "{args:?}: {err}");
        assert!(!err.contains("NaN") && !err.contains("null"), "{err}");
    }
    // Just below the overflow the same state prints finite numbers.
    let (_, c, _, tau) = dynamics_json(&["--qd", "1e100,0,0,0,0,0,0"]);
    assert!(c.iter().chain(&tau).any(|x| x.abs() > 1e190), "{c:?}");
}

#[test]
fn plan_with_the_kinetic_metric_is_no_longer_than_the_joint_line_in_that_metric() {
    let plan = |metric: &str| {
        succeeds(&[
            "plan",
            "--robot",
            PANDA,
            "--tip",
            "panda_link8",
            "--from",
            FROM,
            "--to",
            TO,
            "--rate",
            "20",
            "--metric",
            metric,
        ])
    };
    let (csv, summary) = plan("kinetic");
    assert!(
        summary.contains("metric              kinetic\n"),
        "{summary}"
    );
    let geodesic = summary_value(&summary, "geodesic length");
    let line = summary_value(&summary, "joint-line length");
    assert!(geodesic > 0.0 && geodesic.is_finite(), "{summary}");
    // The library's own solve of the same move measures the same length.
    let robot = robot_from_urdf(
        &std::fs::read_to_string(PANDA).unwrap(),
        None,
        Some("panda_link8"),
    )
    .unwrap();
    let kinetic = Metric::kinetic();
    let (from, to) = (list(FROM), list(TO));
    let solved = solve_geodesic(&robot, &kinetic, &from, &to, &Default::default()).unwrap();
    let (expected, _) = path_length(&robot, &kinetic, &solved.path);
    assert!(
        (geodesic - expected).abs() < 1e-8 * expected,
        "{geodesic} vs {expected}"
    );
    assert!(geodesic <= line, "geodesic {geodesic} > joint line {line}");
    // These ends are far enough apart that the joint line is not a kinetic geodesic.
    assert!(geodesic < line * (1.0 - 1e-3), "{geodesic} vs {line}");
    // The trajectory ends at the goal.
    let last: Vec<f64> = list(csv.lines().last().unwrap());
    let goal = list(TO);
    for i in 0..7 {
        assert!((last[1 + i] - goal[i]).abs() < 1e-9, "joint {}", i + 1);
    }
    // A weight w scales every length by sqrt(w), and `1e+0` (a signed exponent) is 1.
    let (_, doubled) = plan("2*kinetic");
    assert!(
        doubled.contains("metric              2 * kinetic\n"),
        "{doubled}"
    );
    let ratio = summary_value(&doubled, "geodesic length") / geodesic;
    assert!((ratio - 2f64.sqrt()).abs() < 1e-8, "{ratio}");
    let (_, exponent) = plan("1e+0*kinetic");
    assert_eq!(summary_value(&exponent, "geodesic length"), geodesic);
}

#[test]
fn the_kinetic_metric_on_a_robot_without_inertials_names_the_links() {
    let err = fails(&[
        "plan",
        "--robot",
        "rs06l",
        "--from",
        "-1.73173,-0.43816,-1.93838,0.06514,-0.53183,-0.65825",
        "--to",
        "-1.33122,-0.38488,-1.89743,0.05567,-0.52889,-0.55279",
        "--metric",
        "kinetic",
    ]);
    assert!(err.contains("no inertial data for link 1 (link1)"), "{err}");
    assert!(err.contains("link 6 (link6)"), "{err}");
}

#[test]
fn metric_grammar_errors_are_the_tools_own_with_exit_code_1() {
    let cases = [
        ("-1*kinetic", "weight of kinetic must be positive, got -1"),
        ("0*kinetic", "weight of kinetic must be positive, got 0"),
        ("nan*kinetic", "weight of kinetic is nan"),
        ("inf*kinetic", "weight of kinetic is inf"),
        (
            "1e400*kinetic",
            "weight 1e400 of kinetic is too large to represent",
        ),
        (
            "1e-400*kinetic",
            "weight 1e-400 of kinetic is too small to represent (underflows to 0)",
        ),
        ("pose+", "term 2 of \"pose+\" is empty"),
        ("pose++kinetic", "term 2 of \"pose++kinetic\" is empty"),
        ("0.1*", "has a weight but no name"),
        (
            "kinetic*0.1",
            "the weight goes before the name, as in 0.1*kinetic",
        ),
        ("2*3*kinetic", "has more than one '*'"),
        (
            "kinetic+kinetic",
            "term kinetic appears twice; give one weight",
        ),
        ("KINETIC", "term names are lower case: kinetic"),
        (
            "velocity",
            "unknown term \"velocity\"; known terms: pose, joint, kinetic",
        ),
        ("", "empty metric"),
    ];
    let plan = |metric_args: &[&str]| {
        let mut args = vec![
            "plan",
            "--robot",
            PANDA,
            "--tip",
            "panda_link8",
            "--from",
            FROM,
            "--to",
            TO,
        ];
        args.extend_from_slice(metric_args);
        fails(&args)
    };
    for (metric, expected) in cases {
        let joined = format!("--metric={metric}");
        for err in [plan(&["--metric", metric]), plan(&[&joined])] {
            assert!(err.starts_with("error: --metric: "), "{metric:?}: {err}");
            assert!(err.contains(expected), "{metric:?}: {err}");
        }
    }
    // `compare` shares the grammar and the hyphen handling.
    let err = fails(&[
        "compare",
        "--robot",
        PANDA,
        "--tip",
        "panda_link8",
        "--from",
        FROM,
        "--to",
        TO,
        "--duration",
        "5",
        "--metric",
        "-1*kinetic",
    ]);
    assert!(
        err.contains("weight of kinetic must be positive, got -1"),
        "{err}"
    );
}

#[test]
fn plan_help_lists_every_metric_term_and_the_grammar() {
    let (help, _) = succeeds(&["plan", "--help"]);
    let start = help
        .find("--metric <METRIC>")
        .expect("--metric in the help");
    // Up to the next option's line.
    let end = help[start..]
        .find("\n      --")
        .map_or(help.len(), |e| start + e);
    let text = &help[start..end];
    assert!(text.contains("[default: pose"), "{text}");
    for word in ["pose", "joint", "kinetic", "WEIGHT*NAME", "TERM[+TERM...]"] {
        assert!(text.contains(word), "{word:?} not in {text}");
    }
}

/// The Panda URDF with the `<inertial>` of `panda_link3` (a chain link) passed through `edit`.
fn panda_with_link3_inertial(
    dir: &std::path::Path,
    name: &str,
    edit: &dyn Fn(&str) -> String,
) -> String {
    let text = std::fs::read_to_string(PANDA).expect("geotraj/tests/data/robots/panda.urdf");
    let link = text.find("<link name=\"panda_link3\">").unwrap();
    let start = link + text[link..].find("<inertial>").unwrap();
    let end = start + text[start..].find("</inertial>").unwrap() + "</inertial>".len();
    let inertial = &text[start..end];
    let edited = edit(inertial);
    assert_ne!(edited, inertial, "{name}: the edit changed nothing");
    let path = dir.join(format!("{name}.urdf"));
    std::fs::write(&path, format!("{}{edited}{}", &text[..start], &text[end..])).unwrap();
    path.to_str().unwrap().to_string()
}

#[test]
fn bad_mass_properties_on_a_chain_link_are_three_distinct_errors_naming_the_link() {
    let dir = temp_dir("inertials");
    let zero_mass = panda_with_link3_inertial(&dir, "zero-mass", &|s| {
        s.replace("<mass value=\"3.228604\"/>", "<mass value=\"0\"/>")
    });
    let not_positive_definite = panda_with_link3_inertial(&dir, "indefinite", &|s| {
        s.replace("ixx=\"0.037242\"", "ixx=\"-0.037242\"")
    });
    let missing = panda_with_link3_inertial(&dir, "missing", &|_| String::new());
    let plan = |robot: &str| {
        fails(&[
            "plan",
            "--robot",
            robot,
            "--tip",
            "panda_link8",
            "--from",
            FROM,
            "--to",
            TO,
            "--metric",
            "kinetic",
        ])
    };
    let e_mass = plan(&zero_mass);
    assert!(
        e_mass.contains("link panda_link3 has mass 0 kg; a mass must be positive"),
        "{e_mass}"
    );
    let e_inertia = plan(&not_positive_definite);
    assert!(
        e_inertia.contains("link panda_link3: the inertia tensor is not positive definite"),
        "{e_inertia}"
    );
    let e_missing = plan(&missing);
    assert!(
        e_missing.contains("no inertial data for link 3 (panda_link3)"),
        "{e_missing}"
    );
    assert!(e_mass != e_inertia && e_inertia != e_missing && e_mass != e_missing);
    // `dynamics` refuses the same files with the same messages.
    for (file, message) in [
        (&zero_mass, &e_mass),
        (&not_positive_definite, &e_inertia),
        (&missing, &e_missing),
    ] {
        let err = fails(&[
            "dynamics",
            "--robot",
            file,
            "--tip",
            "panda_link8",
            "--q",
            Q,
        ]);
        assert_eq!(&err, message);
    }
    // Without the kinetic term the link without an inertial is no obstacle.
    succeeds(&[
        "plan",
        "--robot",
        &missing,
        "--tip",
        "panda_link8",
        "--from",
        FROM,
        "--to",
        TO,
        "--rate",
        "10",
        "--out",
        "/dev/null",
    ]);
}

#[test]
fn a_prismatic_joint_far_out_is_an_overflow_error_in_dynamics_and_fk() {
    let dir = temp_dir("prismatic");
    let inertial =
        "inertial = { mass = 1.0, com = [0.0, 0.0, 0.0], inertia = [0.01, 0.0, 0.0, 0.01, 0.0, 0.01] }";
    // A revolute base, then a prismatic joint along a radius: M11 = 0.01 + q2^2 + ...
    let radial = dir.join("radial.toml");
    std::fs::write(
        &radial,
        format!(
            "name = \"radial\"\nconvention = \"standard\"\n\
             [[joints]]\nalpha = 1.5707963267948966\na = 0\nd = 0\n{inertial}\n\
             [[joints]]\ntype = \"prismatic\"\nalpha = 0\na = 0\nd = 0\n{inertial}\n"
        ),
    )
    .unwrap();
    let radial = radial.to_str().unwrap();
    let err = fails(&["dynamics", "--robot", radial, "--q", "0,1e200", "--json"]);
    assert!(
        err.contains(
            "M(q) is not finite at entry (1, 1): the joint positions or the robot's dimensions \
             and masses are too large (largest |q| of a prismatic joint = 1e200 m)"
        ),
        "{err}"
    );
    // 1e100 m out, M11 is about 1e200 and still finite: printed.
    let (stdout, _) = succeeds(&["dynamics", "--robot", radial, "--q", "0,1e100", "--json"]);
    let v: serde_json::Value = serde_json::from_str(&stdout).unwrap();
    let m11 = v["mass_matrix"][0][0].as_f64().unwrap();
    assert!((m11 / 1e200 - 1.0).abs() < 1e-12, "{stdout}");
    // Two prismatic joints along one axis: the tool's z is q1 + q2, which overflows.
    let stacked = dir.join("stacked.toml");
    let row = "[[joints]]\ntype = \"prismatic\"\nalpha = 0\na = 0\nd = 0\n";
    std::fs::write(
        &stacked,
        format!("name = \"stacked\"\nconvention = \"standard\"\n{row}{row}"),
    )
    .unwrap();
    let stacked = stacked.to_str().unwrap();
    for json in [false, true] {
        let mut args = vec!["fk", "--robot", stacked, "--q", "1e308,1e308"];
        if json {
            args.push("--json");
        }
        let err = fails(&args);
        assert!(
            err.contains(
                "the tool position is not finite at z: the joint positions or the robot's \
                 dimensions are too large (largest |q| of a prismatic joint = 1e308 m)"
            ),
            "{err}"
        );
    }
    let (text, _) = succeeds(&["fk", "--robot", stacked, "--q", "1e308,-1e308", "--json"]);
    assert!(text.starts_with("{\"position\":[0.0,0.0,0.0]"), "{text}");
}

#[test]
fn a_long_kinetic_move_is_solved_by_continuation_and_the_summary_says_so() {
    // Joints 3, 5 and 7 travel 2.1 to 3.1 rad: the collocation from the joint line does not
    // contract here, and Newton collocation with continuation in the goal solves it.
    let (to, from) = (
        "-0.8,0.4,1.4,-0.8,-1.2,0.8,1.9",
        "-0.2,0.7,-0.7,-1.0,1.2,2.5,-1.2",
    );
    let (_, summary) = succeeds(&[
        "plan",
        "--robot",
        PANDA,
        "--tip",
        "panda_link8",
        "--from",
        from,
        "--to",
        to,
        "--rate",
        "20",
        "--metric",
        "kinetic",
    ]);
    assert!(
        summary.contains("by Newton with continuation in the goal ("),
        "{summary}"
    );
    assert!(
        summary.contains("(kg^1/2 m, the integral of sqrt(qd^T M qd) dt;"),
        "{summary}"
    );
    let geodesic = summary_value(&summary, "geodesic length");
    let line = summary_value(&summary, "joint-line length");
    assert!(geodesic < line, "geodesic {geodesic} >= joint line {line}");
    assert!(
        summary_value(&summary, "endpoint error") < 1e-10,
        "{summary}"
    );
}

#[test]
fn a_zero_length_move_says_so_rather_than_a_relative_spread_of_rounding() {
    let (_, summary) = succeeds(&[
        "plan",
        "--robot",
        PANDA,
        "--tip",
        "panda_link8",
        "--from",
        FROM,
        "--to",
        FROM,
        "--rate",
        "20",
        "--metric",
        "kinetic",
    ]);
    assert!(summary.contains("; a zero-length move)"), "{summary}");
    assert!(
        summary_value(&summary, "geodesic length") < 1e-12,
        "{summary}"
    );
}
