//! A square joint-space matrix with fixed capacity, stored inline (no heap).

use super::joint_vector::{axpy_lanes, max_or_nan, JointVector, MAX_JOINTS};
use nalgebra::{DMatrix, DVector};

/// An `n x n` matrix, `n <= MAX_JOINTS`, stored inline, row-major. The storage outside the
/// `n x n` block is zero: every method keeps it so for finite scale factors (`set` and
/// `add_to` outside the block are caught in debug builds), as does
/// [`crate::dynamics::mass_matrix`] for a finite `q`, and the lane-wise products and `==` read
/// it.
#[derive(Clone, Copy, PartialEq)]
pub struct JointMatrix {
    n: usize,
    data: [[f64; MAX_JOINTS]; MAX_JOINTS],
}

impl JointMatrix {
    /// The `n x n` zero matrix.
    ///
    /// # Panics
    /// If `n > MAX_JOINTS`.
    pub fn zeros(n: usize) -> Self {
        assert!(
            n <= MAX_JOINTS,
            "{n} joints exceed MAX_JOINTS = {MAX_JOINTS}"
        );
        JointMatrix {
            n,
            data: [[0.0; MAX_JOINTS]; MAX_JOINTS],
        }
    }

    /// The `n x n` identity.
    pub fn identity(n: usize) -> Self {
        let mut m = JointMatrix::zeros(n);
        for i in 0..n {
            m.data[i][i] = 1.0;
        }
        m
    }

    /// A diagonal matrix.
    pub fn from_diagonal(d: &JointVector) -> Self {
        let mut m = JointMatrix::zeros(d.len());
        for (i, x) in d.iter().enumerate() {
            m.data[i][i] = *x;
        }
        m
    }

    /// `n x n` entries `f(row, col)`.
    pub fn from_fn(n: usize, mut f: impl FnMut(usize, usize) -> f64) -> Self {
        let mut m = JointMatrix::zeros(n);
        for i in 0..n {
            for j in 0..n {
                m.data[i][j] = f(i, j);
            }
        }
        m
    }

    /// Number of rows (= columns).
    pub fn dim(&self) -> usize {
        self.n
    }

    /// Entry `(row, col)`.
    #[inline]
    pub fn get(&self, row: usize, col: usize) -> f64 {
        self.data[row][col]
    }

    /// Sets entry `(row, col)`.
    #[inline]
    pub fn set(&mut self, row: usize, col: usize, value: f64) {
        debug_assert!(
            row < self.n && col < self.n,
            "({row}, {col}) outside {}",
            self.n
        );
        self.data[row][col] = value;
    }

    /// Adds `value` to entry `(row, col)`.
    #[inline]
    pub fn add_to(&mut self, row: usize, col: usize, value: f64) {
        debug_assert!(
            row < self.n && col < self.n,
            "({row}, {col}) outside {}",
            self.n
        );
        self.data[row][col] += value;
    }

    /// The first `n` rows of the storage, each `MAX_JOINTS` wide (for in-place algorithms).
    pub(crate) fn rows_mut(&mut self) -> &mut [[f64; MAX_JOINTS]] {
        &mut self.data[..self.n]
    }

    /// Row `i` as a slice of length `n`.
    pub fn row(&self, i: usize) -> &[f64] {
        &self.data[i][..self.n]
    }

    /// `self * x`.
    pub fn mul_vector(&self, x: &JointVector) -> JointVector {
        JointVector::from_fn(self.n, |i| {
            self.row(i).iter().zip(x.iter()).map(|(a, b)| a * b).sum()
        })
    }

    /// `self^T * x`, as the combination `sum_i x_i row_i` of the rows: a fixed trip count per
    /// row that vectorizes (for a symmetric matrix, `self * x`). The sum runs over the rows in
    /// order from `0`, in lanes of 4, 8 or 12 chosen once for all rows.
    #[inline(always)]
    pub fn transpose_mul_vector(&self, x: &JointVector) -> JointVector {
        self.transpose_mul_vector_scaled(1.0, x)
    }

