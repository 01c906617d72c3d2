//! Plan options from Python keyword arguments, by the command line's names
//! ([`geotraj::planner::NamedOptions`]).

use geotraj::planner::NamedOptions;
use pyo3::exceptions::PyTypeError;
use pyo3::prelude::*;
use pyo3::types::PyDict;

/// The option names, as accepted (`lambda_` because `lambda` is a Python keyword; `lambda` is
/// accepted too, through `**{"lambda": ...}`).
pub const OPTION_NAMES: &str = "duration, rate, metric, time_law, integrator, rk4_steps, \
     integration_tolerance, tolerance, method, lambda_, length_scale, all_branches, \
     allow_singular_goal, allow_limit_violations";

fn typed<'py, T: FromPyObjectOwned<'py>>(
    name: &str,
    value: &Bound<'py, PyAny>,
    what: &str,
) -> PyResult<T> {
    value.extract().map_err(|_| {
        let type_name = value
            .get_type()
            .name()
            .map_or_else(|_| "?".to_string(), |n| n.to_string());
        PyTypeError::new_err(format!("{name}: expected {what}, got {type_name}"))
    })
}

/// The options of `kwargs` (the command line's defaults for those not given). Unknown names
/// and values of the wrong type raise `TypeError`.
pub fn named_options(kwargs: Option<&Bound<'_, PyDict>>) -> PyResult<NamedOptions> {
    let mut o = NamedOptions::default();
    let Some(kwargs) = kwargs else {
        return Ok(o);
    };
    for (key, value) in kwargs.iter() {
        let name: String = key.extract()?;
        let number = "a number";
        let text = "a string";
        let flag = "True or False";
        match name.as_str() {
            "duration" => o.duration = typed(&name, &value, number)?,
            "rate" => o.rate = typed(&name, &value, number)?,
            "metric" => o.metric = typed::<Option<String>>(&name, &value, "a string or None")?,
            "time_law" => o.time_law = typed(&name, &value, text)?,
            "integrator" => o.integrator = typed(&name, &value, text)?,
            "rk4_steps" => o.rk4_steps = typed(&name, &value, "a non-negative integer")?,
            "integration_tolerance" => o.integration_tolerance = typed(&name, &value, number)?,
            "tolerance" => o.tolerance = typed(&name, &value, number)?,
            "method" => o.method = typed(&name, &value, text)?,
            "lambda_" | "lambda" => o.lambda = typed(&name, &value, number)?,
            "length_scale" => o.length_scale = typed(&name, &value, number)?,
            "all_branches" => o.all_branches = typed(&name, &value, flag)?,
            "allow_singular_goal" => o.allow_singular_goal = typed(&name, &value, flag)?,
            "allow_limit_violations" => o.allow_limit_violations = typed(&name, &value, flag)?,
            other => {
                return Err(PyTypeError::new_err(format!(
                    "unexpected keyword argument '{other}'; the plan options are {OPTION_NAMES}"
                )))
            }
        }
    }
    Ok(o)
}
