//! Continuation in the goal: the collocation solve of a long move as a chain of Newton solves
//! to goals along the joint line, each started from the geodesic before it.
//!
//! Why: the preconditioned collocation iteration ([`super::preconditioned_iteration`]) starts
//! from the joint line and freezes the velocity coupling at the middle of the path. On long
//! moves (joints travelling 2 to 4 rad between independent configurations) it does not
//! contract, and shooting from the joint line's velocity stalls too: without the continuation,
//! 20 to 26 of 30 such moves per robot are solved, 3 to 11 of those only by shooting
//! (`cargo run --release -p geotraj --example survey -- far`). Newton's method on the
//! collocation equations ([`super::newton`]) keeps the coupling at every node, but
//! needs a start near the geodesic. The geodesic to `g(l) = q0 + l (q1 - q0)` moves
//! continuously with `l` as long as no conjugate point is crossed, so the geodesic to `g(l)`,
//! shifted by the joint line's change `s (g(l') - g(l))`, is such a start for the one to
//! `g(l')` when the step `l' - l` is short enough (natural-parameter continuation: Allgower and
//! Georg, *Introduction to Numerical Continuation Methods*, SIAM 2003, ch. 1 and 10).
//!
//! The first step is the whole move; a solved step doubles the next one and a failed one is
//! halved, down to [`SMALLEST_STEP`]. The steps run at degree [`CONTINUATION_DEGREE`], raised
//! while a step's solution is far from resolved; at the goal the degree is raised until the
//! last Chebyshev coefficients fall below the tolerance, up to [`NEWTON_MAX_DEGREE`] (the LU of
//! `n (N - 1)` unknowns grows as `N^3`). A geodesic not resolved there (or where Newton fails
//! to go higher) is handed back as [`Continued::Unresolved`]: its initial velocity is a start
//! for shooting, whose adaptive steps resolve what one polynomial cannot.

use super::chebyshev::ChebyshevGrid;
use super::newton::{newton_collocate, NewtonLimits};
use super::preconditioned_iteration::{CollocationOptions, CollocationSolution};
use super::refinement::{grid_of, half_degree_tail, next_degree, regrid};
use crate::error::Error;
use crate::linalg::JointVector;
use crate::metric::Metric;
use crate::robot::Robot;

/// The first degree of the continuation's steps.
const CONTINUATION_DEGREE: usize = 16;
/// A step whose solution's last Chebyshev coefficients exceed this (rad or m) is solved again
/// at twice the degree before the continuation goes on: a polynomial that far from resolving
/// the geodesic is a poor start for the next step.
const CONTINUATION_TAIL: f64 = 1e-6;
/// The highest degree Newton is run at (a dense LU of `n (N - 1)` unknowns per step: 441 for
/// seven joints).
const NEWTON_MAX_DEGREE: usize = 64;
/// Below this step in `l` the continuation gives up (six halvings of the whole move).
const SMALLEST_STEP: f64 = 1.0 / 64.0;
/// The most Newton solves of the continuation, solved and failed together.
const MOST_SOLVES: usize = 32;
/// The most Newton steps of the continuation in all (each a dense LU: about 10 ms at degree 64
/// for seven joints), so that a hopeless move hands over to shooting within seconds. The 120 long moves of `examples/survey.rs -- far` took 31 to 38 on average.
const MOST_NEWTON_STEPS: usize = 200;

/// How [`continue_to_goal`] ended.
pub(crate) enum Continued {
    /// The geodesic, its last Chebyshev coefficients below the tolerance.
    Resolved(CollocationSolution),
    /// A solution of the collocation equations at the goal whose last Chebyshev coefficients
    /// are above the tolerance at [`NEWTON_MAX_DEGREE`] (or at the degree where Newton failed
    /// to go higher); `error` says why it is not the answer.
    Unresolved {
        /// The unresolved polynomial's solution.
        solution: CollocationSolution,
        /// Why it is not the answer.
        error: Error,
    },
}

