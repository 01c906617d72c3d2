//! URDF import: the four real URDFs of `tests/data/robots` against the FK table of its README
//! (Pinocchio 4.1.0), joint handling on small hand-written URDFs, inertia lumping against a
//! hand computation, and one test per error.

use geotraj::kinematics::forward_kinematics;
use geotraj::robot::urdf::{robot_from_urdf, urdf_leaves};
use geotraj::robot::{Inertial, JointKind};
use geotraj::{Robot, RobotError, UrdfError};
use nalgebra::{Matrix3, Vector3};

mod common;
use common::{load_urdf_between, urdf_text};

/// FK at q = 0 equals the README table (position and rotation) to 1e-9.
fn assert_fk_at_zero(robot: &Robot, position: [f64; 3], rows: [[f64; 3]; 3]) {
    let t = forward_kinematics(robot, &vec![0.0; robot.dof()]);
    let p = t.translation.vector;
    for i in 0..3 {
        assert!(
            (p[i] - position[i]).abs() < 1e-9,
            "{}: position {p:?} vs {position:?}",
            robot.name()
        );
        for j in 0..3 {
            let r = t.rotation.matrix()[(i, j)];
            assert!(
                (r - rows[i][j]).abs() < 1e-9,
                "{}: R[{i}][{j}] = {r} vs {}",
                robot.name(),
                rows[i][j]
            );
        }
    }
}

#[test]
fn panda_matches_the_readme() {
    let robot = load_urdf_between("panda.urdf", "panda_link0", "panda_link8");
    assert_eq!(robot.name(), "panda");
    assert_eq!(
        robot.joint_names(),
        (1..=7)
            .map(|i| format!("panda_joint{i}"))
            .collect::<Vec<_>>()
    );
    assert_fk_at_zero(
        &robot,
        [0.088, 0.0, 0.926],
        [[1.0, 0.0, 0.0], [0.0, -1.0, 0.0], [0.0, 0.0, -1.0]],
    );
    let j4 = &robot.joints()[3].limits;
    assert_eq!((j4.lower, j4.upper), (-3.0718, -0.0698));
    let j6 = &robot.joints()[5].limits;
    assert_eq!((j6.lower, j6.upper), (-0.0175, 3.7525));
    assert_eq!(robot.joints()[0].limits.velocity, Some(2.175));
    assert_eq!(robot.joints()[0].limits.effort, Some(87.0));
    assert_eq!(robot.joints()[6].limits.velocity, Some(2.61));
    assert_eq!(robot.joints()[6].limits.effort, Some(12.0));
    assert!(robot.source().contains("panda_link0 -> panda_link8"));
    let names: Vec<&str> = robot.links().iter().map(|l| l.name.as_str()).collect();
    assert_eq!(names[0], "panda_link0");
    assert_eq!(names[7], "panda_link7");
}

#[test]
#[allow(clippy::approx_constant)] // the file's own rounded pi, on purpose
fn ur5_matches_the_readme() {
    let robot = load_urdf_between("ur5.urdf", "world", "tool0");
    assert_eq!(
        robot.joint_names(),
        [
            "shoulder_pan_joint",
            "shoulder_lift_joint",
            "elbow_joint",
            "wrist_1_joint",
            "wrist_2_joint",
            "wrist_3_joint"
        ]
    );
    assert_fk_at_zero(
        &robot,
        [0.81725, 0.19145, -0.005491],
        [[-1.0, 0.0, 0.0], [0.0, 0.0, 1.0], [0.0, 1.0, 0.0]],
    );
    let elbow = &robot.joints()[2].limits;
    assert_eq!((elbow.lower, elbow.upper), (-3.14159265359, 3.14159265359));
    assert_eq!(robot.joints()[0].limits.upper, 6.28318530718);
    assert_eq!(robot.joints()[5].limits.velocity, Some(3.2));
    // `world` has no inertial, and it is the fixed base anyway.
    assert!(robot.links()[0].inertial.is_none());
}

