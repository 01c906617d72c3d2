//! The pre-check of a pose-metric move between two configurations: impossible and singular
//! moves refused in the time of a forward kinematics or one integration, before Newton's
//! method spends its iterations on them ([`precheck_move`]).
//!
//! For the pure pose metric on a 6-joint arm the geodesic is the straight tool line with
//! uniform rotation (docs/design.md section 4). On a 6R arm with a spherical wrist
//! ([`SphericalWristArm`]), the straight line lifted to joint space from the start stays on the
//! start's inverse-kinematics branch ([`Branch`]) as long as it meets no singularity: a branch
//! changes only where two branches coincide, which is the singularity between them
//! ([`crate::branch`]). Two checks follow from it:
//!
//! 1. **Branches** ([`branch_change`]): start and goal on different branches (both clearly off
//!    every singularity) cannot be joined by a non-singular pose-metric geodesic. Where the
//!    straight line from the start runs into the singularity, its located stop is the error
//!    (as in 2 below); where it reaches the goal pose on the start's branch (at another
//!    configuration than the goal), [`Error::BranchChange`] says so in those words.
//! 2. **The line on a coarse grid** ([`line_is_clear`]): the closed-form inverse kinematics
//!    of the line's poses at [`GRID_POINTS`] parameters, followed on the start's branch. Where
//!    the lift stays well off the singularities, moves by small steps and ends at the goal,
//!    the line is clear and the solver runs as usual. Otherwise the line is integrated exactly
//!    as the solver's first shot integrates it (the closed-form start, the requested
//!    integrator and guards) and, when that integration stops at a singularity, its located
//!    stop is the error: the very [`Error::Singularity`] that the solver reports once Newton's
//!    method has failed after that stop (kind, path parameter, configuration and tool
//!    position identical), without the Newton iterations.
//!
//! Neither check refuses a move that the solver would plan: a branch change needs a
//! singular crossing that the pose metric's geodesics cannot make, and a stopped line is the
//! solver's own diagnosis. `tests/precheck.rs` compares both outcomes on seeded moves.

use crate::branch::{Branch, Elbow, Shoulder, SingularityKind, Wrist};
use crate::error::Error;
use crate::geodesic::shooting::initial_guess::closed_form_initial_velocity;
use crate::geodesic::{
    integrate, locate_singularity, BoundaryValueMethod, BoundaryValueOptions, GeodesicSystem,
    InitialGuess, PathState,
};
use crate::ik::{branch_solutions, AnalyticIkOptions, SphericalWristArm};
use crate::kinematics::{chain_frames, spherical_wrist_measures};
use crate::linalg::JointVector;
use crate::metric::Metric;
use crate::robot::Robot;
use nalgebra::{IsometryMatrix3, Rotation3, Translation3};
use std::f64::consts::{PI, TAU};

/// Parameters of the coarse grid along the line (`s = k / (GRID_POINTS - 1)`).
pub const GRID_POINTS: usize = 33;

/// The smallest sine (of the wrist, elbow and shoulder measures of
/// [`crate::kinematics::spherical_wrist_measures`]) at which a configuration counts as clearly
/// off a singularity, so that its branch is decided.
pub const BRANCH_MARGIN: f64 = 1e-3;

/// How far (rad) a joint of an inverse-kinematics solution may be from the configuration it
/// names for the two to be the same.
const SAME_CONFIGURATION: f64 = 1e-6;

/// `x` wrapped into `(-pi, pi]`.
fn wrap(x: f64) -> f64 {
    let y = x.rem_euclid(TAU);
    if y > PI {
        y - TAU
    } else {
        y
    }
}

/// The branch of configuration `q` of `arm` (a model of `robot`), or `None` when `q` is within
/// [`BRANCH_MARGIN`] of a singularity (or the closed form does not reproduce it).
pub fn configuration_branch(arm: &SphericalWristArm, robot: &Robot, q: &[f64]) -> Option<Branch> {
    let frames = chain_frames(robot, q);
    let m = spherical_wrist_measures(arm.wrist(), &frames);
    if m.wrist_sine.min(m.elbow_sine).min(m.shoulder_sine) < BRANCH_MARGIN {
        return None;
    }
    let solutions = branch_solutions(arm, &frames.tool).ok()?;
    solutions
        .as_slice()
        .iter()
        .find(|s| (0..6).all(|j| wrap(s.q[j] - q[j]).abs() < SAME_CONFIGURATION))
        .filter(|s| !s.singularities.any())
        .map(|s| s.branch)
}

