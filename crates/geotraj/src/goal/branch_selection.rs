//! [`solve_to_pose`]: the geodesic to every candidate goal configuration, and the shortest.

use super::candidates::{goal_candidates, GoalCandidate};
use super::length_bound::length_lower_bound;
use crate::error::Error;
use crate::geodesic::{path_length, solve_geodesic, BoundaryValueOptions, Geodesic};
use crate::ik::{AnalyticIkOptions, NumericalIkOptions, Singularities};
use crate::linalg::JointVector;
use crate::metric::{JointMetric, Metric, MetricTerm};
use crate::robot::Robot;
use nalgebra::IsometryMatrix3;

/// Options of [`solve_to_pose`].
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct GoalOptions {
    /// The boundary-value solver, for every candidate.
    pub boundary_value: BoundaryValueOptions,
    /// `Some(lambda)`: a candidate the given metric cannot reach is retried in
    /// `metric + lambda * joint` (identity joint metric). `None`: no retry. Default
    /// `Some(1e-3)`.
    pub regularization: Option<f64>,
    /// Solve every candidate, even those whose length bound shows they cannot be the shortest
    /// (for a table of all branches). Default `false`.
    pub all_branches: bool,
    /// Accept a goal that is exactly on a singularity in some solution (those candidates are
    /// then solved in the regularized metric only). Default `false`: [`Error::SingularGoal`].
    pub allow_singular_goal: bool,
    /// Lengths within this relative difference count as equal; the candidate solved first (the
    /// smaller bound) is kept. Default `1e-9`.
    pub length_tie_tolerance: f64,
    /// Tolerances of the analytic solver.
    pub analytic: AnalyticIkOptions,
    /// The numerical solver (arms without a spherical wrist).
    pub numerical: NumericalIkOptions,
    /// Seeds of the numerical solver, the start included. Default 8.
    pub numerical_seeds: usize,
}

impl Default for GoalOptions {
    fn default() -> Self {
        GoalOptions {
            boundary_value: BoundaryValueOptions::default(),
            regularization: Some(1e-3),
            all_branches: false,
            allow_singular_goal: false,
            length_tie_tolerance: 1e-9,
            analytic: AnalyticIkOptions::default(),
            numerical: NumericalIkOptions::default(),
            numerical_seeds: 8,
        }
    }
}

/// Which metric a geodesic was solved in, or lengths are compared in.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum MetricUsed {
    /// The caller's metric.
    Given,
    /// `metric + lambda * joint`.
    Regularized,
}

/// A candidate whose geodesic was solved.
#[derive(Clone, Debug)]
pub struct SolvedBranch {
    /// The geodesic from the start to the candidate.
    pub geodesic: Geodesic,
    /// The metric it was solved in.
    pub metric: MetricUsed,
    /// Why the given metric failed, when the regularized one was used after it; `None` also
    /// when the given metric was skipped because the goal is singular.
    pub given_metric_failure: Option<Error>,
    /// Length in the comparison metric ([`PoseGoalPlan::comparison`]).
    pub length: f64,
    /// Length in the given metric.
    pub length_given: f64,
    /// Length in the regularized metric (when regularization is on).
    pub length_regularized: Option<f64>,
    /// Largest `|dq/ds|` over the path's step points (rad per unit path parameter).
    pub peak_path_speed: f64,
}

impl SolvedBranch {
    /// The peak joint speed (rad/s) when the path is traversed uniformly in `duration` s.
    pub fn peak_joint_speed(&self, duration: f64) -> f64 {
        self.peak_path_speed / duration
    }
}

/// What happened to one candidate.
#[derive(Clone, Debug)]
pub enum BranchOutcome {
    /// Solved.
    Solved(Box<SolvedBranch>),
    /// No geodesic reached it: the last error, and the given metric's error when the
    /// regularized metric was tried after it.
    Failed {
        /// The last error.
        error: Error,
        /// The given metric's error, when the regularized one failed too.
        given_metric_failure: Option<Error>,
    },
    /// Not solved: its length bound is at least the length of a solved candidate.
    Skipped,
}

/// One candidate and its outcome.
#[derive(Clone, Debug)]
pub struct BranchResult {
    /// The candidate.
    pub candidate: GoalCandidate,
    /// [`length_lower_bound`] in the given metric.
    pub bound_given: f64,
    /// [`length_lower_bound`] in the regularized metric.
    pub bound_regularized: Option<f64>,
    /// What happened.
    pub outcome: BranchOutcome,
}

