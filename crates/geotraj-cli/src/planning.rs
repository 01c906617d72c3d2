//! Solve and sample: the work `plan` and `paper` share.

use crate::error::CliError;
use geotraj::geodesic::{
    solve_geodesic, BoundaryValueMethod, BoundaryValueOptions, CollocationOptions, Dopri5Options,
    Geodesic, Guards, Integrator,
};
use geotraj::metric::Metric;
use geotraj::time_law::TimeLaw;
use geotraj::trajectory::{sample_trajectory, SamplingOptions, Trajectory};
use geotraj::Robot;
use std::time::{Duration, Instant};

/// A planning request.
pub struct PlanRequest<'a> {
    /// The robot.
    pub robot: &'a Robot,
    /// The metric.
    pub metric: &'a Metric,
    /// Start (checked against the limits).
    pub start: &'a [f64],
    /// Goal (checked against the limits).
    pub goal: &'a [f64],
    /// Sampling.
    pub sampling: SamplingOptions,
    /// Integrator.
    pub integrator: Integrator,
    /// Endpoint tolerance.
    pub tolerance: f64,
    /// Shooting, collocation or the library's choice.
    pub method: BoundaryValueMethod,
}

/// The boundary-value options of a request: the integrator's tolerance is also the
/// collocation's.
pub fn boundary_value_options(
    integrator: Integrator,
    tolerance: f64,
    method: BoundaryValueMethod,
) -> BoundaryValueOptions {
    let mut collocation = CollocationOptions::default();
    if let Integrator::Dopri5(o) = integrator {
        collocation.tolerance = o.rtol.min(o.atol);
    }
    BoundaryValueOptions {
        integrator,
        tolerance,
        method,
        collocation,
        ..Default::default()
    }
}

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

/// A planned trajectory with its timings.
pub struct Planned {
    /// The geodesic.
    pub geodesic: Geodesic,
    /// Its samples.
    pub trajectory: Trajectory,
    /// Boundary-value solve time.
    pub solve_time: Duration,
    /// Sampling time.
    pub sample_time: Duration,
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
        other => Err(CliError::argument(
            "--time-law",
            format!("unknown time law {other:?}; use uniform, quintic or septic"),
        )),
    }
}

/// Checks the request, solves the boundary-value problem and samples the trajectory.
pub fn plan(req: &PlanRequest) -> Result<Planned, CliError> {
    let q0 = req.robot.check_configuration("start", req.start)?;
    let q1 = req.robot.check_configuration("goal", req.goal)?;
    req.sampling.validate()?;
    let options = boundary_value_options(req.integrator, req.tolerance, req.method);
    let t0 = Instant::now();
    let geodesic = solve_geodesic(req.robot, req.metric, &q0, &q1, &options)
        .map_err(|e| with_time_and_flags(e, &req.sampling))?;
    let solve_time = t0.elapsed();
    let t1 = Instant::now();
    let trajectory = sample_trajectory(
        req.robot,
        req.metric,
        &geodesic,
        &req.sampling,
        &Guards::default(),
    )?;
    let sample_time = t1.elapsed();
    Ok(Planned {
        geodesic,
        trajectory,
        solve_time,
        sample_time,
    })
}

/// A solver error in command-line terms: a singularity gets its time on the move, a pose-only
/// metric on a redundant arm the flag that fixes it.
fn with_time_and_flags(error: geotraj::Error, sampling: &SamplingOptions) -> CliError {
    match error {
        geotraj::Error::Singularity { s, .. } => CliError::Singularity {
            t: time_of_path_parameter(&sampling.time_law, sampling.duration, s),
            source: error,
        },
        geotraj::Error::RankDeficientMetric { .. } => CliError::Hinted {
            source: error,
            hint: "use --metric pose+joint (the default for robots with more than 6 joints)",
        },
        other => other.into(),
    }
}

/// The time `t in [0, T]` at which the time law reaches path parameter `s` (every law is
/// increasing), by bisection to 1e-12 T.
pub fn time_of_path_parameter(law: &TimeLaw, duration: f64, s: f64) -> f64 {
    let (mut lo, mut hi) = (0.0, duration);
    while hi - lo > 1e-12 * duration {
        let mid = 0.5 * (lo + hi);
        if law.phase(mid, duration).s < s {
            lo = mid;
        } else {
            hi = mid;
        }
    }
    0.5 * (lo + hi)
}
