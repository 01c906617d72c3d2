//! The boundary-value problem: the geodesic from `q0` (s = 0) to `q1` (s = 1), by single
//! shooting on the initial velocity with damped Newton steps (docs/design.md section 5).
//!
//! `F(v0) = q(1; q0, v0) - q1 = 0`. The sensitivity `dF/dv0` comes from forward differences of
//! the shooting map on a frozen coarse step sequence ([`super::sensitivity`]), kept up to date
//! by Broyden's updates while they converge fast.

use super::dopri5::Dopri5Options;
use super::initial_guess::{closed_form_initial_velocity, joint_line_velocity};
use super::integrator::{integrate, integrate_path_on_grid, Integration, Integrator};
use super::rk4::rk4_error_estimate;
use super::sensitivity::{broyden_update, shooting_jacobian};
use crate::error::Error;
use crate::geodesic::boundary_value::{
    BoundaryValueOptions, Geodesic, GuessUsed, InitialGuess, SolveReport, SolvedBy,
};
use crate::geodesic::path::GeodesicPath;
use crate::geodesic::singular_stop::locate_singularity;
use crate::geodesic::state::PathState;
use crate::geodesic::system::{GeodesicSystem, Guards};
use crate::linalg::{JointMatrix, JointVector};
use crate::metric::Metric;
use crate::robot::Robot;

/// A residual above this counts as far from the goal (rad).
const FAR_RESIDUAL: f64 = 1e-4;
/// Where the coarse stage hands over to the requested integration (rad): closer to the goal
/// its Newton steps stall in the coarse integration's own noise (on an ordinary Panda move,
/// going on to 0.2 x the tolerance takes 1579 right-hand-side evaluations instead of 895).
const COARSE_TARGET: f64 = 1e-8;

/// A DOPRI5 integration with tolerance 1e-10 when the requested one is finer; `None` otherwise.
/// (On the Panda with pose + 1e-3 joint: 3783 right-hand-side evaluations, against 4953 with a
/// coarse tolerance of 1e-8 and a hand-over at 1e-6.)
fn coarse_integrator(integrator: &Integrator) -> Option<Integrator> {
    const COARSE: f64 = 1e-10;
    match integrator {
        Integrator::Dopri5(o) if o.rtol < COARSE || o.atol < COARSE => {
            Some(Integrator::Dopri5(Dopri5Options {
                rtol: COARSE,
                atol: COARSE,
                ..*o
            }))
        }
        _ => None,
    }
}

/// `integrator` ten times tighter, down to a tolerance of 1e-14; `None` past that or for RK4.
fn tightened(integrator: &Integrator) -> Option<Integrator> {
    match integrator {
        Integrator::Dopri5(o) if o.rtol > 1e-14 && o.atol > 1e-14 => {
            Some(Integrator::Dopri5(Dopri5Options {
                rtol: o.rtol / 10.0,
                atol: o.atol / 10.0,
                ..*o
            }))
        }
        _ => None,
    }
}

/// Newton stopped: no damped step reduced the residual.
fn stalled(iterations: usize, residual: f64, tolerance: f64) -> Error {
    Error::NoConvergence {
        iterations,
        residual,
        tolerance,
        detail: "; no damped Newton step reduced the residual".into(),
    }
}

fn shoot(
    robot: &Robot,
    metric: &Metric,
    guards: Guards,
    integrator: &Integrator,
    q0: &JointVector,
    v0: &JointVector,
) -> Result<Integration, Error> {
    let sys = GeodesicSystem::new(robot, metric, guards, v0);
    integrate(&sys, &PathState { q: *q0, v: *v0 }, integrator)
}

/// `q(1) - q1`.
fn residual_of(path: &GeodesicPath, q1: &JointVector) -> JointVector {
    path.end().q.sub(q1)
}

