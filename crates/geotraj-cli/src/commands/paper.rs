//! `geotraj paper`: the paper's RS06L example, reproduced and checked.

use crate::commands::plan::write_file;
use crate::error::CliError;
use crate::figures::write_paper_figures;
use crate::output::trajectory_csv;
use crate::planning::{describe_integrator, plan, PlanRequest};
use crate::summary::{plan_summary, PlanFacts};
use geotraj::geodesic::BoundaryValueMethod;
use geotraj::geodesic::Integrator;
use geotraj::kinematics::forward_kinematics;
use geotraj::metric::{Metric, PoseMetric};
use geotraj::paper::{
    table2_erratum, PrintedPose, DURATION, TABLE2_GOAL, TABLE2_START, TABLE3_GOAL, TABLE3_START,
};
use geotraj::robot::builtin::rs06l;
use geotraj::trajectory::SamplingOptions;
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
/// paper's units (L = 1 mm), writes `DIR/trajectory.csv` and the figures. Returns the report.
pub fn run(out_dir: &Path) -> Result<String, CliError> {
    let robot = rs06l();
    let metric = Metric::pose(PoseMetric::PAPER.length_scale);
    let integrator = Integrator::default();
    let req = PlanRequest {
        robot: &robot,
        metric: &metric,
        start: &TABLE3_START,
        goal: &TABLE3_GOAL,
        sampling: SamplingOptions::uniform(DURATION, 1000.0),
        integrator,
        tolerance: 1e-10,
        method: BoundaryValueMethod::Auto,
    };
    let planned = plan(&req)?;
    let mut report = table2(&robot);
    report.push('\n');
    report.push_str("Geodesic from Table 3 (t = 0) to Table 3 (t = 5 s), 1 kHz\n");
    report.push_str(&plan_summary(&PlanFacts {
        robot: &robot,
        metric: &metric,
        integrator: describe_integrator(&integrator),
        geodesic: &planned.geodesic,
        trajectory: &planned.trajectory,
        solve_time: planned.solve_time,
        sample_time: planned.sample_time,
        time_law: "uniform".into(),
    }));
    let csv = out_dir.join("trajectory.csv");
    write_file(&csv, &trajectory_csv(&planned.trajectory))?;
    let _ = writeln!(report, "\nwrote {}", csv.display());
    for path in write_paper_figures(&planned.trajectory, out_dir)? {
        let _ = writeln!(report, "wrote {}", path.display());
    }
    report.push('\n');
    report.push_str(&crate::commands::compare::run(
        &crate::commands::compare::CompareRequest {
            robot: &robot,
            metric: &metric,
            start: &TABLE3_START,
            goal: crate::commands::compare::CompareGoal::Joints(TABLE3_GOAL.to_vec()),
            duration: DURATION,
            rate: 1000.0,
            integrator,
            tolerance: 1e-10,
            lambda: 1e-3,
        },
        out_dir,
    )?);
    Ok(report)
}
