//! Geodesics of a joint-space metric: the initial-value problem (eq. 5 integrated from a
//! configuration and a velocity) and the boundary-value problem between two configurations.
//!
//! The path parameter is `s in [0, 1]`; a duration `T` and a time law `s(t)` turn the path into
//! a trajectory ([`crate::trajectory`]). A geodesic traversed at uniform speed `s = t / T` is the
//! paper's motion.

mod boundary_value;
pub(crate) mod collocation;
mod deadline;
mod length;
mod path;
pub(crate) mod shooting;
pub(crate) mod singular_stop;
mod state;
pub(crate) mod system;

pub use boundary_value::{
    solve_geodesic, BoundaryValueMethod, BoundaryValueOptions, Geodesic, GuessUsed, InitialGuess,
    SolveReport, SolvedBy,
};
pub use collocation::preconditioned_iteration::CollocationOptions;
pub(crate) use deadline::check_deadline;
pub use deadline::Deadline;
pub use length::{joint_line_length, metric_speed, path_length};
pub use path::{GeodesicPath, PathStep};
pub use shooting::dopri5::Dopri5Options;
pub use shooting::integrator::{Integration, Integrator, MAX_RK4_STEPS};
pub use state::PathState;
pub use system::Guards;

// The solvers' pieces the crate uses by these short paths; `crate::details` re-exports them.
pub(crate) use shooting::integrator::integrate;
pub(crate) use singular_stop::{check_metric_rank, locate_singularity};
pub(crate) use system::GeodesicSystem;

pub use crate::error::{Attempt, AttemptFailure};

use crate::error::Error;
use crate::metric::Metric;
use crate::robot::Robot;

/// The exponential map: integrates the geodesic from `q0` with velocity `v0` (per unit path
/// parameter) over `s in [0, 1]`. A runaway or singular-metric stop is reported as the
/// [`Error::Singularity`] it ran into.
pub fn integrate_geodesic(
    robot: &Robot,
    metric: &Metric,
    q0: &[f64],
    v0: &[f64],
    integrator: &Integrator,
    guards: Guards,
) -> Result<Integration, Error> {
    let q0 = robot.check_joint_values("start", q0)?;
    let v0 = robot.check_joint_values("initial velocity", v0)?;
    metric.validate(robot)?;
    check_metric_rank(robot, metric)?;
    integrator.validate()?;
    let sys = GeodesicSystem::new(robot, metric, guards, &v0);
    integrate(&sys, &PathState { q: q0, v: v0 }, integrator)
        .map_err(|e| locate_singularity(robot, metric, e, false))
}
