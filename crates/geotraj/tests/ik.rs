//! Inverse kinematics: the analytic solver against forward kinematics on thousands of seeded
//! random poses for four industrial geometries, its branch names and singularity flags at
//! known configurations, every error, and the numerical solver against the analytic one.

use geotraj::ik::{
    analytic_ik, branch_solutions, numerical_ik, rotation_log, AnalyticIkOptions, Elbow, IkError,
    NumericalIkOptions, ReachSide, Shoulder, SphericalWristArm, Wrist,
};
use geotraj::kinematics::{chain_frames, forward_kinematics, jacobian};
use geotraj::pose::{pose_from_quaternion, QuaternionNorm};
use geotraj::robot::builtin::rs06l;
use geotraj::robot::dh::{robot_from_dh, DhConvention, DhRow};
use geotraj::robot::{JointKind, JointLimits};
use geotraj::Robot;
use nalgebra::{IsometryMatrix3, Matrix6, Rotation3, Translation3, UnitQuaternion, Vector3};
use rand::rngs::StdRng;
use rand::{RngExt, SeedableRng};
use std::f64::consts::{FRAC_PI_2, PI, TAU};

mod common;
use common::rs06l_with_limits;

const DEG: f64 = PI / 180.0;

/// A robot from `(alpha, a, d, theta_offset, lower, upper)` rows (rad, m).
fn dh_robot(
    name: &str,
    convention: DhConvention,
    rows: &[(f64, f64, f64, f64, f64, f64)],
) -> Robot {
    let rows: Vec<DhRow> = rows
        .iter()
        .enumerate()
        .map(|(i, &(alpha, a, d, theta_offset, lo, hi))| DhRow {
            name: format!("J{}", i + 1),
            kind: JointKind::Revolute,
            alpha,
            a,
            d,
            theta_offset,
            limits: JointLimits::position(lo, hi),
        })
        .collect();
    robot_from_dh(name, "test", convention, &rows, IsometryMatrix3::identity()).unwrap()
}

/// PUMA 560, standard DH from Corke's Robotics Toolbox (shoulder offset d3 = 0.15005 m).
fn puma560() -> Robot {
    let l = (-PI, PI);
    dh_robot(
        "puma560",
        DhConvention::Standard,
        &[
            (FRAC_PI_2, 0.0, 0.0, 0.0, l.0, l.1),
            (0.0, 0.4318, 0.0, 0.0, l.0, l.1),
            (-FRAC_PI_2, 0.0203, 0.15005, 0.0, l.0, l.1),
            (FRAC_PI_2, 0.0, 0.4318, 0.0, l.0, l.1),
            (-FRAC_PI_2, 0.0, 0.0, 0.0, l.0, l.1),
            (0.0, 0.0, 0.0, 0.0, l.0, l.1),
        ],
    )
}

/// ABB IRB 120-like: standard DH (d1 0.29, a2 0.27, a3 0.07, d4 0.302, d6 0.072 m: the tool
/// frame is 72 mm beyond the wrist centre), limits +-165, +-110, [-110, 70], +-160, +-120,
/// +-400 deg applied to the DH angles (joint 6 spans more than 2 pi).
fn irb120() -> Robot {
    dh_robot(
        "irb120",
        DhConvention::Standard,
        &[
            (-FRAC_PI_2, 0.0, 0.29, 0.0, -165.0 * DEG, 165.0 * DEG),
            (0.0, 0.27, 0.0, -FRAC_PI_2, -110.0 * DEG, 110.0 * DEG),
            (-FRAC_PI_2, 0.07, 0.0, 0.0, -110.0 * DEG, 70.0 * DEG),
            (FRAC_PI_2, 0.0, 0.302, 0.0, -160.0 * DEG, 160.0 * DEG),
            (-FRAC_PI_2, 0.0, 0.0, 0.0, -120.0 * DEG, 120.0 * DEG),
            (0.0, 0.0, 0.072, 0.0, -400.0 * DEG, 400.0 * DEG),
        ],
    )
}

/// KUKA KR 6 R900-like: standard DH with a shoulder offset a1 = 0.025 m (d1 0.4, a2 0.455,
/// a3 0.035, d4 0.42, d6 0.08 m), limits [-pi, pi].
fn kr6() -> Robot {
    let l = (-PI, PI);
    dh_robot(
        "kr6",
        DhConvention::Standard,
        &[
            (-FRAC_PI_2, 0.025, 0.4, 0.0, l.0, l.1),
            (0.0, 0.455, 0.0, 0.0, l.0, l.1),
            (-FRAC_PI_2, 0.035, 0.0, 0.0, l.0, l.1),
            (FRAC_PI_2, 0.0, 0.42, 0.0, l.0, l.1),
            (-FRAC_PI_2, 0.0, 0.0, 0.0, l.0, l.1),
            (0.0, 0.0, 0.08, 0.0, l.0, l.1),
        ],
    )
}

