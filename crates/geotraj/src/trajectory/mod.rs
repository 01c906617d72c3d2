//! Trajectories: a geodesic path and a time law sampled at a rate, with joint position,
//! velocity, acceleration and jerk and the tool's pose, velocity, acceleration and jerk.
//!
//! With `q(t) = gamma(s(t))`:
//! `qd = gamma' s'`, `qdd = gamma'' s'^2 + gamma' s''`,
//! `qddd = gamma''' s'^3 + 3 gamma'' s' s'' + gamma' s'''`, where `gamma'' = -G^{-1} b` (eq. 5)
//! and `gamma'''` is its exact derivative ([`crate::metric::geodesic_jerk`]).
//!
//! [`Sampler`] yields the samples one at a time (for streaming to a file: memory `O(1)` in the
//! sample count, capped by [`MAX_STREAMED_SAMPLES`]); [`sample_trajectory`] collects them into
//! a [`Trajectory`] (capped by [`MAX_SAMPLES`]); [`CsvWriter`] and [`JsonWriter`] write them.

mod csv;
mod hermite;
mod json;
mod report;
mod sampler;

pub use csv::{csv_header, csv_line_bound, write_csv, CsvWriter};
pub use json::{ros_duration, write_json, JsonWriter};
pub use report::{
    cartesian_deviation, check_limits, check_position_limits, check_sample_limits,
    peak_joint_values, rotation_angle, CartesianDeviation, DeviationTracker, PeakTracker,
    PeakValues,
};
pub use sampler::Sampler;

use crate::error::Error;
use crate::geodesic::{Geodesic, Guards};
use crate::kinematics::{forward_kinematics, SpatialVector, ToolMotion};
use crate::linalg::{JointVector, MAX_JOINTS};
use crate::metric::{geodesic_derivatives, Metric};
use crate::robot::Robot;
use crate::time_law::{check_duration, Phase, TimeLaw};

use nalgebra::{Matrix3, Vector3};

/// The tool frame at one sample (world frame, SI units).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct ToolSample {
    /// Position `P` (m).
    pub position: Vector3<f64>,
    /// Rotation `R = [n o a]` (columns).
    pub rotation: Matrix3<f64>,
    /// Linear (m/s) and angular (rad/s) velocity.
    pub velocity: SpatialVector,
    /// Linear (m/s^2) and angular (rad/s^2) acceleration.
    pub acceleration: SpatialVector,
    /// Linear (m/s^3) and angular (rad/s^3) jerk.
    pub jerk: SpatialVector,
}

/// One sample of a trajectory.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct TrajectorySample {
    /// Time (s).
    pub t: f64,
    /// Path parameter `s(t)`.
    pub s: f64,
    /// Joint position.
    pub q: JointVector,
    /// Joint velocity.
    pub qd: JointVector,
    /// Joint acceleration.
    pub qdd: JointVector,
    /// Joint jerk.
    pub qddd: JointVector,
    /// The tool.
    pub tool: ToolSample,
}

/// A sampled trajectory.
#[derive(Clone, Debug, PartialEq)]
pub struct Trajectory {
    /// Joint names, base to tip.
    pub joint_names: Vec<String>,
    /// Duration `T` (s).
    pub duration: f64,
    /// Samples at `t = k / rate`, and at `T`.
    pub samples: Vec<TrajectorySample>,
}

/// The most samples an in-memory trajectory ([`Trajectory`], [`sample_trajectory`]) may have
/// (`duration x rate`, checked by [`SamplingOptions::validate`] before anything is allocated):
/// a 1000 s move at 1 kHz. A [`TrajectorySample`] takes `size_of::<TrajectorySample>()` bytes
/// (about 0.6 kB) in memory.
pub const MAX_SAMPLES: usize = 1_000_000;

/// The most samples a streamed trajectory ([`Sampler::streamed`], written sample by sample
/// to a file) may have, checked by [`SamplingOptions::validate_streamed`]: a 10^5 s move at
/// 10 kHz. Memory stays `O(1)` in the sample count; the bound keeps a mistyped rate from
/// running for hours (at about 1 us and 0.7 kB of CSV per sample, 10^9 samples are about
/// 17 min and 700 GB, which a writer must also check against the free disk space).
pub const MAX_STREAMED_SAMPLES: usize = 1_000_000_000;

/// How to turn a path into samples.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct SamplingOptions {
    /// Duration `T` (s), positive.
    pub duration: f64,
    /// Sample rate (Hz), positive.
    pub rate: f64,
    /// The time law.
    pub time_law: TimeLaw,
}

