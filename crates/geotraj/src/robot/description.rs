//! A robot described by a DH table as plain serde data: the content of a robot file.
//!
//! The library parses no file format; the CLI reads TOML into [`RobotDescription`]. Example:
//!
//! ```toml
//! name = "rs06l"
//! source = "the paper's Table 1"
//! convention = "modified"     # or "standard"
//! length_unit = "mm"          # "m" (default) or "mm": a, d, tool and base xyz, prismatic limits
//! angle_unit = "deg"          # "rad" (default) or "deg": alpha, theta, rpy, revolute limits
//!
//! [[joints]]
//! name = "JT1"
//! alpha = 0.0
//! a = 0.0
//! d = 0.0
//! lower = -180.0
//! upper = 180.0
//! velocity = 180.0            # optional, per second
//! acceleration = 360.0        # optional, per second squared
//! jerk = 3600.0               # optional, per second cubed
//! effort = 100.0              # optional, N m (N for a prismatic joint)
//!
//! [tool]                      # optional: after the last DH frame
//! xyz = [0.0, 0.0, 100.0]
//! rpy = [0.0, 0.0, 0.0]
//! ```

use super::dh::{joints_from_dh, DhConvention, DhRow};
use super::{Inertial, JointKind, JointLimits, Link, Robot, RobotSpec};
use crate::error::RobotError;
use nalgebra::{IsometryMatrix3, Matrix3, Rotation3, Translation3, Vector3};
use serde::{Deserialize, Serialize};

/// Unit of lengths in a robot file.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "lowercase")]
pub enum LengthUnit {
    /// Metres.
    #[default]
    M,
    /// Millimetres.
    Mm,
}

impl LengthUnit {
    /// Metres per unit.
    pub fn to_si(self) -> f64 {
        match self {
            LengthUnit::M => 1.0,
            LengthUnit::Mm => 1e-3,
        }
    }
}

/// Unit of angles in a robot file.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "lowercase")]
pub enum AngleUnit {
    /// Radians.
    #[default]
    Rad,
    /// Degrees.
    Deg,
}

impl AngleUnit {
    /// Radians per unit.
    pub fn to_si(self) -> f64 {
        match self {
            AngleUnit::Rad => 1.0,
            AngleUnit::Deg => std::f64::consts::PI / 180.0,
        }
    }
}

/// A fixed transform `Trans(xyz) RotZ(yaw) RotY(pitch) RotX(roll)` (the URDF convention).
#[derive(Clone, Copy, Debug, Default, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct FixedTransform {
    /// Translation, in the file's length unit.
    #[serde(default)]
    pub xyz: [f64; 3],
    /// Roll, pitch, yaw, in the file's angle unit.
    #[serde(default)]
    pub rpy: [f64; 3],
}

impl FixedTransform {
    fn to_isometry(self, length: f64, angle: f64) -> IsometryMatrix3<f64> {
        let [x, y, z] = self.xyz.map(|v| v * length);
        let [r, p, yw] = self.rpy.map(|v| v * angle);
        IsometryMatrix3::from_parts(
            Translation3::new(x, y, z),
            Rotation3::from_euler_angles(r, p, yw),
        )
    }
}

/// Mass properties of the link a joint moves, in that link's DH frame.
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct InertialDescription {
    /// Mass (kg).
    pub mass: f64,
    /// Centre of mass, in the file's length unit.
    pub com: [f64; 3],
    /// `[ixx, ixy, ixz, iyy, iyz, izz]` about the centre of mass (kg m^2, always SI).
    pub inertia: [f64; 6],
}

/// One DH row of a robot file.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct DhJointDescription {
    /// Joint name (default `j1`, `j2`, ...).
    #[serde(default)]
    pub name: Option<String>,
    /// `revolute` (default) or `prismatic`.
    #[serde(default = "revolute", rename = "type")]
    pub kind: JointKind,
    /// Link twist.
    pub alpha: f64,
    /// Link length.
    pub a: f64,
    /// Link offset.
    pub d: f64,
    /// Joint angle offset (default 0).
    #[serde(default)]
    pub theta: f64,
    /// Lower position limit (default: none).
    #[serde(default)]
    pub lower: Option<f64>,
    /// Upper position limit (default: none).
    #[serde(default)]
    pub upper: Option<f64>,
    /// Speed limit, per second (default: none).
    #[serde(default)]
    pub velocity: Option<f64>,
    /// Effort limit, N m or N (default: none).
    #[serde(default)]
    pub effort: Option<f64>,
    /// Acceleration limit, per second squared (default: none).
    #[serde(default)]
    pub acceleration: Option<f64>,
    /// Jerk limit, per second cubed (default: none).
    #[serde(default)]
    pub jerk: Option<f64>,
    /// Mass properties of the link this joint moves (default: none).
    #[serde(default)]
    pub inertial: Option<InertialDescription>,
}