#[test]
fn kuka_iiwa_matches_the_readme() {
    let text = urdf_text("kuka_iiwa.urdf");
    // lbr_iiwa_link_7 is the only leaf: both defaults work.
    assert_eq!(urdf_leaves(&text, None).unwrap(), ["lbr_iiwa_link_7"]);
    let robot = robot_from_urdf(&text, None, None).unwrap();
    assert_eq!(
        robot.joint_names(),
        (1..=7)
            .map(|i| format!("lbr_iiwa_joint_{i}"))
            .collect::<Vec<_>>()
    );
    assert_fk_at_zero(
        &robot,
        [0.0, 0.0, 1.261],
        [[1.0, 0.0, 0.0], [0.0, 1.0, 0.0], [0.0, 0.0, 1.0]],
    );
    assert_eq!(robot.joints()[6].limits.lower, -3.05432619099);
    assert_eq!(robot.joints()[0].limits.effort, Some(300.0));
    // The base link's inertial (mass 0 with a nonzero tensor) is not used.
    assert!(robot.links()[0].inertial.is_none());
    let l7 = robot.links()[7].inertial.unwrap();
    assert_eq!(l7.mass, 0.3);
    assert!((l7.center_of_mass - Vector3::new(0.0, 0.0, 0.02)).norm() < 1e-15);
}

#[test]
fn kuka_kr16_matches_the_readme() {
    let robot = load_urdf_between("kuka_kr16_2.urdf", "base_link", "tool0");
    assert_eq!(
        robot.joint_names(),
        ["joint_a1", "joint_a2", "joint_a3", "joint_a4", "joint_a5", "joint_a6"]
    );
    assert_fk_at_zero(
        &robot,
        [1.768, 0.0, 0.640],
        [[0.0, 0.0, 1.0], [0.0, 1.0, 0.0], [-1.0, 0.0, 0.0]],
    );
    // Negative axes are kept as written.
    assert_eq!(
        robot.joints()[0].axis.into_inner(),
        Vector3::new(0.0, 0.0, -1.0)
    );
    assert_eq!(
        robot.joints()[3].axis.into_inner(),
        Vector3::new(-1.0, 0.0, 0.0)
    );
    // effort="0" means "not given".
    assert_eq!(robot.joints()[0].limits.effort, None);
    assert_eq!(robot.joints()[1].limits.lower, -2.70526034059);
    assert_eq!(robot.joints()[1].limits.upper, 0.610865238198);
    assert_eq!(robot.joints()[5].limits.velocity, Some(10.7337748998));
}

#[test]
fn several_leaves_without_a_tip_is_an_error_listing_them() {
    let text = urdf_text("panda.urdf");
    let err = robot_from_urdf(&text, None, None).unwrap_err();
    let RobotError::Urdf(UrdfError::AmbiguousTip { base, leaves }) = err else {
        panic!("{err:?}");
    };
    assert_eq!(base, "panda_link0");
    assert_eq!(
        leaves,
        ["panda_hand_tcp", "panda_leftfinger", "panda_rightfinger"]
    );
}

#[test]
fn panda_hand_and_fingers_are_lumped_into_link7() {
    let robot = load_urdf_between("panda.urdf", "panda_link0", "panda_link8");
    let l7 = robot.links()[7].inertial.unwrap();
    // link7 + hand + two fingers (link8 and hand_tcp are massless markers).
    let expected = 0.735522 + 0.73 + 0.015 + 0.015;
    assert!((l7.mass - expected).abs() < 1e-12, "{}", l7.mass);
    // Hand COM in link7: (0, 0, 0.107) + Rz(-45 deg) (-0.01, 0, 0.03); fingers at z = 0.107 +
    // 0.0584 (finger joints locked at 0).
    let s = std::f64::consts::FRAC_1_SQRT_2;
    let hand = Vector3::new(-0.01 * s, 0.01 * s, 0.137);
    let finger = Vector3::new(0.0, 0.0, 0.107 + 0.0584);
    let link7 = Vector3::new(1.0517e-02, -4.252e-03, 6.1597e-02);
    let com = (link7 * 0.735522 + hand * 0.73 + finger * 0.03) / expected;
    assert!((l7.center_of_mass - com).norm() < 1e-15);
    // The tip is the flange: panda_link8 = link7 frame + 0.107 m along z.
    assert_eq!(
        robot.tool().translation.vector,
        Vector3::new(0.0, 0.0, 0.107)
    );
}

