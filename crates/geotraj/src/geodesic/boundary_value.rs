//! The boundary-value problem: the geodesic from `q0` (s = 0) to `q1` (s = 1) in a metric, by
//! shooting ([`super::shooting`]) or Chebyshev collocation ([`super::collocation`]).

use super::collocation::continuation::{continue_to_goal, Continued};
use super::collocation::preconditioned_iteration::{
    solve_by_collocation, CollocationOptions, CollocationSolution,
};
use super::path::GeodesicPath;
use super::shooting::integrator::Integrator;
use super::shooting::newton::shoot_with_newton;
use super::singular_stop::{check_metric_rank, locate_singularity};
use super::system::Guards;
use crate::error::Error;
use crate::linalg::JointVector;
use crate::metric::{Metric, MetricTerm};
use crate::robot::Robot;

/// Where Newton starts.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum InitialGuess {
    /// The closed form of design.md section 4 (falls back to the joint line if it fails).
    ClosedForm,
    /// `v0 = q1 - q0` (the naive start).
    JointLine,
    /// A given `v0` (per unit path parameter).
    Given(JointVector),
}

/// Options of [`solve_geodesic`].
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct BoundaryValueOptions {
    /// The integrator.
    pub integrator: Integrator,
    /// Largest accepted endpoint error `|q(1) - q1|_inf` (rad or m).
    pub tolerance: f64,
    /// Most Newton iterations.
    pub max_iterations: usize,
    /// The start of Newton.
    pub initial_guess: InitialGuess,
    /// Singularity and runaway guards.
    pub guards: Guards,
    /// Shooting, collocation, or the choice below.
    pub method: BoundaryValueMethod,
    /// The collocation's options (when it is used).
    pub collocation: CollocationOptions,
}

/// How the boundary-value problem is solved.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum BoundaryValueMethod {
    /// Collocation for metrics with a kinetic term (no closed-form start exists for them:
    /// shooting needs about six Newton iterations), falling back to shooting when it fails.
    /// Shooting otherwise: with a pose term the closed-form start (the straight tool line)
    /// leaves it 0 to 3 iterations, and collocation from the joint line often does not
    /// converge in the pose metric's strong curvature (millimetre units); the joint metric's
    /// geodesic is the joint line itself. Shooting also for RK4 (the paper's method) and a
    /// given initial velocity.
    Auto,
    /// Single shooting with damped Newton steps (the `geodesic::shooting` module).
    Shooting,
    /// Chebyshev collocation only ([`super::solve_by_collocation`]); its failure is the error.
    Collocation,
}

impl Default for BoundaryValueOptions {
    fn default() -> Self {
        BoundaryValueOptions {
            integrator: Integrator::default(),
            tolerance: 1e-10,
            max_iterations: 30,
            initial_guess: InitialGuess::ClosedForm,
            guards: Guards::default(),
            method: BoundaryValueMethod::Auto,
            collocation: CollocationOptions::default(),
        }
    }
}

/// Which start Newton used.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum GuessUsed {
    /// The closed form.
    ClosedForm,
    /// The joint line.
    JointLine,
    /// The caller's.
    Given,
    /// The initial velocity of a collocation polynomial that solved the collocation equations
    /// but did not resolve the geodesic (a long move: see `geodesic::collocation::continuation`).
    Collocation,
}

/// How the solve went.
#[derive(Clone, Debug, PartialEq)]
pub struct SolveReport {
    /// Newton iterations (0 when the start already met the tolerance), or collocation
    /// iterations at all degrees.
    pub iterations: usize,
    /// Final `|q(1) - q1|_inf`.
    pub residual: f64,
    /// The start used.
    pub guess: GuessUsed,
    /// Why the closed-form start was abandoned, if it was.
    pub guess_failure: Option<Error>,
    /// Integrator steps of the final path.
    pub steps: usize,
    /// Right-hand-side evaluations, all integrations included (for collocation: residual
    /// evaluations).
    pub evaluations: usize,
    /// The method that produced the path.
    pub method: SolvedBy,
    /// Why collocation was abandoned for shooting, if it was.
    pub collocation_failure: Option<Error>,
}

