//! Robots built into the library, each with the source of its numbers.

use super::dh::{robot_from_dh, DhConvention, DhRow};
use super::{Joint, JointKind, JointLimits, Robot, RobotSpec};
use nalgebra::{IsometryMatrix3, Rotation3, Translation3, Unit, Vector3};
use std::f64::consts::{FRAC_PI_2, PI};

const DEG: f64 = PI / 180.0;

/// A built-in robot: its name, a one-line description and a constructor.
pub struct BuiltinRobot {
    /// Name used on the command line (`--robot rs06l`).
    pub name: &'static str,
    /// What it is.
    pub description: &'static str,
    /// Builds the model.
    pub build: fn() -> Robot,
}

impl BuiltinRobot {
    /// Number of joints of the model.
    pub fn joint_count(&self) -> usize {
        (self.build)().dof()
    }

    /// Where the model's numbers come from (the robot's `source`).
    pub fn source(&self) -> String {
        (self.build)().source().to_string()
    }
}

/// Every built-in robot.
pub const BUILTIN_ROBOTS: &[BuiltinRobot] = &[
    BuiltinRobot {
        name: "rs06l",
        description: "Kawasaki RS06L, 6R, spherical wrist (the paper's Table 1)",
        build: rs06l,
    },
    BuiltinRobot {
        name: "puma560",
        description: "Unimation PUMA 560, 6R, spherical wrist (Corke's Robotics Toolbox model)",
        build: puma560,
    },
    BuiltinRobot {
        name: "ur5",
        description: "Universal Robots UR5 (CB3), 6R, offset wrist (UR's DH parameters)",
        build: ur5,
    },
    BuiltinRobot {
        name: "ur5e",
        description: "Universal Robots UR5e, 6R, offset wrist (UR's DH parameters)",
        build: ur5e,
    },
    BuiltinRobot {
        name: "kr6r900",
        description: "KUKA KR 6 R900 sixx (KR AGILUS), 6R, spherical wrist",
        build: kr6r900,
    },
    BuiltinRobot {
        name: "irb120",
        description: "ABB IRB 120-3/0.58, 6R, spherical wrist",
        build: irb120,
    },
    BuiltinRobot {
        name: "panda",
        description: "Franka Emika Panda, 7R, to the flange (Franka's modified DH)",
        build: panda,
    },
];

/// The built-in robot called `name`, if any.
pub fn builtin_robot(name: &str) -> Option<Robot> {
    BUILTIN_ROBOTS
        .iter()
        .find(|r| r.name.eq_ignore_ascii_case(name))
        .map(|r| (r.build)())
}

/// The paper's Kawasaki RS06L (Table 1), modified DH, a2 = 0.650 m, d4 = 0.900 m.
///
/// The printed last twist `alpha_5 = +90 deg` does not reproduce the paper's Table 2
/// orientation; `alpha_5 = -90 deg` (the usual spherical wrist) does, so it is used here
/// (see `docs/paper-errata.md`). The paper gives no joint limits, and its DH zero differs
/// from the controller's, so the datasheet ranges cannot be applied without an offset that the
/// paper does not give: every joint is limited to [-pi, pi] here.
pub fn rs06l() -> Robot {
    let table = [
        // (alpha_{i-1} deg, a_{i-1} m, d_i m)
        (0.0, 0.0, 0.0),
        (90.0, 0.0, 0.0),
        (0.0, 0.650, 0.0),
        (-90.0, 0.0, 0.900),
        (90.0, 0.0, 0.0),
        (-90.0, 0.0, 0.0),
    ];
    let rows: Vec<DhRow> = table
        .iter()
        .enumerate()
        .map(|(i, &(alpha, a, d))| DhRow {
            name: format!("JT{}", i + 1),
            kind: JointKind::Revolute,
            alpha: alpha * DEG,
            a,
            d,
            theta_offset: 0.0,
            limits: JointLimits::position(-PI, PI),
        })
        .collect();
    robot_from_dh(
        "rs06l",
        "Kawasaki RS06L as modelled in the paper (Table 1: modified DH, a2 = 650 mm, \
         d4 = 900 mm), with alpha_5 = -90 deg per docs/paper-errata.md; limits [-pi, pi] \
         (none published for the paper's DH zero)",
        DhConvention::Modified,
        &rows,
        IsometryMatrix3::identity(),
    )
    .expect("the built-in RS06L table is valid")
}

