//! Anderson mixing of the collocation's fixed-point iteration (Walker and Ni, *Anderson
//! acceleration for fixed-point iterations*, SIAM J. Numer. Anal. 49, 2011): the next iterate
//! combines the last few iterates and corrections so as to minimize the linearized correction.

use crate::linalg::cholesky::{factor_in_place, solve_factored};
use crate::linalg::{JointMatrix, JointVector};

/// Columns of Anderson's history.
const ANDERSON_DEPTH: usize = 3;

/// Anderson mixing of the fixed-point map `x -> x + f(x)` with a short history; its buffers
/// are reused from one iteration to the next.
pub(super) struct Anderson {
    /// Differences of successive iterates and of successive corrections, oldest first.
    dx: Vec<Vec<f64>>,
    df: Vec<Vec<f64>>,
    /// The previous iterate and correction, once there is one.
    last_x: Vec<f64>,
    last_f: Vec<f64>,
    has_last: bool,
}

impl Anderson {
    pub(super) fn new(len: usize) -> Anderson {
        Anderson {
            dx: Vec::with_capacity(ANDERSON_DEPTH),
            df: Vec::with_capacity(ANDERSON_DEPTH),
            last_x: vec![0.0; len],
            last_f: vec![0.0; len],
            has_last: false,
        }
    }

    /// Replaces `x` by the next iterate from `x` and its correction `f`:
    /// `x + f - (dX + dF) gamma` with `gamma = argmin |f - dF gamma|`.
    pub(super) fn advance(&mut self, x: &mut [f64], f: &[f64]) {
        if self.has_last {
            let (mut dx, mut df) = if self.dx.len() == ANDERSON_DEPTH {
                (self.dx.remove(0), self.df.remove(0))
            } else {
                (vec![0.0; x.len()], vec![0.0; x.len()])
            };
            for (d, (a, b)) in dx.iter_mut().zip(x.iter().zip(&self.last_x)) {
                *d = a - b;
            }
            for (d, (a, b)) in df.iter_mut().zip(f.iter().zip(&self.last_f)) {
                *d = a - b;
            }
            self.dx.push(dx);
            self.df.push(df);
        }
        self.last_x.copy_from_slice(x);
        self.last_f.copy_from_slice(f);
        self.has_last = true;
        for (a, b) in x.iter_mut().zip(f) {
            *a += b;
        }
        if let Some(gamma) = least_squares(&self.df, f) {
            for ((g, dx), df) in gamma.iter().zip(&self.dx).zip(&self.df) {
                for ((o, a), b) in x.iter_mut().zip(dx).zip(df) {
                    *o -= g * (a + b);
                }
            }
        }
    }

    pub(super) fn reset(&mut self) {
        self.dx.clear();
        self.df.clear();
        self.has_last = false;
    }

    pub(super) fn is_empty(&self) -> bool {
        self.dx.is_empty()
    }
}

/// `x . y` in four interleaved partial sums (a reduction the compiler can keep in vector
/// registers; the order of the additions differs from a sequential sum only by rounding).
fn dot(x: &[f64], y: &[f64]) -> f64 {
    let mut acc = [0.0; 4];
    let (xc, yc) = (x.chunks_exact(4), y.chunks_exact(4));
    let tail: f64 = xc
        .remainder()
        .iter()
        .zip(yc.remainder())
        .map(|(p, q)| p * q)
        .sum();
    for (a, b) in xc.zip(yc) {
        for l in 0..4 {
            acc[l] += a[l] * b[l];
        }
    }
    (acc[0] + acc[1]) + (acc[2] + acc[3]) + tail
}

/// `argmin |b - sum_j gamma_j a_j|` by the normal equations (at most [`ANDERSON_DEPTH`]
/// columns); `None` without columns or when they are (nearly) dependent.
fn least_squares(a: &[Vec<f64>], b: &[f64]) -> Option<JointVector> {
    let m = a.len();
    if m == 0 {
        return None;
    }
    let mut g = JointMatrix::zeros(m);
    let mut rhs = JointVector::zeros(m);
    for i in 0..m {
        for j in i..m {
            let v = dot(&a[i], &a[j]);
            g.set(i, j, v);
            g.set(j, i, v);
        }
        rhs[i] = dot(&a[i], b);
    }
    let mut l = g;
    let scale = (0..m).map(|i| g.get(i, i)).fold(0.0, f64::max);
    if scale <= 0.0 || !scale.is_finite() {
        return None;
    }
    factor_in_place(&mut l).ok()?;
    // Reject a history whose normal matrix is close to singular.
    let min_pivot = (0..m)
        .map(|i| l.get(i, i) * l.get(i, i))
        .fold(f64::INFINITY, f64::min);
    if min_pivot < 1e-12 * scale {
        return None;
    }
    Some(solve_factored(&l, &rhs))
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn dot_equals_the_sequential_sum_for_every_length() {
        for len in 0..14 {
            let x: Vec<f64> = (0..len).map(|i| (i as f64 * 0.7).sin()).collect();
            let y: Vec<f64> = (0..len).map(|i| (i as f64 * 0.3).cos()).collect();
            let plain: f64 = x.iter().zip(&y).map(|(a, b)| a * b).sum();
            assert!((dot(&x, &y) - plain).abs() < 1e-14, "length {len}");
        }
    }

    #[test]
    fn least_squares_rejects_dependent_columns() {
        let a = vec![vec![1.0, 0.0, 0.0], vec![2.0, 0.0, 0.0]];
        assert!(least_squares(&a, &[1.0, 1.0, 0.0]).is_none());
        let a = vec![vec![1.0, 0.0, 0.0], vec![0.0, 1.0, 0.0]];
        let g = least_squares(&a, &[1.0, 2.0, 3.0]).unwrap();
        assert!((g[0] - 1.0).abs() < 1e-15 && (g[1] - 2.0).abs() < 1e-15);
    }
}