fn arm(robot: &Robot) -> SphericalWristArm {
    SphericalWristArm::new(robot, &AnalyticIkOptions::default()).unwrap()
}

fn wrap(q: f64) -> f64 {
    let r = q.rem_euclid(TAU);
    if r > PI {
        r - TAU
    } else {
        r
    }
}

/// Largest joint difference up to multiples of 2 pi.
fn turn_distance(a: &[f64], b: &[f64]) -> f64 {
    a.iter()
        .zip(b)
        .map(|(x, y)| wrap(x - y).abs())
        .fold(0.0, f64::max)
}

/// Position (m) and rotation-angle (rad) distance of two poses.
fn pose_distance(a: &IsometryMatrix3<f64>, b: &IsometryMatrix3<f64>) -> (f64, f64) {
    let dp = (a.translation.vector - b.translation.vector).norm();
    let dr = rotation_log((a.rotation.inverse() * b.rotation).matrix()).norm();
    (dp, dr)
}

/// A configuration inside the limits (revolute limits capped to [-pi, pi]) whose Jacobian
/// determinant is at least `min_det`: away from every singularity.
fn random_regular_configuration(robot: &Robot, rng: &mut StdRng, min_det: f64) -> [f64; 6] {
    loop {
        let q: [f64; 6] = std::array::from_fn(|i| {
            let l = robot.joints()[i].limits;
            rng.random_range(l.lower.max(-PI)..l.upper.min(PI))
        });
        let rows = jacobian(&chain_frames(robot, &q)).to_rows();
        let j = Matrix6::from_fn(|r, c| rows[r][c]);
        if j.determinant().abs() >= min_det {
            return q;
        }
    }
}

fn industrial_arms() -> Vec<(Robot, f64, bool)> {
    // (robot, Jacobian determinant threshold, whether all 8 branches always exist)
    vec![
        (rs06l(), 1e-2, true),
        (puma560(), 1e-3, true),
        (irb120(), 1e-4, true),
        (kr6(), 1e-3, false),
    ]
}

#[test]
fn every_solution_reproduces_the_pose_and_the_original_is_among_them() {
    let mut rng = StdRng::seed_from_u64(20240601);
    for (robot, min_det, all_eight) in industrial_arms() {
        let arm = arm(&robot);
        let mut worst = (0.0f64, 0.0f64);
        for trial in 0..2500 {
            let q = random_regular_configuration(&robot, &mut rng, min_det);
            let pose = forward_kinematics(&robot, &q);
            let solutions = branch_solutions(&arm, &pose).unwrap();
            if all_eight {
                assert_eq!(
                    solutions.len(),
                    8,
                    "{} trial {trial}: {solutions:?}",
                    robot.name()
                );
            } else {
                assert!(
                    solutions.len() >= 4 && solutions.len() % 4 == 0,
                    "{solutions:?}"
                );
            }
            let mut branches: Vec<_> = solutions.as_slice().iter().map(|s| s.branch).collect();
            branches.sort();
            branches.dedup();
            assert_eq!(
                branches.len(),
                solutions.len(),
                "branches repeat: {solutions:?}"
            );
            for s in solutions.as_slice() {
                assert!(
                    !s.singularities.any(),
                    "{} trial {trial}: {s:?}",
                    robot.name()
                );
                let (dp, dr) = pose_distance(&forward_kinematics(&robot, &s.q), &pose);
                worst = (worst.0.max(dp), worst.1.max(dr));
                assert!(
                    dp < 1e-10 && dr < 1e-10,
                    "{} {s:?}: {dp:e} m {dr:e} rad",
                    robot.name()
                );
            }
            let nearest = solutions
                .as_slice()
                .iter()
                .map(|s| turn_distance(&s.q, &q))
                .fold(f64::INFINITY, f64::min);
            assert!(
                nearest < 1e-8,
                "{} trial {trial}: q = {q:?} not found ({nearest:e})",
                robot.name()
            );
        }
        assert!(worst.0 < 1e-10 && worst.1 < 1e-10);
    }
}

