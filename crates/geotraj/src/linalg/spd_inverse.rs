//! The inverse of a symmetric positive definite joint-space matrix by Gauss-Jordan
//! elimination in place, without pivoting: the collocation preconditioner's `G^{-1}` at
//! every node.
//!
//! For a symmetric positive definite `A` the pivot at step `k` is the leading entry of a Schur
//! complement of `A`, hence positive, and elimination without pivoting is stable (Higham,
//! *Accuracy and Stability of Numerical Algorithms*, 2nd ed., §9.3 for Gaussian elimination,
//! §14.4 for Gauss-Jordan). It costs `n^3` multiplications in `n (n - 1)` row updates of fixed
//! width, which vectorize: cheaper than a Cholesky factor and its inverse.

use super::cholesky::NotPositiveDefinite;
use super::instruction_set::fastest;
use super::joint_matrix::JointMatrix;

/// The inverse of a symmetric positive definite matrix with its conditioning (the tests' form
/// of [`spd_inverse_in_place`]).
#[cfg(test)]
#[derive(Clone, Copy, Debug)]
pub struct SpdInverse {
    /// `A^{-1}`, symmetric to rounding (not exactly).
    pub inverse: JointMatrix,
    /// `min_k (p_k / A_kk) / max_k (p_k / A_kk)` over the pivots `p_k`: the pivots are the
    /// squares of the Cholesky factor's diagonal, so this is the reciprocal condition estimate
    /// of the Jacobi-scaled `D A D` that `metric::MetricFactor` makes (1 for `n = 0`).
    pub reciprocal_condition: f64,
}

/// `A^{-1}` for a symmetric positive definite `a`; fails with the step whose pivot is not
/// positive and finite, or so small that its reciprocal overflows (then `a` is not positive
/// definite, or numerically singular).
#[cfg(test)]
pub fn spd_inverse(a: &JointMatrix) -> Result<SpdInverse, NotPositiveDefinite> {
    let mut inverse = *a;
    let reciprocal_condition = spd_inverse_in_place(&mut inverse)?;
    Ok(SpdInverse {
        inverse,
        reciprocal_condition,
    })
}

/// The inverse in place: `m` becomes `m^{-1}` and the result is
/// `min_k (p_k / A_kk) / max_k (p_k / A_kk)` over the pivots `p_k` (the pivots are the squares of
/// the Cholesky factor's diagonal, so this is the reciprocal condition estimate of the
/// Jacobi-scaled `D A D` that `metric::MetricFactor` makes; 1 for `n = 0`). On failure `m` holds a partial elimination.
pub fn spd_inverse_in_place(m: &mut JointMatrix) -> Result<f64, NotPositiveDefinite> {
    fastest!(spd_inverse_in_place_kernel(m))
}

/// [`spd_inverse_in_place`], compiled into each copy of
/// [`crate::linalg::instruction_set`]'s kernels.
#[inline(always)]
fn spd_inverse_in_place_kernel(m: &mut JointMatrix) -> Result<f64, NotPositiveDefinite> {
    match m.dim() {
        0..=4 => gauss_jordan_in_lanes::<4>(m),
        5..=8 => gauss_jordan_in_lanes::<8>(m),
        _ => gauss_jordan_in_lanes::<{ crate::linalg::MAX_JOINTS }>(m),
    }
}