impl SamplingOptions {
    /// Uniform time law at `rate` Hz over `duration` s.
    pub fn uniform(duration: f64, rate: f64) -> Self {
        SamplingOptions {
            duration,
            rate,
            time_law: TimeLaw::Uniform,
        }
    }

    /// Checks duration and rate, and that the sample count `duration x rate` is at most
    /// [`MAX_SAMPLES`] (the cap for a trajectory held in memory).
    pub fn validate(&self) -> Result<(), Error> {
        self.validate_with_cap(MAX_SAMPLES, "at most 1000000 (MAX_SAMPLES) for a trajectory held in memory; a trajectory written to a file streams and may have up to 1000000000 (MAX_STREAMED_SAMPLES)")
    }

    /// As [`SamplingOptions::validate`], with the streaming cap [`MAX_STREAMED_SAMPLES`].
    pub fn validate_streamed(&self) -> Result<(), Error> {
        self.validate_with_cap(
            MAX_STREAMED_SAMPLES,
            "at most 1000000000 (MAX_STREAMED_SAMPLES) for a streamed trajectory",
        )
    }

    fn validate_with_cap(&self, cap: usize, requirement: &'static str) -> Result<(), Error> {
        if self.time_law == TimeLaw::Optimal {
            return Err(Error::InvalidParameter {
                name: "time law optimal",
                requirement: "computed from limits by the planner or \
                              time_optimal::time_optimal_trajectory, not sampled at a given \
                              duration (value: the duration given)",
                value: self.duration,
            });
        }
        check_duration(self.duration)?;
        Error::require_positive("sample rate", "positive and finite (Hz)", self.rate)?;
        // Checked before any allocation or any sampling.
        if self.duration * self.rate > cap as f64 {
            return Err(Error::InvalidParameter {
                name: "number of samples (duration x rate)",
                requirement,
                value: self.duration * self.rate,
            });
        }
        Ok(())
    }

    /// `floor(T rate (1 + 1e-12))`: the index of the last sample at `k / rate`.
    fn last_index(&self) -> usize {
        (self.duration * self.rate * (1.0 + 1e-12)).floor() as usize
    }

    /// True when `T` is itself a sample `k / rate` (to 1e-9 relative): it then replaces it.
    fn ends_on_grid(&self) -> bool {
        let last = self.last_index() as f64 / self.rate;
        (self.duration - last).abs() <= 1e-9 * self.duration
    }

    /// The number of samples: `m + 1` with `m = floor(T rate)` when `T = m / rate`, else
    /// `m + 2` (the samples `k / rate` for `k <= m`, then `T`). Call after
    /// [`SamplingOptions::validate`] (a valid duration and rate).
    pub fn sample_count(&self) -> usize {
        self.last_index() + if self.ends_on_grid() { 1 } else { 2 }
    }

    /// The time of sample `k` (`k < sample_count()`): `k / rate`, and `T` for the last one.
    pub fn time(&self, k: usize) -> f64 {
        if k + 1 >= self.sample_count() {
            self.duration
        } else {
            k as f64 / self.rate
        }
    }

    /// The sample times `k / rate` in `[0, T]`, with `T` last ([`SamplingOptions::time`]).
    pub fn times(&self) -> Vec<f64> {
        (0..self.sample_count()).map(|k| self.time(k)).collect()
    }
}

/// The geodesic and the tool at one path parameter, derivatives with respect to `s`.
#[derive(Clone, Copy, Debug)]
pub(crate) struct PathPoint {
    pub(crate) q: JointVector,
    pub(crate) v: JointVector,
    pub(crate) a: JointVector,
    pub(crate) j: JointVector,
    pub(crate) tool: ToolMotion,
}

/// The exact [`PathPoint`] at `s`: the dense path's `(q, v)`, then acceleration, jerk and tool
/// motion from [`geodesic_derivatives`].
fn exact_point(
    robot: &Robot,
    metric: &Metric,
    geodesic: &Geodesic,
    guards: &Guards,
    s: f64,
) -> Result<PathPoint, Error> {
    let y = geodesic.path.eval(s);
    let d = geodesic_derivatives(robot, metric, &y.q, &y.v, guards.singular_threshold).map_err(
        |e| Error::SingularMetric {
            s,
            q: y.q.to_vec(),
            reciprocal_condition: e.reciprocal_condition,
            threshold: guards.singular_threshold,
        },
    )?;
    Ok(PathPoint {
        q: y.q,
        v: y.v,
        a: d.acceleration,
        j: d.jerk,
        tool: d.tool,
    })
}

