//! The moves of a program, each checked and planned on its own: its target (a configuration,
//! or a pose on the branch the shortest geodesic from the previous move's end reaches), its
//! path (a geodesic of its metric, or an arc) and its end configuration.

use super::arc::ArcPath;
use super::spec::{MoveKind, MoveSpec, Program};
use crate::error::{Error, ProgramError};
use crate::geodesic::{solve_geodesic, BoundaryValueOptions, Geodesic};
use crate::goal::{solve_to_pose, GoalOptions};
use crate::kinematics::forward_kinematics;
use crate::linalg::JointVector;
use crate::metric::{parse_metric, Metric};
use crate::planner::{default_metric, DEFAULT_LAMBDA, DEFAULT_LENGTH_SCALE};
use crate::pose::{pose_from_quaternion, QuaternionNorm};
use crate::robot::Robot;
use crate::time_law::TimeLaw;
use nalgebra::IsometryMatrix3;

/// A move's path in joint space, `s in [0, 1]`.
#[derive(Clone, Debug)]
pub(crate) enum MoveGeometry {
    /// A geodesic of `metric`.
    Geodesic {
        geodesic: Box<Geodesic>,
        metric: Metric,
    },
    /// A circular move.
    Arc(Box<ArcPath>),
}

/// One planned move.
#[derive(Clone, Debug)]
pub(crate) struct PlannedMove {
    pub kind: MoveKind,
    pub geometry: MoveGeometry,
    pub start: JointVector,
    pub end: JointVector,
    /// Blend radius at the target (m), 0 for a stop.
    pub blend: f64,
    /// Duration (s) under a duration time law.
    pub duration: Option<f64>,
}

/// The error of move `index` (1-based).
fn at_move(index: usize, e: Error) -> Error {
    match e {
        Error::Program(_) => e,
        other => Box::new(ProgramError::Move {
            index,
            source: Box::new(other),
        })
        .into(),
    }
}

fn inconsistent(index: usize, message: impl Into<String>) -> Error {
    Box::new(ProgramError::Inconsistent {
        index,
        message: message.into(),
    })
    .into()
}

/// The target of a move spec: joints or a pose.
enum Target {
    Joints(JointVector),
    Pose(IsometryMatrix3<f64>),
}

/// Checks the keys of move `index` (1-based) against its kind and the time law, and reads its
/// target.
fn check_move(
    robot: &Robot,
    index: usize,
    spec: &MoveSpec,
    law: TimeLaw,
    last: bool,
) -> Result<Target, Error> {
    if !spec.blend.is_finite() || spec.blend < 0.0 {
        return Err(Box::new(ProgramError::BadBlend {
            index,
            radius: spec.blend,
        })
        .into());
    }
    if last && spec.blend > 0.0 {
        return Err(Box::new(ProgramError::BlendOnLastMove {
            index,
            radius: spec.blend,
        })
        .into());
    }
    match (spec.kind, spec.via) {
        (MoveKind::Arc, None) => {
            return Err(inconsistent(
                index,
                "an arc needs a `via` point [x, y, z] (m)",
            ))
        }
        (MoveKind::Line | MoveKind::Joint, Some(_)) => {
            return Err(inconsistent(
                index,
                "`via` belongs to arcs only (kind = \"arc\")",
            ))
        }
        _ => {}
    }
    if spec.kind == MoveKind::Arc && spec.metric.is_some() {
        return Err(inconsistent(
            index,
            "an arc has no `metric`: its path is the circle (docs/programs.md)",
        ));
    }
    match (law, spec.duration) {
        (TimeLaw::Optimal, Some(d)) => {
            return Err(inconsistent(
                index,
                format!(
                    "`duration = {d}` under time_law = \"optimal\", which computes the \
                     durations from the limits; leave it out or choose a duration time law"
                ),
            ))
        }
        (TimeLaw::Optimal, None) => {}
        (_, None) => {
            return Err(inconsistent(
                index,
                "no `duration` (s): every move needs one unless time_law = \"optimal\"",
            ))
        }
        (_, Some(d)) => {
            if !(d > 0.0 && d.is_finite()) {
                return Err(inconsistent(
                    index,
                    format!("duration {d} s must be positive and finite"),
                ));
            }
        }
    }
    match (&spec.to, &spec.to_pose) {
        (Some(_), Some(_)) => Err(Box::new(ProgramError::BothTargets { index }).into()),
        (None, None) => Err(Box::new(ProgramError::MissingTarget { index }).into()),
        (Some(q), None) => robot
            .check_configuration("target `to`", q)
            .map(Target::Joints)
            .map_err(|e| at_move(index, e)),
        (None, Some(p)) => {
            if p.len() != 7 {
                return Err(inconsistent(
                    index,
                    format!(
                        "`to_pose` has {} numbers; it needs 7: x, y, z, qx, qy, qz, qw",
                        p.len()
                    ),
                ));
            }
            pose_from_quaternion(
                [p[0], p[1], p[2]],
                [p[3], p[4], p[5], p[6]],
                QuaternionNorm::RequireUnit,
            )
            .map(Target::Pose)
            .map_err(|e| at_move(index, e.into()))
        }
    }
}

