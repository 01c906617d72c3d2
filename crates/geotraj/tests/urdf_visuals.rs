//! URDF visuals: the primitives of `tests/data/robots/primitives.urdf` land on the right model
//! links, and their world poses at any `q` (chain FK times the visual's origin) equal the
//! product of the URDF's own transforms written out by hand; meshes are counted, not drawn;
//! bad primitives are errors naming the element.

use geotraj::kinematics::chain_frames;
use geotraj::robot::urdf::robot_from_urdf;
use geotraj::robot::visual::{RobotVisuals, Visual, VisualShape};
use geotraj::{Robot, RobotError, UrdfError};
use nalgebra::{IsometryMatrix3, Point3, Rotation3, Translation3, Vector3};

mod common;
use common::urdf_text;

/// The URDF transform `Trans(xyz) Rz(yaw) Ry(pitch) Rx(roll)`, by nalgebra's Euler angles
/// (roll, pitch, yaw about fixed x, y, z: the same product).
fn urdf_pose(xyz: [f64; 3], rpy: [f64; 3]) -> IsometryMatrix3<f64> {
    IsometryMatrix3::from_parts(
        Translation3::new(xyz[0], xyz[1], xyz[2]),
        Rotation3::from_euler_angles(rpy[0], rpy[1], rpy[2]),
    )
}

fn rotation(axis: Vector3<f64>, angle: f64) -> IsometryMatrix3<f64> {
    IsometryMatrix3::from_parts(
        Translation3::identity(),
        Rotation3::from_axis_angle(&nalgebra::Unit::new_normalize(axis), angle),
    )
}

fn primitives() -> Robot {
    robot_from_urdf(&urdf_text("primitives.urdf"), None, Some("tool0")).unwrap()
}

/// World pose of each visual of primitives.urdf at `q`, by the URDF's transforms, in the
/// order (link, URDF link name, expected world pose).
fn expected_world_poses(q: [f64; 3]) -> Vec<(usize, &'static str, IsometryMatrix3<f64>)> {
    let z = Vector3::z();
    let a1 = urdf_pose([0.0, 0.0, 0.1], [0.0, 0.0, 0.3]) * rotation(z, q[0]);
    let shoulder = a1 * urdf_pose([0.05, 0.0, 0.3], [0.0, std::f64::consts::FRAC_PI_2, 0.0]);
    let a2 = shoulder * urdf_pose([0.0, 0.0, 0.02], [0.2, 0.0, 0.0]) * rotation(Vector3::y(), q[1]);
    let sensor = a2 * urdf_pose([0.04, 0.0, 0.1], [0.0, 0.0, 1.0]);
    let a3 = a2
        * urdf_pose([0.0, 0.0, 0.25], [0.0, 0.0, 0.5])
        * IsometryMatrix3::from_parts(Translation3::new(0.0, 0.0, q[2]), Rotation3::identity());
    let tool = a3 * urdf_pose([0.0, 0.01, 0.1], [0.0, 0.0, 0.7]);
    vec![
        (0, "base_link", urdf_pose([0.0, 0.0, 0.05], [0.0; 3])),
        (
            1,
            "link1",
            a1 * urdf_pose([0.01, 0.02, 0.15], [0.1, 0.2, 0.3]),
        ),
        (
            1,
            "shoulder",
            shoulder * urdf_pose([0.0, 0.01, 0.0], [0.0; 3]),
        ),
        (
            2,
            "link2",
            a2 * urdf_pose([0.0, 0.0, 0.125], [0.0, 0.4, -0.2]),
        ),
        (
            2,
            "sensor",
            sensor * urdf_pose([0.01, 0.0, 0.0], [0.5, 0.0, 0.0]),
        ),
        (3, "link3", a3 * urdf_pose([0.0, 0.0, 0.05], [0.0; 3])),
        (3, "tool0", tool * urdf_pose([0.0, 0.0, 0.01], [0.0; 3])),
    ]
}

/// World pose of `visual` of model link `link` at `q`: the chain's link pose times its origin.
fn drawn_world_pose(
    robot: &Robot,
    link: usize,
    visual: &Visual,
    q: &[f64],
) -> IsometryMatrix3<f64> {
    let f = chain_frames(robot, q);
    let body = if link == 0 { f.base } else { f.link[link - 1] };
    body * visual.origin
}

