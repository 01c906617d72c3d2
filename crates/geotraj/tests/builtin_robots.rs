//! Built-in arms: DH models against the real URDFs of `tests/data/robots`, known poses at zero from
//! each arm's source, spherical-wrist geometry, and validation of every entry.

use geotraj::kinematics::{chain_frames, forward_kinematics};
use geotraj::robot::builtin::{
    builtin_robot, irb120, kr6r900, panda, puma560, rs06l, ur5, ur5e, BUILTIN_ROBOTS,
};
use geotraj::robot::urdf::robot_from_urdf;
use geotraj::Robot;
use nalgebra::{IsometryMatrix3, Rotation3, Translation3, Vector3};
use rand::rngs::StdRng;
use rand::{RngExt, SeedableRng};

mod common;
use common::{load_urdf_between, urdf_text};

/// A random configuration inside the limits (infinite limits clipped to +-pi).
fn random_q(robot: &Robot, rng: &mut StdRng) -> Vec<f64> {
    robot
        .joints()
        .iter()
        .map(|j| {
            let lo = j.limits.lower.max(-std::f64::consts::PI);
            let hi = j.limits.upper.min(std::f64::consts::PI);
            rng.random_range(lo..hi)
        })
        .collect()
}

/// Largest entry of `a - b` over the rotation matrix and the translation.
fn pose_difference(a: &IsometryMatrix3<f64>, b: &IsometryMatrix3<f64>) -> (f64, f64) {
    (
        (a.translation.vector - b.translation.vector).amax(),
        (a.rotation.matrix() - b.rotation.matrix()).amax(),
    )
}

/// `T_urdf(q) = base * T_dh(q) * tool` for a constant `tool` found at `q = 0`: returns the tool
/// offset and the largest position and rotation deviation over `samples` random `q`.
fn compare(
    dh: &Robot,
    urdf: &Robot,
    base: IsometryMatrix3<f64>,
    seed: u64,
) -> (IsometryMatrix3<f64>, f64, f64) {
    assert_eq!(dh.dof(), urdf.dof());
    let zero = vec![0.0; dh.dof()];
    let tool = (base * forward_kinematics(dh, &zero)).inverse() * forward_kinematics(urdf, &zero);
    let mut rng = StdRng::seed_from_u64(seed);
    let (mut dp, mut dr) = (0.0f64, 0.0f64);
    for _ in 0..200 {
        let q = random_q(dh, &mut rng);
        let (p, r) = pose_difference(
            &forward_kinematics(urdf, &q),
            &(base * forward_kinematics(dh, &q) * tool),
        );
        dp = dp.max(p);
        dr = dr.max(r);
    }
    (tool, dp, dr)
}

#[test]
fn panda_dh_matches_the_panda_urdf_to_the_flange() {
    let urdf = load_urdf_between("panda.urdf", "panda_link0", "panda_link8");
    let dh = panda();
    let (tool, dp, dr) = compare(&dh, &urdf, IsometryMatrix3::identity(), 1);
    // Same base, same joint zero and signs, and the flange frames coincide.
    let (tp, tr) = pose_difference(&tool, &IsometryMatrix3::identity());
    assert!(tp < 1e-15 && tr < 1e-15, "{tool:?}");
    assert!(dp < 1e-12 && dr < 1e-12, "deviation {dp:e} m, {dr:e}");
    // Franka's published limits are the URDF's.
    for (a, b) in dh.joints().iter().zip(urdf.joints()) {
        assert_eq!(a.limits, b.limits, "{}", a.name);
        assert_eq!(a.name, b.name);
    }
}

/// UR's DH base frame is the URDF's `base` link: `base_link` turned by -pi about z
/// (`base_link-base_fixed_joint`), and `world` is `base_link`.
fn ur5_dh_base(pi: f64) -> IsometryMatrix3<f64> {
    IsometryMatrix3::from_parts(
        Translation3::identity(),
        Rotation3::from_axis_angle(&Vector3::z_axis(), -pi),
    )
}

#[test]
fn ur5_dh_matches_the_ur5_urdf_with_full_precision_pi() {
    // The file writes pi/2 and pi to 11 decimals (1.57079632679, 3.14159265359: off by
    // 4.9e-12 and 2.1e-12 rad); with the full-precision literals the geometry must agree to
    // 1e-12.
    let text = urdf_text("ur5.urdf")
        .replace("1.57079632679", "1.5707963267948966")
        .replace("3.14159265359", "3.141592653589793");
    let urdf = robot_from_urdf(&text, Some("world"), Some("tool0")).unwrap();
    let (tool, dp, dr) = compare(&ur5(), &urdf, ur5_dh_base(std::f64::consts::PI), 2);
    // tool0 is UR's DH flange frame.
    let (tp, tr) = pose_difference(&tool, &IsometryMatrix3::identity());
    assert!(tp < 1e-15 && tr < 1e-15, "{tool:?}");
    assert!(dp < 1e-12 && dr < 1e-12, "deviation {dp:e} m, {dr:e}");
}

