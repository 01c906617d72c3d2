//! The time derivative of the inverse dynamics along a joint motion, exactly, by carrying the
//! recursive Newton-Euler algorithm (Featherstone 2008, Table 5.1) one derivative further:
//! link jerks in the forward pass and the derivatives of the link forces in the backward pass.

use super::chain::{check_configuration, check_joint_count, SpatialChain};
use super::spatial::{Force, Motion};
use crate::error::Error;
use crate::linalg::{JointVector, MAX_JOINTS};
use crate::robot::Robot;
use nalgebra::Vector3;

/// `d/dt tau(t)` for `tau = M(q) qdd + C(q, qd) qd + g(q)` along a motion passing through `q`
/// with velocity `qd`, acceleration `qdd` and jerk `qddd`:
/// `tau' = M qddd + Mdot qdd + d/dt [C(q, qd) qd] + (dg/dq) qd`.
///
/// - With `gravity = 0` it is `d/dt [M(q) qdd + C(q, qd) qd]`.
/// - With `gravity = 0` and `qddd = 0` it is `Mdot qdd + d/dt [C qd]`, the part the
///   kinetic-energy geodesic's jerk needs: differentiating `M qdd + C qd = 0` gives
///   `qddd = -M^{-1} (Mdot qdd + d/dt [C qd])`.
///
/// Fails with [`Error::JointCount`] when a vector has the wrong length and
/// [`Error::MissingInertial`] when a moving link has no mass properties.
pub fn inverse_dynamics_derivative(
    robot: &Robot,
    q: &[f64],
    qd: &[f64],
    qdd: &[f64],
    qddd: &[f64],
    gravity: Vector3<f64>,
) -> Result<JointVector, Error> {
    check_joint_count(robot, "qd", qd)?;
    check_joint_count(robot, "qdd", qdd)?;
    check_joint_count(robot, "qddd", qddd)?;
    check_configuration(robot, q)?;
    let chain = SpatialChain::at(robot, q);
    Ok(recursive_newton_euler_derivative(
        &chain, qd, qdd, qddd, gravity,
    ))
}

/// The recursive Newton-Euler algorithm differentiated in time, on a chain in one fixed frame.
///
/// A motion vector `s` fixed in a body with velocity `v` has `s' = v x s` (§2.9), so the axis of
/// joint `i`, fixed in link `i - 1`, has `Sdot_i = v_{i-1} x S_i` and
/// `Sddot_i = a_{i-1} x S_i + v_{i-1} x Sdot_i`, and differentiating eqs. 5.7 and 5.8 gives the
/// link velocity, acceleration and jerk (no gravity offset here):
/// - `v_i = v_{i-1} + S_i qd_i`,
/// - `a_i = a_{i-1} + S_i qdd_i + Sdot_i qd_i`,
/// - `j_i = j_{i-1} + S_i qddd_i + 2 Sdot_i qdd_i + Sddot_i qd_i`.
///
/// The world-frame inertia of a moving body changes as `Idot = v x* I - I v x` (§2.13), so with
/// the momentum `h_i = I_i v_i`, `hdot_i = I_i a_i + v_i x* h_i` and `a^g_i = a_i - [0; gravity]`
/// the link force of eq. 5.9, `f_i = I_i a^g_i + v_i x* h_i`, has the derivative
/// `fdot_i = v_i x* (I_i a^g_i) - I_i (v_i x a^g_i) + I_i j_i + a_i x* h_i + v_i x* hdot_i`.
///
/// Backward pass: `F_i = f_i + F_{i+1}`, `Fdot_i = fdot_i + Fdot_{i+1}` and, from eq. 5.11,
/// `taudot_i = Sdot_i^T F_i + S_i^T Fdot_i`.
///
/// # Panics
/// If `qd`, `qdd` or `qddd` does not have `chain.dof()` values.
pub fn recursive_newton_euler_derivative(
    chain: &SpatialChain,
    qd: &[f64],
    qdd: &[f64],
    qddd: &[f64],
    gravity: Vector3<f64>,
) -> JointVector {
    newton_euler_and_derivative(chain, qd, qdd, qddd, gravity).1
}

/// `(tau, taudot)`: the joint forces of eq. 5.11 that the differentiated recursion of
/// [`recursive_newton_euler_derivative`] carries along, and their time derivative. The first is
/// the recursive Newton-Euler algorithm in one fixed frame (Table 5.1 with every coordinate
/// transform the identity), an independent check of the link-frame pass in tests.
///
/// # Panics
/// As [`recursive_newton_euler_derivative`].
pub(crate) fn newton_euler_and_derivative(
    chain: &SpatialChain,
    qd: &[f64],
    qdd: &[f64],
    qddd: &[f64],
    gravity: Vector3<f64>,
) -> (JointVector, JointVector) {
    let n = chain.dof();
    assert!(
        qd.len() == n && qdd.len() == n && qddd.len() == n,
        "recursive_newton_euler_derivative: lengths"
    );
    let g = Motion {
        angular: Vector3::zeros(),
        linear: gravity,
    };
    let (mut v, mut a, mut j) = (Motion::zero(), Motion::zero(), Motion::zero());
    let mut f = [Force::zero(); MAX_JOINTS];
    let mut fdot = [Force::zero(); MAX_JOINTS];
    let mut sdot = [Motion::zero(); MAX_JOINTS];
    for i in 0..n {
        let s = chain.axes()[i];
        let s1 = v.cross_motion(&s);
        let s2 = a.cross_motion(&s) + v.cross_motion(&s1);
        sdot[i] = s1;
        j += s * qddd[i] + s1 * (2.0 * qdd[i]) + s2 * qd[i];
        a += s * qdd[i] + s1 * qd[i];
        v += s * qd[i];
        let inertia = &chain.bodies()[i];
        let ag = a - g;
        let h = inertia.apply(&v);
        let i_ag = inertia.apply(&ag);
        let hdot = inertia.apply(&a) + v.cross_force(&h);
        f[i] = i_ag + v.cross_force(&h);
        fdot[i] = v.cross_force(&i_ag) - inertia.apply(&v.cross_motion(&ag))
            + inertia.apply(&j)
            + a.cross_force(&h)
            + v.cross_force(&hdot);
    }
    let (mut tau, mut taudot) = (JointVector::zeros(n), JointVector::zeros(n));
    let (mut transmitted, mut transmitted_dot) = (Force::zero(), Force::zero());
    for i in (0..n).rev() {
        transmitted += f[i];
        transmitted_dot += fdot[i];
        tau[i] = chain.axes()[i].dot(&transmitted);
        taudot[i] = sdot[i].dot(&transmitted) + chain.axes()[i].dot(&transmitted_dot);
    }
    (tau, taudot)
}