/// The method that produced a geodesic.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum SolvedBy {
    /// Shooting: `residual` is the endpoint error, `steps` the integrator's steps.
    Shooting,
    /// Collocation: the endpoints are exact (`residual` is 0); `steps` is the degree.
    Collocation {
        /// The polynomial degree.
        degree: usize,
        /// The last correction `|dQ|_inf` (rad or m).
        correction: f64,
        /// The size of the last two Chebyshev coefficients (rad or m).
        tail: f64,
        /// Newton solves of the continuation in the goal, for a long move on which the
        /// iteration from the joint line did not contract (0: it did).
        continuation_solves: usize,
    },
}

/// A solved geodesic: the dense path on `s in [0, 1]` and its initial velocity.
#[derive(Clone, Debug)]
pub struct Geodesic {
    /// `s -> (q, dq/ds)`.
    pub path: GeodesicPath,
    /// `dq/ds` at `s = 0`.
    pub initial_velocity: JointVector,
    /// Goal configuration.
    pub goal: JointVector,
    /// How the solve went.
    pub report: SolveReport,
}

/// Solves the geodesic boundary-value problem from `q0` to `q1` in `metric`.
///
/// With [`BoundaryValueMethod::Auto`] and a kinetic term (or with
/// [`BoundaryValueMethod::Collocation`]) it runs the preconditioned collocation from the joint
/// line ([`super::solve_by_collocation`]); where that does not converge (long moves), Newton
/// collocation with continuation in the goal ([`super::solve_by_continuation`]). With `Auto`,
/// where that fails or one polynomial of the highest degree does not resolve the geodesic,
/// shooting follows: from that polynomial's initial velocity ([`GuessUsed::Collocation`]) if
/// there is one, then from the usual starts. The report says which.
///
/// The first integration from the closed-form start follows the straight tool line
/// (design.md section 4), so it doubles as the scan of that line for singularities: when it
/// stops (runaway joint speed or singular `G`) and the solve then fails, the error is an
/// [`Error::Singularity`] naming the singularity where the straight line stopped.
///
/// Errors: wrong lengths or non-finite values, invalid metric or options, a pose-only metric
/// on a robot with more than 6 joints ([`Error::RankDeficientMetric`]), a singularity that no
/// damped Newton step avoids ([`Error::Singularity`], with the runaway or singular-metric stop
/// as its cause), and non-convergence (with the residual).
pub fn solve_geodesic(
    robot: &Robot,
    metric: &Metric,
    q0: &[f64],
    q1: &[f64],
    options: &BoundaryValueOptions,
) -> Result<Geodesic, Error> {
    let q0 = robot.check_joint_values("start", q0)?;
    let q1 = robot.check_joint_values("goal", q1)?;
    metric.validate(robot)?;
    check_metric_rank(robot, metric)?;
    options.integrator.validate()?;
    Error::require_positive(
        "boundary-value tolerance",
        "positive and finite",
        options.tolerance,
    )?;
    // Where the collocation with continuation solved the goal but could not resolve it in one
    // polynomial, its initial velocity is shooting's start.
    let mut shooting_start = None;
    let collocation_failure = match choose_method(metric, options) {
        BoundaryValueMethod::Shooting | BoundaryValueMethod::Auto => None,
        BoundaryValueMethod::Collocation => {
            Error::require_positive(
                "collocation tolerance",
                "positive and finite",
                options.collocation.tolerance,
            )?;
            let speed_limit = options.guards.runaway_factor * q1.sub(&q0).max_abs().max(1e-3);
            let collocation = &options.collocation;
            let solved =
                match solve_by_collocation(robot, metric, &q0, &q1, collocation, speed_limit) {
                    Err(Error::CollocationNoConvergence { .. }) => {
                        let acceptable = options.tolerance;
                        match continue_to_goal(
                            robot,
                            metric,
                            &q0,
                            &q1,
                            collocation,
                            acceptable,
                            speed_limit,
                        ) {
                            Ok(Continued::Resolved(c)) => Ok(c),
                            Ok(Continued::Unresolved { solution, error }) => {
                                shooting_start = Some(solution.v[0]);
                                Err(error)
                            }
                            Err(e) => Err(e),
                        }
                    }
                    other => other,
                };
            match solved {
                Ok(c) => return Ok(collocated(c, q1)),
                Err(e) if options.method == BoundaryValueMethod::Collocation => {
                    return Err(match e {
                        e @ Error::SingularMetric { .. } => {
                            locate_singularity(robot, metric, e, false)
                        }
                        e => e,
                    })
                }
                Err(e) => Some(e),
            }
        }
    };
    let mut line_failure = None;
    let seeded = match shooting_start {
        // The collocation's start, with the closed form and the joint line behind it.
        Some(v0) if options.initial_guess == InitialGuess::ClosedForm => {
            let from_collocation = BoundaryValueOptions {
                initial_guess: InitialGuess::Given(v0),
                ..*options
            };
            shoot_with_newton(
                robot,
                metric,
                &q0,
                &q1,
                &from_collocation,
                &mut line_failure,
            )
            .map(|mut g| {
                g.report.guess = GuessUsed::Collocation;
                g
            })
            .ok()
        }
        _ => None,
    };
    let shot = match seeded {
        Some(g) => Ok(g),
        None => shoot_with_newton(robot, metric, &q0, &q1, options, &mut line_failure),
    };
    match shot {
        Ok(mut g) => {
            g.report.collocation_failure = collocation_failure;
            Ok(g)
        }
        Err(
            e
            @ (Error::Runaway { .. } | Error::SingularMetric { .. } | Error::NoConvergence { .. }),
        ) => {
            let e = match line_failure {
                Some(located @ Error::Singularity { .. }) => located,
                _ => locate_singularity(robot, metric, e, false),
            };
            Err(with_collocation_failure(e, collocation_failure))
        }
        Err(e) => Err(e),
    }
}