/// Solves the geodesic from `q0` to `q1` by Newton collocation with continuation in the goal
/// (the module docs). The iterations and evaluations reported are those of every solve,
/// failed ones too. `speed_limit` bounds `|dq/ds|_inf` at the nodes (the runaway guard).
///
/// The collocation's tolerance is the aim for the correction and the last Chebyshev
/// coefficients; `acceptable` (raised to the tolerance if below it) is the largest correction
/// accepted where Newton reaches the residual's rounding floor first (the solution reports
/// its correction).
///
/// Errors: wrong lengths or non-finite ends ([`Error::JointCount`], [`Error::NotFinite`]); a
/// tolerance or `acceptable` that is not positive and finite; [`Error::CollocationNoConvergence`]
/// with the continuation's progress in its detail, when a step falls below 1/64 of the move,
/// 32 Newton solves or 200 Newton steps are used up, Newton fails while raising the degree at
/// the goal (that failure), or the geodesic is not resolved at the highest degree.
pub fn solve_by_continuation(
    robot: &Robot,
    metric: &Metric,
    q0: &[f64],
    q1: &[f64],
    options: &CollocationOptions,
    acceptable: f64,
    speed_limit: f64,
) -> Result<CollocationSolution, Error> {
    let q0 = robot.check_joint_values("start", q0)?;
    let q1 = robot.check_joint_values("goal", q1)?;
    Error::require_positive(
        "collocation tolerance",
        "positive and finite",
        options.tolerance,
    )?;
    Error::require_positive(
        "acceptable collocation correction",
        "positive and finite",
        acceptable,
    )?;
    match continue_to_goal(robot, metric, &q0, &q1, options, acceptable, speed_limit)? {
        Continued::Resolved(solution) => Ok(solution),
        Continued::Unresolved { error, .. } => Err(error),
    }
}

