//! `--report FILE.html`: one self-contained HTML page with the arm moving in 3D (three.js),
//! interactive charts (uPlot) sharing its time cursor, and the summary table.
//!
//! The page is `assets/report.html` with its placeholders replaced: the vendored scripts and
//! styles (`assets/vendor/`, pinned versions, see its README) and the data object of
//! [`data::ReportData`] as JSON. Nothing is fetched when the page opens.

pub mod data;

use crate::commands::compare::Comparison;
use crate::error::CliError;
use data::{method_data, robot_info_with_visuals, ReportData};
use geotraj::planner::{LimitPolicy, Plan, Planner};
use geotraj::Robot;
use std::path::Path;

pub use data::MethodInput;

const TEMPLATE: &str = include_str!("../../assets/report.html");
const REPORT_JS: &str = include_str!("../../assets/report.js");
const REPORT_CSS: &str = include_str!("../../assets/report.css");
const THREE_JS: &str = include_str!("../../assets/vendor/three-0.187.0.min.js");
const UPLOT_JS: &str = include_str!("../../assets/vendor/uPlot-1.6.32.iife.min.js");
const UPLOT_CSS: &str = include_str!("../../assets/vendor/uPlot-1.6.32.min.css");

/// What a report shows besides the trajectories.
pub struct ReportInput<'a> {
    /// Page title ("geotraj plan", "geotraj compare", ...).
    pub title: String,
    /// The robot.
    pub robot: &'a Robot,
    /// The metric's description.
    pub metric: String,
    /// How joint limits were treated.
    pub limits: String,
    /// The summary text printed by the command.
    pub summary: String,
    /// The methods, the geodesic first.
    pub methods: Vec<MethodInput<'a>>,
}

/// The data object of `input`.
pub fn report_data(input: &ReportInput) -> ReportData {
    let methods: Vec<_> = input
        .methods
        .iter()
        .enumerate()
        .map(|(i, m)| method_data(input.robot, i, m))
        .collect();
    let duration = input
        .methods
        .iter()
        .filter_map(|m| m.trajectory.as_ref().ok())
        .map(|t| t.duration)
        .fold(0.0, f64::max);
    ReportData {
        title: input.title.clone(),
        robot: robot_info_with_visuals(input.robot, &input.methods),
        metric: input.metric.clone(),
        limits: input.limits.clone(),
        summary: input.summary.clone(),
        duration,
        methods,
    }
}

/// Script or style text safe inside its HTML element: no `</`, which could close it. In
/// JavaScript strings, template literals and regular expressions `<\/` reads as `</`.
fn script_safe(text: &str) -> String {
    text.replace("</", "<\\/")
}

/// JSON safe inside an HTML `<script>` element: every `<` (only ever inside a JSON string)
/// written as the escape `\u003c`, which parses back to `<`.
fn json_safe(json: &str) -> String {
    json.replace('<', "\\u003c")
}

/// Escapes `&`, `<`, `>` and `"` for HTML text.
fn html_escape(text: &str) -> String {
    text.replace('&', "&amp;")
        .replace('<', "&lt;")
        .replace('>', "&gt;")
        .replace('"', "&quot;")
}

/// The page: the template with the scripts, styles and data filled in.
pub fn report_html(input: &ReportInput) -> String {
    let data = report_data(input);
    let json = serde_json::to_string(&data).expect("the report data serializes");
    // Each placeholder is replaced once, in this order, so text filled in earlier (the data
    // or a vendored script) is never searched for a later placeholder.
    let mut parts = vec![TEMPLATE.to_string()];
    for (key, value) in [
        ("{{TITLE}}", html_escape(&input.title)),
        ("{{UPLOT_CSS}}", script_safe(UPLOT_CSS)),
        ("{{REPORT_CSS}}", script_safe(REPORT_CSS)),
        ("{{THREE_JS}}", script_safe(THREE_JS)),
        ("{{UPLOT_JS}}", script_safe(UPLOT_JS)),
        ("{{DATA_JSON}}", json_safe(&json)),
        ("{{REPORT_JS}}", script_safe(REPORT_JS)),
    ] {
        let last = parts.pop().expect("the template's tail");
        let (before, after) = last
            .split_once(key)
            .expect("the template has each placeholder once, in order");
        parts.push(before.to_string());
        parts.push(value);
        parts.push(after.to_string());
    }
    parts.concat()
}

