//! The real Schur form `A = Q T Q^T` of a small joint-space matrix, and solves with the shifted
//! matrices `I - lambda T` (`lambda` real or complex) by block back substitution: the
//! collocation preconditioner's systems `(I - lambda A) z = r`, one per eigenvalue `lambda` of
//! the grid's drift operator, all from one decomposition of `A` (Golub and Van Loan,
//! *Matrix Computations*, 4th ed., §7.4 for the form, computed by nalgebra's [`Schur`], §7.6.3
//! for its use in Sylvester equations).

use super::complex::{complex_inverse_2x2, is_finite, real, Complex};
use super::instruction_set::fastest;
use super::joint_matrix::JointMatrix;
use super::joint_vector::MAX_JOINTS;
use nalgebra::Schur;

/// The bound on the QR iterations of the Schur form, per row of the matrix (LAPACK's `hseqr`
/// allows 30).
const MAX_ITERATIONS_PER_ROW: usize = 30;

/// `A = Q T Q^T` with `Q` orthogonal and `T` upper quasi-triangular: 1 x 1 and 2 x 2 diagonal
/// blocks, zero below them.
#[derive(Clone, Debug)]
pub struct RealSchur {
    n: usize,
    q: JointMatrix,
    t: JointMatrix,
    /// The diagonal blocks of `T` as (first row, size 1 or 2), in order.
    blocks: [(usize, usize); MAX_JOINTS],
    block_count: usize,
}

/// The inverses of the diagonal blocks of `I - lambda T` for one `lambda`, for
/// [`RealSchur::solve_shifted`] and [`RealSchur::solve_shifted_real`].
#[derive(Clone, Copy, Debug)]
pub struct ShiftedBlocks {
    lambda: Complex,
    /// Per block of `T`, its inverse row-major (`[0]` alone for a 1 x 1 block).
    inverse: [[Complex; 4]; MAX_JOINTS],
}

impl RealSchur {
    /// The decomposition of `a`; `None` when the Schur iteration does not converge, the
    /// result is not finite, or `T` is not quasi-triangular (two adjacent non-zero
    /// sub-diagonal entries).
    pub fn new(a: &JointMatrix) -> Option<RealSchur> {
        fastest!(RealSchur::new_kernel(a))
    }

    /// [`RealSchur::new`], compiled into each copy of [`crate::linalg::instruction_set`]'s
    /// kernels.
    #[inline(always)]
    fn new_kernel(a: &JointMatrix) -> Option<RealSchur> {
        let n = a.dim();
        let scale = a.max_abs();
        if !scale.is_finite() {
            return None;
        }
        let (q, t) =
            Schur::try_new(a.to_dmatrix(), f64::EPSILON, MAX_ITERATIONS_PER_ROW * n)?.unpack();
        RealSchur::from_form(
            &JointMatrix::from_fn(n, |i, j| q[(i, j)]),
            &JointMatrix::from_fn(n, |i, j| t[(i, j)]),
            scale,
        )
    }

    /// The form with the orthogonal `q` and the quasi-triangular `t`: its diagonal blocks
    /// found (a sub-diagonal entry above `1e-14 scale` joins two rows into a block) and `t`
    /// made zero below them. `None` as for [`RealSchur::new`].
    fn from_form(q: &JointMatrix, t: &JointMatrix, scale: f64) -> Option<RealSchur> {
        let n = t.dim();
        let tiny = 1e-14 * scale;
        let t = |i: usize, j: usize| t.get(i, j);
        let mut blocks = [(0, 0); MAX_JOINTS];
        let mut block_count = 0;
        let mut k = 0;
        while k < n {
            let size = if k + 1 < n && t(k + 1, k).abs() > tiny {
                if k + 2 < n && t(k + 2, k + 1).abs() > tiny {
                    return None;
                }
                2
            } else {
                1
            };
            blocks[block_count] = (k, size);
            block_count += 1;
            k += size;
        }
        let mut tq = JointMatrix::zeros(n);
        for &(start, size) in &blocks[..block_count] {
            for i in start..start + size {
                for j in start..n {
                    tq.set(i, j, t(i, j));
                }
            }
        }
        if !q.is_finite() || !tq.is_finite() {
            return None;
        }
        Some(RealSchur {
            n,
            q: *q,
            t: tq,
            blocks,
            block_count,
        })
    }

