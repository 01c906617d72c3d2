//! Rigid-body dynamics of the serial chain, following Featherstone, *Rigid Body Dynamics
//! Algorithms* (Springer, 2008; chapter, section, table and equation numbers in the docs refer
//! to it): the joint-space inertia matrix `M(q)` by the composite-rigid-body algorithm (ch. 6),
//! inverse dynamics `tau = M(q) qdd + C(q, qd) qd + g(q)` by the recursive Newton-Euler
//! algorithm (ch. 5), its special cases `C(q, qd) qd` and `g(q)`, and its exact time
//! derivative.
//!
//! Formulation: 6-D spatial vectors ([`Motion`], [`Force`]) and inertias ([`SpatialInertia`])
//! in one fixed frame, world axes with the reference point at the base origin
//! ([`SpatialChain`]). The world link poses come from [`crate::kinematics::chain_frames`], so no
//! coordinate transform is applied inside CRBA and the differentiated Newton-Euler recursion
//! ([`recursive_newton_euler_derivative`]), and composite inertias are plain sums. Inverse
//! dynamics itself (`tau`, `C qd`, `g`, and the kinetic metric's `b` and residual) is one
//! Newton-Euler recursion, in link coordinates, which needs no world poses (Pinocchio keeps its
//! `rnea` and its derivatives apart in the same way). Units SI: kg, m, s; joint forces in N m
//! (revolute) and N (prismatic).
//!
//! Every algorithm is a plain function of `(robot, q, ...)` that allocates nothing (fixed
//! arrays of [`crate::MAX_JOINTS`]); the functions on a [`SpatialChain`] let several of them
//! share one evaluation of the geometry. A moving link without mass properties is an
//! [`crate::Error::MissingInertial`] naming every such link.

mod chain;
mod inverse_dynamics;
mod inverse_dynamics_derivative;
pub(crate) mod link_frames;
mod mass_matrix;
mod spatial;
mod spatial_inertia;

pub use chain::{require_inertials, SpatialChain};
pub use inverse_dynamics::{
    coriolis_vector, gravity_torques, inverse_dynamics, mass_matrix_and_coriolis,
};
#[cfg(test)]
pub(crate) use inverse_dynamics_derivative::newton_euler_and_derivative;
pub use inverse_dynamics_derivative::{
    inverse_dynamics_derivative, recursive_newton_euler_derivative,
};
pub(crate) use link_frames::{newton_euler_in_link_frames, newton_euler_in_link_frames_pair};
pub use mass_matrix::{
    add_composite_rigid_body, composite_rigid_body, composite_rigid_body_to, mass_matrix,
    mass_matrix_to,
};
pub use spatial::{Force, Motion};
pub use spatial_inertia::{RigidBody, SpatialInertia};
