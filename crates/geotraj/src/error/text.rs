//! Why numbers or a pose typed as text do not parse ([`crate::text`]).

use super::PoseError;
use thiserror::Error;

/// A comma-separated list of numbers that does not parse.
#[derive(Clone, Debug, PartialEq, Error)]
pub enum ValuesError {
    /// Nothing but spaces.
    #[error("empty list of values")]
    Empty,
    /// An item that is not a number.
    #[error("value {index} {text:?} is not a number")]
    NotANumber {
        /// 1-based position in the list.
        index: usize,
        /// The item, trimmed.
        text: String,
    },
    /// A NaN or infinite item.
    #[error("value {index} is {value}; values must be finite")]
    NotFinite {
        /// 1-based position in the list.
        index: usize,
        /// Its value.
        value: f64,
    },
}

/// A pose typed as text that does not parse.
#[derive(Clone, Debug, PartialEq, Error)]
pub enum PoseTextError {
    /// The list of numbers does not parse.
    #[error(transparent)]
    Values(#[from] ValuesError),
    /// The wrong number of values.
    #[error(
        "expected {} values {}, got {got}",
        if *.rpy { 6 } else { 7 },
        if *.rpy { "x,y,z,roll,pitch,yaw (m, rad) with --rpy" }
        else { "x,y,z,qx,qy,qz,qw (m, unit quaternion)" }
    )]
    Count {
        /// True for `x,y,z,roll,pitch,yaw`.
        rpy: bool,
        /// Values given.
        got: usize,
    },
    /// The numbers are no pose.
    #[error(transparent)]
    Pose(#[from] PoseError),
}
