//! The blend at a corner: a curve in joint space from the point where the tool enters the blend
//! sphere on one move to the point where it leaves it on the next, matching both moves'
//! position, first and second derivative there (docs/programs.md, section "Blends").
//!
//! On the blend's own parameter `u in [0, 1]` each joint is the quintic Hermite polynomial
//! `B(u) = sum_k c_k u^k` through `(B, B_u, B_uu)` at both ends (the same formula as the
//! trajectory's tool interpolant): `c_0 = B(0)`, `c_1 = B_u(0)`, `c_2 = B_uu(0) / 2`, and with
//! the residuals `r_0 = B(1) - (c_0 + c_1 + c_2)`, `r_1 = B_u(1) - (c_1 + 2 c_2)`,
//! `r_2 = B_uu(1) - 2 c_2`: `c_3 = 10 r_0 - 4 r_1 + r_2 / 2`, `c_4 = -15 r_0 + 7 r_1 - r_2`,
//! `c_5 = 6 r_0 - 3 r_1 + r_2 / 2`.

use crate::linalg::{JointVector, MAX_JOINTS};

/// A joint-space quintic blend curve.
#[derive(Clone, Debug)]
pub(crate) struct BlendCurve {
    n: usize,
    coefficients: [[f64; 6]; MAX_JOINTS],
}

/// Position, first and second derivative of a curve at one end (derivatives with respect to
/// the blend's parameter `u`).
#[derive(Clone, Copy, Debug)]
pub(crate) struct EndState {
    pub q: JointVector,
    pub d1: JointVector,
    pub d2: JointVector,
}

impl BlendCurve {
    /// The quintic through `a` at `u = 0` and `b` at `u = 1`.
    pub(crate) fn new(n: usize, a: &EndState, b: &EndState) -> BlendCurve {
        let mut coefficients = [[0.0; 6]; MAX_JOINTS];
        for i in 0..n {
            let (c0, c1, c2) = (a.q[i], a.d1[i], 0.5 * a.d2[i]);
            let r0 = b.q[i] - (c0 + c1 + c2);
            let r1 = b.d1[i] - (c1 + 2.0 * c2);
            let r2 = b.d2[i] - 2.0 * c2;
            coefficients[i] = [
                c0,
                c1,
                c2,
                10.0 * r0 - 4.0 * r1 + 0.5 * r2,
                -15.0 * r0 + 7.0 * r1 - r2,
                6.0 * r0 - 3.0 * r1 + 0.5 * r2,
            ];
        }
        BlendCurve { n, coefficients }
    }

    /// `B(u)` and its first three derivatives with respect to `u`.
    pub(crate) fn eval(&self, u: f64) -> [JointVector; 4] {
        let mut out = [JointVector::zeros(self.n); 4];
        for i in 0..self.n {
            let c = &self.coefficients[i];
            // Horner for the polynomial and its derivatives.
            let q = ((((c[5] * u + c[4]) * u + c[3]) * u + c[2]) * u + c[1]) * u + c[0];
            let d1 = (((5.0 * c[5] * u + 4.0 * c[4]) * u + 3.0 * c[3]) * u + 2.0 * c[2]) * u + c[1];
            let d2 = ((20.0 * c[5] * u + 12.0 * c[4]) * u + 6.0 * c[3]) * u + 2.0 * c[2];
            let d3 = (60.0 * c[5] * u + 24.0 * c[4]) * u + 6.0 * c[3];
            out[0][i] = q;
            out[1][i] = d1;
            out[2][i] = d2;
            out[3][i] = d3;
        }
        out
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_blend_matches_both_ends_to_second_order() {
        let v = |x: [f64; 2]| JointVector::from_slice(&x).unwrap();
        let a = EndState {
            q: v([0.1, -0.3]),
            d1: v([1.0, 0.5]),
            d2: v([-2.0, 0.25]),
        };
        let b = EndState {
            q: v([0.9, 0.4]),
            d1: v([0.2, -0.7]),
            d2: v([3.0, 1.5]),
        };
        let curve = BlendCurve::new(2, &a, &b);
        for (u, e) in [(0.0, &a), (1.0, &b)] {
            let [q, d1, d2, _] = curve.eval(u);
            for i in 0..2 {
                assert!((q[i] - e.q[i]).abs() < 1e-14);
                assert!((d1[i] - e.d1[i]).abs() < 1e-13);
                assert!((d2[i] - e.d2[i]).abs() < 1e-12);
            }
        }
        // The derivatives are those of the polynomial (central differences).
        let h = 1e-5;
        let [_, d1, d2, d3] = curve.eval(0.4);
        let [qp, d1p, d2p, _] = curve.eval(0.4 + h);
        let [qm, d1m, d2m, _] = curve.eval(0.4 - h);
        for i in 0..2 {
            assert!(((qp[i] - qm[i]) / (2.0 * h) - d1[i]).abs() < 1e-8);
            assert!(((d1p[i] - d1m[i]) / (2.0 * h) - d2[i]).abs() < 1e-8);
            assert!(((d2p[i] - d2m[i]) / (2.0 * h) - d3[i]).abs() < 1e-7);
        }
    }
}
