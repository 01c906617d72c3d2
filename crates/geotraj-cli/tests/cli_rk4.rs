//! `--integrator rk4` with too few `--rk4-steps` for `--tolerance` fails with one line that
//! suggests a step count; with that count the plan succeeds and the summary prints the
//! estimated path error, within the tolerance.

mod common;
use common::{fails_with_one_line, succeeds, summary_value, temp_dir};

const FROM: &str = "-1.73173,-0.43816,-1.93838,0.06514,-0.53183,-0.65825";
const TO: &str = "-1.33122,-0.38488,-1.89743,0.05567,-0.52889,-0.55279";

#[test]
fn too_few_rk4_steps_name_a_count_that_succeeds() {
    let out = temp_dir("rk4").join("t.csv");
    let out = out.to_str().unwrap();
    let plan = |steps: &str| {
        vec![
            "plan",
            "--robot",
            "rs06l",
            "--from",
            FROM,
            "--to",
            TO,
            "--integrator",
            "rk4",
            "--rk4-steps",
            steps,
            "--tolerance",
            "1e-10",
            "--out",
            out,
        ]
        .into_iter()
        .map(str::to_string)
        .collect::<Vec<String>>()
    };
    let args = plan("50");
    let e = fails_with_one_line(&args.iter().map(String::as_str).collect::<Vec<_>>());
    assert!(
        e.contains("RK4 with 50 steps") && e.contains("--integrator dopri5"),
        "{e}"
    );
    let suggested: usize = e
        .split("use about ")
        .nth(1)
        .and_then(|r| r.split(' ').next())
        .and_then(|n| n.parse().ok())
        .unwrap_or_else(|| panic!("no suggested count in {e}"));
    assert!(suggested > 50, "{e}");
    let args = plan(&suggested.to_string());
    let (summary, _) = succeeds(&args.iter().map(String::as_str).collect::<Vec<_>>());
    let estimate = summary_value(&summary, "rk4 error estimate");
    assert!(estimate > 0.0 && estimate <= 1e-10, "{summary}");
}
