//! The boundary-value problem: the geodesic from `q0` (s = 0) to `q1` (s = 1) in a metric, by
//! shooting ([`super::shooting`]) or Chebyshev collocation ([`super::collocation`]).

use super::collocation::chebyshev::MAX_CACHED_DEGREE;
use super::collocation::closed_form::closed_form_solution;
use super::collocation::continuation::{continue_to_goal, Continued};
use super::collocation::preconditioned_iteration::{
    solve_by_collocation, CollocationOptions, CollocationSolution,
};
use super::path::GeodesicPath;
use super::shooting::integrator::Integrator;
use super::shooting::newton::shoot_with_newton;
use super::singular_stop::{check_metric_rank, locate_singularity};
use super::system::Guards;
use crate::error::{Attempt, AttemptFailure, Error};
use crate::linalg::JointVector;
use crate::metric::{Metric, MetricTerm};
use crate::robot::Robot;

/// Where Newton starts.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum InitialGuess {
    /// The closed form of docs/design.md section 4 (falls back to the joint line if it fails).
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
    /// Largest accepted endpoint error `|q(1) - q1|_inf` (rad or m); for fixed-step RK4 also
    /// the largest accepted estimated error of the path ([`SolveReport::rk4_error_estimate`]).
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
    /// Try the closed form of docs/design.md section 4 as the solution first, where it can be
    /// exact (the pose metric on a 6-joint arm, [`InitialGuess::ClosedForm`], DOPRI5): it is
    /// accepted when it passes the collocation solver's convergence test at
    /// `collocation.tolerance` (see [`SolvedBy::ClosedForm`]); otherwise the solve goes on as
    /// without it. `false`: always the full solve.
    pub check_closed_form: bool,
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
    /// Chebyshev collocation only ([`crate::details::geodesic::solve_by_collocation`]); its failure is the error.
    Collocation,
}

impl std::str::FromStr for BoundaryValueMethod {
    type Err = Error;