/// A revolute DH row; limits in degrees, speed in degrees per second, effort in N m.
#[allow(clippy::too_many_arguments)]
fn revolute_row(
    name: &str,
    alpha: f64,
    a: f64,
    d: f64,
    lower_deg: f64,
    upper_deg: f64,
    velocity_deg: Option<f64>,
    effort: Option<f64>,
) -> DhRow {
    DhRow {
        name: name.to_string(),
        kind: JointKind::Revolute,
        alpha,
        a,
        d,
        theta_offset: 0.0,
        limits: JointLimits {
            lower: lower_deg * DEG,
            upper: upper_deg * DEG,
            velocity: velocity_deg.map(|v| v * DEG),
            effort,
            acceleration: None,
            jerk: None,
        },
    }
}

/// Unimation PUMA 560, standard DH, as in Corke's Robotics Toolbox for MATLAB
/// (`models/mdl_puma560.m`, after Corke and Armstrong-Helouvry, "A search for consensus among
/// model parameters reported for the PUMA 560 robot", ICRA 1994): `a2 = 0.4318`,
/// `d3 = 0.15005`, `a3 = 0.0203`, `d4 = 0.4318` m, twists `90, 0, -90, 90, -90, 0` deg; joint
/// limits (Wang and Chen, IEEE Trans. RA 7(4), 1991) `[-160, 160], [-45, 225], [-225, 45],
/// [-110, 170], [-100, 100], [-266, 266]` deg. The base frame is at the shoulder (`d1 = 0`,
/// the toolbox's MATLAB model; its Python model adds a 26.45 in pedestal). The model gives no
/// speed or torque limits. At `q = 0` the wrist centre (and tool frame) is at
/// `(0.4521, -0.15005, 0.4318)` m with the base orientation.
pub fn puma560() -> Robot {
    let rows = [
        revolute_row("j1", FRAC_PI_2, 0.0, 0.0, -160.0, 160.0, None, None),
        revolute_row("j2", 0.0, 0.4318, 0.0, -45.0, 225.0, None, None),
        revolute_row("j3", -FRAC_PI_2, 0.0203, 0.15005, -225.0, 45.0, None, None),
        revolute_row("j4", FRAC_PI_2, 0.0, 0.4318, -110.0, 170.0, None, None),
        revolute_row("j5", -FRAC_PI_2, 0.0, 0.0, -100.0, 100.0, None, None),
        revolute_row("j6", 0.0, 0.0, 0.0, -266.0, 266.0, None, None),
    ];
    robot_from_dh(
        "puma560",
        "Unimation PUMA 560: standard DH and joint limits of Corke's Robotics Toolbox \
         (mdl_puma560: Corke & Armstrong-Helouvry, ICRA 1994; limits from Wang & Chen, IEEE \
         T-RA 1991); base frame at the shoulder (d1 = 0); no speed or torque limits published \
         in that model",
        DhConvention::Standard,
        &rows,
        IsometryMatrix3::identity(),
    )
    .expect("the built-in PUMA 560 table is valid")
}

