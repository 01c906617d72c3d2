//! Inverse dynamics `tau = M(q) qdd + C(q, qd) qd + g(q)` by the recursive Newton-Euler
//! algorithm (Featherstone 2008, ch. 5, §5.3 and Table 5.1), and its special cases: the
//! velocity-product (Coriolis and centrifugal) vector `C(q, qd) qd` and the gravity torques
//! `g(q)`.

use super::chain::{check_configuration, check_joint_count, SpatialChain};
use super::link_frames::newton_euler_in_link_frames;
use super::mass_matrix::composite_rigid_body;
use super::spatial::{Force, Motion};
use crate::error::Error;
use crate::linalg::instruction_set::fastest;
use crate::linalg::{JointMatrix, JointVector, MAX_JOINTS};
use crate::robot::Robot;
use nalgebra::Vector3;

/// The joint forces (N m for revolute, N for prismatic joints) that give `robot` at `q` the
/// velocity `qd` and acceleration `qdd` under the gravitational acceleration `gravity` (world
/// frame, m/s^2, e.g. `(0, 0, -9.81)`): `tau = M(q) qdd + C(q, qd) qd + g(q)`.
///
/// Computed by the recursive Newton-Euler algorithm in link coordinates (Table 5.1 as
/// written), which needs no world geometry; [`recursive_newton_euler`] is the same on a
/// [`SpatialChain`].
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

/// The recursive Newton-Euler algorithm on a chain in one fixed frame (Table 5.1 with every
/// coordinate transform the identity).
///
/// Forward pass, base to tip, with `v_0 = 0` and gravity as a fictitious acceleration of the
/// base, `a_0 = -a_g = [0; -gravity]` (§5.3):
/// - `v_i = v_{i-1} + S_i qd_i` (eq. 5.7),
/// - `a_i = a_{i-1} + S_i qdd_i + Sdot_i qd_i` with `Sdot_i = v_{i-1} x S_i` (eq. 5.8; `S_i`
///   is fixed in the parent link; `v_i x S_i` is the same since `S_i x S_i = 0`),
/// - `f_i = I_i a_i + v_i x* I_i v_i`, the net force on link `i` (eq. 5.9, the rigid-body
///   equation of motion of §2.13), evaluated about the link's centre of mass
///   ([`RigidBody::net_force`](super::RigidBody::net_force)).
///
/// Backward pass, tip to base: the force transmitted by joint `i` is
/// `F_i = f_i + F_{i+1}` (eq. 5.10) and `tau_i = S_i^T F_i` (eq. 5.11).
///
/// # Panics
/// If `qd` or `qdd` does not have `chain.dof()` values.
pub fn recursive_newton_euler(
    chain: &SpatialChain,
    qd: &[f64],
    qdd: &[f64],
    gravity: Vector3<f64>,
) -> JointVector {
    fastest!(recursive_newton_euler_kernel(chain, qd, qdd, gravity))
}

/// [`recursive_newton_euler`], compiled into each copy of
/// [`crate::linalg::instruction_set`]'s kernels.
#[inline(always)]
fn recursive_newton_euler_kernel(
    chain: &SpatialChain,
    qd: &[f64],
    qdd: &[f64],
    gravity: Vector3<f64>,
) -> JointVector {
    let n = chain.dof();
    assert!(
        qd.len() == n && qdd.len() == n,
        "recursive_newton_euler: lengths"
    );
    let mut pass = NewtonEuler::new(gravity);
    let mut f = [Force::zero(); MAX_JOINTS];
    let (axes, bodies) = (chain.axes(), chain.bodies());
    for i in 0..n {
        f[i] = pass.step(&axes[i], &bodies[i], qd[i], qdd[i]);
    }
    transmitted_forces(axes, &f[..n])
}

/// The forward pass of the recursive Newton-Euler algorithm (Table 5.1 in one fixed frame):
/// the velocity and acceleration of the last link visited.
struct NewtonEuler {
    v: Motion,
    a: Motion,
}

impl NewtonEuler {
    /// At the base: `v_0 = 0` and `a_0 = -a_g = [0; -gravity]` (§5.3).
    #[inline(always)]
    fn new(gravity: Vector3<f64>) -> NewtonEuler {
        NewtonEuler {
            v: Motion::zero(),
            a: Motion {
                angular: Vector3::zeros(),
                linear: -gravity,
            },
        }
    }

    /// The next link, moved by a joint with motion subspace `s` at `(qd, qdd)`:
    /// `v_i = v_{i-1} + S_i qd_i` (eq. 5.7), `a_i = a_{i-1} + S_i qdd_i + v_{i-1} x S_i qd_i`
    /// (eq. 5.8), and the link's net force `f_i = I_i a_i + v_i x* I_i v_i` (eq. 5.9) by
    /// [`RigidBody::net_force`](super::RigidBody::net_force).
    #[inline(always)]
    fn step(&mut self, s: &Motion, body: &super::RigidBody, qd: f64, qdd: f64) -> Force {
        let s_qd = *s * qd;
        self.a += *s * qdd + self.v.cross_motion(&s_qd);
        self.v += s_qd;
        body.net_force(&self.v, &self.a)
    }
}

/// The backward pass: the force transmitted by joint `i`, `F_i = f_i + F_{i+1}` (eq. 5.10),
/// and `tau_i = S_i^T F_i` (eq. 5.11), from the axes `S_i` and net link forces `f_i`.
#[inline(always)]
fn transmitted_forces(axis: &[Motion], f: &[Force]) -> JointVector {
    let mut tau = JointVector::zeros(f.len());
    let mut transmitted = Force::zero();
    for i in (0..f.len()).rev() {
        transmitted += f[i];
        tau[i] = axis[i].dot(&transmitted);
    }
    tau
}
