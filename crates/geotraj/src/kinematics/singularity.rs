//! Kinematic singularities: how close a configuration is to losing a tool direction, and which
//! singularity it is.
//!
//! - [`weighted_singular_values`]: the singular values of `W^{1/2} J` with the pose metric's
//!   `W = diag(wl I, wa I)` (docs/design.md section 3), whose squares are the non-zero
//!   eigenvalues of the pose part `J^T W J` of `G` (eq. 11). The smallest of the first `min(n, 6)` bounds the
//!   joint speed the pose metric needs for a tool motion: `|qd| <= |J qd|_W / sigma_min`.
//!   Computed as the SVD of the fixed `MAX_JOINTS` x 6 matrix `(W^{1/2} J)^T` padded with zero rows
//!   (zero rows change no singular value); no heap.
//! - [`classify_singularity`]: for a 6R spherical-wrist arm ([`SphericalWrist`]), the
//!   nearest of the three classic singularities (Siciliano et al., *Robotics: Modelling,
//!   Planning and Control*, 2009, section 3.3), each measured by the sine of the angle that
//!   vanishes there:
//!   - **wrist**: axes 4 and 6 aligned, `sin(angle(w4, w6))`; closeness is the angle (rad);
//!   - **elbow**: the arm stretched or folded: axis 2, axis 3 and the wrist centre coplanar,
//!     i.e. the elbow angle in the plane normal to axis 2 is 0 or pi; closeness is the distance
//!     (m) of the wrist centre's distance from axis 2 to the nearer edge
//!     `[|a - b|, a + b]` of the annulus that joints 2 and 3 reach (`a` = distance of axis 3 from
//!     axis 2, `b` = distance of the wrist centre from axis 3);
//!   - **shoulder**: the wrist centre in the plane through axis 1 spanned by axes 1 and 2 (for
//!     an arm without shoulder offset: on axis 1), where `w1 x (c - p1)` falls in the arm's plane
//!     of motion; closeness is the wrist centre's distance (m) from that plane.
//!
//!   Other arms (UR, Panda, ...) get [`SingularityKind::Other`] with the smallest singular
//!   value and the tool direction that is lost.

use super::frames::{chain_frames, ChainFrames};
use super::jacobian::{jacobian, Jacobian};
use super::spherical_wrist::SphericalWrist;
use crate::branch::SingularityKind;
use crate::error::Error;
use crate::linalg::MAX_JOINTS;
use crate::robot::Robot;
use nalgebra::{SMatrix, Vector3};

/// The weights of `W = diag(linear I, angular I)`: `1 / L^2` and 2 for the pose metric.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct TwistWeights {
    /// Weight of the linear velocity (1 / m^2).
    pub linear: f64,
    /// Weight of the angular velocity.
    pub angular: f64,
}

impl TwistWeights {
    /// The pose metric's weights for length scale `L` (m): `1 / L^2` and 2.
    pub fn pose(length_scale: f64) -> TwistWeights {
        TwistWeights {
            linear: 1.0 / (length_scale * length_scale),
            angular: 2.0,
        }
    }
}

/// The singular values of `W^{1/2} J`.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct WeightedSingularValues {
    /// Descending; entries past `min(n, 6)` are zero by construction.
    pub values: [f64; 6],
    /// `min(n, 6)`: how many are meaningful.
    pub count: usize,
    /// `values[count - 1]`: the smallest meaningful one.
    pub smallest: f64,
    /// The unit tool direction in weighted coordinates (`W^{1/2} (v, w)`, linear part first)
    /// of the smallest: the direction the arm nearly cannot move in.
    pub weakest_direction: [f64; 6],
}

/// The iteration cap of the singular-value decomposition in [`weighted_singular_values`]
/// (nalgebra's implicit-shift QR on a 6-column matrix converges in a few dozen).
pub const MAX_SVD_ITERATIONS: usize = 1000;

