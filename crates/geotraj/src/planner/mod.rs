//! The front door: [`Planner::plan`] turns two ends of a move (configurations or tool poses)
//! into a checked, sampled geodesic trajectory.
//!
//! ```
//! use geotraj::planner::{Planner, PlanOptions};
//! use geotraj::robot::builtin::rs06l;
//!
//! let robot = rs06l();
//! let planner = Planner::new(&robot, PlanOptions { duration: 2.0, ..Default::default() });
//! let start = [-1.73173, -0.43816, -1.93838, 0.06514, -0.53183, -0.65825];
//! let goal = [-1.0, -0.3, -1.8, 0.1, -0.6, -0.5];
//! let plan = planner.plan(start, goal)?;
//! assert_eq!(plan.trajectory.samples.len(), 2001);
//! # Ok::<(), geotraj::Error>(())
//! ```
//!
//! It applies, in one place, the policies a move needs:
//! - the metric: the given one, or [`default_metric`] (the paper's pose metric, regularized
//!   by a joint term for arms with more than 6 joints);
//! - both ends checked against the joint limits, every option validated before any work;
//! - a pose end: every inverse-kinematics branch is a candidate, the shortest geodesic wins
//!   ([`crate::goal::solve_to_pose`]), retried in `metric + lambda * joint` where the metric
//!   alone cannot reach a branch;
//! - the boundary-value solve ([`crate::geodesic::solve_geodesic`]);
//! - sampling at the rate and time law ([`crate::trajectory::sample_trajectory`]), or the
//!   time-optimal law under [`PlanOptions::limits`] over the robot's own
//!   ([`crate::time_optimal::time_optimal_trajectory`]);
//! - the joint position and velocity limits along every sample ([`LimitPolicy`]).

mod auto;
mod endpoint;
mod named;
mod options;
mod plan;
mod precheck;
mod summary;

pub use auto::{
    attempt_budget, continuation, joint_term_scale, move_budget_spent, path_within_limits, refine,
    regularized, speed_guarded, MetricChoice, ATTEMPT_TIME, LAMBDA_LADDER,
};
pub use endpoint::Endpoint;
pub use named::NamedOptions;
pub use options::{
    default_metric, pose_metric_for, LimitPolicy, PlanOptions, PoseEndOptions, DEFAULT_LAMBDA,
    DEFAULT_LENGTH_SCALE, DEFAULT_MAX_SOLVE_TIME,
};
pub use plan::{BranchChoice, Plan, PlannedPath};
pub use precheck::{
    branch_change, configuration_branch, describe_branch_change, lift_line, line_is_clear,
    precheck_move, straight_line_stop, BRANCH_MARGIN, GRID_POINTS,
};
pub use summary::PlanSummary;

use crate::error::Error;
use crate::geodesic::{solve_geodesic, BoundaryValueOptions, Deadline, Geodesic, Guards};
use crate::goal::{solve_to_pose, GoalOptions, PoseGoalPlan};
use crate::metric::Metric;
use crate::robot::Robot;
use crate::time_law::TimeLaw;
use crate::time_optimal::time_optimal_trajectory;
use crate::trajectory::{
    check_limits, check_position_limits, check_sample_limits, sample_trajectory, Sampler,
    TrajectorySample,
};
use nalgebra::IsometryMatrix3;
use std::time::{Duration, Instant};

/// The guards sampling runs under (the defaults: only the singular threshold matters there).
const SAMPLING_GUARDS: Guards = Guards {
    singular_threshold: crate::metric::DEFAULT_SINGULAR_THRESHOLD,
    runaway_factor: 100.0,
    deadline: None,
};

/// Plans moves of one robot with one set of options. Cheap to build; holds no state between
/// plans.
#[derive(Clone, Debug)]
pub struct Planner<'a> {
    robot: &'a Robot,
    options: PlanOptions,
    metric: Metric,
}

impl<'a> Planner<'a> {
    /// A planner for `robot` with `options` (see [`PlanOptions::default`] for the defaults).
    pub fn new(robot: &'a Robot, options: PlanOptions) -> Self {
        let metric = options.metric_for(robot);
        Planner {
            robot,
            options,
            metric,
        }
    }