#[test]
#[allow(clippy::approx_constant)] // the file's own rounded pi, on purpose
fn ur5_dh_matches_the_ur5_urdf_as_written_within_its_rounding_of_pi() {
    // As written, three origins on the chain carry 1.57079632679 (shoulder_lift and wrist_1
    // pitch, the tool0 roll), each 4.9e-12 rad off pi/2. The tool offset found at q = 0 absorbs
    // their effect there, so at another q the deviation is at most twice their sum, 2.9e-11
    // rad, and that times a reach under 1 m in position. (The base yaw is passed as written.)
    let urdf = load_urdf_between("ur5.urdf", "world", "tool0");
    let (_, dp, dr) = compare(&ur5(), &urdf, ur5_dh_base(3.14159265359), 3);
    assert!(dp < 2.9e-11 && dr < 2.9e-11, "deviation {dp:e} m, {dr:e}");
}

/// (name, joint count, the arm its source names first, a reference its source cites) of every
/// built-in robot.
const EXPECTED: [(&str, usize, &str, &str); 7] = [
    ("rs06l", 6, "Kawasaki RS06L", "the paper (Table 1"),
    (
        "puma560",
        6,
        "Unimation PUMA 560",
        "Corke's Robotics Toolbox",
    ),
    ("ur5", 6, "Universal Robots UR5 (CB3)", "'DH Parameters for"),
    ("ur5e", 6, "Universal Robots UR5e", "'DH Parameters for"),
    ("kr6r900", 6, "KUKA KR 6 R900 sixx", "kuka_kr6_support"),
    ("irb120", 6, "ABB IRB 120-3/0.58", "abb_irb120_support"),
    (
        "panda",
        7,
        "Franka Emika Panda",
        "Franka's FCI documentation",
    ),
];

#[test]
fn every_builtin_robot_validates_and_states_its_joint_count_and_source() {
    let names: Vec<&str> = BUILTIN_ROBOTS.iter().map(|r| r.name).collect();
    assert_eq!(names, EXPECTED.map(|(n, ..)| n));
    for (entry, (name, dof, arm, reference)) in BUILTIN_ROBOTS.iter().zip(EXPECTED) {
        let robot = (entry.build)();
        // Robot::new validated it; rebuilding from its spec validates again.
        let again = Robot::new(robot.spec().clone()).unwrap();
        assert_eq!(robot.name(), name);
        assert_eq!(again.dof(), dof);
        assert_eq!(entry.joint_count(), dof);
        assert_eq!(entry.source(), robot.source());
        assert!(
            robot.source().starts_with(arm),
            "{name}: {}",
            robot.source()
        );
        assert!(
            robot.source().contains(reference),
            "{name}: {}",
            robot.source()
        );
        assert!(!entry.description.is_empty());
        let (position, rows) = zero_pose(name);
        assert_zero_pose(&robot, position, rows);
        assert_eq!(builtin_robot(&name.to_uppercase()).unwrap().name(), name);
        for j in robot.joints() {
            assert!(j.limits.lower < j.limits.upper, "{name} {}", j.name);
            assert!(j.limits.lower.is_finite() && j.limits.upper.is_finite());
        }
    }
    assert!(builtin_robot("nonesuch").is_none());
}

fn assert_zero_pose(robot: &Robot, position: [f64; 3], rows: [[f64; 3]; 3]) {
    let t = forward_kinematics(robot, &vec![0.0; robot.dof()]);
    let (dp, dr) = pose_difference(
        &t,
        &IsometryMatrix3::from_parts(
            Translation3::from(Vector3::from(position)),
            Rotation3::from_matrix_unchecked(nalgebra::Matrix3::from_row_slice(
                rows.as_flattened(),
            )),
        ),
    );
    assert!(dp < 1e-15 && dr < 1e-15, "{}: {t:?}", robot.name());
}

const IDENTITY: [[f64; 3]; 3] = [[1.0, 0.0, 0.0], [0.0, 1.0, 0.0], [0.0, 0.0, 1.0]];
/// `Ry(90 deg)`: the ROS-Industrial `tool0` at zero, z along the base x axis.
const TOOL0_ON_X: [[f64; 3]; 3] = [[0.0, 0.0, 1.0], [0.0, 1.0, 0.0], [-1.0, 0.0, 0.0]];

