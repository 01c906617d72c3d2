//! The collocation's preconditioner: the geodesic equation linearized at one point of the path
//! and frozen along it, `du'' = A du' + g` with zero ends, solved exactly on the Chebyshev
//! grid.
//!
//! Linearizing the covariant residual `r(q, v, a) = G(q) a + b(q, v)` (eq. 5 multiplied by
//! `G`) about the current path gives `G du'' + (dr/dv) du' + (dr/dq) du = -r`. The velocity
//! coupling `A = -G^{-1} dr/dv` (that is `-2 Gamma(v, .)`, eq. 6) is the strong part: the
//! plain collocation iteration drops it and contracts by about `|A| / pi` per step (0.2 to 0.3
//! measured on the Panda's kinetic move); with `A` frozen at the middle of the path it
//! contracts by 0.05 to 0.08. `A` enters exactly through the Schur form of the grid's
//! first-derivative operator ([`super::chebyshev::DriftOperator`]). The position term
//! `B = -G^{-1} dr/dq` (weaker, `|B| / pi^2`) was tried as inner sweeps: it saved two
//! iterations of eleven but cost more than it saved (2.90 against 2.81 million instructions
//! per solve), so it is left out.

use super::chebyshev::{apply, DriftOperator};
use crate::linalg::cholesky::solve_factored;
use crate::linalg::{DenseLu, JointMatrix, JointVector};
use crate::metric::{geodesic_residual, Metric};
use crate::robot::Robot;

/// `A = -G^{-1} dr/dv` at one state, by forward differences of the residual (exact but for
/// rounding: `r` is quadratic in `v`), about the geodesic through `(q, v)`. `factor` is the
/// Cholesky factor of `G(q)`. Costs `n + 2` residuals.
pub(super) fn velocity_coupling(
    robot: &Robot,
    metric: &Metric,
    factor: &JointMatrix,
    q: &JointVector,
    v: &JointVector,
) -> JointMatrix {
    let n = q.len();
    // Linearize about the geodesic through (q, v): a = -G^{-1} b(q, v), what the path's
    // acceleration converges to (the current one may be far, e.g. 0 on the joint line).
    let zero = JointVector::zeros(n);
    let a = solve_factored(factor, &geodesic_residual(robot, metric, q, v, &zero)).scaled(-1.0);
    let r0 = geodesic_residual(robot, metric, q, v, &a);
    let mut coupling = JointMatrix::zeros(n);
    let h = 1e-7 * v.max_abs().max(1e-3);
    for k in 0..n {
        let mut vk = *v;
        vk[k] += h;
        let col = solve_factored(
            factor,
            &geodesic_residual(robot, metric, q, &vk, &a).sub(&r0),
        );
        for i in 0..n {
            coupling.set(i, k, -col[i] / h);
        }
    }
    coupling
}

/// The factored diagonal blocks of `Y - A Y T` for one `A`.
pub(super) struct FrozenSolver {
    op: &'static DriftOperator,
    a: JointMatrix,
    lus: Vec<DenseLu>,
}

impl FrozenSolver {
    /// Factors the blocks `I - t_kk A` (and the coupled `2n x 2n` blocks of complex pairs);
    /// `None` when one is singular.
    pub(super) fn new(op: &'static DriftOperator, a: JointMatrix) -> Option<FrozenSolver> {
        let n = a.dim();
        let m = op.blocks.iter().map(|b| b.1).sum::<usize>();
        let t = |i: usize, j: usize| op.t[i * m + j];
        let mut lus = Vec::with_capacity(op.blocks.len());
        for &(k, size) in &op.blocks {
            let w = size * n;
            let mut mat = vec![0.0; w * w];
            for bi in 0..size {
                for bj in 0..size {
                    // Block (bi, bj) couples column k + bi with column k + bj through
                    // T[k + bj][k + bi].
                    let c = t(k + bj, k + bi);
                    for i in 0..n {
                        for j in 0..n {
                            let id = if bi == bj && i == j { 1.0 } else { 0.0 };
                            mat[(bi * n + i) * w + bj * n + j] = id - c * a.get(i, j);
                        }
                    }
                }
            }
            lus.push(DenseLu::new(mat, w)?);
        }
        Some(FrozenSolver { op, a, lus })
    }

    /// Solves `X (D^2)^T - A X D^T = G` (`g` and `out` hold one vector per interior node).
    pub(super) fn solve(&self, g: &[JointVector], out: &mut [JointVector]) {
        let n = self.a.dim();
        let m = g.len();
        let mut r = g.to_vec();
        let mut y = g.to_vec();
        apply(&self.op.ut_e, g, &mut r);
        let mut rhs = [0.0; 2 * crate::linalg::MAX_JOINTS];
        for (&(k, size), lu) in self.op.blocks.iter().zip(&self.lus) {
            for bi in 0..size {
                // The right-hand side of column k + bi: R + A sum_{j < k} Y_j T[j][k + bi].
                let col = k + bi;
                let mut s = JointVector::zeros(n);
                for (j, yj) in y.iter().enumerate().take(k) {
                    s.accumulate(self.op.t[j * m + col], yj);
                }
                let val = r[col].add_scaled(1.0, &self.a.mul_vector(&s));
                rhs[bi * n..(bi + 1) * n].copy_from_slice(&val);
            }
            lu.solve_in_place(&mut rhs[..size * n]);
            for bi in 0..size {
                y[k + bi].copy_from_slice(&rhs[bi * n..(bi + 1) * n]);
            }
        }
        apply(&self.op.u, &y, out);
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::geodesic::chebyshev::ChebyshevGrid;

    /// `X (D^2)^T - A X D^T` at the interior nodes for interior values `x` (zero ends).
    fn operator(grid: &ChebyshevGrid, a: &JointMatrix, x: &[JointVector]) -> Vec<JointVector> {
        let n = a.dim();
        let mut full = vec![JointVector::zeros(n)];
        full.extend_from_slice(x);
        full.push(JointVector::zeros(n));
        let mut d1 = full.clone();
        let mut d2 = full.clone();
        grid.differentiate(&full, &mut d1);
        grid.second_derivative(&full, &mut d2);
        (1..=x.len())
            .map(|i| d2[i].add_scaled(-1.0, &a.mul_vector(&d1[i])))
            .collect()
    }

    #[test]
    fn the_frozen_solve_inverts_the_constant_coefficient_operator() {
        for degree in [6, 11, 20] {
            let grid = ChebyshevGrid::cached(degree).unwrap();
            let n = 3;
            let a = JointMatrix::from_fn(n, |i, j| {
                0.3 * (i as f64 - j as f64) + 0.1 * (i + 2 * j) as f64 / 3.0
            });
            let g: Vec<JointVector> = (0..degree - 1)
                .map(|k| JointVector::from_fn(n, |i| ((k * 3 + i) as f64).sin()))
                .collect();
            let mut x = g.clone();
            FrozenSolver::new(grid.drift().unwrap(), a)
                .unwrap()
                .solve(&g, &mut x);
            for (lhs, gi) in operator(grid, &a, &x).iter().zip(&g) {
                assert!(
                    lhs.sub(gi).max_abs() < 1e-10,
                    "degree {degree}: {lhs:?} vs {gi:?}"
                );
            }
        }
    }
}
