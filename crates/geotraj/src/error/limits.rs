//! [`LimitsError`]: a [`crate::limits::Limits`] that cannot be used, naming the limit, the joint
//! and the value.

use crate::limits::LimitKind;
use thiserror::Error;

/// Which joint a per-joint limit belongs to; `None` for a tool limit or a scaling factor.
fn at(joint: &Option<usize>) -> String {
    match joint {
        Some(j) => format!(" of joint {j}"),
        None => String::new(),
    }
}

/// A limit that cannot be used. Joints are numbered from 1, base to tip.
#[derive(Clone, Debug, PartialEq, Error)]
pub enum LimitsError {
    /// A per-joint list with the wrong number of entries.
    #[error("{kind} limits: {got} values given, the robot has {expected} joints")]
    WrongLength {
        /// The limit.
        kind: LimitKind,
        /// Entries given.
        got: usize,
        /// Joints of the robot.
        expected: usize,
    },
    /// A negative limit.
    #[error("{kind} limit{} is {value}; a limit must be positive", at(joint))]
    Negative {
        /// The limit.
        kind: LimitKind,
        /// The joint (1-based), for a per-joint limit.
        joint: Option<usize>,
        /// The value given.
        value: f64,
    },
    /// A zero limit (no motion would be allowed).
    #[error(
        "{kind} limit{} is 0; a limit must be positive (leave it out for no limit)",
        at(joint)
    )]
    Zero {
        /// The limit.
        kind: LimitKind,
        /// The joint (1-based), for a per-joint limit.
        joint: Option<usize>,
    },
    /// A NaN limit.
    #[error("{kind} limit{} is NaN", at(joint))]
    NotANumber {
        /// The limit.
        kind: LimitKind,
        /// The joint (1-based), for a per-joint limit.
        joint: Option<usize>,
    },
    /// An infinite limit (leave the limit out instead).
    #[error("{kind} limit{} is infinite; leave it out for no limit", at(joint))]
    Infinite {
        /// The limit.
        kind: LimitKind,
        /// The joint (1-based), for a per-joint limit.
        joint: Option<usize>,
    },
    /// A scaling factor outside `(0, 1]`.
    #[error("{kind} {value} is outside (0, 1]")]
    ScalingOutOfRange {
        /// [`LimitKind::VelocityScaling`] or [`LimitKind::AccelerationScaling`].
        kind: LimitKind,
        /// The value given.
        value: f64,
    },
    /// A joint with neither an acceleration nor a torque limit: nothing bounds how fast its
    /// speed may change, so no time-optimal law exists.
    #[error(
        "joint {joint} ({name}) has neither an acceleration nor a torque limit; give \
         --max-acceleration or --max-torque (Limits::max_acceleration / max_torque)"
    )]
    NoAccelerationOrTorque {
        /// The joint (1-based).
        joint: usize,
        /// Its name.
        name: String,
    },
    /// A torque limit on a robot without mass properties.
    #[error("torque limits need the mass properties of every moving link: {0}")]
    TorqueWithoutInertials(String),
    /// A limit the time law does not support yet.
    #[error("{kind} limits are not supported by the time-optimal law yet; leave them out")]
    Unsupported {
        /// The limit.
        kind: LimitKind,
    },
}