fn revolute() -> JointKind {
    JointKind::Revolute
}

/// A robot file's content: a DH table with units, limits and an optional tool transform.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct RobotDescription {
    /// Short name.
    pub name: String,
    /// Where the numbers come from.
    #[serde(default)]
    pub source: String,
    /// `modified` (Craig) or `standard` DH.
    pub convention: DhConvention,
    /// Unit of every length in the file.
    #[serde(default)]
    pub length_unit: LengthUnit,
    /// Unit of every angle in the file.
    #[serde(default)]
    pub angle_unit: AngleUnit,
    /// Pose of the base in the world (default: identity).
    #[serde(default)]
    pub base: Option<FixedTransform>,
    /// Tool frame after the last DH frame (default: identity).
    #[serde(default)]
    pub tool: Option<FixedTransform>,
    /// The DH rows, base to tip.
    pub joints: Vec<DhJointDescription>,
}

impl RobotDescription {
    /// Converts to SI units and builds the validated [`Robot`].
    pub fn build(&self) -> Result<Robot, RobotError> {
        let length = self.length_unit.to_si();
        let angle = self.angle_unit.to_si();
        let rows: Vec<DhRow> = self
            .joints
            .iter()
            .enumerate()
            .map(|(i, j)| {
                let unit = match j.kind {
                    JointKind::Revolute => angle,
                    JointKind::Prismatic => length,
                };
                DhRow {
                    name: j.name.clone().unwrap_or_else(|| format!("j{}", i + 1)),
                    kind: j.kind,
                    alpha: j.alpha * angle,
                    a: j.a * length,
                    d: j.d * length,
                    theta_offset: j.theta * angle,
                    limits: JointLimits {
                        lower: j.lower.map_or(f64::NEG_INFINITY, |v| v * unit),
                        upper: j.upper.map_or(f64::INFINITY, |v| v * unit),
                        velocity: j.velocity.map(|v| v * unit),
                        effort: j.effort,
                        acceleration: j.acceleration.map(|v| v * unit),
                        jerk: j.jerk.map(|v| v * unit),
                    },
                }
            })
            .collect();
        let tool = self.tool.unwrap_or_default().to_isometry(length, angle);
        let (joints, tool) = joints_from_dh(self.convention, &rows, tool);
        let links = self.links(&rows, length);
        Robot::new(RobotSpec {
            name: self.name.clone(),
            source: self.source.clone(),
            base: self.base.unwrap_or_default().to_isometry(length, angle),
            joints,
            links,
            tool,
        })
    }

    /// Links with the inertials of the file, moved from the DH frames into the model's link
    /// frames: they coincide for modified DH; for standard DH, DH frame `i` is link frame `i`
    /// followed by `RotZ(theta) TransZ(d) TransX(a) RotX(alpha)` of row `i`.
    fn links(&self, rows: &[DhRow], length: f64) -> Vec<Link> {
        if self.joints.iter().all(|j| j.inertial.is_none()) {
            return Vec::new();
        }
        let mut links = vec![Link {
            name: "base".into(),
            inertial: None,
        }];
        for (row, j) in rows.iter().zip(&self.joints) {
            let inertial = j.inertial.map(|d| {
                let [ixx, ixy, ixz, iyy, iyz, izz] = d.inertia;
                let com = Vector3::from(d.com) * length;
                let inertia = Matrix3::new(ixx, ixy, ixz, ixy, iyy, iyz, ixz, iyz, izz);
                match self.convention {
                    DhConvention::Modified => Inertial {
                        mass: d.mass,
                        center_of_mass: com,
                        inertia,
                    },
                    DhConvention::Standard => {
                        let post = IsometryMatrix3::from_parts(
                            Translation3::new(0.0, 0.0, row.d),
                            Rotation3::from_axis_angle(&Vector3::z_axis(), row.theta_offset),
                        ) * IsometryMatrix3::from_parts(
                            Translation3::new(row.a, 0.0, 0.0),
                            Rotation3::from_axis_angle(&Vector3::x_axis(), row.alpha),
                        );
                        let r = post.rotation.matrix();
                        Inertial {
                            mass: d.mass,
                            center_of_mass: (post * nalgebra::Point3::from(com)).coords,
                            inertia: r * inertia * r.transpose(),
                        }
                    }
                }
            });
            links.push(Link {
                name: format!("{}_link", row.name),
                inertial,
            });
        }
        links
    }
}
