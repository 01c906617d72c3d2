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
//! grid's first-derivative operator ([`super::chebyshev::DriftOperator`]) and that of `A`
//! itself ([`RealEigen`], one per path, shared by every grid): with both diagonal, the
//! Sylvester equation falls apart into one complex division per pair of eigenvalues. Where
//! [`RealEigen`] finds no well-conditioned eigenvector basis (a defective `A`, or a repeated
//! eigenvalue such as the joint metric's `A = 0`), the real Schur form ([`RealSchur`]) is used
//! instead, with one quasi-triangular back substitution per eigenvalue of the grid's operator.
//! The position term `B = -G^{-1} dr/dq` is weaker (`|B| / pi^2`) and left out: applied by inner
//! sweeps it saves an iteration or two but costs more than it saves, and it does not lower the
//! contraction on the finer grids, which neither the accuracy of `G^{-1}` nor the node-to-node
//! variation of `A` limits either. Exact `A` and `B` at every node (a full Newton step,
//! [`super::newton`]) saves a few iterations at the cost of `n` more residuals per node.

use super::chebyshev::{apply, DriftOperator};
use crate::linalg::complex::{is_finite, real, Complex};
use crate::linalg::instruction_set::fastest;
use crate::linalg::real_schur::ShiftedBlocks;
use crate::linalg::{EigenBlock, JointMatrix, JointVector, RealEigen, RealSchur};
use crate::metric::{Metric, ResidualGeometry};
use crate::robot::Robot;

/// `A = -G^{-1} dr/dv` at one state, by forward differences in `v` of the residual
/// `r(q, v, a) = G(q) a + b(q, v)`. It is linear in `a`, so the differences
/// `b(q, v + h e_k) - b(q, v)` are taken at `a = 0`; and quadratic in `v`, so they are exact
/// but for the term `h b(q, e_k)` (relative size `h / |v| = 1e-7`) and rounding (about
/// `1e-9`), plenty for a preconditioner. `inverse` is `G(q)^{-1}`. Costs one evaluation of
/// the geometry at `q` ([`ResidualGeometry`]) and `n + 1` residuals on it.
pub(super) fn velocity_coupling(
    robot: &Robot,
    metric: &Metric,
    inverse: &JointMatrix,
    q: &JointVector,
    v: &JointVector,
) -> JointMatrix {
    let n = q.len();
    let zero = JointVector::zeros(n);
    let h = 1e-7 * v.max_abs().max(1e-3);
    // State 0 is v, state k + 1 is v + h e_k.
    let state = |k: usize| {
        let mut s = *v;
        if k > 0 {
            s[k - 1] += h;
        }
        s
    };
    let geometry = ResidualGeometry::new(robot, metric, q);
    let r: Vec<JointVector> = (0..=n)
        .map(|k| geometry.residual(&state(k), &zero))
        .collect();
    let mut coupling = JointMatrix::zeros(n);
    for k in 0..n {
        let col = inverse.transpose_mul_vector(&r[k + 1].sub(&r[0]));
        for i in 0..n {
            coupling.set(i, k, -col[i] / h);
        }
    }
    coupling
}

/// The frozen coupling `A` in the forms the frozen solve uses, computed once per path and
/// shared by every grid: its real Schur form `A = Q T_A Q^T` and, when it has a
/// well-conditioned basis of eigenvectors (the usual case), its eigen form `A = P M P^{-1}`
/// ([`RealEigen`]).
#[derive(Clone, Debug)]
pub(super) struct FrozenCoupling {
    schur: RealSchur,
    eigen: Option<RealEigen>,
}

impl FrozenCoupling {
    /// The forms of `a`; `None` when its Schur iteration fails.
    pub(super) fn new(a: &JointMatrix) -> Option<FrozenCoupling> {
        let schur = RealSchur::new(a)?;
        let eigen = RealEigen::new(&schur);
        Some(FrozenCoupling { schur, eigen })
    }
}

