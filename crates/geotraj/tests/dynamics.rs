//! Rigid-body dynamics cross-checked: the CRBA against the RNEA and against the links' kinetic
//! energies, `C qd` against the Christoffel form of central differences of `M`, gravity against
//! the gradient of the potential energy, the time derivative against central differences along
//! a cubic motion, and two textbook closed forms (planar 2R arm, cart with pendulum).

use geotraj::details::linalg::Cholesky;
use geotraj::dynamics::{
    add_composite_rigid_body, coriolis_vector, gravity_torques, inverse_dynamics,
    inverse_dynamics_derivative, mass_matrix, mass_matrix_and_coriolis, mass_matrix_to,
    require_inertials, SpatialChain,
};
use geotraj::kinematics::chain_frames;
use geotraj::robot::builtin::rs06l;
use geotraj::robot::{Inertial, Joint, JointKind, JointLimits, Link};
use geotraj::{Error, JointMatrix, JointVector, Robot, RobotSpec};
use nalgebra::{IsometryMatrix3, Matrix3, Rotation3, Translation3, Unit, Vector3};
use rand::rngs::StdRng;
use rand::{RngExt, SeedableRng};
use std::f64::consts::PI;

const KINDS: [JointKind; 7] = [
    JointKind::Revolute,
    JointKind::Prismatic,
    JointKind::Revolute,
    JointKind::Revolute,
    JointKind::Prismatic,
    JointKind::Revolute,
    JointKind::Revolute,
];

fn random_rotation(rng: &mut StdRng) -> Rotation3<f64> {
    Rotation3::from_euler_angles(
        rng.random_range(-PI..PI),
        rng.random_range(-PI / 2.0..PI / 2.0),
        rng.random_range(-PI..PI),
    )
}

fn random_vector(rng: &mut StdRng, scale: f64) -> Vector3<f64> {
    Vector3::new(
        rng.random_range(-scale..scale),
        rng.random_range(-scale..scale),
        rng.random_range(-scale..scale),
    )
}

/// Mass in [0.5, 5] kg, centre of mass within 0.2 m of the link origin, and inertia
/// `R diag(I1, I2, I3) R^T` with principal moments obeying the triangle inequality.
fn random_inertial(rng: &mut StdRng) -> Inertial {
    let i1: f64 = rng.random_range(0.01..0.1);
    let i2 = rng.random_range(0.01..0.1);
    let gap = 1e-3;
    let i3 = rng.random_range((i1 - i2).abs() + gap..i1 + i2 - gap);
    let r = random_rotation(rng);
    let inertia =
        r.matrix() * Matrix3::from_diagonal(&Vector3::new(i1, i2, i3)) * r.matrix().transpose();
    Inertial {
        mass: rng.random_range(0.5..5.0),
        center_of_mass: random_vector(rng, 0.2),
        inertia: (inertia + inertia.transpose()) * 0.5,
    }
}

/// A 7-joint chain (revolute and prismatic) with random joint origins and axes, a random base
/// pose and random, physically valid inertials on the moving links; the base link has none.
fn random_chain(rng: &mut StdRng) -> Robot {
    random_chain_of(rng, &KINDS)
}

/// A chain with joints of `kinds`, each with a random origin, axis and inertial.
fn random_chain_of(rng: &mut StdRng, kinds: &[JointKind]) -> Robot {
    let joints = kinds
        .iter()
        .enumerate()
        .map(|(i, &kind)| Joint {
            name: format!("j{}", i + 1),
            kind,
            origin: IsometryMatrix3::from_parts(
                Translation3::from(random_vector(rng, 0.3)),
                random_rotation(rng),
            ),
            axis: Unit::new_normalize(random_vector(rng, 1.0)),
            limits: JointLimits::position(-3.0, 3.0),
        })
        .collect();
    let links = (0..=kinds.len())
        .map(|i| Link {
            name: format!("l{i}"),
            inertial: (i > 0).then(|| random_inertial(rng)),
        })
        .collect();
    Robot::new(RobotSpec {
        name: format!("random{}", kinds.len()),
        source: "test".into(),
        base: IsometryMatrix3::from_parts(
            Translation3::from(random_vector(rng, 1.0)),
            random_rotation(rng),
        ),
        joints,
        links,
        tool: IsometryMatrix3::identity(),
    })
    .unwrap()
}

