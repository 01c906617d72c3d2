//! [`Limits`]: the kinematic and dynamic limits of a move as plain data, in the style of
//! Ruckig's `InputParameter` (per-joint arrays, checked by [`Limits::validate`] with errors that
//! name the limit, the joint and the value).
//!
//! Per-joint limits are lists with one entry per joint (`None`: that joint has no such limit);
//! an empty list means no joint has one. Joint limits come from the robot
//! ([`Limits::from_robot`]: URDF `velocity` and `effort`, a robot file's `acceleration` and
//! `jerk`) and may be overridden entry by entry. The tool limits are on the tool frame's
//! origin in the world frame.
//!
//! The scaling factors are MoveIt's `max_velocity_scaling_factor` and
//! `max_acceleration_scaling_factor`, with joint semantics: they multiply the joint velocity
//! and the joint acceleration limits, never the torque or the tool limits.

use crate::error::LimitsError;
use crate::robot::Robot;

/// The kind of a limit, for messages and for the limit a phase of a time law runs against.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub enum LimitKind {
    /// Joint velocity `|qd_i|` (rad/s or m/s).
    Velocity,
    /// Joint acceleration `|qdd_i|` (rad/s^2 or m/s^2).
    Acceleration,
    /// Joint jerk `|qddd_i|` (rad/s^3 or m/s^3).
    Jerk,
    /// Joint torque `|tau_i|` (N m or N), `tau = M(q) qdd + C(q, qd) qd + g(q)`.
    Torque,
    /// Tool linear speed `|v|` (m/s).
    ToolSpeed,
    /// Tool angular speed `|omega|` (rad/s).
    ToolAngularSpeed,
    /// Tool linear acceleration, per world axis: `max(|a_x|, |a_y|, |a_z|)` (m/s^2).
    ToolAcceleration,
    /// The joint velocity scaling factor in `(0, 1]`.
    VelocityScaling,
    /// The joint acceleration scaling factor in `(0, 1]`.
    AccelerationScaling,
}

impl LimitKind {
    /// True for the limits given per joint.
    pub fn is_per_joint(self) -> bool {
        matches!(
            self,
            LimitKind::Velocity | LimitKind::Acceleration | LimitKind::Jerk | LimitKind::Torque
        )
    }

    /// The SI unit of the limit for a revolute joint or the tool.
    pub fn unit(self) -> &'static str {
        match self {
            LimitKind::Velocity | LimitKind::ToolAngularSpeed => "rad/s",
            LimitKind::Acceleration => "rad/s^2",
            LimitKind::Jerk => "rad/s^3",
            LimitKind::Torque => "N m",
            LimitKind::ToolSpeed => "m/s",
            LimitKind::ToolAcceleration => "m/s^2",
            LimitKind::VelocityScaling | LimitKind::AccelerationScaling => "",
        }
    }
}

impl std::fmt::Display for LimitKind {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.write_str(match self {
            LimitKind::Velocity => "velocity",
            LimitKind::Acceleration => "acceleration",
            LimitKind::Jerk => "jerk",
            LimitKind::Torque => "torque",
            LimitKind::ToolSpeed => "tool speed",
            LimitKind::ToolAngularSpeed => "tool angular speed",
            LimitKind::ToolAcceleration => "tool acceleration",
            LimitKind::VelocityScaling => "velocity scaling",
            LimitKind::AccelerationScaling => "acceleration scaling",
        })
    }
}

/// The limits of a move. `Limits::default()` has no limit at all and scaling 1.
#[derive(Clone, Debug, PartialEq)]
pub struct Limits {
    /// Joint speed limits `|qd_i| <= v_i`, one entry per joint or empty.
    pub max_velocity: Vec<Option<f64>>,
    /// Joint acceleration limits `|qdd_i| <= a_i`.
    pub max_acceleration: Vec<Option<f64>>,
    /// Joint jerk limits `|qddd_i| <= j_i`.
    pub max_jerk: Vec<Option<f64>>,
    /// Joint torque limits `|tau_i| <= tau_max_i`, with gravity.
    pub max_torque: Vec<Option<f64>>,
    /// Tool linear speed limit (m/s).
    pub max_tool_speed: Option<f64>,
    /// Tool angular speed limit (rad/s).
    pub max_tool_angular_speed: Option<f64>,
    /// Tool linear acceleration limit per world axis (m/s^2): each of `|a_x|`, `|a_y|`,
    /// `|a_z|` stays below it (a box, which keeps the constraint linear in the path
    /// acceleration; the Euclidean norm may then reach `sqrt(3)` times the value).
    pub max_tool_acceleration: Option<f64>,
    /// Multiplies every joint velocity limit, in `(0, 1]`.
    pub velocity_scaling: f64,
    /// Multiplies every joint acceleration limit, in `(0, 1]`.
    pub acceleration_scaling: f64,
}