/// [`solve_by_continuation`] on checked ends and options, with the unresolved solution at the
/// highest degree handed back rather than dropped.
pub(crate) fn continue_to_goal(
    robot: &Robot,
    metric: &Metric,
    q0: &JointVector,
    q1: &JointVector,
    options: &CollocationOptions,
    acceptable: f64,
    speed_limit: f64,
) -> Result<Continued, Error> {
    let tol = options.tolerance;
    let max_degree = options.max_degree.clamp(2, NEWTON_MAX_DEGREE);
    let limits = NewtonLimits {
        tolerance: tol,
        acceptable: acceptable.max(tol),
        speed_limit,
        deadline: options.deadline,
    };
    // The goal at `l`, exactly `q1` at `l = 1`.
    let goal_at = |l: f64| {
        if l >= 1.0 {
            *q1
        } else {
            JointVector::from_fn(q0.len(), |i| q0[i] + l * (q1[i] - q0[i]))
        }
    };
    let mut degree = CONTINUATION_DEGREE.min(max_degree);
    let mut grid = grid_of(degree, tol)?;
    // The geodesic to the goal at `reached` (the constant path at `l = 0`), on `grid`.
    let mut reached: f64 = 0.0;
    let mut path = vec![*q0; degree + 1];
    // A start on `grid` for the step to the given `l`, when a step is to be solved again at a
    // higher degree.
    let mut retry: Option<(f64, Vec<JointVector>)> = None;
    let mut step = 1.0;
    let (mut iterations, mut evaluations, mut solves) = (0, 0, 0);
    let mut correction = f64::INFINITY;
    while reached < 1.0 {
        if solves == MOST_SOLVES || iterations >= MOST_NEWTON_STEPS {
            return Err(Error::CollocationNoConvergence {
                iterations,
                correction,
                tolerance: tol,
                detail: format!(
                    "; Newton collocation with continuation in the goal stopped at \
                     {reached:.4} of the move after {solves} solves and {iterations} Newton \
                     steps"
                ),
            });
        }
        solves += 1;
        let (to, mut trial) = retry.take().unwrap_or_else(|| {
            let to = (reached + step).min(1.0);
            (
                to,
                shifted_start(grid, &path, &goal_at(reached), &goal_at(to)),
            )
        });
        let solved = newton_collocate(
            robot,
            metric,
            grid,
            &mut trial,
            limits,
            iterations,
            &mut evaluations,
        );
        match solved {
            Ok(level) => {
                iterations += level.iterations;
                correction = level.correction;
                if to < 1.0 && grid.tail(&trial) > CONTINUATION_TAIL && degree < max_degree {
                    // Far from resolved: this step again at a higher degree, from its solution.
                    let finer = (2 * degree).min(max_degree);
                    let finer_grid = grid_of(finer, tol)?;
                    let start = regrid(grid, &trial, finer_grid, q0, &goal_at(to));
                    path = regrid(grid, &path, finer_grid, q0, &goal_at(reached));
                    retry = Some((to, start));
                    (degree, grid) = (finer, finer_grid);
                    continue;
                }
                reached = to;
                path = trial;
                step *= 2.0;
            }
            Err(Error::CollocationNoConvergence {
                iterations: total,
                correction: last,
                detail,
                ..
            }) => {
                iterations = total;
                step = 0.5 * (to - reached);
                if step < SMALLEST_STEP {
                    return Err(Error::CollocationNoConvergence {
                        iterations,
                        correction: last,
                        tolerance: tol,
                        detail: format!(
                            "{detail}; continuation in the goal stopped at {reached:.4} of \
                             the move (a step of {:.4} failed)",
                            to - reached
                        ),
                    });
                }
            }
            Err(e) => return Err(e),
        }
    }
    // At the goal: raise the degree until the geodesic is resolved.
    loop {
        let tail = grid.tail(&path);
        let solution = |path: Vec<JointVector>, iterations, evaluations, solves| {
            let mut v = vec![JointVector::zeros(q0.len()); path.len()];
            grid.differentiate(&path, &mut v);
            CollocationSolution {
                grid,
                q: path,
                v,
                iterations,
                evaluations,
                correction,
                tail,
                continuation_solves: solves,
            }
        };
        if tail <= tol {
            return Ok(Continued::Resolved(solution(
                path,
                iterations,
                evaluations,
                solves,
            )));
        }
        if degree >= max_degree || iterations >= MOST_NEWTON_STEPS {
            let error = Error::CollocationNoConvergence {
                iterations,
                correction,
                tolerance: tol,
                detail: format!(
                    "; with continuation in the goal, the geodesic is not resolved by a \
                     polynomial of degree {degree} (last Chebyshev coefficients {tail:.3e})"
                ),
            };
            return Ok(Continued::Unresolved {
                solution: solution(path, iterations, evaluations, solves),
                error,
            });
        }
        let half_tail = half_degree_tail(grid, &path);
        let finer = next_degree(degree, tail, half_tail, tol, max_degree)
            .min(2 * degree)
            .min(max_degree);
        let finer_grid = grid_of(finer, tol)?;
        let mut q = regrid(grid, &path, finer_grid, q0, q1);
        solves += 1;
        match newton_collocate(
            robot,
            metric,
            finer_grid,
            &mut q,
            limits,
            iterations,
            &mut evaluations,
        ) {
            Ok(level) => {
                iterations += level.iterations;
                correction = level.correction;
                (degree, grid, path) = (finer, finer_grid, q);
            }
            Err(
                error @ Error::CollocationNoConvergence {
                    iterations: done, ..
                },
            ) => {
                // The solution at this degree is still a start for shooting.
                return Ok(Continued::Unresolved {
                    solution: solution(path, done, evaluations, solves),
                    error,
                });
            }
            Err(e) => return Err(e),
        }
    }
}