    /// The robot.
    pub fn robot(&self) -> &Robot {
        self.robot
    }

    /// The options.
    pub fn options(&self) -> &PlanOptions {
        &self.options
    }

    /// The metric moves are planned in (the given one or the robot's default).
    pub fn metric(&self) -> &Metric {
        &self.metric
    }

    /// Plans the move from `from` to `to`, either of which may be a pose (not both).
    ///
    /// Errors: an invalid option, metric or end ([`Error::JointCount`], [`Error::NotFinite`],
    /// [`Error::OutsideLimits`], [`Error::InvalidParameter`]); for a pose end the errors of
    /// [`solve_to_pose`]; the solver's errors ([`Error::Singularity`] naming where the path
    /// meets a singularity, [`Error::RankDeficientMetric`], non-convergence); a joint limit
    /// crossed along the path ([`Error::LimitViolation`], with [`LimitPolicy::Enforce`]);
    /// [`Error::PoseAtBothEnds`]; the work budget [`PlanOptions::max_solve_time`] used up
    /// ([`Error::SolveTimeExceeded`]).
    pub fn plan(&self, from: impl Into<Endpoint>, to: impl Into<Endpoint>) -> Result<Plan, Error> {
        self.options.validate()?;
        self.metric.validate(self.robot)?;
        if self.options.time_law == TimeLaw::Optimal {
            crate::time_optimal::check_limits_for_time_optimal(self.robot, &self.limits())?;
        }
        if self.options.auto_metric {
            return self.plan_auto_ends(from.into(), to.into());
        }
        let path = self.solve_path(from.into(), to.into())?;
        let mut plan = self.finish(path.geodesic, path.metric, path.branches, path.solve_time)?;
        plan.metric_choice = path.metric_choice;
        Ok(plan)
    }

    /// Solves the move from `from` to `to` without sampling it: the geodesic and how it was
    /// found, for [`Planner::sampler`] to stream its samples (which [`Planner::plan`] collects
    /// into memory). The options are checked as by [`Planner::plan`], with the sample count
    /// against [`crate::trajectory::MAX_STREAMED_SAMPLES`] instead of
    /// [`crate::trajectory::MAX_SAMPLES`].
    ///
    /// Errors: those of [`Planner::plan`] before sampling; the optimal time law
    /// ([`Error::InvalidParameter`]: its samples come from
    /// [`crate::time_optimal::time_optimal_trajectory`], in memory, through
    /// [`Planner::plan`]).
    pub fn plan_path(
        &self,
        from: impl Into<Endpoint>,
        to: impl Into<Endpoint>,
    ) -> Result<PlannedPath, Error> {
        self.options.validate_streamed()?;
        if self.options.auto_metric {
            return self.plan_path_auto(from.into(), to.into());
        }
        self.solve_path(from.into(), to.into())
    }

    /// [`Planner::plan_path`] with [`PlanOptions::auto_metric`]. The choice checks each
    /// candidate's samples against the limits in memory: at the requested rate where its
    /// samples fit [`crate::trajectory::MAX_SAMPLES`], otherwise at the highest rate that
    /// fits. The caller's check of every streamed sample ([`Planner::check_sample`]) then
    /// covers the samples between.
    fn plan_path_auto(&self, from: Endpoint, to: Endpoint) -> Result<PlannedPath, Error> {
        let mut options = self.options.clone();
        let most = (crate::trajectory::MAX_SAMPLES - 1) as f64;
        if options.duration * options.rate > most {
            options.rate = most / options.duration;
        }
        let plan = Planner::new(self.robot, options).plan(from, to)?;
        Ok(PlannedPath {
            geodesic: plan.geodesic,
            metric: plan.metric,
            branches: plan.branches,
            solve_time: plan.solve_time,
            metric_choice: plan.metric_choice,
        })
    }

