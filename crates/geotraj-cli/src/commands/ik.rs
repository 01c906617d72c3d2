//! `geotraj ik`: every inverse-kinematics solution of a tool pose, its branch and its forward
//! kinematics residual.

use crate::error::CliError;
use geotraj::goal::{goal_candidates, pose_distance, GoalOptions};
use geotraj::ik::{
    analytic_ik, turn_equivalence_classes, AnalyticIkOptions, IkSolution, Singularities,
    SphericalWristArm,
};
use geotraj::kinematics::forward_kinematics;
use geotraj::Robot;
use nalgebra::IsometryMatrix3;
use std::fmt::Write as _;

fn singular_text(s: &Singularities) -> String {
    let mut kinds = Vec::new();
    if s.wrist {
        kinds.push("wrist");
    }
    if s.elbow {
        kinds.push("elbow");
    }
    if s.shoulder {
        kinds.push("shoulder");
    }
    if kinds.is_empty() {
        "-".into()
    } else {
        kinds.join("+")
    }
}

/// Joint values in full precision: the shortest form that reads back to the same `f64`.
fn joints_text(q: &[f64]) -> String {
    q.iter()
        .map(|v| format!("{}", v + 0.0))
        .collect::<Vec<_>>()
        .join(",")
}

fn residual(robot: &Robot, q: &[f64], pose: &IsometryMatrix3<f64>) -> (f64, f64) {
    pose_distance(&forward_kinematics(robot, q), pose)
}

/// One solution as listed.
struct Row {
    q: Vec<f64>,
    /// Branch or seed.
    label: String,
    /// `None` inside the limits, else the joints outside them.
    outside: Option<Vec<String>>,
    singular: Option<String>,
    residual: (f64, f64),
}

/// The solutions of `pose`, and the table's title.
fn solutions(
    robot: &Robot,
    pose: &IsometryMatrix3<f64>,
    seed: &[f64],
) -> Result<(&'static str, String, Vec<Row>), CliError> {
    match SphericalWristArm::new(robot, &AnalyticIkOptions::default()) {
        Ok(arm) => {
            let result = analytic_ik(&arm, pose).map_err(geotraj::Error::from)?;
            result.within_limits().map_err(geotraj::Error::from)?;
            let title = format!(
                "analytic inverse kinematics ({} spherical wrist): {} solutions, {} inside the limits",
                robot.name(),
                result.solutions.len(),
                result.solutions.iter().filter(|s| s.within_limits).count()
            );
            let rows = result
                .solutions
                .iter()
                .map(|s| {
                    let IkSolution {
                        q,
                        branch,
                        singularities,
                        within_limits,
                    } = s;
                    let outside = (!within_limits).then(|| {
                        result
                            .violations
                            .iter()
                            .filter(|v| v.branch == *branch)
                            .map(|v| format!("joint {} ({})", v.joint, v.name))
                            .collect()
                    });
                    Row {
                        q: q.to_vec(),
                        label: branch.to_string(),
                        outside,
                        singular: Some(singular_text(singularities)),
                        residual: residual(robot, q, pose),
                    }
                })
                .collect();
            Ok(("analytic", title, rows))
        }
        Err(why) => {
            let options = GoalOptions::default();
            let candidates = goal_candidates(robot, seed, pose, &options)?;
            let title = format!(
                "numerical inverse kinematics (damped least squares; no analytic solver: {why}): \
                 {} solutions from {} seeds",
                candidates.len(),
                options.numerical_seeds
            );
            let rows = candidates
                .iter()
                .map(|c| Row {
                    q: c.q.to_vec(),
                    label: c.label.to_string(),
                    outside: None,
                    singular: None,
                    residual: residual(robot, &c.q, pose),
                })
                .collect();
            Ok(("numerical", title, rows))
        }
    }
}

/// The table of solutions, or with `json` the same as JSON. Analytic (every branch and `2 pi`
/// equivalent, those outside the limits flagged with the joint) for a spherical-wrist arm;
/// otherwise numerical solutions from `seed` and fixed seeds. Solutions that differ only by
/// whole turns of revolute joints are listed once, each followed by its `2 pi` equivalents
/// inside the limits. Joint values are printed in full precision. Errors: out of reach (how
/// far), every solution outside the limits (which joint), numerical non-convergence.
pub fn run(
    robot: &Robot,
    pose: &IsometryMatrix3<f64>,
    seed: &[f64],
    json: bool,
) -> Result<String, CliError> {
    let (solver, title, rows) = solutions(robot, pose, seed)?;
    let qs: Vec<&[f64]> = rows.iter().map(|r| r.q.as_slice()).collect();
    let classes = turn_equivalence_classes(robot, &qs);
    if json {
        let solutions: Vec<serde_json::Value> = classes
            .iter()
            .map(|class| {
                let r = &rows[class[0]];
                serde_json::json!({
                    "q": r.q.iter().map(|x| x + 0.0).collect::<Vec<_>>(),
                    "label": r.label,
                    "within_limits": r.outside.is_none(),
                    "outside_limits": r.outside.clone().unwrap_or_default(),
                    "singularities": r.singular,
                    "position_residual": r.residual.0,
                    "angle_residual": r.residual.1,
                    "turn_equivalents": class[1..]
                        .iter()
                        .filter(|&&k| rows[k].outside.is_none())
                        .map(|&k| rows[k].q.iter().map(|x| x + 0.0).collect::<Vec<_>>())
                        .collect::<Vec<_>>(),
                })
            })
            .collect();
        let value = serde_json::json!({ "solver": solver, "solutions": solutions });
        return Ok(serde_json::to_string_pretty(&value).expect("plain data serializes") + "\n");
    }
    let mut out = String::new();
    let _ = writeln!(
        out,
        "{title}; {} distinct up to whole turns of revolute joints",
        classes.len()
    );
    let analytic = solver == "analytic";
    if analytic {
        let _ = writeln!(
            out,
            "#   branch                                    limits  singular  residual (m, rad)     q (rad)"
        );
    } else {
        let _ = writeln!(
            out,
            "#   found from                   residual (m, rad)     q (rad)"
        );
    }
    for (k, class) in classes.iter().enumerate() {
        let r = &rows[class[0]];
        let (dp, dr) = r.residual;
        if analytic {
            let limits = match &r.outside {
                None => "inside".to_string(),
                Some(joints) => format!("OUTSIDE: {}", joints.join(", ")),
            };
            let _ = writeln!(
                out,
                "{:<3} {:<41} {:<7} {:<9} {dp:.1e} {dr:.1e}      {}",
                k + 1,
                r.label,
                limits,
                r.singular.as_deref().unwrap_or("-"),
                joints_text(&r.q)
            );
        } else {
            let _ = writeln!(
                out,
                "{:<3} {:<28} {dp:.1e} {dr:.1e}      {}",
                k + 1,
                r.label,
                joints_text(&r.q)
            );
        }
        for &e in &class[1..] {
            if rows[e].outside.is_none() {
                let _ = writeln!(
                    out,
                    "    = {} + whole turns (2 pi equivalent inside the limits): {}",
                    k + 1,
                    joints_text(&rows[e].q)
                );
            }
        }
    }
    Ok(out)
}