fn random_chains() -> Vec<Robot> {
    let mut rng = StdRng::seed_from_u64(42);
    (0..5).map(|_| random_chain(&mut rng)).collect()
}

fn random_joint_vector(rng: &mut StdRng, n: usize, scale: f64) -> Vec<f64> {
    (0..n).map(|_| rng.random_range(-scale..scale)).collect()
}

fn with_inertial(mass: f64, com: Vector3<f64>, moments: Vector3<f64>, name: &str) -> Link {
    Link {
        name: name.into(),
        inertial: Some(Inertial {
            mass,
            center_of_mass: com,
            inertia: Matrix3::from_diagonal(&moments),
        }),
    }
}

fn revolute_z(name: &str, origin: Vector3<f64>) -> Joint {
    Joint::about_z(
        name,
        JointKind::Revolute,
        IsometryMatrix3::from_parts(Translation3::from(origin), Rotation3::identity()),
        JointLimits::position(-PI, PI),
    )
}

fn max_abs_diff(a: &[f64], b: &[f64]) -> f64 {
    a.iter().zip(b).fold(0.0, |m, (x, y)| m.max((x - y).abs()))
}

fn matrix_max_abs_diff(a: &JointMatrix, b: &JointMatrix) -> f64 {
    a.add_scaled(-1.0, b).max_abs()
}

fn along(q: &[f64], dq: &[f64], h: f64) -> Vec<f64> {
    q.iter().zip(dq).map(|(a, b)| a + h * b).collect()
}

fn unit(n: usize, i: usize) -> Vec<f64> {
    (0..n).map(|k| if k == i { 1.0 } else { 0.0 }).collect()
}

const G: f64 = 9.81;

// ---------------------------------------------------------------- known values

/// A planar 2R arm in the x-y plane (both axes z), link lengths `l1`, centres of mass `lc1`,
/// `lc2` along the links, moments `I1`, `I2` about z; gravity along -y. The textbook closed form
/// (e.g. Spong, Hutchinson and Vidyasagar, *Robot Modeling and Control*, §7.4):
/// `M11 = m1 lc1^2 + m2 (l1^2 + lc2^2 + 2 l1 lc2 c2) + I1 + I2`,
/// `M12 = m2 (lc2^2 + l1 lc2 c2) + I2`, `M22 = m2 lc2^2 + I2`,
/// `C qd = [-m2 l1 lc2 s2 (2 qd1 qd2 + qd2^2); m2 l1 lc2 s2 qd1^2]`,
/// `g = [(m1 lc1 + m2 l1) g c1 + m2 lc2 g c12; m2 lc2 g c12]`.
#[test]
fn planar_two_link_arm_matches_the_closed_form() {
    let (m1, m2, l1, lc1, lc2, i1, i2) = (3.0, 2.0, 0.8, 0.35, 0.3, 0.2, 0.1);
    let robot = Robot::new(RobotSpec {
        name: "planar2".into(),
        source: "test".into(),
        // A translated base changes nothing.
        base: IsometryMatrix3::from_parts(Translation3::new(1.0, -2.0, 0.5), Rotation3::identity()),
        joints: vec![
            revolute_z("shoulder", Vector3::zeros()),
            revolute_z("elbow", Vector3::new(l1, 0.0, 0.0)),
        ],
        links: vec![
            Link {
                name: "base".into(),
                inertial: None,
            },
            with_inertial(
                m1,
                Vector3::new(lc1, 0.0, 0.0),
                Vector3::new(0.01, i1, i1),
                "upper",
            ),
            with_inertial(
                m2,
                Vector3::new(lc2, 0.0, 0.0),
                Vector3::new(0.01, i2, i2),
                "fore",
            ),
        ],
        tool: IsometryMatrix3::identity(),
    })
    .unwrap();
    let gravity = Vector3::new(0.0, -G, 0.0);
    let mut rng = StdRng::seed_from_u64(7);
    for _ in 0..20 {
        let q = random_joint_vector(&mut rng, 2, PI);
        let qd = random_joint_vector(&mut rng, 2, 2.0);
        let (c1, c2, s2, c12) = (q[0].cos(), q[1].cos(), q[1].sin(), (q[0] + q[1]).cos());
        let m11 = m1 * lc1 * lc1 + m2 * (l1 * l1 + lc2 * lc2 + 2.0 * l1 * lc2 * c2) + i1 + i2;
        let m12 = m2 * (lc2 * lc2 + l1 * lc2 * c2) + i2;
        let m22 = m2 * lc2 * lc2 + i2;
        let expected_m = JointMatrix::from_fn(2, |i, j| [[m11, m12], [m12, m22]][i][j]);
        let hh = m2 * l1 * lc2 * s2;
        let expected_c = [
            -hh * (2.0 * qd[0] * qd[1] + qd[1] * qd[1]),
            hh * qd[0] * qd[0],
        ];
        let expected_g = [
            (m1 * lc1 + m2 * l1) * G * c1 + m2 * lc2 * G * c12,
            m2 * lc2 * G * c12,
        ];
        let m = mass_matrix(&robot, &q).unwrap();
        assert!(
            matrix_max_abs_diff(&m, &expected_m) < 1e-14,
            "{m:?} vs {expected_m:?}"
        );
        let c = coriolis_vector(&robot, &q, &qd).unwrap();
        assert!(
            max_abs_diff(&c, &expected_c) < 1e-14,
            "{c:?} vs {expected_c:?}"
        );
        let g = gravity_torques(&robot, &q, gravity).unwrap();
        assert!(
            max_abs_diff(&g, &expected_g) < 1e-13,
            "{g:?} vs {expected_g:?}"
        );
    }
}

