//! Cholesky factorization `A = L L^T` of a symmetric positive definite joint-space matrix.

use super::joint_matrix::JointMatrix;
use super::joint_vector::{axpy_lanes, JointVector, MAX_JOINTS};

/// The lower-triangular factor `L` of `A = L L^T`.
#[derive(Clone, Copy, Debug)]
pub struct Cholesky {
    l: JointMatrix,
}

/// Why a matrix has no Cholesky factor.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct NotPositiveDefinite {
    /// The pivot (0-based) where `A` stopped being positive definite.
    pub pivot: usize,
    /// The value of the failed pivot `A_kk - sum L_kj^2` (not positive, or not finite).
    pub value: f64,
}

impl Cholesky {
    /// Factors the symmetric matrix `a` (only its lower triangle is read).
    /// Fails when a pivot is not positive and finite; near-singular but positive matrices are
    /// accepted (see `metric::MetricFactor` for a conditioning test).
    pub fn new(a: &JointMatrix) -> Result<Cholesky, NotPositiveDefinite> {
        Cholesky::from_matrix(*a)
    }

    /// Factors `a` in its own storage: the form of [`Cholesky::new`] that copies nothing.
    pub fn from_matrix(mut a: JointMatrix) -> Result<Cholesky, NotPositiveDefinite> {
        factor_in_place(&mut a)?;
        Ok(Cholesky { l: a })
    }

    /// The factor `L`.
    pub fn factor(&self) -> &JointMatrix {
        &self.l
    }

    /// Solves `A x = b`.
    pub fn solve(&self, b: &JointVector) -> JointVector {
        solve_factored(&self.l, b)
    }

    /// `A^{-1}`.
    pub fn inverse(&self) -> JointMatrix {
        inverse_factored(&self.l)
    }
}

/// Overwrites the symmetric matrix `a` (lower triangle read) with its Cholesky factor `L`
/// (upper triangle zeroed). The hot path uses this to avoid copying matrices.
pub fn factor_in_place(a: &mut JointMatrix) -> Result<(), NotPositiveDefinite> {
    let n = a.dim();
    let rows = a.rows_mut();
    for j in 0..n {
        let (above, from_j) = rows.split_at_mut(j);
        let _ = above;
        let (row_j, below) = from_j.split_first_mut().expect("j < n");
        let mut d = row_j[j];
        for x in &row_j[..j] {
            d -= x * x;
        }
        if !(d > 0.0 && d.is_finite()) {
            return Err(NotPositiveDefinite { pivot: j, value: d });
        }
        let djj = d.sqrt();
        row_j[j] = djj;
        // The upper triangle of row j is cleared so that the storage holds exactly L.
        for x in &mut row_j[j + 1..n] {
            *x = 0.0;
        }
        let lj = &row_j[..j];
        for row_i in below.iter_mut() {
            let mut s = row_i[j];
            for (x, y) in row_i[..j].iter().zip(lj) {
                s -= x * y;
            }
            row_i[j] = s / djj;
        }
    }
    Ok(())
}

/// Solves `L L^T x = b` for a factor `L` from [`factor_in_place`]. The `n` reciprocals of the
/// diagonal are taken first, independently of each other, so that the two substitutions (each a
/// chain of dependent steps) multiply instead of divide.
pub fn solve_factored(l: &JointMatrix, b: &JointVector) -> JointVector {
    let n = l.dim();
    let mut inv = [0.0; MAX_JOINTS];
    for (i, r) in inv.iter_mut().enumerate().take(n) {
        *r = 1.0 / l.get(i, i);
    }
    let mut x = *b;
    // L y = b, row by row.
    for i in 0..n {
        let row = l.row(i);
        let s = x[i]
            - row[..i]
                .iter()
                .zip(&x[..i])
                .map(|(a, y)| a * y)
                .sum::<f64>();
        x[i] = s * inv[i];
    }
    // L^T x = y, by rows of L too: once x_i is known, remove its share from x_0..x_{i-1}.
    for i in (0..n).rev() {
        let row = l.row(i);
        x[i] *= inv[i];
        let xi = x[i];
        for (xk, a) in x[..i].iter_mut().zip(&row[..i]) {
            *xk -= a * xi;
        }
    }
    x
}