    /// `k self^T x`: [`JointMatrix::transpose_mul_vector`] with each entry multiplied by `k`
    /// at the end (for `k = -1` the same bits, negated).
    #[inline(always)]
    pub fn transpose_mul_vector_scaled(&self, k: f64, x: &JointVector) -> JointVector {
        #[inline(always)]
        fn lanes<const W: usize>(m: &JointMatrix, k: f64, x: &JointVector) -> JointVector {
            let mut acc = [0.0; W];
            for (row, xi) in m.data[..m.n].iter().zip(x.iter()) {
                for l in 0..W {
                    acc[l] += xi * row[l];
                }
            }
            // The first `n` lanes only: a NaN or an infinity in `x` makes `x_i * 0` NaN in
            // the others, and the storage past `n` must stay zero.
            JointVector::from_fn(m.n, |i| acc[i] * k)
        }
        debug_assert_eq!(self.n, x.len());
        match self.n {
            0..=4 => lanes::<4>(self, k, x),
            5..=8 => lanes::<8>(self, k, x),
            _ => lanes::<MAX_JOINTS>(self, k, x),
        }
    }

    /// `x^T self y`.
    pub fn quadratic_form(&self, x: &JointVector, y: &JointVector) -> f64 {
        x.dot(&self.mul_vector(y))
    }

    /// `self += k * other` over the first `n` rows, each in chunks of four lanes that
    /// vectorize (entries outside the `n x n` block are zero in every matrix).
    #[inline(always)]
    pub fn accumulate(&mut self, k: f64, other: &JointMatrix) {
        debug_assert_eq!(self.n, other.n);
        let n = self.n;
        for (a, b) in self.data[..n].iter_mut().zip(&other.data[..n]) {
            axpy_lanes(a, k, b, n);
        }
    }

    /// `self + k * other`.
    pub fn add_scaled(&self, k: f64, other: &JointMatrix) -> JointMatrix {
        JointMatrix::from_fn(self.n, |i, j| self.get(i, j) + k * other.get(i, j))
    }

    /// The transpose.
    pub fn transpose(&self) -> JointMatrix {
        JointMatrix::from_fn(self.n, |i, j| self.get(j, i))
    }

    /// Largest absolute entry; NaN when an entry is NaN.
    pub fn max_abs(&self) -> f64 {
        (0..self.n).fold(0.0, |m, i| {
            self.row(i).iter().fold(m, |m, x| max_or_nan(m, x.abs()))
        })
    }

    /// True when every entry is finite.
    pub fn is_finite(&self) -> bool {
        (0..self.n).all(|i| self.row(i).iter().all(|x| x.is_finite()))
    }

    /// Rows as nested `Vec`s (for output).
    pub fn to_rows(&self) -> Vec<Vec<f64>> {
        (0..self.n).map(|i| self.row(i).to_vec()).collect()
    }

    /// The matrix as an `nalgebra` one, for the decompositions `nalgebra` provides.
    pub fn to_dmatrix(&self) -> DMatrix<f64> {
        DMatrix::from_fn(self.n, self.n, |i, j| self.get(i, j))
    }

    /// `x` with `self x = b`, by LU factorization with partial pivoting (`nalgebra`'s
    /// [`nalgebra::linalg::LU`]; Golub and Van Loan, *Matrix Computations*, 4th ed., §3.4);
    /// `None` when `self` is singular or the matrix or the solution is not finite.
    ///
    /// # Panics
    /// If `b` does not have `self.dim()` values.
    pub fn solve(&self, b: &JointVector) -> Option<JointVector> {
        assert_eq!(b.len(), self.n, "JointMatrix::solve: vector length");
        if !self.is_finite() {
            return None;
        }
        let x = self
            .to_dmatrix()
            .lu()
            .solve(&DVector::from_column_slice(b))?;
        let x = JointVector::from_fn(self.n, |i| x[i]);
        x.is_finite().then_some(x)
    }

