//! The figure of a motion program: the tool path in the three coordinate projections (x-y,
//! x-z, y-z), with the waypoints (start and targets, joined in order) and every blend sphere
//! (its circle of radius `rho` about the corner in each projection).

use crate::error::CliError;
use crate::plot::{write_figure, Figure, Panel, Series};
use geotraj::program::ProgramRun;
use std::path::{Path, PathBuf};

/// Points on each sphere's outline.
const CIRCLE_POINTS: usize = 65;

/// Writes `stem.svg` and `stem.png`; returns the two paths.
pub fn write_program_figure(run: &ProgramRun, stem: &Path) -> Result<(PathBuf, PathBuf), CliError> {
    let path: Vec<[f64; 3]> = run
        .trajectory
        .samples
        .iter()
        .map(|s| s.tool.position.into())
        .collect();
    let waypoints: Vec<[f64; 3]> = std::iter::once(run.start_position)
        .chain(run.moves.iter().map(|m| m.corner))
        .collect();
    let projections = [(0, 1, "x-y"), (0, 2, "x-z"), (1, 2, "y-z")];
    let names = ["x (m)", "y (m)", "z (m)"];
    let panels = projections
        .iter()
        .map(|&(a, b, title)| {
            let take =
                |points: &[[f64; 3]], k: usize| points.iter().map(|p| p[k]).collect::<Vec<_>>();
            let mut series = vec![
                Series::new("tool path", take(&path, a), take(&path, b)),
                Series::new("waypoints", take(&waypoints, a), take(&waypoints, b)),
            ];
            for blend in &run.blends {
                let (x, y): (Vec<f64>, Vec<f64>) = (0..CIRCLE_POINTS)
                    .map(|i| {
                        let phi = std::f64::consts::TAU * i as f64 / (CIRCLE_POINTS - 1) as f64;
                        (
                            blend.corner[a] + blend.radius * phi.cos(),
                            blend.corner[b] + blend.radius * phi.sin(),
                        )
                    })
                    .unzip();
                series.push(Series::new(
                    format!("blend after move {}", blend.after),
                    x,
                    y,
                ));
            }
            Panel {
                title: format!("tool path, {title} projection"),
                x_label: names[a].into(),
                y_label: names[b].into(),
                series,
            }
        })
        .collect();
    let figure = Figure {
        title: format!(
            "motion program: {} moves, {} blends, {:.3} s",
            run.moves.len(),
            run.blends.len(),
            run.trajectory.duration
        ),
        columns: 3,
        panels,
    };
    write_figure(&figure, stem).map_err(|e| CliError::Plot(e.to_string()))
}
