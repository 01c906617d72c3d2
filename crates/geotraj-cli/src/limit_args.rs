//! The limit flags of `plan` and `compare` (`--max-velocity`, ..., `--acceleration-scaling`)
//! into a [`Limits`] over the robot's own.

use crate::error::CliError;
use crate::values::parse_list;
use geotraj::{LimitKind, Limits, Robot};

/// Limits for `--time-law optimal`; each overrides the robot's (URDF `velocity` and `effort`,
/// a robot file's `acceleration` and `jerk`).
#[derive(clap::Args, Clone, Debug, Default)]
pub struct LimitArgs {
    /// Joint speed limit (rad/s or m/s): one value for every joint or a comma list, one per
    /// joint.
    #[arg(long, allow_hyphen_values = true)]
    pub max_velocity: Option<String>,
    /// Joint acceleration limit (rad/s^2 or m/s^2): one value or one per joint.
    #[arg(long, allow_hyphen_values = true)]
    pub max_acceleration: Option<String>,
    /// Joint jerk limit (rad/s^3): one value or one per joint; the optimal law is then
    /// jerk-limited (a double-S along the path, not the jerk-limited optimum: see
    /// docs/time-optimal.md).
    #[arg(long, allow_hyphen_values = true)]
    pub max_jerk: Option<String>,
    /// Joint torque limit (N m or N), with gravity: one value or one per joint.
    #[arg(long, allow_hyphen_values = true)]
    pub max_torque: Option<String>,
    /// Tool linear speed limit (m/s).
    #[arg(long, allow_hyphen_values = true)]
    pub max_tool_speed: Option<f64>,
    /// Tool angular speed limit (rad/s).
    #[arg(long, allow_hyphen_values = true)]
    pub max_tool_angular_speed: Option<f64>,
    /// Tool linear acceleration limit per world axis (m/s^2).
    #[arg(long, allow_hyphen_values = true)]
    pub max_tool_acceleration: Option<f64>,
    /// Scales every joint velocity limit, in (0, 1] (MoveIt's max_velocity_scaling_factor).
    #[arg(long, allow_hyphen_values = true)]
    pub velocity_scaling: Option<f64>,
    /// Scales every joint acceleration limit, in (0, 1].
    #[arg(long, allow_hyphen_values = true)]
    pub acceleration_scaling: Option<f64>,
}

impl LimitArgs {
    /// The first flag given, if any.
    pub fn first_given(&self) -> Option<&'static str> {
        [
            ("--max-velocity", self.max_velocity.is_some()),
            ("--max-acceleration", self.max_acceleration.is_some()),
            ("--max-jerk", self.max_jerk.is_some()),
            ("--max-torque", self.max_torque.is_some()),
            ("--max-tool-speed", self.max_tool_speed.is_some()),
            (
                "--max-tool-angular-speed",
                self.max_tool_angular_speed.is_some(),
            ),
            (
                "--max-tool-acceleration",
                self.max_tool_acceleration.is_some(),
            ),
            ("--velocity-scaling", self.velocity_scaling.is_some()),
            (
                "--acceleration-scaling",
                self.acceleration_scaling.is_some(),
            ),
        ]
        .into_iter()
        .find(|(_, given)| *given)
        .map(|(flag, _)| flag)
    }

    /// The limits of the flags over the robot's, validated (a bad value names its flag).
    pub fn limits(&self, robot: &Robot) -> Result<Limits, CliError> {
        let n = robot.dof();
        let list = |flag: &str, kind: LimitKind, text: &Option<String>| match text {
            None => Ok(Vec::new()),
            Some(t) => Limits::per_joint(kind, &parse_list(flag, t)?, n)
                .map_err(|e| CliError::argument(flag, e.to_string())),
        };
        let own = Limits {
            max_velocity: list("--max-velocity", LimitKind::Velocity, &self.max_velocity)?,
            max_acceleration: list(
                "--max-acceleration",
                LimitKind::Acceleration,
                &self.max_acceleration,
            )?,
            max_jerk: list("--max-jerk", LimitKind::Jerk, &self.max_jerk)?,
            max_torque: list("--max-torque", LimitKind::Torque, &self.max_torque)?,
            max_tool_speed: self.max_tool_speed,
            max_tool_angular_speed: self.max_tool_angular_speed,
            max_tool_acceleration: self.max_tool_acceleration,
            velocity_scaling: self.velocity_scaling.unwrap_or(1.0),
            acceleration_scaling: self.acceleration_scaling.unwrap_or(1.0),
        };
        let flag_of = |kind: LimitKind| match kind {
            LimitKind::Velocity => "--max-velocity",
            LimitKind::Acceleration => "--max-acceleration",
            LimitKind::Jerk => "--max-jerk",
            LimitKind::Torque => "--max-torque",
            LimitKind::ToolSpeed => "--max-tool-speed",
            LimitKind::ToolAngularSpeed => "--max-tool-angular-speed",
            LimitKind::ToolAcceleration => "--max-tool-acceleration",
            LimitKind::VelocityScaling => "--velocity-scaling",
            LimitKind::AccelerationScaling => "--acceleration-scaling",
        };
        own.validate(n).map_err(|e| {
            let kind = match &e {
                geotraj::LimitsError::WrongLength { kind, .. }
                | geotraj::LimitsError::Negative { kind, .. }
                | geotraj::LimitsError::Zero { kind, .. }
                | geotraj::LimitsError::NotANumber { kind, .. }
                | geotraj::LimitsError::Infinite { kind, .. }
                | geotraj::LimitsError::ScalingOutOfRange { kind, .. }
                | geotraj::LimitsError::Unsupported { kind } => *kind,
                _ => LimitKind::Velocity,
            };
            CliError::argument(flag_of(kind), e.to_string())
        })?;
        Ok(own)
    }
}