/// A cart on a rail along x (prismatic) carrying a pendulum about z whose centre of mass is at
/// distance `r` from the pivot; gravity along -y. With `T = 1/2 m1 xd^2 + 1/2 m2 |v_c|^2 +
/// 1/2 I th_d^2` and `V = m2 g r sin th`:
/// `M = [m1 + m2, -m2 r sin th; -m2 r sin th, m2 r^2 + I]`, `C qd = [-m2 r cos th th_d^2; 0]`,
/// `g = [0; m2 g r cos th]`.
#[test]
fn cart_with_pendulum_matches_the_closed_form() {
    let (m1, m2, r, inertia) = (4.0, 1.5, 0.6, 0.05);
    let robot = Robot::new(RobotSpec {
        name: "cart-pendulum".into(),
        source: "test".into(),
        base: IsometryMatrix3::identity(),
        joints: vec![
            Joint {
                name: "rail".into(),
                kind: JointKind::Prismatic,
                origin: IsometryMatrix3::identity(),
                axis: Unit::new_normalize(Vector3::x()),
                limits: JointLimits::position(-2.0, 2.0),
            },
            revolute_z("pivot", Vector3::new(0.0, 0.0, 0.1)),
        ],
        links: vec![
            Link {
                name: "rail".into(),
                inertial: None,
            },
            with_inertial(
                m1,
                Vector3::new(0.1, 0.0, 0.05),
                Vector3::new(0.1, 0.2, 0.25),
                "cart",
            ),
            with_inertial(
                m2,
                Vector3::new(r, 0.0, 0.0),
                Vector3::new(0.001, inertia, inertia),
                "pendulum",
            ),
        ],
        tool: IsometryMatrix3::identity(),
    })
    .unwrap();
    let gravity = Vector3::new(0.0, -G, 0.0);
    let mut rng = StdRng::seed_from_u64(8);
    for _ in 0..20 {
        let q = [rng.random_range(-1.0..1.0), rng.random_range(-PI..PI)];
        let qd = random_joint_vector(&mut rng, 2, 2.0);
        let (s, c) = q[1].sin_cos();
        let expected_m = JointMatrix::from_fn(2, |i, j| {
            [[m1 + m2, -m2 * r * s], [-m2 * r * s, m2 * r * r + inertia]][i][j]
        });
        let expected_c = [-m2 * r * c * qd[1] * qd[1], 0.0];
        let expected_g = [0.0, m2 * G * r * c];
        let (m, cqd) = mass_matrix_and_coriolis(&robot, &q, &qd).unwrap();
        assert!(
            matrix_max_abs_diff(&m, &expected_m) < 1e-14,
            "{m:?} vs {expected_m:?}"
        );
        assert!(
            max_abs_diff(&cqd, &expected_c) < 1e-14,
            "{cqd:?} vs {expected_c:?}"
        );
        let g = gravity_torques(&robot, &q, gravity).unwrap();
        assert!(
            max_abs_diff(&g, &expected_g) < 1e-14,
            "{g:?} vs {expected_g:?}"
        );
    }
}