    /// `auto`, `shooting` or `collocation` (the command line's `--method` names).
    fn from_str(name: &str) -> Result<BoundaryValueMethod, Error> {
        match name {
            "auto" => Ok(BoundaryValueMethod::Auto),
            "shooting" => Ok(BoundaryValueMethod::Shooting),
            "collocation" => Ok(BoundaryValueMethod::Collocation),
            other => Err(Error::UnknownName {
                what: "method",
                name: other.to_string(),
                known: "auto, shooting or collocation",
            }),
        }
    }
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
            check_closed_form: true,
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
    /// The attempts that failed before the one that produced the path, first tried first
    /// (empty when the first attempt succeeded).
    pub failures: Vec<AttemptFailure>,
    /// For a fixed-step RK4 path: the step-doubling estimate of its error in `q` (rad or m),
    /// at most [`BoundaryValueOptions::tolerance`] (a larger one is
    /// [`Error::Rk4StepsTooFew`]). `None` for the other methods, whose error is controlled.
    pub rk4_error_estimate: Option<f64>,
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
    /// The closed form (the straight tool line with uniformly turning orientation, sampled by
    /// inverse kinematics at Chebyshev-Lobatto nodes), accepted because its polynomial passed
    /// the collocation solver's convergence test: the endpoints are exact (`residual` is 0),
    /// `steps` is the degree, `iterations` 0 (no Newton or collocation iteration),
    /// `evaluations` the forward kinematics of the inverse kinematics and the residual
    /// evaluations.
    ClosedForm {
        /// The polynomial degree.
        degree: usize,
        /// The collocation correction `|dQ|_inf` of the polynomial (rad or m).
        correction: f64,
        /// The size of the last two Chebyshev coefficients (rad or m).
        tail: f64,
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
/// The methods tried, in order ([`Attempt`]; the list is fixed by the metric and the options):
/// with [`BoundaryValueMethod::Auto`] and a kinetic term (or with
/// [`BoundaryValueMethod::Collocation`]) the preconditioned collocation from the joint line
/// ([`crate::details::geodesic::solve_by_collocation`]), then, where that does not converge (long moves), Newton
/// collocation with continuation in the goal ([`crate::details::geodesic::solve_by_continuation`]). With `Auto`,
/// where those fail, shooting follows: from the initial velocity of the continuation's
/// polynomial ([`GuessUsed::Collocation`]) where one solved the collocation equations without
/// resolving the geodesic, then from the usual start. Otherwise shooting alone. The first
/// attempt that succeeds gives the geodesic; the report lists the failures before it
/// ([`SolveReport::failures`]).
///
/// The first integration from the closed-form start follows the straight tool line
/// (docs/design.md section 4), so it doubles as the scan of that line for singularities: when it
/// stops (runaway joint speed or singular `G`) and the solve then fails, the error is an
/// [`Error::Singularity`] naming the singularity where the straight line stopped.
///
/// The guards' deadline ([`Guards::deadline`]) bounds the whole solve: every integration step,
/// Newton step and collocation iteration checks it, and reaching it ends the solve with
/// [`Error::SolveTimeExceeded`] naming the attempt that was running and the failures before it.
///
/// Errors: wrong lengths or non-finite values, invalid metric or options, a pose-only metric
/// on a robot with more than 6 joints ([`Error::RankDeficientMetric`]), a singularity that no
/// damped Newton step avoids ([`Error::Singularity`], with the runaway or singular-metric stop
/// as its cause), and non-convergence: the one method's error when only one was tried (or
/// only collocation was asked for), [`Error::Unsolved`] with every attempt's failure when
/// shooting did not converge after collocation failed.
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
    let attempts = attempts(metric, options);
    if attempts.contains(&Attempt::Collocation) {
        Error::require_positive(
            "collocation tolerance",
            "positive and finite",
            options.collocation.tolerance,
        )?;
        if !(2..=MAX_CACHED_DEGREE).contains(&options.collocation.max_degree) {
            return Err(Error::InvalidParameter {
                name: "highest collocation degree",
                requirement: "from 2 to 128 (the largest Chebyshev grid)",
                value: options.collocation.max_degree as f64,
            });
        }
    }
    let collocation = CollocationOptions {
        deadline: options.guards.deadline,
        ..options.collocation
    };
    let speed_limit = options.guards.runaway_factor * q1.sub(&q0).max_abs().max(1e-3);
    if closed_form_applies(robot, metric, options) {
        let tried = closed_form_solution(
            robot,
            metric,
            &q0,
            &q1,
            options.collocation.tolerance,
            options.tolerance,
            options.collocation.singular_threshold,
            options.guards.deadline.as_ref(),
        );
        if let Ok(c) = tried {
            return Ok(from_closed_form(c, q1));
        }
    }
    let mut failures: Vec<AttemptFailure> = Vec::new();
    // The initial velocity of the continuation's unresolved polynomial, a start for shooting.
    let mut collocation_start = None;
    // The located stop of the straight tool line (the closed-form start), if it stopped.
    let mut line_failure = None;
    for &attempt in attempts {
        let outcome = match attempt {
            Attempt::Collocation => {
                solve_by_collocation(robot, metric, &q0, &q1, &collocation, speed_limit)
                    .map(|c| collocated(c, q1))
            }
            Attempt::Continuation => {
                let after_collocation = matches!(
                    failures.last(),
                    Some(AttemptFailure {
                        attempt: Attempt::Collocation,
                        error: Error::CollocationNoConvergence { .. },
                    })
                );
                if !after_collocation {
                    continue;
                }
                match continue_to_goal(
                    robot,
                    metric,
                    &q0,
                    &q1,
                    &collocation,
                    options.tolerance,
                    speed_limit,
                ) {
                    Ok(Continued::Resolved(c)) => Ok(collocated(c, q1)),
                    Ok(Continued::Unresolved { solution, error }) => {
                        collocation_start = Some(solution.v[0]);
                        Err(error)
                    }
                    Err(e) => Err(e),
                }
            }
            Attempt::ShootingFromCollocation => {
                let Some(v0) = collocation_start else {
                    continue;
                };
                let from_collocation = BoundaryValueOptions {
                    initial_guess: InitialGuess::Given(v0),
                    ..*options
                };
                shoot_with_newton(robot, metric, &q0, &q1, &from_collocation, &mut None)
                    .map(|mut g| {
                        g.report.guess = GuessUsed::Collocation;
                        g
                    })
                    .map_err(|e| locate_singularity(robot, metric, e, false))
            }
            Attempt::Shooting => {
                match shoot_with_newton(robot, metric, &q0, &q1, options, &mut line_failure) {
                    Ok(g) => Ok(g),
                    Err(
                        e @ (Error::Runaway { .. }
                        | Error::SingularMetric { .. }
                        | Error::NoConvergence { .. }),
                    ) => Err(match line_failure.take() {
                        Some(located @ Error::Singularity { .. }) => located,
                        _ => locate_singularity(robot, metric, e, false),
                    }),
                    Err(e @ Error::SolveTimeExceeded { .. }) => Err(e),
                    // Not a failure of the method: an invalid start or option.
                    Err(e) => return Err(e),
                }
            }
        };
        match outcome {
            Ok(mut g) => {
                g.report.failures = failures;
                return Ok(g);
            }
            Err(Error::SolveTimeExceeded { budget, .. }) => {
                return Err(Error::SolveTimeExceeded {
                    budget,
                    during: Some(attempt),
                    failed: failures,
                })
            }
            Err(error) => failures.push(AttemptFailure { attempt, error }),
        }
    }
    Err(final_error(robot, metric, failures))
}

/// The error of a solve in which every attempt in `failures` (in order) failed:
/// [`Error::Unsolved`] with every failure when shooting did not converge after collocation
/// failed; otherwise the last attempt's error, a singular `G` located (shooting's errors
/// already are).
fn final_error(robot: &Robot, metric: &Metric, mut failures: Vec<AttemptFailure>) -> Error {
    let shooting_after_collocation = failures.len() > 1
        && matches!(
            failures.last(),
            Some(AttemptFailure {
                attempt: Attempt::Shooting,
                error: Error::NoConvergence { .. },
            })
        );
    if shooting_after_collocation {
        return Error::Unsolved { attempts: failures };
    }
    match failures.pop() {
        Some(AttemptFailure {
            error: e @ Error::SingularMetric { .. },
            ..
        }) => locate_singularity(robot, metric, e, false),
        Some(last) => last.error,
        None => Error::Unsolved { attempts: failures },
    }
}

/// The attempts of [`solve_geodesic`] for `metric` and `options`, in order.
fn attempts(metric: &Metric, options: &BoundaryValueOptions) -> &'static [Attempt] {
    use Attempt::*;
    match choose_method(metric, options) {
        BoundaryValueMethod::Shooting | BoundaryValueMethod::Auto => &[Shooting],
        BoundaryValueMethod::Collocation => match options.method {
            BoundaryValueMethod::Collocation => &[Collocation, Continuation],
            // Seeding shooting from the collocation replaces the closed-form start only.
            _ if options.initial_guess == InitialGuess::ClosedForm => {
                &[Collocation, Continuation, ShootingFromCollocation, Shooting]
            }
            _ => &[Collocation, Continuation, Shooting],
        },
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

/// Whether [`solve_geodesic`] tries the closed form as the solution first: where it can be
/// exact (the pose metric on a 6-joint arm) and the caller asked for the closed-form start
/// and an adaptive integration (RK4 is the paper's method, kept as it is).
fn closed_form_applies(robot: &Robot, metric: &Metric, options: &BoundaryValueOptions) -> bool {
    options.check_closed_form
        && robot.dof() == 6
        && metric.as_pure_pose().is_some()
        && options.initial_guess == InitialGuess::ClosedForm
        && options.method != BoundaryValueMethod::Collocation
        && matches!(options.integrator, Integrator::Dopri5(_))
}

/// The [`Geodesic`] of an accepted closed form.
fn from_closed_form(c: CollocationSolution, goal: JointVector) -> Geodesic {
    let degree = c.grid.degree();
    let initial_velocity = c.v[0];
    Geodesic {
        path: GeodesicPath::polynomial(c.grid, c.q, c.v),
        initial_velocity,
        goal,
        report: SolveReport {
            iterations: 0,
            residual: 0.0,
            guess: GuessUsed::ClosedForm,
            guess_failure: None,
            steps: degree,
            evaluations: c.evaluations,
            method: SolvedBy::ClosedForm {
                degree,
                correction: c.correction,
                tail: c.tail,
            },
            failures: Vec::new(),
            rk4_error_estimate: None,
        },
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
            failures: Vec::new(),
            rk4_error_estimate: None,
        },
    }
}