#[test]
fn wide_limits_list_every_turn_equivalent() {
    let robot = rs06l_with_limits([(-TAU, TAU); 6]);
    let arm = arm(&robot);
    let mut rng = StdRng::seed_from_u64(5);
    for _ in 0..50 {
        let q = random_regular_configuration(&robot, &mut rng, 1e-2);
        let pose = forward_kinematics(&robot, &q);
        let result = analytic_ik(&arm, &pose).unwrap();
        // Each of the 8 branches: every joint value in (-pi, pi] has 2 equivalents in
        // [-2 pi, 2 pi].
        assert_eq!(result.solutions.len(), 8 * 64);
        assert!(result.solutions.iter().all(|s| s.within_limits));
        for s in &result.solutions {
            let (dp, dr) = pose_distance(&forward_kinematics(&robot, &s.q), &pose);
            assert!(dp < 1e-10 && dr < 1e-10);
            assert!(s.q.iter().all(|x| x.abs() <= TAU));
        }
        // All distinct.
        for (i, a) in result.solutions.iter().enumerate() {
            for b in &result.solutions[..i] {
                assert!(a.q.iter().zip(&b.q).any(|(x, y)| (x - y).abs() > 1e-6));
            }
        }
        // The original q itself (not just mod 2 pi) is listed.
        assert!(result.solutions.iter().any(|s| s
            .q
            .iter()
            .zip(&q)
            .all(|(a, b)| (a - b).abs() < 1e-8)));
    }
}

#[test]
fn irb120_joint_6_beyond_two_pi_gives_extra_solutions() {
    let robot = irb120();
    let arm = arm(&robot);
    let q = [0.3, 0.2, -0.4, 0.5, 0.9, 0.4];
    let pose = forward_kinematics(&robot, &q);
    let result = analytic_ik(&arm, &pose).unwrap();
    let inside = result.within_limits().unwrap();
    // q6 = 0.4 rad: 0.4 - 2 pi and 0.4 + 2 pi are inside +-400 deg = +-6.98 rad too.
    let with_same_123: Vec<_> = inside
        .iter()
        .filter(|s| {
            s.q[..5]
                .iter()
                .zip(&q[..5])
                .all(|(a, b)| (a - b).abs() < 1e-8)
        })
        .collect();
    let mut q6: Vec<f64> = with_same_123.iter().map(|s| s.q[5]).collect();
    q6.sort_by(f64::total_cmp);
    assert_eq!(q6.len(), 3, "{q6:?}");
    for (got, want) in q6.iter().zip([0.4 - TAU, 0.4, 0.4 + TAU]) {
        assert!((got - want).abs() < 1e-9);
    }
}

#[test]
fn narrow_limits_drop_and_flag_solutions_naming_the_joint() {
    let mut limits = [(-PI, PI); 6];
    limits[0] = (-1.0, 1.0);
    let robot = rs06l_with_limits(limits);
    let arm = arm(&robot);
    let q = [0.4, 0.3, -0.5, 0.6, 0.7, -0.2];
    let pose = forward_kinematics(&robot, &q);
    let result = analytic_ik(&arm, &pose).unwrap();
    assert_eq!(result.solutions.len(), 8);
    let inside = result.within_limits().unwrap();
    // The Back shoulder has q1 = 0.4 - pi, outside [-1, 1].
    assert_eq!(inside.len(), 4);
    assert!(inside.iter().all(|s| s.branch.shoulder == Shoulder::Front));
    let flagged: Vec<_> = result
        .solutions
        .iter()
        .filter(|s| !s.within_limits)
        .collect();
    assert_eq!(flagged.len(), 4);
    assert!(flagged.iter().all(|s| s.branch.shoulder == Shoulder::Back));
    assert_eq!(result.violations.len(), 4);
    for v in &result.violations {
        assert_eq!((v.joint, v.name.as_str()), (1, "JT1"));
        assert!((v.value - (0.4 - PI)).abs() < 1e-9, "{v:?}");
    }
}

#[test]
fn a_pose_reachable_only_outside_the_limits_names_the_joint() {
    let mut limits = [(-PI, PI); 6];
    limits[1] = (-0.1, 0.1);
    let robot = rs06l_with_limits(limits);
    let arm = arm(&robot);
    let pose = forward_kinematics(&robot, &[0.0, 1.0, -2.0, 0.3, 0.8, 0.2]);
    let result = analytic_ik(&arm, &pose).unwrap();
    assert!(result.solutions.iter().all(|s| !s.within_limits));
    let err = result.within_limits().unwrap_err();
    assert_eq!(err.violated_joints(), vec![2]);
    let message = err.to_string();
    assert!(message.contains("joint 2 (JT2)"), "{message}");
    assert!(message.contains("[-0.100000, 0.100000]"), "{message}");
}

