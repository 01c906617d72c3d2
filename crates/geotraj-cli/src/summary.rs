//! The plain-text summary of a planned trajectory.

use geotraj::geodesic::{joint_line_length, path_length, Geodesic, GuessUsed, SolvedBy};
use geotraj::metric::{Metric, MetricTerm};
use geotraj::time_optimal::Profile;
use geotraj::trajectory::{
    CartesianDeviation, DeviationTracker, PeakTracker, PeakValues, Trajectory, TrajectorySample,
};
use geotraj::{LimitKind, Limits, Robot};
use std::fmt::Write as _;
use std::time::Duration;

/// What was solved, for the summary.
pub struct PlanFacts<'a> {
    /// The robot.
    pub robot: &'a Robot,
    /// The metric.
    pub metric: &'a Metric,
    /// Integrator name and settings.
    pub integrator: String,
    /// The solved geodesic.
    pub geodesic: &'a Geodesic,
    /// What its samples show.
    pub samples: &'a SampleStats,
    /// Wall time of the boundary-value solve.
    pub solve_time: Duration,
    /// Wall time of the sampling.
    pub sample_time: Duration,
    /// Time law name.
    pub time_law: String,
    /// With the optimal time law: its profile and the limits it ran under.
    pub optimal: Option<(&'a Profile, Limits)>,
}

/// What the summary reports of the samples, gathered one sample at a time
/// ([`SampleStatsTracker`]), so that streamed samples need not be held.
#[derive(Clone, Debug)]
pub struct SampleStats {
    /// Joint names.
    pub joint_names: Vec<String>,
    /// Duration `T` (s).
    pub duration: f64,
    /// Number of samples.
    pub count: usize,
    /// The first sample's configuration.
    pub first_q: Vec<f64>,
    /// The last sample's configuration.
    pub last_q: Vec<f64>,
    /// Deviation of the tool from the straight line between its end poses.
    pub deviation: CartesianDeviation,
    /// Peak joint velocity, acceleration and jerk.
    pub peaks: PeakValues,
    /// Peak `|tau_i|` per joint (inverse dynamics; only when torques are tracked).
    pub torque: Vec<f64>,
    /// Peak tool speed (m/s), angular speed (rad/s) and per-axis acceleration (m/s^2).
    pub tool_peaks: (f64, f64, f64),
}

impl SampleStats {
    /// The statistics of an in-memory trajectory; torques with `torque`.
    pub fn of(robot: &Robot, trajectory: &Trajectory, torque: bool) -> SampleStats {
        let samples = &trajectory.samples;
        let last = samples.last().expect("a trajectory has samples");
        let mut tracker = SampleStatsTracker::new(robot, &samples[0], last, torque);
        for smp in samples {
            tracker.observe(smp);
        }
        tracker.finish(trajectory.duration)
    }
}

/// Gathers [`SampleStats`] sample by sample, in time order.
pub struct SampleStatsTracker<'a> {
    robot: &'a Robot,
    first_q: Vec<f64>,
    last_q: Vec<f64>,
    count: usize,
    deviation: DeviationTracker,
    peaks: PeakTracker,
    torque: Option<Vec<f64>>,
    tool_peaks: (f64, f64, f64),
}

impl<'a> SampleStatsTracker<'a> {
    /// For samples from `first` to `last` (which fix the ideal line); inverse dynamics per
    /// sample with `torque`.
    pub fn new(
        robot: &'a Robot,
        first: &TrajectorySample,
        last: &TrajectorySample,
        torque: bool,
    ) -> Self {
        SampleStatsTracker {
            robot,
            first_q: first.q.to_vec(),
            last_q: last.q.to_vec(),
            count: 0,
            deviation: DeviationTracker::new(first, last),
            peaks: PeakTracker::new(),
            torque: torque.then(|| vec![0.0; robot.dof()]),
            tool_peaks: (0.0, 0.0, 0.0),
        }
    }

    /// Takes the next sample.
    pub fn observe(&mut self, smp: &TrajectorySample) {
        self.count += 1;
        self.deviation.observe(smp);
        self.peaks.observe(smp);
        if let Some(torque) = &mut self.torque {
            let gravity = nalgebra::Vector3::new(0.0, 0.0, -9.81);
            if let Ok(tau) =
                geotraj::dynamics::inverse_dynamics(self.robot, &smp.q, &smp.qd, &smp.qdd, gravity)
            {
                for (t, v) in torque.iter_mut().zip(tau.iter()) {
                    *t = t.max(v.abs());
                }
            }
        }
        let (speed, angular, accel) = &mut self.tool_peaks;
        *speed = speed.max(smp.tool.velocity.linear.norm());
        *angular = angular.max(smp.tool.velocity.angular.norm());
        *accel = accel.max(smp.tool.acceleration.linear.amax());
    }

    /// The statistics of the samples observed, for a move of duration `T`.
    pub fn finish(self, duration: f64) -> SampleStats {
        SampleStats {
            joint_names: self.robot.joint_names(),
            duration,
            count: self.count,
            first_q: self.first_q,
            last_q: self.last_q,
            deviation: self.deviation.result(),
            peaks: self.peaks.result(),
            torque: self.torque.unwrap_or_default(),
            tool_peaks: self.tool_peaks,
        }
    }
}

