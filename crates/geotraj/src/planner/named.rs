//! [`NamedOptions`]: plan options as the command line names them (text names, plain numbers),
//! for front ends that read options from text: job files, Python keyword arguments.

use super::options::{
    LimitPolicy, PlanOptions, PoseEndOptions, DEFAULT_LAMBDA, DEFAULT_LENGTH_SCALE,
    DEFAULT_MAX_SOLVE_TIME,
};
use crate::error::Error;
use crate::geodesic::Integrator;
use crate::limits::{LimitKind, Limits};
use crate::metric::{is_auto_metric, parse_metric};
use crate::planner::pose_metric_for;
use crate::robot::Robot;
use serde::Deserialize;

/// The options of `geotraj plan`, by the names of its flags (without the dashes, `_` for
/// `-`), with its defaults. [`NamedOptions::plan_options`] turns them into [`PlanOptions`].
#[derive(Clone, Debug, PartialEq, Deserialize)]
#[serde(default)]
pub struct NamedOptions {
    /// Duration of the move (s). Default 5.
    pub duration: f64,
    /// Sample rate (Hz). Default 1000.
    pub rate: f64,
    /// The metric's text ([`parse_metric`]), or `"auto"` for the metric chosen per move
    /// ([`crate::planner::PlanOptions::auto_metric`] from the robot's default); `None`: the
    /// robot's default ([`pose_metric_for`] with `length_scale` and `lambda`).
    pub metric: Option<String>,
    /// `uniform`, `quintic`, `septic` or `optimal`. Default `uniform`.
    pub time_law: String,
    /// `dopri5` or `rk4` ([`Integrator::named`]). Default `dopri5`.
    pub integrator: String,
    /// RK4 steps over the whole move. Default 2000.
    pub rk4_steps: usize,
    /// DOPRI5 relative and absolute tolerance. Default 1e-12.
    pub integration_tolerance: f64,
    /// Largest accepted endpoint error (rad). Default 1e-10.
    pub tolerance: f64,
    /// `auto`, `shooting` or `collocation`. Default `auto`.
    pub method: String,
    /// Default weight of a joint term, and the regularization of pose ends. Default
    /// [`DEFAULT_LAMBDA`].
    pub lambda: f64,
    /// Length scale `L` of the pose metric (m). Default [`DEFAULT_LENGTH_SCALE`].
    pub length_scale: f64,
    /// With a pose end: solve every branch. Default `false`.
    pub all_branches: bool,
    /// With a pose end: accept a goal exactly on a singularity. Default `false`.
    pub allow_singular_goal: bool,
    /// Report joint-limit violations along the path instead of failing. Default `false`.
    pub allow_limit_violations: bool,
    /// Work budget of the boundary-value solves (s, wall clock), as `--max-solve-time`.
    /// Default [`DEFAULT_MAX_SOLVE_TIME`].
    pub max_solve_time: f64,
    /// The limits of the `optimal` time law over the robot's own, as the `--max-*` flags: one
    /// value for every joint or one per joint (rad/s, rad/s^2, rad/s^3, N m).
    #[serde(deserialize_with = "one_or_per_joint")]
    pub max_velocity: Option<Vec<f64>>,
    /// See [`NamedOptions::max_velocity`].
    #[serde(deserialize_with = "one_or_per_joint")]
    pub max_acceleration: Option<Vec<f64>>,
    /// See [`NamedOptions::max_velocity`].
    #[serde(deserialize_with = "one_or_per_joint")]
    pub max_jerk: Option<Vec<f64>>,
    /// See [`NamedOptions::max_velocity`].
    #[serde(deserialize_with = "one_or_per_joint")]
    pub max_torque: Option<Vec<f64>>,
    /// Tool linear speed limit (m/s).
    pub max_tool_speed: Option<f64>,
    /// Tool angular speed limit (rad/s).
    pub max_tool_angular_speed: Option<f64>,
    /// Tool linear acceleration limit per world axis (m/s^2).
    pub max_tool_acceleration: Option<f64>,
    /// Factor of every joint velocity limit, in (0, 1]. Default 1.
    pub velocity_scaling: f64,
    /// Factor of every joint acceleration limit, in (0, 1]. Default 1.
    pub acceleration_scaling: f64,
}