/// A point on the surface of the shape, in its own frame: a box corner, a point on a
/// cylinder's top rim, a sphere's point on its frame's x axis.
fn surface_point(shape: &VisualShape) -> Point3<f64> {
    match *shape {
        VisualShape::Box { size } => Point3::new(size[0] / 2.0, -size[1] / 2.0, size[2] / 2.0),
        VisualShape::Cylinder { radius, length } => Point3::new(0.0, radius, length / 2.0),
        VisualShape::Sphere { radius } => Point3::new(radius, 0.0, 0.0),
    }
}

fn visuals(robot: &Robot) -> &RobotVisuals {
    robot.visuals().expect("the URDF has visuals")
}

#[test]
fn primitives_land_on_the_model_link_they_move_with() {
    let robot = primitives();
    let v = visuals(&robot);
    assert_eq!(robot.dof(), 3);
    assert_eq!(v.links.len(), 4);
    let names: Vec<Vec<&str>> = v
        .links
        .iter()
        .map(|l| l.iter().map(|x| x.link.as_str()).collect())
        .collect();
    assert_eq!(
        names,
        vec![
            vec!["base_link"],
            vec!["link1", "shoulder"],
            vec!["link2", "sensor"],
            vec!["link3", "tool0"],
        ]
    );
    assert_eq!(v.undrawn, 1, "the mesh of link3");
    assert_eq!(v.count(), 7);
    let shapes: Vec<VisualShape> = v.links.iter().flatten().map(|x| x.shape).collect();
    assert_eq!(
        shapes,
        vec![
            VisualShape::Cylinder {
                radius: 0.12,
                length: 0.1
            },
            VisualShape::Box {
                size: [0.08, 0.06, 0.3]
            },
            VisualShape::Sphere { radius: 0.06 },
            VisualShape::Cylinder {
                radius: 0.03,
                length: 0.25
            },
            VisualShape::Box {
                size: [0.02, 0.03, 0.04]
            },
            VisualShape::Box {
                size: [0.03, 0.03, 0.1]
            },
            VisualShape::Sphere { radius: 0.015 },
        ]
    );
    let grey = Some([0.5, 0.5, 0.55, 1.0]);
    let orange = Some([0.9, 0.5, 0.1, 1.0]);
    let colours: Vec<Option<[f64; 4]>> = v.links.iter().flatten().map(|x| x.rgba).collect();
    assert_eq!(
        colours,
        vec![
            grey,
            Some([0.2, 0.3, 0.8, 1.0]),
            orange,
            None,
            orange,
            None,
            None
        ]
    );
}

#[test]
fn visual_world_poses_are_the_urdf_transform_products() {
    let robot = primitives();
    let v = visuals(&robot);
    for q in [[0.0, 0.0, 0.0], [0.7, -1.1, 0.06], [-2.5, 1.9, -0.04]] {
        let expected = expected_world_poses(q);
        let drawn: Vec<(usize, &Visual)> = v
            .links
            .iter()
            .enumerate()
            .flat_map(|(i, l)| l.iter().map(move |x| (i, x)))
            .collect();
        assert_eq!(drawn.len(), expected.len());
        for ((link, visual), (e_link, e_name, e_pose)) in drawn.into_iter().zip(expected) {
            assert_eq!((link, visual.link.as_str()), (e_link, e_name));
            let pose = drawn_world_pose(&robot, link, visual, &q);
            let p = surface_point(&visual.shape);
            let err = (pose * p - e_pose * p).norm();
            assert!(
                err < 1e-12,
                "{e_name} at {q:?}: surface point off by {err:e} m"
            );
            let rot = (pose.rotation.matrix() - e_pose.rotation.matrix())
                .abs()
                .max();
            assert!(rot < 1e-12, "{e_name} at {q:?}: rotation off by {rot:e}");
        }
    }
}

#[test]
fn the_tool_visual_sits_at_the_tool_frame() {
    // tool0's sphere is 0.01 m along the tool frame's z: FK of the tool, independently.
    let robot = primitives();
    let q = [0.4, 0.8, 0.03];
    let tool = geotraj::kinematics::forward_kinematics(&robot, &q);
    let v = visuals(&robot);
    let sphere = &v.links[3][1];
    let centre = drawn_world_pose(&robot, 3, sphere, &q) * Point3::origin();
    let expected = tool * Point3::new(0.0, 0.0, 0.01);
    assert!((centre - expected).norm() < 1e-12);
}

