//! What a trajectory does in Cartesian space and against the joint limits.

use super::{Trajectory, TrajectorySample};
use crate::error::Error;
use crate::robot::Robot;
use nalgebra::{Rotation3, Vector3};

/// How far the tool strays from the straight line with uniformly turning orientation of
/// docs/design.md section 4: `p*(s) = p0 + s (p1 - p0)`, `R*(s) = exp(s log(R1 R0^T)) R0`.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct CartesianDeviation {
    /// Largest distance of the tool position from the segment `p0 p1` (m): the path's shape.
    pub line_distance: f64,
    /// Largest `|p(t) - p*(s(t))|` (m): shape and timing along the line.
    pub line_tracking: f64,
    /// Largest angle of `R*(s(t))^T R(t)` (rad).
    pub orientation: f64,
}

/// The deviation of `trajectory` from the ideal line between its first and last tool poses.
pub fn cartesian_deviation(trajectory: &Trajectory) -> CartesianDeviation {
    let first = &trajectory.samples[0];
    let last = trajectory.samples.last().expect("non-empty");
    let mut tracker = DeviationTracker::new(first, last);
    for smp in &trajectory.samples {
        tracker.observe(smp);
    }
    tracker.result()
}

/// [`cartesian_deviation`] one sample at a time (for samples that are streamed, not held):
/// built from the first and last samples, which fix the line, then fed every sample.
#[derive(Clone, Copy, Debug)]
pub struct DeviationTracker {
    p0: Vector3<f64>,
    d: Vector3<f64>,
    len2: f64,
    r0: Rotation3<f64>,
    axis_angle: Vector3<f64>,
    out: CartesianDeviation,
}

impl DeviationTracker {
    /// The line from `first`'s tool pose to `last`'s.
    pub fn new(first: &TrajectorySample, last: &TrajectorySample) -> DeviationTracker {
        let (p0, p1) = (first.tool.position, last.tool.position);
        let r0 = Rotation3::from_matrix_unchecked(first.tool.rotation);
        let r1 = Rotation3::from_matrix_unchecked(last.tool.rotation);
        let d = p1 - p0;
        DeviationTracker {
            p0,
            d,
            len2: d.norm_squared(),
            r0,
            axis_angle: (r1 * r0.inverse()).scaled_axis(),
            out: CartesianDeviation {
                line_distance: 0.0,
                line_tracking: 0.0,
                orientation: 0.0,
            },
        }
    }

    /// Takes one sample into the maxima.
    pub fn observe(&mut self, smp: &TrajectorySample) {
        let (p0, d) = (self.p0, self.d);
        let p = smp.tool.position;
        let u = if self.len2 > 0.0 {
            ((p - p0).dot(&d) / self.len2).clamp(0.0, 1.0)
        } else {
            0.0
        };
        let out = &mut self.out;
        out.line_distance = out.line_distance.max((p - (p0 + u * d)).norm());
        out.line_tracking = out.line_tracking.max((p - (p0 + smp.s * d)).norm());
        let ideal = Rotation3::from_scaled_axis(self.axis_angle * smp.s) * self.r0;
        let err = ideal.inverse() * Rotation3::from_matrix_unchecked(smp.tool.rotation);
        out.orientation = out.orientation.max(rotation_angle(&err));
    }

    /// The deviation over the samples observed.
    pub fn result(&self) -> CartesianDeviation {
        self.out
    }
}

/// The angle of a rotation, accurate also for tiny angles: `atan2(|vee(R - R^T)| / 2,
/// (tr R - 1) / 2)` (an `acos` of the trace alone loses half the digits near 0).
pub fn rotation_angle(r: &Rotation3<f64>) -> f64 {
    let m = r.matrix();
    let sin = 0.5
        * Vector3::new(
            m[(2, 1)] - m[(1, 2)],
            m[(0, 2)] - m[(2, 0)],
            m[(1, 0)] - m[(0, 1)],
        )
        .norm();
    let cos = 0.5 * (m.trace() - 1.0);
    sin.atan2(cos)
}