#[test]
fn branch_names_at_known_configurations() {
    let robot = rs06l();
    let arm = arm(&robot);
    // q = 0 up to a bent wrist: upper arm forward along x, forearm straight up: the elbow is
    // below the shoulder-wrist line; the wrist centre is in front.
    let cases = [
        (
            [0.0, 0.0, 0.0, 0.0, 0.5, 0.0],
            Shoulder::Front,
            Elbow::Down,
            Wrist::NoFlip,
        ),
        (
            [0.0, 0.0, 0.0, 0.0, -0.5, 0.0],
            Shoulder::Front,
            Elbow::Down,
            Wrist::Flip,
        ),
        // Upper arm raised 57 deg, forearm pointing forward and up: elbow above the line.
        (
            [0.0, 1.0, -2.0, 0.3, 0.8, 0.2],
            Shoulder::Front,
            Elbow::Up,
            Wrist::NoFlip,
        ),
        // Upper arm raised, forearm leaning back: wrist centre behind axis 1.
        (
            [0.0, 1.0, 0.0, 0.3, 0.8, 0.2],
            Shoulder::Back,
            Elbow::Down,
            Wrist::NoFlip,
        ),
    ];
    for (q, shoulder, elbow, wrist) in cases {
        let pose = forward_kinematics(&robot, &q);
        let solutions = branch_solutions(&arm, &pose).unwrap();
        let own = solutions
            .as_slice()
            .iter()
            .find(|s| turn_distance(&s.q, &q) < 1e-9)
            .unwrap();
        assert_eq!(
            (own.branch.shoulder, own.branch.elbow, own.branch.wrist),
            (shoulder, elbow, wrist),
            "q = {q:?}"
        );
        // The flipped wrist of the same arm posture: q4 + pi, -q5, q6 + pi.
        let flipped = solutions
            .as_slice()
            .iter()
            .find(|s| {
                s.branch.shoulder == shoulder && s.branch.elbow == elbow && s.branch.wrist != wrist
            })
            .unwrap();
        let expected = [q[0], q[1], q[2], q[3] + PI, -q[4], q[5] + PI];
        assert!(turn_distance(&flipped.q, &expected) < 1e-9, "{flipped:?}");
    }
}

#[test]
fn wrist_singularity_is_flagged_with_one_representative() {
    let robot = rs06l();
    let arm = arm(&robot);
    let q = [0.2, 0.3, -0.4, 0.5, 0.0, 0.7];
    let pose = forward_kinematics(&robot, &q);
    let solutions = branch_solutions(&arm, &pose).unwrap();
    let singular: Vec<_> = solutions
        .as_slice()
        .iter()
        .filter(|s| s.singularities.wrist)
        .collect();
    // The posture of q and its mirror (Back shoulder, other elbow: the forearm on the same
    // line) both have axes 4 and 6 aligned: one representative each. The other two postures
    // are regular with two wrist solutions each: 2 + 2 * 2.
    assert_eq!(singular.len(), 2, "{solutions:?}");
    assert_eq!(solutions.len(), 6);
    for s in &singular {
        assert!(!s.singularities.shoulder && !s.singularities.elbow);
        assert_eq!(s.q[3], 0.0, "the representative has q4 = 0");
        assert!(s.q[4].abs() < 1e-9, "{s:?}");
    }
    let own = singular
        .iter()
        .find(|s| turn_distance(&s.q[..3], &q[..3]) < 1e-9)
        .unwrap();
    assert!(
        wrap(own.q[5] - (q[3] + q[5])).abs() < 1e-9,
        "q4 + q6 kept: {own:?}"
    );
    for s in solutions.as_slice() {
        let (dp, dr) = pose_distance(&forward_kinematics(&robot, &s.q), &pose);
        assert!(dp < 1e-10 && dr < 1e-10, "{s:?}");
    }
}

