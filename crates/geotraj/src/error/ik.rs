//! Why an inverse-kinematics call failed, with the numbers that explain it.

use crate::branch::Branch;
use thiserror::Error;

/// One joint of one analytic solution that lies outside its position limits.
#[derive(Clone, Debug, PartialEq)]
pub struct LimitViolation {
    /// The solution's branch.
    pub branch: Branch,
    /// 1-based joint index.
    pub joint: usize,
    /// Joint name.
    pub name: String,
    /// The joint value: of its `2 pi` equivalents, the one nearest the limits (rad).
    pub value: f64,
    /// Lower limit (rad).
    pub lower: f64,
    /// Upper limit (rad).
    pub upper: f64,
}

/// Distinct `joint (name)` labels of `violations`, in joint order, for messages.
fn violated_joints(violations: &[LimitViolation]) -> String {
    let mut joints: Vec<(usize, &str)> = violations
        .iter()
        .map(|v| (v.joint, v.name.as_str()))
        .collect();
    joints.sort();
    joints.dedup();
    joints
        .iter()
        .map(|(j, n)| format!("joint {j} ({n})"))
        .collect::<Vec<_>>()
        .join(", ")
}

/// Which way a wrist centre misses the reachable set.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum ReachSide {
    /// Beyond the stretched arm.
    Outside,
    /// Nearer than the folded arm allows, or inside a shoulder offset's cylinder about axis 1.
    Inside,
}

impl std::fmt::Display for ReachSide {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.write_str(match self {
            ReachSide::Outside => "outside",
            ReachSide::Inside => "inside",
        })
    }
}

/// A failure of inverse kinematics.
#[derive(Clone, Debug, PartialEq, Error)]
pub enum IkError {
    /// The analytic solver needs exactly six joints.
    #[error("analytic inverse kinematics needs 6 joints; the robot has {got}")]
    JointCount {
        /// Joints of the robot.
        got: usize,
    },
    /// The analytic solver needs revolute joints.
    #[error(
        "analytic inverse kinematics needs revolute joints; joint {joint} ({name}) is prismatic"
    )]
    NotRevolute {
        /// 1-based joint index.
        joint: usize,
        /// Joint name.
        name: String,
    },
    /// The last three joint axes do not meet in one point.
    #[error(
        "the wrist is not spherical: at q = {configuration:?} the axes of joints 4, 5, 6 miss a \
         common point by {distance:.3e} m (tolerance {tolerance:.1e} m)"
    )]
    NotSphericalWrist {
        /// Where it was checked.
        configuration: [f64; 6],
        /// Largest distance of an axis from the intersection point of the others (m); infinite
        /// when axes 4 and 5 are parallel.
        distance: f64,
        /// The tolerance (m).
        tolerance: f64,
    },
    /// The first three joints are not a geometry the closed form covers.
    #[error("the arm's first three joints have no closed-form solution here: {reason}")]
    UnsupportedGeometry {
        /// What is missing ("axes 2 and 3 are not parallel (angle 0.1 rad)").
        reason: String,
    },
    /// The pose is not a finite rigid transform.
    #[error("the goal pose is not a rigid transform: {reason}")]
    InvalidPose {
        /// What is wrong with it.
        reason: String,
    },
    /// The wrist centre of the goal is out of the arm's reach.
    #[error(
        "the goal is out of reach: its wrist centre is {distance:.6} m {side} the workspace of \
         the first three joints"
    )]
    Unreachable {
        /// How far the wrist centre is from the reachable set (m; see
        /// [`crate::ik::analytic`] for how it is measured).
        distance: f64,
        /// Too far or too near.
        side: ReachSide,
    },
    /// The wrist cannot produce the goal orientation (only possible for a wrist whose axes
    /// are not orthogonal).
    #[error("the goal orientation is {angle:.3e} rad beyond what the wrist can reach")]
    UnreachableOrientation {
        /// Smallest angle by which the wrist misses it (rad).
        angle: f64,
    },
    /// Every analytic solution has a joint outside its limits.
    #[error(
        "the goal is reachable, but every solution has a joint outside its limits: {}; e.g. \
         {} = {:.6} rad is outside [{:.6}, {:.6}] in the {} solution",
        violated_joints(violations),
        violations.first().map_or("-".to_string(), |v| format!("joint {} ({})", v.joint, v.name)),
        violations.first().map_or(f64::NAN, |v| v.value),
        violations.first().map_or(f64::NAN, |v| v.lower),
        violations.first().map_or(f64::NAN, |v| v.upper),
        violations.first().map_or("-".to_string(), |v| v.branch.to_string()),
    )]
    OutsideLimits {
        /// Every violated joint of every solution.
        violations: Vec<LimitViolation>,
    },
    /// The numerical solver did not reach its tolerance.
    #[error(
        "numerical inverse kinematics did not converge after {iterations} iterations: residual \
         {position_error:.3e} m and {angle_error:.3e} rad (tolerances {position_tolerance:.1e} m, \
         {angle_tolerance:.1e} rad)"
    )]
    NoConvergence {
        /// Iterations done.
        iterations: usize,
        /// Distance of the best tool position from the goal (m).
        position_error: f64,
        /// Rotation angle between the best tool orientation and the goal (rad).
        angle_error: f64,
        /// The position tolerance asked for (m).
        position_tolerance: f64,
        /// The angle tolerance asked for (rad).
        angle_tolerance: f64,
    },
    /// A solver parameter outside its domain.
    #[error("{name} must be {requirement}, got {value}")]
    InvalidParameter {
        /// The parameter.
        name: &'static str,
        /// What it must be.
        requirement: &'static str,
        /// The value given.
        value: f64,
    },
    /// An invalid joint vector (the seed of the numerical solver).
    #[error(transparent)]
    Input(#[from] super::Error),
}

impl IkError {
    /// For [`IkError::OutsideLimits`]: the distinct 1-based indices of the violated joints.
    pub fn violated_joints(&self) -> Vec<usize> {
        match self {
            IkError::OutsideLimits { violations } => {
                let mut j: Vec<usize> = violations.iter().map(|v| v.joint).collect();
                j.sort();
                j.dedup();
                j
            }
            _ => Vec::new(),
        }
    }
}

/// `Ok` for a positive finite option value, else [`IkError::InvalidParameter`] naming it.
pub(crate) fn require_positive(name: &'static str, value: f64) -> Result<(), IkError> {
    if value > 0.0 && value.is_finite() {
        Ok(())
    } else {
        Err(IkError::InvalidParameter {
            name,
            requirement: "positive and finite",
            value,
        })
    }
}
