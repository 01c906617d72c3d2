//! Cholesky factorization `A = L L^T` of a symmetric positive definite joint-space matrix.

use super::joint_matrix::JointMatrix;
use super::joint_vector::{JointVector, MAX_JOINTS};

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
        let n = self.l.dim();
        let mut inv = JointMatrix::zeros(n);
        for j in 0..n {
            let mut e = JointVector::zeros(n);
            e[j] = 1.0;
            let col = self.solve(&e);
            for i in 0..n {
                inv.set(i, j, col[i]);
            }
        }
        inv
    }
}

/// Overwrites the symmetric matrix `a` (lower triangle read) with its Cholesky factor `L`
/// (upper triangle zeroed). The hot path uses this to avoid copying matrices.
pub fn factor_in_place(a: &mut JointMatrix) -> Result<(), NotPositiveDefinite> {
    let n = a.dim();
    let rows = a.rows_mut();
    for j in 0..n {
        let (row_j, below) = rows[j..].split_first_mut().expect("j < n");
        let (lj, diag_and_right) = row_j.split_at_mut(j);
        let d = diag_and_right[0] - lj.iter().map(|x| x * x).sum::<f64>();
        if !(d > 0.0 && d.is_finite()) {
            return Err(NotPositiveDefinite { pivot: j, value: d });
        }
        let djj = d.sqrt();
        diag_and_right[0] = djj;
        // The upper triangle of row j is cleared so that the storage holds exactly L.
        diag_and_right[1..n - j].iter_mut().for_each(|x| *x = 0.0);
        for row_i in below.iter_mut() {
            let s = row_i[j]
                - row_i[..j]
                    .iter()
                    .zip(lj.iter())
                    .map(|(x, y)| x * y)
                    .sum::<f64>();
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
    fn rejects_an_indefinite_matrix() {
        let a = JointMatrix::from_fn(2, |i, j| [[1.0, 2.0], [2.0, 1.0]][i][j]);
        let e = Cholesky::new(&a).unwrap_err();
        assert_eq!(e.pivot, 1);
        assert!(e.value < 0.0);
    }
}
