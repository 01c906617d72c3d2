//! `geotraj dynamics`: mass matrix, Coriolis and centrifugal torques, gravity torques and
//! inverse dynamics at one state (SI units; gravity -9.81 m/s^2 along the base z axis).

use crate::error::CliError;
use geotraj::dynamics::{gravity_torques, inverse_dynamics, mass_matrix_and_coriolis};
use geotraj::robot::JointKind;
use geotraj::Robot;
use nalgebra::Vector3;

/// Standard gravity along -z of the world frame (m/s^2).
pub const GRAVITY: [f64; 3] = [0.0, 0.0, -9.81];

/// `{"mass_matrix": [[...]], "coriolis": [...], "gravity": [...], "tau": [...]}` (rows of M;
/// `coriolis` = C(q, qd) qd; `gravity` = the torques that hold the arm against gravity;
/// `tau` = M qdd + C qd + gravity), or the same as text.
pub fn run(
    robot: &Robot,
    q: &[f64],
    qd: &[f64],
    qdd: &[f64],
    json: bool,
) -> Result<String, CliError> {
    let q = robot.check_joint_values("--q", q)?;
    let qd = robot.check_joint_values("--qd", qd)?;
    let qdd = robot.check_joint_values("--qdd", qdd)?;
    let g = Vector3::from(GRAVITY);
    let (m, c) = mass_matrix_and_coriolis(robot, &q, &qd)?;
    let gravity = gravity_torques(robot, &q, g)?;
    let tau = inverse_dynamics(robot, &q, &qd, &qdd, g)?;
    let (m, c, gravity, tau) = (m.to_rows(), c.to_vec(), gravity.to_vec(), tau.to_vec());
    check_finite(
        robot,
        &Outputs {
            m: &m,
            c: &c,
            gravity: &gravity,
            tau: &tau,
        },
        &q,
        &qd,
        &qdd,
    )?;
    if json {
        let value = serde_json::json!({
            "mass_matrix": m,
            "coriolis": c,
            "gravity": gravity,
            "tau": tau,
        });
        return Ok(format!("{value}\n"));
    }
    let mut out = String::from("mass matrix M(q) (kg m^2, rows)\n");
    for row in &m {
        out.push_str(&format!(
            "  {}\n",
            row.iter()
                .map(|x| format!("{x:+.6e}"))
                .collect::<Vec<_>>()
                .join(" ")
        ));
    }
    let line = |name: &str, v: &[f64]| {
        format!(
            "{name:<28} {}\n",
            v.iter()
                .map(|x| format!("{x:+.6e}"))
                .collect::<Vec<_>>()
                .join(" ")
        )
    };
    out.push_str(&line("C(q, qd) qd (N m)", &c));
    out.push_str(&line("gravity torques (N m)", &gravity));
    out.push_str(&line("tau = M qdd + C qd + g (N m)", &tau));
    Ok(out)
}

/// The four outputs of [`run`].
struct Outputs<'a> {
    m: &'a [Vec<f64>],
    c: &'a [f64],
    gravity: &'a [f64],
    tau: &'a [f64],
}

/// [`CliError::Overflow`] for the first output entry that is not finite (finite inputs can
/// overflow: `C(q, qd) qd` is quadratic in `qd`, `M qdd` linear in `qdd`), naming the quantity,
/// the entry and the magnitudes of the inputs it depends on.
fn check_finite(
    robot: &Robot,
    out: &Outputs,
    q: &[f64],
    qd: &[f64],
    qdd: &[f64],
) -> Result<(), CliError> {
    let unit = joint_unit(robot);
    let joint = |i: usize| format!("joint {} ({})", i + 1, robot.joints()[i].name);
    let from_q = || match largest_prismatic(robot, q) {
        Some(x) => format!(
            "the joint positions or the robot's dimensions and masses are too large (largest \
             |q| of a prismatic joint = {x:e} m)"
        ),
        None => "the robot's dimensions and masses are too large".to_string(),
    };
    let velocities = format!("largest |qd| = {:e} {unit}/s", largest_abs(qd));
    let accelerations = format!("largest |qdd| = {:e} {unit}/s^2", largest_abs(qdd));
    for (i, row) in out.m.iter().enumerate() {
        if let Some(j) = first_non_finite(row) {
            return Err(CliError::Overflow {
                quantity: "M(q)",
                place: format!("entry ({}, {})", i + 1, j + 1),
                cause: from_q(),
            });
        }
    }
    if let Some(i) = first_non_finite(out.c) {
        return Err(CliError::Overflow {
            quantity: "C(q, qd) qd",
            place: joint(i),
            cause: format!("the velocities are too large ({velocities})"),
        });
    }
    if let Some(i) = first_non_finite(out.gravity) {
        return Err(CliError::Overflow {
            quantity: "the gravity torque",
            place: joint(i),
            cause: from_q(),
        });
    }
    if let Some(i) = first_non_finite(out.tau) {
        // M, C qd and g are finite here: M qdd or the sum overflowed.
        let cause = if largest_abs(qd) == 0.0 {
            format!("the accelerations are too large ({accelerations})")
        } else {
            format!("the velocities or accelerations are too large ({velocities}, {accelerations})")
        };
        return Err(CliError::Overflow {
            quantity: "tau = M qdd + C qd + g",
            place: joint(i),
            cause,
        });
    }
    Ok(())
}

/// The index of the first value that is not finite.
fn first_non_finite(values: &[f64]) -> Option<usize> {
    values.iter().position(|v| !v.is_finite())
}

/// The largest `|v|` (0 for none).
pub fn largest_abs(values: &[f64]) -> f64 {
    values.iter().fold(0.0, |a: f64, v| a.max(v.abs()))
}

/// The largest `|q|` of the prismatic joints (revolute angles cannot overflow a pose), or
/// `None` for a robot without prismatic joints.
pub fn largest_prismatic(robot: &Robot, q: &[f64]) -> Option<f64> {
    robot
        .joints()
        .iter()
        .zip(q)
        .filter(|(j, _)| j.kind == JointKind::Prismatic)
        .map(|(_, v)| v.abs())
        .reduce(f64::max)
}

/// The unit of the joint values: rad, m, or "rad or m" for a robot with both kinds of joint.
pub fn joint_unit(robot: &Robot) -> &'static str {
    let prismatic = robot
        .joints()
        .iter()
        .filter(|j| j.kind == JointKind::Prismatic)
        .count();
    match prismatic {
        0 => "rad",
        n if n == robot.dof() => "m",
        _ => "(rad or m)",
    }
}
