//! The blend at a corner: a curve in joint space from the point where the tool enters the blend
//! sphere on one move to the point where it leaves it on the next, matching both moves'
//! position and first three derivatives there (docs/programs.md, section "Blends").
//!
//! On the blend's own parameter `u in [0, 1]` each joint is the septic Hermite polynomial
//! `B(u) = sum_k c_k u^k` through `(B, B_u, B_uu, B_uuu)` at both ends (the same formula as the
//! trajectory's path interpolant): `c_0 = B(0)`, `c_1 = B_u(0)`, `c_2 = B_uu(0) / 2`,
//! `c_3 = B_uuu(0) / 6`, and with the residuals `r_0 = B(1) - (c_0 + c_1 + c_2 + c_3)`,
//! `r_1 = B_u(1) - (c_1 + 2 c_2 + 3 c_3)`, `r_2 = B_uu(1) - (2 c_2 + 6 c_3)`,
//! `r_3 = B_uuu(1) - 6 c_3`: `c_4 = 35 r_0 - 15 r_1 + 5 r_2 / 2 - r_3 / 6`,
//! `c_5 = -84 r_0 + 39 r_1 - 7 r_2 + r_3 / 2`, `c_6 = 70 r_0 - 34 r_1 + 13 r_2 / 2 - r_3 / 2`,
//! `c_7 = -20 r_0 + 10 r_1 - 2 r_2 + r_3 / 6`. Matching the third derivative too makes the
//! path C3: the joint acceleration along it, `q' s_dd + q'' s_d^2`, has no kink at the sphere
//! boundaries for the time-optimal law's grid to miss.

use crate::linalg::{JointVector, MAX_JOINTS};

/// A joint-space septic blend curve.
#[derive(Clone, Debug)]
pub(crate) struct BlendCurve {
    n: usize,
    coefficients: [[f64; 8]; MAX_JOINTS],
}

/// Position and first three derivatives of a curve at one end (derivatives with respect to
/// the blend's parameter `u`).
#[derive(Clone, Copy, Debug)]
pub(crate) struct EndState {
    pub q: JointVector,
    pub d1: JointVector,
    pub d2: JointVector,
    pub d3: JointVector,
}

impl BlendCurve {
    /// The septic through `a` at `u = 0` and `b` at `u = 1`.
    pub(crate) fn new(n: usize, a: &EndState, b: &EndState) -> BlendCurve {
        let mut coefficients = [[0.0; 8]; MAX_JOINTS];
        for i in 0..n {
            let (c0, c1, c2, c3) = (a.q[i], a.d1[i], 0.5 * a.d2[i], a.d3[i] / 6.0);
            let r0 = b.q[i] - (c0 + c1 + c2 + c3);
            let r1 = b.d1[i] - (c1 + 2.0 * c2 + 3.0 * c3);
            let r2 = b.d2[i] - (2.0 * c2 + 6.0 * c3);
            let r3 = b.d3[i] - 6.0 * c3;
            coefficients[i] = [
                c0,
                c1,
                c2,
                c3,
                35.0 * r0 - 15.0 * r1 + 2.5 * r2 - r3 / 6.0,
                -84.0 * r0 + 39.0 * r1 - 7.0 * r2 + r3 / 2.0,
                70.0 * r0 - 34.0 * r1 + 6.5 * r2 - r3 / 2.0,
                -20.0 * r0 + 10.0 * r1 - 2.0 * r2 + r3 / 6.0,
            ];
        }
        BlendCurve { n, coefficients }
    }

    /// `B(u)` and its first three derivatives with respect to `u` (Horner's scheme).
    pub(crate) fn eval(&self, u: f64) -> [JointVector; 4] {
        let mut out = [JointVector::zeros(self.n); 4];
        for i in 0..self.n {
            let c = &self.coefficients[i];
            for (d, slot) in out.iter_mut().enumerate() {
                let mut acc = 0.0;
                for k in (d..8).rev() {
                    let falling: f64 = (0..d).map(|m| (k - m) as f64).product();
                    acc = acc * u + falling * c[k];
                }
                slot[i] = acc;
            }
        }
        out
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_blend_matches_both_ends_to_third_order() {
        let v = |x: [f64; 2]| JointVector::from_slice(&x).unwrap();
        let a = EndState {
            q: v([0.1, -0.3]),
            d1: v([1.0, 0.5]),
            d2: v([-2.0, 0.25]),
            d3: v([4.0, -1.0]),
        };
        let b = EndState {
            q: v([0.9, 0.4]),
            d1: v([0.2, -0.7]),
            d2: v([3.0, 1.5]),
            d3: v([-0.5, 2.0]),
        };
        let curve = BlendCurve::new(2, &a, &b);
        for (u, e) in [(0.0, &a), (1.0, &b)] {
            let [q, d1, d2, d3] = curve.eval(u);
            // Rounding of sums of coefficients up to a few hundred, times falling factorials.
            for i in 0..2 {
                assert!((q[i] - e.q[i]).abs() < 1e-12);
                assert!((d1[i] - e.d1[i]).abs() < 1e-11);
                assert!((d2[i] - e.d2[i]).abs() < 1e-10);
                assert!((d3[i] - e.d3[i]).abs() < 1e-9);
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