    /// The samples of `path` at the options' rate and time law, one at a time
    /// ([`Sampler::streamed`]); check each with [`Planner::check_sample`].
    pub fn sampler<'p>(&'p self, path: &'p PlannedPath) -> Result<Sampler<'p>, Error> {
        Sampler::streamed(
            self.robot,
            &path.metric,
            &path.geodesic,
            &self.options.sampling(),
            &SAMPLING_GUARDS,
        )
    }

    /// The limit check [`Planner::plan`] applies to every sample (position and velocity
    /// limits), for streamed samples: `Ok(None)` within the limits, the violation as an error
    /// under [`LimitPolicy::Enforce`] and as `Ok(Some(..))` under [`LimitPolicy::Report`].
    pub fn check_sample(&self, sample: &TrajectorySample) -> Result<Option<Error>, Error> {
        match (
            check_sample_limits(self.robot, sample, true),
            self.options.limit_policy,
        ) {
            (Ok(()), _) => Ok(None),
            (Err(e), LimitPolicy::Enforce) => Err(e),
            (Err(e), LimitPolicy::Report) => Ok(Some(e)),
        }
    }

    fn solve_path(&self, from: Endpoint, to: Endpoint) -> Result<PlannedPath, Error> {
        self.metric.validate(self.robot)?;
        let mut bv = self.options.boundary_value();
        bv.guards.deadline = self.options.max_solve_time.and_then(Deadline::after);
        match (from, to) {
            (Endpoint::Joints(a), Endpoint::Joints(b)) => {
                let (geodesic, solve_time) = self.solve(&a, &b, &bv)?;
                Ok(PlannedPath {
                    geodesic,
                    metric: self.metric.clone(),
                    branches: None,
                    solve_time,
                    metric_choice: None,
                })
            }
            (Endpoint::Joints(a), Endpoint::Pose(pose)) => {
                let t0 = Instant::now();
                let selection = self.select_branch("start", &a, &pose, &bv)?;
                let solve_time = t0.elapsed();
                Ok(PlannedPath {
                    geodesic: selection.geodesic().clone(),
                    metric: selection.chosen_metric().clone(),
                    branches: Some(BranchChoice::Goal(selection)),
                    solve_time,
                    metric_choice: None,
                })
            }
            (Endpoint::Pose(pose), Endpoint::Joints(b)) => {
                // The geodesic from the goal to each branch of the start pose is the move's
                // path reversed: the shortest of them chooses the start.
                let t0 = Instant::now();
                let selection = self.select_branch("goal", &b, &pose, &bv)?;
                let start = selection.goal().to_vec();
                let metric = selection.chosen_metric().clone();
                let geodesic = solve_geodesic(self.robot, &metric, &start, &b, &bv)?;
                let solve_time = t0.elapsed();
                Ok(PlannedPath {
                    geodesic,
                    metric,
                    branches: Some(BranchChoice::Start(selection)),
                    solve_time,
                    metric_choice: None,
                })
            }
            (Endpoint::Pose(_), Endpoint::Pose(_)) => Err(Error::PoseAtBothEnds),
        }
    }

    /// [`Planner::plan`] with [`PlanOptions::auto_metric`]: the metric is chosen per move,
    /// and each candidate is sampled and checked against the limits before it is taken.
    fn plan_auto_ends(&self, from: Endpoint, to: Endpoint) -> Result<Plan, Error> {
        let mut bv = self.options.boundary_value();
        bv.guards.deadline = self.options.max_solve_time.and_then(Deadline::after);
        match (from, to) {
            (Endpoint::Joints(a), Endpoint::Joints(b)) => self.plan_auto(&a, &b, &bv),
            (Endpoint::Joints(a), Endpoint::Pose(pose)) => {
                let t0 = Instant::now();
                let (selection, choice) = self.select_branch_auto("start", &a, &pose, &bv)?;
                let solve_time = t0.elapsed();
                let mut plan = self.finish(
                    selection.geodesic().clone(),
                    selection.chosen_metric().clone(),
                    Some(BranchChoice::Goal(selection)),
                    solve_time,
                )?;
                plan.metric_choice = Some(choice);
                Ok(plan)
            }
            (Endpoint::Pose(pose), Endpoint::Joints(b)) => {
                let t0 = Instant::now();
                let (selection, choice) = self.select_branch_auto("goal", &b, &pose, &bv)?;
                let start = selection.goal().to_vec();
                let metric = selection.chosen_metric().clone();
                let geodesic = solve_geodesic(self.robot, &metric, &start, &b, &bv)?;
                let solve_time = t0.elapsed();
                let mut plan = self.finish(
                    geodesic,
                    metric,
                    Some(BranchChoice::Start(selection)),
                    solve_time,
                )?;
                plan.metric_choice = Some(choice);
                Ok(plan)
            }
            (Endpoint::Pose(_), Endpoint::Pose(_)) => Err(Error::PoseAtBothEnds),
        }
    }