/// The geodesic's node values `q` (on `grid`, ending at `from_goal`) shifted to end at `goal`:
/// `q(s) + s (goal - from_goal)`, with the ends exact.
fn shifted_start(
    grid: &ChebyshevGrid,
    q: &[JointVector],
    from_goal: &JointVector,
    goal: &JointVector,
) -> Vec<JointVector> {
    let shift = goal.sub(from_goal);
    let last = q.len() - 1;
    grid.nodes()
        .iter()
        .zip(q)
        .enumerate()
        .map(|(k, (&s, qk))| match k {
            0 => *qk,
            k if k == last => *goal,
            _ => JointVector::from_fn(qk.len(), |i| qk[i] + s * shift[i]),
        })
        .collect()
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::geodesic::collocation::preconditioned_iteration::solve_by_collocation;
    use crate::robot::urdf::shared_panda;

    /// A long Panda move (joints 3, 5 and 7 travel 2.1 to 3.1 rad) on which the
    /// preconditioned iteration from the joint line does not contract.
    fn long_move() -> (JointVector, JointVector) {
        let q0 = [-0.2, 0.7, -0.7, -1.0, 1.2, 2.5, -1.2];
        let q1 = [-0.8, 0.4, 1.4, -0.8, -1.2, 0.8, 1.9];
        (
            JointVector::from_slice(&q0).unwrap(),
            JointVector::from_slice(&q1).unwrap(),
        )
    }

    #[test]
    fn the_continuation_solves_a_long_move_the_direct_iteration_cannot() {
        let robot = shared_panda();
        let metric = Metric::kinetic();
        let (q0, q1) = long_move();
        let options = CollocationOptions::default();
        let speed_limit = 1e3 * q1.sub(&q0).max_abs();
        assert!(
            solve_by_collocation(&robot, &metric, &q0, &q1, &options, speed_limit).is_err(),
            "the direct iteration solved the long move: pick a longer one"
        );
        let c =
            solve_by_continuation(&robot, &metric, &q0, &q1, &options, 1e-10, speed_limit).unwrap();
        assert!(c.tail <= options.tolerance, "tail {:e}", c.tail);
        assert_eq!(c.q[0][..], q0[..]);
        assert_eq!(c.q[c.grid.degree()][..], q1[..]);
        // The covariant residual vanishes at the nodes.
        let mut a = vec![JointVector::zeros(7); c.q.len()];
        c.grid.second_derivative(&c.q, &mut a);
        for i in 1..c.grid.degree() {
            let r = crate::metric::geodesic_residual(&robot, &metric, &c.q[i], &c.v[i], &a[i]);
            assert!(
                r.max_abs() < 1e-9,
                "node {i}: residual {:e} N m",
                r.max_abs()
            );
        }
    }

    #[test]
    fn a_geodesic_beyond_the_highest_degree_is_an_error_that_says_so() {
        let robot = shared_panda();
        let metric = Metric::kinetic();
        let (q0, q1) = long_move();
        let options = CollocationOptions {
            max_degree: 20,
            ..CollocationOptions::default()
        };
        let e = solve_by_continuation(&robot, &metric, &q0, &q1, &options, 1e-10, 1e4)
            .err()
            .unwrap();
        let text = e.to_string();
        assert!(
            matches!(e, Error::CollocationNoConvergence { .. })
                && text.contains("not resolved by a polynomial of degree 20"),
            "{text}"
        );
    }

    #[test]
    fn bad_ends_and_options_are_errors_not_panics() {
        let robot = shared_panda();
        let metric = Metric::kinetic();
        let (q0, q1) = long_move();
        let options = CollocationOptions::default();
        let short = [0.0; 6];
        assert!(matches!(
            solve_by_continuation(&robot, &metric, &short, &q1, &options, 1e-10, 1e4),
            Err(Error::JointCount { .. })
        ));
        let mut nan = q1;
        nan[2] = f64::NAN;
        assert!(matches!(
            solve_by_continuation(&robot, &metric, &q0, &nan, &options, 1e-10, 1e4),
            Err(Error::NotFinite { .. })
        ));
        for bad in [0.0, -1.0, f64::INFINITY, f64::NAN] {
            let odd = CollocationOptions {
                tolerance: bad,
                ..options
            };
            assert!(
                solve_by_continuation(&robot, &metric, &q0, &q1, &odd, 1e-10, 1e4).is_err(),
                "tolerance {bad}"
            );
            assert!(
                solve_by_continuation(&robot, &metric, &q0, &q1, &options, bad, 1e4).is_err(),
                "acceptable {bad}"
            );
        }
    }

    #[test]
    fn the_shifted_start_keeps_the_ends_and_moves_the_interior_along_the_line() {
        let grid = ChebyshevGrid::cached(8).unwrap();
        let q: Vec<JointVector> = grid
            .nodes()
            .iter()
            .map(|&s| JointVector::from_fn(2, |i| (s + i as f64).sin()))
            .collect();
        let from = q[8];
        let goal = JointVector::from_fn(2, |i| from[i] + 0.5 + i as f64);
        let shifted = shifted_start(grid, &q, &from, &goal);
        assert_eq!(shifted[0][..], q[0][..]);
        assert_eq!(shifted[8][..], goal[..]);
        for (k, &s) in grid.nodes().iter().enumerate().take(8).skip(1) {
            for i in 0..2 {
                let want = q[k][i] + s * (0.5 + i as f64);
                assert!((shifted[k][i] - want).abs() < 1e-15, "node {k}, joint {i}");
            }
        }
    }
}
