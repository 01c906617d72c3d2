//! Newton's method on the collocation equations: the robust, costlier partner of the
//! preconditioned iteration in [`super::preconditioned_iteration`], for moves on which that iteration does
//! not contract.
//!
//! The unknowns are the interior node values `Q` (`N - 1` nodes of `n` joints) of one
//! polynomial per joint with fixed ends; the equations are the covariant residual of the
//! geodesic equation (eq. 5 multiplied by `G`) at the interior nodes,
//! `r_i(Q) = G(q_i) a_i + b(q_i, v_i) = 0` with `V = D Q`, `A = D^2 Q` (Chebyshev differentiation
//! matrices; Trefethen, *Spectral Methods in MATLAB*, SIAM 2000, ch. 6 and 13). Since `r_i`
//! depends on `Q` only through `q_i`, `v_i` and `a_i`, its Jacobian is
//!
//! `dr_i / dq_j = K_i delta_ij + C_i D_ij + G_i (D^2)_ij`,
//!
//! with `K_i = dr_i/dq` and `C_i = dr_i/dv` at node `i` (forward differences of the residual,
//! `2 n` evaluations per node) and `G_i = dr_i/da = G(q_i)` exactly. The preconditioned iteration
//! freezes `C` at the middle of the path and drops `K`, which is what fails on long moves, where
//! both vary along the path; Newton keeps them, at the price of a dense `n (N - 1)` square LU
//! per step (for the Panda at degree 24, 161 unknowns). Steps are damped by halving until the
//! residual's largest entry falls.

use super::chebyshev::ChebyshevGrid;
use crate::error::Error;
use crate::linalg::joint_vector::max_abs_of;
use crate::linalg::JointVector;
use crate::metric::{geodesic_residual, metric_tensor, Metric};
use crate::robot::Robot;
use nalgebra::{DMatrix, DVector};

/// Most Newton steps at one degree.
const MOST_STEPS: usize = 30;
/// Most halvings of a step that does not reduce the residual.
const MOST_HALVINGS: usize = 8;
/// The rounding floor's residual, as a fraction of the largest inertial torque `|G a|` at the
/// nodes: where no damped step reduces a residual this small, the equations are solved to
/// rounding. Measured where no damped step helped, over the 120 long moves of
/// `examples/survey.rs -- far`: 4e-13 to 1.0e-10 at the five with corrections below 1e-9 rad
/// (1.5e-12 to 4.2e-11 rad), and 4e-3 or more at every other (corrections of 0.7 rad and more).
const FLOOR_RESIDUAL: f64 = 1e-9;

/// When a Newton solve stops, and its runaway guard.
#[derive(Clone, Copy, Debug)]
pub(crate) struct NewtonLimits {
    /// The correction `|dQ|_inf` aimed at (rad or m).
    pub tolerance: f64,
    /// The largest correction accepted where no damped step reduces the residual any more
    /// (its rounding floor).
    pub acceptable: f64,
    /// The largest `|dq/ds|_inf` at the nodes.
    pub speed_limit: f64,
    /// When the solve must stop (checked once per Newton step).
    pub deadline: Option<crate::geodesic::Deadline>,
}

/// How a Newton solve at one degree ended.
pub(crate) struct NewtonLevel {
    /// Newton steps taken.
    pub iterations: usize,
    /// The last correction `|dQ|_inf` (rad or m), or the error left after it where the
    /// steps converge linearly (as in [`super::preconditioned_iteration`]).
    pub correction: f64,
}

