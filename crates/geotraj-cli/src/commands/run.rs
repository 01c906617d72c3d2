//! `geotraj run PROGRAM.toml`: a motion program (docs/programs.md) as one trajectory, with the
//! move each sample belongs to.

use crate::error::CliError;
use crate::output::atomic::{write_atomically, TrajectoryFormat};
use crate::output::trajectory_csv;
use crate::program_figure::write_program_figure;
use crate::robot_source::{load_robot, ChainSelection};
use geotraj::program::{run_program, Program, ProgramOptions, ProgramRun};
use geotraj::robot::builtin::builtin_robot;
use std::fmt::Write as _;
use std::path::Path;

/// What `run` produced: the CSV for stdout (without `--out`) and the summary.
pub struct RunOutput {
    /// CSV for stdout.
    pub stdout: Option<String>,
    /// The summary.
    pub summary: String,
}

/// Reads, runs and writes the program at `path`: `out` (CSV or JSON by its extension) written
/// atomically only when the whole program succeeded, then the figure at `plot` (a file stem)
/// and the HTML report at `report`.
pub fn run(
    path: &Path,
    out: Option<&Path>,
    rate: f64,
    plot: Option<&Path>,
    report: Option<&Path>,
) -> Result<RunOutput, CliError> {
    let format = out.map(|p| TrajectoryFormat::of("--out", p)).transpose()?;
    let text = std::fs::read_to_string(path).map_err(|source| CliError::Io {
        action: "cannot read",
        path: path.to_path_buf(),
        source,
    })?;
    let program = Program::from_toml(&text)?;
    let robot = program_robot(path, &program)?;
    let options = ProgramOptions {
        rate,
        ..Default::default()
    };
    let result = run_program(&robot, &program, &options)?;
    let summary = summary(&robot, &result);
    let stdout = match (out, format) {
        (Some(p), Some(TrajectoryFormat::Json)) => {
            write_atomically(p, program_json(&result).as_bytes())?;
            None
        }
        (Some(p), _) => {
            write_atomically(p, program_csv(&result).as_bytes())?;
            None
        }
        (None, _) => Some(program_csv(&result)),
    };
    let mut summary = summary;
    if let Some(stem) = plot {
        let (svg, png) = write_program_figure(&result, stem)?;
        let _ = writeln!(summary, "figure: {} and {}", svg.display(), png.display());
    }
    if let Some(p) = report {
        crate::report::write_program_report(p, &robot, &result, &summary)?;
        let _ = writeln!(summary, "report: {}", p.display());
    }
    Ok(RunOutput { stdout, summary })
}

/// The program's robot: a built-in name, or a file relative to the program's directory.
fn program_robot(path: &Path, program: &Program) -> Result<geotraj::Robot, CliError> {
    let spec = program.robot.as_deref().ok_or_else(|| {
        CliError::argument(
            "robot",
            format!(
                "{}: the program names no robot: add robot = \"rs06l\" (a built-in name, a TOML \
                 robot file or a URDF)",
                path.display()
            ),
        )
    })?;
    let chain = ChainSelection {
        base: program.base.clone(),
        tip: program.tip.clone(),
    };
    if builtin_robot(spec).is_some() {
        return load_robot(spec, &chain);
    }
    let relative = path.parent().map(|d| d.join(spec));
    match relative {
        Some(file) if Path::new(spec).is_relative() && file.exists() => {
            load_robot(&file.to_string_lossy(), &chain)
        }
        _ => load_robot(spec, &chain),
    }
}

/// The trajectory CSV with a last column `move`: the 1-based index of the move of each sample,
/// `-1` inside a blend.
pub fn program_csv(run: &ProgramRun) -> String {
    let csv = trajectory_csv(&run.trajectory);
    let mut out = String::with_capacity(csv.len() + 4 * run.sample_moves.len() + 8);
    let mut lines = csv.lines();
    if let Some(header) = lines.next() {
        out.push_str(header);
        out.push_str(",move\n");
    }
    for (line, m) in lines.zip(&run.sample_moves) {
        let _ = writeln!(out, "{line},{m}");
    }
    out
}

/// The trajectory JSON with a `move` field in every point (as in [`program_csv`]).
pub fn program_json(run: &ProgramRun) -> String {
    let mut text = Vec::new();
    geotraj::trajectory::write_json(&run.trajectory, &mut text)
        .expect("writing to memory does not fail");
    let mut value: serde_json::Value =
        serde_json::from_slice(&text).expect("the trajectory writer writes JSON");
    if let Some(points) = value.get_mut("points").and_then(|p| p.as_array_mut()) {
        for (point, m) in points.iter_mut().zip(&run.sample_moves) {
            if let Some(obj) = point.as_object_mut() {
                obj.insert("move".to_string(), serde_json::Value::from(*m));
            }
        }
    }
    serde_json::to_string_pretty(&value).expect("plain data serializes")
}

/// Moves, blends, stops and the duration, one line each.
fn summary(robot: &geotraj::Robot, run: &ProgramRun) -> String {
    let mut s = String::new();
    let _ = writeln!(
        s,
        "program: {} moves on {}, {} blends, {} stops; duration {:.4} s, {} samples",
        run.moves.len(),
        robot.name(),
        run.blends.len(),
        run.stops.len(),
        run.trajectory.duration,
        run.trajectory.samples.len()
    );
    for (k, m) in run.moves.iter().enumerate() {
        let [x, y, z] = m.corner;
        let _ = writeln!(
            s,
            "move {:>2} {:<5} to ({x:.4}, {y:.4}, {z:.4}) m{}",
            k + 1,
            format!("{:?}", m.kind).to_lowercase(),
            if m.blend > 0.0 {
                format!(", blend {} m", m.blend)
            } else {
                ", stop".to_string()
            }
        );
    }
    for b in &run.blends {
        let _ = writeln!(
            s,
            "blend after move {}: t = {:.4} .. {:.4} s",
            b.after, b.t_enter, b.t_leave
        );
    }
    s
}
