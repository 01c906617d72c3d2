//! `geotraj paper`: the paper's RS06L example, reproduced and checked.

use crate::error::CliError;
use crate::figures::write_paper_figures;
use crate::output::atomic::write_atomically;
use crate::output::trajectory_csv;
use crate::planning::{describe_integrator, planning_error};
use crate::summary::{plan_summary, PlanFacts, SampleStats};
use geotraj::kinematics::forward_kinematics;
use geotraj::metric::{Metric, PoseMetric};
use geotraj::paper::{
    table2_erratum, PrintedPose, DURATION, TABLE2_GOAL, TABLE2_START, TABLE3_GOAL, TABLE3_START,
};
use geotraj::planner::{Endpoint, LimitPolicy, PlanOptions, Planner};
use geotraj::robot::builtin::rs06l;
use geotraj::Robot;
use std::fmt::Write as _;
use std::path::Path;

/// Table 2 recomputed from Table 3 by forward kinematics, beside the printed values, with the
/// entries docs/paper-errata.md lists marked.
pub fn table2(robot: &Robot) -> String {
    let mut s = String::from(
        "Table 2 recomputed from Table 3 (forward kinematics, alpha_5 = -90 deg; p in mm)\n\
         end    entry   printed          recomputed       difference\n",
    );
    for (end, (q, printed)) in [(TABLE3_START, TABLE2_START), (TABLE3_GOAL, TABLE2_GOAL)]
        .iter()
        .enumerate()
    {
        let pose = forward_kinematics(robot, q);
        let r = pose.rotation.matrix();
        let p = pose.translation.vector * 1000.0;
        let PrintedPose { p: pp, n, o, a } = printed;
        let rows: [(&str, [f64; 3], [f64; 3]); 4] = [
            ("p", *pp, [p.x, p.y, p.z]),
            ("n", *n, [r[(0, 0)], r[(1, 0)], r[(2, 0)]]),
            ("o", *o, [r[(0, 1)], r[(1, 1)], r[(2, 1)]]),
            ("a", *a, [r[(0, 2)], r[(1, 2)], r[(2, 2)]]),
        ];
        let label = if end == 0 { "t = 0" } else { "t = 5s" };
        for (name, printed, fk) in rows {
            for k in 0..3 {
                let axis = ["x", "y", "z"][k];
                let mark = table2_erratum(end, name, k)
                    .map(|why| format!("  ERRATUM: {why}"))
                    .unwrap_or_default();
                let _ = writeln!(
                    s,
                    "{label:<6} {name}_{axis}     {:<16} {:<16.9} {:<+12.3e}{mark}",
                    printed[k],
                    fk[k],
                    fk[k] - printed[k]
                );
            }
        }
    }
    s
}

/// Runs the example: prints Table 2, solves the geodesic from Table 3's t = 0 to t = 5 s with the
/// paper's units (L = 1 mm), writes `DIR/trajectory.csv` and the figures, and compares it with
/// the baselines (figures and `DIR/report.html`). Returns the report.
pub fn run(out_dir: &Path) -> Result<String, CliError> {
    let robot = rs06l();
    let options = PlanOptions {
        metric: Some(Metric::pose(PoseMetric::PAPER.length_scale)),
        duration: DURATION,
        ..Default::default()
    };
    let planner = Planner::new(&robot, options);
    let plan = planner
        .plan(TABLE3_START, TABLE3_GOAL)
        .map_err(|e| planning_error(e, planner.options()))?;
    let mut report = table2(&robot);
    report.push('\n');
    report.push_str("Geodesic from Table 3 (t = 0) to Table 3 (t = 5 s), 1 kHz\n");
    report.push_str(&plan_summary(&PlanFacts {
        robot: &robot,
        metric: &plan.metric,
        integrator: describe_integrator(&planner.options().integrator),
        geodesic: &plan.geodesic,
        samples: &SampleStats::of(&robot, &plan.trajectory, false),
        solve_time: plan.solve_time,
        sample_time: plan.sample_time,
        time_law: "uniform".into(),
        optimal: None,
    }));
    let csv = out_dir.join("trajectory.csv");
    write_atomically(&csv, trajectory_csv(&plan.trajectory).as_bytes())?;
    let _ = writeln!(report, "\nwrote {}", csv.display());
    for path in write_paper_figures(&plan.trajectory, out_dir)? {
        let _ = writeln!(report, "wrote {}", path.display());
    }
    report.push('\n');
    let compare_planner = Planner::new(
        &robot,
        PlanOptions {
            limit_policy: LimitPolicy::Report,
            ..planner.options().clone()
        },
    );
    report.push_str(&crate::commands::compare::run(
        &compare_planner,
        &TABLE3_START,
        Endpoint::Joints(TABLE3_GOAL.to_vec()),
        out_dir,
        Some(&out_dir.join("report.html")),
    )?);
    Ok(report)
}