/// Newton on the shooting map from the requested start; `line_failure` receives the located
/// failure of the closed-form (straight-line) start, if it failed.
pub(crate) fn shoot_with_newton(
    robot: &Robot,
    metric: &Metric,
    q0: &JointVector,
    q1: &JointVector,
    options: &BoundaryValueOptions,
    line_failure: &mut Option<Error>,
) -> Result<Geodesic, Error> {
    let (q0, q1) = (*q0, *q1);
    let integrator = &options.integrator;
    let guards = options.guards;
    let mut evaluations = 0;

    // The start: the requested guess, or the joint line when the closed form fails.
    // Far from the goal, iterate with a coarse integration (cheap), then finish with the
    // requested one: the coarse residual is accurate to about its tolerance. Only the pure
    // pose metric on a 6-joint arm has an exact closed-form start worth a fine first shot.
    let coarse = coarse_integrator(integrator);
    let exact_start = options.initial_guess == InitialGuess::ClosedForm
        && metric.as_pure_pose().is_some()
        && robot.dof() == 6;
    let first_integrator = match (&coarse, exact_start) {
        (Some(c), false) => c,
        _ => integrator,
    };
    let mut guess_failure = None;
    let (mut v, mut run, guess) = {
        let first = match options.initial_guess {
            InitialGuess::ClosedForm => closed_form_initial_velocity(robot, metric, &q0, &q1)
                .map(|v| (v, GuessUsed::ClosedForm))
                .ok_or_else(|| Error::SingularMetric {
                    s: 0.0,
                    q: q0.to_vec(),
                    reciprocal_condition: crate::metric::metric_reciprocal_condition(
                        robot, metric, &q0,
                    ),
                    threshold: guards.singular_threshold,
                }),
            InitialGuess::JointLine => Ok((joint_line_velocity(&q0, &q1), GuessUsed::JointLine)),
            InitialGuess::Given(v) => robot
                .check_joint_values("initial velocity", &v)
                .map(|v| (v, GuessUsed::Given)),
        };
        match first.and_then(|(v, g)| {
            shoot(robot, metric, guards, first_integrator, &q0, &v).map(|r| (v, r, g))
        }) {
            Ok(x) => x,
            Err(e @ Error::JointCount { .. }) | Err(e @ Error::NotFinite { .. }) => return Err(e),
            Err(e) if options.initial_guess == InitialGuess::ClosedForm => {
                let located = locate_singularity(robot, metric, e, true);
                *line_failure = Some(located.clone());
                guess_failure = Some(located);
                let v = joint_line_velocity(&q0, &q1);
                let r = shoot(robot, metric, guards, first_integrator, &q0, &v)?;
                (v, r, GuessUsed::JointLine)
            }
            Err(e) => return Err(e),
        }
    };
    evaluations += run.evaluations;
    let mut f = residual_of(&run.path, &q1);
    let mut fnorm = f.max_abs();
    let mut iterations = 0;
    let mut last_failure: Option<Error> = None;
    let mut jacobian: Option<JointMatrix> = None;
    let mut stage_coarse = coarse.is_some() && !exact_start;
    // The requested integration, tightened when its own error stalls Newton near the goal.
    let mut fine = options.integrator;
    if let (true, true, Some(c)) = (exact_start, fnorm > FAR_RESIDUAL, &coarse) {
        stage_coarse = true;
        run = shoot(robot, metric, guards, c, &q0, &v)?;
        evaluations += run.evaluations;
        f = residual_of(&run.path, &q1);
        fnorm = f.max_abs();
    }
    loop {
        let (integrator, target) = match (&coarse, stage_coarse) {
            (Some(c), true) => (c, COARSE_TARGET.max(options.tolerance)),
            _ => (&fine, options.tolerance),
        };
        if fnorm <= target {
            if !stage_coarse {
                break;
            }
            stage_coarse = false;
            run = shoot(robot, metric, guards, &fine, &q0, &v)?;
            evaluations += run.evaluations;
            f = residual_of(&run.path, &q1);
            fnorm = f.max_abs();
            continue;
        }
        if iterations >= options.max_iterations {
            return Err(Error::NoConvergence {
                iterations,
                residual: fnorm,
                tolerance: options.tolerance,
                detail: String::new(),
            });
        }
        crate::geodesic::check_deadline(guards.deadline.as_ref())?;
        iterations += 1;
        // dF/dv0: differences on a coarse frozen step sequence, refreshed when Broyden's
        // updates stop giving fast convergence.
        let fresh = jacobian.is_none();
        if fresh {
            let (j, evals) = shooting_jacobian(robot, metric, guards, integrator, &q0, &v)?;
            evaluations += evals;
            jacobian = Some(j);
        }
        let jac = jacobian.expect("computed above");
        let Some(step) = jac.solve(&f) else {
            return Err(Error::NoConvergence {
                iterations,
                residual: fnorm,
                tolerance: options.tolerance,
                detail: "; the shooting Jacobian is singular (conjugate point)".into(),
            });
        };
        let mut dv = step.scaled(-1.0);
        // Keep a step from leaping far beyond the current speed.
        let cap = 2.0 * v.max_abs().max(1e-3);
        if dv.max_abs() > cap {
            dv = dv.scaled(cap / dv.max_abs());
        }
        // Damped step: halve until the residual decreases and the integration stays sane.
        let grid = run.path.grid();
        let mut lambda = 1.0;
        let accepted = loop {
            let vt = v.add_scaled(lambda, &dv);
            let decreases = |ft: &JointVector| {
                ft.max_abs() < fnorm * (1.0 - 1e-4 * lambda) || ft.max_abs() <= target
            };
            match shoot(robot, metric, guards, integrator, &q0, &vt) {
                Ok(r) => {
                    evaluations += r.evaluations;
                    let ft = residual_of(&r.path, &q1);
                    if decreases(&ft) {
                        break Some((vt, r, ft));
                    }
                }
                Err(e) => last_failure = Some(e),
            }
            // Near convergence the adaptive re-integration's own error (a different step
            // sequence for each v0) can mask the decrease: a tiny step is then taken on the
            // frozen steps of the current iterate, where the shooting map is smooth and which
            // the adaptive method chose for an initial velocity this close.
            if lambda * dv.max_abs() <= 1e-6 * v.max_abs() {
                let sys = GeodesicSystem::new(robot, metric, guards, &vt);
                let y0 = PathState { q: q0, v: vt };
                if let Ok(r) = integrate_path_on_grid(&sys, &y0, integrator, &grid) {
                    evaluations += r.evaluations;
                    let ft = residual_of(&r.path, &q1);
                    if decreases(&ft) {
                        break Some((vt, r, ft));
                    }
                }
            }
            lambda *= 0.5;
            if lambda < 1.0 / 1024.0 {
                break None;
            }
        };
        match accepted {
            Some((vt, r, ft)) => {
                let fast = ft.max_abs() <= 0.1 * fnorm && lambda == 1.0;
                match (&mut jacobian, fast) {
                    (Some(j), true) => broyden_update(j, &vt.sub(&v), &ft.sub(&f)),
                    _ => jacobian = None,
                }
                v = vt;
                run = r;
                f = ft;
                fnorm = f.max_abs();
            }
            // A Broyden-updated Jacobian may have gone stale: recompute it before giving up.
            None if !fresh => jacobian = None,
            // The coarse stage has reached its own noise: hand over to the fine integration.
            None if stage_coarse => {
                stage_coarse = false;
                run = shoot(robot, metric, guards, &fine, &q0, &v)?;
                evaluations += run.evaluations;
                f = residual_of(&run.path, &q1);
                fnorm = f.max_abs();
            }
            // Within a few tolerances of the goal the integration's own error can hide every
            // decrease: integrate ten times tighter (at most twice) and go on.
            None if !stage_coarse && fnorm <= 100.0 * options.tolerance => match tightened(&fine) {
                Some(t) => {
                    fine = t;
                    run = shoot(robot, metric, guards, &fine, &q0, &v)?;
                    evaluations += run.evaluations;
                    f = residual_of(&run.path, &q1);
                    fnorm = f.max_abs();
                }
                None => return Err(stalled(iterations, fnorm, options.tolerance)),
            },
            None => {
                return Err(match last_failure {
                    Some(e @ (Error::Runaway { .. } | Error::SingularMetric { .. })) => e,
                    _ => stalled(iterations, fnorm, options.tolerance),
                })
            }
        }
    }
    let rk4_error_estimate = match options.integrator {
        Integrator::Rk4 { steps } => {
            let (estimate, evals) = rk4_path_error(robot, metric, guards, &q0, &v, &run, steps)?;
            evaluations += evals;
            check_rk4_error(steps, estimate, options.tolerance)?;
            Some(estimate)
        }
        Integrator::Dopri5(_) => None,
    };
    let steps = run.path.grid().len() - 1;
    Ok(Geodesic {
        path: run.path,
        initial_velocity: v,
        goal: q1,
        report: SolveReport {
            iterations,
            residual: fnorm,
            guess,
            guess_failure,
            steps,
            evaluations,
            method: SolvedBy::Shooting,
            failures: Vec::new(),
            rk4_error_estimate,
        },
    })
}

