//! The wrist geometry of a 6R arm with a spherical wrist: its joint axes at the zero
//! configuration and the wrist centre, the point where axes 4, 5 and 6 meet. The analytic
//! inverse kinematics ([`crate::ik::SphericalWristArm`]) and the classification of
//! singularities ([`super::classify_singularity`]) are built on it.

use super::frames::chain_frames;
use super::singularity::perpendicular_to;
use crate::error::IkError;
use crate::robot::{JointKind, Robot};
use nalgebra::{IsometryMatrix3, Vector3};

/// A line in space: unit direction and one point on it.
#[derive(Clone, Copy, Debug, PartialEq)]
pub(crate) struct Line {
    /// Unit direction.
    pub direction: Vector3<f64>,
    /// A point on the line.
    pub point: Vector3<f64>,
}

/// Configurations at which the wrist axes are checked to meet (the property is structural;
/// checking several guards against a model whose zero configuration is special).
const CHECK_CONFIGURATIONS: [[f64; 6]; 4] = [
    [0.0; 6],
    [0.3, -0.7, 1.1, 0.4, -1.3, 0.9],
    [-1.2, 0.5, -0.4, 2.0, 0.8, -2.5],
    [2.1, 1.4, -2.2, -0.9, 2.6, 0.3],
];

/// Closest points of two lines: the midpoint of the common normal and its length; `None`
/// when the lines are parallel.
fn line_intersection(a: &Line, b: &Line) -> Option<(Vector3<f64>, f64)> {
    let cos = a.direction.dot(&b.direction);
    let den = 1.0 - cos * cos;
    if den < 1e-20 {
        return None;
    }
    let w0 = a.point - b.point;
    let (d, e) = (a.direction.dot(&w0), b.direction.dot(&w0));
    let t = (cos * e - d) / den;
    let s = (e - cos * d) / den;
    let (pa, pb) = (a.point + a.direction * t, b.point + b.direction * s);
    Some(((pa + pb) * 0.5, (pa - pb).norm()))
}

/// Distance of point `p` from `line`.
fn distance_to_line(line: &Line, p: &Vector3<f64>) -> f64 {
    perpendicular_to(&line.direction, &(p - line.point)).norm()
}

/// A 6R arm whose axes 4, 5, 6 meet in one point (the wrist centre), whose axes 2 and 3 are
/// parallel and distinct, whose axis 1 is not parallel to axis 2, whose wrist centre is off
/// axis 3 and whose axis 6 is not parallel to axis 5: the geometry at the zero configuration.
#[derive(Clone, Debug)]
pub struct SphericalWrist {
    /// World joint axes at `q = 0`.
    pub(crate) axes: [Line; 6],
    /// Wrist centre at `q = 0` (world).
    pub(crate) wrist_centre: Vector3<f64>,
    /// Wrist centre in the tool frame (constant).
    pub(crate) wrist_centre_in_tool: Vector3<f64>,
    /// The tool frame at `q = 0` (world).
    pub(crate) tool_at_zero: IsometryMatrix3<f64>,
}

impl SphericalWrist {
    /// Extracts the wrist geometry of `robot`, checking that it has one: six revolute joints
    /// ([`IkError::JointCount`], [`IkError::NotRevolute`]), axes 4, 5, 6 through one point
    /// within `tolerance` (m) at several configurations ([`IkError::NotSphericalWrist`]), axes
    /// 2 and 3 parallel (within `tolerance` rad) and distinct, axis 1 not parallel to axis 2,
    /// the wrist centre off axis 3 and axis 6 not parallel to axis 5
    /// ([`IkError::UnsupportedGeometry`]).
    pub fn new(robot: &Robot, tolerance: f64) -> Result<SphericalWrist, IkError> {
        if robot.dof() != 6 {
            return Err(IkError::JointCount { got: robot.dof() });
        }
        for (i, joint) in robot.joints().iter().enumerate() {
            if joint.kind != JointKind::Revolute {
                return Err(IkError::NotRevolute {
                    joint: i + 1,
                    name: joint.name.clone(),
                });
            }
        }
        let tol = tolerance;
        for configuration in CHECK_CONFIGURATIONS {
            let frames = chain_frames(robot, &configuration);
            let line = |i: usize| Line {
                direction: frames.axis[i],
                point: frames.joint_origin[i],
            };
            let distance = match line_intersection(&line(3), &line(4)) {
                Some((centre, gap)) => gap.max(distance_to_line(&line(5), &centre)),
                None => f64::INFINITY,
            };
            if distance.is_nan() || distance > tol {
                return Err(IkError::NotSphericalWrist {
                    configuration,
                    distance,
                    tolerance: tol,
                });
            }
        }
        let frames = chain_frames(robot, &[0.0; 6]);
        let axes: [Line; 6] = std::array::from_fn(|i| Line {
            direction: frames.axis[i],
            point: frames.joint_origin[i],
        });
        let wrist_centre = line_intersection(&axes[3], &axes[4])
            .expect("checked above")
            .0;
        let w: [Vector3<f64>; 6] = std::array::from_fn(|i| axes[i].direction);
        let unsupported = |reason: String| Err(IkError::UnsupportedGeometry { reason });
        let angle_23 = w[1].cross(&w[2]).norm().asin();
        if angle_23 > tol {
            return unsupported(format!(
                "axes 2 and 3 are not parallel (angle {angle_23:.3e} rad)"
            ));
        }
        let sin_12 = w[0].cross(&w[1]).norm();
        if sin_12 < 1e-6 {
            return unsupported(format!(
                "axes 1 and 2 are parallel (sine of their angle {sin_12:.3e})"
            ));
        }
        let gap_23 = distance_to_line(&axes[1], &axes[2].point);
        if gap_23 <= tol {
            return unsupported("axes 2 and 3 coincide".into());
        }
        let centre_off_3 = distance_to_line(&axes[2], &wrist_centre);
        if centre_off_3 <= tol {
            return unsupported("the wrist centre lies on axis 3".into());
        }
        let sin_56 = w[4].cross(&w[5]).norm();
        if sin_56 < 1e-6 {
            return unsupported(format!(
                "axes 5 and 6 are parallel (sine of their angle {sin_56:.3e})"
            ));
        }
        Ok(SphericalWrist {
            axes,
            wrist_centre,
            wrist_centre_in_tool: frames
                .tool
                .inverse_transform_point(&wrist_centre.into())
                .coords,
            tool_at_zero: frames.tool,
        })
    }

    /// The wrist centre in the tool frame (m).
    pub fn wrist_centre_in_tool(&self) -> Vector3<f64> {
        self.wrist_centre_in_tool
    }
}
