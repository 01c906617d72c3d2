//! A joint-space vector with fixed capacity, stored inline (no heap).

use std::ops::{Deref, DerefMut};

/// The largest number of joints a chain may have. Joint-space vectors and matrices are stored
/// inline with this capacity so that the geodesic right-hand side never touches the heap. Twelve
/// covers serial arms (6 and 7 joints), an arm on a linear axis or a mobile base, and the
/// 12-joint benchmark chain; every inline array is copied whole, so a larger capacity slows the
/// hot path (16 cost about 20% more per trajectory sample, measured with `cargo bench`).
pub const MAX_JOINTS: usize = 12;

/// `y += k x` on the first `len` entries rounded up to a multiple of four (entries past `len`
/// are zero in both, so the extra lanes stay zero): whole chunks of four, which vectorize, and
/// no more of them than `len` needs.
#[inline(always)]
pub(crate) fn axpy_lanes(y: &mut [f64; MAX_JOINTS], k: f64, x: &[f64; MAX_JOINTS], len: usize) {
    #[inline(always)]
    fn fixed<const W: usize>(y: &mut [f64; MAX_JOINTS], k: f64, x: &[f64; MAX_JOINTS]) {
        for i in 0..W {
            y[i] += k * x[i];
        }
    }
    match len {
        0..=4 => fixed::<4>(y, k, x),
        5..=8 => fixed::<8>(y, k, x),
        _ => fixed::<MAX_JOINTS>(y, k, x),
    }
}

/// The larger of `a` and `b`, and NaN when either is NaN: `f64::max` returns the other one,
/// which lets a NaN entry pass for a small one in a convergence test.
#[inline(always)]
pub(crate) fn max_or_nan(a: f64, b: f64) -> f64 {
    if a > b || a.is_nan() {
        a
    } else {
        b
    }
}

/// `max |x|` over every entry of every vector in `vectors` (all of one length; 0 for none), and
/// NaN when an entry is NaN: in lanes of 4, 8 or 12 by the length (the lanes past it are zero in
/// every vector), each keeping its running maximum and a running sum of the `|x|`, which is NaN
/// exactly when some entry is (a sum of non-negative values overflows to infinity, never NaN).
#[inline(always)]
pub(crate) fn max_abs_of(vectors: &[JointVector]) -> f64 {
    #[inline(always)]
    fn lanes<const W: usize>(vectors: &[JointVector]) -> f64 {
        let mut max = [0.0_f64; W];
        let mut sum = [0.0_f64; W];
        for v in vectors {
            for l in 0..W {
                let a = v.data[l].abs();
                max[l] = if a > max[l] { a } else { max[l] };
                sum[l] += a;
            }
        }
        if sum.iter().any(|s| s.is_nan()) {
            f64::NAN
        } else {
            max.iter().fold(0.0, |m, x| m.max(*x))
        }
    }
    let len = vectors.first().map_or(0, |v| v.len);
    debug_assert!(
        vectors.iter().all(|v| v.len == len),
        "max_abs_of: one length"
    );
    match len {
        0..=4 => lanes::<4>(vectors),
        5..=8 => lanes::<8>(vectors),
        _ => lanes::<MAX_JOINTS>(vectors),
    }
}

/// A vector of `len <= MAX_JOINTS` joint values (rad for revolute, m for prismatic joints),
/// stored inline. Dereferences to `[f64]` of length `len`.
#[derive(Clone, Copy, PartialEq)]
pub struct JointVector {
    len: usize,
    data: [f64; MAX_JOINTS],
}

impl JointVector {
    /// `n` zeros.
    ///
    /// # Panics
    /// If `n > MAX_JOINTS`; a [`crate::Robot`] never has more joints than that.
    pub fn zeros(n: usize) -> Self {
        assert!(
            n <= MAX_JOINTS,
            "{n} joints exceed MAX_JOINTS = {MAX_JOINTS}"
        );
        JointVector {
            len: n,
            data: [0.0; MAX_JOINTS],
        }
    }

    /// A copy of `values`; `None` when there are more than [`MAX_JOINTS`] of them.
    pub fn from_slice(values: &[f64]) -> Option<Self> {
        if values.len() > MAX_JOINTS {
            return None;
        }
        let mut v = JointVector::zeros(values.len());
        v.data[..values.len()].copy_from_slice(values);
        Some(v)
    }

    /// `n` values `f(i)`.
    #[inline]
    pub fn from_fn(n: usize, mut f: impl FnMut(usize) -> f64) -> Self {
        let mut v = JointVector::zeros(n);
        for (i, x) in v.iter_mut().enumerate() {
            *x = f(i);
        }
        v
    }

    /// `self += k * x` in chunks of four lanes: entries past `len` are zero in every vector, so
    /// this equals the update of the first `len` entries, in chunks that vectorize (the
    /// collocation's matrix products).
    #[inline(always)]
    pub fn accumulate(&mut self, k: f64, x: &JointVector) {
        debug_assert_eq!(self.len, x.len);
        axpy_lanes(&mut self.data, k, &x.data, self.len);
    }