/// Shooting's non-convergence, with the collocation failure that made shooting the fallback
/// appended to its detail (so that the error says both methods were tried, and why each
/// stopped); any other error as it is.
fn with_collocation_failure(e: Error, collocation_failure: Option<Error>) -> Error {
    match (e, collocation_failure) {
        (
            Error::NoConvergence {
                iterations,
                residual,
                tolerance,
                detail,
            },
            Some(first),
        ) => Error::NoConvergence {
            iterations,
            residual,
            tolerance,
            detail: format!("{detail}; shooting was the fallback after this: {first}"),
        },
        (e, _) => e,
    }
}

/// The method [`solve_geodesic`] uses: `Auto` resolved (to `Shooting` or `Collocation`).
fn choose_method(metric: &Metric, options: &BoundaryValueOptions) -> BoundaryValueMethod {
    match options.method {
        BoundaryValueMethod::Auto => {
            let kinetic = metric
                .terms()
                .iter()
                .any(|t| matches!(t.term, MetricTerm::Kinetic));
            let shooting_fits = !kinetic
                || matches!(options.integrator, Integrator::Rk4 { .. })
                || matches!(options.initial_guess, InitialGuess::Given(_));
            if shooting_fits {
                BoundaryValueMethod::Shooting
            } else {
                BoundaryValueMethod::Collocation
            }
        }
        m => m,
    }
}

/// The [`Geodesic`] of a collocation solution.
fn collocated(c: CollocationSolution, goal: JointVector) -> Geodesic {
    let degree = c.grid.degree();
    let initial_velocity = c.v[0];
    Geodesic {
        path: GeodesicPath::polynomial(c.grid, c.q, c.v),
        initial_velocity,
        goal,
        report: SolveReport {
            iterations: c.iterations,
            residual: 0.0,
            guess: GuessUsed::JointLine,
            guess_failure: None,
            steps: degree,
            evaluations: c.evaluations,
            method: SolvedBy::Collocation {
                degree,
                correction: c.correction,
                tail: c.tail,
                continuation_solves: c.continuation_solves,
            },
            collocation_failure: None,
        },
    }
}