/// A minimal URDF: links `names` (with optional inertial XML) and joints given as XML.
fn urdf(links: &[(&str, &str)], joints: &str) -> String {
    let mut s = String::from("<?xml version=\"1.0\"?>\n<robot name=\"test\">\n");
    for (name, inner) in links {
        s += &format!("  <link name=\"{name}\">{inner}</link>\n");
    }
    s += joints;
    s += "</robot>\n";
    s
}

fn inertial(mass: f64, xyz: &str, rpy: &str, i: [f64; 6]) -> String {
    format!(
        "<inertial><origin xyz=\"{xyz}\" rpy=\"{rpy}\"/><mass value=\"{mass}\"/>\
         <inertia ixx=\"{}\" ixy=\"{}\" ixz=\"{}\" iyy=\"{}\" iyz=\"{}\" izz=\"{}\"/></inertial>",
        i[0], i[1], i[2], i[3], i[4], i[5]
    )
}

fn joint(name: &str, kind: &str, parent: &str, child: &str, extra: &str) -> String {
    format!(
        "  <joint name=\"{name}\" type=\"{kind}\"><parent link=\"{parent}\"/>\
         <child link=\"{child}\"/>{extra}</joint>\n"
    )
}

const LIMIT: &str = "<limit lower=\"-1\" upper=\"2\" effort=\"10\" velocity=\"3\"/>";

#[test]
fn continuous_prismatic_and_fixed_joints() {
    let joints = [
        joint(
            "c",
            "continuous",
            "base",
            "l1",
            "<origin xyz=\"0 0 1\"/><axis xyz=\"0 0 2\"/>",
        ),
        joint(
            "f",
            "fixed",
            "l1",
            "l2",
            "<origin xyz=\"0.5 0 0\" rpy=\"0 0 1.5707963267948966\"/>",
        ),
        joint(
            "p",
            "prismatic",
            "l2",
            "l3",
            &format!("<origin xyz=\"0 0.25 0\"/><axis xyz=\"1 0 0\"/>{LIMIT}"),
        ),
        joint("t", "fixed", "l3", "tool", "<origin xyz=\"0 0 0.1\"/>"),
    ]
    .concat();
    let text = urdf(
        &[
            ("base", ""),
            ("l1", ""),
            ("l2", ""),
            ("l3", ""),
            ("tool", ""),
        ],
        &joints,
    );
    let robot = robot_from_urdf(&text, None, None).unwrap();
    assert_eq!(robot.joint_names(), ["c", "p"]);
    let c = &robot.joints()[0];
    assert_eq!(c.kind, JointKind::Revolute);
    assert_eq!(
        (c.limits.lower, c.limits.upper),
        (f64::NEG_INFINITY, f64::INFINITY)
    );
    assert_eq!((c.limits.velocity, c.limits.effort), (None, None));
    assert_eq!(
        c.axis.into_inner(),
        Vector3::new(0.0, 0.0, 1.0),
        "normalized"
    );
    let p = &robot.joints()[1];
    assert_eq!(p.kind, JointKind::Prismatic);
    assert_eq!(
        (
            p.limits.lower,
            p.limits.upper,
            p.limits.velocity,
            p.limits.effort
        ),
        (-1.0, 2.0, Some(3.0), Some(10.0))
    );
    // The fixed joint is merged into the prismatic joint's origin: Trans(0.5,0,0) Rz(90)
    // Trans(0,0.25,0) = translation (0.25, 0, 0)... composed: (0.5 - 0.25, 0, 0).
    let o = p.origin.translation.vector;
    assert!((o - Vector3::new(0.25, 0.0, 0.0)).norm() < 1e-15, "{o:?}");
    assert_eq!(robot.tool().translation.vector, Vector3::new(0.0, 0.0, 0.1));
    // FK by hand: q = (pi/2, 0.3). After c: Rz(pi/2) at z = 1; l2 at (0, 0.5, 1) turned by
    // another 90 deg (total 180 deg about z); l3 origin at l2 + Rz(180)(0, 0.25, 0) =
    // (0, 0.25, 1); slide 0.3 along l3's x = world -x; tool 0.1 up.
    let t = forward_kinematics(&robot, &[std::f64::consts::FRAC_PI_2, 0.3]);
    let expected = Vector3::new(-0.3, 0.25, 1.1);
    assert!((t.translation.vector - expected).norm() < 1e-15, "{t:?}");
}