    /// `self^{-1}` by LU factorization with partial pivoting ([`JointMatrix::solve`]'s);
    /// `None` when `self` is singular or the matrix or its inverse is not finite.
    pub fn try_inverse(&self) -> Option<JointMatrix> {
        if !self.is_finite() {
            return None;
        }
        let inv = self.to_dmatrix().lu().try_inverse()?;
        let inv = JointMatrix::from_fn(self.n, |i, j| inv[(i, j)]);
        inv.is_finite().then_some(inv)
    }
}

impl std::fmt::Debug for JointMatrix {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.debug_list()
            .entries((0..self.n).map(|i| self.row(i)))
            .finish()
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// A matrix with distinct entries, for sizes that take every lane width (4, 8, 12).
    fn sample(n: usize) -> JointMatrix {
        JointMatrix::from_fn(n, |i, j| {
            (1 + i * n + j) as f64 * if (i + j) % 2 == 0 { 1.0 } else { -0.5 }
        })
    }

    #[test]
    fn the_scaled_product_is_the_product_scaled_to_the_bit_with_zero_padding() {
        for n in [1, 3, 4, 5, 7, 8, 9, 12] {
            let a = sample(n);
            let x = JointVector::from_fn(n, |i| 0.3 * i as f64 - 0.7);
            let bits = |v: &JointVector| v.lanes().map(f64::to_bits);
            let got = a.transpose_mul_vector_scaled(-1.0, &x);
            assert_eq!(
                bits(&got),
                bits(&a.transpose_mul_vector(&x).scaled(-1.0)),
                "n = {n}"
            );
            // A non-finite x puts NaN in its own entries only.
            for bad in [f64::NAN, f64::INFINITY] {
                let mut y = x;
                y[n - 1] = bad;
                let got = a.transpose_mul_vector_scaled(-1.0, &y);
                assert!(got.lanes()[n..].iter().all(|v| v.to_bits() == 0), "n = {n}");
            }
        }
    }

    #[test]
    fn transpose_mul_vector_and_accumulate_match_their_definitions() {
        for n in [1, 3, 4, 5, 7, 8, 9, 12] {
            let a = sample(n);
            let b = a.transpose();
            let x = JointVector::from_fn(n, |i| 0.25 * i as f64 - 1.0);
            let got = a.transpose_mul_vector(&x);
            let expected = b.mul_vector(&x);
            assert_eq!(got.len(), n);
            for i in 0..n {
                assert!((got[i] - expected[i]).abs() < 1e-12, "n = {n}, row {i}");
            }
            let mut c = a;
            c.accumulate(-2.0, &b);
            assert_eq!(c, a.add_scaled(-2.0, &b), "n = {n}");
            let mut y = x;
            y.accumulate(3.0, &expected);
            assert_eq!(y, x.add_scaled(3.0, &expected), "n = {n}");
        }
    }

    #[test]
    fn solves_a_system_that_needs_pivoting() {
        let a = JointMatrix::from_fn(3, |i, j| {
            [[0.0, 2.0, 1.0], [1.0, 1.0, 0.0], [3.0, 0.0, 1.0]][i][j]
        });
        let x_true = JointVector::from_slice(&[1.0, -2.0, 0.5]).unwrap();
        let b = a.mul_vector(&x_true);
        let x = a.solve(&b).unwrap();
        assert!(x.sub(&x_true).max_abs() < 1e-14, "{x:?}");
    }

    #[test]
    fn the_inverse_times_the_matrix_is_the_identity() {
        let a = JointMatrix::from_fn(5, |i, j| {
            ((i * 5 + j * 3) as f64 * 0.7).sin() + (i == j) as u8 as f64
        });
        let inv = a.try_inverse().unwrap();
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
        let b = JointVector::from_slice(&[1.0, 1.0]).unwrap();
        assert!(a.solve(&b).is_none());
        assert!(a.try_inverse().is_none());
    }
}