    /// The geodesic between two configurations, both checked against the limits.
    fn solve(
        &self,
        q0: &[f64],
        q1: &[f64],
        bv: &BoundaryValueOptions,
    ) -> Result<(Geodesic, Duration), Error> {
        let q0 = self.robot.check_configuration("start", q0)?;
        let q1 = self.robot.check_configuration("goal", q1)?;
        let t0 = Instant::now();
        if self.options.precheck {
            precheck_move(self.robot, &self.metric, &q0, &q1, bv)?;
        }
        let geodesic = solve_geodesic(self.robot, &self.metric, &q0, &q1, bv)?;
        Ok((geodesic, t0.elapsed()))
    }

    /// The branch of `pose` at the end of the shortest geodesic from `q`, the move's end named
    /// `what` (checked against the limits).
    fn select_branch(
        &self,
        what: &str,
        q: &[f64],
        pose: &IsometryMatrix3<f64>,
        bv: &BoundaryValueOptions,
    ) -> Result<PoseGoalPlan, Error> {
        self.robot.check_configuration(what, q)?;
        let p = &self.options.pose_end;
        let options = GoalOptions {
            boundary_value: *bv,
            regularization: p.regularization,
            all_branches: p.all_branches,
            allow_singular_goal: p.allow_singular_goal,
            ..Default::default()
        };
        solve_to_pose(self.robot, &self.metric, q, pose, &options)
    }

    /// A move between two configurations in the metric chosen for it
    /// ([`PlanOptions::auto_metric`]; the `auto` module's docs): the pose geodesic, else the
    /// continuation's smallest regularization that plans within the limits, else the joint
    /// geodesic; the last one's error when none plans.
    fn plan_auto(&self, a: &[f64], b: &[f64], bv: &BoundaryValueOptions) -> Result<Plan, Error> {
        let t0 = Instant::now();
        let (time_law, duration) = (self.options.time_law, self.options.duration);
        let guarded = speed_guarded(self.robot, &self.metric, a, b, bv, time_law, duration);
        let pose = self
            .solve(a, b, &attempt_budget(&guarded))
            .and_then(|(g, t)| self.finish(g, self.metric.clone(), None, t));
        match pose {
            Ok(mut plan) => {
                plan.metric_choice = Some(MetricChoice::Pose);
                return Ok(plan);
            }
            Err(Error::SolveTimeExceeded { .. }) if !move_budget_spent(bv) => {}
            Err(e) if !is_path_failure(&e) => return Err(e),
            Err(_) => {}
        }
        let q0 = self.robot.check_configuration("start", a)?;
        let q1 = self.robot.check_configuration("goal", b)?;
        let passing = continuation(
            self.robot,
            &self.metric,
            &q0,
            &q1,
            bv,
            self.options.time_law,
            self.options.duration,
        )?;
        for (coarse, metric, choice) in passing.into_iter().rev() {
            let geodesic = match refine(self.robot, &metric, &q0, &q1, &coarse, bv) {
                Ok(g) => g,
                Err(e @ Error::SolveTimeExceeded { .. }) => return Err(e),
                Err(_) => continue,
            };
            match self.finish(geodesic, metric, None, t0.elapsed()) {
                Ok(mut plan) => {
                    plan.metric_choice = Some(choice);
                    return Ok(plan);
                }
                Err(e) if is_path_failure(&e) => {}
                Err(e) => return Err(e),
            }
        }
        let joint = Metric::joint(self.robot.dof());
        let geodesic = solve_geodesic(self.robot, &joint, &q0, &q1, bv)?;
        let mut plan = self.finish(geodesic, joint, None, t0.elapsed())?;
        plan.metric_choice = Some(MetricChoice::Joint);
        Ok(plan)
    }