/// Two links joined by a fixed joint give the same model as one link with the combined
/// inertial, computed by hand.
#[test]
fn a_fixed_joint_lumps_inertia_like_one_combined_link() {
    let a = [0.02, 0.001, -0.002, 0.03, 0.003, 0.025];
    let b = [0.004, 0.0, 0.0, 0.005, 0.0, 0.006];
    let joints = [
        joint(
            "j",
            "revolute",
            "base",
            "la",
            &format!("<axis xyz=\"0 0 1\"/>{LIMIT}"),
        ),
        joint(
            "fix",
            "fixed",
            "la",
            "lb",
            "<origin xyz=\"0.3 0 0.1\" rpy=\"0 0 1.5707963267948966\"/>",
        ),
    ]
    .concat();
    let text = urdf(
        &[
            ("base", ""),
            ("la", &inertial(2.0, "0.1 0 0", "0 0 0", a)),
            ("lb", &inertial(1.0, "0 0.2 0", "0 0 0", b)),
        ],
        &joints,
    );
    let robot = robot_from_urdf(&text, None, None).unwrap();
    assert_eq!(robot.dof(), 1);
    let got = robot.links()[1].inertial.unwrap();
    // By hand: lb's COM in la: (0.3, 0, 0.1) + Rz(90)(0, 0.2, 0) = (0.1, 0, 0.1); its tensor
    // turned by Rz(90) swaps ixx and iyy: diag(0.005, 0.004, 0.006).
    let (ma, mb) = (2.0, 1.0);
    let ca = Vector3::new(0.1, 0.0, 0.0);
    let cb = Vector3::new(0.1, 0.0, 0.1);
    let m = ma + mb;
    let c = (ca * ma + cb * mb) / m; // (0.1, 0, 1/30)
    let ia = Matrix3::new(a[0], a[1], a[2], a[1], a[3], a[4], a[2], a[4], a[5]);
    let ib = Matrix3::from_diagonal(&Vector3::new(0.005, 0.004, 0.006));
    let shift = |mass: f64, d: Vector3<f64>| {
        (Matrix3::identity() * d.norm_squared() - d * d.transpose()) * mass
    };
    let expected = Inertial {
        mass: m,
        center_of_mass: c,
        inertia: ia + shift(ma, ca - c) + ib + shift(mb, cb - c),
    };
    assert_eq!(got.mass, expected.mass);
    assert!((got.center_of_mass - expected.center_of_mass).norm() < 1e-15);
    assert!(
        (got.inertia - expected.inertia).abs().max() < 1e-15,
        "{got:?}"
    );
    // The parallel-axis terms by hand: d_a = (0, 0, -1/30), d_b = (0, 0, 1/15): only the xx
    // and yy entries change, by 2/900 + 1/225 = 1/150.
    assert!((got.inertia[(0, 0)] - (0.02 + 0.005 + 1.0 / 150.0)).abs() < 1e-15);
    assert!((got.inertia[(2, 2)] - (0.025 + 0.006)).abs() < 1e-15);

    // The same as one link with the combined inertial written out.
    let i = expected.inertia;
    let one = urdf(
        &[
            ("base", ""),
            (
                "la",
                &inertial(
                    m,
                    &format!("{} {} {}", c.x, c.y, c.z),
                    "0 0 0",
                    [
                        i[(0, 0)],
                        i[(0, 1)],
                        i[(0, 2)],
                        i[(1, 1)],
                        i[(1, 2)],
                        i[(2, 2)],
                    ],
                ),
            ),
        ],
        &joint(
            "j",
            "revolute",
            "base",
            "la",
            &format!("<axis xyz=\"0 0 1\"/>{LIMIT}"),
        ),
    );
    let single = robot_from_urdf(&one, None, None).unwrap();
    let s = single.links()[1].inertial.unwrap();
    assert!((s.inertia - got.inertia).abs().max() < 1e-15);
    assert!((s.center_of_mass - got.center_of_mass).norm() < 1e-15);
}