// ---------------------------------------------------------------- cross-checks

#[test]
fn mass_matrix_is_symmetric_positive_definite() {
    let mut rng = StdRng::seed_from_u64(1);
    for robot in random_chains() {
        for _ in 0..20 {
            let q = random_joint_vector(&mut rng, robot.dof(), 2.5);
            let m = mass_matrix(&robot, &q).unwrap();
            assert_eq!(m.dim(), 7);
            assert_eq!(m, m.transpose());
            Cholesky::new(&m).expect("M(q) must be positive definite");
            let mut l = m;
            let factor = geotraj::metric::MetricFactor::new(&mut l, 0.0).unwrap();
            assert!(
                factor.reciprocal_condition > 1e-8,
                "{}",
                factor.reciprocal_condition
            );
        }
    }
}

/// `mass_matrix_to` writes exactly `mass_matrix`'s matrix, bit for bit and with the same zero
/// storage outside the `n x n` block, whatever the buffer held: a larger or smaller matrix, a
/// same-sized one of other values, or the previous configuration's `M`. The kinetic metric's
/// `g += w M` gives the bits of `g.accumulate(w, &M)`.
#[test]
fn mass_matrix_into_a_buffer_and_added_to_a_metric_equal_the_returned_matrix() {
    let mut rng = StdRng::seed_from_u64(12);
    let mut buffers = [
        JointMatrix::from_fn(12, |i, j| 1e3 + (i * 12 + j) as f64),
        JointMatrix::from_fn(3, |i, j| -7.0 - (i + j) as f64),
        JointMatrix::from_fn(7, |i, j| 0.5 * (i as f64) - (j as f64)),
        JointMatrix::zeros(7),
    ];
    for robot in random_chains() {
        let n = robot.dof();
        for _ in 0..20 {
            let q = random_joint_vector(&mut rng, n, 2.5);
            let expected = mass_matrix(&robot, &q).unwrap();
            for buffer in buffers.iter_mut() {
                mass_matrix_to(&robot, &q, buffer).unwrap();
                assert!(*buffer == expected, "{buffer:?} vs {expected:?}");
            }
            let w = rng.random_range(0.01..10.0);
            let mut g =
                JointMatrix::from_fn(n, |i, j| rng.random_range(-1.0..1.0) + (i * j) as f64);
            let mut sum = g;
            sum.accumulate(w, &expected);
            add_composite_rigid_body(&SpatialChain::new(&robot, &q).unwrap(), w, &mut g);
            assert!(g == sum, "{g:?} vs {sum:?}");
        }
    }
    // On an error a buffer of another size is left as it was (not resized first).
    let robot = random_chains().remove(0);
    let mut buffer = JointMatrix::from_fn(12, |i, j| (i * 12 + j) as f64);
    let before = buffer;
    assert_ne!(robot.dof(), 6);
    let e = mass_matrix_to(&robot, &[0.0; 6], &mut buffer).unwrap_err();
    assert!(
        matches!(&e, Error::JointCount { what, expected, got: 6 } if what == "q" && *expected == robot.dof()),
        "{e:?}"
    );
    assert!(buffer == before);
    assert!(matches!(
        mass_matrix_to(&rs06l(), &[0.0; 6], &mut buffer),
        Err(Error::MissingInertial { .. })
    ));
    assert!(buffer == before);
}