impl BranchResult {
    /// The solved branch, if it was solved.
    pub fn solved(&self) -> Option<&SolvedBranch> {
        match &self.outcome {
            BranchOutcome::Solved(s) => Some(s),
            _ => None,
        }
    }
}

/// The result of [`solve_to_pose`].
#[derive(Clone, Debug)]
pub struct PoseGoalPlan {
    /// Every candidate, in the order tried (increasing length bound).
    pub branches: Vec<BranchResult>,
    /// Index into `branches` of the shortest solved candidate.
    pub chosen: usize,
    /// The metric lengths are compared in.
    pub comparison: MetricUsed,
    /// The caller's metric.
    pub metric: Metric,
    /// The regularized metric, when regularization is on.
    pub regularized_metric: Option<Metric>,
}

impl PoseGoalPlan {
    /// The chosen candidate.
    pub fn chosen(&self) -> &BranchResult {
        &self.branches[self.chosen]
    }

    /// The chosen candidate's solution.
    pub fn chosen_solution(&self) -> &SolvedBranch {
        self.chosen().solved().expect("the chosen branch is solved")
    }

    /// The chosen goal configuration.
    pub fn goal(&self) -> JointVector {
        self.chosen().candidate.q
    }

    /// The chosen geodesic.
    pub fn geodesic(&self) -> &Geodesic {
        &self.chosen_solution().geodesic
    }

    /// The metric the chosen geodesic was solved in (to sample it).
    pub fn chosen_metric(&self) -> &Metric {
        self.metric_of(self.chosen_solution().metric)
    }

    /// The given or the regularized metric.
    pub fn metric_of(&self, used: MetricUsed) -> &Metric {
        match (used, &self.regularized_metric) {
            (MetricUsed::Regularized, Some(m)) => m,
            _ => &self.metric,
        }
    }
}

/// Errors after which the regularized metric is worth a try.
fn metric_failure(e: &Error) -> bool {
    matches!(
        e,
        Error::SingularMetric { .. }
            | Error::Runaway { .. }
            | Error::NoConvergence { .. }
            | Error::Unsolved { .. }
            | Error::StepSizeUnderflow { .. }
    )
}