/// The elimination with each row update over the first `W >= n` lanes of the rows (entries
/// past `n` are zero in every row and stay so).
#[inline(always)]
fn gauss_jordan_in_lanes<const W: usize>(m: &mut JointMatrix) -> Result<f64, NotPositiveDefinite> {
    let n = m.dim();
    let mut diagonal = [0.0; crate::linalg::MAX_JOINTS];
    for (k, d) in diagonal.iter_mut().enumerate().take(n) {
        *d = m.get(k, k);
    }
    let rows = m.rows_mut();
    let (mut lo, mut hi) = (f64::INFINITY, 0.0_f64);
    for k in 0..n {
        let p = rows[k][k];
        // Positive and finite (NaN fails both comparisons), in two comparisons.
        if !(p > 0.0 && p < f64::INFINITY) {
            return Err(NotPositiveDefinite { pivot: k, value: p });
        }
        let scaled = p / diagonal[k];
        lo = lo.min(scaled);
        hi = hi.max(scaled);
        // Row k becomes (row k with a 1 at k) / p; every other row i loses a_ik of it.
        let r = 1.0 / p;
        if r == f64::INFINITY {
            // A subnormal pivot: numerically singular (and `0 * inf` would put NaN in the
            // lanes past `n`).
            return Err(NotPositiveDefinite { pivot: k, value: p });
        }
        rows[k][k] = 1.0;
        let mut pivot_row = [0.0; W];
        for (x, y) in pivot_row.iter_mut().zip(rows[k].iter_mut()) {
            *y *= r;
            *x = *y;
        }
        for (i, row) in rows.iter_mut().enumerate() {
            if i != k {
                let f = -row[k];
                row[k] = 0.0;
                for l in 0..W {
                    row[l] += f * pivot_row[l];
                }
            }
        }
    }
    Ok(if n == 0 { 1.0 } else { lo / hi })
}

#[cfg(test)]
mod tests {
    use super::*;
    use rand::{RngExt, SeedableRng};

    #[test]
    fn seeded_random_spd_matrices_are_inverted() {
        let mut rng = rand::rngs::StdRng::seed_from_u64(11);
        for case in 0..300 {
            let n = 1 + case % crate::linalg::MAX_JOINTS;
            // A = B B^T + 0.1 I, scaled over eight orders of magnitude.
            let b = JointMatrix::from_fn(n, |_, _| rng.random_range(-1.0..1.0));
            let scale = 10f64.powi(rng.random_range(-4..=4));
            let a = JointMatrix::from_fn(n, |i, j| {
                let bbt: f64 = (0..n).map(|k| b.get(i, k) * b.get(j, k)).sum();
                scale * (bbt + if i == j { 0.1 } else { 0.0 })
            });
            let result = spd_inverse(&a).unwrap();
            let inv = result.inverse;
            // The same estimate as the Cholesky factor's (MetricFactor's).
            let mut l = a;
            crate::linalg::cholesky::factor_in_place(&mut l).unwrap();
            let scaled: Vec<f64> = (0..n)
                .map(|i| l.get(i, i) * l.get(i, i) / a.get(i, i))
                .collect();
            let expected = scaled.iter().cloned().fold(f64::INFINITY, f64::min)
                / scaled.iter().cloned().fold(0.0, f64::max);
            assert!(
                (result.reciprocal_condition - expected).abs() < 1e-10 * expected,
                "case {case}"
            );
            for i in 0..n {
                for j in 0..n {
                    let p: f64 = (0..n).map(|k| a.get(i, k) * inv.get(k, j)).sum();
                    let id = if i == j { 1.0 } else { 0.0 };
                    assert!(
                        (p - id).abs() < 1e-11,
                        "case {case}: (A A^-1)[{i}][{j}] = {p}"
                    );
                }
            }
        }
    }

    #[test]
    fn indefinite_and_non_finite_matrices_are_refused() {
        let indefinite = JointMatrix::from_fn(2, |i, j| if i == j { 1.0 } else { 2.0 });
        assert_eq!(spd_inverse(&indefinite).unwrap_err().pivot, 1);
        let nan = JointMatrix::from_fn(3, |i, j| {
            if i == 2 && j == 2 {
                f64::NAN
            } else {
                (i == j) as u8 as f64
            }
        });
        assert_eq!(spd_inverse(&nan).unwrap_err().pivot, 2);
        assert!(spd_inverse(&JointMatrix::zeros(2)).is_err());
    }
}