#[test]
fn mesh_only_urdfs_count_every_visual_as_undrawn() {
    let text = urdf_text("panda.urdf");
    let robot = robot_from_urdf(&text, None, Some("panda_link8")).unwrap();
    let v = visuals(&robot);
    assert_eq!(v.count(), 0);
    assert_eq!(v.undrawn, text.matches("<visual").count());
    assert!(v.undrawn >= 10);
}

#[test]
fn a_urdf_without_visuals_has_none() {
    let text = r#"<robot name="r"><link name="a"/><link name="b"/>
        <joint name="j" type="continuous"><parent link="a"/><child link="b"/></joint></robot>"#;
    assert!(robot_from_urdf(text, None, None)
        .unwrap()
        .visuals()
        .is_none());
}

/// A one-joint URDF whose child link has the visual `visual`.
fn with_visual(visual: &str) -> String {
    format!(
        r#"<robot name="r"><link name="a"/><link name="b">{visual}</link>
        <joint name="j" type="continuous"><parent link="a"/><child link="b"/></joint></robot>"#
    )
}

fn urdf_error(text: &str) -> UrdfError {
    match robot_from_urdf(text, None, None) {
        Err(RobotError::Urdf(e)) => e,
        other => panic!("expected a URDF error, got {other:?}"),
    }
}

#[test]
fn a_box_with_a_negative_edge_is_an_error_naming_it() {
    let e = urdf_error(&with_visual(
        r#"<visual><geometry><box size="0.1 -0.2 0.3"/></geometry></visual>"#,
    ));
    assert_eq!(
        e,
        UrdfError::BadNumber {
            element: r#"link "b" <visual> 1 <box>"#.into(),
            attribute: "size",
            text: "0.1 -0.2 0.3".into(),
            expected: "3 positive numbers",
        }
    );
}

#[test]
fn a_zero_radius_and_a_missing_length_are_errors() {
    let e = urdf_error(&with_visual(
        r#"<visual><geometry><sphere radius="0"/></geometry></visual>"#,
    ));
    assert!(
        matches!(
            &e,
            UrdfError::BadNumber {
                attribute: "radius",
                expected: "a positive number",
                ..
            }
        ),
        "{e:?}"
    );
    let e = urdf_error(&with_visual(
        r#"<visual><geometry><cylinder radius="0.1"/></geometry></visual>"#,
    ));
    assert_eq!(
        e,
        UrdfError::MissingAttribute {
            element: r#"link "b" <visual> 1 <cylinder>"#.into(),
            attribute: "length",
        }
    );
}

#[test]
fn a_visual_without_geometry_is_an_error() {
    let e = urdf_error(&with_visual("<visual><origin xyz=\"0 0 0\"/></visual>"));
    assert_eq!(
        e,
        UrdfError::MissingElement {
            element: r#"link "b" <visual> 1"#.into(),
            child: "geometry",
        }
    );
}

#[test]
fn a_colour_outside_zero_to_one_is_an_error() {
    let e = urdf_error(&with_visual(
        r#"<visual><geometry><sphere radius="0.1"/></geometry>
           <material name="m"><color rgba="1 0 0 2"/></material></visual>"#,
    ));
    assert!(
        matches!(&e, UrdfError::BadNumber { attribute: "rgba", text, .. } if text == "1 0 0 2"),
        "{e:?}"
    );
}

#[test]
fn with_visuals_checks_the_link_count_and_the_shapes() {
    let robot = primitives();
    let mut v = visuals(&robot).clone();
    v.links.pop();
    assert_eq!(
        robot.clone().with_visuals(v).unwrap_err(),
        RobotError::LinkCount {
            joints: 3,
            links: 3
        }
    );
    let mut v = visuals(&robot).clone();
    v.links[2][0].shape = VisualShape::Sphere { radius: f64::NAN };
    assert!(matches!(
        robot.clone().with_visuals(v).unwrap_err(),
        RobotError::BadVisual { link, .. } if link == "link2"
    ));
    let mut v = visuals(&robot).clone();
    v.links[1][0].origin.translation.vector.x = f64::INFINITY;
    assert!(matches!(
        robot.with_visuals(v).unwrap_err(),
        RobotError::BadVisual { link, .. } if link == "link1"
    ));
}
