//! Inverse dynamics `tau = M(q) qdd + C(q, qd) qd + g(q)` by the recursive Newton-Euler
//! algorithm (Featherstone 2008, ch. 5, §5.3 and Table 5.1), and its special cases: the
//! velocity-product (Coriolis and centrifugal) vector `C(q, qd) qd` and the gravity torques
//! `g(q)`.

use super::chain::{check_configuration, check_joint_count, SpatialChain};
use super::link_frames::newton_euler_in_link_frames;
use super::mass_matrix::composite_rigid_body;
use crate::error::Error;
use crate::linalg::{JointMatrix, JointVector, MAX_JOINTS};
use crate::robot::Robot;
use nalgebra::Vector3;

/// The joint forces (N m for revolute, N for prismatic joints) that give `robot` at `q` the
/// velocity `qd` and acceleration `qdd` under the gravitational acceleration `gravity` (world
/// frame, m/s^2, e.g. `(0, 0, -9.81)`): `tau = M(q) qdd + C(q, qd) qd + g(q)`.
///
/// Computed by the recursive Newton-Euler algorithm in link coordinates (Table 5.1 as
/// written), which needs no world geometry.
///
/// Fails with [`Error::JointCount`] when a vector has the wrong length and
/// [`Error::MissingInertial`] when a moving link has no mass properties.
pub fn inverse_dynamics(
    robot: &Robot,
    q: &[f64],
    qd: &[f64],
    qdd: &[f64],
    gravity: Vector3<f64>,
) -> Result<JointVector, Error> {
    check_joint_count(robot, "qd", qd)?;
    check_joint_count(robot, "qdd", qdd)?;
    check_configuration(robot, q)?;
    Ok(newton_euler_in_link_frames::<true>(
        robot, q, qd, qdd, gravity,
    ))
}

/// `C(q, qd) qd`: the Coriolis and centrifugal joint forces, quadratic in `qd`; the recursive
/// Newton-Euler algorithm with `qdd = 0` and no gravity. With `M(q)` it is the
/// kinetic-energy metric's `b(q, qd)`: `M qdd + C qd = 0` is the geodesic equation of
/// `T = 1/2 qd^T M qd`.
///
/// Errors as [`inverse_dynamics`].
pub fn coriolis_vector(robot: &Robot, q: &[f64], qd: &[f64]) -> Result<JointVector, Error> {
    check_joint_count(robot, "qd", qd)?;
    check_configuration(robot, q)?;
    Ok(newton_euler_in_link_frames::<false>(
        robot,
        q,
        qd,
        &[],
        Vector3::zeros(),
    ))
}

/// `M(q)` and `C(q, qd) qd`: what the kinetic-energy metric needs at each right-hand-side
/// evaluation; each as [`mass_matrix`](super::mass_matrix()) and [`coriolis_vector`] compute it
/// (the Newton-Euler pass in link coordinates does not need the chain's world geometry).
///
/// Errors as [`inverse_dynamics`].
pub fn mass_matrix_and_coriolis(
    robot: &Robot,
    q: &[f64],
    qd: &[f64],
) -> Result<(JointMatrix, JointVector), Error> {
    check_joint_count(robot, "qd", qd)?;
    check_configuration(robot, q)?;
    // As in `mass_matrix`: the closure is marked `#[inline(always)]`.
    #[allow(clippy::redundant_closure)]
    let m = SpatialChain::with(
        robot,
        q,
        #[inline(always)]
        |chain| composite_rigid_body(chain),
    );
    let c = newton_euler_in_link_frames::<false>(robot, q, qd, &[], Vector3::zeros());
    Ok((m, c))
}

/// `g(q) = dV/dq`, with `V(q) = -sum_k m_k gravity . c_k(q)` the potential energy: the joint
/// forces that hold the robot still against `gravity` (world frame, m/s^2). The generalized
/// gravitational force acting on the joints is `-g(q)`.
///
/// Errors as [`inverse_dynamics`].
pub fn gravity_torques(
    robot: &Robot,
    q: &[f64],
    gravity: Vector3<f64>,
) -> Result<JointVector, Error> {
    check_configuration(robot, q)?;
    let zero = [0.0; MAX_JOINTS];
    Ok(newton_euler_in_link_frames::<false>(
        robot,
        q,
        &zero[..q.len()],
        &[],
        gravity,
    ))
}