/// What a limit binds, for the summary: "velocity of JT2", "tool speed".
pub fn binding_name(robot: &Robot, kind: LimitKind, joint: Option<usize>) -> String {
    match joint {
        Some(j) => format!("{kind} of {}", robot.joints()[j].name),
        None => kind.to_string(),
    }
}

/// The time-optimal law's lines: the limit binding on each phase.
fn phase_lines(s: &mut String, robot: &Robot, profile: &Profile) {
    for (k, p) in profile.phases().iter().enumerate() {
        let _ = writeln!(
            s,
            "{:<19} t {:.4}-{:.4} s, s {:.4}-{:.4}: {} limit binds",
            if k == 0 { "phases" } else { "" },
            p.t_start,
            p.t_end,
            p.s_start,
            p.s_end,
            binding_name(robot, p.kind, p.joint)
        );
    }
}

/// `" = 100.0 % of its velocity limit 1.5"` for a peak of joint `i` against `limit`.
fn of_limit(value: f64, kind: LimitKind, limit: Option<f64>) -> String {
    match limit {
        Some(l) => format!(", {:.4} % of its {kind} limit {l}", 100.0 * value / l),
        None => String::new(),
    }
}

/// The summary lines.
pub fn plan_summary(f: &PlanFacts) -> String {
    let traj = f.samples;
    let endpoint_error = traj
        .last_q
        .iter()
        .zip(f.geodesic.goal.iter())
        .fold(0.0f64, |m, (a, b)| m.max((a - b).abs()));
    let (length, spread) = path_length(f.robot, f.metric, &f.geodesic.path);
    let dev = traj.deviation;
    let peaks = traj.peaks;
    let names = &traj.joint_names;
    let rep = &f.geodesic.report;
    let guess = match rep.guess {
        GuessUsed::ClosedForm => "closed-form start (docs/design.md section 4)".to_string(),
        GuessUsed::JointLine => match &rep.guess_failure {
            Some(e) => format!("joint-line start; the closed-form start failed: {e}"),
            None => "joint-line start".to_string(),
        },
        GuessUsed::Given => "given start".to_string(),
        GuessUsed::Collocation => {
            "the initial velocity of a collocation polynomial that did not resolve this long move"
                .to_string()
        }
    };
    let mut s = String::new();
    let _ = writeln!(
        s,
        "robot               {} ({} joints)",
        f.robot.name(),
        f.robot.dof()
    );
    let _ = writeln!(s, "metric              {}", f.metric);
    match rep.method {
        SolvedBy::Shooting => {
            let _ = writeln!(s, "integrator          {}", f.integrator);
        }
        SolvedBy::Collocation { .. } => {
            let _ = writeln!(
                s,
                "solver              Chebyshev collocation (no integrator; see below)"
            );
        }
        SolvedBy::ClosedForm { .. } => {
            let _ = writeln!(
                s,
                "solver              closed form checked by collocation (no integrator; see below)"
            );
        }
    }
    match &f.optimal {
        Some((profile, _)) => {
            let _ = writeln!(
                s,
                "time law            optimal, T = {} s (the shortest rest-to-rest motion the \
                 limits allow; {} grid segments)",
                traj.duration,
                profile.u.len()
            );
            phase_lines(&mut s, f.robot, profile);
        }
        None => {
            let _ = writeln!(
                s,
                "time law            {}, T = {} s",
                f.time_law, traj.duration
            );
        }
    }
    let _ = writeln!(
        s,
        "endpoint error      {endpoint_error:.3e} rad (max over joints of |q(T) - goal|)"
    );
    // A lone kinetic term of weight 1 has a physical unit: its length is the integral of
    // sqrt(qd^T M qd) dt, in sqrt(kg m^2) = kg^1/2 m.
    let units = match f.metric.terms() {
        [t] if t.weight == 1.0 && matches!(t.term, MetricTerm::Kinetic) => {
            "kg^1/2 m, the integral of sqrt(qd^T M qd) dt"
        }
        _ => "metric units",
    };
    let line_length = joint_line_length(f.robot, f.metric, &traj.first_q, &f.geodesic.goal, 64);
    // The speed's spread relative to a zero speed is rounding over rounding.
    let speed = if line_length == 0.0 {
        "a zero-length move".to_string()
    } else {
        format!("speed varies by {spread:.1e} relative")
    };
    let _ = writeln!(s, "geodesic length     {length:.9e} ({units}; {speed})");
    let _ = writeln!(
        s,
        "joint-line length   {line_length:.9e} (the joint-space straight line in the same metric)"
    );
    let _ = writeln!(
        s,
        "line distance       {:.3e} m (largest distance of the tool from the straight segment)",
        dev.line_distance
    );
    let _ = writeln!(
        s,
        "line tracking       {:.3e} m (largest |p(t) - p0 - s(t) (p1 - p0)|)",
        dev.line_tracking
    );
    let _ = writeln!(
        s,
        "orientation error   {:.3e} rad (largest angle from exp(s log(R1 R0^T)) R0)",
        dev.orientation
    );
    let limits = f.optimal.as_ref().map(|(_, l)| l);
    let limit = |kind: LimitKind, j: usize| match kind {
        LimitKind::Velocity => limits.and_then(|l| l.velocity(j)),
        _ => limits.and_then(|l| l.acceleration(j)),
    };
    let _ = writeln!(
        s,
        "peak joint speed    {:.6} rad/s ({} at t = {:.3} s{})",
        peaks.velocity.0,
        names[peaks.velocity.1],
        peaks.velocity.2,
        of_limit(
            peaks.velocity.0,
            LimitKind::Velocity,
            limit(LimitKind::Velocity, peaks.velocity.1)
        )
    );
    let _ = writeln!(
        s,
        "peak joint accel    {:.6} rad/s^2 ({} at t = {:.3} s{})",
        peaks.acceleration.0,
        names[peaks.acceleration.1],
        peaks.acceleration.2,
        of_limit(
            peaks.acceleration.0,
            LimitKind::Acceleration,
            limit(LimitKind::Acceleration, peaks.acceleration.1)
        )
    );
    let _ = writeln!(
        s,
        "peak joint jerk     {:.6} rad/s^3 ({} at t = {:.3} s)",
        peaks.jerk.0, names[peaks.jerk.1], peaks.jerk.2
    );
    if let Some(l) = limits {
        peak_limit_lines(&mut s, f.robot, l, traj);
    }
    match rep.method {
        SolvedBy::Shooting => {
            let _ = writeln!(s, "newton iterations   {} ({guess})", rep.iterations);
            let _ = writeln!(
                s,
                "integration         {} steps, {} right-hand-side evaluations",
                rep.steps, rep.evaluations
            );
            if let Some(e) = rep.rk4_error_estimate {
                let _ = writeln!(s, "rk4 error estimate  {e:.3e} rad (step doubling)");
            }
        }
        SolvedBy::ClosedForm {
            degree,
            correction,
            tail,
        } => {
            let _ = writeln!(
                s,
                "closed form         the straight tool line by inverse kinematics at degree \
                 {degree} ({} evaluations), accepted as the geodesic",
                rep.evaluations
            );
            let _ = writeln!(
                s,
                "collocation error   {correction:.1e} correction, {tail:.1e} last Chebyshev \
                 coefficients (rad; endpoints exact)"
            );
        }
        SolvedBy::Collocation {
            degree,
            correction,
            tail,
            continuation_solves,
        } => {
            let how = match continuation_solves {
                0 => "from the joint line".to_string(),
                k => format!(
                    "by Newton with continuation in the goal ({k} solves; a long move, on which \
                     the iteration from the joint line did not contract)"
                ),
            };
            let _ = writeln!(
                s,
                "collocation         degree {degree}, {} iterations {how}, {} residual \
                 evaluations",
                rep.iterations, rep.evaluations
            );
            let _ = writeln!(
                s,
                "collocation error   {correction:.1e} last correction, {tail:.1e} last \
                 Chebyshev coefficients (rad; endpoints exact)"
            );
        }
    }
    for failure in &rep.failures {
        let _ = writeln!(
            s,
            "attempt failed      {}: {}",
            failure.attempt, failure.error
        );
    }
    let _ = writeln!(
        s,
        "solve time          {:.1} us (boundary-value problem)",
        f.solve_time.as_secs_f64() * 1e6
    );
    let _ = writeln!(
        s,
        "samples             {} in {:.2} ms",
        traj.count,
        f.sample_time.as_secs_f64() * 1e3
    );
    s
}

