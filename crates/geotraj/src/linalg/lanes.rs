//! One kernel, one or two evaluations at once: the value type of a kernel written once for a
//! single state (`f64`) and for two states side by side ([`F64x2`], whose operations the
//! compiler pairs into packed instructions). The collocation evaluates its residual at many
//! nodes with the same robot, so every operation of the Newton-Euler recursion is the same for
//! two nodes: in lanes, two evaluations cost about one ([`crate::dynamics`]'s link-frame
//! recursion).
//!
//! [`Vec3`] is a 3-vector of such values, with the few products the recursion needs; constant
//! model data (axes, centres of mass, inertias, placements) stays `f64` and is broadcast.

use nalgebra::{Matrix3, Vector3};
use std::ops::{Add, Mul, Neg, Sub};

/// The value of one evaluation (`f64`) or of two in lanes ([`F64x2`]).
pub(crate) trait Lanes:
    Copy
    + Add<Output = Self>
    + Sub<Output = Self>
    + Mul<Output = Self>
    + Mul<f64, Output = Self>
    + Neg<Output = Self>
{
    /// The number of evaluations.
    const WIDTH: usize;
    /// `x` in every lane.
    fn splat(x: f64) -> Self;
    /// Lane `i`.
    fn lane(self, i: usize) -> f64;
    /// The value with lane `i` set to `x`.
    fn with_lane(self, i: usize, x: f64) -> Self;
    /// `(sin x, cos x)` lane by lane, as [`crate::linalg::sin_cos::sin_cos`].
    fn sin_cos(self) -> (Self, Self);
}

impl Lanes for f64 {
    const WIDTH: usize = 1;
    #[inline(always)]
    fn splat(x: f64) -> f64 {
        x
    }
    #[inline(always)]
    fn lane(self, _: usize) -> f64 {
        self
    }
    #[inline(always)]
    fn with_lane(self, _: usize, x: f64) -> f64 {
        x
    }
    #[inline(always)]
    fn sin_cos(self) -> (f64, f64) {
        super::sin_cos::sin_cos(self)
    }
}

/// Two `f64` lanes, operated on together: plain two-element arithmetic, which the compiler
/// turns into one packed instruction per operation (SSE2 on x86-64, NEON on AArch64).
#[derive(Clone, Copy, Debug, PartialEq)]
#[repr(align(16))]
pub(crate) struct F64x2(pub [f64; 2]);

impl Add for F64x2 {
    type Output = F64x2;
    #[inline(always)]
    fn add(self, b: F64x2) -> F64x2 {
        F64x2([self.0[0] + b.0[0], self.0[1] + b.0[1]])
    }
}

impl Sub for F64x2 {
    type Output = F64x2;
    #[inline(always)]
    fn sub(self, b: F64x2) -> F64x2 {
        F64x2([self.0[0] - b.0[0], self.0[1] - b.0[1]])
    }
}

impl Mul for F64x2 {
    type Output = F64x2;
    #[inline(always)]
    fn mul(self, b: F64x2) -> F64x2 {
        F64x2([self.0[0] * b.0[0], self.0[1] * b.0[1]])
    }
}

impl Mul<f64> for F64x2 {
    type Output = F64x2;
    #[inline(always)]
    fn mul(self, b: f64) -> F64x2 {
        F64x2([self.0[0] * b, self.0[1] * b])
    }
}

impl Neg for F64x2 {
    type Output = F64x2;
    #[inline(always)]
    fn neg(self) -> F64x2 {
        F64x2([-self.0[0], -self.0[1]])
    }
}

impl Lanes for F64x2 {
    const WIDTH: usize = 2;
    #[inline(always)]
    fn splat(x: f64) -> F64x2 {
        F64x2([x, x])
    }
    #[inline(always)]
    fn lane(self, i: usize) -> f64 {
        self.0[i]
    }
    #[inline(always)]
    fn with_lane(mut self, i: usize, x: f64) -> F64x2 {
        self.0[i] = x;
        self
    }
    #[inline(always)]
    fn sin_cos(self) -> (F64x2, F64x2) {
        let (s, c) = super::sin_cos::sin_cos_pair(self.0);
        (F64x2(s), F64x2(c))
    }
}

/// A 3-vector of [`Lanes`] values.
#[derive(Clone, Copy, Debug, PartialEq)]
pub(crate) struct Vec3<L> {
    pub x: L,
    pub y: L,
    pub z: L,
}

impl<L: Lanes> Vec3<L> {
    #[inline(always)]
    pub fn new(x: L, y: L, z: L) -> Vec3<L> {
        Vec3 { x, y, z }
    }

    /// The zero vector.
    #[inline(always)]
    pub fn zeros() -> Vec3<L> {
        Vec3::splat(&Vector3::zeros())
    }

    /// `u` in every lane.
    #[inline(always)]
    pub fn splat(u: &Vector3<f64>) -> Vec3<L> {
        Vec3::new(L::splat(u.x), L::splat(u.y), L::splat(u.z))
    }

    /// Lane `i`.
    #[inline(always)]
    pub fn lane(&self, i: usize) -> Vector3<f64> {
        Vector3::new(self.x.lane(i), self.y.lane(i), self.z.lane(i))
    }

