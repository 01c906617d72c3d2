//! `geotraj plan` on a move whose ends lie on different elbow branches: the pre-check's one
//! error line in the words, the solver's own error with `--no-precheck`, and the
//! remedies it names (`--metric auto`, `--metric joint`) planning the move.

mod common;
use common::{fails_with_one_line as fails, succeeds};

/// The paper's start (elbow up).
const FROM: &str = "-1.73173,-0.43816,-1.93838,0.06514,-0.53183,-0.65825";
/// The paper's goal pose on the elbow-down branch (the `geotraj ik` solution "shoulder front,
/// elbow down, wrist flip" of the paper goal's tool pose).
const TO: &str = "-1.33122,-0.7646574568204421,-1.2441626535897945,0.03906793433903633,\
                  -0.8020862156200896,-0.5318811880180765";

/// `geotraj plan` of the move with `extra` flags.
fn plan(extra: &[&'static str]) -> Vec<&'static str> {
    let mut args = vec![
        "plan", "--robot", "rs06l", "--from", FROM, "--to", TO, "--rate", "50",
    ];
    args.extend_from_slice(extra);
    args
}

#[test]
fn an_elbow_flip_is_refused_in_words_and_the_named_remedies_plan_it() {
    let e = fails(&plan(&[]));
    assert!(
        e.starts_with(
            "error: start is elbow up, goal is elbow down: a straight tool line cannot join them \
             without crossing the elbow singularity"
        ),
        "{e}"
    );
    for remedy in ["--metric auto", "--metric joint"] {
        assert!(e.contains(remedy), "{remedy}: {e}");
    }
    // Without the pre-check the solver grinds to a singularity of its own.
    let e = fails(&plan(&["--no-precheck"]));
    assert!(e.contains("singularity at t = "), "{e}");
    assert!(!e.contains("start is elbow up"), "{e}");
    // The remedies.
    let (_, summary) = succeeds(&plan(&["--metric", "auto"]));
    let line = summary
        .lines()
        .find(|l| l.starts_with("metric choice"))
        .unwrap_or_else(|| panic!("no metric choice line: {summary}"));
    assert!(
        line.contains("auto: pose + ") && line.contains("leaves the straight line"),
        "{line}"
    );
    succeeds(&plan(&["--metric", "joint"]));
}
