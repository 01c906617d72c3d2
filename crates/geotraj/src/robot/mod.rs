//! The robot model: an immutable serial chain of revolute and prismatic joints.
//!
//! Built from a DH table ([`dh`]), a robot description ([`description`]) or one of the
//! [`builtin`] arms. Like Pinocchio's `Model`, a [`Robot`] never changes after construction;
//! every algorithm is a plain function of `(robot, q, qd, ...)`.

pub mod builtin;
pub mod description;
pub mod dh;
mod inertial;
mod joint;
mod placement;
pub mod urdf;
pub mod visual;

pub(crate) use inertial::MassDistribution;
pub use inertial::{Inertial, Link};
pub use joint::{Joint, JointKind, JointLimits};
pub(crate) use placement::{JointStep, Placement};

use crate::error::{Error, RobotError};
use crate::linalg::{JointVector, MAX_JOINTS};
use nalgebra::IsometryMatrix3;
use visual::{RobotVisuals, VisualShape};

/// Everything that defines a robot, as plain data; [`Robot::new`] checks it.
#[derive(Clone, Debug)]
pub struct RobotSpec {
    /// Short name (`rs06l`).
    pub name: String,
    /// Where the numbers come from (datasheet, paper, toolbox model).
    pub source: String,
    /// Pose of the first joint's parent (the base link) in the world frame.
    pub base: IsometryMatrix3<f64>,
    /// The joints from base to tip.
    pub joints: Vec<Joint>,
    /// `joints.len() + 1` links: the base, then the link each joint moves. Empty means
    /// unnamed links without inertial data.
    pub links: Vec<Link>,
    /// Pose of the tool frame in the last link's frame.
    pub tool: IsometryMatrix3<f64>,
}

/// An immutable, validated serial chain.
#[derive(Clone, Debug)]
pub struct Robot {
    spec: RobotSpec,
    /// What the per-configuration algorithms need of the spec, computed once (see
    /// [`Robot::joint_steps`]).
    joint_steps: Vec<JointStep>,
    tool_placement: Placement,
    mass_distributions: Vec<MassDistribution>,
    moving_links_have_inertials: bool,
    /// What the links look like, where the description says (see [`Robot::with_visuals`]).
    visuals: Option<RobotVisuals>,
}

impl Robot {
    /// Validates `spec`: 1 to [`MAX_JOINTS`] joints with unique names, finite unit axes and
    /// origins, `lower <= upper` limits, positive velocity and effort limits, and sound inertials.
    pub fn new(mut spec: RobotSpec) -> Result<Robot, RobotError> {
        let n = spec.joints.len();
        if n == 0 {
            return Err(RobotError::NoJoints);
        }
        if n > MAX_JOINTS {
            return Err(RobotError::TooManyJoints {
                count: n,
                max: MAX_JOINTS,
            });
        }
        if !isometry_is_finite(&spec.base) {
            return Err(RobotError::NotFinite {
                place: "base pose".into(),
            });
        }
        if !isometry_is_finite(&spec.tool) {
            return Err(RobotError::NotFinite {
                place: "tool pose".into(),
            });
        }
        for (i, joint) in spec.joints.iter().enumerate() {
            let label = || format!("joint {} ({})", i + 1, joint.name);
            if spec.joints[..i].iter().any(|j| j.name == joint.name) {
                return Err(RobotError::DuplicateJointName(joint.name.clone()));
            }
            if !isometry_is_finite(&joint.origin) {
                return Err(RobotError::NotFinite {
                    place: format!("{} origin", label()),
                });
            }
            let axis = joint.axis.into_inner();
            if !(axis.iter().all(|x| x.is_finite()) && (axis.norm() - 1.0).abs() < 1e-9) {
                return Err(RobotError::BadAxis {
                    joint: label(),
                    axis: [axis.x, axis.y, axis.z],
                });
            }
            let l = &joint.limits;
            if l.lower.is_nan() || l.upper.is_nan() {
                return Err(RobotError::NotFinite {
                    place: format!("{} limits", label()),
                });
            }
            if l.lower > l.upper {
                return Err(RobotError::LimitsInverted {
                    joint: label(),
                    lower: l.lower,
                    upper: l.upper,
                });
            }
            for (what, value) in [
                ("velocity", l.velocity),
                ("effort", l.effort),
                ("acceleration", l.acceleration),
                ("jerk", l.jerk),
            ] {
                if let Some(v) = value {
                    if !(v > 0.0 && v.is_finite()) {
                        return Err(RobotError::BadLimit {
                            joint: label(),
                            what,
                            value: v,
                        });
                    }
                }
            }
        }
        if spec.links.is_empty() {
            spec.links = (0..=n)
                .map(|i| Link {
                    name: format!("link{i}"),
                    inertial: None,
                })
                .collect();
        }
        if spec.links.len() != n + 1 {
            return Err(RobotError::LinkCount {
                joints: n,
                links: spec.links.len(),
            });
        }
        for link in &spec.links {
            if let Some(inertial) = &link.inertial {
                check_inertial(&link.name, inertial)?;
            }
        }
        let joint_steps = spec.joints.iter().map(JointStep::new).collect();
        let tool_placement = Placement::new(&spec.tool);
        let mass_distributions = spec
            .links
            .iter()
            .map(|link| MassDistribution::new(link.inertial.as_ref()))
            .collect();
        let moving_links_have_inertials = spec.links[1..].iter().all(|l| l.inertial.is_some());
        Ok(Robot {
            spec,
            joint_steps,
            tool_placement,
            mass_distributions,
            moving_links_have_inertials,
            visuals: None,
        })
    }

