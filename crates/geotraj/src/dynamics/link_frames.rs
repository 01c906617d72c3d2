//! The recursive Newton-Euler algorithm in link coordinates (Featherstone 2008, Table 5.1 as
//! written): every link's quantities in its own frame, carried across the joints by the
//! coordinate transforms `^iX_{lambda(i)}`. For inverse dynamics alone this costs fewer
//! operations than the fixed-frame form of [`super::recursive_newton_euler`]: the links' mass
//! properties stay constant (no rotation of inertias into world axes), no world poses are
//! needed, and a joint about `z` has the motion subspace `S = [e_z; 0]`.

use super::spatial::{Force, Motion};
use super::spatial_inertia::RigidBody;
use crate::linalg::{JointVector, MAX_JOINTS};
use crate::robot::Robot;
use nalgebra::{Matrix3, Vector3};

/// `tau = M(q) qdd + C(q, qd) qd + g(q)` of `robot` under the gravitational acceleration
/// `gravity` (world frame), with `qdd = 0` unless `ACCELERATION` (then `qdd` is not read).
///
/// Link `i`'s pose in its parent's frame is `(R_i, p_i)` ([`crate::robot::JointStep`]'s
/// `relative`), so that a motion vector `[w; v]` of the parent (about its origin, its axes)
/// is `^iX_{lambda(i)} [w; v] = [R_i^T w; R_i^T (v + w x p_i)]` in link `i` (eq. 2.24 with
/// `E = R_i^T`, `r = p_i`), and a force `[n; f]` of link `i` is
/// `^{lambda(i)}X_i^* [n; f] = [R_i n + p_i x R_i f; R_i f]` in its parent (eq. 2.25).
///
/// Forward pass with `v_0 = 0` and `a_0 = [0; -R_0^T gravity]` in the base frame (§5.3):
/// `v_i = ^iX v_{i-1} + S_i qd_i`, `a_i = ^iX a_{i-1} + S_i qdd_i + v_i x S_i qd_i` (eqs. 5.7,
/// 5.8) and `f_i = I_i a_i + v_i x* I_i v_i` (eq. 5.9) by [`RigidBody::net_force`] with the
/// link's constant centre of mass and central inertia. Backward pass:
/// `tau_i = S_i^T F_i` and `F_{lambda(i)} += ^{lambda(i)}X_i^* F_i` (eqs. 5.10, 5.11).
/// No allocation.
///
/// # Panics
/// If `q` or `qd` (or `qdd`, with `ACCELERATION`) does not have `robot.dof()` values.
pub(crate) fn newton_euler_in_link_frames<const ACCELERATION: bool>(
    robot: &Robot,
    q: &[f64],
    qd: &[f64],
    qdd: &[f64],
    gravity: Vector3<f64>,
) -> JointVector {
    let n = robot.dof();
    assert!(
        q.len() == n && qd.len() == n && (!ACCELERATION || qdd.len() == n),
        "newton_euler_in_link_frames: lengths"
    );
    let steps = robot.joint_steps();
    let bodies = &robot.mass_distributions()[1..];
    let mut v = Motion::zero();
    let mut a = Motion {
        angular: Vector3::zeros(),
        linear: robot.base().rotation.matrix().tr_mul(&-gravity),
    };
    let mut pose = [(Matrix3::zeros(), Vector3::zeros()); MAX_JOINTS];
    let mut f = [Force::zero(); MAX_JOINTS];
    for i in 0..n {
        let step = &steps[i];
        let (r, p) = step.relative(q[i]);
        let (vp, ap) = (to_child(&r, &p, &v), to_child(&r, &p, &a));
        let qdd_i = if ACCELERATION { qdd[i] } else { 0.0 };
        if step.about_z && step.revolute() {
            // S = [e_z; 0]: v_i = vp + e_z qd, and vp x S qd = [w x e_z; v x e_z] qd.
            let qd = qd[i];
            v = vp;
            v.angular.z += qd;
            a = ap
                + Motion {
                    angular: Vector3::new(vp.angular.y * qd, -vp.angular.x * qd, 0.0),
                    linear: Vector3::new(vp.linear.y * qd, -vp.linear.x * qd, 0.0),
                };
            if ACCELERATION {
                a.angular.z += qdd_i;
            }
        } else {
            let s = subspace(step.revolute(), &step.axis.into_inner());
            let s_qd = s * qd[i];
            a = ap + vp.cross_motion(&s_qd);
            if ACCELERATION {
                a += s * qdd_i;
            }
            v = vp + s_qd;
        }
        let body = &bodies[i];
        let body = RigidBody {
            mass: body.mass,
            center_of_mass: body.center_of_mass,
            central: body.inertia,
        };
        f[i] = body.net_force(&v, &a);
        pose[i] = (r, p);
    }
    let mut tau = JointVector::zeros(n);
    let mut transmitted = Force::zero();
    for i in (0..n).rev() {
        transmitted += f[i];
        let step = &steps[i];
        tau[i] = if step.about_z && step.revolute() {
            transmitted.moment.z
        } else {
            subspace(step.revolute(), &step.axis.into_inner()).dot(&transmitted)
        };
        let (r, p) = &pose[i];
        transmitted = to_parent(r, p, &transmitted);
    }
    tau
}

