//! Kinematics of the serial chain, all analytic: forward kinematics (eq. 8), the geometric
//! Jacobian, its time derivative and the tool's velocity, acceleration and jerk.

mod frames;
mod jacobian;
mod motion;
mod singularity;
mod spherical_wrist;

pub use crate::branch::SingularityKind;
pub use frames::{chain_frames, forward_kinematics, ChainFrames};
pub use jacobian::{jacobian, Jacobian};
pub use motion::{
    jacobian_derivative, tool_motion, velocity_product, velocity_terms, SpatialVector, ToolMotion,
    VelocityTerms,
};
pub use singularity::{
    classify_singularity, spherical_wrist_measures, weighted_singular_values, SingularityProximity,
    SphericalWristMeasures, TwistWeights, WeightedSingularValues, MAX_SVD_ITERATIONS,
};
pub(crate) use spherical_wrist::Line;
pub use spherical_wrist::SphericalWrist;
