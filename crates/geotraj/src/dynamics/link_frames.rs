//! The recursive Newton-Euler algorithm in link coordinates (Featherstone 2008, Table 5.1 as
//! written): every link's quantities in its own frame, carried across the joints by the
//! coordinate transforms `^iX_{lambda(i)}`. For inverse dynamics this costs fewer operations
//! than the fixed-frame form (Table 5.1 with every transform the identity): the links' mass
//! properties stay constant (no rotation of inertias into world axes), no world poses are
//! needed, and a joint about `z` has the motion subspace `S = [e_z; 0]`. With `qdd` and no
//! gravity it is also the kinetic metric's geodesic residual `M qdd + C qd`
//! ([`crate::metric::geodesic_residual`]).

use super::spatial::{Force, Motion};
use super::spatial_inertia::net_force_in_lanes;
use crate::linalg::instruction_set::fastest;
use crate::linalg::lanes::{F64x2, Lanes, Vec3};
use crate::linalg::{JointVector, MAX_JOINTS};
use crate::robot::{JointStep, MassDistribution, Robot};
use nalgebra::{Matrix3, Rotation3, Vector3};

/// `tau = M(q) qdd + C(q, qd) qd + g(q)` of `robot` under the gravitational acceleration
/// `gravity` (world frame), with `qdd = 0` unless `ACCELERATION` (then `qdd` is not read).
///
/// Link `i`'s pose in its parent's frame is the joint origin `(R_o, p_o)` followed by the
/// joint's motion `(R_q, p_q)` ([`crate::robot::JointStep`]). A motion vector `[w; v]` of the
/// parent (about its origin, its axes) is `^iX_{lambda(i)} [w; v] = [R^T w; R^T (v + w x p)]`
/// in a frame at `(R, p)` (eq. 2.24 with `E = R^T`, `r = p`), and a force `[n; f]` of the
/// frame is `^{lambda(i)}X_i^* [n; f] = [R n + p x R f; R f]` in its parent (eq. 2.25).
/// Both are applied in two stages, origin then motion: `R_o` is mostly the identity or a
/// rotation about a coordinate axis (the placement skips its zero entries), and a
/// revolute joint about `z` moves by `R_q = RotZ(q)`, `p_q = 0`, which mixes two coordinates.
///
/// Forward pass with `v_0 = 0` and `a_0 = [0; -R_0^T gravity]` in the base frame (§5.3):
/// `v_i = ^iX v_{i-1} + S_i qd_i`, `a_i = ^iX a_{i-1} + S_i qdd_i + v_i x S_i qd_i` (eqs. 5.7,
/// 5.8) and `f_i = I_i a_i + v_i x* I_i v_i` (eq. 5.9, [`net_force`]) with the link's constant
/// centre of mass and central inertia. Backward pass:
/// `tau_i = S_i^T F_i` and `F_{lambda(i)} += ^{lambda(i)}X_i^* F_i` (eqs. 5.10, 5.11), where a
/// joint about `z` has `S_i = [e_z; 0]` (Table 4.1), so `tau_i = n_z` and
/// `v x S qd = [w x e_z; v x e_z] qd`. No allocation.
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
    fastest!({
        let tau = newton_euler_in_lanes::<f64, ACCELERATION>(robot, q, qd, qdd, gravity);
        JointVector::from_fn(n, |i| tau[i])
    })
}

/// [`newton_euler_in_link_frames`] of two states at once, `q[k], qd[k], qdd[k]` for `k = 0, 1`,
/// in the two lanes of [`F64x2`]: the same operations, in the same order, on both (about the
/// cost of one evaluation where the compiler pairs them).
///
/// # Panics
/// As [`newton_euler_in_link_frames`], for either state.
pub(crate) fn newton_euler_in_link_frames_pair<const ACCELERATION: bool>(
    robot: &Robot,
    q: [&[f64]; 2],
    qd: [&[f64]; 2],
    qdd: [&[f64]; 2],
    gravity: Vector3<f64>,
) -> [JointVector; 2] {
    let n = robot.dof();
    let fits = |x: [&[f64]; 2]| x[0].len() == n && x[1].len() == n;
    assert!(
        fits(q) && fits(qd) && (!ACCELERATION || fits(qdd)),
        "newton_euler_in_link_frames_pair: lengths"
    );
    fastest!({
        let (q, qd, qdd) = (
            interleave(q, n, true),
            interleave(qd, n, true),
            interleave(qdd, n, ACCELERATION),
        );
        let tau = newton_euler_in_lanes::<F64x2, ACCELERATION>(
            robot,
            &q[..n],
            &qd[..n],
            &qdd[..n],
            gravity,
        );
        [0, 1].map(|k| JointVector::from_fn(n, |i| tau[i].0[k]))
    })
}

