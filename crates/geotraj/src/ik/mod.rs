//! Inverse kinematics: tool pose -> joint configurations.
//!
//! - [`analytic_ik`]: every closed-form solution (up to 8 branches, named by [`Branch`], plus
//!   their `2 pi` equivalents inside the limits) of a 6R arm with a spherical wrist
//!   ([`SphericalWristArm`]: RS06L, PUMA 560, KUKA KR 6, ABB IRB 120; not UR arms);
//!   [`branch_solutions`] is its allocation-free core, without limits.
//! - [`numerical_ik`]: damped least squares for any chain (6 or 7 joints, prismatic or
//!   revolute), from a seed.
//! - [`turn_equivalence_classes`]: solutions that differ only by whole turns of revolute
//!   joints, grouped.
//!
//! Goal poses are `IsometryMatrix3<f64>` in the world frame; [`crate::pose`] builds them from
//! ROS-style position + quaternion or roll-pitch-yaw.

pub mod analytic;
pub mod numerical;
pub mod spherical_wrist;
mod subproblems;
pub mod turn_equivalents;

pub use crate::branch::{Branch, Elbow, Shoulder, Singularities, Wrist};
pub use crate::error::{IkError, LimitViolation, ReachSide};
pub use analytic::{
    analytic_ik, branch_solutions, AnalyticIkSolutions, BranchSolution, BranchSolutions, IkSolution,
};
pub use numerical::{numerical_ik, rotation_log, NumericalIkOptions, NumericalIkSolution};
pub use spherical_wrist::{AnalyticIkOptions, SphericalWristArm};
pub use turn_equivalents::{turn_equivalence_classes, turn_equivalent, TURN_EQUIVALENCE_TOLERANCE};
