//! `geotraj fk`: the tool pose at a configuration.

use crate::commands::dynamics::largest_prismatic;
use crate::error::CliError;
use geotraj::kinematics::forward_kinematics;
use geotraj::Robot;

/// The tool pose as text (position, rotation rows, RPY and quaternion) or JSON
/// `{"position": [x, y, z], "rotation": [[r11, r12, r13], ...]}` (m; rows of base-to-tip R).
pub fn run(robot: &Robot, q: &[f64], json: bool) -> Result<String, CliError> {
    let q = robot.check_joint_values("--q", q)?;
    let pose = forward_kinematics(robot, &q);
    let p = pose.translation.vector;
    let r = pose.rotation.matrix();
    // A prismatic joint (or a model dimension) near the largest double can overflow the sum
    // of the translations; print no inf or NaN (JSON null).
    if let Some(i) = p.iter().position(|v| !v.is_finite()) {
        return Err(CliError::Overflow {
            quantity: "the tool position",
            place: ["x", "y", "z"][i].to_string(),
            cause: match largest_prismatic(robot, &q) {
                Some(x) => format!(
                    "the joint positions or the robot's dimensions are too large (largest |q| \
                     of a prismatic joint = {x:e} m)"
                ),
                None => "the robot's dimensions are too large".to_string(),
            },
        });
    }
    if json {
        let value = serde_json::json!({
            "position": [p.x, p.y, p.z],
            "rotation": (0..3).map(|i| [r[(i, 0)], r[(i, 1)], r[(i, 2)]]).collect::<Vec<_>>(),
        });
        return Ok(format!("{value}\n"));
    }
    let (roll, pitch, yaw) = pose.rotation.euler_angles();
    let quat = nalgebra::UnitQuaternion::from_rotation_matrix(&pose.rotation);
    let mut out = format!("position (m)   {} {} {}\n", p.x, p.y, p.z);
    for i in 0..3 {
        out.push_str(&format!(
            "{}   {} {} {}\n",
            if i == 0 {
                "rotation rows "
            } else {
                "              "
            },
            r[(i, 0)],
            r[(i, 1)],
            r[(i, 2)]
        ));
    }
    out.push_str(&format!("rpy (rad)      {roll} {pitch} {yaw}\n"));
    out.push_str(&format!(
        "quaternion     {} {} {} {} (x y z w)\n",
        quat.i, quat.j, quat.k, quat.w
    ));
    Ok(out)
}