/// `A^{-1} = L^{-T} L^{-1}` for a factor `L` from [`factor_in_place`], exactly symmetric:
/// `W = L^{-1}` by forward substitution on the columns of the identity, then
/// `A^{-1} = W^T W = sum_k w_k w_k^T` over the rows `w_k` of `W` (row updates of fixed
/// width, which vectorize). About `n^3 / 2` multiplications.
pub fn inverse_factored(l: &JointMatrix) -> JointMatrix {
    let n = l.dim();
    let mut inv_diag = [0.0; MAX_JOINTS];
    for (i, r) in inv_diag.iter_mut().enumerate().take(n) {
        *r = 1.0 / l.get(i, i);
    }
    // W = L^{-1}, lower triangular, row by row: W_i = (e_i - sum_{k < i} L_ik W_k) / L_ii.
    let mut w = [[0.0; MAX_JOINTS]; MAX_JOINTS];
    for i in 0..n {
        let mut row = [0.0; MAX_JOINTS];
        row[i] = 1.0;
        for (k, wk) in w.iter().enumerate().take(i) {
            axpy_lanes(&mut row, -l.get(i, k), wk, n);
        }
        for x in row.iter_mut() {
            *x *= inv_diag[i];
        }
        w[i] = row;
    }
    // A^{-1} = sum_k w_k w_k^T; row j of the sum gains w_kj w_k (w_kj = 0 for j > k).
    let mut inverse = JointMatrix::zeros(n);
    let rows = inverse.rows_mut();
    for (k, wk) in w.iter().enumerate().take(n) {
        for (row, &wkj) in rows.iter_mut().zip(wk).take(k + 1) {
            axpy_lanes(row, wkj, wk, n);
        }
    }
    inverse
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn solves_a_known_system() {
        // A = [[4, 2], [2, 3]], b = [2, 1] -> x = [0.5, 0].
        let a = JointMatrix::from_fn(2, |i, j| [[4.0, 2.0], [2.0, 3.0]][i][j]);
        let x = Cholesky::new(&a)
            .unwrap()
            .solve(&JointVector::from_slice(&[2.0, 1.0]).unwrap());
        assert!((x[0] - 0.5).abs() < 1e-15 && x[1].abs() < 1e-15, "{x:?}");
    }

    #[test]
    fn the_inverse_inverts_and_is_symmetric() {
        let n = 7;
        // A = B B^T + n I, with B a fixed pseudo-random matrix.
        let b = JointMatrix::from_fn(n, |i, j| ((3 * i + 7 * j) as f64).sin());
        let a = JointMatrix::from_fn(n, |i, j| {
            (0..n).map(|k| b.get(i, k) * b.get(j, k)).sum::<f64>()
                + if i == j { n as f64 } else { 0.0 }
        });
        let inv = Cholesky::new(&a).unwrap().inverse();
        for i in 0..n {
            for j in 0..n {
                let p: f64 = (0..n).map(|k| a.get(i, k) * inv.get(k, j)).sum();
                let e = if i == j { 1.0 } else { 0.0 };
                assert!((p - e).abs() < 1e-13, "({i}, {j}): {p}");
                assert_eq!(inv.get(i, j), inv.get(j, i));
            }
        }
    }

    #[test]
    fn rejects_an_indefinite_matrix() {
        let a = JointMatrix::from_fn(2, |i, j| [[1.0, 2.0], [2.0, 1.0]][i][j]);
        let e = Cholesky::new(&a).unwrap_err();
        assert_eq!(e.pivot, 1);
        assert!(e.value < 0.0);
    }
}