    /// The form with the rows and columns `k` and `k + 1` of `T` (two 1 x 1 blocks) turned
    /// by the plane rotation of angle `angle`, `T <- G^T T G`, `Q <- Q G`: the same
    /// decomposition with a real 2 x 2 block, which [`RealSchur::new`] does not return (its
    /// Schur iteration splits such blocks), for the tests of the code that reads one.
    #[cfg(test)]
    pub(crate) fn with_real_block(&self, k: usize, angle: f64) -> Option<RealSchur> {
        let n = self.n;
        let (s, c) = angle.sin_cos();
        let turn = |m: &JointMatrix, left: bool, right: bool| {
            let mut m = *m;
            if left {
                // G^T m on rows k, k + 1.
                for j in 0..n {
                    let (x, y) = (m.get(k, j), m.get(k + 1, j));
                    m.set(k, j, c * x - s * y);
                    m.set(k + 1, j, s * x + c * y);
                }
            }
            if right {
                // m G on columns k, k + 1.
                for i in 0..n {
                    let (x, y) = (m.get(i, k), m.get(i, k + 1));
                    m.set(i, k, c * x - s * y);
                    m.set(i, k + 1, s * x + c * y);
                }
            }
            m
        };
        RealSchur::from_form(
            &turn(&self.q, false, true),
            &turn(&self.t, true, true),
            self.t.max_abs(),
        )
    }

    /// `Q`, orthogonal.
    pub fn q(&self) -> &JointMatrix {
        &self.q
    }

    /// `T`, upper quasi-triangular.
    pub fn t(&self) -> &JointMatrix {
        &self.t
    }

    /// The diagonal blocks of `T` as (first row, size 1 or 2), in order.
    pub fn blocks(&self) -> &[(usize, usize)] {
        &self.blocks[..self.block_count]
    }

    /// The inverted diagonal blocks of `I - lambda T`; `None` when one is singular (or its
    /// inverse not finite): `1 / lambda` is then an eigenvalue of `A`.
    pub fn shifted(&self, lambda: Complex) -> Option<ShiftedBlocks> {
        let mut inverse = [[real(0.0); 4]; MAX_JOINTS];
        let entry = |i: usize, j: usize| -> Complex {
            let x = self.t.get(i, j);
            let one = if i == j { 1.0 } else { 0.0 };
            Complex::new(one - lambda.re * x, -lambda.im * x)
        };
        for (inv, &(s, size)) in inverse.iter_mut().zip(&self.blocks[..self.block_count]) {
            if size == 1 {
                inv[0] = entry(s, s).inv();
            } else {
                *inv = complex_inverse_2x2([
                    entry(s, s),
                    entry(s, s + 1),
                    entry(s + 1, s),
                    entry(s + 1, s + 1),
                ]);
            }
            if !inv.iter().all(|&z| is_finite(z)) {
                return None;
            }
        }
        Some(ShiftedBlocks { lambda, inverse })
    }

    /// Solves `(I - lambda T) z = b` in place (`re`, `im`: the parts of `b`, then of `z`;
    /// length `n`) by back substitution over the blocks:
    /// `z_b = (I - lambda T_bb)^{-1} (b_b + lambda sum_{j after b} T_bj z_j)`.
    pub fn solve_shifted(&self, shift: &ShiftedBlocks, re: &mut [f64], im: &mut [f64]) {
        let n = self.n;
        let (lr, li) = (shift.lambda.re, shift.lambda.im);
        for (inv, &(s, size)) in shift.inverse[..self.block_count]
            .iter()
            .zip(&self.blocks[..self.block_count])
            .rev()
        {
            let mut rhs = [real(0.0); 2];
            for (r, i) in rhs.iter_mut().zip(s..s + size) {
                let row = &self.t.row(i)[s + size..n];
                let (mut sr, mut si) = (0.0, 0.0);
                for ((t, zr), zi) in row.iter().zip(&re[s + size..n]).zip(&im[s + size..n]) {
                    sr += t * zr;
                    si += t * zi;
                }
                // b_i + lambda (sr + i si).
                *r = Complex::new(re[i] + lr * sr - li * si, im[i] + lr * si + li * sr);
            }
            if size == 1 {
                let z = inv[0] * rhs[0];
                (re[s], im[s]) = (z.re, z.im);
            } else {
                let z0 = inv[0] * rhs[0] + inv[1] * rhs[1];
                let z1 = inv[2] * rhs[0] + inv[3] * rhs[1];
                (re[s], im[s]) = (z0.re, z0.im);
                (re[s + 1], im[s + 1]) = (z1.re, z1.im);
            }
        }
    }

