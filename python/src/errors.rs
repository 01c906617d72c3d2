//! `geotraj.Error`, the exception of every library error.

use pyo3::create_exception;
use pyo3::exceptions::PyValueError;
use pyo3::PyErr;

create_exception!(
    geotraj,
    Error,
    PyValueError,
    "A planning, kinematics, dynamics or robot-model error of the geotraj library; its message is the library's (the command line prints the same)."
);

/// `error` as a `geotraj.Error` with its message.
pub fn library_error(error: impl std::fmt::Display) -> PyErr {
    Error::new_err(error.to_string())
}