/// The spherical-wrist model of `robot` when the pre-check applies to a move in `metric` solved
/// with `options`: six joints, the pure pose metric, shooting from the closed-form start.
fn applicable(
    robot: &Robot,
    metric: &Metric,
    options: &BoundaryValueOptions,
) -> Option<SphericalWristArm> {
    let shooting = options.method != BoundaryValueMethod::Collocation;
    if robot.dof() != 6
        || metric.as_pure_pose().is_none()
        || options.initial_guess != InitialGuess::ClosedForm
        || !shooting
    {
        return None;
    }
    SphericalWristArm::new(robot, &AnalyticIkOptions::default()).ok()
}

/// The postures that differ between `start` and `goal`, in the order elbow, shoulder, wrist,
/// each with the singularity between its two values.
fn differing_postures(start: &Branch, goal: &Branch) -> Vec<(SingularityKind, String, String)> {
    let mut out = Vec::new();
    if start.elbow != goal.elbow {
        let name = |e: Elbow| match e {
            Elbow::Up => "elbow up",
            Elbow::Down => "elbow down",
        };
        out.push((
            SingularityKind::Elbow,
            name(start.elbow).into(),
            name(goal.elbow).into(),
        ));
    }
    if start.shoulder != goal.shoulder {
        let name = |s: Shoulder| match s {
            Shoulder::Front => "shoulder front",
            Shoulder::Back => "shoulder back",
        };
        out.push((
            SingularityKind::Shoulder,
            name(start.shoulder).into(),
            name(goal.shoulder).into(),
        ));
    }
    if start.wrist != goal.wrist {
        let name = |w: Wrist| match w {
            Wrist::NoFlip => "wrist no flip",
            Wrist::Flip => "wrist flip",
        };
        out.push((
            SingularityKind::Wrist,
            name(start.wrist).into(),
            name(goal.wrist).into(),
        ));
    }
    out
}

/// The message of [`Error::BranchChange`]: "start is elbow up, goal is elbow down: a straight
/// tool line cannot join them without crossing the elbow singularity; ..." with the remedy.
pub fn describe_branch_change(start: &Branch, goal: &Branch) -> String {
    let postures = differing_postures(start, goal);
    let join = |parts: Vec<String>| match parts.len() {
        0 => String::new(),
        1 => parts[0].clone(),
        _ => format!(
            "{} and {}",
            parts[..parts.len() - 1].join(", "),
            parts[parts.len() - 1]
        ),
    };
    let from = join(postures.iter().map(|p| p.1.clone()).collect());
    let to = join(postures.iter().map(|p| p.2.clone()).collect());
    let kinds = join(postures.iter().map(|p| p.0.to_string()).collect());
    let plural = if postures.len() > 1 {
        "singularities"
    } else {
        "singularity"
    };
    format!(
        "start is {from}, goal is {to}: a straight tool line cannot join them without crossing \
         the {kinds} {plural} (the line from the start reaches the goal pose on the start's \
         branch, {start}, not at the goal configuration); plan the move in the metric chosen \
         per move (--metric auto, Python metric=\"auto\": the pose metric with the smallest \
         joint term that crosses it within the speed limits, else the joint metric) or in the \
         joint metric (--metric joint), or give a goal on the start's branch"
    )
}

/// The error of a move from `q0` to `q1` whose ends, both clearly off every singularity, lie
/// on different branches of `arm`; `None` when they share one or a branch is undecided. Where
/// the coarse lift of the line ([`lift_line`]) reaches the goal pose cleanly, the line cannot
/// end at `q1`: [`Error::BranchChange`]. Otherwise the line is integrated as the solver
/// integrates it: where it stops at a singularity, that stop ([`straight_line_stop`], the
/// solver's own error for the move); where it does not, [`Error::BranchChange`].
pub fn branch_change(
    arm: &SphericalWristArm,
    robot: &Robot,
    metric: &Metric,
    q0: &JointVector,
    q1: &JointVector,
    options: &BoundaryValueOptions,
) -> Option<Error> {
    let start = configuration_branch(arm, robot, q0)?;
    let goal = configuration_branch(arm, robot, q1)?;
    let kind = differing_postures(&start, &goal).first()?.0;
    let stop = match lift_line(arm, robot, q0, q1) {
        Some(_) => None,
        None => straight_line_stop(robot, metric, q0, q1, options),
    };
    Some(stop.unwrap_or(Error::BranchChange { kind, start, goal }))
}