/// The motion subspace of a joint in its child link's frame (Table 4.1): `[axis; 0]`
/// (revolute) or `[0; axis]` (prismatic); the joint's own motion leaves its axis fixed.
#[inline(always)]
fn subspace(revolute: bool, axis: &Vector3<f64>) -> Motion {
    if revolute {
        Motion {
            angular: *axis,
            linear: Vector3::zeros(),
        }
    } else {
        Motion {
            angular: Vector3::zeros(),
            linear: *axis,
        }
    }
}

/// `^iX_{lambda(i)} m` (eq. 2.24): the parent's motion vector `m` in the frame of the child at
/// `(r, p)` in the parent, `[R^T w; R^T (v + w x p)]`.
#[inline(always)]
fn to_child(r: &Matrix3<f64>, p: &Vector3<f64>, m: &Motion) -> Motion {
    Motion {
        angular: r.tr_mul(&m.angular),
        linear: r.tr_mul(&(m.linear + m.angular.cross(p))),
    }
}

/// `^{lambda(i)}X_i^* f` (eq. 2.25): the child's force `f` in the frame of its parent,
/// `[R n + p x R f; R f]`.
#[inline(always)]
fn to_parent(r: &Matrix3<f64>, p: &Vector3<f64>, f: &Force) -> Force {
    let force = r * f.force;
    Force {
        moment: r * f.moment + p.cross(&force),
        force,
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::dynamics::{recursive_newton_euler, SpatialChain};
    use crate::robot::{Inertial, Joint, JointKind, JointLimits, Link, RobotSpec};
    use nalgebra::{IsometryMatrix3, Rotation3, Translation3, Unit};

    /// Revolute and prismatic joints about and along `z` and along other axes, on rotated
    /// origins, with a rotated base: every branch of the link-frame recursion.
    fn mixed_chain() -> Robot {
        let axes = [
            (JointKind::Revolute, Vector3::z()),
            (JointKind::Prismatic, Vector3::new(0.3, -0.5, 0.8)),
            (JointKind::Revolute, Vector3::new(-0.6, 0.2, 0.4)),
            (JointKind::Prismatic, Vector3::z()),
            (JointKind::Revolute, Vector3::z()),
        ];
        let joints = axes
            .iter()
            .enumerate()
            .map(|(i, &(kind, axis))| {
                let k = i as f64;
                Joint {
                    name: format!("j{i}"),
                    kind,
                    origin: IsometryMatrix3::from_parts(
                        Translation3::new(0.1 * k, -0.05, 0.2),
                        Rotation3::from_euler_angles(0.3 * k, -0.2, 0.7 - 0.1 * k),
                    ),
                    axis: Unit::new_normalize(axis),
                    limits: JointLimits::position(-3.0, 3.0),
                }
            })
            .collect();
        let links = (0..=axes.len())
            .map(|i| Link {
                name: format!("l{i}"),
                inertial: (i > 0).then(|| Inertial {
                    mass: 1.0 + 0.3 * i as f64,
                    center_of_mass: Vector3::new(0.05, -0.02 * i as f64, 0.1),
                    inertia: Matrix3::new(
                        0.04, 0.003, -0.002, 0.003, 0.05, 0.001, -0.002, 0.001, 0.03,
                    ),
                }),
            })
            .collect();
        Robot::new(RobotSpec {
            name: "mixed".into(),
            source: "test".into(),
            base: IsometryMatrix3::from_parts(
                Translation3::new(0.5, -1.0, 0.3),
                Rotation3::from_euler_angles(0.4, -0.3, 1.1),
            ),
            joints,
            links,
            tool: IsometryMatrix3::identity(),
        })
        .unwrap()
    }

    /// The Franka Panda of `shared/robots/panda.urdf`: DH-like joints about `z`.
    fn panda() -> Robot {
        let path = concat!(
            env!("CARGO_MANIFEST_DIR"),
            "/../../../shared/robots/panda.urdf"
        );
        let text = std::fs::read_to_string(path).expect("shared/robots/panda.urdf");
        crate::robot::urdf::robot_from_urdf(&text, None, Some("panda_link8")).unwrap()
    }

    #[test]
    fn matches_the_fixed_frame_recursion() {
        let gravity = Vector3::new(0.3, -0.2, -9.81);
        for robot in [mixed_chain(), panda()] {
            let n = robot.dof();
            let q: Vec<f64> = (0..n).map(|i| 0.7 - 0.45 * i as f64).collect();
            let qd: Vec<f64> = (0..n).map(|i| 0.3 * (i as f64 - 2.0)).collect();
            let qdd: Vec<f64> = (0..n).map(|i| 1.1 - 0.4 * i as f64).collect();
            let chain = SpatialChain::new(&robot, &q).unwrap();
            let zero = vec![0.0; n];
            for (accelerated, g) in [(true, gravity), (false, gravity), (false, Vector3::zeros())] {
                let (got, expected) = if accelerated {
                    (
                        newton_euler_in_link_frames::<true>(&robot, &q, &qd, &qdd, g),
                        recursive_newton_euler(&chain, &qd, &qdd, g),
                    )
                } else {
                    (
                        newton_euler_in_link_frames::<false>(&robot, &q, &qd, &[], g),
                        recursive_newton_euler(&chain, &qd, &zero, g),
                    )
                };
                let scale = expected.max_abs();
                let err = got.sub(&expected).max_abs();
                assert!(
                    err <= 1e-12 * scale,
                    "{}: {got:?} vs {expected:?}",
                    robot.name()
                );
            }
        }
    }
}