/// How the column systems `(I - lambda A) y = r` are solved in the coupling's basis.
enum ColumnSolve {
    /// With `A = P M P^{-1}` and `Z = P^{-1} Y`, `Z - M Z Lambda = P^{-1} R` decouples into
    /// one complex division per block of `M` and block of `Lambda` ([`divide_block`]);
    /// `factors[j * coupling.len() + i]` holds `1 / (1 - mu_i lambda_j)` and
    /// `1 / (1 - conj(mu_i) lambda_j)` for drift block `j` and coupling block `i`.
    Diagonal {
        coupling: Vec<EigenBlock>,
        factors: Vec<[Complex; 2]>,
    },
    /// With `A = Q T_A Q^T` (when [`RealEigen`] refused `A`): per eigenvalue `lambda`,
    /// the inverted diagonal blocks of `I - lambda T_A` for a quasi-triangular back
    /// substitution.
    Triangular {
        schur: Box<RealSchur>,
        shifts: Vec<ShiftedBlocks>,
    },
}

/// The frozen solve on one grid: the grid's operator block-diagonalized
/// ([`DriftOperator`]) and the coupling `A` in its eigen form where it has one, else in its
/// Schur form ([`FrozenCoupling`]). Per node, `to_basis.transpose_mul_vector(w)` takes `w`
/// into the coupling's basis (`P^{-1} w` or `Q^T w`) and `from_basis` back (`P z` or `Q z`).
pub(super) struct FrozenSolver {
    op: &'static DriftOperator,
    to_basis: JointMatrix,
    from_basis: JointMatrix,
    columns: ColumnSolve,
}