/// The first `n` values of two states side by side (zero beyond `n`, and everywhere when not
/// `used`).
#[inline(always)]
fn interleave(x: [&[f64]; 2], n: usize, used: bool) -> [F64x2; MAX_JOINTS] {
    let mut out = [F64x2([0.0; 2]); MAX_JOINTS];
    if used {
        for (i, o) in out.iter_mut().enumerate().take(n) {
            *o = F64x2([x[0][i], x[1][i]]);
        }
    }
    out
}

/// A spatial motion vector in lanes ([`Motion`] of one or two evaluations).
#[derive(Clone, Copy)]
struct MotionLanes<L> {
    angular: Vec3<L>,
    linear: Vec3<L>,
}

/// A spatial force vector in lanes ([`Force`] of one or two evaluations).
#[derive(Clone, Copy)]
struct ForceLanes<L> {
    moment: Vec3<L>,
    force: Vec3<L>,
}

impl<L: Lanes> MotionLanes<L> {
    #[inline(always)]
    fn lane(&self, i: usize) -> Motion {
        Motion {
            angular: self.angular.lane(i),
            linear: self.linear.lane(i),
        }
    }

    #[inline(always)]
    fn with_lane(self, i: usize, m: &Motion) -> MotionLanes<L> {
        MotionLanes {
            angular: self.angular.with_lane(i, &m.angular),
            linear: self.linear.with_lane(i, &m.linear),
        }
    }
}

impl<L: Lanes> ForceLanes<L> {
    #[inline(always)]
    fn zero() -> ForceLanes<L> {
        ForceLanes {
            moment: Vec3::zeros(),
            force: Vec3::zeros(),
        }
    }
}

/// The net force `I a + v x* I v` (eq. 5.9) on a link of constant mass properties in its own
/// frame (mass, centre of mass and central inertia: the ten parameters of its spatial inertia,
/// eq. 2.63), by Newton's and Euler's equations about the centre of mass
/// ([`net_force_in_lanes`]).
#[inline(always)]
fn net_force<L: Lanes>(
    body: &MassDistribution,
    v: &MotionLanes<L>,
    a: &MotionLanes<L>,
) -> ForceLanes<L> {
    let (moment, force) = net_force_in_lanes(
        body.mass,
        &body.center_of_mass,
        &body.inertia,
        (v.angular, v.linear),
        (a.angular, a.linear),
    );
    ForceLanes { moment, force }
}

