//! The metric chosen per move ([`crate::planner::PlanOptions::auto_metric`], `--metric auto`):
//! the pose geodesic where it exists; otherwise the regularized geodesic
//! `pose + lambda c joint` with the smallest `lambda` of a ladder that keeps every joint within
//! its position and velocity limits; otherwise the joint geodesic (docs/redundancy.md,
//! "The metric chosen per move").
//!
//! **Scale.** The pose term counts positions in units of `L` (1 mm by default): a move of
//! 0.5 m has a squared pose length of about 2.5e5, against about 1 rad^2 of joint travel, so a
//! bare `lambda * joint` with `lambda <= 1` hardly changes the pose geodesic. The joint term is
//! therefore weighted by `lambda c` with `c = |xi|_W^2 / |q1 - q0|^2`, the squared pose length
//! of the move's twist `xi = [p1 - p0; log(R1 R0^T)]` (the closed-form start's) over its
//! squared joint length ([`joint_term_scale`]): at `lambda = 1` both terms weigh the same over
//! the move.
//!
//! **Continuation in lambda.** The ladder [`LAMBDA_LADDER`] is walked from the largest
//! `lambda` (nearly the joint geodesic, which is easy) down, each solve started from the
//! previous one's initial velocity; it stops at the first `lambda` whose solve fails or whose
//! path leaves a joint's position or velocity limit under the requested time law
//! ([`path_within_limits`]): the smallest passing `lambda` is taken.

use crate::error::Error;
use crate::geodesic::shooting::initial_guess::closed_form_initial_velocity;
use crate::geodesic::singular_stop::pose_twist_weights;
use crate::geodesic::{
    solve_geodesic, BoundaryValueOptions, Deadline, Dopri5Options, Geodesic, InitialGuess,
    Integrator, PathState,
};
use crate::kinematics::chain_frames;
use crate::metric::{JointMetric, Metric, MetricTerm, WeightedTerm};
use crate::robot::Robot;
use crate::time_law::TimeLaw;
use std::fmt;
use std::time::Duration;

/// `options` with the runaway guard ([`crate::geodesic::Guards::runaway_factor`]) lowered so
/// that an integration stops once a joint's speed along the path, run over `duration` by
/// `time_law`, exceeds the smallest joint velocity limit of `robot`: such a path cannot be the
/// motion [`crate::planner::PlanOptions::auto_metric`] takes (the sampled check would refuse
/// it), and stopping there spares the integration its smallest steps near a singularity. The
/// guard is relative to the closed-form start's `|v0|_inf` (of `metric` from `q0` to `q1`); it
/// stays between 2 and the solver's own factor. Unchanged for the time-optimal law (whose
/// duration adapts to the limits) and for robots without velocity limits.
pub fn speed_guarded(
    robot: &Robot,
    metric: &Metric,
    q0: &[f64],
    q1: &[f64],
    options: &BoundaryValueOptions,
    time_law: TimeLaw,
    duration: f64,
) -> BoundaryValueOptions {
    let slowest = robot
        .joints()
        .iter()
        .filter_map(|j| j.limits.velocity)
        .fold(f64::INFINITY, f64::min);
    if time_law == TimeLaw::Optimal || !slowest.is_finite() {
        return *options;
    }
    let v0 = closed_form_initial_velocity(robot, metric, q0, q1).map_or_else(
        || {
            q0.iter()
                .zip(q1)
                .map(|(a, b)| (b - a).abs())
                .fold(0.0, f64::max)
        },
        |v| v.max_abs(),
    );
    let path_limit = slowest * duration / time_law.peak_speed_factor();
    let factor = (path_limit / v0.max(1e-3)).clamp(2.0, options.guards.runaway_factor);
    let mut guarded = *options;
    guarded.guards.runaway_factor = factor;
    guarded
}

/// The wall time that one solve of [`crate::planner::PlanOptions::auto_metric`] may take (the
/// pose attempt, each step of the continuation) before the next metric is tried: a solve that
/// grinds (Newton's iterations on a path that curves hard near a singularity) gives way to
/// one that does not. The move's own budget ([`crate::planner::PlanOptions::max_solve_time`])
/// still bounds the whole.
pub const ATTEMPT_TIME: Duration = Duration::from_millis(250);

