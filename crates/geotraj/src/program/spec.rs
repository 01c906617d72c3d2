//! [`Program`]: a motion program as written in its TOML file (`docs/programs.md`), and its
//! parsing ([`Program::from_toml`]).

use crate::error::{Error, ProgramError};
use serde::Deserialize;

/// A motion program: a start configuration and a sequence of moves, run as one trajectory by
/// [`super::run_program`]. Every table rejects keys it does not know.
#[derive(Clone, Debug, PartialEq, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Program {
    /// The robot: a built-in name, a TOML robot file or a URDF (resolved by the caller; the
    /// library runs a program on a [`crate::Robot`] it is given).
    #[serde(default)]
    pub robot: Option<String>,
    /// Base link of a URDF chain.
    #[serde(default)]
    pub base: Option<String>,
    /// Tip link of a URDF chain.
    #[serde(default)]
    pub tip: Option<String>,
    /// Start configuration (rad, m for prismatic joints).
    pub start: Vec<f64>,
    /// `optimal` (default): the time-optimal law under [`Program::limits`] over the whole
    /// program; `uniform`, `quintic` or `septic`: each move takes its own `duration`, the law
    /// runs rest to rest between the corners where the arm stops.
    #[serde(default = "default_time_law")]
    pub time_law: String,
    /// The limits, as the command line's limit flags.
    #[serde(default)]
    pub limits: ProgramLimits,
    /// The moves, in order (`[[move]]` tables).
    #[serde(default, rename = "move")]
    pub moves: Vec<MoveSpec>,
}

fn default_time_law() -> String {
    "optimal".to_string()
}

/// One value for every joint, or one per joint.
#[derive(Clone, Debug, PartialEq, Deserialize)]
#[serde(untagged)]
pub enum PerJoint {
    /// The same limit on every joint.
    One(f64),
    /// One limit per joint.
    Each(Vec<f64>),
}

impl PerJoint {
    /// The values as a list.
    pub fn values(&self) -> Vec<f64> {
        match self {
            PerJoint::One(v) => vec![*v],
            PerJoint::Each(v) => v.clone(),
        }
    }
}

/// The `[limits]` table: the names of the command line's limit flags.
#[derive(Clone, Debug, Default, PartialEq, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct ProgramLimits {
    /// Joint speed (rad/s), one or per joint.
    pub max_velocity: Option<PerJoint>,
    /// Joint acceleration (rad/s^2).
    pub max_acceleration: Option<PerJoint>,
    /// Joint jerk (rad/s^3).
    pub max_jerk: Option<PerJoint>,
    /// Joint torque (N m).
    pub max_torque: Option<PerJoint>,
    /// Tool speed (m/s).
    pub max_tool_speed: Option<f64>,
    /// Tool angular speed (rad/s).
    pub max_tool_angular_speed: Option<f64>,
    /// Tool linear acceleration per world axis (m/s^2).
    pub max_tool_acceleration: Option<f64>,
    /// Scales every joint velocity limit, in (0, 1].
    pub velocity_scaling: Option<f64>,
    /// Scales every joint acceleration limit, in (0, 1].
    pub acceleration_scaling: Option<f64>,
}

impl ProgramLimits {
    /// Whether any limit is given.
    pub fn is_empty(&self) -> bool {
        *self == ProgramLimits::default()
    }