/// A rotated inertial frame is turned into link axes: `R I R^T`.
#[test]
fn inertial_origin_rotation_is_applied() {
    let text = urdf(
        &[
            ("base", ""),
            (
                "l",
                &inertial(
                    1.5,
                    "0 0 0.2",
                    "1.5707963267948966 0 0",
                    [0.01, 0.0, 0.0, 0.02, 0.0, 0.03],
                ),
            ),
        ],
        &joint("j", "revolute", "base", "l", LIMIT),
    );
    let robot = robot_from_urdf(&text, None, None).unwrap();
    let got = robot.links()[1].inertial.unwrap();
    // Rx(90) swaps the y and z moments.
    let expected = Matrix3::from_diagonal(&Vector3::new(0.01, 0.03, 0.02));
    assert!(
        (got.inertia - expected).abs().max() < 1e-15,
        "{:?}",
        got.inertia
    );
    assert!((got.center_of_mass - Vector3::new(0.0, 0.0, 0.2)).norm() < 1e-15);
    // The default axis is x.
    assert_eq!(robot.joints()[0].axis.into_inner(), Vector3::x());
}

#[test]
fn a_link_without_inertial_keeps_none() {
    let text = urdf(
        &[("base", ""), ("l", "")],
        &joint("j", "revolute", "base", "l", LIMIT),
    );
    let robot = robot_from_urdf(&text, None, None).unwrap();
    assert!(robot.links()[1].inertial.is_none());
}

/// A mimic joint off the chain is locked at zero like any other; the chain still loads.
#[test]
fn mimic_joints_off_the_chain_are_fine() {
    let joints = [
        joint("j", "revolute", "base", "l", LIMIT),
        joint("f1", "prismatic", "l", "finger1", LIMIT),
        joint(
            "f2",
            "prismatic",
            "l",
            "finger2",
            &format!("{LIMIT}<mimic joint=\"f1\"/>"),
        ),
    ]
    .concat();
    let text = urdf(
        &[("base", ""), ("l", ""), ("finger1", ""), ("finger2", "")],
        &joints,
    );
    let robot = robot_from_urdf(&text, Some("base"), Some("l")).unwrap();
    assert_eq!(robot.joint_names(), ["j"]);
}

fn urdf_error(text: &str, base: Option<&str>, tip: Option<&str>) -> UrdfError {
    match robot_from_urdf(text, base, tip) {
        Err(RobotError::Urdf(e)) => e,
        other => panic!("expected a URDF error, got {other:?}"),
    }
}

#[test]
fn malformed_xml_is_reported_with_the_parser_message() {
    let e = urdf_error("<robot name=\"x\"><link name=\"a\"></robot>", None, None);
    let UrdfError::Xml(message) = &e else {
        panic!("{e:?}")
    };
    assert!(message.contains("link"), "{message}");
}

#[test]
fn a_root_element_other_than_robot_is_an_error() {
    let e = urdf_error("<model name=\"x\"/>", None, None);
    assert_eq!(e, UrdfError::NotRobot("model".into()));
}

#[test]
fn a_bad_number_is_an_error_naming_the_element() {
    let text = urdf(
        &[("base", ""), ("l", "")],
        &joint(
            "j",
            "revolute",
            "base",
            "l",
            "<origin xyz=\"0 0 abc\"/><limit/>",
        ),
    );
    let e = urdf_error(&text, None, None);
    assert!(
        matches!(&e, UrdfError::BadNumber { element, attribute: "xyz", .. }
            if element.contains("\"j\"")),
        "{e:?}"
    );
}

