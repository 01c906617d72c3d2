//! Flag values into the library's planner options, and the library's errors in command-line
//! terms.

use crate::error::CliError;
use geotraj::geodesic::{BoundaryValueMethod, Integrator};
use geotraj::planner::PlanOptions;
use geotraj::time_law::TimeLaw;

/// The method named on the command line (see [`BoundaryValueMethod`]'s `FromStr`).
pub fn method_named(name: &str) -> Result<BoundaryValueMethod, CliError> {
    name.parse()
        .map_err(|e: geotraj::Error| CliError::argument("--method", e.to_string()))
}

/// The integrator named on the command line (see [`Integrator::named`]).
pub fn integrator_named(
    name: &str,
    rk4_steps: usize,
    tolerance: f64,
) -> Result<Integrator, CliError> {
    Integrator::named(name, rk4_steps, tolerance)
        .map_err(|e| CliError::argument("--integrator", e.to_string()))
}

/// A description of an integrator for the summary.
pub fn describe_integrator(integrator: &Integrator) -> String {
    match integrator {
        Integrator::Rk4 { steps } => format!("rk4, {steps} fixed steps"),
        Integrator::Dopri5(o) => format!("dopri5, rtol = atol = {:e}", o.rtol),
    }
}

/// The time law named on the command line (see [`TimeLaw`]'s `FromStr`).
pub fn time_law_named(name: &str) -> Result<TimeLaw, CliError> {
    name.parse()
        .map_err(|e: geotraj::Error| CliError::argument("--time-law", e.to_string()))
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