impl Default for Limits {
    fn default() -> Self {
        Limits {
            max_velocity: Vec::new(),
            max_acceleration: Vec::new(),
            max_jerk: Vec::new(),
            max_torque: Vec::new(),
            max_tool_speed: None,
            max_tool_angular_speed: None,
            max_tool_acceleration: None,
            velocity_scaling: 1.0,
            acceleration_scaling: 1.0,
        }
    }
}

/// Checks one limit value: positive and finite.
fn check_value(kind: LimitKind, joint: Option<usize>, value: f64) -> Result<(), LimitsError> {
    if value.is_nan() {
        Err(LimitsError::NotANumber { kind, joint })
    } else if value.is_infinite() {
        Err(LimitsError::Infinite { kind, joint })
    } else if value < 0.0 {
        Err(LimitsError::Negative { kind, joint, value })
    } else if value == 0.0 {
        Err(LimitsError::Zero { kind, joint })
    } else {
        Ok(())
    }
}

impl Limits {
    /// The limits a robot description carries: each joint's velocity, acceleration, jerk and
    /// effort limit where it has one; no tool limit, scaling 1.
    pub fn from_robot(robot: &Robot) -> Limits {
        let pick = |f: fn(&crate::robot::JointLimits) -> Option<f64>| -> Vec<Option<f64>> {
            let v: Vec<Option<f64>> = robot.joints().iter().map(|j| f(&j.limits)).collect();
            if v.iter().all(Option::is_none) {
                Vec::new()
            } else {
                v
            }
        };
        Limits {
            max_velocity: pick(|l| l.velocity),
            max_acceleration: pick(|l| l.acceleration),
            max_jerk: pick(|l| l.jerk),
            max_torque: pick(|l| l.effort),
            ..Limits::default()
        }
    }

    /// These limits with the robot's where they give none: a per-joint list that is empty, or
    /// an entry that is `None`, takes the robot's value ([`Limits::from_robot`]); the robot's
    /// effort limits only when every moving link has mass properties (without them no torque
    /// can be computed, and a URDF's efforts would make every plan of such an arm fail). Tool
    /// limits and scaling factors are these limits' own.
    pub fn or_robot(&self, robot: &Robot) -> Limits {
        let mut own = Limits::from_robot(robot);
        if crate::dynamics::require_inertials(robot).is_err() {
            own.max_torque.clear();
        }
        let merge = |mine: &[Option<f64>], theirs: &[Option<f64>]| -> Vec<Option<f64>> {
            if mine.is_empty() {
                return theirs.to_vec();
            }
            if theirs.is_empty() || mine.len() != theirs.len() {
                // (A list of the wrong length stays as given, for validate to name it.)
                return mine.to_vec();
            }
            mine.iter().zip(theirs).map(|(m, t)| m.or(*t)).collect()
        };
        Limits {
            max_velocity: merge(&self.max_velocity, &own.max_velocity),
            max_acceleration: merge(&self.max_acceleration, &own.max_acceleration),
            max_jerk: merge(&self.max_jerk, &own.max_jerk),
            max_torque: merge(&self.max_torque, &own.max_torque),
            ..self.clone()
        }
    }

    /// A per-joint list from one value for every joint (`values.len() == 1`) or one value per
    /// joint (`values.len() == n`), the command line's `--max-velocity 2` or
    /// `--max-velocity 2,2,3,3,4,4`.
    pub fn per_joint(
        kind: LimitKind,
        values: &[f64],
        n: usize,
    ) -> Result<Vec<Option<f64>>, LimitsError> {
        match values.len() {
            1 => Ok(vec![Some(values[0]); n]),
            len if len == n => Ok(values.iter().map(|&v| Some(v)).collect()),
            got => Err(LimitsError::WrongLength {
                kind,
                got,
                expected: n,
            }),
        }
    }

    /// The per-joint list of `kind` (empty for a tool limit or a scaling factor).
    pub fn joint_list(&self, kind: LimitKind) -> &[Option<f64>] {
        match kind {
            LimitKind::Velocity => &self.max_velocity,
            LimitKind::Acceleration => &self.max_acceleration,
            LimitKind::Jerk => &self.max_jerk,
            LimitKind::Torque => &self.max_torque,
            _ => &[],
        }
    }