    /// The branch of a pose end in the metric chosen for it: the planner's metric (with the
    /// pose end's regularized retry), else the joint metric.
    fn select_branch_auto(
        &self,
        what: &str,
        q: &[f64],
        pose: &IsometryMatrix3<f64>,
        bv: &BoundaryValueOptions,
    ) -> Result<(PoseGoalPlan, MetricChoice), Error> {
        match self.select_branch(what, q, pose, bv) {
            Ok(selection) => {
                let choice = if *selection.chosen_metric() == self.metric {
                    MetricChoice::Pose
                } else {
                    let lambda = self.options.pose_end.regularization.unwrap_or(0.0);
                    MetricChoice::Regularized {
                        lambda,
                        joint_weight: lambda,
                    }
                };
                Ok((selection, choice))
            }
            Err(e) if is_path_failure(&e) || matches!(e, Error::NoBranchReached { .. }) => {
                let p = &self.options.pose_end;
                let options = GoalOptions {
                    boundary_value: *bv,
                    regularization: None,
                    all_branches: p.all_branches,
                    allow_singular_goal: p.allow_singular_goal,
                    ..Default::default()
                };
                let joint = Metric::joint(self.robot.dof());
                let selection = solve_to_pose(self.robot, &joint, q, pose, &options)?;
                Ok((selection, MetricChoice::Joint))
            }
            Err(e) => Err(e),
        }
    }

    /// The limits of the time-optimal law: the options' over the robot's.
    pub fn limits(&self) -> crate::limits::Limits {
        self.options.limits.or_robot(self.robot)
    }

    /// Samples the geodesic and checks the limits along it.
    fn finish(
        &self,
        geodesic: Geodesic,
        metric: Metric,
        branches: Option<BranchChoice>,
        solve_time: Duration,
    ) -> Result<Plan, Error> {
        let t0 = Instant::now();
        let (trajectory, profile) = if self.options.time_law == TimeLaw::Optimal {
            let (profile, trajectory) = time_optimal_trajectory(
                self.robot,
                &metric,
                &geodesic,
                &self.limits(),
                &self.options.time_optimal,
                self.options.rate,
            )?;
            (trajectory, Some(profile))
        } else {
            let trajectory = sample_trajectory(
                self.robot,
                &metric,
                &geodesic,
                &self.options.sampling(),
                &SAMPLING_GUARDS,
            )?;
            (trajectory, None)
        };
        let sample_time = t0.elapsed();
        let checked = if profile.is_some() {
            check_position_limits(self.robot, &trajectory)
        } else {
            check_limits(self.robot, &trajectory)
        };
        let limit_violation = match (checked, self.options.limit_policy) {
            (Ok(()), _) => None,
            (Err(e), LimitPolicy::Enforce) => return Err(e),
            (Err(e), LimitPolicy::Report) => Some(e),
        };
        Ok(Plan {
            geodesic,
            trajectory,
            metric,
            branches,
            limit_violation,
            profile,
            solve_time,
            sample_time,
            metric_choice: None,
        })
    }
}

/// True for the errors of a move whose path the metric cannot give (a singularity, a branch
/// change, non-convergence, a joint limit crossed on the way), after which
/// [`PlanOptions::auto_metric`] tries the next metric; false for invalid input and a used-up
/// work budget.
fn is_path_failure(e: &Error) -> bool {
    matches!(
        e,
        Error::Singularity { .. }
            | Error::BranchChange { .. }
            | Error::NoConvergence { .. }
            | Error::Unsolved { .. }
            | Error::CollocationNoConvergence { .. }
            | Error::SingularMetric { .. }
            | Error::Runaway { .. }
            | Error::LimitViolation { .. }
            | Error::RankDeficientMetric { .. }
            | Error::StepSizeUnderflow { .. }
    )
}
