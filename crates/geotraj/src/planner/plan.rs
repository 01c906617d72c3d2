//! [`Plan`]: what the planner returns.

use super::auto::MetricChoice;
use crate::error::Error;
use crate::geodesic::{Geodesic, SolveReport};
use crate::goal::PoseGoalPlan;
use crate::metric::Metric;
use crate::time_optimal::Profile;
use crate::trajectory::Trajectory;
use std::time::Duration;

/// Which end of a move was a pose, and how its configuration was chosen.
#[derive(Clone, Debug)]
pub enum BranchChoice {
    /// The goal was a pose: the branch chosen as the end of the shortest geodesic from the
    /// start.
    Goal(PoseGoalPlan),
    /// The start was a pose: the branch chosen as the end of the shortest geodesic from the
    /// goal (the same path reversed), then the move planned from it.
    Start(PoseGoalPlan),
}

impl BranchChoice {
    /// The branch selection.
    pub fn selection(&self) -> &PoseGoalPlan {
        match self {
            BranchChoice::Goal(p) | BranchChoice::Start(p) => p,
        }
    }
}

/// A solved move not yet sampled ([`super::Planner::plan_path`]): its samples stream from
/// [`super::Planner::sampler`].
#[derive(Clone, Debug)]
pub struct PlannedPath {
    /// The geodesic path `s -> q` on `s in [0, 1]`, with the solver's report.
    pub geodesic: Geodesic,
    /// The metric the geodesic is a geodesic of (as [`Plan::metric`]).
    pub metric: Metric,
    /// For a pose end: every branch tried and the one chosen.
    pub branches: Option<BranchChoice>,
    /// Wall time of the boundary-value solve (all branches, for a pose end).
    pub solve_time: Duration,
    /// With [`super::PlanOptions::auto_metric`]: the metric chosen for the move.
    pub metric_choice: Option<MetricChoice>,
}

/// A planned move: the geodesic, its samples, and how it was found.
#[derive(Clone, Debug)]
pub struct Plan {
    /// The geodesic path `s -> q` on `s in [0, 1]`, with the solver's report.
    pub geodesic: Geodesic,
    /// The samples at the requested rate and time law.
    pub trajectory: Trajectory,
    /// The metric the geodesic is a geodesic of: the requested one, or its regularization
    /// `metric + lambda * joint` when a pose end's branch needed it.
    pub metric: Metric,
    /// For a pose end: every branch tried and the one chosen.
    pub branches: Option<BranchChoice>,
    /// The first joint-limit violation along the samples, with [`super::LimitPolicy::Report`].
    pub limit_violation: Option<Error>,
    /// With [`crate::time_law::TimeLaw::Optimal`]: the time-optimal profile the samples follow
    /// (its duration, and the limit binding on each phase).
    pub profile: Option<Profile>,
    /// Wall time of the boundary-value solve (all branches, for a pose end).
    pub solve_time: Duration,
    /// Wall time of the sampling.
    pub sample_time: Duration,
    /// With [`super::PlanOptions::auto_metric`]: the metric chosen for the move.
    pub metric_choice: Option<MetricChoice>,
}

impl Plan {
    /// How the boundary-value solve went.
    pub fn report(&self) -> &SolveReport {
        &self.geodesic.report
    }

    /// The start configuration (for a pose start, the chosen branch).
    pub fn start(&self) -> &[f64] {
        &self.trajectory.samples[0].q
    }

    /// The goal configuration (for a pose goal, the chosen branch).
    pub fn goal(&self) -> &[f64] {
        &self.geodesic.goal
    }
}