    /// The vector with lane `i` set to `u`.
    #[inline(always)]
    pub fn with_lane(self, i: usize, u: &Vector3<f64>) -> Vec3<L> {
        Vec3::new(
            self.x.with_lane(i, u.x),
            self.y.with_lane(i, u.y),
            self.z.with_lane(i, u.z),
        )
    }

    /// `self x b`.
    #[inline(always)]
    pub fn cross(&self, b: &Vec3<L>) -> Vec3<L> {
        Vec3::new(
            self.y * b.z - self.z * b.y,
            self.z * b.x - self.x * b.z,
            self.x * b.y - self.y * b.x,
        )
    }

    /// `self x c` for a constant `c`.
    #[inline(always)]
    pub fn cross_constant(&self, c: &Vector3<f64>) -> Vec3<L> {
        Vec3::new(
            self.y * c.z - self.z * c.y,
            self.z * c.x - self.x * c.z,
            self.x * c.y - self.y * c.x,
        )
    }

    /// `c x self` for a constant `c`.
    #[inline(always)]
    pub fn constant_cross(c: &Vector3<f64>, b: &Vec3<L>) -> Vec3<L> {
        Vec3::new(
            b.z * c.y - b.y * c.z,
            b.x * c.z - b.z * c.x,
            b.y * c.x - b.x * c.y,
        )
    }

    /// `m self` for a constant matrix `m`.
    #[inline(always)]
    pub fn transformed(&self, m: &Matrix3<f64>) -> Vec3<L> {
        let row = |i: usize| self.x * m[(i, 0)] + self.y * m[(i, 1)] + self.z * m[(i, 2)];
        Vec3::new(row(0), row(1), row(2))
    }

    /// `m^T self` for a constant matrix `m`.
    #[inline(always)]
    pub fn transformed_by_transpose(&self, m: &Matrix3<f64>) -> Vec3<L> {
        let column = |j: usize| self.x * m[(0, j)] + self.y * m[(1, j)] + self.z * m[(2, j)];
        Vec3::new(column(0), column(1), column(2))
    }

    /// `self k`.
    #[inline(always)]
    pub fn scaled(&self, k: f64) -> Vec3<L> {
        Vec3::new(self.x * k, self.y * k, self.z * k)
    }
}

impl<L: Lanes> Add for Vec3<L> {
    type Output = Vec3<L>;
    #[inline(always)]
    fn add(self, b: Vec3<L>) -> Vec3<L> {
        Vec3::new(self.x + b.x, self.y + b.y, self.z + b.z)
    }
}

impl<L: Lanes> Sub for Vec3<L> {
    type Output = Vec3<L>;
    #[inline(always)]
    fn sub(self, b: Vec3<L>) -> Vec3<L> {
        Vec3::new(self.x - b.x, self.y - b.y, self.z - b.z)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn pair_lanes_compute_lane_by_lane() {
        let (a, b) = (F64x2([1.5, -2.0]), F64x2([0.25, 3.0]));
        assert_eq!(a + b, F64x2([1.75, 1.0]));
        assert_eq!(a - b, F64x2([1.25, -5.0]));
        assert_eq!(a * b, F64x2([0.375, -6.0]));
        assert_eq!(a * 2.0, F64x2([3.0, -4.0]));
        assert_eq!(-a, F64x2([-1.5, 2.0]));
        assert_eq!(a.with_lane(1, 7.0), F64x2([1.5, 7.0]));
        let (s, c) = F64x2([0.3, 2.9]).sin_cos();
        for (i, x) in [0.3_f64, 2.9].iter().enumerate() {
            assert!((s.0[i] - x.sin()).abs() < 2e-16 && (c.0[i] - x.cos()).abs() < 2e-16);
        }
    }

    #[test]
    fn vector_products_match_nalgebra_in_every_lane() {
        let u = [Vector3::new(0.3, -0.8, 1.7), Vector3::new(-1.1, 0.4, 0.9)];
        let w = [Vector3::new(2.0, 0.5, -0.25), Vector3::new(0.6, -1.3, 0.2)];
        let c = Vector3::new(0.05, -0.4, 1.2);
        let m = Matrix3::new(1.0, 2.0, -0.5, 0.3, -1.0, 4.0, 0.7, 0.1, 2.5);
        let pair = |v: &[Vector3<f64>; 2]| {
            Vec3::<F64x2>::zeros()
                .with_lane(0, &v[0])
                .with_lane(1, &v[1])
        };
        let (up, wp) = (pair(&u), pair(&w));
        for i in 0..2 {
            assert_eq!(up.cross(&wp).lane(i), u[i].cross(&w[i]));
            assert_eq!(up.cross_constant(&c).lane(i), u[i].cross(&c));
            assert_eq!(Vec3::constant_cross(&c, &up).lane(i), c.cross(&u[i]));
            assert!((up.transformed(&m).lane(i) - m * u[i]).norm() < 1e-15);
            assert!((up.transformed_by_transpose(&m).lane(i) - m.tr_mul(&u[i])).norm() < 1e-15);
            assert_eq!((up + wp).lane(i), u[i] + w[i]);
            assert_eq!((up - wp).lane(i), u[i] - w[i]);
            assert_eq!(up.scaled(0.5).lane(i), u[i] * 0.5);
        }
    }
}
