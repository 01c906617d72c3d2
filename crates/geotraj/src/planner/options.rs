//! [`PlanOptions`]: everything about a move except its ends, with the defaults of the
//! command-line tool.

use crate::error::Error;
use crate::geodesic::{BoundaryValueMethod, BoundaryValueOptions, CollocationOptions, Integrator};
use crate::limits::Limits;
use crate::metric::{JointMetric, Metric, MetricTerm};
use crate::robot::Robot;
use crate::time_law::TimeLaw;
use crate::time_optimal::TimeOptimalOptions;
use crate::trajectory::SamplingOptions;
use std::time::Duration;

/// Default length scale `L` of the pose metric (m): positions count in millimetres, the paper's
/// units, so that one millimetre of travel weighs as much as one radian of tool rotation
/// (docs/design.md section 2).
pub const DEFAULT_LENGTH_SCALE: f64 = 1e-3;

/// Default weight `lambda` of the joint term in `pose + lambda * joint`: with `L = 1 mm` it
/// keeps the tool within about 1e-7 m of the line while bounding joint speeds at singularities
/// (docs/redundancy.md: the line distance grows like `lambda L^2`, the joint speed at a
/// singularity like `1 / sqrt(lambda)`).
pub const DEFAULT_LAMBDA: f64 = 1e-3;

/// The work budget (s, wall clock) of a move's boundary-value solves that the command line and
/// [`super::NamedOptions`] use when none is given ([`PlanOptions::max_solve_time`]).
pub const DEFAULT_MAX_SOLVE_TIME: f64 = 5.0;

/// The metric a move is planned in when none is given: the paper's pose metric with
/// [`DEFAULT_LENGTH_SCALE`], or, for an arm with more than 6 joints (where the pose metric has
/// rank 6 < n and the geodesic equation is singular), `pose + DEFAULT_LAMBDA * joint`.
pub fn default_metric(robot: &Robot) -> Metric {
    pose_metric_for(robot, DEFAULT_LENGTH_SCALE, DEFAULT_LAMBDA)
}

/// The pose metric with length scale `length_scale` (m) for an arm of up to 6 joints; for more,
/// `pose + lambda * joint` (identity joint metric), the smallest change that makes `G`
/// invertible (docs/redundancy.md).
pub fn pose_metric_for(robot: &Robot, length_scale: f64, lambda: f64) -> Metric {
    let pose = Metric::pose(length_scale);
    if robot.dof() > 6 {
        pose.plus(
            lambda,
            MetricTerm::Joint(JointMetric::identity(robot.dof())),
        )
    } else {
        pose
    }
}

/// What a pose end does.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct PoseEndOptions {
    /// A branch that the metric cannot reach is retried in `metric + lambda * joint` with this
    /// `lambda` (`None`: no retry). Default [`DEFAULT_LAMBDA`].
    pub regularization: Option<f64>,
    /// Solve every inverse-kinematics branch, even those that cannot be the shortest (for a
    /// table of all branches). Default `false`.
    pub all_branches: bool,
    /// Accept a pose exactly on a singularity (its branches are then planned in the
    /// regularized metric). Default `false`: [`Error::SingularGoal`].
    pub allow_singular_goal: bool,
}

impl Default for PoseEndOptions {
    fn default() -> Self {
        PoseEndOptions {
            regularization: Some(DEFAULT_LAMBDA),
            all_branches: false,
            allow_singular_goal: false,
        }
    }
}

/// What a joint-limit violation along the sampled trajectory does.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
pub enum LimitPolicy {
    /// The plan fails with [`Error::LimitViolation`] (the first violation in time). Default.
    #[default]
    Enforce,
    /// The plan succeeds; the first violation is kept in [`crate::planner::Plan::limit_violation`].
    Report,
}

