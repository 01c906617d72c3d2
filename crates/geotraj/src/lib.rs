//! # geotraj
//!
//! Geodesic trajectory planning for serial robot arms: the shortest motion between two
//! configurations in a Riemannian metric on joint space, following and extending P. K. Sahu et
//! al., *Optimal Trajectory Planning of Industrial Robots using Geodesic*, IAES International
//! Journal of Robotics and Automation 5(3), 2016 (the paper; equation numbers in the docs refer
//! to it, and `docs/design.md` in the repository explains the method).
//!
//! ## Planning a move
//! - [`planner::Planner::plan`]: the front door. Two ends (joint values or a tool pose), a
//!   [`planner::PlanOptions`] (metric, duration, rate, time law, solver, limits) in; the
//!   geodesic, its samples and the solver's report out; [`planner::NamedOptions`]: the same
//!   options by the command line's names.
//! - [`batch::plan_many`]: many moves on every core, results in input order.
//!
//! ## The robot
//! - [`Robot`]: an immutable chain, from a DH table ([`robot::dh`]), a TOML description
//!   ([`robot::description`]), a URDF ([`robot::urdf`]) or a built-in arm ([`robot::builtin`]).
//! - [`kinematics`]: forward kinematics, the geometric Jacobian, the tool's velocity,
//!   acceleration and jerk, singularity measures.
//! - [`dynamics`]: `M(q)`, `C(q, qd) qd`, `g(q)` and inverse dynamics (Featherstone).
//! - [`ik`]: every analytic inverse-kinematics solution of a spherical-wrist arm, and a
//!   numerical solver for any chain; [`pose`] reads poses as quaternions or roll-pitch-yaw,
//!   [`text`] numbers and poses typed as text.
//!
//! ## The geodesic
//! - [`metric`]: the pose, joint and kinetic-energy metrics and their sums (`G`, `b`,
//!   Christoffel symbols), also from text ([`metric::parse_metric`]).
//! - [`geodesic::solve_geodesic`] (boundary-value problem) and
//!   [`geodesic::integrate_geodesic`] (the exponential map); [`geodesic::path_length`].
//! - [`goal::solve_to_pose`]: the shortest geodesic to a tool pose over every IK branch.
//! - [`time_law`] and [`trajectory::sample_trajectory`]: the path in time, with joint and tool
//!   derivatives; [`trajectory::check_limits`], [`trajectory::cartesian_deviation`].
//! - [`program`]: motion programs (lines, joint moves, arcs, blended corners) as one
//!   trajectory, from a TOML text ([`program::Program::from_toml`], [`program::run_program`]).
//! - [`baselines`]: joint-space linear and quintic interpolation and the Cartesian line with
//!   IK, for comparison; [`paper`]: the paper's tables.
//!
//! The data flows one way: [`robot`] -> [`kinematics`] -> [`metric`] -> [`geodesic`] ->
//! [`time_law`] -> [`trajectory`], with [`planner`] on top. The solvers' own pieces (the
//! collocation, the Chebyshev grid, the right-hand side) are in [`details`].
//!
//! The library never prints and never panics on user input: every failure is an [`Error`].

pub mod baselines;
pub mod batch;
mod branch;
pub mod details;
pub mod dynamics;
pub mod error;
pub mod geodesic;
pub mod goal;
pub mod ik;
pub mod kinematics;
pub mod limits;
pub(crate) mod linalg;
pub mod metric;
pub mod paper;
pub mod planner;
pub mod pose;
pub mod program;
pub mod robot;
pub mod text;
pub mod time_law;
pub mod time_optimal;
pub mod trajectory;

pub use error::{Error, LimitsError, RobotError, UrdfError};
pub use limits::{LimitKind, Limits};
pub use linalg::{JointMatrix, JointVector, MAX_JOINTS};
pub use robot::{Robot, RobotSpec};

/// The README's Rust example, compiled and run as a doctest so that it cannot go stale.
#[cfg(doctest)]
#[doc = include_str!("../../../README.md")]
pub struct ReadmeDoctests;