/// The sample at `t` from the path point at `s(t)`, by the chain rule of the time law with
/// `s1, s2, s3` the time derivatives of `s`: `qd = v s1`, `qdd = a s1^2 + v s2`,
/// `qddd = j s1^3 + 3 a s1 s2 + v s3`, and the same for the tool's velocity, acceleration and
/// jerk; position and rotation by forward kinematics.
#[inline]
pub(crate) fn assemble(
    robot: &Robot,
    t: f64,
    duration: f64,
    phase: &Phase,
    p: &PathPoint,
    guards: &Guards,
) -> Result<TrajectorySample, Error> {
    let (s1, s2, s3) = (phase.ds, phase.dds, phase.ddds);
    let n = robot.dof();
    // On all lanes (zero past `n`, and zero times a finite rate stays zero): fixed-size loops.
    let (v, a, j) = (p.v.lanes(), p.a.lanes(), p.j.lanes());
    let qd = JointVector::from_lanes(n, &std::array::from_fn::<f64, MAX_JOINTS, _>(|i| v[i] * s1));
    let qdd = JointVector::from_lanes(
        n,
        &std::array::from_fn::<f64, MAX_JOINTS, _>(|i| a[i] * s1 * s1 + v[i] * s2),
    );
    let qddd = JointVector::from_lanes(
        n,
        &std::array::from_fn::<f64, MAX_JOINTS, _>(|i| {
            j[i] * s1 * s1 * s1 + 3.0 * a[i] * s1 * s2 + v[i] * s3
        }),
    );
    let chain = |v: &Vector3<f64>, a: &Vector3<f64>, j: &Vector3<f64>| {
        [
            v * s1,
            v * s2 + a * (s1 * s1),
            v * s3 + a * (3.0 * s1 * s2) + j * (s1 * s1 * s1),
        ]
    };
    let (pv, pa, pj) = (&p.tool.velocity, &p.tool.acceleration, &p.tool.jerk);
    let [vl, al, jl] = chain(&pv.linear, &pa.linear, &pj.linear);
    let [va, aa, ja] = chain(&pv.angular, &pa.angular, &pj.angular);
    let pose = forward_kinematics(robot, &p.q);
    let sample = TrajectorySample {
        t,
        s: phase.s,
        q: p.q,
        qd,
        qdd,
        qddd,
        tool: ToolSample {
            position: pose.translation.vector,
            rotation: *pose.rotation.matrix(),
            velocity: SpatialVector {
                linear: vl,
                angular: va,
            },
            acceleration: SpatialVector {
                linear: al,
                angular: aa,
            },
            jerk: SpatialVector {
                linear: jl,
                angular: ja,
            },
        },
    };
    if ![sample.q, sample.qd, sample.qdd, sample.qddd]
        .iter()
        .all(|v| v.is_finite())
    {
        if [p.q, p.v, p.a, p.j].iter().all(|v| v.is_finite()) {
            // The path is fine; its time derivatives, which scale as 1/T, 1/T^2 and 1/T^3,
            // overflow.
            return Err(Error::InvalidParameter {
                name: "duration (s)",
                requirement: "long enough that the joint velocities, accelerations and jerks \
                              stay finite (they scale as 1/T, 1/T^2 and 1/T^3)",
                value: duration,
            });
        }
        return Err(Error::SingularMetric {
            s: phase.s,
            q: p.q.to_vec(),
            reciprocal_condition: 0.0,
            threshold: guards.singular_threshold,
        });
    }
    Ok(sample)
}

/// One sample of `geodesic` at time `t`, every derivative evaluated exactly there (the
/// reference for [`sample_trajectory`], which interpolates between exact values).
pub fn sample_at(
    robot: &Robot,
    metric: &Metric,
    geodesic: &Geodesic,
    options: &SamplingOptions,
    guards: &Guards,
    t: f64,
) -> Result<TrajectorySample, Error> {
    let phase = options.time_law.phase(t, options.duration);
    let point = exact_point(robot, metric, geodesic, guards, phase.s)?;
    assemble(robot, t, options.duration, &phase, &point, guards)
}

/// One integrator step with the Hermite interpolants of the path and of the tool's motion.
struct StepInterpolant {
    s0: f64,
    h: f64,
    /// Septic Hermite coefficients through `(q, v, a, j)` at both ends, by power:
    /// `joints[k][i]` is the coefficient of `theta^k` of joint `i`.
    joints: [[f64; MAX_JOINTS]; 8],
    /// Quintic Hermite coefficients of the tool's velocity along the path through its
    /// velocity, acceleration and jerk at both ends, by power: `tool[k][c]` for component `c`
    /// (linear x, y, z, then angular; two zero lanes pad it to a multiple of four).
    tool: [[f64; 8]; 6],
}