/// The options of a [`crate::planner::Planner`]. `PlanOptions::default()` is the command
/// line's `geotraj plan` without flags: the default metric of the robot, 5 s, 1 kHz, the
/// uniform time law, DOPRI5 at 1e-12, endpoint tolerance 1e-10 rad.
#[derive(Clone, Debug, PartialEq)]
pub struct PlanOptions {
    /// The metric; `None`: [`default_metric`] of the robot.
    pub metric: Option<Metric>,
    /// Duration `T` of the move (s); unused by [`TimeLaw::Optimal`], whose duration is its
    /// result.
    pub duration: f64,
    /// Sample rate (Hz): samples at `k / rate` and at `T`.
    pub rate: f64,
    /// The time law `s(t)`.
    pub time_law: TimeLaw,
    /// The integrator of shooting; a DOPRI5 tolerance is also the collocation's tolerance.
    pub integrator: Integrator,
    /// Largest accepted endpoint error `|q(1) - q1|_inf` (rad).
    pub tolerance: f64,
    /// Shooting, collocation or the library's choice.
    pub method: BoundaryValueMethod,
    /// Pose ends.
    pub pose_end: PoseEndOptions,
    /// What a joint position (or robot velocity) limit crossed along the samples does.
    pub limit_policy: LimitPolicy,
    /// The limits of [`TimeLaw::Optimal`], over the robot's own where they give none
    /// ([`Limits::or_robot`]). Default: none of their own, so the robot's.
    pub limits: Limits,
    /// How [`TimeLaw::Optimal`] is computed (grid, gravity, margin).
    pub time_optimal: TimeOptimalOptions,
    /// The work budget of one [`crate::planner::Planner::plan`]: the wall-clock time its
    /// boundary-value solves (every branch of a pose end included) may take before it ends
    /// with [`Error::SolveTimeExceeded`]. `None` (the default): no time budget (every solver
    /// still has its iteration caps). The command line's default is [`DEFAULT_MAX_SOLVE_TIME`].
    pub max_solve_time: Option<Duration>,
    /// Run the pre-check of a move between two configurations before the solver
    /// ([`crate::planner::precheck_move`]: a branch change or a singular straight tool line is
    /// refused in about the time of one integration, with the error the solver would give).
    /// Default `true`; `false` leaves every move to the solver alone.
    pub precheck: bool,
    /// Choose the metric per move (`--metric auto`, [`crate::planner::MetricChoice`]): the
    /// metric above (or the default) where its geodesic plans; otherwise the regularized
    /// `metric + lambda c joint` with the smallest `lambda` that keeps every joint within its
    /// limits; otherwise the joint metric. Default `false`: the metric above only.
    pub auto_metric: bool,
}

impl Default for PlanOptions {
    fn default() -> Self {
        PlanOptions {
            metric: None,
            duration: 5.0,
            rate: 1000.0,
            time_law: TimeLaw::Uniform,
            integrator: Integrator::default(),
            tolerance: 1e-10,
            method: BoundaryValueMethod::Auto,
            pose_end: PoseEndOptions::default(),
            limit_policy: LimitPolicy::Enforce,
            limits: Limits::default(),
            time_optimal: TimeOptimalOptions::default(),
            max_solve_time: None,
            precheck: true,
            auto_metric: false,
        }
    }
}

impl PlanOptions {
    /// The metric of a move of `robot`: the given one, or [`default_metric`].
    pub fn metric_for(&self, robot: &Robot) -> Metric {
        self.metric.clone().unwrap_or_else(|| default_metric(robot))
    }

    /// Duration, rate and time law.
    pub fn sampling(&self) -> SamplingOptions {
        SamplingOptions {
            duration: self.duration,
            rate: self.rate,
            time_law: self.time_law,
        }
    }

    /// The boundary-value solver's options: the integrator's tolerance is also the
    /// collocation's, so that both families solve to the same accuracy.
    pub fn boundary_value(&self) -> BoundaryValueOptions {
        let mut collocation = CollocationOptions::default();
        if let Integrator::Dopri5(o) = self.integrator {
            collocation.tolerance = o.rtol.min(o.atol);
        }
        BoundaryValueOptions {
            integrator: self.integrator,
            tolerance: self.tolerance,
            method: self.method,
            collocation,
            ..Default::default()
        }
    }

    /// Checks every option that does not depend on the robot, naming the first bad one.
    pub fn validate(&self) -> Result<(), Error> {
        self.validate_with(SamplingOptions::validate)
    }

    /// As [`PlanOptions::validate`], the sample count checked against the streaming cap
    /// [`crate::trajectory::MAX_STREAMED_SAMPLES`] ([`SamplingOptions::validate_streamed`]);
    /// the optimal time law, which samples in memory, is an [`Error::InvalidParameter`].
    pub fn validate_streamed(&self) -> Result<(), Error> {
        if self.time_law == TimeLaw::Optimal {
            return Err(Error::InvalidParameter {
                name: "time law optimal",
                requirement: "sampled in memory (Planner::plan), not streamed (value: the rate)",
                value: self.rate,
            });
        }
        self.validate_with(SamplingOptions::validate_streamed)
    }

    fn validate_with(
        &self,
        sampling: fn(&SamplingOptions) -> Result<(), Error>,
    ) -> Result<(), Error> {
        if self.time_law == TimeLaw::Optimal {
            Error::require_positive("sample rate", "positive and finite (Hz)", self.rate)?;
            self.time_optimal.validate()?;
        } else {
            sampling(&self.sampling())?;
        }
        self.integrator.validate()?;
        Error::require_positive(
            "boundary-value tolerance",
            "positive and finite",
            self.tolerance,
        )?;
        if self.max_solve_time == Some(Duration::ZERO) {
            return Err(Error::InvalidParameter {
                name: "maximum solve time",
                requirement: "positive (s)",
                value: 0.0,
            });
        }
        if let Some(lambda) = self.pose_end.regularization {
            Error::require_positive(
                "regularization weight lambda",
                "positive and finite",
                lambda,
            )?;
        }
        Ok(())
    }
}
