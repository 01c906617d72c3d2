//! Numbers and poses as a user types them: comma-separated lists of finite numbers
//! ([`parse_values`]) and tool poses `x,y,z,qx,qy,qz,qw` or `x,y,z,roll,pitch,yaw`
//! ([`parse_pose`], built by [`crate::pose`]). Pure functions of the text, so that the command
//! line and the fuzz targets share them.

pub use crate::error::{PoseTextError, ValuesError};
use crate::pose::{pose_from_quaternion, pose_from_rpy, QuaternionNorm};
use nalgebra::IsometryMatrix3;

/// A comma-separated list of finite numbers (spaces around items ignored).
pub fn parse_values(text: &str) -> Result<Vec<f64>, ValuesError> {
    let trimmed = text.trim();
    if trimmed.is_empty() {
        return Err(ValuesError::Empty);
    }
    trimmed
        .split(',')
        .enumerate()
        .map(|(i, item)| {
            let item = item.trim();
            let v: f64 = item.parse().map_err(|_| ValuesError::NotANumber {
                index: i + 1,
                text: item.to_string(),
            })?;
            if !v.is_finite() {
                return Err(ValuesError::NotFinite {
                    index: i + 1,
                    value: v,
                });
            }
            Ok(v)
        })
        .collect()
}

/// The pose of `text`: `x,y,z,qx,qy,qz,qw` (m, quaternion in ROS order, checked or normalised
/// as `norm` says) or, with `rpy`, `x,y,z,roll,pitch,yaw` (m, rad).
pub fn parse_pose(
    text: &str,
    rpy: bool,
    norm: QuaternionNorm,
) -> Result<IsometryMatrix3<f64>, PoseTextError> {
    let v = parse_values(text)?;
    let expected = if rpy { 6 } else { 7 };
    if v.len() != expected {
        return Err(PoseTextError::Count { rpy, got: v.len() });
    }
    Ok(if rpy {
        pose_from_rpy([v[0], v[1], v[2]], [v[3], v[4], v[5]])?
    } else {
        pose_from_quaternion([v[0], v[1], v[2]], [v[3], v[4], v[5], v[6]], norm)?
    })
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn lists_and_poses_parse_and_bad_ones_say_why() {
        assert_eq!(parse_values("1, 2.5,-3e-1").unwrap(), vec![1.0, 2.5, -0.3]);
        assert_eq!(parse_values(" ").unwrap_err(), ValuesError::Empty);
        assert_eq!(
            parse_values("1,x").unwrap_err().to_string(),
            "value 2 \"x\" is not a number"
        );
        assert!(matches!(
            parse_values("1,inf").unwrap_err(),
            ValuesError::NotFinite { index: 2, .. }
        ));
        let p = parse_pose("0.1,0.2,0.3,0,0,0,1", false, QuaternionNorm::RequireUnit).unwrap();
        assert_eq!(p.translation.vector.z, 0.3);
        let e = parse_pose("0,0,0,0,0,0", false, QuaternionNorm::RequireUnit).unwrap_err();
        assert_eq!(e, PoseTextError::Count { rpy: false, got: 6 });
        assert!(e.to_string().starts_with("expected 7 values"), "{e}");
        assert!(matches!(
            parse_pose("0,0,0,0,0,0,2", false, QuaternionNorm::RequireUnit).unwrap_err(),
            PoseTextError::Pose(PoseError::NotUnitQuaternion { .. })
        ));
    }

    use crate::error::PoseError;
}