    /// All `MAX_JOINTS` lanes (entries past `len` are zero).
    #[inline(always)]
    pub(crate) fn lanes(&self) -> &[f64; MAX_JOINTS] {
        &self.data
    }

    /// The vector of length `len` whose first `W >= len` lanes are `lanes` (those past `len`
    /// must be zero).
    #[inline(always)]
    pub(crate) fn from_lanes<const W: usize>(len: usize, lanes: &[f64; W]) -> Self {
        debug_assert!(len <= W && lanes[len..].iter().all(|x| *x == 0.0));
        let mut v = JointVector::zeros(len);
        v.data[..W].copy_from_slice(lanes);
        v
    }

    /// Dot product.
    pub fn dot(&self, other: &JointVector) -> f64 {
        self.iter().zip(other.iter()).map(|(a, b)| a * b).sum()
    }

    /// Largest absolute value (0 for an empty vector); NaN when an entry is NaN. Without a
    /// branch per entry: a running maximum and a running sum of `|x|` in lanes, the sum NaN
    /// exactly when an entry is.
    #[inline]
    pub fn max_abs(&self) -> f64 {
        max_abs_of(std::slice::from_ref(self))
    }

    /// Euclidean norm.
    pub fn norm(&self) -> f64 {
        self.dot(self).sqrt()
    }

    /// `self + k * other`.
    pub fn add_scaled(&self, k: f64, other: &JointVector) -> JointVector {
        JointVector::from_fn(self.len, |i| self[i] + k * other[i])
    }

    /// `k * self`.
    pub fn scaled(&self, k: f64) -> JointVector {
        JointVector::from_fn(self.len, |i| k * self[i])
    }

    /// `self - other`.
    pub fn sub(&self, other: &JointVector) -> JointVector {
        JointVector::from_fn(self.len, |i| self[i] - other[i])
    }

    /// True when every entry is finite.
    pub fn is_finite(&self) -> bool {
        self.iter().all(|x| x.is_finite())
    }

    /// The values as a `Vec`.
    pub fn to_vec(&self) -> Vec<f64> {
        self.as_ref().to_vec()
    }
}

impl Deref for JointVector {
    type Target = [f64];
    fn deref(&self) -> &[f64] {
        &self.data[..self.len]
    }
}

impl DerefMut for JointVector {
    fn deref_mut(&mut self) -> &mut [f64] {
        &mut self.data[..self.len]
    }
}

impl AsRef<[f64]> for JointVector {
    fn as_ref(&self) -> &[f64] {
        self
    }
}

impl std::fmt::Debug for JointVector {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.debug_list().entries(self.iter()).finish()
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::linalg::JointMatrix;

    /// A NaN entry must not read as a small one: the collocation's convergence and runaway
    /// tests take `max_abs` of its corrections and velocities (with `f64::max` a NaN
    /// correction read as 0, converged).
    #[test]
    fn max_abs_is_nan_when_an_entry_is() {
        for k in 0..4 {
            let mut v = JointVector::from_fn(4, |i| i as f64 - 1.5);
            v[k] = f64::NAN;
            assert!(v.max_abs().is_nan(), "NaN at {k}");
            let m =
                JointMatrix::from_fn(4, |i, j| if (i, j) == (k, 3 - k) { f64::NAN } else { 1.0 });
            assert!(m.max_abs().is_nan(), "NaN at ({k}, {})", 3 - k);
        }
        assert_eq!(JointVector::from_fn(3, |i| -(i as f64)).max_abs(), 2.0);
        assert_eq!(JointVector::zeros(0).max_abs(), 0.0);
        assert_eq!(max_or_nan(-1.0, 2.0), 2.0);
        assert!(max_or_nan(f64::NAN, 1.0).is_nan() && max_or_nan(1.0, f64::NAN).is_nan());
    }

    #[test]
    fn max_abs_of_is_the_largest_entry_and_nan_when_an_entry_is() {
        for n in [1, 3, 4, 5, 7, 8, 9, 12] {
            let vectors: Vec<JointVector> = (0..5)
                .map(|k| JointVector::from_fn(n, |i| ((k * n + i) as f64 * 0.7).sin() - 0.1))
                .collect();
            let plain = vectors
                .iter()
                .flat_map(|v| v.iter())
                .fold(0.0, |m, x| max_or_nan(m, x.abs()));
            assert_eq!(max_abs_of(&vectors), plain, "{n} joints");
            for k in 0..5 {
                let mut with_nan = vectors.clone();
                with_nan[k][n - 1] = f64::NAN;
                assert!(
                    max_abs_of(&with_nan).is_nan(),
                    "{n} joints, NaN in vector {k}"
                );
                let mut with_inf = vectors.clone();
                with_inf[k][0] = f64::NEG_INFINITY;
                assert_eq!(max_abs_of(&with_inf), f64::INFINITY, "{n} joints");
            }
        }
        assert_eq!(max_abs_of(&[]), 0.0);
    }
}