/// The pose of the straight tool line at `s`: position `p0 + s (p1 - p0)`, rotation
/// `exp(s log(R1 R0^T)) R0` (the closed-form start's twist, docs/design.md section 4).
fn line_pose(t0: &IsometryMatrix3<f64>, t1: &IsometryMatrix3<f64>, s: f64) -> IsometryMatrix3<f64> {
    let dp = t1.translation.vector - t0.translation.vector;
    let dr = (t1.rotation * t0.rotation.inverse()).scaled_axis();
    IsometryMatrix3::from_parts(
        Translation3::from(t0.translation.vector + s * dp),
        Rotation3::new(s * dr) * t0.rotation,
    )
}

/// The straight tool line from `q0` to the pose of `q1` lifted to joint space on the start's
/// branch on the coarse grid ([`GRID_POINTS`]): its end configuration when the lift stays
/// clearly off every singularity (sines above [`BRANCH_MARGIN`]) and moves no joint by more
/// than `pi / 4` between grid points; `None` otherwise.
pub fn lift_line(
    arm: &SphericalWristArm,
    robot: &Robot,
    q0: &[f64],
    q1: &[f64],
) -> Option<[f64; 6]> {
    let branch = configuration_branch(arm, robot, q0)?;
    let (t0, t1) = (chain_frames(robot, q0).tool, chain_frames(robot, q1).tool);
    let mut previous: [f64; 6] = std::array::from_fn(|j| q0[j]);
    for k in 1..GRID_POINTS {
        let s = k as f64 / (GRID_POINTS - 1) as f64;
        let solutions = branch_solutions(arm, &line_pose(&t0, &t1, s)).ok()?;
        let solution = solutions.as_slice().iter().find(|x| x.branch == branch)?;
        // The lift: each joint at the turn equivalent nearest its previous value.
        let q: [f64; 6] = std::array::from_fn(|j| previous[j] + wrap(solution.q[j] - previous[j]));
        if (0..6).any(|j| (q[j] - previous[j]).abs() > PI / 4.0) {
            return None;
        }
        let m = spherical_wrist_measures(arm.wrist(), &chain_frames(robot, &q));
        if m.wrist_sine.min(m.elbow_sine).min(m.shoulder_sine) < BRANCH_MARGIN {
            return None;
        }
        previous = q;
    }
    Some(previous)
}

/// True when the coarse lift of the line ([`lift_line`]) is clear and ends at `q1`.
pub fn line_is_clear(arm: &SphericalWristArm, robot: &Robot, q0: &[f64], q1: &[f64]) -> bool {
    lift_line(arm, robot, q0, q1)
        .is_some_and(|end| (0..6).all(|j| (end[j] - q1[j]).abs() < SAME_CONFIGURATION))
}

/// The located stop of the straight tool line, integrated as the solver's first shot
/// integrates it ([`crate::geodesic::solve_geodesic`]: the closed-form start, the requested
/// integrator and guards, the runaway bound of the move): the [`Error::Singularity`] of its stop,
/// or `None` when it reaches `s = 1` (or stops for a reason that is not a singularity).
pub fn straight_line_stop(
    robot: &Robot,
    metric: &Metric,
    q0: &JointVector,
    q1: &JointVector,
    options: &BoundaryValueOptions,
) -> Option<Error> {
    let v = closed_form_initial_velocity(robot, metric, q0, q1)?;
    let system = GeodesicSystem::new(robot, metric, options.guards, &v);
    match integrate(&system, &PathState { q: *q0, v }, &options.integrator) {
        Ok(_) => None,
        Err(stop) => match locate_singularity(robot, metric, stop, true) {
            located @ Error::Singularity { .. } => Some(located),
            _ => None,
        },
    }
}

/// The pre-check of a move from `q0` to `q1` in `metric` solved with `options` (module docs):
/// `Err` with [`Error::BranchChange`] or the straight line's [`Error::Singularity`] where the
/// solver would fail, `Ok(())` where the solver is to run (always for moves it does not
/// apply to: other metrics, arms that are not 6R with a spherical wrist, collocation or a
/// given start).
pub fn precheck_move(
    robot: &Robot,
    metric: &Metric,
    q0: &JointVector,
    q1: &JointVector,
    options: &BoundaryValueOptions,
) -> Result<(), Error> {
    let Some(arm) = applicable(robot, metric, options) else {
        return Ok(());
    };
    if let Some(e) = branch_change(&arm, robot, metric, q0, q1, options) {
        return Err(e);
    }
    if line_is_clear(&arm, robot, q0, q1) {
        return Ok(());
    }
    match straight_line_stop(robot, metric, q0, q1, options) {
        Some(e) => Err(e),
        None => Ok(()),
    }
}