/// The step-doubling error estimate of the RK4 path `run` from `(q0, v0)`
/// ([`rk4_error_estimate`]), with its evaluations. Where the doubled steps themselves fail
/// (a runaway or a singular metric the finer steps passed), the estimate is infinite.
fn rk4_path_error(
    robot: &Robot,
    metric: &Metric,
    guards: Guards,
    q0: &JointVector,
    v0: &JointVector,
    run: &Integration,
    steps: usize,
) -> Result<(f64, usize), Error> {
    let sys = GeodesicSystem::new(robot, metric, guards, v0);
    let y0 = PathState { q: *q0, v: *v0 };
    match rk4_error_estimate(&sys, &y0, &run.path, steps) {
        Ok(x) => Ok(x),
        Err(e @ Error::SolveTimeExceeded { .. }) => Err(e),
        Err(_) => Ok((f64::INFINITY, 0)),
    }
}

/// [`Error::Rk4StepsTooFew`] when the RK4 path's estimated error exceeds `tolerance` (or is not
/// finite). The suggested count halves the error against the tolerance for a fourth-order
/// method, `steps (2 estimate / tolerance)^(1/4)`, and at least doubles `steps` when the
/// estimate is infinite.
fn check_rk4_error(steps: usize, estimate: f64, tolerance: f64) -> Result<(), Error> {
    if estimate <= tolerance {
        return Ok(());
    }
    let factor = (2.0 * estimate / tolerance).powf(0.25);
    let suggested = if factor.is_finite() {
        (steps as f64 * factor).ceil().min(usize::MAX as f64 / 2.0) as usize
    } else {
        steps.saturating_mul(2)
    };
    Err(Error::Rk4StepsTooFew {
        steps,
        estimated_error: estimate,
        tolerance,
        suggested_steps: suggested.max(steps + 1),
    })
}