/// The recursion of [`newton_euler_in_link_frames`] on one evaluation (`L = f64`) or two in
/// lanes; `q`, `qd` (and `qdd`) hold `robot.dof()` values, which the callers check.
#[inline(always)]
fn newton_euler_in_lanes<L: Lanes, const ACCELERATION: bool>(
    robot: &Robot,
    q: &[L],
    qd: &[L],
    qdd: &[L],
    gravity: Vector3<f64>,
) -> [L; MAX_JOINTS] {
    let n = robot.dof();
    let steps = robot.joint_steps();
    let bodies = &robot.mass_distributions()[1..];
    let zero = L::splat(0.0);
    let mut v = MotionLanes {
        angular: Vec3::zeros(),
        linear: Vec3::zeros(),
    };
    let mut a = MotionLanes {
        angular: Vec3::zeros(),
        linear: Vec3::splat(&robot.base().rotation.matrix().tr_mul(&-gravity)),
    };
    // `(sin q_i, cos q_i)` of the joints about `z`, for the backward pass.
    let mut turn = [(zero, L::splat(1.0)); MAX_JOINTS];
    // The links' net forces, written for every joint by the forward pass below (joint 0 in
    // the first link's step or in the loop from `first = 0`) and read by the backward pass.
    let mut f = [ForceLanes::<L>::zero(); MAX_JOINTS];
    let mut first = 0;
    if n > 0 && steps[0].about_z && steps[0].revolute() {
        // The first link from the base at rest: the loop's step below with `v_0 = 0` and
        // `a_0 = [0; a_0]`, without its products of zeros: `v_1 = [e_z qd; 0]` and
        // `a_1 = [e_z qdd; R^T a_0]`.
        let (s, c) = q[0].sin_cos();
        turn[0] = (s, c);
        let linear = if gravity == Vector3::zeros() {
            // `C qd` and the kinetic residual: the base does not accelerate.
            Vec3::zeros()
        } else {
            let [g] = steps[0].origin.rotate_inverse([a.linear]);
            Vec3::new(c * g.x + s * g.y, c * g.y - s * g.x, g.z)
        };
        v.angular.z = qd[0];
        a = MotionLanes {
            angular: Vec3::new(zero, zero, if ACCELERATION { qdd[0] } else { zero }),
            linear,
        };
        f[0] = net_force(&bodies[0], &v, &a);
        first = 1;
    }
    for i in first..n {
        let step = &steps[i];
        // Into the joint frame (the child's frame at q = 0): `^jX_{lambda(i)}`.
        let [w, lin, w_dot, lin_dot] = step.origin.rotate_inverse([
            v.angular,
            step.origin.shift_motion(&v.angular, &v.linear),
            a.angular,
            step.origin.shift_motion(&a.angular, &a.linear),
        ]);
        let qd_i = qd[i];
        let qdd_i = if ACCELERATION { qdd[i] } else { zero };
        if step.about_z && step.revolute() {
            // Through RotZ(q): `R_q^T u = (c u_x + s u_y, c u_y - s u_x, u_z)`.
            let (s, c) = q[i].sin_cos();
            turn[i] = (s, c);
            let [w, lin, w_dot, lin_dot] = [w, lin, w_dot, lin_dot]
                .map(|u| Vec3::new(c * u.x + s * u.y, c * u.y - s * u.x, u.z));
            // S = [e_z; 0]: v_i = v + e_z qd, and v x S qd = [w x e_z; lin x e_z] qd.
            v = MotionLanes {
                angular: Vec3::new(w.x, w.y, w.z + qd_i),
                linear: lin,
            };
            a = MotionLanes {
                angular: Vec3::new(w_dot.x + w.y * qd_i, w_dot.y - w.x * qd_i, w_dot.z + qdd_i),
                linear: Vec3::new(
                    lin_dot.x + lin.y * qd_i,
                    lin_dot.y - lin.x * qd_i,
                    lin_dot.z,
                ),
            };
        } else {
            // Lane by lane, through the joint's general motion.
            let joint_v = MotionLanes {
                angular: w,
                linear: lin,
            };
            let joint_a = MotionLanes {
                angular: w_dot,
                linear: lin_dot,
            };
            for k in 0..L::WIDTH {
                let (vk, ak) = through_joint_motion(
                    step,
                    q[i].lane(k),
                    qd_i.lane(k),
                    qdd_i.lane(k),
                    &joint_v.lane(k),
                    &joint_a.lane(k),
                );
                v = v.with_lane(k, &vk);
                a = a.with_lane(k, &ak);
            }
        }
        f[i] = net_force(&bodies[i], &v, &a);
    }
    let mut tau = [zero; MAX_JOINTS];
    let mut transmitted = ForceLanes::zero();
    for i in (0..n).rev() {
        let fi = &f[i];
        transmitted = ForceLanes {
            moment: transmitted.moment + fi.moment,
            force: transmitted.force + fi.force,
        };
        let step = &steps[i];
        // Back through the joint's motion, into the joint frame.
        let (moment, force) = if step.about_z && step.revolute() {
            tau[i] = transmitted.moment.z;
            // `R_q u = (c u_x - s u_y, s u_x + c u_y, u_z)`.
            let (s, c) = turn[i];
            let [moment, force] = [transmitted.moment, transmitted.force]
                .map(|u| Vec3::new(c * u.x - s * u.y, s * u.x + c * u.y, u.z));
            (moment, force)
        } else {
            let (mut moment, mut force) = (transmitted.moment, transmitted.force);
            for k in 0..L::WIDTH {
                let single = Force {
                    moment: transmitted.moment.lane(k),
                    force: transmitted.force.lane(k),
                };
                let (tau_k, back) = back_through_joint_motion(step, q[i].lane(k), &single);
                tau[i] = tau[i].with_lane(k, tau_k);
                moment = moment.with_lane(k, &back.moment);
                force = force.with_lane(k, &back.force);
            }
            (moment, force)
        };
        if i == 0 {
            break;
        }
        // Through the joint origin, into the parent: `^{lambda(i)}X_j^*`.
        let [moment, force] = step.origin.rotate([moment, force]);
        transmitted = ForceLanes {
            moment: step.origin.shift_force(&moment, &force),
            force,
        };
    }
    tau
}