/// The peak of every limited quantity and the limit it reaches: per joint velocity,
/// acceleration and torque (inverse dynamics of the samples, gravity `-9.81` m/s^2 along z),
/// and the tool's speed, angular speed and per-axis acceleration.
fn peak_limit_lines(s: &mut String, robot: &Robot, limits: &Limits, traj: &SampleStats) {
    let torque = &traj.torque;
    let (speed, angular, accel) = traj.tool_peaks;
    for (j, t) in torque.iter().enumerate() {
        if let Some(l) = limits.torque(j) {
            let _ = writeln!(
                s,
                "peak torque         {t:.6} N m ({}{})",
                robot.joints()[j].name,
                of_limit(*t, LimitKind::Torque, Some(l))
            );
        }
    }
    for (name, value, kind, limit) in [
        (
            "peak tool speed ",
            speed,
            LimitKind::ToolSpeed,
            limits.max_tool_speed,
        ),
        (
            "peak tool ang spd",
            angular,
            LimitKind::ToolAngularSpeed,
            limits.max_tool_angular_speed,
        ),
        (
            "peak tool accel ",
            accel,
            LimitKind::ToolAcceleration,
            limits.max_tool_acceleration,
        ),
    ] {
        if limit.is_some() {
            let _ = writeln!(
                s,
                "{name:<19} {value:.6} {}{}",
                kind.unit(),
                of_limit(value, kind, limit).replacen(", ", " (", 1) + ")"
            );
        }
    }
}