/// A UR arm from UR's standard-DH table ("DH Parameters for calculations of kinematics and
/// dynamics", Universal Robots support article): `[d1, a2, a3, d4, d5, d6]`, twists
/// `90, 0, 0, 90, -90, 0` deg. Limits +-360 deg on every joint and 180 deg/s on every joint
/// (UR user manuals, as encoded in UR's `Universal_Robots_ROS2_Description`
/// `config/<model>/joint_limits.yaml`, which also lists the torques 150, 150, 150, 28, 28,
/// 28 N m from UR's "Max. joint torques" article).
fn ur_arm(name: &str, source: &str, [d1, a2, a3, d4, d5, d6]: [f64; 6]) -> Robot {
    let v = Some(180.0);
    let rows = [
        revolute_row(
            "shoulder_pan",
            FRAC_PI_2,
            0.0,
            d1,
            -360.0,
            360.0,
            v,
            Some(150.0),
        ),
        revolute_row("shoulder_lift", 0.0, a2, 0.0, -360.0, 360.0, v, Some(150.0)),
        revolute_row("elbow", 0.0, a3, 0.0, -360.0, 360.0, v, Some(150.0)),
        revolute_row("wrist_1", FRAC_PI_2, 0.0, d4, -360.0, 360.0, v, Some(28.0)),
        revolute_row("wrist_2", -FRAC_PI_2, 0.0, d5, -360.0, 360.0, v, Some(28.0)),
        revolute_row("wrist_3", 0.0, 0.0, d6, -360.0, 360.0, v, Some(28.0)),
    ];
    robot_from_dh(
        name,
        source,
        DhConvention::Standard,
        &rows,
        IsometryMatrix3::identity(),
    )
    .expect("the built-in UR table is valid")
}

/// Universal Robots UR5 (CB3 series), standard DH from UR's published table:
/// `d1 = 0.089159`, `a2 = -0.425`, `a3 = -0.39225`, `d4 = 0.10915`, `d5 = 0.09465`,
/// `d6 = 0.0823` m. The tool frame is UR's DH frame 6 (the flange); at `q = 0` it is at
/// `(-0.81725, -0.19145, -0.005491)` m. Limits +-360 deg, 180 deg/s on every joint, torques
/// 150/150/150/28/28/28 N m (the physical elbow range is +-360 deg; ROS descriptions halve it
/// to +-180 deg for planning, which is not done here).
pub fn ur5() -> Robot {
    ur_arm(
        "ur5",
        "Universal Robots UR5 (CB3): standard DH from UR's article 'DH Parameters for \
         calculations of kinematics and dynamics'; +-360 deg and 180 deg/s on every joint, \
         torques 150/150/150/28/28/28 N m (UR manual and 'Max. joint torques', via UR's \
         ROS 2 description joint_limits.yaml)",
        [0.089159, -0.425, -0.39225, 0.10915, 0.09465, 0.0823],
    )
}

/// Universal Robots UR5e, standard DH from UR's published table: `d1 = 0.1625`,
/// `a2 = -0.425`, `a3 = -0.3922`, `d4 = 0.1333`, `d5 = 0.0997`, `d6 = 0.0996` m; at `q = 0`
/// the flange is at `(-0.8172, -0.2329, 0.0628)` m. Limits +-360 deg, 180 deg/s on
/// every joint, torques 150/150/150/28/28/28 N m.
pub fn ur5e() -> Robot {
    ur_arm(
        "ur5e",
        "Universal Robots UR5e: standard DH from UR's article 'DH Parameters for calculations \
         of kinematics and dynamics'; +-360 deg and 180 deg/s on every joint, torques \
         150/150/150/28/28/28 N m (UR5e user manual and 'Max. joint torques', via UR's ROS 2 \
         description joint_limits.yaml)",
        [0.1625, -0.425, -0.3922, 0.1333, 0.0997, 0.0996],
    )
}

/// A revolute joint in URDF form: origin translation `xyz` (m, no rotation) in the parent link
/// frame, unit `axis`, limits in degrees and degrees per second.
fn urdf_style_joint(
    name: &str,
    xyz: [f64; 3],
    axis: [f64; 3],
    lower_deg: f64,
    upper_deg: f64,
    velocity_deg: f64,
) -> Joint {
    Joint {
        name: name.to_string(),
        kind: JointKind::Revolute,
        origin: IsometryMatrix3::from_parts(
            Translation3::new(xyz[0], xyz[1], xyz[2]),
            Rotation3::identity(),
        ),
        axis: Unit::new_normalize(Vector3::from(axis)),
        limits: JointLimits {
            lower: lower_deg * DEG,
            upper: upper_deg * DEG,
            velocity: Some(velocity_deg * DEG),
            effort: None,
            acceleration: None,
            jerk: None,
        },
    }
}

