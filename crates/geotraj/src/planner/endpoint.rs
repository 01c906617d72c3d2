//! [`Endpoint`]: one end of a move, a configuration or a tool pose.

use nalgebra::IsometryMatrix3;

/// One end of a move.
#[derive(Clone, Debug, PartialEq)]
pub enum Endpoint {
    /// Joint values (rad for revolute joints, m for prismatic ones), base to tip.
    Joints(Vec<f64>),
    /// A tool pose in the world frame: the configuration is chosen among the inverse-kinematics
    /// solutions as the end of the shortest geodesic (see [`crate::goal`]).
    Pose(IsometryMatrix3<f64>),
}

impl From<Vec<f64>> for Endpoint {
    fn from(q: Vec<f64>) -> Self {
        Endpoint::Joints(q)
    }
}

impl From<&[f64]> for Endpoint {
    fn from(q: &[f64]) -> Self {
        Endpoint::Joints(q.to_vec())
    }
}

impl<const N: usize> From<[f64; N]> for Endpoint {
    fn from(q: [f64; N]) -> Self {
        Endpoint::Joints(q.to_vec())
    }
}

impl<const N: usize> From<&[f64; N]> for Endpoint {
    fn from(q: &[f64; N]) -> Self {
        Endpoint::Joints(q.to_vec())
    }
}

impl From<IsometryMatrix3<f64>> for Endpoint {
    fn from(pose: IsometryMatrix3<f64>) -> Self {
        Endpoint::Pose(pose)
    }
}
