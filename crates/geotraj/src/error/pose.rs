//! Why a tool pose cannot be built from the numbers given ([`crate::pose`]).

use thiserror::Error;

/// A pose that cannot be built from the numbers given.
#[derive(Clone, Debug, PartialEq, Error)]
pub enum PoseError {
    /// A NaN or infinite input.
    #[error("pose {what} {value} is not finite")]
    NotFinite {
        /// Which number (`x`, `qw`, `roll`, ...).
        what: &'static str,
        /// Its value.
        value: f64,
    },
    /// A quaternion that is not of unit norm.
    #[error(
        "quaternion (qx, qy, qz, qw) = ({qx}, {qy}, {qz}, {qw}) has norm {norm}, not 1 (tolerance \
         {tolerance:e}); normalise it or ask for normalisation"
    )]
    NotUnitQuaternion {
        /// The components.
        qx: f64,
        /// The components.
        qy: f64,
        /// The components.
        qz: f64,
        /// The components.
        qw: f64,
        /// Its norm.
        norm: f64,
        /// The tolerance on `|norm - 1|`.
        tolerance: f64,
    },
    /// The zero quaternion (no rotation at all), even with normalisation asked for.
    #[error("quaternion (qx, qy, qz, qw) = (0, 0, 0, 0) has norm 0 and is no rotation")]
    ZeroQuaternion,
}
