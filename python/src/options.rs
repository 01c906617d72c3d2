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
     allow_singular_goal, allow_limit_violations, max_solve_time, max_velocity, max_acceleration, \
     max_jerk, max_torque, max_tool_speed, max_tool_angular_speed, max_tool_acceleration, \
     velocity_scaling, acceleration_scaling";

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

/// One number for every joint or a sequence of one per joint (the `--max-*` flags' forms).
fn joint_values(name: &str, value: &Bound<'_, PyAny>) -> PyResult<Option<Vec<f64>>> {
    if value.is_none() {
        return Ok(None);
    }
    if let Ok(x) = value.extract::<f64>() {
        return Ok(Some(vec![x]));
    }
    typed::<Vec<f64>>(name, value, "a number or a sequence of numbers").map(Some)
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
            "max_solve_time" => o.max_solve_time = typed(&name, &value, number)?,
            "max_velocity" => o.max_velocity = joint_values(&name, &value)?,
            "max_acceleration" => o.max_acceleration = joint_values(&name, &value)?,
            "max_jerk" => o.max_jerk = joint_values(&name, &value)?,
            "max_torque" => o.max_torque = joint_values(&name, &value)?,
            "max_tool_speed" => o.max_tool_speed = typed(&name, &value, "a number or None")?,
            "max_tool_angular_speed" => {
                o.max_tool_angular_speed = typed(&name, &value, "a number or None")?
            }
            "max_tool_acceleration" => {
                o.max_tool_acceleration = typed(&name, &value, "a number or None")?
            }
            "velocity_scaling" => o.velocity_scaling = typed(&name, &value, number)?,
            "acceleration_scaling" => o.acceleration_scaling = typed(&name, &value, number)?,
            other => {
                return Err(PyTypeError::new_err(format!(
                    "unexpected keyword argument '{other}'; the plan options are {OPTION_NAMES}"
                )))
            }
        }
    }
    Ok(o)
}