#[test]
fn elbow_and_shoulder_singularities_are_flagged() {
    let robot = rs06l();
    let arm = arm(&robot);
    let rotation = Rotation3::from_euler_angles(0.3, -0.2, 0.9);
    // Stretched: the wrist centre 0.65 + 0.9 m from the shoulder (at the base origin).
    let stretched = IsometryMatrix3::from_parts(Translation3::new(0.9, 1.2, 0.4), rotation);
    let d = stretched.translation.vector.norm();
    let stretched = IsometryMatrix3::from_parts(
        Translation3::from(stretched.translation.vector * (1.55 / d)),
        rotation,
    );
    let solutions = branch_solutions(&arm, &stretched).unwrap();
    assert_eq!(solutions.len(), 4, "one elbow per shoulder and wrist");
    for s in solutions.as_slice() {
        assert!(s.singularities.elbow && !s.singularities.shoulder, "{s:?}");
        let (dp, dr) = pose_distance(&forward_kinematics(&robot, &s.q), &stretched);
        assert!(dp < 1e-9 && dr < 1e-10, "{s:?}: {dp:e}");
    }
    // Wrist centre on axis 1 (the z axis).
    let on_axis = IsometryMatrix3::from_parts(Translation3::new(0.0, 0.0, 1.0), rotation);
    let solutions = branch_solutions(&arm, &on_axis).unwrap();
    assert_eq!(solutions.len(), 4, "one q1, two elbows, two wrists");
    for s in solutions.as_slice() {
        assert!(s.singularities.shoulder && !s.singularities.elbow, "{s:?}");
        assert_eq!(s.q[0], 0.0);
        let (dp, dr) = pose_distance(&forward_kinematics(&robot, &s.q), &on_axis);
        assert!(dp < 1e-10 && dr < 1e-10, "{s:?}");
    }
}

#[test]
fn unreachable_poses_say_how_far() {
    let robot = rs06l();
    let arm = arm(&robot);
    let rotation = Rotation3::from_euler_angles(0.1, 0.2, 0.3);
    let far = IsometryMatrix3::from_parts(Translation3::new(0.0, 2.0, 0.0), rotation);
    match branch_solutions(&arm, &far) {
        Err(IkError::Unreachable { distance, side }) => {
            assert!((distance - 0.45).abs() < 1e-12, "{distance}");
            assert_eq!(side, ReachSide::Outside);
        }
        other => panic!("{other:?}"),
    }
    // Closer to the shoulder than the folded arm (0.9 - 0.65 = 0.25 m).
    let near = IsometryMatrix3::from_parts(Translation3::new(0.06, 0.0, 0.08), rotation);
    let err = branch_solutions(&arm, &near).unwrap_err();
    match err {
        IkError::Unreachable { distance, side } => {
            assert!((distance - 0.15).abs() < 1e-12, "{distance}");
            assert_eq!(side, ReachSide::Inside);
        }
        other => panic!("{other:?}"),
    }
    // PUMA: the wrist centre on axis 1 is inside the shoulder-offset cylinder (0.15005 m).
    let puma = puma560();
    let arm = SphericalWristArm::new(&puma, &AnalyticIkOptions::default()).unwrap();
    let on_axis = IsometryMatrix3::from_parts(Translation3::new(0.0, 0.0, 0.5), rotation);
    let err = branch_solutions(&arm, &on_axis).unwrap_err();
    match &err {
        IkError::Unreachable { distance, side } => {
            assert!((distance - 0.15005).abs() < 1e-12, "{distance}");
            assert_eq!(*side, ReachSide::Inside);
        }
        other => panic!("{other:?}"),
    }
    assert!(err.to_string().contains("0.150050 m inside"), "{err}");
}

