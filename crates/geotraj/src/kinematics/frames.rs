//! Forward kinematics (the paper's eq. 8): world poses of every link and of the tool.

use crate::linalg::MAX_JOINTS;
use crate::robot::Robot;
use nalgebra::{IsometryMatrix3, Vector3};

/// World-frame geometry of the chain at one configuration `q`: what the Jacobian and the motion
/// recursions need.
#[derive(Clone, Copy, Debug)]
pub struct ChainFrames {
    n: usize,
    /// World axis `z_i` of joint `i`.
    pub axis: [Vector3<f64>; MAX_JOINTS],
    /// World position of joint `i`'s frame origin (on its axis; fixed in the parent link).
    pub joint_origin: [Vector3<f64>; MAX_JOINTS],
    /// World pose of link `i` (the link joint `i` moves), after the joint's motion.
    pub link: [IsometryMatrix3<f64>; MAX_JOINTS],
    /// Whether joint `i` is revolute.
    pub revolute: [bool; MAX_JOINTS],
    /// World pose of the tool frame (the paper's eq. 9: `R = [n o a]`, `P`).
    pub tool: IsometryMatrix3<f64>,
    /// World pose of the base link.
    pub base: IsometryMatrix3<f64>,
}

impl ChainFrames {
    /// Number of joints.
    pub fn dof(&self) -> usize {
        self.n
    }

    /// World position of the tool-frame origin `P`.
    pub fn tool_position(&self) -> Vector3<f64> {
        self.tool.translation.vector
    }

    /// World position of link `i`'s frame origin.
    pub fn link_origin(&self, i: usize) -> Vector3<f64> {
        self.link[i].translation.vector
    }

    /// World position of the base link's origin (the recursions start there).
    pub fn base_origin(&self) -> Vector3<f64> {
        self.base.translation.vector
    }
}

/// The frames of `robot` at `q` (`q.len() == robot.dof()`), by the product of the joint
/// transforms `T_i = T_{i-1} origin_i motion_i(q_i)` (eq. 8).
///
/// # Panics
/// If `q.len() != robot.dof()`.
pub fn chain_frames(robot: &Robot, q: &[f64]) -> ChainFrames {
    let n = robot.dof();
    assert_eq!(
        q.len(),
        n,
        "chain_frames: {} values for {} joints",
        q.len(),
        n
    );
    let mut frames = ChainFrames {
        n,
        axis: [Vector3::zeros(); MAX_JOINTS],
        joint_origin: [Vector3::zeros(); MAX_JOINTS],
        link: [IsometryMatrix3::identity(); MAX_JOINTS],
        revolute: [true; MAX_JOINTS],
        tool: IsometryMatrix3::identity(),
        base: *robot.base(),
    };
    let mut parent = *robot.base();
    for (i, step) in robot.joint_steps().iter().enumerate() {
        let link = step.apply(&parent, q[i]);
        frames.joint_origin[i] = link.joint_origin;
        frames.axis[i] = link.axis;
        frames.revolute[i] = step.revolute();
        frames.link[i] = link.link;
        parent = link.link;
    }
    frames.tool = robot.tool_placement().after(&parent);
    frames
}

/// World pose of the tool frame at `q`.
///
/// # Panics
/// If `q.len() != robot.dof()`.
pub fn forward_kinematics(robot: &Robot, q: &[f64]) -> IsometryMatrix3<f64> {
    let n = robot.dof();
    assert_eq!(
        q.len(),
        n,
        "forward_kinematics: {} values for {} joints",
        q.len(),
        n
    );
    // The same products as [`chain_frames`], in the same order (so the same bits as its
    // `tool`), without keeping the intermediate frames.
    let mut parent = *robot.base();
    for (i, step) in robot.joint_steps().iter().enumerate() {
        parent = step.apply(&parent, q[i]).link;
    }
    robot.tool_placement().after(&parent)
}