#[test]
fn a_joint_to_an_undefined_link_is_an_error() {
    let text = urdf(
        &[("base", "")],
        &joint("j", "revolute", "base", "ghost", LIMIT),
    );
    assert_eq!(
        urdf_error(&text, None, None),
        UrdfError::UndefinedLink {
            joint: "j".into(),
            link: "ghost".into()
        }
    );
}

#[test]
fn a_missing_tip_link_is_an_error_naming_it() {
    let text = urdf_text("ur5.urdf");
    assert_eq!(
        urdf_error(&text, Some("world"), Some("flange")),
        UrdfError::UnknownLink {
            role: "tip",
            link: "flange".into()
        }
    );
    assert_eq!(
        urdf_error(&text, Some("ground"), Some("tool0")),
        UrdfError::UnknownLink {
            role: "base",
            link: "ground".into()
        }
    );
}

#[test]
fn a_tip_not_below_the_base_is_an_error() {
    let text = urdf_text("panda.urdf");
    assert_eq!(
        urdf_error(&text, Some("panda_link3"), Some("panda_link1")),
        UrdfError::TipNotBelowBase {
            base: "panda_link3".into(),
            tip: "panda_link1".into()
        }
    );
}

#[test]
fn a_mimic_joint_on_the_chain_is_an_error_naming_it() {
    let text = urdf_text("panda.urdf");
    assert_eq!(
        urdf_error(&text, Some("panda_link0"), Some("panda_rightfinger")),
        UrdfError::MimicOnChain {
            joint: "panda_finger_joint2".into(),
            mimicked: "panda_finger_joint1".into()
        }
    );
}

#[test]
fn floating_and_planar_joints_on_the_chain_are_errors() {
    for kind in ["floating", "planar"] {
        let text = urdf(
            &[("base", ""), ("l", "")],
            &joint("j", kind, "base", "l", ""),
        );
        let e = urdf_error(&text, None, None);
        assert!(
            matches!(&e, UrdfError::UnsupportedJoint { joint, kind: k } if joint == "j" && *k == kind),
            "{e:?}"
        );
    }
    // Off the chain they are locked at zero.
    let joints = [
        joint("j", "revolute", "base", "l", LIMIT),
        joint("free", "floating", "base", "thing", ""),
    ]
    .concat();
    let text = urdf(&[("base", ""), ("l", ""), ("thing", "")], &joints);
    let robot = robot_from_urdf(&text, None, Some("l")).unwrap();
    let names: Vec<&str> = robot.joints().iter().map(|j| j.name.as_str()).collect();
    assert_eq!(names, ["j"]);
}

#[test]
fn an_unknown_joint_type_is_an_error() {
    let text = urdf(
        &[("base", ""), ("l", "")],
        &joint("j", "ball", "base", "l", ""),
    );
    assert_eq!(
        urdf_error(&text, None, None),
        UrdfError::UnknownJointType {
            joint: "j".into(),
            kind: "ball".into()
        }
    );
}

#[test]
fn a_zero_axis_is_an_error() {
    let text = urdf(
        &[("base", ""), ("l", "")],
        &joint(
            "j",
            "revolute",
            "base",
            "l",
            &format!("<axis xyz=\"0 0 0\"/>{LIMIT}"),
        ),
    );
    assert_eq!(
        urdf_error(&text, None, None),
        UrdfError::ZeroAxis { joint: "j".into() }
    );
}

#[test]
fn a_revolute_joint_without_limit_is_an_error() {
    let text = urdf(
        &[("base", ""), ("l", "")],
        &joint("j", "revolute", "base", "l", ""),
    );
    assert!(matches!(
        urdf_error(&text, None, None),
        UrdfError::MissingElement { child: "limit", .. }
    ));
}

#[test]
fn a_link_with_two_parents_is_an_error() {
    let joints = [
        joint("j1", "revolute", "base", "l", LIMIT),
        joint("j2", "revolute", "base", "l", LIMIT),
    ]
    .concat();
    let text = urdf(&[("base", ""), ("l", "")], &joints);
    assert_eq!(
        urdf_error(&text, None, None),
        UrdfError::SeveralParents {
            link: "l".into(),
            first: "j1".into(),
            second: "j2".into()
        }
    );
}

