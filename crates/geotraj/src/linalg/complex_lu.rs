//! LU factorization with partial pivoting of a small dense complex matrix, stored inline as
//! real and imaginary parts: the collocation preconditioner's systems `(I - lambda A) z = r`
//! for the complex eigenvalues `lambda` of the grid's drift operator.

use super::joint_vector::MAX_JOINTS;

/// A complex number as `(re, im)`.
pub type Complex = (f64, f64);

/// `a b`.
#[inline]
pub fn complex_mul(a: Complex, b: Complex) -> Complex {
    (a.0 * b.0 - a.1 * b.1, a.0 * b.1 + a.1 * b.0)
}

/// `1 / a`; infinite or NaN for `a = 0`.
#[inline]
pub fn complex_recip(a: Complex) -> Complex {
    let d = a.0 * a.0 + a.1 * a.1;
    (a.0 / d, -a.1 / d)
}

/// `P A = L U` of an `n x n` complex matrix (`n <= MAX_JOINTS`), unit-diagonal `L` below the
/// diagonal.
#[derive(Clone, Debug)]
pub struct ComplexLu {
    n: usize,
    re: [[f64; MAX_JOINTS]; MAX_JOINTS],
    im: [[f64; MAX_JOINTS]; MAX_JOINTS],
    perm: [usize; MAX_JOINTS],
    /// `1 / U_ii`.
    inv_diag: [Complex; MAX_JOINTS],
}

impl ComplexLu {
    /// Factors the matrix with entries `entry(row, col)`; `None` when a pivot is zero or not
    /// finite.
    ///
    /// # Panics
    /// If `n > MAX_JOINTS`.
    pub fn from_fn(n: usize, mut entry: impl FnMut(usize, usize) -> Complex) -> Option<ComplexLu> {
        assert!(n <= MAX_JOINTS, "ComplexLu: {n} > MAX_JOINTS");
        let mut re = [[0.0; MAX_JOINTS]; MAX_JOINTS];
        let mut im = [[0.0; MAX_JOINTS]; MAX_JOINTS];
        for i in 0..n {
            for j in 0..n {
                (re[i][j], im[i][j]) = entry(i, j);
            }
        }
        let mut perm = [0; MAX_JOINTS];
        for (i, p) in perm.iter_mut().enumerate() {
            *p = i;
        }
        let mut inv_diag = [(0.0, 0.0); MAX_JOINTS];
        for k in 0..n {
            let modulus = |i: usize| re[i][k] * re[i][k] + im[i][k] * im[i][k];
            let best = (k..n).max_by(|&i, &j| modulus(i).total_cmp(&modulus(j)))?;
            let size = modulus(best);
            if size == 0.0 || !size.is_finite() {
                return None;
            }
            if best != k {
                re.swap(k, best);
                im.swap(k, best);
                perm.swap(k, best);
            }
            let inv = complex_recip((re[k][k], im[k][k]));
            inv_diag[k] = inv;
            let (pr, pi) = (re[k], im[k]);
            for (ri, ii) in re[k + 1..n].iter_mut().zip(&mut im[k + 1..n]) {
                let f = complex_mul((ri[k], ii[k]), inv);
                ri[k] = f.0;
                ii[k] = f.1;
                let rows = ri[k + 1..n].iter_mut().zip(&mut ii[k + 1..n]);
                for ((xr, xi), (yr, yi)) in rows.zip(pr[k + 1..n].iter().zip(&pi[k + 1..n])) {
                    *xr -= f.0 * yr - f.1 * yi;
                    *xi -= f.0 * yi + f.1 * yr;
                }
            }
        }
        Some(ComplexLu {
            n,
            re,
            im,
            perm,
            inv_diag,
        })
    }

    /// Solves `A z = b` in place (`re`, `im`: the parts of `b`, then of `z`; length `n`).
    pub fn solve_in_place(&self, re: &mut [f64], im: &mut [f64]) {
        let n = self.n;
        let mut xr = [0.0; MAX_JOINTS];
        let mut xi = [0.0; MAX_JOINTS];
        for i in 0..n {
            xr[i] = re[self.perm[i]];
            xi[i] = im[self.perm[i]];
        }
        for i in 0..n {
            let (mut sr, mut si) = (xr[i], xi[i]);
            for j in 0..i {
                let (lr, li) = (self.re[i][j], self.im[i][j]);
                sr -= lr * xr[j] - li * xi[j];
                si -= lr * xi[j] + li * xr[j];
            }
            xr[i] = sr;
            xi[i] = si;
        }
        for i in (0..n).rev() {
            let (mut sr, mut si) = (xr[i], xi[i]);
            for j in i + 1..n {
                let (ur, ui) = (self.re[i][j], self.im[i][j]);
                sr -= ur * xr[j] - ui * xi[j];
                si -= ur * xi[j] + ui * xr[j];
            }
            (xr[i], xi[i]) = complex_mul((sr, si), self.inv_diag[i]);
        }
        re[..n].copy_from_slice(&xr[..n]);
        im[..n].copy_from_slice(&xi[..n]);
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn solves_a_complex_system_that_needs_pivoting() {
        let n = 5;
        // A zero leading entry forces a row exchange.
        let entry = |i: usize, j: usize| -> Complex {
            if i == 0 && j == 0 {
                (0.0, 0.0)
            } else {
                (((i * 7 + j * 3) as f64).sin(), ((i + 2 * j) as f64).cos())
            }
        };
        let lu = ComplexLu::from_fn(n, entry).unwrap();
        let z: Vec<Complex> = (0..n).map(|i| (i as f64 - 1.5, 0.3 * i as f64)).collect();
        let (mut re, mut im) = (vec![0.0; n], vec![0.0; n]);
        for i in 0..n {
            for (j, zj) in z.iter().enumerate() {
                let p = complex_mul(entry(i, j), *zj);
                re[i] += p.0;
                im[i] += p.1;
            }
        }
        lu.solve_in_place(&mut re, &mut im);
        for i in 0..n {
            assert!((re[i] - z[i].0).abs() < 1e-13 && (im[i] - z[i].1).abs() < 1e-13);
        }
    }

    #[test]
    fn rejects_a_singular_matrix() {
        // The second row is twice the first (exactly, in binary).
        let a = [[(1.0, 1.0), (1.0, 0.0)], [(2.0, 2.0), (2.0, 0.0)]];
        assert!(ComplexLu::from_fn(2, |i, j| a[i][j]).is_none());
        assert!(ComplexLu::from_fn(2, |_, _| (0.0, 0.0)).is_none());
    }
}