#[test]
fn model_errors_name_what_is_wrong() {
    // UR5: offsets between the wrist axes.
    let ur5 = dh_robot(
        "ur5",
        DhConvention::Standard,
        &[
            (FRAC_PI_2, 0.0, 0.089159, 0.0, -TAU, TAU),
            (0.0, -0.425, 0.0, 0.0, -TAU, TAU),
            (0.0, -0.39225, 0.0, 0.0, -TAU, TAU),
            (FRAC_PI_2, 0.0, 0.10915, 0.0, -TAU, TAU),
            (-FRAC_PI_2, 0.0, 0.09465, 0.0, -TAU, TAU),
            (0.0, 0.0, 0.0823, 0.0, -TAU, TAU),
        ],
    );
    match SphericalWristArm::new(&ur5, &AnalyticIkOptions::default()) {
        Err(IkError::NotSphericalWrist { distance, .. }) => {
            assert!(distance > 0.09, "{distance}")
        }
        other => panic!("{other:?}"),
    }
    // Axes 2 and 3 not parallel.
    let skew = dh_robot(
        "skew",
        DhConvention::Standard,
        &[
            (FRAC_PI_2, 0.0, 0.3, 0.0, -PI, PI),
            (0.3, 0.4, 0.0, 0.0, -PI, PI),
            (-FRAC_PI_2, 0.0, 0.0, 0.0, -PI, PI),
            (FRAC_PI_2, 0.0, 0.4, 0.0, -PI, PI),
            (-FRAC_PI_2, 0.0, 0.0, 0.0, -PI, PI),
            (0.0, 0.0, 0.1, 0.0, -PI, PI),
        ],
    );
    match SphericalWristArm::new(&skew, &AnalyticIkOptions::default()) {
        Err(IkError::UnsupportedGeometry { reason }) => {
            assert!(reason.contains("axes 2 and 3 are not parallel"), "{reason}")
        }
        other => panic!("{other:?}"),
    }
    // Seven joints; a prismatic joint.
    let mut spec = rs06l().spec().clone();
    let mut extra = spec.joints[5].clone();
    extra.name = "JT7".into();
    spec.joints.push(extra);
    spec.links.clear();
    let seven = Robot::new(spec).unwrap();
    assert_eq!(
        SphericalWristArm::new(&seven, &AnalyticIkOptions::default()).unwrap_err(),
        IkError::JointCount { got: 7 }
    );
    let mut spec = rs06l().spec().clone();
    spec.joints[2].kind = JointKind::Prismatic;
    let prismatic = Robot::new(spec).unwrap();
    assert_eq!(
        SphericalWristArm::new(&prismatic, &AnalyticIkOptions::default()).unwrap_err(),
        IkError::NotRevolute {
            joint: 3,
            name: "JT3".into()
        }
    );
    let bad = AnalyticIkOptions {
        singular_angle: -1.0,
        ..AnalyticIkOptions::default()
    };
    assert!(matches!(
        SphericalWristArm::new(&rs06l(), &bad),
        Err(IkError::InvalidParameter {
            name: "singular_angle",
            ..
        })
    ));
}

#[test]
fn invalid_goal_poses_are_rejected() {
    let arm = arm(&rs06l());
    let nan =
        IsometryMatrix3::from_parts(Translation3::new(f64::NAN, 0.0, 1.0), Rotation3::identity());
    assert!(matches!(
        branch_solutions(&arm, &nan),
        Err(IkError::InvalidPose { .. })
    ));
    let sheared = Rotation3::from_matrix_unchecked(nalgebra::Matrix3::new(
        1.0, 0.1, 0.0, 0.0, 1.0, 0.0, 0.0, 0.0, 1.0,
    ));
    let bad = IsometryMatrix3::from_parts(Translation3::new(0.5, 0.0, 1.0), sheared);
    let err = analytic_ik(&arm, &bad).unwrap_err();
    assert!(err.to_string().contains("not orthonormal"), "{err}");
}

#[test]
fn quaternion_goal_round_trip() {
    let robot = irb120();
    let arm = arm(&robot);
    let q = [0.5, -0.3, 0.2, 1.0, 0.7, -1.2];
    let fk = forward_kinematics(&robot, &q);
    let uq = UnitQuaternion::from_rotation_matrix(&fk.rotation);
    let t = fk.translation.vector;
    let pose = pose_from_quaternion(
        [t.x, t.y, t.z],
        [uq.i, uq.j, uq.k, uq.w],
        QuaternionNorm::RequireUnit,
    )
    .unwrap();
    let inside = analytic_ik(&arm, &pose).unwrap().within_limits().unwrap();
    assert!(inside.iter().any(|s| turn_distance(&s.q, &q) < 1e-9));
}

// ---- numerical ----

#[test]
fn numerical_ik_seeded_near_an_analytic_solution_converges_to_it() {
    let mut rng = StdRng::seed_from_u64(11);
    // Tight tolerances: near-singular samples amplify a residual of 1e-10 into joint errors
    // of about 1e-8.
    let options = NumericalIkOptions {
        position_tolerance: 1e-13,
        angle_tolerance: 1e-13,
        ..NumericalIkOptions::default()
    };
    for (robot, min_det, _) in industrial_arms() {
        let arm = arm(&robot);
        for _ in 0..200 {
            let q = random_regular_configuration(&robot, &mut rng, min_det);
            let pose = forward_kinematics(&robot, &q);
            let solutions = analytic_ik(&arm, &pose).unwrap().within_limits().unwrap();
            for s in &solutions {
                // Noise well inside the basin: a fifth of the distance to the nearest other
                // solution (two elbow branches near a stretched arm can be 0.02 rad apart).
                let gap = solutions
                    .iter()
                    .map(|o| turn_distance(&o.q, &s.q))
                    .filter(|&d| d > 0.0)
                    .fold(f64::INFINITY, f64::min);
                let noise = 0.05f64.min(0.2 * gap);
                let seed: Vec<f64> =
                    s.q.iter()
                        .map(|x| x + rng.random_range(-noise..noise))
                        .collect();
                let sol = numerical_ik(&robot, &pose, &seed, &options).unwrap();
                assert!(sol.position_error <= 1e-13 && sol.angle_error <= 1e-13);
                assert!(
                    turn_distance(&sol.q, &s.q) < 1e-9,
                    "{} {:?} vs {:?}",
                    robot.name(),
                    sol.q,
                    s.q
                );
                assert!(sol.iterations < 20, "{}", sol.iterations);
            }
        }
    }
}

