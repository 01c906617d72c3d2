//! LU factorization with partial pivoting of a general square joint-space matrix, and its
//! inverse by Gauss-Jordan elimination.

use super::joint_matrix::JointMatrix;
use super::joint_vector::{axpy_lanes, JointVector, MAX_JOINTS};

/// `P A = L U` with unit-diagonal `L` stored below the diagonal of `lu`.
#[derive(Clone, Copy, Debug)]
pub struct Lu {
    lu: JointMatrix,
    perm: [usize; MAX_JOINTS],
}

impl Lu {
    /// Factors `a`; `None` when a pivot is zero or not finite (singular `a`).
    pub fn new(a: &JointMatrix) -> Option<Lu> {
        let n = a.dim();
        let mut lu = *a;
        let mut perm = [0usize; MAX_JOINTS];
        for (i, p) in perm.iter_mut().enumerate().take(n) {
            *p = i;
        }
        for k in 0..n {
            let (mut best, mut best_abs) = (k, lu.get(k, k).abs());
            for i in (k + 1)..n {
                if lu.get(i, k).abs() > best_abs {
                    best = i;
                    best_abs = lu.get(i, k).abs();
                }
            }
            if !(best_abs > 0.0 && best_abs.is_finite()) {
                return None;
            }
            if best != k {
                perm.swap(k, best);
                for j in 0..n {
                    let t = lu.get(k, j);
                    lu.set(k, j, lu.get(best, j));
                    lu.set(best, j, t);
                }
            }
            let pivot = lu.get(k, k);
            for i in (k + 1)..n {
                let f = lu.get(i, k) / pivot;
                lu.set(i, k, f);
                for j in (k + 1)..n {
                    lu.add_to(i, j, -f * lu.get(k, j));
                }
            }
        }
        Some(Lu { lu, perm })
    }

    /// Solves `A x = b`.
    pub fn solve(&self, b: &JointVector) -> JointVector {
        let n = self.lu.dim();
        let mut x = JointVector::from_fn(n, |i| b[self.perm[i]]);
        for i in 0..n {
            let row = self.lu.row(i);
            let s: f64 = row[..i].iter().zip(&x[..i]).map(|(l, x)| l * x).sum();
            x[i] -= s;
        }
        for i in (0..n).rev() {
            let row = self.lu.row(i);
            let s: f64 = row[i + 1..]
                .iter()
                .zip(&x[i + 1..])
                .map(|(u, x)| u * x)
                .sum();
            x[i] = (x[i] - s) / row[i];
        }
        x
    }
}

/// `a^{-1}` by Gauss-Jordan elimination with partial pivoting (Golub and Van Loan, *Matrix
/// Computations*, 4th ed., §3.2, §3.4), row operations on whole rows; `None` when a pivot is
/// zero or not finite (singular `a`).
pub fn inverse(a: &JointMatrix) -> Option<JointMatrix> {
    let n = a.dim();
    let mut left = *a;
    let mut right = JointMatrix::identity(n);
    for k in 0..n {
        let rows = left.rows_mut();
        let pivot_row = (k..n).max_by(|&i, &j| rows[i][k].abs().total_cmp(&rows[j][k].abs()))?;
        let pivot = rows[pivot_row][k];
        if !(pivot != 0.0 && pivot.is_finite()) {
            return None;
        }
        rows.swap(k, pivot_row);
        right.rows_mut().swap(k, pivot_row);
        let scale = 1.0 / pivot;
        for v in &mut rows[k] {
            *v *= scale;
        }
        for v in &mut right.rows_mut()[k] {
            *v *= scale;
        }
        let (pivot_left, pivot_right) = (rows[k], right.rows_mut()[k]);
        for i in (0..n).filter(|&i| i != k) {
            let f = -left.rows_mut()[i][k];
            axpy_lanes(&mut left.rows_mut()[i], f, &pivot_left, n);
            axpy_lanes(&mut right.rows_mut()[i], f, &pivot_right, n);
        }
    }
    right.is_finite().then_some(right)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn solves_a_system_that_needs_pivoting() {
        let a = JointMatrix::from_fn(3, |i, j| {
            [[0.0, 2.0, 1.0], [1.0, 1.0, 0.0], [3.0, 0.0, 1.0]][i][j]
        });
        let x_true = JointVector::from_slice(&[1.0, -2.0, 0.5]).unwrap();
        let b = a.mul_vector(&x_true);
        let x = Lu::new(&a).unwrap().solve(&b);
        assert!(x.sub(&x_true).max_abs() < 1e-14, "{x:?}");
    }

    #[test]
    fn the_inverse_times_the_matrix_is_the_identity() {
        let a = JointMatrix::from_fn(5, |i, j| {
            ((i * 5 + j * 3) as f64 * 0.7).sin() + (i == j) as u8 as f64
        });
        let inv = inverse(&a).unwrap();
        for i in 0..5 {
            for j in 0..5 {
                let p: f64 = (0..5).map(|k| inv.get(i, k) * a.get(k, j)).sum();
                assert!(
                    (p - if i == j { 1.0 } else { 0.0 }).abs() < 1e-14,
                    "({i}, {j}): {p}"
                );
            }
        }
    }

    #[test]
    fn reports_a_singular_matrix() {
        let a = JointMatrix::from_fn(2, |i, j| [[1.0, 2.0], [2.0, 4.0]][i][j]);
        assert!(Lu::new(&a).is_none());
        assert!(inverse(&a).is_none());
    }
}