    /// Solves `(I - t T) z = b` in place for a real shift `t` (the blocks of
    /// [`RealSchur::shifted`] at `(t, 0)`).
    pub fn solve_shifted_real(&self, shift: &ShiftedBlocks, b: &mut [f64]) {
        let n = self.n;
        let t = shift.lambda.re;
        for (inv, &(s, size)) in shift.inverse[..self.block_count]
            .iter()
            .zip(&self.blocks[..self.block_count])
            .rev()
        {
            let mut rhs = [0.0; 2];
            for (r, i) in rhs.iter_mut().zip(s..s + size) {
                let row = &self.t.row(i)[s + size..n];
                let sum: f64 = row.iter().zip(&b[s + size..n]).map(|(x, z)| x * z).sum();
                *r = b[i] + t * sum;
            }
            if size == 1 {
                b[s] = inv[0].re * rhs[0];
            } else {
                b[s] = inv[0].re * rhs[0] + inv[1].re * rhs[1];
                b[s + 1] = inv[2].re * rhs[0] + inv[3].re * rhs[1];
            }
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn sample(n: usize, seed: f64) -> JointMatrix {
        JointMatrix::from_fn(n, |i, j| {
            ((i * 7 + j * 3) as f64 * seed).sin() + 0.2 * (i as f64 - j as f64)
        })
    }

    #[test]
    fn the_form_reproduces_the_matrix_with_an_orthogonal_q() {
        for n in [1, 2, 5, 7, 12] {
            let (err, orth) = check(&sample(n, 0.7));
            assert!(err < 1e-13 && orth < 1e-14, "n {n}: {err:e} {orth:e}");
        }
    }

    /// `(I - lambda T) z` for complex `z`.
    fn shifted_product(
        t: &JointMatrix,
        lambda: Complex,
        zr: &[f64],
        zi: &[f64],
    ) -> (Vec<f64>, Vec<f64>) {
        let n = t.dim();
        let mut out = (zr.to_vec(), zi.to_vec());
        for i in 0..n {
            let sr: f64 = (0..n).map(|j| t.get(i, j) * zr[j]).sum();
            let si: f64 = (0..n).map(|j| t.get(i, j) * zi[j]).sum();
            out.0[i] -= lambda.re * sr - lambda.im * si;
            out.1[i] -= lambda.re * si + lambda.im * sr;
        }
        out
    }

    #[test]
    fn shifted_solves_invert_the_shifted_matrix() {
        for n in [1, 3, 7, 12] {
            let s = RealSchur::new(&sample(n, 1.3)).unwrap();
            let zr: Vec<f64> = (0..n).map(|i| (i as f64 * 0.9).cos()).collect();
            let zi: Vec<f64> = (0..n).map(|i| (i as f64 * 0.4).sin() - 0.3).collect();
            for lambda in [(0.37, 0.0), (-0.2, 0.45), (0.05, -1.7)].map(|(x, y)| Complex::new(x, y))
            {
                let (mut re, mut im) = shifted_product(s.t(), lambda, &zr, &zi);
                let shift = s.shifted(lambda).unwrap();
                s.solve_shifted(&shift, &mut re, &mut im);
                for i in 0..n {
                    assert!(
                        (re[i] - zr[i]).abs() + (im[i] - zi[i]).abs() < 1e-12,
                        "n {n}"
                    );
                }
                if lambda.im == 0.0 {
                    let (mut b, _) = shifted_product(s.t(), lambda, &zr, &vec![0.0; n]);
                    s.solve_shifted_real(&shift, &mut b);
                    for i in 0..n {
                        assert!((b[i] - zr[i]).abs() < 1e-12, "n {n}, real shift");
                    }
                }
            }
        }
    }

    /// `|Q T Q^T - A|_max / |A|_max`, `|Q^T Q - I|_max` and whether `T` is zero below its
    /// blocks.
    fn check(a: &JointMatrix) -> (f64, f64) {
        let n = a.dim();
        let s = RealSchur::new(a).unwrap_or_else(|| panic!("no Schur form of {a:?}"));
        let (q, t) = (s.q(), s.t());
        let (mut err, mut orth) = (0.0_f64, 0.0_f64);
        for i in 0..n {
            for j in 0..n {
                let qtq: f64 = (0..n)
                    .map(|k| {
                        (0..n)
                            .map(|l| q.get(i, k) * t.get(k, l) * q.get(j, l))
                            .sum::<f64>()
                    })
                    .sum();
                err = err.max((qtq - a.get(i, j)).abs());
                let qq: f64 = (0..n).map(|k| q.get(k, i) * q.get(k, j)).sum();
                orth = orth.max((qq - if i == j { 1.0 } else { 0.0 }).abs());
                if i > j + 1 || (i == j + 1 && s.blocks[..s.block_count].iter().all(|b| b.0 != j)) {
                    assert_eq!(t.get(i, j), 0.0, "T[{i}][{j}] outside the blocks of {a:?}");
                }
            }
        }
        (err / a.max_abs().max(f64::MIN_POSITIVE), orth)
    }

    #[test]
    fn seeded_random_matrices_of_every_size_and_kind_decompose() {
        use rand::{RngExt, SeedableRng};
        let mut rng = rand::rngs::StdRng::seed_from_u64(5);
        for case in 0..600 {
            let n = 1 + case % MAX_JOINTS;
            let scale = 10f64.powi(rng.random_range(-6..=6));
            let a = match case % 5 {
                // General.
                0 | 1 => JointMatrix::from_fn(n, |_, _| scale * rng.random_range(-1.0..1.0)),
                // Symmetric: real eigenvalues.
                2 => {
                    let b = JointMatrix::from_fn(n, |_, _| rng.random_range(-1.0..1.0));
                    JointMatrix::from_fn(n, |i, j| scale * (b.get(i, j) + b.get(j, i)))
                }
                // Skew: imaginary pairs.
                3 => {
                    let b = JointMatrix::from_fn(n, |_, _| rng.random_range(-1.0..1.0));
                    JointMatrix::from_fn(n, |i, j| scale * (b.get(i, j) - b.get(j, i)))
                }
                // A Jordan-like block plus a small perturbation: repeated eigenvalues.
                _ => JointMatrix::from_fn(n, |i, j| {
                    let jordan = if i == j {
                        2.0
                    } else if j == i + 1 {
                        1.0
                    } else {
                        0.0
                    };
                    scale * (jordan + 1e-9 * rng.random_range(-1.0..1.0))
                }),
            };
            let (err, orth) = check(&a);
            assert!(err < 1e-13 && orth < 1e-13, "case {case}: {err:e} {orth:e}");
        }
        // The zero matrix and a diagonal one are already in Schur form.
        assert_eq!(check(&JointMatrix::zeros(7)).1, 0.0);
        let d = JointMatrix::from_fn(4, |i, j| if i == j { i as f64 } else { 0.0 });
        assert_eq!(check(&d), (0.0, 0.0));
    }

    #[test]
    fn a_shift_at_an_eigenvalue_is_refused() {
        // A = diag(2, 0.5): I - lambda A is singular at lambda = 1/2.
        let a = JointMatrix::from_fn(2, |i, j| if i == j { [2.0, 0.5][i] } else { 0.0 });
        let s = RealSchur::new(&a).unwrap();
        assert!(s.shifted(real(0.5)).is_none());
        assert!(s.shifted(Complex::new(0.3, 0.1)).is_some());
        let bad = JointMatrix::from_fn(2, |_, _| f64::NAN);
        assert!(RealSchur::new(&bad).is_none());
    }
}
