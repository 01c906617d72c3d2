//! Inputs from Python (lists or numpy arrays of any real dtype) as `f64` values, with errors
//! naming the argument; outputs as `float64` numpy arrays.

use numpy::ndarray::{Array1, Array2, Array3};
use numpy::{AllowTypeChange, IntoPyArray, PyArray1, PyArray2, PyArray3, PyArrayLikeDyn};
use pyo3::exceptions::{PyTypeError, PyValueError};
use pyo3::prelude::*;

/// `value` as an `f64` array of any dimension (numpy's `asarray(value, dtype=float64)`), or a
/// `TypeError` naming `name`.
fn real_array<'py>(
    name: &str,
    value: &Bound<'py, PyAny>,
) -> PyResult<PyArrayLikeDyn<'py, f64, AllowTypeChange>> {
    value.extract().map_err(|e: PyErr| {
        let type_name = value
            .get_type()
            .name()
            .map_or_else(|_| "?".to_string(), |n| n.to_string());
        PyTypeError::new_err(format!(
            "{name}: expected a sequence of numbers or a numpy array of real numbers, got \
             {type_name} ({})",
            e.value(value.py())
        ))
    })
}

/// The shape of `a` as Python prints it.
fn shape_text(shape: &[usize]) -> String {
    match shape {
        [n] => format!("({n},)"),
        _ => format!(
            "({})",
            shape
                .iter()
                .map(|n| n.to_string())
                .collect::<Vec<_>>()
                .join(", ")
        ),
    }
}

/// A 1-D input of any length.
pub fn vector(name: &str, value: &Bound<'_, PyAny>) -> PyResult<Vec<f64>> {
    let a = real_array(name, value)?;
    let view = a.as_array();
    if view.ndim() != 1 {
        return Err(PyValueError::new_err(format!(
            "{name}: expected a 1-D sequence of numbers, got shape {}",
            shape_text(view.shape())
        )));
    }
    Ok(view.iter().copied().collect())
}

/// A 1-D input of exactly `len` values (`what` says what they are).
pub fn vector_of(
    name: &str,
    value: &Bound<'_, PyAny>,
    len: usize,
    what: &str,
) -> PyResult<Vec<f64>> {
    let v = vector(name, value)?;
    if v.len() != len {
        return Err(PyValueError::new_err(format!(
            "{name}: expected {len} values ({what}), got {}",
            v.len()
        )));
    }
    Ok(v)
}

/// A 2-D input of shape `(rows, cols)` with `cols` given, as rows.
pub fn matrix_rows(name: &str, value: &Bound<'_, PyAny>, cols: usize) -> PyResult<Vec<Vec<f64>>> {
    let a = real_array(name, value)?;
    let view = a.as_array();
    if view.ndim() != 2 || view.shape()[1] != cols {
        return Err(PyValueError::new_err(format!(
            "{name}: expected shape (M, {cols}), got shape {}",
            shape_text(view.shape())
        )));
    }
    Ok(view
        .outer_iter()
        .map(|row| row.iter().copied().collect())
        .collect())
}

/// A new `(n,)` float64 array.
pub fn array1<'py>(py: Python<'py>, values: Vec<f64>) -> Bound<'py, PyArray1<f64>> {
    Array1::from(values).into_pyarray(py)
}

/// A new `(rows, cols)` float64 array from row-major `values`.
pub fn array2<'py>(
    py: Python<'py>,
    rows: usize,
    cols: usize,
    values: Vec<f64>,
) -> Bound<'py, PyArray2<f64>> {
    Array2::from_shape_vec((rows, cols), values)
        .expect("the caller passes rows * cols values")
        .into_pyarray(py)
}

/// A new `(n, 3, 3)` float64 array from row-major `values`.
pub fn array3<'py>(py: Python<'py>, n: usize, values: Vec<f64>) -> Bound<'py, PyArray3<f64>> {
    Array3::from_shape_vec((n, 3, 3), values)
        .expect("the caller passes 9 n values")
        .into_pyarray(py)
}
