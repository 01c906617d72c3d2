//! `geotraj.plan_many`: many moves of one robot on every core ([`geotraj::batch::plan_many`]),
//! with the GIL released, interruptible between chunks.

use crate::arrays::matrix_rows;
use crate::errors::{library_error, Error};
use crate::options::named_options;
use crate::plan::PlanData;
use crate::robot::Robot;
use geotraj::batch::{plan_many as library_plan_many, thread_pool, Job};
use geotraj::planner::{Endpoint, Planner};
use pyo3::exceptions::PyValueError;
use pyo3::prelude::*;
use pyo3::types::PyDict;

/// Moves per worker thread between two checks for Ctrl-C.
const MOVES_PER_THREAD_PER_CHUNK: usize = 32;

/// Plans the move from `starts[k]` to `goals[k]` for every k, on `threads` worker threads
/// (default: one per core), with the GIL released. `starts` and `goals` have shape (M, n).
/// Options (keyword only) as `Robot.plan`. Returns a list of M plans, each equal to the one
/// `robot.plan(starts[k], goals[k], **options)` gives. With errors="raise" (default) the first
/// failed move raises its geotraj.Error (the message starts with "move k: "); with
/// errors="return" a failed move's entry is its geotraj.Error instead and the others are still
/// planned. Ctrl-C (KeyboardInterrupt) stops it between chunks of moves.
#[pyfunction]
#[pyo3(signature = (robot, starts, goals, *, threads=None, errors="raise", **options))]
pub fn plan_many(
    py: Python<'_>,
    robot: &Robot,
    starts: &Bound<'_, PyAny>,
    goals: &Bound<'_, PyAny>,
    threads: Option<usize>,
    errors: &str,
    options: Option<&Bound<'_, PyDict>>,
) -> PyResult<Vec<Py<PyAny>>> {
    let raise = match errors {
        "raise" => true,
        "return" => false,
        other => {
            return Err(PyValueError::new_err(format!(
                "errors: expected \"raise\" or \"return\", got {other:?}"
            )))
        }
    };
    if threads == Some(0) {
        return Err(PyValueError::new_err(
            "threads: expected a positive number of threads or None (one per core)",
        ));
    }
    let library_robot = robot.library().clone();
    let n = library_robot.dof();
    let starts = matrix_rows("starts", starts, n)?;
    let goals = matrix_rows("goals", goals, n)?;
    if starts.len() != goals.len() {
        return Err(PyValueError::new_err(format!(
            "starts and goals: expected the same number of rows, got {} and {}",
            starts.len(),
            goals.len()
        )));
    }
    let options = named_options(options)?
        .plan_options(&library_robot)
        .map_err(library_error)?;
    let pool = thread_pool(threads).map_err(library_error)?;
    let planner = Planner::new(&library_robot, options);
    let jobs: Vec<Job> = starts
        .into_iter()
        .zip(goals)
        .map(|(from, to)| Job {
            planner: &planner,
            from: Endpoint::Joints(from),
            to: Endpoint::Joints(to),
        })
        .collect();
    let chunk = pool.current_num_threads().max(1) * MOVES_PER_THREAD_PER_CHUNK;
    let mut out = Vec::with_capacity(jobs.len());
    for (c, chunk_jobs) in jobs.chunks(chunk).enumerate() {
        let results = py.detach(|| {
            pool.install(|| {
                library_plan_many(chunk_jobs, |_, result| {
                    result.map(|plan| PlanData::new(&library_robot, &plan))
                })
            })
        });
        for (i, result) in results.into_iter().enumerate() {
            match result {
                Ok(data) => out.push(Py::new(py, data.into_python(py)?)?.into_any()),
                Err(e) if raise => {
                    let k = c * chunk + i;
                    return Err(Error::new_err(format!("move {k}: {e}")));
                }
                Err(e) => out.push(library_error(e).into_value(py).into_any()),
            }
        }
        py.check_signals()?;
    }
    Ok(out)
}