/// Plans from the configuration `q0` to the tool pose `pose` (world frame): every
/// inverse-kinematics solution is a candidate ([`goal_candidates`]), the geodesic to each is
/// solved (given metric first, then `metric + lambda * joint` where it fails), and the
/// shortest is chosen (see the [module docs](super)).
///
/// Errors: an invalid start, metric or option; [`Error::Ik`] for a pose out of reach or
/// reachable only outside the limits; [`Error::SingularGoal`] when a candidate is exactly on a
/// singularity (unless allowed); [`Error::NoBranchReached`] when no geodesic reached any
/// candidate.
pub fn solve_to_pose(
    robot: &Robot,
    metric: &Metric,
    q0: &[f64],
    pose: &IsometryMatrix3<f64>,
    options: &GoalOptions,
) -> Result<PoseGoalPlan, Error> {
    let start = robot.check_configuration("start", q0)?;
    metric.validate(robot)?;
    if let Some(lambda) = options.regularization {
        Error::require_positive(
            "regularization weight lambda",
            "positive and finite",
            lambda,
        )?;
    }
    let tol = options.length_tie_tolerance;
    if !(0.0..1.0).contains(&tol) {
        return Err(Error::InvalidParameter {
            name: "length tie tolerance",
            requirement: "in [0, 1)",
            value: tol,
        });
    }
    let candidates = goal_candidates(robot, &start, pose, options)?;
    if !options.allow_singular_goal {
        let singular: Vec<&GoalCandidate> = candidates
            .iter()
            .filter(|c| c.singularities.any())
            .collect();
        if !singular.is_empty() {
            let mut union = Singularities::default();
            for c in &singular {
                union.wrist |= c.singularities.wrist;
                union.elbow |= c.singularities.elbow;
                union.shoulder |= c.singularities.shoulder;
            }
            return Err(Error::SingularGoal {
                singularities: union,
                branches: singular
                    .iter()
                    .filter_map(|c| match c.label {
                        super::CandidateLabel::Analytic(b) => Some(b),
                        super::CandidateLabel::Numerical { .. } => None,
                    })
                    .collect(),
            });
        }
    }
    let regularized = options.regularization.map(|lambda| {
        metric.clone().plus(
            lambda,
            MetricTerm::Joint(JointMetric::identity(robot.dof())),
        )
    });
    let mut branches: Vec<BranchResult> = candidates
        .into_iter()
        .map(|c| BranchResult {
            bound_given: length_lower_bound(robot, metric, &start, &c.q),
            bound_regularized: regularized
                .as_ref()
                .map(|m| length_lower_bound(robot, m, &start, &c.q)),
            candidate: c,
            outcome: BranchOutcome::Skipped,
        })
        .collect();
    let key = |b: &BranchResult| {
        (
            b.bound_regularized.unwrap_or(b.bound_given),
            b.candidate.q.sub(&start).norm(),
        )
    };
    branches.sort_by(|a, b| {
        key(a)
            .partial_cmp(&key(b))
            .unwrap_or(std::cmp::Ordering::Equal)
    });

    let bvp = &options.boundary_value;
    for k in 0..branches.len() {
        if !options.all_branches {
            // Once a solved candidate used the regularized metric, lengths will be compared in
            // it, and only its bound matters; before, the comparison may still end up in
            // either metric, so the bound must beat a solved length in both.
            let b = &branches[k];
            let solved = || branches[..k].iter().filter_map(BranchResult::solved);
            let regularized_comparison = solved().any(|s| s.metric == MetricUsed::Regularized);
            let beaten = solved().any(|s| {
                let regularized = match (b.bound_regularized, s.length_regularized) {
                    (Some(bound), Some(length)) => bound >= length * (1.0 - tol),
                    _ => true,
                };
                regularized
                    && (regularized_comparison || b.bound_given >= s.length_given * (1.0 - tol))
            });
            if beaten {
                continue;
            }
        }
        let goal = branches[k].candidate.q;
        let singular = branches[k].candidate.singularities.any();
        let solve_regularized = |reg: &Metric| {
            solve_geodesic(robot, reg, &start, &goal, bvp).map(|g| (g, MetricUsed::Regularized))
        };
        // A goal on a singularity makes the given pose metric singular there: go straight to
        // the regularized metric when there is one.
        let (result, given_metric_failure) = match &regularized {
            Some(reg) if singular => (solve_regularized(reg), None),
            _ => match solve_geodesic(robot, metric, &start, &goal, bvp) {
                Ok(g) => (Ok((g, MetricUsed::Given)), None),
                Err(e) => match &regularized {
                    Some(reg) if metric_failure(&e) => (solve_regularized(reg), Some(e)),
                    _ => (Err(e), None),
                },
            },
        };
        branches[k].outcome = match result {
            Ok((geodesic, used)) => {
                let length_given = path_length(robot, metric, &geodesic.path).0;
                let length_regularized = regularized
                    .as_ref()
                    .map(|m| path_length(robot, m, &geodesic.path).0);
                BranchOutcome::Solved(Box::new(SolvedBranch {
                    peak_path_speed: geodesic.path.peak_speed(),
                    geodesic,
                    metric: used,
                    given_metric_failure,
                    length: length_given,
                    length_given,
                    length_regularized,
                }))
            }
            // The budget is the whole plan's: the branches not yet tried cannot use it either.
            Err(
                e @ (Error::InvalidParameter { .. }
                | Error::JointCount { .. }
                | Error::SolveTimeExceeded { .. }),
            ) => return Err(e),
            Err(error) => BranchOutcome::Failed {
                error,
                given_metric_failure,
            },
        };
    }

    let comparison = if branches
        .iter()
        .filter_map(BranchResult::solved)
        .any(|s| s.metric == MetricUsed::Regularized)
    {
        MetricUsed::Regularized
    } else {
        MetricUsed::Given
    };
    let mut chosen: Option<(usize, f64)> = None;
    for (k, b) in branches.iter_mut().enumerate() {
        if let BranchOutcome::Solved(s) = &mut b.outcome {
            s.length = match comparison {
                MetricUsed::Given => s.length_given,
                MetricUsed::Regularized => s.length_regularized.unwrap_or(s.length_given),
            };
            if chosen.is_none_or(|(_, best)| s.length < best * (1.0 - tol)) {
                chosen = Some((k, s.length));
            }
        }
    }
    let Some((chosen, _)) = chosen else {
        let (label, error) = branches
            .iter()
            .find_map(|b| match &b.outcome {
                BranchOutcome::Failed { error, .. } => {
                    Some((b.candidate.label.to_string(), error.clone()))
                }
                _ => None,
            })
            .expect("with nothing solved, the first candidate was tried and failed");
        return Err(Error::NoBranchReached {
            tried: branches.len(),
            label,
            error: Box::new(error),
        });
    };
    Ok(PoseGoalPlan {
        branches,
        chosen,
        comparison,
        metric: metric.clone(),
        regularized_metric: regularized,
    })
}