/// Writes the report to `path` atomically ([`crate::output::atomic::write_atomically`]), so a
/// reader never sees half a page.
pub fn write_report(path: &Path, input: &ReportInput) -> Result<(), CliError> {
    if path.file_name().is_none() {
        return Err(CliError::argument(
            "--report",
            "give a file name, not a directory",
        ));
    }
    crate::output::atomic::write_atomically(path, report_html(input).as_bytes())
}

/// How `planner` treats joint limits, in words.
fn limit_policy(planner: &Planner) -> String {
    match planner.options().limit_policy {
        LimitPolicy::Enforce => "position and velocity limits enforced: a violation is an error",
        LimitPolicy::Report => "limits checked along the path and reported, not enforced",
    }
    .to_string()
}

/// Writes the report of one plan (`geotraj plan --report`), with the first limit violation
/// when limits are only reported.
pub fn write_plan_report(
    path: &Path,
    planner: &Planner,
    plan: &Plan,
    summary: &str,
) -> Result<(), CliError> {
    write_report(
        path,
        &ReportInput {
            title: format!("geotraj plan: {}", planner.robot().name()),
            robot: planner.robot(),
            metric: plan.metric.to_string(),
            limits: match &plan.limit_violation {
                Some(e) => format!("{}; {e}", limit_policy(planner)),
                None => limit_policy(planner),
            },
            summary: summary.to_string(),
            methods: vec![MethodInput {
                name: "geodesic",
                trajectory: Ok(&plan.trajectory),
            }],
        },
    )
}

/// Writes the report of a comparison (`geotraj compare --report`, `geotraj paper`): every
/// method's arm and tool path, the geodesic first.
pub fn write_comparison_report(
    path: &Path,
    planner: &Planner,
    comparison: &Comparison,
    summary: &str,
) -> Result<(), CliError> {
    write_report(
        path,
        &ReportInput {
            title: format!("geotraj compare: {}", planner.robot().name()),
            robot: planner.robot(),
            metric: comparison.metric.clone(),
            limits: limit_policy(planner),
            summary: summary.to_string(),
            methods: comparison
                .methods
                .iter()
                .map(|m| MethodInput {
                    name: m.name,
                    trajectory: m.trajectory.as_ref().map_err(|e| e.to_string()),
                })
                .collect(),
        },
    )
}

/// Writes the report of a motion program (`geotraj run --report`): the arm along the whole
/// program, one trajectory whose charts run over every move and blend.
pub fn write_program_report(
    path: &Path,
    robot: &Robot,
    run: &geotraj::program::ProgramRun,
    summary: &str,
) -> Result<(), CliError> {
    write_report(
        path,
        &ReportInput {
            title: format!("geotraj run: {}", robot.name()),
            robot,
            metric: "per move: pose (line), joint (joint move), the circle (arc)".to_string(),
            limits: "every limit checked at every sample".to_string(),
            summary: summary.to_string(),
            methods: vec![MethodInput {
                name: "program",
                trajectory: Ok(&run.trajectory),
            }],
        },
    )
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn script_safe_text_cannot_close_its_element() {
        let s = script_safe("a</script>b");
        assert!(!s.contains("</"));
        assert_eq!(s, "a<\\/script>b");
        let json = json_safe(r#"{"a":"</script><!--"}"#);
        assert!(!json.contains('<'));
        let back: serde_json::Value = serde_json::from_str(&json).unwrap();
        assert_eq!(back["a"], "</script><!--");
    }

    #[test]
    fn the_template_has_each_placeholder_once() {
        for key in [
            "{{TITLE}}",
            "{{UPLOT_CSS}}",
            "{{REPORT_CSS}}",
            "{{THREE_JS}}",
            "{{UPLOT_JS}}",
            "{{DATA_JSON}}",
            "{{REPORT_JS}}",
        ] {
            assert_eq!(TEMPLATE.matches(key).count(), 1, "{key}");
        }
    }
}
