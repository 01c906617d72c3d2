//! The paper's pose metric (eqs. 10 and 12): `g = |dP|^2 / L^2 + |dn|^2 + |do|^2 + |da|^2`.
//!
//! With `R = [n o a]`, `|dR|_F^2 = 2 |w|^2`, so in joint coordinates (eq. 11)
//! `G = J_v^T J_v / L^2 + 2 J_w^T J_w = J^T W J` with `W = diag(I / L^2, 2 I)`.
//! The geodesic term of docs/design.md section 3 is `b = J^T W Jdot qd`, so that
//! `G qdd + b = J^T W A` with `A = J qdd + Jdot qd` the tool acceleration: the geodesic
//! equation (5) multiplied by `G`.

use crate::error::Error;

/// The pose metric with position length scale `L` (m): position differences are measured in
/// units of `L`. The paper works in mm, which is `L = 1e-3`. For a non-singular 6-joint arm the
/// geodesic does not depend on `L` (docs/design.md section 4).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct PoseMetric {
    /// Position length scale `L` (m), positive.
    pub length_scale: f64,
}

impl PoseMetric {
    /// The paper's units: positions in mm, `L = 1 mm`.
    pub const PAPER: PoseMetric = PoseMetric { length_scale: 1e-3 };

    /// Weight `1 / L^2` of the linear part.
    pub fn linear_weight(&self) -> f64 {
        1.0 / (self.length_scale * self.length_scale)
    }

    /// Weight 2 of the angular part (`|dR|_F^2 = 2 |w|^2`).
    pub fn angular_weight(&self) -> f64 {
        2.0
    }

    /// Checks that `L` is positive and finite.
    pub fn validate(&self) -> Result<(), Error> {
        Error::require_positive("length scale", "positive and finite (m)", self.length_scale)
    }
}
