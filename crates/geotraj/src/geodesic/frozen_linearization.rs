//! The collocation's preconditioner: the geodesic equation linearized at one point of the path
//! and frozen along it, `du'' = A du' + g` with zero ends, solved exactly on the Chebyshev
//! grid.
//!
//! Linearizing the covariant residual `r(q, v, a) = G(q) a + b(q, v)` (eq. 5 multiplied by
//! `G`) about the current path gives `G du'' + (dr/dv) du' + (dr/dq) du = -r`. The velocity
//! coupling `A = -G^{-1} dr/dv` (that is `-2 Gamma(v, .)`, eq. 6) is the strong part: the
//! plain collocation iteration drops it and contracts by about `|A| / pi` per step (0.2 to 0.3
//! measured on the Panda's kinetic move); with `A` frozen at the middle of the path it
//! contracts by 0.05 to 0.08. `A` enters exactly through the block-diagonal eigen form of the
//! grid's first-derivative operator ([`super::chebyshev::DriftOperator`]) and the real Schur
//! form of `A` itself ([`RealSchur`], one per path, shared by every grid). The position term
//! `B = -G^{-1} dr/dq` (weaker, `|B| / pi^2`) was tried as inner sweeps: it saved two
//! iterations of eleven but cost more than it saved (2.90 against 2.81 million instructions
//! per solve), so it is left out. Frozen at the middle too and swept once or twice per step
//! (measured again in the fourth session), it lowered the degree-10 contraction from about
//! 0.05 to 0.03 but not the iteration count, and left the degree-20 contraction (0.026) as it
//! was: what limits the fine grid is neither `B` there nor the accuracy of `G^{-1}` (exact `G`
//! at every degree-10 node changed nothing either).

use super::chebyshev::{apply, DriftBlock, DriftOperator};
use crate::linalg::real_schur::ShiftedBlocks;
use crate::linalg::{JointMatrix, JointVector, RealSchur};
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

/// The frozen solve on one grid: `A = Q T_A Q^T` in real Schur form (computed once per path,
/// [`RealSchur`]) and, per eigenvalue `lambda` of the grid's operator ([`DriftOperator`]), the
/// inverted diagonal blocks of `I - lambda T_A`. With `W = Q^T Y` each decoupled column
/// system `(I - lambda A) y = r` becomes `(I - lambda T_A) w = Q^T r`: a quasi-triangular back
/// substitution, no factorization per eigenvalue.
pub(super) struct FrozenSolver {
    op: &'static DriftOperator,
    schur: RealSchur,
    /// `Q^T`, whose rows combine into `Q x` in a loop that vectorizes.
    q_transpose: JointMatrix,
    /// Per block of the grid's `Lambda`, in order.
    shifts: Vec<ShiftedBlocks>,
}

impl FrozenSolver {
    /// The solver for the coupling `A = Q T_A Q^T` (`schur`) on the grid of `op`; `None` when
    /// `I - lambda A` is singular for an eigenvalue `lambda` of the grid's operator.
    pub(super) fn new(op: &'static DriftOperator, schur: &RealSchur) -> Option<FrozenSolver> {
        let shifts = op
            .blocks
            .iter()
            .map(|block| match *block {
                DriftBlock::Real { lambda, .. } => schur.shifted((lambda, 0.0)),
                DriftBlock::Pair { lambda, .. } => schur.shifted(lambda),
            })
            .collect::<Option<Vec<_>>>()?;
        Some(FrozenSolver {
            op,
            schur: schur.clone(),
            q_transpose: schur.q().transpose(),
            shifts,
        })
    }

    /// Solves `X (D^2)^T - A X D^T = G` (`g` and `out` hold one vector per interior node;
    /// `work` is scratch of the same length).
    pub(super) fn solve(
        &self,
        g: &[JointVector],
        work: &mut [JointVector],
        out: &mut [JointVector],
    ) {
        let op = self.op;
        let q = self.schur.q();
        // W = Q^T G E^T V.
        apply(&op.vt_e, g, work);
        for w in work.iter_mut() {
            *w = q.transpose_mul_vector(w);
        }
        for (block, shift) in op.blocks.iter().zip(&self.shifts) {
            match *block {
                DriftBlock::Real { k, .. } => self.schur.solve_shifted_real(shift, &mut work[k]),
                DriftBlock::Pair { k, .. } => {
                    let (re, im) = work[k..].split_at_mut(1);
                    self.schur.solve_shifted(shift, &mut re[0], &mut im[0]);
                }
            }
        }
        // X = Q W V^{-1}.
        apply(&op.v_inv_t, work, out);
        for x in out.iter_mut() {
            *x = self.q_transpose.transpose_mul_vector(x);
        }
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
            let mut work = g.clone();
            FrozenSolver::new(grid.drift().unwrap(), &RealSchur::new(&a).unwrap())
                .unwrap()
                .solve(&g, &mut work, &mut x);
            for (lhs, gi) in operator(grid, &a, &x).iter().zip(&g) {
                assert!(
                    lhs.sub(gi).max_abs() < 1e-10,
                    "degree {degree}: {lhs:?} vs {gi:?}"
                );
            }
        }
    }
}