#[test]
fn numerical_ik_from_random_seeds_finds_analytic_solutions() {
    let mut rng = StdRng::seed_from_u64(12);
    let options = NumericalIkOptions {
        position_tolerance: 1e-13,
        angle_tolerance: 1e-13,
        ..NumericalIkOptions::default()
    };
    // Fraction of random seeds expected to converge: a local minimum is rare for joints
    // spanning a full turn; the IRB 120's limits (joint 2 +-110 deg, joint 3 [-110, 70] deg)
    // leave the boundary of the limit box between many seeds and every solution.
    let min_percent = |name: &str| if name == "irb120" { 60 } else { 95 };
    for (robot, min_det, _) in industrial_arms() {
        let arm = arm(&robot);
        let (mut converged, trials) = (0, 200);
        for _ in 0..trials {
            let q = random_regular_configuration(&robot, &mut rng, min_det);
            let pose = forward_kinematics(&robot, &q);
            let seed = random_regular_configuration(&robot, &mut rng, 0.0);
            let Ok(sol) = numerical_ik(&robot, &pose, &seed, &options) else {
                continue;
            };
            converged += 1;
            let analytic = analytic_ik(&arm, &pose).unwrap();
            let nearest = analytic
                .solutions
                .iter()
                .map(|s| turn_distance(&s.q, &sol.q))
                .fold(f64::INFINITY, f64::min);
            assert!(
                nearest < 1e-8,
                "{}: {:?} is no analytic solution ({nearest:e})",
                robot.name(),
                sol.q
            );
        }
        assert!(
            converged * 100 >= trials * min_percent(robot.name()),
            "{}: {converged}/{trials} converged",
            robot.name()
        );
    }
}

/// A 7-joint arm (KUKA LBR iiwa 14 geometry, standard DH), limits +-170/120 deg.
fn iiwa() -> Robot {
    let (a, b) = (170.0 * DEG, 120.0 * DEG);
    dh_robot(
        "iiwa",
        DhConvention::Standard,
        &[
            (-FRAC_PI_2, 0.0, 0.36, 0.0, -a, a),
            (FRAC_PI_2, 0.0, 0.0, 0.0, -b, b),
            (FRAC_PI_2, 0.0, 0.42, 0.0, -a, a),
            (-FRAC_PI_2, 0.0, 0.0, 0.0, -b, b),
            (-FRAC_PI_2, 0.0, 0.4, 0.0, -a, a),
            (FRAC_PI_2, 0.0, 0.0, 0.0, -b, b),
            (0.0, 0.0, 0.126, 0.0, -175.0 * DEG, 175.0 * DEG),
        ],
    )
}

#[test]
fn numerical_ik_solves_a_redundant_arm_inside_its_limits() {
    let robot = iiwa();
    let mut rng = StdRng::seed_from_u64(13);
    let options = NumericalIkOptions::default();
    let (mut converged, trials) = (0, 300);
    for _ in 0..trials {
        let q: Vec<f64> = robot
            .joints()
            .iter()
            .map(|j| rng.random_range(j.limits.lower * 0.9..j.limits.upper * 0.9))
            .collect();
        let pose = forward_kinematics(&robot, &q);
        let seed: Vec<f64> = q.iter().map(|x| x + rng.random_range(-0.3..0.3)).collect();
        if let Ok(sol) = numerical_ik(&robot, &pose, &seed, &options) {
            converged += 1;
            let (dp, dr) = pose_distance(&forward_kinematics(&robot, &sol.q), &pose);
            assert!(dp <= 1e-10 && dr <= 1e-10);
            for (x, j) in sol.q.iter().zip(robot.joints()) {
                assert!(j.limits.contains(*x));
            }
        }
    }
    assert!(converged * 100 >= trials * 95, "{converged}/{trials}");
}

