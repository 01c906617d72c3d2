//! The real block-diagonal eigen form `A = P Lambda P^{-1}` of a small diagonalizable
//! joint-space matrix, from its real Schur form: a real eigenvalue `mu` is a 1 x 1 block
//! with its eigenvector as a column of `P`; a complex pair `mu = a + i b` (`b > 0`) with
//! eigenvector `x` is the block `[[a, b], [-b, a]]` on the columns `Re x`, `Im x`
//! (`A [Re x, Im x] = [Re x, Im x] [[a, b], [-b, a]]`). The eigenvectors of the
//! quasi-triangular `T` come from back substitution (Golub and Van Loan, *Matrix
//! Computations*, 4th ed., §7.6.1; LAPACK's `trevc` without its rescaling), and `P = Q X`.
//!
//! The collocation preconditioner uses it twice: for the grid's first-derivative operator and
//! for the frozen velocity coupling, where with both diagonal every column system of the
//! Sylvester equation is one complex division.

use super::complex::{complex_inverse_2x2, is_finite, real, Complex};
use super::joint_matrix::JointMatrix;
use super::joint_vector::MAX_JOINTS;
use super::real_schur::RealSchur;

/// The largest 1-norm condition number of an eigenvector matrix `P` that is accepted: beyond
/// it the basis is taken as lost (a Jordan block has no basis of eigenvectors, and a nearly
/// defective matrix an ill-conditioned one). Measured: the grids' drift operators have 27 at
/// degree 20 and 194 at degree 128; a 2 x 2 Jordan block perturbed by 1e-6 has 2e6.
pub const MAX_EIGENVECTOR_CONDITION: f64 = 1e8;

/// One diagonal block of a real block-diagonal eigen form.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum EigenBlock {
    /// A real eigenvalue `lambda` in column `k`.
    Real { k: usize, lambda: f64 },
    /// A complex pair `lambda = a + i b`, `b > 0`, block `[[a, b], [-b, a]]`, in columns `k`
    /// (real part of the eigenvector) and `k + 1` (imaginary part).
    Pair { k: usize, lambda: Complex },
}

/// The eigenvalue `a' + i b'` (`b' > 0`) of the real `2 x 2` block `[[a, b], [c, d]]` and its
/// eigenvector `(b, lambda - a)`; `None` when the eigenvalues are (nearly) real or `b = 0`.
pub(crate) fn complex_pair_of_block(
    a: f64,
    b: f64,
    c: f64,
    d: f64,
) -> Option<(Complex, [Complex; 2])> {
    let mean = 0.5 * (a + d);
    let half = 0.5 * (a - d);
    let imag = (-(half * half + b * c)).max(0.0).sqrt();
    if !imag.is_finite() || imag <= 1e-8 * mean.abs().max(imag) || b == 0.0 {
        return None;
    }
    let lambda = Complex::new(mean, imag);
    Some((lambda, [real(b), Complex::new(lambda.re - a, lambda.im)]))
}