/// `options` with the deadline of one attempt ([`ATTEMPT_TIME`] from now), or the move's
/// deadline where it comes first.
pub fn attempt_budget(options: &BoundaryValueOptions) -> BoundaryValueOptions {
    let mut out = *options;
    let attempt = Deadline::after(ATTEMPT_TIME);
    out.guards.deadline = match (options.guards.deadline, attempt) {
        (Some(a), Some(b)) => Some(if a.at <= b.at { a } else { b }),
        (a, b) => a.or(b),
    };
    out
}

/// True when `options`' own deadline (the move's budget) has passed.
pub fn move_budget_spent(options: &BoundaryValueOptions) -> bool {
    options.guards.deadline.is_some_and(|d| d.check().is_err())
}

/// The values of `lambda` the continuation walks, largest first.
pub const LAMBDA_LADDER: [f64; 5] = [1.0, 1e-1, 1e-2, 1e-3, 1e-4];

/// Newton iterations allowed to one step of the continuation after the first (each starts
/// from the previous solution, a few iterations away when the step succeeds).
const CONTINUATION_ITERATIONS: usize = 12;

/// The integration tolerance and endpoint tolerance of the continuation's solves: each
/// chooses and starts the next, and the chosen one is solved again at the requested accuracy
/// from its initial velocity ([`refine`]).
const CONTINUATION_TOLERANCE: f64 = 1e-8;

/// `options` with the continuation's tolerances where they are finer.
fn coarse(options: &BoundaryValueOptions) -> BoundaryValueOptions {
    let integrator = match options.integrator {
        Integrator::Dopri5(o)
            if o.rtol < CONTINUATION_TOLERANCE || o.atol < CONTINUATION_TOLERANCE =>
        {
            Integrator::Dopri5(Dopri5Options {
                rtol: CONTINUATION_TOLERANCE,
                atol: CONTINUATION_TOLERANCE,
                ..o
            })
        }
        other => other,
    };
    BoundaryValueOptions {
        integrator,
        tolerance: options.tolerance.max(100.0 * CONTINUATION_TOLERANCE),
        ..*options
    }
}

/// The geodesic of `metric` at the accuracy of `options`, Newton started from the initial
/// velocity of the continuation's `coarse` solution.
pub fn refine(
    robot: &Robot,
    metric: &Metric,
    q0: &[f64],
    q1: &[f64],
    coarse: &Geodesic,
    options: &BoundaryValueOptions,
) -> Result<Geodesic, Error> {
    let fine = BoundaryValueOptions {
        initial_guess: InitialGuess::Given(coarse.initial_velocity),
        ..*options
    };
    solve_geodesic(robot, metric, q0, q1, &fine)
}

/// Points of the path at which [`path_within_limits`] checks it.
const LIMIT_CHECK_POINTS: usize = 129;

/// Which metric the planner chose for a move with [`crate::planner::PlanOptions::auto_metric`].
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum MetricChoice {
    /// The requested (or default) pose metric: the tool on the straight line.
    Pose,
    /// `pose + lambda c joint` ([`joint_term_scale`] `c`).
    Regularized {
        /// The ladder's `lambda`: the joint term's share of the move's squared length.
        lambda: f64,
        /// The joint term's weight `lambda c` in the metric.
        joint_weight: f64,
    },
    /// The joint metric: the joint-space straight line.
    Joint,
}

impl fmt::Display for MetricChoice {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            MetricChoice::Pose => f.write_str("pose (the pose geodesic exists)"),
            MetricChoice::Regularized {
                lambda,
                joint_weight,
            } => write!(
                f,
                "pose + {joint_weight:.3e} * joint (lambda = {lambda:e} of the move's pose \
                 length; no non-singular pose geodesic)"
            ),
            MetricChoice::Joint => {
                f.write_str("joint (no pose geodesic, no regularized one within the limits)")
            }
        }
    }
}