impl FrozenSolver {
    /// The solver for the coupling `coupling` on the grid of `op`; `None` when
    /// `I - lambda A` is singular for an eigenvalue `lambda` of the grid's operator.
    pub(super) fn new(
        op: &'static DriftOperator,
        coupling: &FrozenCoupling,
    ) -> Option<FrozenSolver> {
        let lambda_of = |block: &EigenBlock| match *block {
            EigenBlock::Real { lambda, .. } => real(lambda),
            EigenBlock::Pair { lambda, .. } => lambda,
        };
        if let Some(eigen) = &coupling.eigen {
            let blocks = eigen.blocks();
            let mut factors = Vec::with_capacity(op.blocks.len() * blocks.len());
            for drift in &op.blocks {
                let lambda = lambda_of(drift);
                for block in blocks {
                    let mu = lambda_of(block);
                    let one_minus = |m: Complex| {
                        let p = m * lambda;
                        Complex::new(1.0 - p.re, -p.im).inv()
                    };
                    let pair = [one_minus(mu), one_minus(mu.conj())];
                    if !pair.iter().all(|&z| is_finite(z)) {
                        return None;
                    }
                    factors.push(pair);
                }
            }
            return Some(FrozenSolver {
                op,
                to_basis: *eigen.p_inverse_transpose(),
                from_basis: *eigen.p_transpose(),
                columns: ColumnSolve::Diagonal {
                    coupling: blocks.to_vec(),
                    factors,
                },
            });
        }
        let schur = &coupling.schur;
        let shifts = op
            .blocks
            .iter()
            .map(|block| schur.shifted(lambda_of(block)))
            .collect::<Option<Vec<_>>>()?;
        Some(FrozenSolver {
            op,
            to_basis: *schur.q(),
            from_basis: schur.q().transpose(),
            columns: ColumnSolve::Triangular {
                schur: Box::new(schur.clone()),
                shifts,
            },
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
        fastest!(self.solve_in(g, work, out));
    }

    /// [`FrozenSolver::solve`], inlined into [`fastest`]'s copies.
    #[inline(always)]
    fn solve_in(&self, g: &[JointVector], work: &mut [JointVector], out: &mut [JointVector]) {
        let op = self.op;
        // W = B^{-1} G E^T V, B = P or Q.
        apply(&op.vt_e, g, work);
        for w in work.iter_mut() {
            *w = self.to_basis.transpose_mul_vector(w);
        }
        match &self.columns {
            ColumnSolve::Diagonal { coupling, factors } => {
                for (drift, row) in op.blocks.iter().zip(factors.chunks_exact(coupling.len())) {
                    for (block, f) in coupling.iter().zip(row) {
                        divide_block(work, drift, block, f);
                    }
                }
            }
            ColumnSolve::Triangular { schur, shifts } => {
                for (block, shift) in op.blocks.iter().zip(shifts) {
                    match *block {
                        EigenBlock::Real { k, .. } => schur.solve_shifted_real(shift, &mut work[k]),
                        EigenBlock::Pair { k, .. } => {
                            let (re, im) = work[k..].split_at_mut(1);
                            schur.solve_shifted(shift, &mut re[0], &mut im[0]);
                        }
                    }
                }
            }
        }
        // X = B W V^{-1}.
        apply(&op.v_inv_t, work, out);
        for x in out.iter_mut() {
            *x = self.from_basis.transpose_mul_vector(x);
        }
    }
}

/// Solves `Z_b - M_b Z_b Lambda_b = R_b` for `Z_b`, overwriting `R_b` (held in `z`), for one
/// block `M_b` of the coupling (rows of `z`, the joints) and one block `Lambda_b` of the drift (columns, `z[k]`
/// being column `k`), with `f` the factors of [`ColumnSolve::Diagonal`]. Writing a pair
/// block as `a 1 + b J` with `J = [[0, 1], [-1, 0]]`, which multiplies like `a + i b`:
/// - real `mu`, real `lambda`: `z / (1 - mu lambda)`;
/// - real `mu`, pair `lambda` on columns `k, k+1`: `w = z_k + i z_{k+1}` becomes
///   `w / (1 - mu lambda)`, since `(Z Lambda_b)` is `lambda w`;
/// - pair `mu` on rows `p, p+1`, real `lambda`: `w = z_p + i z_{p+1}` becomes
///   `w / (1 - conj(mu) lambda)`, since `M_b z` is `conj(mu) w`;
/// - both pairs: the `2 x 2` block splits into a part commuting with `J`,
///   `u 1 + v J ~ u + i v`, scaled by `1 / (1 - mu lambda)`, and an anticommuting part
///   `K (s 1 + t J)`, `K = diag(1, -1)`, scaled by `1 / (1 - conj(mu) lambda)` (as
///   `M_b K = K conj(M_b)`).
#[inline(always)]
fn divide_block(
    z: &mut [JointVector],
    drift: &EigenBlock,
    coupling: &EigenBlock,
    f: &[Complex; 2],
) {
    match (*drift, *coupling) {
        (EigenBlock::Real { k, .. }, EigenBlock::Real { k: p, .. }) => z[k][p] *= f[0].re,
        (EigenBlock::Pair { k, .. }, EigenBlock::Real { k: p, .. }) => {
            let w = f[0] * Complex::new(z[k][p], z[k + 1][p]);
            (z[k][p], z[k + 1][p]) = (w.re, w.im);
        }
        (EigenBlock::Real { k, .. }, EigenBlock::Pair { k: p, .. }) => {
            let w = f[1] * Complex::new(z[k][p], z[k][p + 1]);
            (z[k][p], z[k][p + 1]) = (w.re, w.im);
        }
        (EigenBlock::Pair { k, .. }, EigenBlock::Pair { k: p, .. }) => {
            let (z11, z12, z21, z22) = (z[k][p], z[k + 1][p], z[k][p + 1], z[k + 1][p + 1]);
            let Complex { re: u, im: v } =
                f[0] * Complex::new(0.5 * (z11 + z22), 0.5 * (z12 - z21));
            let Complex { re: s, im: t } =
                f[1] * Complex::new(0.5 * (z11 - z22), 0.5 * (z12 + z21));
            z[k][p] = u + s;
            z[k + 1][p + 1] = u - s;
            z[k + 1][p] = v + t;
            z[k][p + 1] = t - v;
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::geodesic::collocation::chebyshev::ChebyshevGrid;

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

    /// Couplings for both column solves: with distinct eigenvalues, complex pairs and real
    /// ones (the symmetric one), the eigen form; a Jordan block and zero the Schur form.
    fn couplings() -> Vec<(JointMatrix, bool)> {
        let n = 4;
        // Low-rank parts plus distinct diagonals: distinct eigenvalues.
        let diagonal = |i: usize, j: usize| if i == j { 0.1 * i as f64 } else { 0.0 };
        let mixed = JointMatrix::from_fn(n, |i, j| {
            0.3 * (i as f64 - j as f64) + 0.1 * (i + 2 * j) as f64 / 3.0 + diagonal(i, j)
        });
        let symmetric =
            JointMatrix::from_fn(n, |i, j| 0.2 * ((i + j) as f64).cos() + diagonal(i, j));
        let skew = JointMatrix::from_fn(n, |i, j| {
            0.4 * (i as f64 - j as f64) * ((i * j) as f64 + 0.5).sin()
        });
        let jordan = JointMatrix::from_fn(n, |i, j| match (i, j) {
            (0, 0) | (1, 1) => 0.3,
            (0, 1) => 0.5,
            (2, 3) => 0.2,
            (2, 2) => -0.4,
            (3, 3) => 0.1,
            _ => 0.0,
        });
        vec![
            (mixed, true),
            (symmetric, true),
            (skew, true),
            (jordan, false),
            (JointMatrix::zeros(n), false),
        ]
    }

    #[test]
    fn the_frozen_solve_inverts_the_constant_coefficient_operator() {
        let mut pair_blocks = 0;
        for (a, diagonal) in couplings() {
            let n = a.dim();
            let coupling = FrozenCoupling::new(&a).unwrap();
            assert_eq!(coupling.eigen.is_some(), diagonal, "{a:?}");
            if let Some(e) = &coupling.eigen {
                pair_blocks += e
                    .blocks()
                    .iter()
                    .filter(|b| matches!(b, EigenBlock::Pair { .. }))
                    .count();
            }
            for degree in [6, 11, 20] {
                let grid = ChebyshevGrid::cached(degree).unwrap();
                let g: Vec<JointVector> = (0..degree - 1)
                    .map(|k| JointVector::from_fn(n, |i| ((k * 3 + i) as f64).sin()))
                    .collect();
                let mut x = g.clone();
                let mut work = g.clone();
                let solver = FrozenSolver::new(grid.drift().unwrap(), &coupling).unwrap();
                assert_eq!(
                    matches!(solver.columns, ColumnSolve::Diagonal { .. }),
                    diagonal
                );
                solver.solve(&g, &mut work, &mut x);
                for (lhs, gi) in operator(grid, &a, &x).iter().zip(&g) {
                    assert!(
                        lhs.sub(gi).max_abs() < 1e-10,
                        "degree {degree}, {a:?}: {lhs:?} vs {gi:?}"
                    );
                }
            }
        }
        // Pairs of the coupling meet the grid's real eigenvalues and its pairs.
        assert!(pair_blocks >= 2, "{pair_blocks} complex pairs");
    }

    /// The block as a dense `size x size` matrix (`[[a, b], [-b, a]]` for a pair).
    fn dense(block: &EigenBlock) -> JointMatrix {
        match *block {
            EigenBlock::Real { lambda, .. } => JointMatrix::from_fn(1, |_, _| lambda),
            EigenBlock::Pair {
                lambda: Complex { re: a, im: b },
                ..
            } => JointMatrix::from_fn(2, |i, j| [[a, b], [-b, a]][i][j]),
        }
    }

    #[test]
    fn each_block_division_inverts_its_block_of_the_sylvester_operator() {
        let drifts = [
            EigenBlock::Real { k: 0, lambda: 0.37 },
            EigenBlock::Pair {
                k: 0,
                lambda: Complex::new(0.2, 0.7),
            },
        ];
        let couplings = [
            EigenBlock::Real { k: 0, lambda: -0.6 },
            EigenBlock::Pair {
                k: 0,
                lambda: Complex::new(0.3, 0.9),
            },
        ];
        for drift in &drifts {
            for coupling in &couplings {
                let (l, m) = (dense(drift), dense(coupling));
                let (cols, rows) = (l.dim(), m.dim());
                // Z: rows are the coupling's index, columns (vectors) the drift's.
                let z: Vec<JointVector> = (0..cols)
                    .map(|k| JointVector::from_fn(rows, |p| 0.3 + (k * 2 + p) as f64 * 0.45))
                    .collect();
                // R = Z - M Z Lambda, entry (p, k).
                let mut r: Vec<JointVector> = z.clone();
                for k in 0..cols {
                    for p in 0..rows {
                        let mzl: f64 = (0..rows)
                            .flat_map(|q| (0..cols).map(move |j| (q, j)))
                            .map(|(q, j)| m.get(p, q) * z[j][q] * l.get(j, k))
                            .sum();
                        r[k][p] -= mzl;
                    }
                }
                let mu = |b: &EigenBlock| match *b {
                    EigenBlock::Real { lambda, .. } => real(lambda),
                    EigenBlock::Pair { lambda, .. } => lambda,
                };
                let lambda = mu(drift);
                let f = [mu(coupling), mu(coupling).conj()].map(|m| {
                    let p = m * lambda;
                    Complex::new(1.0 - p.re, -p.im).inv()
                });
                divide_block(&mut r, drift, coupling, &f);
                for (got, want) in r.iter().zip(&z) {
                    assert!(
                        got.sub(want).max_abs() < 1e-14,
                        "{drift:?} x {coupling:?}: {got:?} vs {want:?}"
                    );
                }
            }
        }
    }
}
