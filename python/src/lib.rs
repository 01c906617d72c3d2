//! The `geotraj._geotraj` extension module: the Python face of the geotraj library
//! (`python/geotraj/__init__.py` re-exports it as `geotraj`).
//!
//! Every library error is raised as `geotraj.Error` (a `ValueError`) with the library's message;
//! arguments of the wrong type or shape raise `TypeError` or `ValueError` naming the argument.
//! Planning releases the GIL.

mod arrays;
mod batch;
mod errors;
mod options;
mod plan;
mod robot;

use pyo3::prelude::*;

/// geotraj: geodesic trajectory planning for robot arms.
#[pymodule]
fn _geotraj(m: &Bound<'_, PyModule>) -> PyResult<()> {
    m.add("Error", m.py().get_type::<errors::Error>())?;
    m.add_class::<robot::Robot>()?;
    m.add_class::<plan::Plan>()?;
    m.add_function(wrap_pyfunction!(batch::plan_many, m)?)?;
    m.add_function(wrap_pyfunction!(robot::builtin_robots, m)?)?;
    m.add_function(wrap_pyfunction!(plan::_plan_from_state, m)?)?;
    Ok(())
}