/// The scale `c = |xi|_W^2 / |q1 - q0|^2` of the joint term (module docs), with the pose
/// weights `W` of `metric`'s pose terms; 1 when the move has no joint travel.
pub fn joint_term_scale(robot: &Robot, metric: &Metric, q0: &[f64], q1: &[f64]) -> f64 {
    let (f0, f1) = (chain_frames(robot, q0), chain_frames(robot, q1));
    let dp = f1.tool_position() - f0.tool_position();
    let dr = (f1.tool.rotation * f0.tool.rotation.inverse()).scaled_axis();
    let w = pose_twist_weights(metric);
    let pose = w.linear * dp.norm_squared() + w.angular * dr.norm_squared();
    let joint: f64 = q0.iter().zip(q1).map(|(a, b)| (b - a) * (b - a)).sum();
    if joint > 0.0 && pose > 0.0 && (pose / joint).is_finite() {
        pose / joint
    } else {
        1.0
    }
}

/// `base + weight * joint` (identity joint metric); a joint term of `base` with unit weights
/// takes the weight on.
pub fn regularized(base: &Metric, robot: &Robot, weight: f64) -> Metric {
    let mut terms: Vec<WeightedTerm> = base.terms().to_vec();
    let unit = |t: &WeightedTerm| matches!(&t.term, MetricTerm::Joint(k) if k.weights.iter().all(|w| *w == 1.0));
    match terms.iter_mut().find(|t| unit(t)) {
        Some(t) => t.weight += weight,
        None => terms.push(WeightedTerm {
            weight,
            term: MetricTerm::Joint(JointMetric::identity(robot.dof())),
        }),
    }
    Metric::from_terms(terms)
}

/// True when `geodesic`, run over `duration` by `time_law`, keeps every joint within its
/// position limits and (except for the time-optimal law, which meets them by construction)
/// its velocity limits, checked at 129 path parameters with the law's peak
/// `ds/dt` ([`TimeLaw::peak_speed_factor`]` / T`): a bound on the sampled speeds.
pub fn path_within_limits(
    robot: &Robot,
    geodesic: &Geodesic,
    time_law: TimeLaw,
    duration: f64,
) -> bool {
    let peak_rate = time_law.peak_speed_factor() / duration;
    (0..LIMIT_CHECK_POINTS).all(|k| {
        let s = k as f64 / (LIMIT_CHECK_POINTS - 1) as f64;
        let PathState { q, v } = geodesic.path.eval(s);
        robot.joints().iter().enumerate().all(|(i, j)| {
            let inside = j.limits.contains(q[i]);
            let slow = time_law == TimeLaw::Optimal
                || j.limits
                    .velocity
                    .is_none_or(|vmax| v[i].abs() * peak_rate <= vmax);
            inside && slow
        })
    })
}

/// The regularized geodesics of the continuation (module docs) that stay within the limits,
/// smallest `lambda` last, each with its metric and choice, solved at the continuation's
/// tolerance ([`refine`] solves one at the requested accuracy); empty when the first solve
/// fails or leaves the limits.
pub fn continuation(
    robot: &Robot,
    base: &Metric,
    q0: &[f64],
    q1: &[f64],
    options: &BoundaryValueOptions,
    time_law: TimeLaw,
    duration: f64,
) -> Result<Vec<(Geodesic, Metric, MetricChoice)>, Error> {
    let scale = joint_term_scale(robot, base, q0, q1);
    let options = &speed_guarded(
        robot,
        &regularized(base, robot, scale),
        q0,
        q1,
        &coarse(options),
        time_law,
        duration,
    );
    let mut passing = Vec::new();
    let mut start: Option<Geodesic> = None;
    for lambda in LAMBDA_LADDER {
        let joint_weight = lambda * scale;
        let metric = regularized(base, robot, joint_weight);
        let step = match &start {
            None => *options,
            Some(previous) => BoundaryValueOptions {
                initial_guess: InitialGuess::Given(previous.initial_velocity),
                max_iterations: CONTINUATION_ITERATIONS,
                ..*options
            },
        };
        let geodesic = match solve_geodesic(robot, &metric, q0, q1, &attempt_budget(&step)) {
            Ok(g) => g,
            Err(e @ Error::SolveTimeExceeded { .. }) if move_budget_spent(options) => {
                return Err(e)
            }
            Err(_) => break,
        };
        if !path_within_limits(robot, &geodesic, time_law, duration) {
            break;
        }
        start = Some(geodesic.clone());
        passing.push((
            geodesic,
            metric,
            MetricChoice::Regularized {
                lambda,
                joint_weight,
            },
        ));
    }
    Ok(passing)
}
