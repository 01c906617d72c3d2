//! # geotraj
//!
//! Geodesic trajectory planning for serial robot arms: the shortest motion between two
//! configurations in a Riemannian metric on joint space, following and extending
//! *Optimal Trajectory Planning of Industrial Robots using Geodesic* (the paper; equation
//! numbers in the docs refer to it).
//!
//! The data flows one way:
//! [`robot`] (the chain) -> [`kinematics`] (FK, Jacobian, `Jdot qd`) -> [`metric`]
//! (`G(q)`, `b(q, qd)`) -> [`geodesic`] (initial- and boundary-value problems) ->
//! [`time_law`] -> [`trajectory`] (samples with derivatives, tool motion).
//!
//! The library never prints and never panics on user input: every failure is an [`Error`].

pub mod baselines;
pub mod branch;
pub mod dynamics;
pub mod error;
pub mod geodesic;
pub mod goal;
pub mod ik;
pub mod kinematics;
pub mod linalg;
pub mod metric;
pub mod paper;
pub mod planner;
pub mod pose;
pub mod robot;
pub mod time_law;
pub mod trajectory;

pub use error::{Error, RobotError, UrdfError};
pub use linalg::{JointMatrix, JointVector, MAX_JOINTS};
pub use robot::{Robot, RobotSpec};

/// The README's Rust example, compiled and run as a doctest so that it cannot go stale.
#[cfg(doctest)]
#[doc = include_str!("../../../README.md")]
pub struct ReadmeDoctests;