    /// The robot with `visuals` attached: one list per link (`dof + 1`, base first), every
    /// origin finite, every box edge, radius and length positive and finite, every colour
    /// component in `0..=1`. Visuals are for drawing only; no algorithm reads them, and
    /// [`Robot::spec`] does not hold them.
    pub fn with_visuals(mut self, visuals: RobotVisuals) -> Result<Robot, RobotError> {
        if visuals.links.len() != self.dof() + 1 {
            return Err(RobotError::LinkCount {
                joints: self.dof(),
                links: visuals.links.len(),
            });
        }
        for v in visuals.links.iter().flatten() {
            let bad = |reason: String| RobotError::BadVisual {
                link: v.link.clone(),
                reason,
            };
            if !isometry_is_finite(&v.origin) {
                return Err(bad("the visual's origin is not finite".into()));
            }
            let dims: &[f64] = match &v.shape {
                VisualShape::Box { size } => size,
                VisualShape::Cylinder { radius, length } => &[*radius, *length],
                VisualShape::Sphere { radius } => &[*radius],
            };
            if let Some(d) = dims.iter().find(|d| !(d.is_finite() && **d > 0.0)) {
                return Err(bad(format!(
                    "{:?} has a dimension {d} that is not positive and finite",
                    v.shape
                )));
            }
            if let Some(rgba) = v.rgba {
                if !rgba.iter().all(|c| (0.0..=1.0).contains(c)) {
                    return Err(bad(format!("colour {rgba:?} is not within 0..=1")));
                }
            }
        }
        self.visuals = Some(visuals);
        Ok(self)
    }

    /// What the links look like, where the description says (URDF `<visual>` primitives).
    pub fn visuals(&self) -> Option<&RobotVisuals> {
        self.visuals.as_ref()
    }

    /// Short name.
    pub fn name(&self) -> &str {
        &self.spec.name
    }

    /// Where the model's numbers come from.
    pub fn source(&self) -> &str {
        &self.spec.source
    }

    /// Number of joints `n`.
    pub fn dof(&self) -> usize {
        self.spec.joints.len()
    }

    /// The joints, base to tip.
    pub fn joints(&self) -> &[Joint] {
        &self.spec.joints
    }

    /// The `n + 1` links: base first.
    pub fn links(&self) -> &[Link] {
        &self.spec.links
    }

    /// Pose of the base link in the world.
    pub fn base(&self) -> &IsometryMatrix3<f64> {
        &self.spec.base
    }

    /// Pose of the tool frame in the last link's frame.
    pub fn tool(&self) -> &IsometryMatrix3<f64> {
        &self.spec.tool
    }