/// The eigenvector `x` of the upper quasi-triangular `T` (`m x m`, entries `t(i, j)`, diagonal
/// blocks `blocks` as `(start, size)`) for the eigenvalue `lambda` of block `index`: `x` is the
/// eigenvector `p` of that block on its rows, zero below, and above by back substitution in
/// `(T - lambda I) x = 0`. `None` when a diagonal block above is singular at `lambda` (a
/// repeated eigenvalue).
pub(crate) fn quasi_triangular_eigenvector(
    t: impl Fn(usize, usize) -> f64,
    m: usize,
    blocks: &[(usize, usize)],
    index: usize,
    lambda: Complex,
    p: [Complex; 2],
) -> Option<Vec<Complex>> {
    let mut x = vec![real(0.0); m];
    let (start, size) = blocks[index];
    let end = start + size;
    x[start..end].copy_from_slice(&p[..size]);
    let entry = |i: usize, j: usize| -> Complex {
        let v = t(i, j);
        if i == j {
            Complex::new(v - lambda.re, -lambda.im)
        } else {
            real(v)
        }
    };
    for &(s, size) in blocks[..index].iter().rev() {
        // rhs_i = -sum_{j >= s + size} T_ij x_j over the rows of this block.
        let mut rhs = [real(0.0); 2];
        for (r, i) in rhs.iter_mut().zip(s..s + size) {
            for (j, &xj) in x.iter().enumerate().take(end).skip(s + size) {
                *r -= entry(i, j) * xj;
            }
        }
        if size == 1 {
            x[s] = rhs[0] * entry(s, s).inv();
        } else {
            let inv = complex_inverse_2x2([
                entry(s, s),
                entry(s, s + 1),
                entry(s + 1, s),
                entry(s + 1, s + 1),
            ]);
            for (k, row) in inv.chunks_exact(2).enumerate() {
                x[s + k] = row[0] * rhs[0] + row[1] * rhs[1];
            }
        }
        if !x[s..s + size].iter().all(|&z| is_finite(z)) {
            return None;
        }
    }
    Some(x)
}

/// `A = P Lambda P^{-1}` for a diagonalizable joint-space matrix.
#[derive(Clone, Debug)]
pub struct RealEigen {
    /// `P^T`: `P x` is `p_transpose.transpose_mul_vector(x)`.
    p_transpose: JointMatrix,
    /// `P^{-T}`: `P^{-1} x` is `p_inverse_transpose.transpose_mul_vector(x)`.
    p_inverse_transpose: JointMatrix,
    blocks: [EigenBlock; MAX_JOINTS],
    block_count: usize,
}

impl RealEigen {
    /// The eigen form of the matrix whose real Schur form is `schur`; `None` when no
    /// well-conditioned basis of eigenvectors is found: the back substitution divides by a
    /// diagonal block of `T` that is singular at a later eigenvalue (always for a Jordan
    /// block; for a repeated eigenvalue of a diagonalizable matrix, such as zero, whenever
    /// rounding leaves the diagonal entries equal), or `P` has a 1-norm condition above
    /// `MAX_EIGENVECTOR_CONDITION` (1e8).
    pub fn new(schur: &RealSchur) -> Option<RealEigen> {
        let t = schur.t();
        let n = t.dim();
        let entry = |i: usize, j: usize| t.get(i, j);
        let spans = schur.blocks();
        let mut x = JointMatrix::zeros(n);
        let mut blocks = [EigenBlock::Real { k: 0, lambda: 0.0 }; MAX_JOINTS];
        let mut block_count = 0;
        let mut put = |column: usize, z: &[Complex], real_only: bool| {
            let norm = z
                .iter()
                .map(|v| v.re * v.re + v.im * v.im)
                .sum::<f64>()
                .sqrt();
            for (i, v) in z.iter().enumerate() {
                x.set(i, column, v.re / norm);
                if !real_only {
                    x.set(i, column + 1, v.im / norm);
                }
            }
        };
        for (index, &(k, size)) in spans.iter().enumerate() {
            if size == 1 {
                let lambda = t.get(k, k);
                let z = quasi_triangular_eigenvector(
                    entry,
                    n,
                    spans,
                    index,
                    real(lambda),
                    [real(1.0), real(0.0)],
                )?;
                put(k, &z, true);
                blocks[block_count] = EigenBlock::Real { k, lambda };
                block_count += 1;
                continue;
            }
            let (a, b, c, d) = (
                t.get(k, k),
                t.get(k, k + 1),
                t.get(k + 1, k),
                t.get(k + 1, k + 1),
            );
            if let Some((lambda, p)) = complex_pair_of_block(a, b, c, d) {
                let z = quasi_triangular_eigenvector(entry, n, spans, index, lambda, p)?;
                put(k, &z, false);
                blocks[block_count] = EigenBlock::Pair { k, lambda };
                block_count += 1;
                continue;
            }
            // A 2 x 2 block with two real eigenvalues (the Schur iteration leaves these
            // too): one real eigenvector each, `(b, lambda - a)` or `(lambda - d, c)`,
            // whichever is longer. Either root is accurate to rounding relative to `|T|`,
            // which is all the entries determine.
            let mean = 0.5 * (a + d);
            let root = ((0.5 * (a - d)).powi(2) + b * c).max(0.0).sqrt();
            for (offset, lambda) in [mean + root, mean - root].into_iter().enumerate() {
                let (u, w) = ((b, lambda - a), (lambda - d, c));
                let p = if u.0.hypot(u.1) >= w.0.hypot(w.1) {
                    u
                } else {
                    w
                };
                let z = quasi_triangular_eigenvector(
                    entry,
                    n,
                    spans,
                    index,
                    real(lambda),
                    [real(p.0), real(p.1)],
                )?;
                put(k + offset, &z, true);
                blocks[block_count] = EigenBlock::Real {
                    k: k + offset,
                    lambda,
                };
                block_count += 1;
            }
        }
        // P = Q X (row i of P combines the rows of X), and P^{-1}.
        let q = schur.q();
        let mut p = JointMatrix::zeros(n);
        for (i, row) in p.rows_mut().iter_mut().enumerate() {
            for (l, &qil) in q.row(i).iter().enumerate() {
                let xl = x.row(l);
                for (pij, xlj) in row.iter_mut().zip(xl) {
                    *pij += qil * xlj;
                }
            }
        }
        // `try_inverse` refuses a non-finite result, so both norms are finite.
        let p_inverse = p.try_inverse()?;
        let one_norm = |m: &JointMatrix| {
            (0..n)
                .map(|j| (0..n).map(|i| m.get(i, j).abs()).sum::<f64>())
                .fold(0.0, f64::max)
        };
        if one_norm(&p) * one_norm(&p_inverse) > MAX_EIGENVECTOR_CONDITION {
            return None;
        }
        Some(RealEigen {
            p_transpose: p.transpose(),
            p_inverse_transpose: p_inverse.transpose(),
            blocks,
            block_count,
        })
    }