/// Component `k` (linear x, y, z, angular x, y, z) of the tool's velocity, acceleration, jerk.
fn tool_component(m: &ToolMotion, k: usize) -> [f64; 3] {
    let pick = |v: &SpatialVector| if k < 3 { v.linear[k] } else { v.angular[k - 3] };
    [pick(&m.velocity), pick(&m.acceleration), pick(&m.jerk)]
}

impl StepInterpolant {
    fn new(n: usize, s0: f64, h: f64, a: &PathPoint, b: &PathPoint) -> StepInterpolant {
        let mut out = StepInterpolant {
            s0,
            h,
            joints: [[0.0; MAX_JOINTS]; 8],
            tool: [[0.0; 8]; 6],
        };
        for i in 0..n {
            let c = hermite::septic(
                h,
                [a.q[i], a.v[i], a.a[i], a.j[i]],
                [b.q[i], b.v[i], b.a[i], b.j[i]],
            );
            for (k, ck) in c.into_iter().enumerate() {
                out.joints[k][i] = ck;
            }
        }
        for m in 0..6 {
            let c = hermite::quintic(h, tool_component(&a.tool, m), tool_component(&b.tool, m));
            for (k, ck) in c.into_iter().enumerate() {
                out.tool[k][m] = ck;
            }
        }
        out
    }

    #[inline]
    fn point(&self, n: usize, s: f64) -> PathPoint {
        let theta = (s - self.s0) / self.h;
        // Lanes past `n` have zero coefficients, hence zero values.
        let [q, v, a, j]: [[f64; MAX_JOINTS]; 4] =
            hermite::evaluate_many(&self.joints, n, theta, self.h);
        let [tv, ta, tj]: [[f64; 8]; 3] = hermite::evaluate_many(&self.tool, 6, theta, self.h);
        let spatial = |x: &[f64; 8]| SpatialVector {
            linear: Vector3::new(x[0], x[1], x[2]),
            angular: Vector3::new(x[3], x[4], x[5]),
        };
        PathPoint {
            q: JointVector::from_lanes(n, &q),
            v: JointVector::from_lanes(n, &v),
            a: JointVector::from_lanes(n, &a),
            j: JointVector::from_lanes(n, &j),
            tool: ToolMotion {
                velocity: spatial(&tv),
                acceleration: spatial(&ta),
                jerk: spatial(&tj),
            },
        }
    }
}

/// The path `s -> (q, dq/ds, d2q/ds2, d3q/ds3)` and the tool's motion along it, exact at the
/// integrator's step boundaries and septic (joints) or quintic (tool) Hermite in between (see
/// [`sample_trajectory`]): what sampling and the time-optimal law evaluate the path with.
pub(crate) struct PathInterpolant<'a> {
    n: usize,
    steps: Vec<StepInterpolant>,
    /// On a fixed-step path (RK4), every point is evaluated exactly instead (see
    /// [`PathInterpolant::new`]).
    exact: Option<ExactPath<'a>>,
}

/// What [`exact_point`] needs.
struct ExactPath<'a> {
    robot: &'a Robot,
    metric: &'a Metric,
    geodesic: &'a Geodesic,
    guards: &'a Guards,
}

