//! The choice of integrator for the initial-value problem (the exponential map).

use super::dopri5::{dopri5_on_grid, dopri5_path_on_grid, integrate_dopri5, Dopri5Options};
use super::rk4::{integrate_rk4, rk4_on_grid};
use crate::error::Error;
use crate::geodesic::path::GeodesicPath;
use crate::geodesic::state::PathState;
use crate::geodesic::system::GeodesicSystem;

/// The most RK4 steps [`Integrator::validate`] accepts: the dense path keeps one step of about
/// 1 kB (12 joints), so this bounds it at about 100 MB.
pub const MAX_RK4_STEPS: usize = 100_000;

/// How to integrate the geodesic equation over `s in [0, 1]`.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum Integrator {
    /// Classical RK4 with `steps` equal steps (the paper's method).
    Rk4 {
        /// Number of steps over `[0, 1]`.
        steps: usize,
    },
    /// Adaptive Dormand-Prince 5(4) with dense output.
    Dopri5(Dopri5Options),
}

impl Default for Integrator {
    fn default() -> Self {
        Integrator::Dopri5(Dopri5Options::default())
    }
}

impl Integrator {
    /// The integrator named `name` (the command line's `--integrator`): `dopri5` with relative
    /// and absolute tolerance `tolerance`, or `rk4` with `rk4_steps` steps. Errors:
    /// [`Error::UnknownName`].
    pub fn named(name: &str, rk4_steps: usize, tolerance: f64) -> Result<Integrator, Error> {
        match name {
            "dopri5" => Ok(Integrator::Dopri5(Dopri5Options {
                rtol: tolerance,
                atol: tolerance,
                ..Default::default()
            })),
            "rk4" => Ok(Integrator::Rk4 { steps: rk4_steps }),
            other => Err(Error::UnknownName {
                what: "integrator",
                name: other.to_string(),
                known: "rk4 or dopri5",
            }),
        }
    }

    /// Checks step count (from 1 to [`MAX_RK4_STEPS`]) and tolerances.
    pub fn validate(&self) -> Result<(), Error> {
        match *self {
            Integrator::Rk4 { steps: 0 } => Err(Error::InvalidParameter {
                name: "RK4 step count",
                requirement: "at least 1",
                value: 0.0,
            }),
            Integrator::Dopri5(o) => {
                Error::require_positive(
                    "relative integration tolerance",
                    "positive and finite",
                    o.rtol,
                )?;
                Error::require_positive(
                    "absolute integration tolerance",
                    "positive and finite",
                    o.atol,
                )
            }
            Integrator::Rk4 { steps } if steps > MAX_RK4_STEPS => Err(Error::InvalidParameter {
                name: "RK4 step count",
                requirement: "at most 100000 (MAX_RK4_STEPS)",
                value: steps as f64,
            }),
            Integrator::Rk4 { .. } => Ok(()),
        }
    }
}

/// The result of one initial-value integration.
#[derive(Clone, Debug)]
pub struct Integration {
    /// The dense path.
    pub path: GeodesicPath,
    /// Right-hand-side evaluations it took.
    pub evaluations: usize,
}

/// Integrates from `y0` at `s = 0` to `s = 1`.
pub fn integrate(
    sys: &GeodesicSystem,
    y0: &PathState,
    integrator: &Integrator,
) -> Result<Integration, Error> {
    let (path, evaluations) = match integrator {
        Integrator::Rk4 { steps } => integrate_rk4(sys, y0, *steps)?,
        Integrator::Dopri5(opts) => integrate_dopri5(sys, y0, opts)?,
    };
    Ok(Integration { path, evaluations })
}

/// The end state with the integrator's method on fixed step boundaries `grid`.
pub fn integrate_on_grid(
    sys: &GeodesicSystem,
    y0: &PathState,
    integrator: &Integrator,
    grid: &[f64],
) -> Result<PathState, Error> {
    match integrator {
        Integrator::Rk4 { .. } => rk4_on_grid(sys, y0, grid),
        Integrator::Dopri5(_) => dopri5_on_grid(sys, y0, grid),
    }
}

/// The dense path with the integrator's method on fixed step boundaries `grid` (no error
/// control: meant for a grid the adaptive method chose for a nearby initial state). For RK4,
/// whose steps are fixed anyway, this is [`integrate`].
pub fn integrate_path_on_grid(
    sys: &GeodesicSystem,
    y0: &PathState,
    integrator: &Integrator,
    grid: &[f64],
) -> Result<Integration, Error> {
    match integrator {
        Integrator::Rk4 { .. } => integrate(sys, y0, integrator),
        Integrator::Dopri5(_) => {
            let (path, evaluations) = dopri5_path_on_grid(sys, y0, grid)?;
            Ok(Integration { path, evaluations })
        }
    }
}