/// The ROS-Industrial `tool0` convention: the flange frame turned by +90 deg about y, so that
/// its z axis points out of the flange (along the link-6 x axis at `q = 0`).
fn tool0_on_x_flange() -> IsometryMatrix3<f64> {
    IsometryMatrix3::from_parts(
        Translation3::identity(),
        Rotation3::from_axis_angle(&Vector3::y_axis(), FRAC_PI_2),
    )
}

fn robot_from_joints(name: &str, source: &str, joints: Vec<Joint>) -> Robot {
    Robot::new(RobotSpec {
        name: name.to_string(),
        source: source.to_string(),
        base: IsometryMatrix3::identity(),
        joints,
        links: Vec::new(),
        tool: tool0_on_x_flange(),
    })
    .expect("the built-in joint list is valid")
}

/// KUKA KR 6 R900 sixx (KR AGILUS), in KUKA's joint conventions (zero with the upper arm
/// horizontal, A1 positive clockwise seen from above): the kinematics of ROS-Industrial's
/// `kuka_kr6_support/urdf/kr6r900sixx_macro.xacro`, whose dimensions are the datasheet's:
/// A1 axis 0.400 m above the base, A2 offset 0.025 m, upper arm 0.455 m, A3-A4 offset
/// 0.035 m, forearm 0.420 m, flange 0.080 m after A5. Axes: A1 `-z`, A2 `y`, A3 `y`, A4 `-x`,
/// A5 `y`, A6 `-x`. Ranges `+-170, [-190, 45], [-120, 156], +-185, +-120, +-350` deg, speeds
/// `360, 300, 360, 381, 388, 615` deg/s (the same file). The tool frame is ROS-Industrial's
/// `tool0` (= KUKA `$FLANGE`, z out of the flange); at `q = 0` it is at `(0.980, 0, 0.435)` m.
pub fn kr6r900() -> Robot {
    let x = [1.0, 0.0, 0.0];
    let y = [0.0, 1.0, 0.0];
    let joints = vec![
        urdf_style_joint(
            "a1",
            [0.0, 0.0, 0.400],
            [0.0, 0.0, -1.0],
            -170.0,
            170.0,
            360.0,
        ),
        urdf_style_joint("a2", [0.025, 0.0, 0.0], y, -190.0, 45.0, 300.0),
        urdf_style_joint("a3", [0.455, 0.0, 0.0], y, -120.0, 156.0, 360.0),
        urdf_style_joint(
            "a4",
            [0.0, 0.0, 0.035],
            x.map(|v: f64| -v),
            -185.0,
            185.0,
            381.0,
        ),
        urdf_style_joint("a5", [0.420, 0.0, 0.0], y, -120.0, 120.0, 388.0),
        urdf_style_joint(
            "a6",
            [0.080, 0.0, 0.0],
            x.map(|v: f64| -v),
            -350.0,
            350.0,
            615.0,
        ),
    ];
    robot_from_joints(
        "kr6r900",
        "KUKA KR 6 R900 sixx: kinematics, ranges and speeds of ROS-Industrial \
         kuka_kr6_support kr6r900sixx_macro.xacro (KUKA datasheet dimensions 400/25/455/35/\
         420/80 mm, KUKA joint signs and zero); tool frame = tool0 ($FLANGE); no torque \
         limits published there",
        joints,
    )
}

