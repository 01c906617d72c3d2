//! LU factorization with partial pivoting of a small dense matrix of any size (the coupled
//! blocks of the collocation's preconditioner are up to `2 x MAX_JOINTS` wide).

/// `P A = L U` of an `n x n` row-major matrix, unit-diagonal `L` below the diagonal.
#[derive(Clone, Debug)]
pub struct DenseLu {
    n: usize,
    lu: Vec<f64>,
    perm: Vec<usize>,
    /// `1 / U_ii`: the solve multiplies (a division costs ten multiplications).
    inv_diag: Vec<f64>,
}

impl DenseLu {
    /// Factors the row-major `n x n` matrix `a`; `None` when a pivot is zero or not finite.
    pub fn new(mut a: Vec<f64>, n: usize) -> Option<DenseLu> {
        assert_eq!(
            a.len(),
            n * n,
            "DenseLu::new: {} entries for n = {n}",
            a.len()
        );
        let mut perm: Vec<usize> = (0..n).collect();
        for k in 0..n {
            let best = (k..n).max_by(|&i, &j| a[i * n + k].abs().total_cmp(&a[j * n + k].abs()))?;
            let pivot = a[best * n + k];
            if pivot == 0.0 || !pivot.is_finite() {
                return None;
            }
            if best != k {
                perm.swap(k, best);
                for j in 0..n {
                    a.swap(k * n + j, best * n + j);
                }
            }
            let (top, below) = a.split_at_mut((k + 1) * n);
            let pivot_row = &top[k * n + k + 1..(k + 1) * n];
            for row in below.chunks_exact_mut(n) {
                let f = row[k] / pivot;
                row[k] = f;
                if f != 0.0 {
                    for (x, p) in row[k + 1..].iter_mut().zip(pivot_row) {
                        *x -= f * p;
                    }
                }
            }
        }
        let inv_diag = (0..n).map(|i| 1.0 / a[i * n + i]).collect();
        Some(DenseLu {
            n,
            lu: a,
            perm,
            inv_diag,
        })
    }

    /// Solves `A x = b` in place.
    pub fn solve_in_place(&self, b: &mut [f64]) {
        let n = self.n;
        let mut x = [0.0; 2 * crate::linalg::MAX_JOINTS];
        let x = &mut x[..n];
        for (xi, &p) in x.iter_mut().zip(&self.perm) {
            *xi = b[p];
        }
        for i in 0..n {
            let row = &self.lu[i * n..i * n + i];
            let s: f64 = row.iter().zip(&x[..i]).map(|(l, y)| l * y).sum();
            x[i] -= s;
        }
        for i in (0..n).rev() {
            let row = &self.lu[i * n + i + 1..(i + 1) * n];
            let s: f64 = row.iter().zip(&x[i + 1..]).map(|(u, y)| u * y).sum();
            x[i] = (x[i] - s) * self.inv_diag[i];
        }
        b[..n].copy_from_slice(x);
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn solves_a_system_that_needs_pivoting() {
        // [[0, 2, 1], [1, 1, 0], [3, 0, 1]] x = b with x = (1, -2, 3).
        let a = vec![0.0, 2.0, 1.0, 1.0, 1.0, 0.0, 3.0, 0.0, 1.0];
        let x = [1.0, -2.0, 3.0];
        let mut b: Vec<f64> = (0..3)
            .map(|i| (0..3).map(|j| a[i * 3 + j] * x[j]).sum())
            .collect();
        DenseLu::new(a, 3).unwrap().solve_in_place(&mut b);
        for (got, want) in b.iter().zip(x) {
            assert!((got - want).abs() < 1e-14);
        }
        assert!(DenseLu::new(vec![1.0, 2.0, 2.0, 4.0], 2).is_none());
    }
}