/// Column `i` of `M(q)` is the inverse dynamics of the unit acceleration `e_i` at rest without
/// gravity (Pinocchio's cross-check of `crba` against `rnea`).
/// CRBA writes whole rows of 4, 8 or 12 lanes; the storage outside the `n x n` block must read
/// 0 afterwards (`JointMatrix`'s rule), for every joint count and whatever the buffer held.
#[test]
fn mass_matrix_leaves_zeros_outside_its_block() {
    let mut rng = StdRng::seed_from_u64(9);
    let size = geotraj::MAX_JOINTS;
    for n in 1..=size {
        let kinds: Vec<JointKind> = (0..n).map(|i| KINDS[i % KINDS.len()]).collect();
        let robot = random_chain_of(&mut rng, &kinds);
        let q = random_joint_vector(&mut rng, n, 2.5);
        let mut reused = JointMatrix::zeros(n);
        for _ in 0..2 {
            mass_matrix_to(&robot, &q, &mut reused).unwrap();
        }
        let mut resized = JointMatrix::from_fn(size, |i, j| 1.0 + (i * size + j) as f64);
        mass_matrix_to(&robot, &q, &mut resized).unwrap();
        for (what, m) in [
            ("returned", mass_matrix(&robot, &q).unwrap()),
            ("reused", reused),
            ("resized", resized),
        ] {
            for r in 0..size {
                for c in (0..size).filter(|&c| r >= n || c >= n) {
                    assert_eq!(m.get(r, c), 0.0, "{n} joints, {what}: entry ({r}, {c})");
                }
            }
        }
    }
}

#[test]
fn mass_matrix_columns_are_rnea_of_unit_accelerations() {
    let mut rng = StdRng::seed_from_u64(2);
    // Besides the 7-joint chains, every length from 1 to 12: CRBA takes its dot products in 4,
    // 8 or 12 lanes as the joint count needs, and this crosses each boundary.
    let lengths: Vec<Robot> = (1..=geotraj::MAX_JOINTS)
        .map(|n| {
            let kinds: Vec<JointKind> = (0..n).map(|i| KINDS[i % KINDS.len()]).collect();
            random_chain_of(&mut rng, &kinds)
        })
        .collect();
    for robot in random_chains().into_iter().chain(lengths) {
        let n = robot.dof();
        for _ in 0..20 {
            let q = random_joint_vector(&mut rng, n, 2.5);
            let m = mass_matrix(&robot, &q).unwrap();
            let scale = m.max_abs();
            for i in 0..n {
                let col =
                    inverse_dynamics(&robot, &q, &vec![0.0; n], &unit(n, i), Vector3::zeros())
                        .unwrap();
                let expected: Vec<f64> = (0..n).map(|r| m.get(r, i)).collect();
                assert!(
                    max_abs_diff(&col, &expected) < 1e-12 * scale,
                    "column {i}: {col:?} vs {expected:?}"
                );
            }
        }
    }
}

/// `1/2 qd^T M qd` is the sum over the links of `1/2 m |v_c|^2 + 1/2 w^T I_world w`, with the
/// centre-of-mass velocity and the angular velocity summed joint by joint (no spatial algebra).
#[test]
fn kinetic_energy_is_the_sum_of_the_links_kinetic_energies() {
    let mut rng = StdRng::seed_from_u64(3);
    for robot in random_chains() {
        let n = robot.dof();
        for _ in 0..20 {
            let q = random_joint_vector(&mut rng, n, 2.5);
            let qd = random_joint_vector(&mut rng, n, 2.0);
            let m = mass_matrix(&robot, &q).unwrap();
            let qd_vec = JointVector::from_slice(&qd).unwrap();
            let from_m = 0.5 * m.quadratic_form(&qd_vec, &qd_vec);
            let frames = chain_frames(&robot, &q);
            let mut by_links = 0.0;
            for k in 0..n {
                let inertial = robot.links()[k + 1].inertial.unwrap();
                let pose = frames.link[k];
                let com = pose * nalgebra::Point3::from(inertial.center_of_mass);
                let (mut w, mut v) = (Vector3::zeros(), Vector3::zeros());
                for i in 0..=k {
                    let z = frames.axis[i];
                    if frames.revolute[i] {
                        w += z * qd[i];
                        v += z.cross(&(com.coords - frames.joint_origin[i])) * qd[i];
                    } else {
                        v += z * qd[i];
                    }
                }
                let r = pose.rotation.matrix();
                let i_world = r * inertial.inertia * r.transpose();
                by_links += 0.5 * inertial.mass * v.norm_squared() + 0.5 * w.dot(&(i_world * w));
            }
            assert!(
                (from_m - by_links).abs() < 1e-12 * by_links,
                "{from_m} vs {by_links}"
            );
        }
    }
}