/// Runs Newton's method on the collocation equations from the node values `q` on `grid`
/// (ends fixed, interior updated in place) until the correction is below
/// `limits.tolerance`. Where no damped step reduces the residual any more (its rounding floor)
/// a correction up to `limits.acceptable` ends it too, and is reported, provided the residual
/// is below [`FLOOR_RESIDUAL`] of the inertial torques `|G a|`. The residual evaluations
/// (differences and line searches included, and one `G` per node and step) are added to
/// `evaluations`, failed solves' too.
///
/// Errors: [`Error::CollocationNoConvergence`] when the Jacobian is singular, no damped step
/// reduces the residual, the path runs away, or `MOST_STEPS` are used up; `done` is added to
/// its iteration count.
pub(crate) fn newton_collocate(
    robot: &Robot,
    metric: &Metric,
    grid: &ChebyshevGrid,
    q: &mut [JointVector],
    limits: NewtonLimits,
    done: usize,
    evaluations: &mut usize,
) -> Result<NewtonLevel, Error> {
    let NewtonLimits {
        tolerance,
        acceptable,
        speed_limit,
        deadline,
    } = limits;
    let n = robot.dof();
    let degree = grid.degree();
    let m = degree + 1;
    let unknowns = (degree - 1) * n;
    let d1 = grid.first_derivative_matrix();
    let d2 = grid.second_derivative_matrix();
    let mut v = vec![JointVector::zeros(n); m];
    let mut a = vec![JointVector::zeros(n); m];
    let fail =
        |iterations: usize, correction: f64, detail: String| Error::CollocationNoConvergence {
            iterations: done + iterations,
            correction,
            tolerance,
            detail,
        };
    // The residuals at the interior nodes, flattened, and their largest entry.
    let residuals = |q: &[JointVector],
                     v: &mut [JointVector],
                     a: &mut [JointVector],
                     evaluations: &mut usize|
     -> (Vec<f64>, f64) {
        grid.differentiate(q, v);
        grid.second_derivative(q, a);
        let mut r = Vec::with_capacity(unknowns);
        for i in 1..degree {
            r.extend_from_slice(&geodesic_residual(robot, metric, &q[i], &v[i], &a[i]));
        }
        *evaluations += degree - 1;
        let size = r.iter().fold(0.0_f64, |s, x| {
            if x.is_nan() || s.is_nan() {
                f64::NAN
            } else {
                s.max(x.abs())
            }
        });
        (r, size)
    };
    let (mut r, mut size) = residuals(q, &mut v, &mut a, evaluations);
    let mut previous = f64::INFINITY;
    for k in 0..MOST_STEPS {
        crate::geodesic::check_deadline(deadline.as_ref())?;
        let speed = max_abs_of(&v);
        if !size.is_finite() || speed > speed_limit {
            return Err(fail(
                k,
                previous,
                format!(
                    "; Newton collocation at degree {degree} ran away (joint speed {speed:.3e})"
                ),
            ));
        }
        let mut jacobian = DMatrix::<f64>::zeros(unknowns, unknowns);
        // The largest inertial torque `|G a|`, the scale of the residual's rounding.
        let mut inertial = 0.0_f64;
        for i in 1..degree {
            let row0 = (i - 1) * n;
            let g = metric_tensor(robot, metric, &q[i]);
            inertial = inertial.max(g.mul_vector(&a[i]).max_abs());
            let base = &r[row0..row0 + n];
            // K_i and C_i by forward differences, column by column.
            for b in 0..n {
                let h = f64::EPSILON.sqrt() * q[i][b].abs().max(1.0);
                let mut qp = q[i];
                qp[b] += h;
                let rq = geodesic_residual(robot, metric, &qp, &v[i], &a[i]);
                let hv = f64::EPSILON.sqrt() * v[i][b].abs().max(1.0);
                let mut vp = v[i];
                vp[b] += hv;
                let rv = geodesic_residual(robot, metric, &q[i], &vp, &a[i]);
                for row in 0..n {
                    let kib = (rq[row] - base[row]) / h;
                    let cib = (rv[row] - base[row]) / hv;
                    for j in 1..degree {
                        let col = (j - 1) * n + b;
                        let mut value = cib * d1[i * m + j] + g.get(row, b) * d2[i * m + j];
                        if j == i {
                            value += kib;
                        }
                        jacobian[(row0 + row, col)] = value;
                    }
                }
            }
            *evaluations += 2 * n + 1;
        }
        let rhs = DVector::from_iterator(unknowns, r.iter().map(|x| -x));
        let step = match jacobian.lu().solve(&rhs) {
            Some(step) if step.iter().all(|x| x.is_finite()) => step,
            _ => {
                return Err(fail(
                    k + 1,
                    previous,
                    format!("; Newton collocation at degree {degree}: singular Jacobian"),
                ))
            }
        };
        let correction = step.iter().fold(0.0_f64, |s, x| s.max(x.abs()));
        // Damped step: halve until the residual falls (a full step near the solution).
        let mut scale = 1.0;
        let mut accepted = None;
        for _ in 0..=MOST_HALVINGS {
            let mut trial = q.to_vec();
            for i in 1..degree {
                for b in 0..n {
                    trial[i][b] += scale * step[(i - 1) * n + b];
                }
            }
            let (tr, ts) = residuals(&trial, &mut v, &mut a, evaluations);
            // Near the solution the residual is rounding noise: take the full step there.
            if ts < size || (scale == 1.0 && correction <= tolerance && ts.is_finite()) {
                accepted = Some((trial, tr, ts));
                break;
            }
            scale *= 0.5;
        }
        let Some((trial, tr, ts)) = accepted else {
            if correction <= acceptable && size <= FLOOR_RESIDUAL * inertial {
                // The rounding floor: the residual is noise, and the step's size is the
                // uncertainty of the solution.
                return Ok(NewtonLevel {
                    iterations: k + 1,
                    correction,
                });
            }
            return Err(fail(
                k + 1,
                correction,
                format!(
                    "; Newton collocation at degree {degree}: no damped step reduced the \
                     residual (largest {size:.3e})"
                ),
            ));
        };
        q.copy_from_slice(&trial);
        r = tr;
        size = ts;
        let ratio = correction / previous;
        let left = if previous.is_finite() && ratio < 0.5 {
            ratio * correction
        } else {
            f64::INFINITY
        };
        if scale == 1.0 && (correction <= tolerance || left <= tolerance) {
            return Ok(NewtonLevel {
                iterations: k + 1,
                correction: correction.min(left),
            });
        }
        previous = correction;
    }
    Err(fail(
        MOST_STEPS,
        previous,
        format!("; Newton collocation at degree {degree} did not converge in {MOST_STEPS} steps"),
    ))
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::geodesic::collocation::preconditioned_iteration::{
        solve_by_collocation, CollocationOptions,
    };
    use crate::robot::urdf::shared_panda;

    /// The benchmark's Panda move, on which the preconditioned iteration converges.
    fn benchmark_move() -> (JointVector, JointVector) {
        let q0 = [0.0, -0.5, 0.0, -2.0, 0.0, 1.5, 0.5];
        let q1 = [0.5, -0.2, 0.3, -1.8, 0.2, 1.8, 0.8];
        (
            JointVector::from_slice(&q0).unwrap(),
            JointVector::from_slice(&q1).unwrap(),
        )
    }

    /// The joint line from `q0` to `q1` at the nodes of `grid`.
    fn joint_line_on(grid: &ChebyshevGrid, q0: &JointVector, q1: &JointVector) -> Vec<JointVector> {
        grid.nodes()
            .iter()
            .map(|&s| JointVector::from_fn(q0.len(), |i| q0[i] + s * (q1[i] - q0[i])))
            .collect()
    }

    #[test]
    fn newton_from_the_joint_line_finds_the_preconditioned_iterations_solution() {
        // Two algorithms for the same equations: Newton's quadratic steps and the
        // preconditioned, Anderson-mixed iteration must meet at the same node values.
        let robot = shared_panda();
        let metric = Metric::kinetic();
        let (q0, q1) = benchmark_move();
        let reference = solve_by_collocation(
            &robot,
            &metric,
            &q0,
            &q1,
            &CollocationOptions::default(),
            f64::INFINITY,
        )
        .unwrap();
        let grid = reference.grid;
        let mut q = joint_line_on(grid, &q0, &q1);
        let limits = NewtonLimits {
            tolerance: 1e-12,
            acceptable: 1e-12,
            speed_limit: f64::INFINITY,
            deadline: None,
        };
        let mut evaluations = 0;
        let level =
            newton_collocate(&robot, &metric, grid, &mut q, limits, 0, &mut evaluations).unwrap();
        assert!(level.iterations <= 6, "{} Newton steps", level.iterations);
        for (k, (a, b)) in q.iter().zip(&reference.q).enumerate() {
            let gap = a.sub(b).max_abs();
            assert!(gap < 1e-11, "node {k}: {gap:e} rad apart");
        }
        // Its residual vanishes at the interior nodes.
        let mut v = vec![JointVector::zeros(7); q.len()];
        let mut a = vec![JointVector::zeros(7); q.len()];
        grid.differentiate(&q, &mut v);
        grid.second_derivative(&q, &mut a);
        for i in 1..grid.degree() {
            let r = geodesic_residual(&robot, &metric, &q[i], &v[i], &a[i]);
            assert!(
                r.max_abs() < 1e-10,
                "node {i}: residual {:e} N m",
                r.max_abs()
            );
        }
    }

    #[test]
    fn a_runaway_start_is_an_error_naming_newton_and_the_degree() {
        let robot = shared_panda();
        let metric = Metric::kinetic();
        let (q0, q1) = benchmark_move();
        let grid = ChebyshevGrid::cached(12).unwrap();
        let mut q = joint_line_on(grid, &q0, &q1);
        // A speed limit below the joint line's own speed stops it at once.
        let limits = NewtonLimits {
            tolerance: 1e-12,
            acceptable: 1e-12,
            speed_limit: 0.1,
            deadline: None,
        };
        let e = newton_collocate(&robot, &metric, grid, &mut q, limits, 0, &mut 0)
            .err()
            .unwrap();
        let text = e.to_string();
        assert!(
            matches!(e, Error::CollocationNoConvergence { .. })
                && text.contains("Newton collocation at degree 12 ran away"),
            "{text}"
        );
    }
}