/// The tool pose at q = 0 of the built-in `name`, from each arm's own source.
fn zero_pose(name: &str) -> ([f64; 3], [[f64; 3]; 3]) {
    // UR's DH: x = a2 + a3, y = -(d4 + d6), z = d1 - d5, tool z axis along -y.
    let ur_r = [[1.0, 0.0, 0.0], [0.0, 0.0, -1.0], [0.0, 1.0, 0.0]];
    match name {
        // The paper's position expressions at zero: p = (a2, 0, d4); no rotation.
        "rs06l" => ([0.650, 0.0, 0.900], IDENTITY),
        "ur5" => ([-0.81725, -0.19145, 0.089159 - 0.09465], ur_r),
        "ur5e" => ([-0.8172, -0.2329, 0.1625 - 0.0997], ur_r),
        // Franka: flange at (a7, 0, d1 + d3 + d5 - d_flange), pointing down.
        "panda" => (
            [0.088, 0.0, 0.333 + 0.316 + 0.384 - 0.107],
            [[1.0, 0.0, 0.0], [0.0, -1.0, 0.0], [0.0, 0.0, -1.0]],
        ),
        // Corke's toolbox: fkine(qz) = transl(0.4521, -0.15005, 0.4318), no rotation.
        "puma560" => ([0.4318 + 0.0203, -0.15005, 0.4318], IDENTITY),
        // KR 6 R900 sixx: flange 25 + 455 + 420 + 80 mm out, 400 + 35 mm up.
        "kr6r900" => ([0.980, 0.0, 0.435], TOOL0_ON_X),
        // IRB 120: flange 302 + 72 mm out, 290 + 270 + 70 mm up.
        "irb120" => ([0.374, 0.0, 0.630], TOOL0_ON_X),
        other => panic!("no known zero pose for {other}"),
    }
}

#[test]
fn known_poses_at_zero() {
    for robot in [
        rs06l(),
        ur5(),
        ur5e(),
        panda(),
        puma560(),
        kr6r900(),
        irb120(),
    ] {
        let (position, rows) = zero_pose(robot.name());
        assert_zero_pose(&robot, position, rows);
    }
}

/// For a spherical wrist, the wrist centre (joint 5's origin) lies on the axes of joints 4,
/// 5 and 6 at every configuration, and the tool stays at the flange distance from it.
#[test]
fn spherical_wrists_meet_in_one_point() {
    let mut rng = StdRng::seed_from_u64(4);
    for (robot, flange) in [(puma560(), 0.0), (kr6r900(), 0.080), (irb120(), 0.072)] {
        for _ in 0..100 {
            let q = random_q(&robot, &mut rng);
            let f = chain_frames(&robot, &q);
            let w = f.joint_origin[4];
            for i in 3..6 {
                let off_axis = (w - f.joint_origin[i]).cross(&f.axis[i]).norm();
                assert!(
                    off_axis < 1e-14,
                    "{} axis {}: {off_axis:e}",
                    robot.name(),
                    i + 1
                );
            }
            let d = (f.tool_position() - w).norm();
            assert!((d - flange).abs() < 1e-14, "{}: {d}", robot.name());
        }
    }
}

#[test]
fn a_chain_longer_than_max_joints_is_refused_with_the_count() {
    use geotraj::robot::dh::{robot_from_dh, DhConvention, DhRow};
    use geotraj::robot::{JointKind, JointLimits};
    use geotraj::{RobotError, MAX_JOINTS};
    let rows: Vec<DhRow> = (0..=MAX_JOINTS)
        .map(|i| DhRow {
            name: format!("j{i}"),
            kind: JointKind::Revolute,
            alpha: 0.3,
            a: 0.1,
            d: 0.0,
            theta_offset: 0.0,
            limits: JointLimits::position(-1.0, 1.0),
        })
        .collect();
    let err = robot_from_dh(
        "long",
        "",
        DhConvention::Standard,
        &rows,
        Default::default(),
    )
    .unwrap_err();
    assert_eq!(
        err,
        RobotError::TooManyJoints {
            count: MAX_JOINTS + 1,
            max: MAX_JOINTS
        }
    );
    let longest = robot_from_dh(
        "ok",
        "",
        DhConvention::Standard,
        &rows[..MAX_JOINTS],
        Default::default(),
    )
    .unwrap();
    assert_eq!(longest.dof(), MAX_JOINTS);
    assert_eq!(
        longest.joints()[MAX_JOINTS - 1].name,
        format!("j{}", MAX_JOINTS - 1)
    );
}