impl Default for NamedOptions {
    fn default() -> Self {
        NamedOptions {
            duration: 5.0,
            rate: 1000.0,
            metric: None,
            time_law: "uniform".to_string(),
            integrator: "dopri5".to_string(),
            rk4_steps: 2000,
            integration_tolerance: 1e-12,
            tolerance: 1e-10,
            method: "auto".to_string(),
            lambda: DEFAULT_LAMBDA,
            length_scale: DEFAULT_LENGTH_SCALE,
            all_branches: false,
            allow_singular_goal: false,
            allow_limit_violations: false,
            max_solve_time: DEFAULT_MAX_SOLVE_TIME,
            max_velocity: None,
            max_acceleration: None,
            max_jerk: None,
            max_torque: None,
            max_tool_speed: None,
            max_tool_angular_speed: None,
            max_tool_acceleration: None,
            velocity_scaling: 1.0,
            acceleration_scaling: 1.0,
        }
    }
}

impl NamedOptions {
    /// The [`PlanOptions`] of moves of `robot`. Errors: a number out of range
    /// ([`Error::InvalidParameter`] naming it), an unknown name ([`Error::UnknownName`]), a
    /// metric text that does not parse ([`Error::Metric`]).
    pub fn plan_options(&self, robot: &Robot) -> Result<PlanOptions, Error> {
        Error::require_positive("duration", "positive and finite (s)", self.duration)?;
        Error::require_positive("rate", "positive and finite (Hz)", self.rate)?;
        Error::require_positive("lambda", "positive and finite", self.lambda)?;
        Error::require_positive("length_scale", "positive and finite (m)", self.length_scale)?;
        Error::require_positive("tolerance", "positive and finite (rad)", self.tolerance)?;
        Error::require_positive(
            "integration_tolerance",
            "positive and finite",
            self.integration_tolerance,
        )?;
        Error::require_positive(
            "max_solve_time",
            "positive and finite (s)",
            self.max_solve_time,
        )?;
        let max_solve_time =
            std::time::Duration::try_from_secs_f64(self.max_solve_time).map_err(|_| {
                Error::InvalidParameter {
                    name: "max_solve_time",
                    requirement: "representable as a duration (s)",
                    value: self.max_solve_time,
                }
            })?;
        let auto_metric = self.metric.as_deref().is_some_and(is_auto_metric);
        let metric = match &self.metric {
            Some(text) if !auto_metric => {
                parse_metric(text, robot.dof(), self.length_scale, self.lambda)?
            }
            _ => pose_metric_for(robot, self.length_scale, self.lambda),
        };
        let options = PlanOptions {
            metric: Some(metric),
            duration: self.duration,
            rate: self.rate,
            time_law: self.time_law.parse()?,
            integrator: Integrator::named(
                &self.integrator,
                self.rk4_steps,
                self.integration_tolerance,
            )?,
            tolerance: self.tolerance,
            method: self.method.parse()?,
            pose_end: PoseEndOptions {
                regularization: Some(self.lambda),
                all_branches: self.all_branches,
                allow_singular_goal: self.allow_singular_goal,
            },
            limit_policy: if self.allow_limit_violations {
                LimitPolicy::Report
            } else {
                LimitPolicy::Enforce
            },
            max_solve_time: Some(max_solve_time),
            limits: self.limits(robot.dof())?,
            auto_metric,
            ..Default::default()
        };
        options.validate()?;
        Ok(options)
    }

    /// The [`Limits`] these options name, for an arm of `n` joints (validated).
    fn limits(&self, n: usize) -> Result<Limits, Error> {
        let per_joint = |kind, values: &Option<Vec<f64>>| match values {
            Some(v) => Limits::per_joint(kind, v, n),
            None => Ok(Vec::new()),
        };
        let limits = Limits {
            max_velocity: per_joint(LimitKind::Velocity, &self.max_velocity)?,
            max_acceleration: per_joint(LimitKind::Acceleration, &self.max_acceleration)?,
            max_jerk: per_joint(LimitKind::Jerk, &self.max_jerk)?,
            max_torque: per_joint(LimitKind::Torque, &self.max_torque)?,
            max_tool_speed: self.max_tool_speed,
            max_tool_angular_speed: self.max_tool_angular_speed,
            max_tool_acceleration: self.max_tool_acceleration,
            velocity_scaling: self.velocity_scaling,
            acceleration_scaling: self.acceleration_scaling,
        };
        limits.validate(n)?;
        Ok(limits)
    }
}

/// A per-joint limit as a job file gives it: one number for every joint, or a list with one
/// per joint (as the `--max-*` flags take `2` or `2,2,3,3,4,4`).
fn one_or_per_joint<'de, D: serde::Deserializer<'de>>(
    deserializer: D,
) -> Result<Option<Vec<f64>>, D::Error> {
    #[derive(Deserialize)]
    #[serde(untagged)]
    enum Values {
        One(f64),
        PerJoint(Vec<f64>),
    }
    Ok(
        Option::<Values>::deserialize(deserializer)?.map(|v| match v {
            Values::One(x) => vec![x],
            Values::PerJoint(x) => x,
        }),
    )
}