/// `C(q, qd) qd` from the RNEA equals the Christoffel form
/// `c_i = sum_jk (dM_ij/dq_k - 1/2 dM_jk/dq_i) qd_j qd_k` with `dM/dq_k` by central differences.
#[test]
fn coriolis_vector_matches_christoffel_form_of_mass_matrix_differences() {
    let mut rng = StdRng::seed_from_u64(4);
    let h = 1e-6;
    for robot in random_chains() {
        let n = robot.dof();
        for _ in 0..10 {
            let q = random_joint_vector(&mut rng, n, 2.5);
            let qd = random_joint_vector(&mut rng, n, 2.0);
            let dm: Vec<JointMatrix> = (0..n)
                .map(|k| {
                    let e = unit(n, k);
                    let plus = mass_matrix(&robot, &along(&q, &e, h)).unwrap();
                    let minus = mass_matrix(&robot, &along(&q, &e, -h)).unwrap();
                    JointMatrix::from_fn(n, |i, j| (plus.get(i, j) - minus.get(i, j)) * 0.5 / h)
                })
                .collect();
            let expected: Vec<f64> = (0..n)
                .map(|i| {
                    let mut c = 0.0;
                    for j in 0..n {
                        for k in 0..n {
                            c += (dm[k].get(i, j) - 0.5 * dm[i].get(j, k)) * qd[j] * qd[k];
                        }
                    }
                    c
                })
                .collect();
            let c = coriolis_vector(&robot, &q, &qd).unwrap();
            let scale = expected.iter().fold(0.0_f64, |m, x| m.max(x.abs()));
            assert!(
                max_abs_diff(&c, &expected) < 1e-6 * scale,
                "{c:?} vs {expected:?}"
            );
        }
    }
}

/// `g(q) = dV/dq` with `V = -sum_k m_k gravity . c_k`: central differences of the potential.
#[test]
fn gravity_torques_are_the_gradient_of_potential_energy() {
    let mut rng = StdRng::seed_from_u64(5);
    let h = 1e-6;
    let potential = |robot: &Robot, q: &[f64], gravity: &Vector3<f64>| -> f64 {
        let frames = chain_frames(robot, q);
        (0..robot.dof())
            .map(|k| {
                let inertial = robot.links()[k + 1].inertial.unwrap();
                let com = frames.link[k] * nalgebra::Point3::from(inertial.center_of_mass);
                -inertial.mass * gravity.dot(&com.coords)
            })
            .sum()
    };
    for robot in random_chains() {
        let n = robot.dof();
        for _ in 0..10 {
            let q = random_joint_vector(&mut rng, n, 2.5);
            let gravity = random_vector(&mut rng, 10.0);
            let expected: Vec<f64> = (0..n)
                .map(|i| {
                    let e = unit(n, i);
                    (potential(&robot, &along(&q, &e, h), &gravity)
                        - potential(&robot, &along(&q, &e, -h), &gravity))
                        / (2.0 * h)
                })
                .collect();
            let g = gravity_torques(&robot, &q, gravity).unwrap();
            let scale = expected.iter().fold(0.0_f64, |m, x| m.max(x.abs()));
            assert!(
                max_abs_diff(&g, &expected) < 1e-7 * scale,
                "{g:?} vs {expected:?}"
            );
        }
    }
}

#[test]
fn inverse_dynamics_is_mass_matrix_coriolis_and_gravity() {
    let mut rng = StdRng::seed_from_u64(6);
    for robot in random_chains() {
        let n = robot.dof();
        for _ in 0..20 {
            let q = random_joint_vector(&mut rng, n, 2.5);
            let qd = random_joint_vector(&mut rng, n, 2.0);
            let qdd = random_joint_vector(&mut rng, n, 5.0);
            let gravity = random_vector(&mut rng, 10.0);
            let tau = inverse_dynamics(&robot, &q, &qd, &qdd, gravity).unwrap();
            let (m, c) = mass_matrix_and_coriolis(&robot, &q, &qd).unwrap();
            assert_eq!(m, mass_matrix(&robot, &q).unwrap());
            assert_eq!(c, coriolis_vector(&robot, &q, &qd).unwrap());
            let g = gravity_torques(&robot, &q, gravity).unwrap();
            let expected = m
                .mul_vector(&JointVector::from_slice(&qdd).unwrap())
                .add_scaled(1.0, &c)
                .add_scaled(1.0, &g);
            assert!(
                max_abs_diff(&tau, &expected) < 1e-12 * expected.max_abs(),
                "{tau:?} vs {expected:?}"
            );
        }
    }
}