/// Largest absolute joint velocity, acceleration and jerk, with the joint (0-based) and time.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct PeakValues {
    /// `(value, joint, t)` of the largest `|qd|`.
    pub velocity: (f64, usize, f64),
    /// `(value, joint, t)` of the largest `|qdd|`.
    pub acceleration: (f64, usize, f64),
    /// `(value, joint, t)` of the largest `|qddd|`.
    pub jerk: (f64, usize, f64),
    /// `integral |qddd|^2 dt` by the trapezoidal rule (rad^2 / s^5): the smoothness measure of
    /// the paper's ref. \[2\].
    pub integrated_squared_jerk: f64,
}

/// The peaks of a trajectory's joint derivatives.
pub fn peak_joint_values(trajectory: &Trajectory) -> PeakValues {
    let mut tracker = PeakTracker::new();
    for smp in &trajectory.samples {
        tracker.observe(smp);
    }
    tracker.result()
}

/// [`peak_joint_values`] one sample at a time, in time order (for streamed samples).
#[derive(Clone, Copy, Debug)]
pub struct PeakTracker {
    out: PeakValues,
    /// `(t, |qddd|^2)` of the previous sample, for the trapezoidal rule.
    prev: Option<(f64, f64)>,
}

impl Default for PeakTracker {
    fn default() -> Self {
        PeakTracker::new()
    }
}

impl PeakTracker {
    /// No samples yet: every peak zero.
    pub fn new() -> PeakTracker {
        PeakTracker {
            out: PeakValues {
                velocity: (0.0, 0, 0.0),
                acceleration: (0.0, 0, 0.0),
                jerk: (0.0, 0, 0.0),
                integrated_squared_jerk: 0.0,
            },
            prev: None,
        }
    }

    /// Takes the next sample (in time order) into the peaks and the jerk integral.
    pub fn observe(&mut self, smp: &TrajectorySample) {
        let out = &mut self.out;
        for (slot, values) in [
            (&mut out.velocity, &smp.qd),
            (&mut out.acceleration, &smp.qdd),
            (&mut out.jerk, &smp.qddd),
        ] {
            for (i, v) in values.iter().enumerate() {
                if v.abs() > slot.0 {
                    *slot = (v.abs(), i, smp.t);
                }
            }
        }
        let j2 = smp.qddd.dot(&smp.qddd);
        if let Some((t0, j0)) = self.prev {
            out.integrated_squared_jerk += 0.5 * (j0 + j2) * (smp.t - t0);
        }
        self.prev = Some((smp.t, j2));
    }

    /// The peaks over the samples observed.
    pub fn result(&self) -> PeakValues {
        self.out
    }
}

/// Checks every sample against the position and velocity limits; the first violation (in time)
/// is an [`Error::LimitViolation`] naming the joint, the time and the value.
pub fn check_limits(robot: &Robot, trajectory: &Trajectory) -> Result<(), Error> {
    check_joint_limits(robot, trajectory, true)
}

/// Checks every sample against the position limits only (the time-optimal law checks its own
/// velocity limits, which may override the robot's).
pub fn check_position_limits(robot: &Robot, trajectory: &Trajectory) -> Result<(), Error> {
    check_joint_limits(robot, trajectory, false)
}

fn check_joint_limits(robot: &Robot, trajectory: &Trajectory, velocity: bool) -> Result<(), Error> {
    for smp in &trajectory.samples {
        check_sample_limits(robot, smp, velocity)?;
    }
    Ok(())
}

/// Checks one sample against the position limits and, with `velocity`, the velocity limits
/// (what [`check_limits`] and [`check_position_limits`] do for each sample in turn): an
/// [`Error::LimitViolation`] naming the first joint out of its limits.
pub fn check_sample_limits(
    robot: &Robot,
    smp: &TrajectorySample,
    velocity: bool,
) -> Result<(), Error> {
    for (i, joint) in robot.joints().iter().enumerate() {
        let l = &joint.limits;
        if !l.contains(smp.q[i]) {
            let bound = if smp.q[i] < l.lower { l.lower } else { l.upper };
            return Err(Error::LimitViolation {
                kind: "position",
                joint: i + 1,
                name: joint.name.clone(),
                t: smp.t,
                value: smp.q[i],
                limit: bound,
            });
        }
        if let Some(vmax) = l.velocity.filter(|_| velocity) {
            if smp.qd[i].abs() > vmax {
                return Err(Error::LimitViolation {
                    kind: "velocity",
                    joint: i + 1,
                    name: joint.name.clone(),
                    t: smp.t,
                    value: smp.qd[i],
                    limit: vmax,
                });
            }
        }
    }
    Ok(())
}