    /// The limits for an `n`-joint robot (not yet merged with the robot's own).
    pub fn limits(&self, n: usize) -> Result<crate::Limits, Error> {
        use crate::limits::{LimitKind, Limits};
        let list = |kind, v: &Option<PerJoint>| -> Result<Vec<Option<f64>>, Error> {
            match v {
                None => Ok(Vec::new()),
                Some(p) => Ok(Limits::per_joint(kind, &p.values(), n)?),
            }
        };
        Ok(Limits {
            max_velocity: list(LimitKind::Velocity, &self.max_velocity)?,
            max_acceleration: list(LimitKind::Acceleration, &self.max_acceleration)?,
            max_jerk: list(LimitKind::Jerk, &self.max_jerk)?,
            max_torque: list(LimitKind::Torque, &self.max_torque)?,
            max_tool_speed: self.max_tool_speed,
            max_tool_angular_speed: self.max_tool_angular_speed,
            max_tool_acceleration: self.max_tool_acceleration,
            velocity_scaling: self.velocity_scaling.unwrap_or(1.0),
            acceleration_scaling: self.acceleration_scaling.unwrap_or(1.0),
        })
    }
}

/// The kind of a move.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Deserialize)]
#[serde(rename_all = "lowercase")]
pub enum MoveKind {
    /// A geodesic of the pose metric: the tool on a straight line, its orientation turning
    /// uniformly.
    Line,
    /// A geodesic of the joint metric: the point-to-point move of industrial controllers.
    Joint,
    /// A circular move through `via` to the target.
    Arc,
}

/// One `[[move]]` table.
#[derive(Clone, Debug, PartialEq, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct MoveSpec {
    /// `line`, `joint` or `arc`.
    pub kind: MoveKind,
    /// Target configuration (rad, m).
    #[serde(default)]
    pub to: Option<Vec<f64>>,
    /// Target tool pose `x, y, z, qx, qy, qz, qw` (m; unit quaternion, ROS order).
    #[serde(default)]
    pub to_pose: Option<Vec<f64>>,
    /// An arc's via point `x, y, z` (m).
    #[serde(default)]
    pub via: Option<[f64; 3]>,
    /// Blend radius at the move's target (m); 0 (the default): the arm stops there.
    #[serde(default)]
    pub blend: f64,
    /// Duration of the move (s) under the `uniform`, `quintic` and `septic` time laws.
    #[serde(default)]
    pub duration: Option<f64>,
    /// The move's metric ([`crate::metric::parse_metric`] grammar), instead of the kind's
    /// (`line`: the pose metric, `joint`: the joint metric). Not for arcs.
    #[serde(default)]
    pub metric: Option<String>,
}

impl Program {
    /// Parses a program from its TOML text. Errors: [`ProgramError::Parse`] with the parser's
    /// message, its line, and the index of the move whose table holds the error.
    pub fn from_toml(text: &str) -> Result<Program, Error> {
        toml::from_str(text).map_err(|e| {
            let span = e.span();
            let index = span.as_ref().and_then(|r| move_at(text, r.start));
            let line = span.map(|r| text[..r.start.min(text.len())].lines().count().max(1));
            let message = e.message().trim().to_string();
            let message = match line {
                Some(l) => format!("{message} (line {l})"),
                None => message,
            };
            Error::from(Box::new(ProgramError::Parse { index, message }))
        })
    }
}

/// The 1-based index of the `[[move]]` table that holds byte `offset` of `text`, if any.
fn move_at(text: &str, offset: usize) -> Option<usize> {
    let mut index = None;
    let mut count = 0;
    let mut pos = 0;
    for line in text.split_inclusive('\n') {
        if pos > offset {
            break;
        }
        let t = line.trim_start();
        if t.starts_with("[[move]]") {
            count += 1;
            index = Some(count);
        } else if t.starts_with('[') {
            index = None;
        }
        pos += line.len();
    }
    index
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn an_unknown_key_names_its_move() {
        let text = "start = [0.0]\n[[move]]\nkind = \"joint\"\nto = [1.0]\n[[move]]\nkind = \"joint\"\nspeed = 2\n";
        let e = Program::from_toml(text).unwrap_err();
        let Error::Program(p) = &e else { panic!("{e}") };
        let ProgramError::Parse { index, message } = p.as_ref() else {
            panic!("{e}")
        };
        assert_eq!(*index, Some(2));
        assert!(message.contains("speed"), "{message}");
    }
}
