//! Flag values into the library's planner options, and the library's errors in command-line
//! terms.

use crate::error::CliError;
use geotraj::geodesic::{BoundaryValueMethod, Dopri5Options, Integrator};
use geotraj::planner::PlanOptions;
use geotraj::time_law::TimeLaw;

/// The method named on the command line.
pub fn method_named(name: &str) -> Result<BoundaryValueMethod, CliError> {
    match name {
        "auto" => Ok(BoundaryValueMethod::Auto),
        "shooting" => Ok(BoundaryValueMethod::Shooting),
        "collocation" => Ok(BoundaryValueMethod::Collocation),
        other => Err(CliError::argument(
            "--method",
            format!("unknown method '{other}' (auto, shooting or collocation)"),
        )),
    }
}

/// The integrator named on the command line.
pub fn integrator_named(
    name: &str,
    rk4_steps: usize,
    tolerance: f64,
) -> Result<Integrator, CliError> {
    match name {
        "dopri5" => Ok(Integrator::Dopri5(Dopri5Options {
            rtol: tolerance,
            atol: tolerance,
            ..Default::default()
        })),
        "rk4" => Ok(Integrator::Rk4 { steps: rk4_steps }),
        other => Err(CliError::argument(
            "--integrator",
            format!("unknown integrator {other:?}; use rk4 or dopri5"),
        )),
    }
}

/// A description of an integrator for the summary.
pub fn describe_integrator(integrator: &Integrator) -> String {
    match integrator {
        Integrator::Rk4 { steps } => format!("rk4, {steps} fixed steps"),
        Integrator::Dopri5(o) => format!("dopri5, rtol = atol = {:e}", o.rtol),
    }
}

/// The time law named on the command line.
pub fn time_law_named(name: &str) -> Result<TimeLaw, CliError> {
    match name {
        "uniform" => Ok(TimeLaw::Uniform),
        "quintic" => Ok(TimeLaw::Quintic),
        "septic" => Ok(TimeLaw::Septic),
        "optimal" => Ok(TimeLaw::Optimal),
        other => Err(CliError::argument(
            "--time-law",
            format!("unknown time law {other:?}; use uniform, quintic, septic or optimal"),
        )),
    }
}

/// A planner error in command-line terms: a singularity gets its time on the move, a pose-only
/// metric on a redundant arm the flag that fixes it.
pub fn planning_error(error: geotraj::Error, options: &PlanOptions) -> CliError {
    match error {
        geotraj::Error::Singularity { s, .. } if options.time_law != TimeLaw::Optimal => {
            CliError::Singularity {
                t: options.time_law.time_at(s, options.duration),
                source: error,
            }
        }
        geotraj::Error::RankDeficientMetric { .. } => CliError::Hinted {
            source: error,
            hint: "use --metric pose+joint (the default for robots with more than 6 joints)",
        },
        other => other.into(),
    }
}

/// The metric of `--metric TEXT` (see [`geotraj::metric::parse_metric`]).
pub fn metric_named(
    text: &str,
    joints: usize,
    length_scale: f64,
    lambda: f64,
) -> Result<geotraj::metric::Metric, CliError> {
    geotraj::metric::parse_metric(text, joints, length_scale, lambda)
        .map_err(|e| CliError::argument("--metric", e.to_string()))
}