    /// Checks the limits for a robot with `n` joints: every per-joint list empty or of length
    /// `n`, every value positive and finite, both scaling factors in `(0, 1]`. The first
    /// problem is the error.
    pub fn validate(&self, n: usize) -> Result<(), LimitsError> {
        for kind in [
            LimitKind::Velocity,
            LimitKind::Acceleration,
            LimitKind::Jerk,
            LimitKind::Torque,
        ] {
            let list = self.joint_list(kind);
            if !list.is_empty() && list.len() != n {
                return Err(LimitsError::WrongLength {
                    kind,
                    got: list.len(),
                    expected: n,
                });
            }
            for (i, v) in list.iter().enumerate() {
                if let Some(v) = *v {
                    check_value(kind, Some(i + 1), v)?;
                }
            }
        }
        for (kind, value) in [
            (LimitKind::ToolSpeed, self.max_tool_speed),
            (LimitKind::ToolAngularSpeed, self.max_tool_angular_speed),
            (LimitKind::ToolAcceleration, self.max_tool_acceleration),
        ] {
            if let Some(v) = value {
                check_value(kind, None, v)?;
            }
        }
        for (kind, value) in [
            (LimitKind::VelocityScaling, self.velocity_scaling),
            (LimitKind::AccelerationScaling, self.acceleration_scaling),
        ] {
            if !(value > 0.0 && value <= 1.0) {
                return Err(LimitsError::ScalingOutOfRange { kind, value });
            }
        }
        Ok(())
    }

    /// The effective velocity limit of joint `i` (0-based): `max_velocity[i] *
    /// velocity_scaling`.
    pub fn velocity(&self, i: usize) -> Option<f64> {
        entry(&self.max_velocity, i).map(|v| v * self.velocity_scaling)
    }

    /// The effective acceleration limit of joint `i`: `max_acceleration[i] *
    /// acceleration_scaling`.
    pub fn acceleration(&self, i: usize) -> Option<f64> {
        entry(&self.max_acceleration, i).map(|v| v * self.acceleration_scaling)
    }

    /// The jerk limit of joint `i`.
    pub fn jerk(&self, i: usize) -> Option<f64> {
        entry(&self.max_jerk, i)
    }

    /// The torque limit of joint `i`.
    pub fn torque(&self, i: usize) -> Option<f64> {
        entry(&self.max_torque, i)
    }

    /// True when some joint has a torque limit.
    pub fn has_torque(&self) -> bool {
        self.max_torque.iter().any(Option::is_some)
    }

    /// True when some joint has a jerk limit.
    pub fn has_jerk(&self) -> bool {
        self.max_jerk.iter().any(Option::is_some)
    }

    /// Checks that every joint of `robot` has an acceleration or a torque limit (what a
    /// time-optimal law needs), naming the first joint that has neither.
    pub fn require_acceleration_or_torque(&self, robot: &Robot) -> Result<(), LimitsError> {
        for (i, joint) in robot.joints().iter().enumerate() {
            if self.acceleration(i).is_none() && self.torque(i).is_none() {
                return Err(LimitsError::NoAccelerationOrTorque {
                    joint: i + 1,
                    name: joint.name.clone(),
                });
            }
        }
        Ok(())
    }
}

fn entry(list: &[Option<f64>], i: usize) -> Option<f64> {
    list.get(i).copied().flatten()
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn validation_names_the_kind_the_joint_and_the_value() {
        let mut l = Limits {
            max_velocity: vec![Some(1.0), Some(-2.0)],
            ..Limits::default()
        };
        assert_eq!(
            l.validate(2),
            Err(LimitsError::Negative {
                kind: LimitKind::Velocity,
                joint: Some(2),
                value: -2.0
            })
        );
        assert!(matches!(
            l.validate(3),
            Err(LimitsError::WrongLength {
                got: 2,
                expected: 3,
                ..
            })
        ));
        l.max_velocity = vec![Some(1.0), None];
        assert_eq!(l.validate(2), Ok(()));
        l.velocity_scaling = 1.5;
        assert!(matches!(
            l.validate(2),
            Err(LimitsError::ScalingOutOfRange { value, .. }) if value == 1.5
        ));
        let msg = LimitsError::Zero {
            kind: LimitKind::Torque,
            joint: Some(3),
        }
        .to_string();
        assert!(msg.contains("torque limit of joint 3 is 0"), "{msg}");
    }

    #[test]
    fn per_joint_lists_take_one_value_or_one_per_joint() {
        assert_eq!(
            Limits::per_joint(LimitKind::Jerk, &[2.0], 3),
            Ok(vec![Some(2.0); 3])
        );
        assert!(Limits::per_joint(LimitKind::Jerk, &[1.0, 2.0], 3).is_err());
    }
}