/// The metric of a geodesic move: its own, or the kind's.
fn move_metric(robot: &Robot, index: usize, spec: &MoveSpec) -> Result<Metric, Error> {
    let metric = match (&spec.metric, spec.kind) {
        (Some(text), _) => parse_metric(text, robot.dof(), DEFAULT_LENGTH_SCALE, DEFAULT_LAMBDA)
            .map_err(|e| at_move(index, e.into()))?,
        (None, MoveKind::Joint) => Metric::joint(robot.dof()),
        (None, _) => default_metric(robot),
    };
    metric.validate(robot).map_err(|e| at_move(index, e))?;
    Ok(metric)
}

/// The start configuration, the time law, and every move planned from the end of the one
/// before.
pub(crate) fn plan_moves(
    robot: &Robot,
    program: &Program,
    bv: &BoundaryValueOptions,
) -> Result<(JointVector, TimeLaw, Vec<PlannedMove>), Error> {
    let law: TimeLaw = program.time_law.parse()?;
    let start = robot.check_configuration("program start", &program.start)?;
    if program.moves.is_empty() {
        return Err(Box::new(ProgramError::NoMoves).into());
    }
    let count = program.moves.len();
    // Every move's keys first, so that a malformed program fails before any solve.
    let targets = program
        .moves
        .iter()
        .enumerate()
        .map(|(k, spec)| check_move(robot, k + 1, spec, law, k + 1 == count))
        .collect::<Result<Vec<_>, _>>()?;
    let mut q = start;
    let mut planned = Vec::with_capacity(count);
    for (k, (spec, target)) in program.moves.iter().zip(targets).enumerate() {
        let index = k + 1;
        let geometry = match spec.kind {
            MoveKind::Arc => {
                let pose = match &target {
                    Target::Pose(p) => *p,
                    Target::Joints(j) => forward_kinematics(robot, j),
                };
                let via = spec.via.expect("checked");
                let arc = ArcPath::new(robot, index, &q, via, &pose)?;
                if let Target::Joints(j) = &target {
                    let gap = arc.end().sub(j).max_abs();
                    if gap > 1e-8 {
                        return Err(inconsistent(
                            index,
                            format!(
                                "the arc ends {gap:.3e} rad from `to` (on another inverse-\
                                 kinematics branch); give the target as `to_pose`"
                            ),
                        ));
                    }
                }
                MoveGeometry::Arc(Box::new(arc))
            }
            MoveKind::Line | MoveKind::Joint => {
                let metric = move_metric(robot, index, spec)?;
                match &target {
                    Target::Joints(j) => {
                        let geodesic = solve_geodesic(robot, &metric, &q, j, bv)
                            .map_err(|e| at_move(index, e))?;
                        MoveGeometry::Geodesic {
                            geodesic: Box::new(geodesic),
                            metric,
                        }
                    }
                    Target::Pose(pose) => {
                        let options = GoalOptions {
                            boundary_value: *bv,
                            ..Default::default()
                        };
                        let selection = solve_to_pose(robot, &metric, &q, pose, &options)
                            .map_err(|e| at_move(index, e))?;
                        MoveGeometry::Geodesic {
                            geodesic: Box::new(selection.geodesic().clone()),
                            metric: selection.chosen_metric().clone(),
                        }
                    }
                }
            }
        };
        let end = match &geometry {
            MoveGeometry::Arc(arc) => arc.end(),
            MoveGeometry::Geodesic { geodesic, .. } => geodesic.goal,
        };
        if end.sub(&q).max_abs() == 0.0 {
            return Err(inconsistent(
                index,
                "the target is the move's start: the move does not move",
            ));
        }
        planned.push(PlannedMove {
            kind: spec.kind,
            geometry,
            start: q,
            end,
            blend: spec.blend,
            duration: spec.duration,
        });
        q = end;
    }
    Ok((start, law, planned))
}
