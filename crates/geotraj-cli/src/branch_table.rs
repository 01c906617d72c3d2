//! The branch selection of a pose end, as the summary prints it.

use geotraj::goal::{BranchOutcome, MetricUsed, PoseGoalPlan};
use std::fmt::Write as _;

fn metric_name(plan: &PoseGoalPlan, used: MetricUsed) -> String {
    match used {
        MetricUsed::Given => "given".into(),
        MetricUsed::Regularized => {
            format!("regularized ({})", plan.metric_of(used))
        }
    }
}

/// One line on the choice, and with `table` the table of every branch: bound, metric, outcome,
/// length in the comparison metric, peak joint speed for `duration` s (uniform law).
pub fn branch_report(plan: &PoseGoalPlan, duration: f64, table: bool) -> String {
    let mut s = String::new();
    let solved = plan
        .branches
        .iter()
        .filter(|b| b.solved().is_some())
        .count();
    let skipped = plan
        .branches
        .iter()
        .filter(|b| matches!(b.outcome, BranchOutcome::Skipped))
        .count();
    let chosen = plan.chosen();
    let _ = writeln!(
        s,
        "goal branch         {} (shortest of {} inverse-kinematics solutions: {solved} solved, {} \
         failed, {skipped} skipped because their length bound exceeds a solved length); q = {:?}",
        chosen.candidate.label,
        plan.branches.len(),
        plan.branches.len() - solved - skipped,
        chosen.candidate.q
    );
    let _ = writeln!(
        s,
        "branch comparison   lengths in the {} metric{}",
        metric_name(plan, plan.comparison),
        if plan.comparison == MetricUsed::Regularized {
            " (some branches needed it; every solved path re-measured in it)"
        } else {
            ""
        }
    );
    if !table {
        return s;
    }
    let _ = writeln!(
        s,
        "  #  branch                                    bound          outcome  metric        length          peak speed (rad/s)"
    );
    for (k, b) in plan.branches.iter().enumerate() {
        let bound = match plan.comparison {
            MetricUsed::Regularized => b.bound_regularized.unwrap_or(b.bound_given),
            MetricUsed::Given => b.bound_given,
        };
        let mark = if k == plan.chosen { "*" } else { " " };
        let line = match &b.outcome {
            BranchOutcome::Solved(r) => format!(
                "solved   {:<13} {:<15.9e} {:.6}",
                match r.metric {
                    MetricUsed::Given => "given",
                    MetricUsed::Regularized => "regularized",
                },
                r.length,
                r.peak_joint_speed(duration)
            ),
            BranchOutcome::Failed { error, .. } => format!("FAILED   {error}"),
            BranchOutcome::Skipped => "skipped  (bound >= a solved length)".to_string(),
        };
        let _ = writeln!(
            s,
            "{mark}{:>2}  {:<41} {bound:<14.9e} {line}",
            k + 1,
            b.candidate.label.to_string()
        );
    }
    s
}