    /// The diagonal blocks of `Lambda`, in order of their columns.
    pub fn blocks(&self) -> &[EigenBlock] {
        &self.blocks[..self.block_count]
    }

    /// `P^T` (its rows are the columns of `P`).
    pub fn p_transpose(&self) -> &JointMatrix {
        &self.p_transpose
    }

    /// `P^{-T}`.
    pub fn p_inverse_transpose(&self) -> &JointMatrix {
        &self.p_inverse_transpose
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use rand::rngs::StdRng;
    use rand::{RngExt, SeedableRng};

    /// `Lambda` as a dense matrix.
    fn lambda_matrix(e: &RealEigen, n: usize) -> JointMatrix {
        let mut m = JointMatrix::zeros(n);
        for b in e.blocks() {
            match *b {
                EigenBlock::Real { k, lambda } => m.set(k, k, lambda),
                EigenBlock::Pair {
                    k,
                    lambda: Complex { re: a, im: b },
                } => {
                    m.set(k, k, a);
                    m.set(k, k + 1, b);
                    m.set(k + 1, k, -b);
                    m.set(k + 1, k + 1, a);
                }
            }
        }
        m
    }

    fn product(a: &JointMatrix, b: &JointMatrix) -> JointMatrix {
        let n = a.dim();
        JointMatrix::from_fn(n, |i, j| (0..n).map(|l| a.get(i, l) * b.get(l, j)).sum())
    }

    #[test]
    fn the_form_reproduces_random_matrices() {
        let mut rng = StdRng::seed_from_u64(17);
        let mut pairs = 0;
        let mut real_blocks = 0;
        for trial in 0..600 {
            let n = 1 + trial % 12;
            let a = match trial % 3 {
                0 => JointMatrix::from_fn(n, |_, _| rng.random_range(-1.0..1.0)),
                // Symmetric: real eigenvalues, often left in 2 x 2 Schur blocks.
                1 => {
                    let b = JointMatrix::from_fn(n, |_, _| rng.random_range(-1.0..1.0));
                    b.add_scaled(1.0, &b.transpose())
                }
                // Skew plus a little: complex pairs.
                _ => {
                    let b = JointMatrix::from_fn(n, |_, _| rng.random_range(-1.0..1.0));
                    let d =
                        JointMatrix::from_fn(n, |i, j| if i == j { 0.1 * i as f64 } else { 0.0 });
                    b.add_scaled(-1.0, &b.transpose()).add_scaled(1.0, &d)
                }
            };
            let split = RealSchur::new(&a).unwrap();
            // The symmetric matrices again with two real eigenvalues in one 2 x 2 block.
            let coupled = (trial % 3 == 1 && n >= 2)
                .then(|| split.with_real_block(trial % (n - 1), 0.3 + 0.1 * (trial % 7) as f64))
                .flatten();
            for schur in [Some(split), coupled].into_iter().flatten() {
                real_blocks += (0..schur.blocks().len())
                    .filter(|&i| {
                        let (k, size) = schur.blocks()[i];
                        size == 2
                            && complex_pair_of_block(
                                schur.t().get(k, k),
                                schur.t().get(k, k + 1),
                                schur.t().get(k + 1, k),
                                schur.t().get(k + 1, k + 1),
                            )
                            .is_none()
                    })
                    .count();
                let Some(e) = RealEigen::new(&schur) else {
                    panic!("trial {trial}: refused {a:?}");
                };
                pairs += e
                    .blocks()
                    .iter()
                    .filter(|b| matches!(b, EigenBlock::Pair { .. }))
                    .count();
                let p = e.p_transpose().transpose();
                let p_inv = e.p_inverse_transpose().transpose();
                let scale = a.max_abs();
                let ap = product(&a, &p);
                let pl = product(&p, &lambda_matrix(&e, n));
                assert!(
                    ap.add_scaled(-1.0, &pl).max_abs() < 1e-12 * scale,
                    "trial {trial}: A P != P Lambda"
                );
                let identity = product(&p_inv, &p);
                assert!(
                    identity
                        .add_scaled(-1.0, &JointMatrix::identity(n))
                        .max_abs()
                        < 1e-10,
                    "trial {trial}: P^-1 P != I"
                );
            }
        }
        assert!(pairs > 100, "{pairs} complex pairs");
        assert!(real_blocks > 10, "{real_blocks} real 2 x 2 Schur blocks");
    }

    #[test]
    fn repeated_eigenvalues_are_refused() {
        // A Jordan block, a repeated eigenvalue with two eigenvectors, and zero.
        let jordan = JointMatrix::from_fn(3, |i, j| match (i, j) {
            (0, 0) | (1, 1) => 0.3,
            (0, 1) => 1.0,
            (2, 2) => -0.5,
            _ => 0.0,
        });
        let repeated = JointMatrix::from_diagonal(&crate::linalg::JointVector::from_fn(3, |i| {
            [2.0, -1.0, 2.0][i]
        }));
        for a in [jordan, repeated, JointMatrix::zeros(4)] {
            let schur = RealSchur::new(&a).unwrap();
            assert!(RealEigen::new(&schur).is_none(), "{a:?}");
        }
        // Nearly defective: accepted while the eigenvector condition stays below the bound,
        // refused by the bound beyond it (no division by zero here).
        let near_jordan =
            |gap: f64| JointMatrix::from_fn(2, |i, j| [[0.3, 1.0], [0.0, 0.3 + gap]][i][j]);
        assert!(RealEigen::new(&RealSchur::new(&near_jordan(1e-6)).unwrap()).is_some());
        assert!(RealEigen::new(&RealSchur::new(&near_jordan(1e-10)).unwrap()).is_none());
    }
}