/// The singular values of `W^{1/2} J` (6 x n). Allocates nothing.
///
/// Errors: [`Error::SingularValuesFailed`] when the weighted Jacobian has a NaN or infinite
/// entry (weights or a configuration out of range) or the decomposition does not converge in
/// [`MAX_SVD_ITERATIONS`].
pub fn weighted_singular_values(
    jac: &Jacobian,
    w: TwistWeights,
) -> Result<WeightedSingularValues, Error> {
    let n = jac.dof();
    let (sl, sa) = (w.linear.sqrt(), w.angular.sqrt());
    let mut m = SMatrix::<f64, MAX_JOINTS, 6>::zeros();
    for j in 0..n {
        for r in 0..3 {
            m[(j, r)] = sl * jac.linear[j][r];
            m[(j, 3 + r)] = sa * jac.angular[j][r];
        }
    }
    // (W^{1/2} J)^T = U S V^T, so W^{1/2} J = V S U^T: the task-space directions are V's
    // columns, the rows of v_t.
    if !m.iter().all(|x| x.is_finite()) {
        return Err(Error::SingularValuesFailed {
            finite: false,
            max_iterations: MAX_SVD_ITERATIONS,
        });
    }
    let svd = m
        .try_svd_unordered(false, true, f64::EPSILON, MAX_SVD_ITERATIONS)
        .ok_or(Error::SingularValuesFailed {
            finite: true,
            max_iterations: MAX_SVD_ITERATIONS,
        })?;
    let mut order = [0, 1, 2, 3, 4, 5];
    order.sort_by(|&a, &b| svd.singular_values[b].total_cmp(&svd.singular_values[a]));
    let values = order.map(|i| svd.singular_values[i]);
    let count = n.min(6);
    let weakest = order[count.max(1) - 1];
    let weakest_direction = match svd.v_t {
        Some(vt) => std::array::from_fn(|c| vt[(weakest, c)]),
        None => [0.0; 6],
    };
    Ok(WeightedSingularValues {
        values,
        count,
        smallest: if count == 0 { 0.0 } else { values[count - 1] },
        weakest_direction,
    })
}

/// The three singularity measures of a spherical-wrist arm at one configuration.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct SphericalWristMeasures {
    /// `|sin|` of the angle between axes 4 and 6 (0 at the wrist singularity).
    pub wrist_sine: f64,
    /// The angle (rad) of axes 4 and 6 from aligned or anti-aligned.
    pub wrist_angle: f64,
    /// `|sin|` of the elbow angle between axis 2 and the wrist centre seen from axis 3, in the
    /// plane normal to axis 2 (0 stretched or folded).
    pub elbow_sine: f64,
    /// Distance (m) of the wrist centre's distance from axis 2 to the edge of its range.
    pub elbow_distance: f64,
    /// `|r| / |c - p1|`, `r` the wrist centre's signed distance from the plane through axis 1
    /// spanned by axes 1 and 2 (0 at the shoulder singularity).
    pub shoulder_sine: f64,
    /// `|r|` (m).
    pub shoulder_distance: f64,
    /// The wrist centre (world, m).
    pub wrist_centre: Vector3<f64>,
}

pub(super) fn perpendicular_to(axis: &Vector3<f64>, v: &Vector3<f64>) -> Vector3<f64> {
    v - axis * axis.dot(v)
}

fn sine_between(a: &Vector3<f64>, b: &Vector3<f64>) -> f64 {
    let den = a.norm() * b.norm();
    if den > 0.0 {
        (a.cross(b).norm() / den).min(1.0)
    } else {
        0.0
    }
}