/// Along the cubic `q(t) = q0 + a t + b t^2 + c t^3`, the analytic `d/dt tau` equals central
/// differences of `tau(t) = RNEA(q(t), qd(t), qdd(t), gravity)`; and the `M qddd` and gravity
/// parts split off as documented.
#[test]
fn inverse_dynamics_derivative_matches_central_differences_along_a_cubic() {
    let mut rng = StdRng::seed_from_u64(9);
    let h = 1e-5;
    for robot in random_chains() {
        let n = robot.dof();
        for _ in 0..10 {
            let q0 = random_joint_vector(&mut rng, n, 2.0);
            let [a, b, c] = std::array::from_fn(|_| random_joint_vector(&mut rng, n, 1.5));
            let gravity = random_vector(&mut rng, 10.0);
            let motion = |t: f64| -> [Vec<f64>; 4] {
                [
                    (0..n)
                        .map(|i| q0[i] + a[i] * t + b[i] * t * t + c[i] * t * t * t)
                        .collect(),
                    (0..n)
                        .map(|i| a[i] + 2.0 * b[i] * t + 3.0 * c[i] * t * t)
                        .collect(),
                    (0..n).map(|i| 2.0 * b[i] + 6.0 * c[i] * t).collect(),
                    (0..n).map(|i| 6.0 * c[i]).collect(),
                ]
            };
            let tau_at = |t: f64, g: Vector3<f64>| {
                let [q, qd, qdd, _] = motion(t);
                inverse_dynamics(&robot, &q, &qd, &qdd, g).unwrap()
            };
            let t = rng.random_range(-0.5..0.5);
            let [q, qd, qdd, qddd] = motion(t);
            for g in [gravity, Vector3::zeros()] {
                let expected = tau_at(t + h, g).sub(&tau_at(t - h, g)).scaled(0.5 / h);
                let taudot = inverse_dynamics_derivative(&robot, &q, &qd, &qdd, &qddd, g).unwrap();
                assert!(
                    max_abs_diff(&taudot, &expected) < 1e-6 * expected.max_abs(),
                    "{taudot:?} vs {expected:?}"
                );
            }
            // Without gravity, the qddd term is exactly M qddd.
            let zeros = vec![0.0; n];
            let full = inverse_dynamics_derivative(&robot, &q, &qd, &qdd, &qddd, Vector3::zeros())
                .unwrap();
            let rest = inverse_dynamics_derivative(&robot, &q, &qd, &qdd, &zeros, Vector3::zeros())
                .unwrap();
            let m_qddd = mass_matrix(&robot, &q)
                .unwrap()
                .mul_vector(&JointVector::from_slice(&qddd).unwrap());
            assert!(
                max_abs_diff(&full.sub(&rest), &m_qddd)
                    < 1e-12 * full.max_abs().max(m_qddd.max_abs()),
                "{:?} vs {m_qddd:?}",
                full.sub(&rest)
            );
        }
    }
}

/// The base link's inertial is never used, and translating the base (far away) changes nothing.
#[test]
fn base_inertial_and_base_translation_do_not_matter() {
    let mut rng = StdRng::seed_from_u64(10);
    for robot in random_chains() {
        let n = robot.dof();
        let mut spec = robot.spec().clone();
        spec.links[0].inertial = Some(random_inertial(&mut rng));
        spec.base.translation.vector += Vector3::new(120.0, -80.0, 40.0);
        let moved = Robot::new(spec).unwrap();
        for _ in 0..10 {
            let q = random_joint_vector(&mut rng, n, 2.5);
            let qd = random_joint_vector(&mut rng, n, 2.0);
            let gravity = random_vector(&mut rng, 10.0);
            let (m0, c0) = mass_matrix_and_coriolis(&robot, &q, &qd).unwrap();
            let (m1, c1) = mass_matrix_and_coriolis(&moved, &q, &qd).unwrap();
            assert!(matrix_max_abs_diff(&m0, &m1) < 1e-12 * m0.max_abs());
            assert!(max_abs_diff(&c0, &c1) < 1e-12 * c0.max_abs());
            let g0 = gravity_torques(&robot, &q, gravity).unwrap();
            let g1 = gravity_torques(&moved, &q, gravity).unwrap();
            assert!(max_abs_diff(&g0, &g1) < 1e-12 * g0.max_abs());
        }
    }
}