#[test]
fn numerical_ik_keeps_to_the_limits_and_reports_failure() {
    // The goal needs q2 = 1.0 but q2 is limited to [-0.1, 0.1]: the projected iteration
    // stops short, and the error gives the residual.
    let mut limits = [(-PI, PI); 6];
    limits[1] = (-0.1, 0.1);
    let robot = rs06l_with_limits(limits);
    let pose = forward_kinematics(&robot, &[0.0, 1.0, -2.0, 0.3, 0.8, 0.2]);
    let options = NumericalIkOptions::default();
    match numerical_ik(&robot, &pose, &[0.0; 6], &options) {
        Err(IkError::NoConvergence {
            iterations,
            position_error,
            ..
        }) => {
            assert!(iterations <= options.max_iterations);
            assert!(position_error > 0.1, "{position_error}");
        }
        other => panic!("{other:?}"),
    }
    // Out of reach: 5 m away.
    let far = IsometryMatrix3::from_parts(Translation3::new(5.0, 0.0, 0.0), Rotation3::identity());
    match numerical_ik(&rs06l(), &far, &[0.1; 6], &options) {
        Err(IkError::NoConvergence { position_error, .. }) => {
            assert!(position_error > 3.4, "{position_error}")
        }
        other => panic!("{other:?}"),
    }
    // Input validation.
    assert!(matches!(
        numerical_ik(&rs06l(), &far, &[0.0; 5], &options),
        Err(IkError::Input(geotraj::Error::JointCount {
            expected: 6,
            got: 5,
            ..
        }))
    ));
    let bad = NumericalIkOptions {
        position_tolerance: 0.0,
        ..options
    };
    assert!(matches!(
        numerical_ik(&rs06l(), &far, &[0.0; 6], &bad),
        Err(IkError::InvalidParameter {
            name: "position_tolerance",
            ..
        })
    ));
}

#[test]
fn numerical_ik_reaches_a_goal_half_a_turn_away() {
    // Orientation error of exactly pi at the seed: the rotation log must still give a step.
    let robot = rs06l();
    let q = [0.2, 0.3, -0.4, 0.5, 0.6, 0.7];
    let mut seed = q;
    seed[5] -= PI;
    let pose = forward_kinematics(&robot, &q);
    let sol = numerical_ik(&robot, &pose, &seed, &NumericalIkOptions::default()).unwrap();
    assert!(turn_distance(&sol.q, &q) < 1e-8, "{:?}", sol.q);
}

#[test]
fn wrist_centre_is_where_the_axes_meet() {
    let robot = irb120();
    let arm = arm(&robot);
    // At zero: 0.302 m along the forearm from joint 4's frame; 0.072 m behind the tool.
    assert!((arm.wrist_centre_in_tool() - Vector3::new(0.0, 0.0, -0.072)).norm() < 1e-12);
}

#[test]
fn a_non_orthogonal_wrist_is_solved_by_the_general_subproblem() {
    // PUMA-like arm whose wrist axes meet at 1.0 rad instead of pi/2: subproblem 2 in full.
    let robot = dh_robot(
        "skew-wrist",
        DhConvention::Standard,
        &[
            (FRAC_PI_2, 0.0, 0.0, 0.0, -PI, PI),
            (0.0, 0.4318, 0.0, 0.0, -PI, PI),
            (-FRAC_PI_2, 0.0203, 0.15005, 0.0, -PI, PI),
            (1.0, 0.0, 0.4318, 0.0, -PI, PI),
            (-1.0, 0.0, 0.0, 0.0, -PI, PI),
            (0.0, 0.0, 0.1, 0.0, -PI, PI),
        ],
    );
    let arm = arm(&robot);
    let mut rng = StdRng::seed_from_u64(14);
    for _ in 0..500 {
        let q = random_regular_configuration(&robot, &mut rng, 1e-4);
        let pose = forward_kinematics(&robot, &q);
        let solutions = branch_solutions(&arm, &pose).unwrap();
        for s in solutions.as_slice() {
            let (dp, dr) = pose_distance(&forward_kinematics(&robot, &s.q), &pose);
            assert!(dp < 1e-10 && dr < 1e-10, "{s:?}: {dp:e} {dr:e}");
        }
        assert!(solutions
            .as_slice()
            .iter()
            .any(|s| turn_distance(&s.q, &q) < 1e-8));
    }
}
