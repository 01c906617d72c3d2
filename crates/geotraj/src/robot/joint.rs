//! One joint of a serial chain: where it sits on its parent, how it moves, and its limits.

use nalgebra::{IsometryMatrix3, Translation3, Unit, UnitVector3, Vector3};

/// How a joint moves its child link.
#[derive(Clone, Copy, Debug, PartialEq, Eq, serde::Serialize, serde::Deserialize)]
#[serde(rename_all = "lowercase")]
pub enum JointKind {
    /// Rotation by `q` (rad) about the joint axis.
    Revolute,
    /// Translation by `q` (m) along the joint axis.
    Prismatic,
}

/// Limits of one joint, in SI units (rad, rad/s, rad/s^2, rad/s^3, N m for revolute; m, m/s,
/// m/s^2, m/s^3, N for prismatic).
#[derive(Clone, Copy, Debug, PartialEq, serde::Serialize, serde::Deserialize)]
pub struct JointLimits {
    /// Lowest allowed position.
    pub lower: f64,
    /// Highest allowed position.
    pub upper: f64,
    /// Largest allowed speed `|qd|`, where known.
    pub velocity: Option<f64>,
    /// Largest allowed effort `|tau|`, where known.
    pub effort: Option<f64>,
    /// Largest allowed acceleration `|qdd|`, where known (URDF has none; a robot file may
    /// give one).
    pub acceleration: Option<f64>,
    /// Largest allowed jerk `|qddd|`, where known.
    pub jerk: Option<f64>,
}

impl JointLimits {
    /// Position limits only.
    pub fn position(lower: f64, upper: f64) -> Self {
        JointLimits {
            lower,
            upper,
            velocity: None,
            effort: None,
            acceleration: None,
            jerk: None,
        }
    }

    /// True when `lower <= q <= upper`.
    pub fn contains(&self, q: f64) -> bool {
        self.lower <= q && q <= self.upper
    }
}

/// A joint of a serial chain.
///
/// The frame of link `i` (the link this joint moves) is
/// `T_i = T_{i-1} * origin * motion(q_i)`, where `motion` is a rotation about `axis` by `q_i`
/// (revolute) or a translation along `axis` by `q_i` (prismatic). `axis` is a unit vector in the
/// joint frame (`T_{i-1} * origin`), which is the URDF convention; a DH row is one special case
/// of it (see [`crate::robot::dh`]).
#[derive(Clone, Debug, PartialEq)]
pub struct Joint {
    /// Name, unique in the chain.
    pub name: String,
    /// Revolute or prismatic.
    pub kind: JointKind,
    /// Pose of the joint frame in the parent link frame at `q = 0`.
    pub origin: IsometryMatrix3<f64>,
    /// Unit axis of motion in the joint frame.
    pub axis: UnitVector3<f64>,
    /// Position, velocity and effort limits.
    pub limits: JointLimits,
}

impl Joint {
    /// The joint's own motion `motion(q)` as a rigid transform.
    pub fn motion(&self, q: f64) -> IsometryMatrix3<f64> {
        match self.kind {
            JointKind::Revolute => IsometryMatrix3::from_parts(
                Translation3::identity(),
                nalgebra::Rotation3::from_axis_angle(&self.axis, q),
            ),
            JointKind::Prismatic => {
                IsometryMatrix3::from_parts(Translation3::from(self.axis.into_inner() * q), {
                    nalgebra::Rotation3::identity()
                })
            }
        }
    }

    /// A joint about (or along) the z axis of its joint frame, the DH convention.
    pub fn about_z(
        name: impl Into<String>,
        kind: JointKind,
        origin: IsometryMatrix3<f64>,
        limits: JointLimits,
    ) -> Joint {
        Joint {
            name: name.into(),
            kind,
            origin,
            axis: Unit::new_unchecked(Vector3::z()),
            limits,
        }
    }
}