    /// What forward kinematics needs of each joint, in the form it composes fastest, base to
    /// tip.
    pub(crate) fn joint_steps(&self) -> &[JointStep] {
        &self.joint_steps
    }

    /// The tool frame in the form forward kinematics composes fastest.
    pub(crate) fn tool_placement(&self) -> &Placement {
        &self.tool_placement
    }

    /// The links' mass properties in the form the dynamics algorithms use, base first.
    pub(crate) fn mass_distributions(&self) -> &[MassDistribution] {
        &self.mass_distributions
    }

    /// Whether every link but the base has mass properties (what the dynamics needs).
    pub(crate) fn moving_links_have_inertials(&self) -> bool {
        self.moving_links_have_inertials
    }

    /// Joint names, base to tip.
    pub fn joint_names(&self) -> Vec<String> {
        self.spec.joints.iter().map(|j| j.name.clone()).collect()
    }

    /// The specification the robot was built from.
    pub fn spec(&self) -> &RobotSpec {
        &self.spec
    }

    /// Checks a configuration given by a user: `n` finite values inside the position limits.
    /// `what` names it in errors ("start", "goal").
    pub fn check_configuration(&self, what: &str, q: &[f64]) -> Result<JointVector, Error> {
        let q = self.check_joint_values(what, q)?;
        for (i, (joint, &value)) in self.joints().iter().zip(q.iter()).enumerate() {
            if !joint.limits.contains(value) {
                return Err(Error::OutsideLimits {
                    what: what.to_string(),
                    joint: i + 1,
                    name: joint.name.clone(),
                    value,
                    lower: joint.limits.lower,
                    upper: joint.limits.upper,
                });
            }
        }
        Ok(q)
    }

    /// Checks `n` finite joint values (positions, velocities, ...), without limits.
    pub fn check_joint_values(&self, what: &str, values: &[f64]) -> Result<JointVector, Error> {
        if values.len() != self.dof() {
            return Err(Error::JointCount {
                what: what.to_string(),
                expected: self.dof(),
                got: values.len(),
            });
        }
        for (i, &value) in values.iter().enumerate() {
            if !value.is_finite() {
                return Err(Error::NotFinite {
                    what: what.to_string(),
                    joint: i + 1,
                    name: self.joints()[i].name.clone(),
                    value,
                });
            }
        }
        Ok(JointVector::from_slice(values).expect("dof <= MAX_JOINTS"))
    }
}

fn isometry_is_finite(t: &IsometryMatrix3<f64>) -> bool {
    t.translation.vector.iter().all(|x| x.is_finite())
        && t.rotation.matrix().iter().all(|x| x.is_finite())
}

pub(crate) fn check_inertial(link: &str, inertial: &Inertial) -> Result<(), RobotError> {
    if !(inertial.mass > 0.0 && inertial.mass.is_finite()) {
        return Err(RobotError::BadMass {
            link: link.to_string(),
            mass: inertial.mass,
        });
    }
    let i = inertial.inertia;
    if !(i.iter().all(|x| x.is_finite()) && inertial.center_of_mass.iter().all(|x| x.is_finite())) {
        return Err(RobotError::NotFinite {
            place: format!("inertial of link {link}"),
        });
    }
    if (i - i.transpose()).abs().max() > 1e-12 * i.abs().max().max(1e-300) {
        return Err(RobotError::BadInertia {
            link: link.to_string(),
            reason: "the inertia tensor is not symmetric".into(),
        });
    }
    let eig = i.symmetric_eigenvalues();
    let (lo, hi) = (eig.min(), eig.max());
    if lo.is_nan() || lo <= 0.0 {
        return Err(RobotError::BadInertia {
            link: link.to_string(),
            reason: format!(
                "the inertia tensor is not positive definite (smallest eigenvalue {lo:e})"
            ),
        });
    }
    // Principal moments of a rigid body obey the triangle inequality I1 + I2 >= I3.
    let sum = eig.sum();
    if sum - hi < hi * (1.0 - 1e-9) {
        return Err(RobotError::BadInertia {
            link: link.to_string(),
            reason: format!(
                "principal moments {:e}, {:e}, {:e} violate the triangle inequality",
                eig[0], eig[1], eig[2]
            ),
        });
    }
    Ok(())
}
