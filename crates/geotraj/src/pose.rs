//! Tool poses from the numbers a user types: position + unit quaternion (ROS
//! `geometry_msgs/Pose` order `x, y, z, qx, qy, qz, qw`) or position + roll, pitch, yaw
//! (ROS/URDF convention `R = Rz(yaw) Ry(pitch) Rx(roll)`, rad). Lengths in metres.

pub use crate::error::PoseError;
use nalgebra::{IsometryMatrix3, Quaternion, Rotation3, Translation3, UnitQuaternion};

/// How far the norm of a quaternion may be from 1 and still count as a unit quaternion
/// (it is then normalised exactly): covers quaternions printed with 7 significant digits.
pub const QUATERNION_NORM_TOLERANCE: f64 = 1e-6;

/// Whether a non-unit quaternion is an error or is normalised.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Default)]
pub enum QuaternionNorm {
    /// Reject a quaternion whose norm differs from 1 by more than
    /// [`QUATERNION_NORM_TOLERANCE`] (the default).
    #[default]
    RequireUnit,
    /// Divide any non-zero finite quaternion by its norm.
    Normalize,
}

fn check_finite(names: &[&'static str], values: &[f64]) -> Result<(), PoseError> {
    for (&what, &value) in names.iter().zip(values) {
        if !value.is_finite() {
            return Err(PoseError::NotFinite { what, value });
        }
    }
    Ok(())
}

/// The pose at position `(x, y, z)` (m) with orientation the unit quaternion
/// `(qx, qy, qz, qw)` (ROS order: vector part first, scalar last).
pub fn pose_from_quaternion(
    [x, y, z]: [f64; 3],
    [qx, qy, qz, qw]: [f64; 4],
    norm: QuaternionNorm,
) -> Result<IsometryMatrix3<f64>, PoseError> {
    check_finite(
        &["x", "y", "z", "qx", "qy", "qz", "qw"],
        &[x, y, z, qx, qy, qz, qw],
    )?;
    // The norm of the quaternion divided by its largest component, which neither overflows
    // nor underflows: `|q| = m |q / m|`, infinite only when the true norm exceeds f64's range
    // (components near 1e308), and the direction `q / m / |q / m|` exact at any magnitude.
    let m = [qx, qy, qz, qw].iter().fold(0.0_f64, |m, c| m.max(c.abs()));
    if m == 0.0 {
        return Err(PoseError::ZeroQuaternion);
    }
    let scaled = Quaternion::new(qw / m, qx / m, qy / m, qz / m);
    let n = m * scaled.norm();
    if norm == QuaternionNorm::RequireUnit && (n - 1.0).abs() > QUATERNION_NORM_TOLERANCE {
        return Err(PoseError::NotUnitQuaternion {
            qx,
            qy,
            qz,
            qw,
            norm: n,
            tolerance: QUATERNION_NORM_TOLERANCE,
        });
    }
    let rotation = UnitQuaternion::from_quaternion(scaled).to_rotation_matrix();
    Ok(IsometryMatrix3::from_parts(
        Translation3::new(x, y, z),
        rotation,
    ))
}

/// The pose at position `(x, y, z)` (m) with orientation `Rz(yaw) Ry(pitch) Rx(roll)` (rad;
/// fixed-axis X-Y-Z, the URDF `rpy` and ROS `tf` convention).
pub fn pose_from_rpy(
    [x, y, z]: [f64; 3],
    [roll, pitch, yaw]: [f64; 3],
) -> Result<IsometryMatrix3<f64>, PoseError> {
    check_finite(
        &["x", "y", "z", "roll", "pitch", "yaw"],
        &[x, y, z, roll, pitch, yaw],
    )?;
    Ok(IsometryMatrix3::from_parts(
        Translation3::new(x, y, z),
        Rotation3::from_euler_angles(roll, pitch, yaw),
    ))
}

#[cfg(test)]
mod tests {
    use super::*;
    use nalgebra::{Unit, Vector3};

    fn rot(axis: Vector3<f64>, angle: f64) -> Rotation3<f64> {
        Rotation3::from_axis_angle(&Unit::new_normalize(axis), angle)
    }

    #[test]
    fn rpy_is_z_then_y_then_x_fixed_axes() {
        let (r, p, y) = (0.3, -0.7, 1.9);
        let pose = pose_from_rpy([1.0, 2.0, 3.0], [r, p, y]).unwrap();
        let expected = rot(Vector3::z(), y) * rot(Vector3::y(), p) * rot(Vector3::x(), r);
        assert!((pose.rotation.matrix() - expected.matrix()).abs().max() < 1e-15);
        assert_eq!(pose.translation.vector, Vector3::new(1.0, 2.0, 3.0));
    }

    #[test]
    fn quaternion_known_value_and_ros_order() {
        // 90 deg about z: (qx, qy, qz, qw) = (0, 0, sin 45, cos 45).
        let h = std::f64::consts::FRAC_1_SQRT_2;
        let pose = pose_from_quaternion(
            [0.5, 0.0, 0.2],
            [0.0, 0.0, h, h],
            QuaternionNorm::RequireUnit,
        )
        .unwrap();
        let x_image = pose.rotation * Vector3::x();
        assert!((x_image - Vector3::y()).norm() < 1e-15);
        // The same orientation as roll-pitch-yaw (0, 0, pi/2).
        let rpy = pose_from_rpy([0.5, 0.0, 0.2], [0.0, 0.0, std::f64::consts::FRAC_PI_2]).unwrap();
        assert!((pose.rotation.matrix() - rpy.rotation.matrix()).abs().max() < 1e-15);
    }

    #[test]
    fn normalises_quaternions_whose_norm_overflows_or_underflows() {
        // |q| = 1.4e308 * sqrt(2) overflows f64; the direction is 90 deg about x.
        for scale in [1.4e308, 1e-320] {
            let pose = pose_from_quaternion(
                [0.0; 3],
                [scale, 0.0, 0.0, scale],
                QuaternionNorm::Normalize,
            )
            .unwrap();
            let expected = rot(Vector3::x(), std::f64::consts::FRAC_PI_2);
            assert!(
                (pose.rotation.matrix() - expected.matrix()).abs().max() < 1e-15,
                "{scale}: {}",
                pose.rotation.matrix()
            );
        }
        // Without normalisation the norm is reported as it is: infinite.
        let err = pose_from_quaternion(
            [0.0; 3],
            [1.4e308, 0.0, 0.0, 1.4e308],
            QuaternionNorm::RequireUnit,
        )
        .unwrap_err();
        assert!(
            matches!(err, PoseError::NotUnitQuaternion { norm, .. } if norm == f64::INFINITY),
            "{err:?}"
        );
    }

    #[test]
    fn rejects_a_non_unit_quaternion_with_its_norm() {
        let err = pose_from_quaternion([0.0; 3], [0.0, 0.0, 0.0, 2.0], QuaternionNorm::RequireUnit)
            .unwrap_err();
        match &err {
            PoseError::NotUnitQuaternion { norm, .. } => assert_eq!(*norm, 2.0),
            other => panic!("{other:?}"),
        }
        assert!(err.to_string().contains("norm 2"), "{err}");
        let pose = pose_from_quaternion([0.0; 3], [0.0, 0.0, 0.0, 2.0], QuaternionNorm::Normalize)
            .unwrap();
        assert!(
            (pose.rotation.matrix() - Rotation3::identity().matrix())
                .abs()
                .max()
                < 1e-15
        );
    }

    #[test]
    fn accepts_a_printed_unit_quaternion_and_makes_it_exact() {
        let printed_norm = (0.479_425_5f64.powi(2) + 0.877_582_6f64.powi(2)).sqrt();
        assert!((printed_norm - 1.0).abs() > 1e-8, "{printed_norm}");
        let pose = pose_from_quaternion(
            [0.0; 3],
            [0.0, 0.0, 0.479_425_5, 0.877_582_6],
            QuaternionNorm::RequireUnit,
        )
        .unwrap();
        let m = pose.rotation.matrix();
        assert!(
            (m.transpose() * m - nalgebra::Matrix3::identity())
                .abs()
                .max()
                < 1e-15
        );
    }

    #[test]
    fn rejects_zero_and_non_finite_input() {
        assert_eq!(
            pose_from_quaternion([0.0; 3], [0.0; 4], QuaternionNorm::Normalize),
            Err(PoseError::ZeroQuaternion)
        );
        assert!(matches!(
            pose_from_rpy([0.0, f64::NAN, 0.0], [0.0; 3]),
            Err(PoseError::NotFinite { what: "y", .. })
        ));
        assert!(matches!(
            pose_from_quaternion(
                [0.0; 3],
                [0.0, f64::INFINITY, 0.0, 1.0],
                QuaternionNorm::Normalize
            ),
            Err(PoseError::NotFinite { what: "qy", .. })
        ));
    }
}
