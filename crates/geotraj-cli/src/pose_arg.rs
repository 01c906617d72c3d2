//! `--to-pose`, `--from-pose`, `--pose`: a tool pose as `x,y,z,qx,qy,qz,qw` (m and a unit
//! quaternion, the ROS `geometry_msgs/Pose` order) or, with `--rpy`, `x,y,z,roll,pitch,yaw`
//! (m and rad, `R = Rz(yaw) Ry(pitch) Rx(roll)`).

use crate::error::CliError;
use geotraj::pose::{PoseError, QuaternionNorm};
use geotraj::text::PoseTextError;
use nalgebra::IsometryMatrix3;

/// How pose arguments are read.
#[derive(Clone, Copy, Debug, Default)]
pub struct PoseFormat {
    /// `x,y,z,roll,pitch,yaw` instead of a quaternion.
    pub rpy: bool,
    /// Normalise a quaternion whose norm is not 1 instead of rejecting it.
    pub normalize: bool,
}

/// Parses the pose given to `flag` ([`geotraj::text::parse_pose`]), with the flag that fixes
/// a near miss in the message.
pub fn parse_pose(
    flag: &str,
    text: &str,
    format: PoseFormat,
) -> Result<IsometryMatrix3<f64>, CliError> {
    let norm = if format.normalize {
        QuaternionNorm::Normalize
    } else {
        QuaternionNorm::RequireUnit
    };
    geotraj::text::parse_pose(text, format.rpy, norm).map_err(|e| {
        let hint = match e {
            PoseTextError::Pose(PoseError::NotUnitQuaternion { .. }) => {
                " (pass --normalize to normalise it)"
            }
            PoseTextError::Count { rpy: false, got: 6 } => "; for x,y,z,roll,pitch,yaw pass --rpy",
            _ => "",
        };
        CliError::argument(flag, format!("{e}{hint}"))
    })
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn parses_both_forms_and_rejects_bad_ones() {
        let q = parse_pose("--pose", "0.1,0.2,0.3,0,0,0,1", PoseFormat::default()).unwrap();
        assert_eq!(q.translation.vector.z, 0.3);
        let r = parse_pose(
            "--pose",
            "0.1,0.2,0.3,0,0,0",
            PoseFormat {
                rpy: true,
                normalize: false,
            },
        )
        .unwrap();
        assert_eq!(q, r);
        let e = parse_pose("--pose", "0,0,0,0,0,0,2", PoseFormat::default()).unwrap_err();
        assert!(e.to_string().contains("--normalize"), "{e}");
        let e = parse_pose("--pose", "0,0,0,0,0,0", PoseFormat::default()).unwrap_err();
        assert!(e.to_string().contains("--rpy"), "{e}");
        assert!(parse_pose(
            "--pose",
            "0,0,0,0,0,0,2",
            PoseFormat {
                rpy: false,
                normalize: true
            }
        )
        .is_ok());
    }
}