/// The wrist, elbow and shoulder measures of `arm` at the configuration of `frames`
/// (module docs). Allocates nothing.
pub fn spherical_wrist_measures(
    arm: &SphericalWrist,
    frames: &ChainFrames,
) -> SphericalWristMeasures {
    let c = frames
        .tool
        .transform_point(&arm.wrist_centre_in_tool().into())
        .coords;
    let (w1, w2, w4, w6) = (
        frames.axis[0],
        frames.axis[1],
        frames.axis[3],
        frames.axis[5],
    );
    let (p1, p2, p3) = (
        frames.joint_origin[0],
        frames.joint_origin[1],
        frames.joint_origin[2],
    );
    // Wrist: axes 4 and 6.
    let wrist_sine = w4.cross(&w6).norm().min(1.0);
    let wrist_angle = wrist_sine.asin();
    // Elbow: in the plane normal to axis 2 (axis 3 is parallel to it).
    let u = perpendicular_to(&w2, &(p2 - p3));
    let v = perpendicular_to(&w2, &(c - p3));
    let rho = perpendicular_to(&w2, &(c - p2)).norm();
    let (a, b) = (u.norm(), v.norm());
    let elbow_sine = sine_between(&u, &v);
    let elbow_distance = (rho - (a - b).abs()).min(a + b - rho).max(0.0);
    // Shoulder: the plane through axis 1 spanned by axes 1 and 2.
    let normal = w1.cross(&w2);
    let (r, reach) = if normal.norm() > 0.0 {
        (normal.normalize().dot(&(c - p1)), (c - p1).norm())
    } else {
        (0.0, 0.0)
    };
    let shoulder_sine = if reach > 0.0 {
        (r.abs() / reach).min(1.0)
    } else {
        0.0
    };
    SphericalWristMeasures {
        wrist_sine,
        wrist_angle,
        elbow_sine,
        elbow_distance,
        shoulder_sine,
        shoulder_distance: r.abs(),
        wrist_centre: c,
    }
}

/// The nearest singularity at a configuration.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct SingularityProximity {
    /// Which one.
    pub kind: SingularityKind,
    /// How far: rad for [`SingularityKind::Wrist`], m for `Elbow` and `Shoulder`, the smallest
    /// weighted singular value for `Other`.
    pub closeness: f64,
    /// The dimensionless sine that vanishes at the singularity (for `Other`: the smallest
    /// weighted singular value divided by the largest).
    pub sine: f64,
    /// The singular values of `W^{1/2} J`.
    pub singular_values: WeightedSingularValues,
}

/// How far (m) the wrist axes may miss a common point, and the angle (rad) between axes 2 and
/// 3 may be, for [`classify_singularity`] to treat an arm as a spherical-wrist arm (the
/// default tolerance of the analytic inverse kinematics).
const WRIST_TOLERANCE: f64 = 1e-9;

/// The nearest singularity of `robot` at `q` with twist weights `w` (module docs): for a 6R
/// spherical-wrist arm the wrist, elbow or shoulder singularity with the smallest sine, for
/// any other arm [`SingularityKind::Other`].
///
/// Builds the arm's [`SphericalWrist`] geometry (a few forward kinematics and a small
/// allocation): meant for diagnosis, not for the ODE right-hand side.
///
/// Errors: those of [`weighted_singular_values`].
///
/// # Panics
/// If `q.len() != robot.dof()`.
pub fn classify_singularity(
    robot: &Robot,
    q: &[f64],
    w: TwistWeights,
) -> Result<SingularityProximity, Error> {
    let frames = chain_frames(robot, q);
    let singular_values = weighted_singular_values(&jacobian(&frames), w)?;
    match SphericalWrist::new(robot, WRIST_TOLERANCE) {
        Ok(arm) => {
            let m = spherical_wrist_measures(&arm, &frames);
            let candidates = [
                (SingularityKind::Wrist, m.wrist_sine, m.wrist_angle),
                (SingularityKind::Elbow, m.elbow_sine, m.elbow_distance),
                (
                    SingularityKind::Shoulder,
                    m.shoulder_sine,
                    m.shoulder_distance,
                ),
            ];
            let (kind, sine, closeness) = candidates
                .into_iter()
                .min_by(|a, b| a.1.total_cmp(&b.1))
                .expect("three candidates");
            Ok(SingularityProximity {
                kind,
                closeness,
                sine,
                singular_values,
            })
        }
        Err(_) => Ok(SingularityProximity {
            kind: SingularityKind::Other,
            closeness: singular_values.smallest,
            sine: if singular_values.values[0] > 0.0 {
                singular_values.smallest / singular_values.values[0]
            } else {
                0.0
            },
            singular_values,
        }),
    }
}
