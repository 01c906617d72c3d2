//! The geometry the analytic solver needs, extracted once from a [`Robot`]: the joint axes at
//! the zero configuration (the product-of-exponentials form `T(q) = e^[xi1 q1] ... e^[xi6 q6] M`,
//! Murray, Li and Sastry 1994, section 3.2), the wrist centre, and the references that name the
//! branches (see [`crate::ik::Branch`]).

use super::subproblems::{perpendicular, rotation_angle, Angle};
use crate::error::ik::require_positive;
use crate::error::IkError;
use crate::kinematics::SphericalWrist;
use crate::robot::{JointLimits, Robot};
use nalgebra::{Rotation3, Vector3};

/// Tolerances of the analytic solver.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct AnalyticIkOptions {
    /// Largest distance (m) by which the wrist axes may miss a common point, and largest angle
    /// (rad) between axes 2 and 3, for the arm to count as a spherical-wrist arm. The closed
    /// form is exact only for exact geometry: a miss of `e` m gives tool errors of order `e`.
    /// Default 1e-9.
    pub geometry_tolerance: f64,
    /// A goal whose wrist centre is within this distance (m) of a shoulder or elbow
    /// singularity is flagged singular; one up to this far beyond the reach boundary is
    /// accepted as on it. Default 1e-9 m.
    pub singular_distance: f64,
    /// A goal whose axes 4 and 6 are within this angle (rad) of aligned is flagged as a wrist
    /// singularity. Default 1e-9 rad.
    pub singular_angle: f64,
    /// List every `q + 2 pi k` inside the limits of each joint (default `true`); the list is
    /// the product of the per-joint counts (64 per branch when all six joints span `4 pi`; a
    /// joint with more than [`crate::ik::analytic::MAX_TURN_EQUIVALENTS`] lists the nearest).
    /// When `false`, each branch gives one configuration: per joint the equivalent nearest the
    /// principal value `(-pi, pi]` that is inside the limits.
    pub list_turn_equivalents: bool,
}

impl Default for AnalyticIkOptions {
    fn default() -> Self {
        AnalyticIkOptions {
            geometry_tolerance: 1e-9,
            singular_distance: 1e-9,
            singular_angle: 1e-9,
            list_turn_equivalents: true,
        }
    }
}

/// A 6R arm whose axes 4, 5, 6 meet in one point (the wrist centre), whose axes 2 and 3 are
/// parallel and whose axis 1 is not parallel to axis 2: the RS06L, PUMA 560, KUKA KR 6,
/// ABB IRB 120 and most industrial 6-axis arms (not UR arms, whose wrist is not spherical).
///
/// Built once with [`SphericalWristArm::new`]; [`crate::ik::analytic_ik`] solves for poses.
#[derive(Clone, Debug)]
pub struct SphericalWristArm {
    /// The joint axes and the wrist centre.
    pub(crate) wrist: SphericalWrist,
    /// `R_M^T`: the inverse of the tool rotation at `q = 0`.
    pub(crate) tool_zero_rotation_inverse: Rotation3<f64>,
    /// Front direction at `q = 0` (unit, perpendicular to axes 1 and 2).
    pub(crate) front: Vector3<f64>,
    /// `sign(w2 . (up x front))` at `q = 0`.
    pub(crate) elbow_up_sign: f64,
    /// Angle of joint 5 at which axes 4 and 6 point the same way.
    pub(crate) q5_aligned: Angle,
    /// `Some(2 q5_aligned)` when axes 4 and 5 and axes 5 and 6 are perpendicular: then the
    /// second wrist solution is `(q4 + pi, 2 q5_aligned - q5)`, with no subproblem to solve.
    pub(crate) orthogonal_wrist: Option<Angle>,
    /// A unit vector perpendicular to axis 6 at `q = 0`.
    pub(crate) sixth_reference: Vector3<f64>,
    /// Joint limits.
    pub(crate) limits: [JointLimits; 6],
    /// Joint names.
    pub(crate) names: Vec<String>,
    /// Tolerances.
    pub(crate) options: AnalyticIkOptions,
}

impl SphericalWristArm {
    /// Extracts the geometry of `robot`, checking that the analytic solver applies: six
    /// revolute joints ([`IkError::JointCount`], [`IkError::NotRevolute`]), axes 4, 5, 6
    /// through one point at several configurations ([`IkError::NotSphericalWrist`]), axes 2 and
    /// 3 parallel and distinct, axis 1 not parallel to axis 2, the wrist centre off axis 3 and
    /// axis 6 not parallel to axis 5 ([`IkError::UnsupportedGeometry`]).
    pub fn new(robot: &Robot, options: &AnalyticIkOptions) -> Result<SphericalWristArm, IkError> {
        require_positive("geometry_tolerance", options.geometry_tolerance)?;
        require_positive("singular_distance", options.singular_distance)?;
        require_positive("singular_angle", options.singular_angle)?;
        let wrist = SphericalWrist::new(robot, options.geometry_tolerance)?;
        let tol = options.geometry_tolerance;
        let axes = wrist.axes;
        let wrist_centre = wrist.wrist_centre;
        let w: [Vector3<f64>; 6] = std::array::from_fn(|i| axes[i].direction);
        let sin_12 = w[0].cross(&w[1]).norm();
        let normal = w[0].cross(&w[1]) / sin_12;
        let side = normal.dot(&(wrist_centre - axes[0].point));
        let front = if side.abs() > tol && side < 0.0 {
            -normal
        } else {
            normal
        };
        let up = if w[0].z < 0.0 { -w[0] } else { w[0] };
        let elbow_up_sign = w[1].dot(&up.cross(&front)).signum();
        let q5_aligned = rotation_angle(&w[4], &w[5], &w[3]);
        let orthogonal_wrist = (w[3].dot(&w[4]).abs() < 1e-12 && w[4].dot(&w[5]).abs() < 1e-12)
            .then(|| Angle::new(2.0 * q5_aligned.value));
        let helper = if w[5].x.abs() < 0.9 {
            Vector3::x()
        } else {
            Vector3::y()
        };
        let sixth_reference = perpendicular(&w[5], &helper).normalize();
        Ok(SphericalWristArm {
            tool_zero_rotation_inverse: wrist.tool_at_zero.rotation.inverse(),
            wrist,
            front,
            elbow_up_sign,
            q5_aligned,
            orthogonal_wrist,
            sixth_reference,
            limits: std::array::from_fn(|i| robot.joints()[i].limits),
            names: robot.joint_names(),
            options: *options,
        })
    }

    /// The wrist centre (world) at the zero configuration.
    pub fn wrist_centre_at_zero(&self) -> Vector3<f64> {
        self.wrist.wrist_centre
    }

    /// The wrist centre in the tool frame: the goal's wrist centre is `pose * this`.
    pub fn wrist_centre_in_tool(&self) -> Vector3<f64> {
        self.wrist.wrist_centre_in_tool
    }

    /// The joint axes at the zero configuration and the wrist centre.
    pub fn wrist(&self) -> &SphericalWrist {
        &self.wrist
    }

    /// The tolerances the arm was built with.
    pub fn options(&self) -> &AnalyticIkOptions {
        &self.options
    }
}