#[test]
fn two_roots_is_an_error() {
    let text = urdf(
        &[("base", ""), ("l", ""), ("stray", "")],
        &joint("j", "revolute", "base", "l", LIMIT),
    );
    assert_eq!(
        urdf_error(&text, None, None),
        UrdfError::NotATree {
            roots: vec!["base".into(), "stray".into()]
        }
    );
}

#[test]
fn duplicate_names_are_errors() {
    let text = urdf(&[("base", ""), ("base", "")], "");
    assert_eq!(
        urdf_error(&text, None, None),
        UrdfError::DuplicateLink("base".into())
    );
    let joints = [
        joint("j", "revolute", "base", "a", LIMIT),
        joint("j", "revolute", "a", "b", LIMIT),
    ]
    .concat();
    let text = urdf(&[("base", ""), ("a", ""), ("b", "")], &joints);
    assert_eq!(
        urdf_error(&text, None, None),
        UrdfError::DuplicateJoint("j".into())
    );
}

#[test]
fn zero_and_negative_masses_are_errors_naming_the_link() {
    for mass in [0.0, -1.0] {
        let text = urdf(
            &[
                ("base", ""),
                (
                    "arm",
                    &inertial(mass, "0 0 0", "0 0 0", [0.1, 0.0, 0.0, 0.1, 0.0, 0.1]),
                ),
            ],
            &joint("j", "revolute", "base", "arm", LIMIT),
        );
        assert_eq!(
            robot_from_urdf(&text, None, None).unwrap_err(),
            RobotError::BadMass {
                link: "arm".into(),
                mass
            }
        );
    }
    // A bad mass on a link lumped into a moving body is caught too, naming that link.
    let joints = [
        joint("j", "revolute", "base", "arm", LIMIT),
        joint("f", "fixed", "arm", "hand", ""),
    ]
    .concat();
    let text = urdf(
        &[
            ("base", ""),
            (
                "arm",
                &inertial(1.0, "0 0 0", "0 0 0", [0.1, 0.0, 0.0, 0.1, 0.0, 0.1]),
            ),
            (
                "hand",
                &inertial(-0.5, "0 0 0", "0 0 0", [0.1, 0.0, 0.0, 0.1, 0.0, 0.1]),
            ),
        ],
        &joints,
    );
    assert_eq!(
        robot_from_urdf(&text, None, None).unwrap_err(),
        RobotError::BadMass {
            link: "hand".into(),
            mass: -0.5
        }
    );
}

#[test]
fn a_non_positive_definite_inertia_is_an_error_naming_the_link() {
    let text = urdf(
        &[
            ("base", ""),
            (
                "arm",
                &inertial(1.0, "0 0 0", "0 0 0", [0.1, 0.2, 0.0, 0.1, 0.0, 0.1]),
            ),
        ],
        &joint("j", "revolute", "base", "arm", LIMIT),
    );
    let e = robot_from_urdf(&text, None, None).unwrap_err();
    assert!(
        matches!(&e, RobotError::BadInertia { link, reason }
            if link == "arm" && reason.contains("positive definite")),
        "{e:?}"
    );
}

#[test]
fn a_negative_velocity_limit_is_an_error_naming_the_joint() {
    let text = urdf(
        &[("base", ""), ("l", "")],
        &joint(
            "j",
            "revolute",
            "base",
            "l",
            "<limit lower=\"-1\" upper=\"1\" effort=\"1\" velocity=\"-2\"/>",
        ),
    );
    assert_eq!(
        robot_from_urdf(&text, None, None).unwrap_err(),
        RobotError::BadLimit {
            joint: "joint 1 (j)".into(),
            what: "velocity",
            value: -2.0
        }
    );
}

#[test]
fn leaves_are_listed_below_a_given_base() {
    let text = urdf_text("ur5.urdf");
    assert_eq!(
        urdf_leaves(&text, None).unwrap(),
        ["ee_link", "base", "tool0"]
    );
    assert_eq!(
        urdf_leaves(&text, Some("wrist_3_link")).unwrap(),
        ["ee_link", "tool0"]
    );
}