impl<'a> PathInterpolant<'a> {
    /// The interpolant of `geodesic`, from exact points at its interpolation nodes.
    pub(crate) fn new(
        robot: &'a Robot,
        metric: &'a Metric,
        geodesic: &'a Geodesic,
        guards: &'a Guards,
    ) -> Result<PathInterpolant<'a>, Error> {
        let n = robot.dof();
        if geodesic.path.has_equal_steps() {
            // A fixed step leaves a local error O(h^5) in its end state, which the exact
            // derivatives there do not share: Hermite pieces between such nodes carry a jerk
            // error O(h^5 / h^3) that no step count removes (up to 1e-4 of the peak jerk).
            // Every point is evaluated exactly instead, on the integrator's own dense output.
            return Ok(PathInterpolant {
                n,
                steps: Vec::new(),
                exact: Some(ExactPath {
                    robot,
                    metric,
                    geodesic,
                    guards,
                }),
            });
        }
        // The nodes are the integrator's own points: there (q, v) carry the integration's full
        // accuracy (the dense output in between is less accurate, and differentiating it would
        // amplify that). A collocation polynomial is exact everywhere; its nodes are refined.
        let grid = geodesic.path.interpolation_nodes();
        let nodes = grid
            .iter()
            .map(|&s| exact_point(robot, metric, geodesic, guards, s))
            .collect::<Result<Vec<_>, _>>()?;
        let steps = grid
            .windows(2)
            .zip(nodes.windows(2))
            .map(|(s, p)| StepInterpolant::new(n, s[0], s[1] - s[0], &p[0], &p[1]))
            .collect();
        Ok(PathInterpolant {
            n,
            steps,
            exact: None,
        })
    }

    /// The interpolant through exact points `nodes` at the increasing parameters `grid`
    /// (from 0 to 1): septic Hermite joints and quintic Hermite tool motion between them, as
    /// between an integrator's steps (a path known pointwise, such as a program's arc).
    pub(crate) fn from_points(n: usize, grid: &[f64], nodes: &[PathPoint]) -> PathInterpolant<'a> {
        let steps = grid
            .windows(2)
            .zip(nodes.windows(2))
            .map(|(s, p)| StepInterpolant::new(n, s[0], s[1] - s[0], &p[0], &p[1]))
            .collect();
        PathInterpolant {
            n,
            steps,
            exact: None,
        }
    }

    /// The path point at `s`, clamped to `[0, 1]`. Errors: those of [`exact_point`] on a
    /// fixed-step path (a singular metric at `s`).
    pub(crate) fn point(&self, s: f64) -> Result<PathPoint, Error> {
        let s = s.clamp(0.0, 1.0);
        if let Some(e) = &self.exact {
            return exact_point(e.robot, e.metric, e.geodesic, e.guards, s);
        }
        let k = self
            .steps
            .partition_point(|st| st.s0 <= s)
            .saturating_sub(1);
        Ok(self.steps[k].point(self.n, s))
    }

    /// As [`PathInterpolant::point`], the step searched from `cursor` (the step of the
    /// previous call) forward, and `cursor` set to it: `O(1)` amortized along increasing `s`,
    /// a binary search when `s` lies before the cursor's step. The step found, hence the
    /// value, is the one [`PathInterpolant::point`] finds.
    #[inline]
    pub(crate) fn point_near(&self, s: f64, cursor: &mut usize) -> Result<PathPoint, Error> {
        let s = s.clamp(0.0, 1.0);
        if self.exact.is_some() {
            return self.point(s);
        }
        let mut k = (*cursor).min(self.steps.len() - 1);
        if self.steps[k].s0 > s {
            k = self
                .steps
                .partition_point(|st| st.s0 <= s)
                .saturating_sub(1);
        } else {
            while k + 1 < self.steps.len() && self.steps[k + 1].s0 <= s {
                k += 1;
            }
        }
        *cursor = k;
        Ok(self.steps[k].point(self.n, s))
    }
}

/// Samples `geodesic` over `[0, T]` at `options.rate`, with all derivatives.
///
/// Acceleration, jerk and the tool's motion are evaluated exactly (as by [`sample_at`]) at the
/// integrator's step boundaries (collocation: [`crate::geodesic::GeodesicPath::interpolation_nodes`]); in between, each joint follows the septic Hermite polynomial
/// through `(q, dq/ds, d2q/ds2, d3q/ds3)` at both ends of its step, and the tool's velocity the
/// quintic one through its velocity, acceleration and jerk (errors `O(h^8)` in `q` and `O(h^5)`
/// in the jerk for a step of length `h`; `tests/sampling.rs` holds them against [`sample_at`]).
/// Position and rotation are forward kinematics of the interpolated `q`. A fixed-step (RK4)
/// path is evaluated exactly at every sample instead, as by [`sample_at`], so that its jerk
/// is the derivative of its acceleration (to about 1e-9 of the peak jerk).
pub fn sample_trajectory(
    robot: &Robot,
    metric: &Metric,
    geodesic: &Geodesic,
    options: &SamplingOptions,
    guards: &Guards,
) -> Result<Trajectory, Error> {
    let sampler = Sampler::new(robot, metric, geodesic, options, guards)?;
    let mut samples = Vec::with_capacity(sampler.sample_count());
    sampler.try_for_each_sample(|s| {
        samples.push(*s);
        Ok::<(), Error>(())
    })?;
    Ok(Trajectory {
        joint_names: robot.joint_names(),
        duration: options.duration,
        samples,
    })
}