/// The forward step through a joint that is not a revolute joint about `z` (kept out of the
/// main loop, whose registers it would otherwise crowd): from the velocity `v` and
/// acceleration `a` in the joint frame, `v_i = ^iX_j v + S_i qd` and
/// `a_i = ^iX_j a + S_i qdd + v_i x S_i qd` (eqs. 5.7, 5.8) across the joint's motion.
#[inline(never)]
fn through_joint_motion(
    step: &JointStep,
    q: f64,
    qd: f64,
    qdd: f64,
    v: &Motion,
    a: &Motion,
) -> (Motion, Motion) {
    let (r, t) = joint_motion(step, q);
    let (vp, ap) = (to_child(&r, &t, v), to_child(&r, &t, a));
    let s = subspace(step.revolute(), &step.axis.into_inner());
    let s_qd = s * qd;
    (vp + s_qd, ap + vp.cross_motion(&s_qd) + s * qdd)
}

/// The backward step through such a joint: `tau = S^T F` (eq. 5.11) and the transmitted force
/// `F` in the joint frame, `^jX_i^* F` (eq. 2.25).
#[inline(never)]
fn back_through_joint_motion(step: &JointStep, q: f64, transmitted: &Force) -> (f64, Force) {
    let tau = subspace(step.revolute(), &step.axis.into_inner()).dot(transmitted);
    let (r, t) = joint_motion(step, q);
    (tau, to_parent(&r, &t, transmitted))
}

