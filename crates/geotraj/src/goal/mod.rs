//! Planning to a pose goal: every inverse-kinematics solution is a candidate goal
//! configuration, the geodesic to each is solved, and the shortest in the metric is chosen.
//!
//! The paper says the geodesic "filters the multiple solutions of inverse kinematics and gives
//! the optimal one"; [`solve_to_pose`] makes that a computation:
//!
//! 1. [`goal_candidates`]: the analytic solutions when the arm has a spherical wrist (one per
//!    branch: of its `2 pi` equivalents inside the limits, the one nearest the start), else
//!    damped least-squares solutions from the start and a few fixed seeds.
//! 2. For each candidate the geodesic boundary-value problem in the given metric; when that
//!    fails (singular metric, runaway, no convergence), in the regularized metric
//!    `metric + lambda * joint` ([`GoalOptions::regularization`]).
//! 3. Lengths are compared in one metric: the given one when every solved candidate used it,
//!    else the regularized one, in which every solved path is re-measured.
//!
//! Candidates are solved in increasing order of a lower bound on their length
//! ([`length_lower_bound`]); unless [`GoalOptions::all_branches`] is set, a candidate whose
//! bound already exceeds the length of a solved one (in both metrics) is skipped: it cannot
//! be shorter. For a 6-joint arm away from singularities the pose-metric geodesic to the
//! start's own branch has exactly the bound's length (the tool moves on the straight line,
//! docs/design.md section 4), so it is found first and every other branch is skipped.

mod branch_selection;
mod candidates;
mod length_bound;

pub use branch_selection::{
    solve_to_pose, BranchOutcome, BranchResult, GoalOptions, MetricUsed, PoseGoalPlan, SolvedBranch,
};
pub use candidates::{goal_candidates, CandidateLabel, GoalCandidate};
pub use length_bound::{length_lower_bound, pose_distance};