/// ABB IRB 120-3/0.58, in ABB's joint conventions: the kinematics of ROS-Industrial's
/// `abb_irb120_support/urdf/irb120_3_58_macro.xacro`, whose dimensions are the product
/// specification's: axis 2 0.290 m above the base, upper arm 0.270 m, elbow offset 0.070 m,
/// forearm 0.302 m, flange 0.072 m after axis 5. Axes: 1 `z`, 2 `y`, 3 `y`, 4 `x`, 5 `y`,
/// 6 `x`. Ranges `+-165, +-110, [-110, 70], +-160, +-120, +-400` deg, speeds
/// `250, 250, 250, 320, 320, 420` deg/s (the same file; the ABB product specification itself
/// was not consulted). The tool frame is ROS-Industrial's `tool0` (z out of the flange); at
/// `q = 0` it is at `(0.374, 0, 0.630)` m.
pub fn irb120() -> Robot {
    let x = [1.0, 0.0, 0.0];
    let y = [0.0, 1.0, 0.0];
    let joints = vec![
        urdf_style_joint("joint_1", [0.0; 3], [0.0, 0.0, 1.0], -165.0, 165.0, 250.0),
        urdf_style_joint("joint_2", [0.0, 0.0, 0.290], y, -110.0, 110.0, 250.0),
        urdf_style_joint("joint_3", [0.0, 0.0, 0.270], y, -110.0, 70.0, 250.0),
        urdf_style_joint("joint_4", [0.0, 0.0, 0.070], x, -160.0, 160.0, 320.0),
        urdf_style_joint("joint_5", [0.302, 0.0, 0.0], y, -120.0, 120.0, 320.0),
        urdf_style_joint("joint_6", [0.072, 0.0, 0.0], x, -400.0, 400.0, 420.0),
    ];
    robot_from_joints(
        "irb120",
        "ABB IRB 120-3/0.58: kinematics, ranges and speeds of ROS-Industrial abb_irb120_support \
         irb120_3_58_macro.xacro (product-specification dimensions 290/270/70/302/72 mm); the \
         ABB product specification itself was not checked; tool frame = tool0; no torque \
         limits published there",
        joints,
    )
}

/// Franka Emika Panda to the flange: Franka's modified (Craig) DH table ("Robot and
/// interface specifications", Franka Control Interface documentation): `d1 = 0.333`,
/// `d3 = 0.316`, `a4 = 0.0825`, `a5 = -0.0825`, `d5 = 0.384`, `a7 = 0.088` m, twists
/// `0, -90, 90, 90, -90, 90, 90` deg, flange `d = 0.107` m. Limits from the same page
/// ("Limits for Panda"): positions `+-2.8973, +-1.7628, +-2.8973, [-3.0718, -0.0698],
/// +-2.8973, [-0.0175, 3.7525], +-2.8973` rad, speeds `2.175` (joints 1-4) and `2.61`
/// (5-7) rad/s, torques 87 and 12 N m. At `q = 0` the flange is at `(0.088, 0, 0.926)` m with
/// rotation `diag(1, -1, -1)`. The tool frame is the flange (`panda_link8`), not the hand.
pub fn panda() -> Robot {
    let h = FRAC_PI_2;
    let table = [
        // (alpha_{i-1}, a_{i-1}, d_i, lower, upper, velocity, effort)
        (0.0, 0.0, 0.333, -2.8973, 2.8973, 2.175, 87.0),
        (-h, 0.0, 0.0, -1.7628, 1.7628, 2.175, 87.0),
        (h, 0.0, 0.316, -2.8973, 2.8973, 2.175, 87.0),
        (h, 0.0825, 0.0, -3.0718, -0.0698, 2.175, 87.0),
        (-h, -0.0825, 0.384, -2.8973, 2.8973, 2.61, 12.0),
        (h, 0.0, 0.0, -0.0175, 3.7525, 2.61, 12.0),
        (h, 0.088, 0.0, -2.8973, 2.8973, 2.61, 12.0),
    ];
    let rows: Vec<DhRow> = table
        .iter()
        .enumerate()
        .map(
            |(i, &(alpha, a, d, lower, upper, velocity, effort))| DhRow {
                name: format!("panda_joint{}", i + 1),
                kind: JointKind::Revolute,
                alpha,
                a,
                d,
                theta_offset: 0.0,
                limits: JointLimits {
                    lower,
                    upper,
                    velocity: Some(velocity),
                    effort: Some(effort),
                    acceleration: None,
                    jerk: None,
                },
            },
        )
        .collect();
    let flange =
        IsometryMatrix3::from_parts(Translation3::new(0.0, 0.0, 0.107), Rotation3::identity());
    robot_from_dh(
        "panda",
        "Franka Emika Panda to the flange: modified DH (flange d = 0.107 m), joint position, \
         speed and torque limits from Franka's FCI documentation 'Robot and interface \
         specifications' (Limits for Panda)",
        DhConvention::Modified,
        &rows,
        flange,
    )
    .expect("the built-in Panda table is valid")
}
