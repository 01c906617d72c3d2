//! The paper's pose metric (eqs. 10 and 12): `g = |dP|^2 / L^2 + |dn|^2 + |do|^2 + |da|^2`.
//!
//! With `R = [n o a]`, `|dR|_F^2 = 2 |w|^2`, so in joint coordinates (eq. 11)
//! `G = J_v^T J_v / L^2 + 2 J_w^T J_w = J^T W J` with `W = diag(I / L^2, 2 I)`.
//! The geodesic term of docs/design.md section 3 is `b = J^T W Jdot qd`, so that
//! `G qdd + b = J^T W A` with `A = J qdd + Jdot qd` the tool acceleration: the geodesic
//! equation (5) multiplied by `G`.

use crate::error::Error;

/// The smallest length scale `L` (m) accepted: the weight `1 / L^2` is then 1e120, and the
/// metric's entries (sums of products of that weight with Jacobian entries) and their
/// products in the solvers stay far from overflow (below about 1e-154, `1 / L^2` itself is
/// infinite).
pub const MIN_LENGTH_SCALE: f64 = 1e-60;

/// The largest length scale `L` (m) accepted (`1 / L^2` = 1e-120, far from underflow).
pub const MAX_LENGTH_SCALE: f64 = 1e60;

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

    /// Checks that `L` is in `[MIN_LENGTH_SCALE, MAX_LENGTH_SCALE]`.
    pub fn validate(&self) -> Result<(), Error> {
        Error::require_positive("length scale", "positive and finite (m)", self.length_scale)?;
        if !(MIN_LENGTH_SCALE..=MAX_LENGTH_SCALE).contains(&self.length_scale) {
            return Err(Error::InvalidParameter {
                name: "length scale",
                requirement: "from 1e-60 to 1e60 m (so that the weight 1/L^2, and products of \
                              metric entries, stay finite)",
                value: self.length_scale,
            });
        }
        Ok(())
    }
}
