//! The Cartesian straight line with SLERP orientation, by numerical inverse kinematics at every
//! sample, seeded with the previous sample's solution: what MoveIt's Pilz `LIN` planner and the
//! Robotics Toolbox's `ctraj` + `ikine` do.
//!
//! Tool pose at line parameter `s`: `p(s) = p0 + s (p1 - p0)`,
//! `R(s) = exp(s log(R1 R0^T)) R0` (constant angular velocity about a fixed world axis; the
//! SLERP of the two orientations). `s = s(t)` comes from the time law. The joint velocity,
//! acceleration and jerk are **finite differences** of the sampled joint positions
//! ([`super::differentiate`], applied once, twice and three times), as such tools obtain them;
//! the tool's velocity, acceleration and jerk follow from them by the kinematics. Each
//! difference amplifies the IK's residual (about 1e-11 rad at the default 1e-12 tolerances)
//! by `1 / h`: on the paper's move at 1 kHz the joint acceleration is within ~1e-5 rad/s^2 of
//! the exact one and the jerk within ~1e-2 rad/s^3 inside, worse at the two ends where the
//! stencils are one-sided.
//!
//! With the uniform time law this is the motion of the pose-metric geodesic of a regular
//! 6-joint move (docs/design.md section 4): at the samples the two agree to the inverse
//! kinematics' tolerance.

use super::finite_differences::differentiate;
use super::joint_interpolation::tool_sample;
use crate::error::{Error, LineBreak};
use crate::ik::{numerical_ik, rotation_log, NumericalIkOptions};
use crate::kinematics::forward_kinematics;
use crate::linalg::JointVector;
use crate::robot::Robot;
use crate::trajectory::{SamplingOptions, Trajectory, TrajectorySample};
use nalgebra::{IsometryMatrix3, Rotation3, Translation3};

/// Options of [`cartesian_line`].
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct CartesianLineOptions {
    /// The inverse kinematics at every sample. Default: tolerances `1e-12` m and `1e-12` rad
    /// (tight, so that finite differences of the solutions are smooth), 200 iterations.
    pub ik: NumericalIkOptions,
    /// Largest change of a joint between consecutive samples (rad or m); a larger one is a
    /// branch jump near a singularity and an error. Default 0.2.
    pub max_joint_step: f64,
}

impl Default for CartesianLineOptions {
    fn default() -> Self {
        CartesianLineOptions {
            ik: NumericalIkOptions {
                position_tolerance: 1e-12,
                angle_tolerance: 1e-12,
                ..Default::default()
            },
            max_joint_step: 0.2,
        }
    }
}

/// The straight line from the tool pose at `q0` to `goal`, sampled per `sampling` (duration,
/// rate and time law `s(t)`), with numerical IK at each sample seeded with the previous
/// solution (the first with `q0`). See the module docs of `baselines::cartesian_line`.
///
/// Errors: an invalid start (length, finite, limits) or sampling; [`Error::InvalidParameter`]
/// for a non-positive `max_joint_step`; [`Error::CartesianLineBroken`] with the time when the
/// IK fails at a sample or jumps by more than `max_joint_step`.
pub fn cartesian_line(
    robot: &Robot,
    q0: &[f64],
    goal: &IsometryMatrix3<f64>,
    sampling: &SamplingOptions,
    options: &CartesianLineOptions,
) -> Result<Trajectory, Error> {
    let q0 = robot.check_configuration("start", q0)?;
    sampling.validate()?;
    if options.max_joint_step.is_nan() || options.max_joint_step <= 0.0 {
        return Err(Error::InvalidParameter {
            name: "max_joint_step",
            requirement: "positive",
            value: options.max_joint_step,
        });
    }
    let start = forward_kinematics(robot, &q0);
    let (p0, r0) = (start.translation.vector, start.rotation);
    let dp = goal.translation.vector - p0;
    let axis_angle = rotation_log((goal.rotation * r0.inverse()).matrix());
    let times = sampling.times();
    let mut qs: Vec<JointVector> = Vec::with_capacity(times.len());
    let mut ss: Vec<f64> = Vec::with_capacity(times.len());
    let mut seed = q0;
    for &t in &times {
        let s = sampling.time_law.phase(t, sampling.duration).s;
        let pose = IsometryMatrix3::from_parts(
            Translation3::from(p0 + dp * s),
            Rotation3::from_scaled_axis(axis_angle * s) * r0,
        );
        let broken = |cause| Error::CartesianLineBroken { t, s, cause };
        let sol = numerical_ik(robot, &pose, &seed, &options.ik)
            .map_err(|e| broken(LineBreak::Ik(Box::new(e))))?;
        if let Some((joint, step)) = sol
            .q
            .sub(&seed)
            .iter()
            .enumerate()
            .map(|(j, d)| (j + 1, d.abs()))
            .find(|(_, d)| *d > options.max_joint_step)
        {
            return Err(broken(LineBreak::JointJump {
                joint,
                step,
                limit: options.max_joint_step,
            }));
        }
        seed = sol.q;
        qs.push(sol.q);
        ss.push(s);
    }
    let qd = differentiate(&times, &qs);
    let qdd = differentiate(&times, &qd);
    let qddd = differentiate(&times, &qdd);
    let samples = (0..times.len())
        .map(|k| TrajectorySample {
            t: times[k],
            s: ss[k],
            q: qs[k],
            qd: qd[k],
            qdd: qdd[k],
            qddd: qddd[k],
            tool: tool_sample(robot, &qs[k], &qd[k], &qdd[k], &qddd[k]),
        })
        .collect();
    Ok(Trajectory {
        joint_names: robot.joint_names(),
        duration: sampling.duration,
        samples,
    })
}
