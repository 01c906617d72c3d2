//! A constant joint-space metric `G = K` (diagonal), `b = 0`: straight lines in joint space.
//! Added with a small weight to the pose metric it keeps `G` invertible at singularities and for
//! arms with more than 6 joints (docs/design.md section 3).

use crate::error::Error;
use crate::linalg::JointVector;

/// `G = diag(weights)`; `weights` are per joint, positive (1 / rad^2 or 1 / m^2).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct JointMetric {
    /// The diagonal of `K`.
    pub weights: JointVector,
}

impl JointMetric {
    /// `K = I` for `n` joints.
    pub fn identity(n: usize) -> JointMetric {
        JointMetric {
            weights: JointVector::from_fn(n, |_| 1.0),
        }
    }

    /// Checks `n` positive finite weights.
    pub fn validate(&self, n: usize) -> Result<(), Error> {
        if self.weights.len() != n {
            return Err(Error::JointCount {
                what: "joint-metric weights".into(),
                expected: n,
                got: self.weights.len(),
            });
        }
        for &w in self.weights.iter() {
            Error::require_positive("joint-metric weight", "positive and finite", w)?;
        }
        Ok(())
    }
}