// ---------------------------------------------------------------- validation

/// Every dynamics entry point on `robot`, at rest at `q = 0`, with its error if any.
fn every_function(robot: &Robot) -> Vec<(&'static str, Result<(), Error>)> {
    let n = robot.dof();
    let z = vec![0.0; n];
    let g = Vector3::new(0.0, 0.0, -G);
    vec![
        ("mass_matrix", mass_matrix(robot, &z).map(|_| ())),
        (
            "mass_matrix_to",
            mass_matrix_to(robot, &z, &mut JointMatrix::zeros(n)),
        ),
        (
            "coriolis_vector",
            coriolis_vector(robot, &z, &z).map(|_| ()),
        ),
        (
            "mass_matrix_and_coriolis",
            mass_matrix_and_coriolis(robot, &z, &z).map(|_| ()),
        ),
        (
            "inverse_dynamics",
            inverse_dynamics(robot, &z, &z, &z, g).map(|_| ()),
        ),
        ("gravity_torques", gravity_torques(robot, &z, g).map(|_| ())),
        (
            "inverse_dynamics_derivative",
            inverse_dynamics_derivative(robot, &z, &z, &z, &z, g).map(|_| ()),
        ),
        ("require_inertials", require_inertials(robot)),
    ]
}

#[test]
fn a_robot_without_inertials_is_rejected_naming_every_moving_link() {
    let robot = rs06l();
    let expected = Error::MissingInertial {
        links: (1..=6).collect(),
        names: (1..=6).map(|i| format!("link{i}")).collect(),
    };
    for (name, result) in every_function(&robot) {
        assert_eq!(result, Err(expected.clone()), "{name}");
    }
    let message = expected.to_string();
    assert!(
        message.contains("link 1 (link1)") && message.contains("link 6 (link6)"),
        "{message}"
    );
}

#[test]
fn missing_inertials_are_listed_exactly() {
    let robot = random_chains().remove(0);
    let mut spec = robot.spec().clone();
    spec.links[3].inertial = None;
    spec.links[7].inertial = None;
    let robot = Robot::new(spec).unwrap();
    let expected = Error::MissingInertial {
        links: vec![3, 7],
        names: vec!["l3".into(), "l7".into()],
    };
    for (name, result) in every_function(&robot) {
        assert_eq!(result, Err(expected.clone()), "{name}");
    }
    assert_eq!(
        expected.to_string(),
        "the dynamics need the mass properties of every moving link; no inertial data for \
         link 3 (l3), link 7 (l7)"
    );
}

#[test]
fn a_complete_robot_passes_validation() {
    for robot in random_chains() {
        for (name, result) in every_function(&robot) {
            assert_eq!(result, Ok(()), "{name}");
        }
    }
}

#[test]
fn wrong_joint_counts_are_rejected_naming_the_input() {
    let robot = random_chains().remove(0);
    let ok = vec![0.0; 7];
    let short = vec![0.0; 6];
    let g = Vector3::zeros();
    let count = |what: &str, got| Error::JointCount {
        what: what.into(),
        expected: 7,
        got,
    };
    assert_eq!(mass_matrix(&robot, &short).unwrap_err(), count("q", 6));
    assert_eq!(
        mass_matrix_to(&robot, &short, &mut JointMatrix::zeros(7)).unwrap_err(),
        count("q", 6)
    );
    assert_eq!(
        coriolis_vector(&robot, &ok, &short).unwrap_err(),
        count("qd", 6)
    );
    assert_eq!(
        inverse_dynamics(&robot, &ok, &ok, &[0.0; 8], g).unwrap_err(),
        count("qdd", 8)
    );
    assert_eq!(
        gravity_torques(&robot, &short, g).unwrap_err(),
        count("q", 6)
    );
    assert_eq!(
        inverse_dynamics_derivative(&robot, &ok, &ok, &ok, &short, g).unwrap_err(),
        count("qddd", 6)
    );
    assert_eq!(
        mass_matrix_and_coriolis(&robot, &short, &ok).unwrap_err(),
        count("q", 6)
    );
}