/// The motion of a joint at `q` as the pose `(R_q, p_q)` of its child link in the joint
/// frame: `(Rot(axis, q), 0)` (revolute) or `(1, axis q)` (prismatic).
#[inline(always)]
fn joint_motion(step: &JointStep, q: f64) -> (Matrix3<f64>, Vector3<f64>) {
    if step.revolute() {
        (
            *Rotation3::from_axis_angle(&step.axis, q).matrix(),
            Vector3::zeros(),
        )
    } else {
        (Matrix3::identity(), step.axis.into_inner() * q)
    }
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
pub(crate) mod tests {
    use super::*;
    use crate::dynamics::{newton_euler_and_derivative, SpatialChain};
    use crate::robot::{Inertial, Joint, JointKind, JointLimits, Link, RobotSpec};
    use nalgebra::{IsometryMatrix3, Rotation3, Translation3, Unit};

    /// Revolute and prismatic joints about and along `z` and along other axes, on rotated
    /// origins, with a rotated base: every branch of the link-frame recursion.
    pub(crate) fn mixed_chain() -> Robot {
        chain_of(&[
            (JointKind::Revolute, Vector3::z()),
            (JointKind::Prismatic, Vector3::new(0.3, -0.5, 0.8)),
            (JointKind::Revolute, Vector3::new(-0.6, 0.2, 0.4)),
            (JointKind::Prismatic, Vector3::z()),
            (JointKind::Revolute, Vector3::z()),
        ])
    }

    /// As [`mixed_chain`], starting with joints not about `z` (the first link is not the
    /// special case of the recursion).
    fn mixed_chain_from_a_slanted_joint() -> Robot {
        chain_of(&[
            (JointKind::Revolute, Vector3::new(-0.6, 0.2, 0.4)),
            (JointKind::Revolute, Vector3::z()),
            (JointKind::Prismatic, Vector3::new(0.3, -0.5, 0.8)),
            (JointKind::Revolute, Vector3::z()),
        ])
    }

    /// A chain of the given joints on rotated origins, with a rotated base.
    pub(crate) fn chain_of(axes: &[(JointKind, Vector3<f64>)]) -> Robot {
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

    use crate::robot::urdf::shared_panda as panda;

    #[test]
    fn matches_the_fixed_frame_recursion() {
        let gravity = Vector3::new(0.3, -0.2, -9.81);
        for robot in [mixed_chain(), mixed_chain_from_a_slanted_joint(), panda()] {
            let n = robot.dof();
            let q: Vec<f64> = (0..n).map(|i| 0.7 - 0.45 * i as f64).collect();
            let qd: Vec<f64> = (0..n).map(|i| 0.3 * (i as f64 - 2.0)).collect();
            let qdd: Vec<f64> = (0..n).map(|i| 1.1 - 0.4 * i as f64).collect();
            let chain = SpatialChain::new(&robot, &q).unwrap();
            let zero = vec![0.0; n];
            for (accelerated, g) in [(true, gravity), (false, gravity), (false, Vector3::zeros())] {
                // The fixed-frame recursion: the value that its time derivative carries along.
                let (got, (expected, _)) = if accelerated {
                    (
                        newton_euler_in_link_frames::<true>(&robot, &q, &qd, &qdd, g),
                        newton_euler_and_derivative(&chain, &qd, &qdd, &zero, g),
                    )
                } else {
                    (
                        newton_euler_in_link_frames::<false>(&robot, &q, &qd, &[], g),
                        newton_euler_and_derivative(&chain, &qd, &zero, &zero, g),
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

    fn pair(x: &[Vec<f64>; 2]) -> [&[f64]; 2] {
        [x[0].as_slice(), x[1].as_slice()]
    }

    #[test]
    fn pairs_equal_two_single_evaluations() {
        use rand::{RngExt, SeedableRng};
        let mut rng = rand::rngs::StdRng::seed_from_u64(0x2a17);
        let gravity = Vector3::new(0.3, -0.2, -9.81);
        for robot in [mixed_chain(), mixed_chain_from_a_slanted_joint(), panda()] {
            let n = robot.dof();
            for trial in 0..200 {
                let mut state = || -> [Vec<f64>; 2] {
                    // Values up to 4 (rad, rad/s, rad/s^2), and in two trials of ten every
                    // value exactly 0 or tiny.
                    [0, 1].map(|_| {
                        (0..n)
                            .map(|_| match trial % 10 {
                                0 => 0.0,
                                1 => rng.random_range(-1e-9..1e-9),
                                _ => rng.random_range(-4.0..4.0),
                            })
                            .collect()
                    })
                };
                let (q, qd, qdd) = (state(), state(), state());
                for g in [gravity, Vector3::zeros()] {
                    let both = newton_euler_in_link_frames_pair::<true>(
                        &robot,
                        pair(&q),
                        pair(&qd),
                        pair(&qdd),
                        g,
                    );
                    let without = newton_euler_in_link_frames_pair::<false>(
                        &robot,
                        pair(&q),
                        pair(&qd),
                        [&[], &[]],
                        g,
                    );
                    for k in 0..2 {
                        let one =
                            newton_euler_in_link_frames::<true>(&robot, &q[k], &qd[k], &qdd[k], g);
                        let one_without =
                            newton_euler_in_link_frames::<false>(&robot, &q[k], &qd[k], &[], g);
                        for (got, expected) in [(&both[k], &one), (&without[k], &one_without)] {
                            // The same operations in the same order: equal but for the last
                            // bits of sin and cos at |q| < 2^-27.
                            let err = got.sub(expected).max_abs();
                            assert!(
                                err <= 1e-14 * expected.max_abs().max(1.0),
                                "{}: lane {k}: {got:?} vs {expected:?}",
                                robot.name()
                            );
                        }
                    }
                }
            }
        }
    }
}
