//! Why an integration stopped, in the robot's terms: a runaway or singular-metric stop
//! ([`Error::Runaway`], [`Error::SingularMetric`]) becomes an [`Error::Singularity`] that names
//! the singularity, where it is on the path and how close, and a pure-pose metric on a redundant
//! arm is refused before solving ([`Error::RankDeficientMetric`]).

use crate::error::Error;
use crate::kinematics::{chain_frames, classify_singularity, TwistWeights};
use crate::metric::{Metric, MetricTerm};
use crate::robot::Robot;

/// The combined pose weights `W = diag(sum w_k / L_k^2 I, 2 sum w_k I)` of the metric's pose
/// terms (unit weights when it has none).
pub fn pose_twist_weights(metric: &Metric) -> TwistWeights {
    let mut out: Option<TwistWeights> = None;
    for t in metric.terms() {
        if let MetricTerm::Pose(p) = &t.term {
            let w = out.get_or_insert(TwistWeights {
                linear: 0.0,
                angular: 0.0,
            });
            w.linear += t.weight * p.linear_weight();
            w.angular += t.weight * p.angular_weight();
        }
    }
    out.unwrap_or(TwistWeights {
        linear: 1.0,
        angular: 1.0,
    })
}

/// True when every term of the metric is a pose term (no regularization).
pub fn is_pure_pose(metric: &Metric) -> bool {
    metric
        .terms()
        .iter()
        .all(|t| matches!(t.term, MetricTerm::Pose(_)))
}

/// Refuses a metric of pose terms only on a robot with more than 6 joints: `J^T W J` has rank
/// at most 6 there, so `G` is singular everywhere and the geodesic is not unique.
pub fn check_metric_rank(robot: &Robot, metric: &Metric) -> Result<(), Error> {
    if robot.dof() > 6 && is_pure_pose(metric) {
        return Err(Error::RankDeficientMetric {
            joints: robot.dof(),
            rank: 6,
        });
    }
    Ok(())
}

/// Turns a runaway or singular-metric stop into an [`Error::Singularity`] located at the
/// configuration where the integration stopped; any other error is returned unchanged.
/// `straight_line` says whether the stopped integration was the straight tool line (the
/// closed-form start).
pub fn locate_singularity(
    robot: &Robot,
    metric: &Metric,
    stop: Error,
    straight_line: bool,
) -> Error {
    let (s, q) = match &stop {
        Error::Runaway { s, q, .. } | Error::SingularMetric { s, q, .. } => (*s, q.clone()),
        _ => return stop,
    };
    if q.len() != robot.dof() || !q.iter().all(|x| x.is_finite()) {
        return stop;
    }
    // Where the singular values cannot be computed (a Jacobian out of range), the stop
    // itself is the most specific error there is.
    let Ok(proximity) = classify_singularity(robot, &q, pose_twist_weights(metric)) else {
        return stop;
    };
    let p = chain_frames(robot, &q).tool_position();
    Error::Singularity {
        kind: proximity.kind,
        closeness: proximity.closeness,
        s,
        q,
        tool_position: [p.x, p.y, p.z],
        sigma_min: proximity.singular_values.smallest,
        straight_line,
        regularized: !is_pure_pose(metric),
        cause: Box::new(stop),
    }
}
