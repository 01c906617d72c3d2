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

use super::chebyshev::{apply, DriftBlock, DriftOperator};
use crate::linalg::complex_lu::Complex;
use crate::linalg::{ComplexLu, DenseLu, JointMatrix, JointVector};
use crate::metric::{Metric, ResidualGeometry};
use crate::robot::Robot;

/// `A = -G^{-1} dr/dv` at one state, by forward differences of the residual (exact but for
/// rounding: `r` is quadratic in `v`), about the geodesic through `(q, v)`. `inverse` is
/// `G(q)^{-1}`. Costs one evaluation of the geometry at `q` and `n + 2` residuals on it.
pub(super) fn velocity_coupling(
    robot: &Robot,
    metric: &Metric,
    inverse: &JointMatrix,
    q: &JointVector,
    v: &JointVector,
) -> JointMatrix {
    let n = q.len();
    let geometry = ResidualGeometry::new(robot, metric, q);
    // Linearize about the geodesic through (q, v): a = -G^{-1} b(q, v), what the path's
    // acceleration converges to (the current one may be far, e.g. 0 on the joint line).
    let zero = JointVector::zeros(n);
    let a = inverse
        .transpose_mul_vector(&geometry.residual(v, &zero))
        .scaled(-1.0);
    let r0 = geometry.residual(v, &a);
    let mut coupling = JointMatrix::zeros(n);
    let h = 1e-7 * v.max_abs().max(1e-3);
    for k in 0..n {
        let mut vk = *v;
        vk[k] += h;
        let col = inverse.transpose_mul_vector(&geometry.residual(&vk, &a).sub(&r0));
        for i in 0..n {
            coupling.set(i, k, -col[i] / h);
        }
    }
    coupling
}

/// The factored diagonal blocks of `Y - A Y T` for one `A`: `I - t A` for a real eigenvalue
/// `t` of `T`, the complex `I - lambda A` for a pair (see [`DriftBlock`]).
pub(super) struct FrozenSolver {
    op: &'static DriftOperator,
    /// `A^T`, whose rows combine into `A x` in a loop that vectorizes.
    a_transpose: JointMatrix,
    lus: Vec<BlockLu>,
}

/// One diagonal block of `T` with its factor.
enum BlockLu {
    /// Column `k`, `I - T[k][k] A`.
    Real { k: usize, lu: DenseLu },
    /// Columns `k` and `k + 1`, `I - lambda A`, and the pair's `p` and `w` ([`DriftBlock`]).
    Pair {
        k: usize,
        p: [Complex; 2],
        w: [Complex; 2],
        lu: Box<ComplexLu>,
    },
}

impl FrozenSolver {
    /// Factors the blocks; `None` when one is singular.
    pub(super) fn new(op: &'static DriftOperator, a: JointMatrix) -> Option<FrozenSolver> {
        let n = a.dim();
        let m = op.u.len().isqrt();
        let mut lus = Vec::with_capacity(op.blocks.len());
        for block in &op.blocks {
            let identity = |i: usize, j: usize| if i == j { 1.0 } else { 0.0 };
            lus.push(match *block {
                DriftBlock::Real { k } => {
                    let t = op.t[k * m + k];
                    let mat = (0..n * n)
                        .map(|e| identity(e / n, e % n) - t * a.get(e / n, e % n))
                        .collect();
                    BlockLu::Real {
                        k,
                        lu: DenseLu::new(mat, n)?,
                    }
                }
                DriftBlock::Pair { k, lambda, p, w } => BlockLu::Pair {
                    k,
                    p,
                    w,
                    lu: Box::new(ComplexLu::from_fn(n, |i, j| {
                        let x = a.get(i, j);
                        (identity(i, j) - lambda.0 * x, -lambda.1 * x)
                    })?),
                },
            });
        }
        Some(FrozenSolver {
            op,
            a_transpose: a.transpose(),
            lus,
        })
    }

    /// Solves `X (D^2)^T - A X D^T = G` (`g` and `out` hold one vector per interior node).
    pub(super) fn solve(&self, g: &[JointVector], out: &mut [JointVector]) {
        let n = self.a_transpose.dim();
        let m = g.len();
        let op = self.op;
        let mut r = g.to_vec();
        let mut y = g.to_vec();
        apply(&op.ut_e, g, &mut r);
        // The right-hand side of column `col`: R + A sum_{j < k} Y_j T[j][col].
        let rhs = |y: &[JointVector], k: usize, col: usize| -> JointVector {
            let mut s = JointVector::zeros(n);
            for (j, yj) in y.iter().enumerate().take(k) {
                s.accumulate(op.t[j * m + col], yj);
            }
            let mut v = self.a_transpose.transpose_mul_vector(&s);
            v.accumulate(1.0, &r[col]);
            v
        };
        for block in &self.lus {
            match block {
                BlockLu::Real { k, lu } => {
                    let k = *k;
                    let mut v = rhs(&y, k, k);
                    lu.solve_in_place(&mut v);
                    y[k] = v;
                }
                BlockLu::Pair { k, p, w, lu } => {
                    let k = *k;
                    let (r0, r1) = (rhs(&y, k, k), rhs(&y, k, k + 1));
                    // z = (I - lambda A)^{-1} (r0 p0 + r1 p1).
                    let mut zr = [0.0; crate::linalg::MAX_JOINTS];
                    let mut zi = [0.0; crate::linalg::MAX_JOINTS];
                    for i in 0..n {
                        zr[i] = r0[i] * p[0].0 + r1[i] * p[1].0;
                        zi[i] = r0[i] * p[0].1 + r1[i] * p[1].1;
                    }
                    lu.solve_in_place(&mut zr[..n], &mut zi[..n]);
                    // Y_b = 2 Re(z w).
                    for (c, wc) in w.iter().enumerate() {
                        let yc = &mut y[k + c];
                        for i in 0..n {
                            yc[i] = 2.0 * (zr[i] * wc.0 - zi[i] * wc.1);
                        }
                    }
                }
            }
        }
        apply(&op.u, &y, out);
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
