//! Motion programs: sequences of line, joint and circular moves with blended corners, run as
//! one trajectory (docs/programs.md).
//!
//! ```
//! use geotraj::program::{run_program, Program, ProgramOptions};
//! use geotraj::robot::builtin::rs06l;
//!
//! let program = Program::from_toml(r#"
//!     start = [-1.73173, -0.43816, -1.93838, 0.06514, -0.53183, -0.65825]
//!     [limits]
//!     max_velocity = 1.0
//!     max_acceleration = 2.0
//!     [[move]]
//!     kind = "joint"
//!     to = [-1.2, -0.4, -1.8, 0.1, -0.6, -0.5]
//!     blend = 0.02
//!     [[move]]
//!     kind = "joint"
//!     to = [-0.9, -0.3, -1.7, 0.1, -0.6, -0.4]
//! "#)?;
//! let run = run_program(&rs06l(), &program, &ProgramOptions::default())?;
//! assert_eq!(run.trajectory.samples.len(), run.sample_moves.len());
//! # Ok::<(), geotraj::Error>(())
//! ```
//!
//! How a program runs:
//! 1. every move is checked ([`ProgramError`](crate::error::ProgramError) names it by its
//!    1-based index), then planned from the end of the one before: a `line` is a geodesic of
//!    the pose metric, a `joint` move one of the joint metric, a pose target is reached on the
//!    branch of the shortest geodesic ([`crate::goal::solve_to_pose`]), an `arc` follows its
//!    circle ([`arc`](self) module docs);
//! 2. at a corner with a blend radius the path leaves move `k` where its tool enters the
//!    sphere around the corner and joins move `k + 1` where its tool leaves it, through a
//!    septic in joint space matching both moves to third order; between two stops the
//!    pieces form one curve;
//! 3. one time law runs over each such curve: the time-optimal law under the program's limits
//!    (over the robot's own) by reachability analysis
//!    ([`crate::time_optimal`]), or a rest-to-rest law over the sum of its moves' durations;
//! 4. the samples are checked against every limit and the joint position limits.

mod arc;
mod blend;
mod moves;
mod outcome;
mod path;
mod spec;

pub use outcome::{BlendOutcome, MoveOutcome, ProgramRun};
pub use spec::{MoveKind, MoveSpec, PerJoint, Program, ProgramLimits};

use crate::error::Error;
use crate::geodesic::{BoundaryValueOptions, Guards};
use crate::kinematics::chain_frames;
use crate::limits::Limits;
use crate::planner::PlanOptions;
use crate::robot::Robot;
use crate::time_law::{Phase, TimeLaw};
use crate::time_optimal::{
    check_limits_for_time_optimal, check_samples, PathConstraints, Profile, TimeOptimalOptions,
};
use crate::trajectory::{
    assemble, check_limits, check_position_limits, SamplingOptions, Trajectory,
};
use moves::plan_moves;
use path::{joint_length, stretches, MovePaths, Stretch};

/// The fewest grid segments of the time-optimal law on any piece of a stretch (a move's part
/// or a blend).
const MIN_SEGMENTS_PER_PIECE: usize = 60;

/// The most grid segments of one stretch.
const MAX_SEGMENTS: usize = 200_000;

/// How a program is run.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct ProgramOptions {
    /// Sample rate (Hz). Default 1000.
    pub rate: f64,
    /// The boundary-value solver of the geodesic moves. Default: the planner's
    /// ([`PlanOptions::boundary_value`]).
    pub boundary_value: BoundaryValueOptions,
    /// The time-optimal law; its `segments` are per move (a stretch of `m` moves between two
    /// stops gets `m` times as many). Default: 400 segments per move, otherwise
    /// [`TimeOptimalOptions::default`].
    pub time_optimal: TimeOptimalOptions,
}

impl Default for ProgramOptions {
    fn default() -> Self {
        ProgramOptions {
            rate: 1000.0,
            boundary_value: PlanOptions::default().boundary_value(),
            time_optimal: TimeOptimalOptions {
                segments: 300,
                margin: 1e-3,
                ..Default::default()
            },
        }
    }
}

/// The time law of one stretch.
enum StretchLaw {
    Optimal(Box<Profile>),
    Closed(TimeLaw, f64),
}

impl StretchLaw {
    fn duration(&self) -> f64 {
        match self {
            StretchLaw::Optimal(p) => p.duration(),
            StretchLaw::Closed(_, d) => *d,
        }
    }

    fn phase(&self, t: f64) -> Phase {
        match self {
            StretchLaw::Optimal(p) => p.phase(t),
            StretchLaw::Closed(law, d) => law.phase(t, *d),
        }
    }
}

/// Runs `program` on `robot`: plans every move, blends the corners, times the whole path and
/// samples it at `options.rate` (module docs). The program's `robot`, `base` and `tip` keys are
/// not read (the caller loads the robot).
///
/// Errors: [`Error::Program`] for a malformed program, a move that fails (naming it), or
/// blends that overlap or are larger than half a move; invalid limits or options; the limits'
/// and the time-optimal law's errors ([`Error::InfeasibleLimits`]); a limit crossed by a
/// sample ([`Error::LimitViolation`]).
pub fn run_program(
    robot: &Robot,
    program: &Program,
    options: &ProgramOptions,
) -> Result<ProgramRun, Error> {
    Error::require_positive("sample rate", "positive and finite (Hz)", options.rate)?;
    options.time_optimal.validate()?;
    let (start, law, moves) = plan_moves(robot, program, &options.boundary_value)?;
    let own = program.limits.limits(robot.dof())?;
    own.validate(robot.dof())?;
    let limits = own.or_robot(robot);
    if law == TimeLaw::Optimal {
        check_limits_for_time_optimal(robot, &limits)?;
    }
    let guards = Guards::default();
    let paths = MovePaths::new(robot, &moves, &guards)?;
    let weights = (0..moves.len())
        .map(|k| match moves[k].duration {
            Some(d) if law != TimeLaw::Optimal => Ok(d),
            _ => joint_length(&paths, k),
        })
        .collect::<Result<Vec<_>, Error>>()?;
    let stretches = stretches(robot, &moves, &paths, &weights)?;
    let constraints = if law == TimeLaw::Optimal {
        stretches
            .iter()
            .map(|st| stretch_constraints(robot, &paths, st, &limits, &options.time_optimal))
            .collect::<Result<Vec<_>, Error>>()?
    } else {
        Vec::new()
    };
    let closed = |st: &Stretch| {
        let duration = moves[st.first..=st.last]
            .iter()
            .map(|m| m.duration.unwrap_or(0.0))
            .sum();
        StretchLaw::Closed(law, duration)
    };
    let mut margins = vec![options.time_optimal.margin; stretches.len()];
    let mut laws = match law {
        TimeLaw::Optimal => constraints
            .iter()
            .map(|c| {
                Ok(StretchLaw::Optimal(Box::new(c.profile(
                    robot,
                    margins[0],
                    options.time_optimal.second_order,
                )?)))
            })
            .collect::<Result<Vec<_>, Error>>()?,
        _ => stretches.iter().map(closed).collect(),
    };
    // A sample over a limit (between the grid points where the limits are imposed) repeats
    // its stretch's law with 10 times the margin, at most three times per stretch.
    let mut retries = vec![0; stretches.len()];
    loop {
        let (trajectory, sample_moves, stops) =
            sample(robot, &paths, &stretches, &laws, options.rate, &guards)?;
        let checked = if law == TimeLaw::Optimal {
            check_samples(robot, &limits, &trajectory, options.time_optimal.gravity)
        } else if program.limits.is_empty() {
            Ok(())
        } else {
            check_samples(robot, &own, &trajectory, options.time_optimal.gravity)
        };
        match checked {
            Ok(()) => {
                if law == TimeLaw::Optimal {
                    check_position_limits(robot, &trajectory)?;
                } else {
                    check_limits(robot, &trajectory)?;
                }
                return Ok(outcome(
                    robot,
                    start,
                    &moves,
                    trajectory,
                    sample_moves,
                    stops,
                ));
            }
            Err(e) => {
                let t = match &e {
                    Error::LimitViolation { t, .. } if law == TimeLaw::Optimal => *t,
                    _ => return Err(e),
                };
                let j = stops
                    .partition_point(|&s| s <= t)
                    .saturating_sub(1)
                    .min(laws.len() - 1);
                if retries[j] == 3 {
                    return Err(e);
                }
                retries[j] += 1;
                margins[j] = (margins[j] * 10.0).max(1e-9);
                laws[j] = StretchLaw::Optimal(Box::new(constraints[j].profile(
                    robot,
                    margins[j],
                    options.time_optimal.second_order,
                )?));
            }
        }
    }
}

/// The time-optimal law's constraints along a stretch under `limits`.
fn stretch_constraints(
    robot: &Robot,
    paths: &MovePaths,
    stretch: &Stretch,
    limits: &Limits,
    options: &TimeOptimalOptions,
) -> Result<PathConstraints, Error> {
    // The grid is uniform in sigma: every piece (a short blend too) gets at least
    // MIN_SEGMENTS_PER_PIECE segments, so that the limits imposed at the grid points also hold
    // between them where the path bends most.
    let count = stretch.last - stretch.first + 1;
    let shortest = stretch
        .pieces
        .iter()
        .map(|p| p.length / stretch.total)
        .fold(1.0, f64::min);
    let segments = (options.segments * count)
        .max((MIN_SEGMENTS_PER_PIECE as f64 / shortest).ceil() as usize)
        .min(MAX_SEGMENTS);
    let gravity = options.gravity;
    PathConstraints::along(robot, limits, gravity, segments, &mut |sigma| {
        stretch.point(robot, paths, sigma)
    })
}

/// Samples every stretch in turn at `rate` on one clock, with a sample at every stop.
fn sample(
    robot: &Robot,
    paths: &MovePaths,
    stretches: &[Stretch],
    laws: &[StretchLaw],
    rate: f64,
    guards: &Guards,
) -> Result<(Trajectory, Vec<i32>, Vec<f64>), Error> {
    let mut stops = vec![0.0];
    for law in laws {
        stops.push(stops.last().expect("non-empty") + law.duration());
    }
    let duration = *stops.last().expect("non-empty");
    let sampling = SamplingOptions::uniform(duration, rate);
    sampling.validate()?;
    let mut times = sampling.times();
    times.extend_from_slice(&stops[1..stops.len() - 1]);
    times.sort_by(f64::total_cmp);
    times.dedup_by(|a, b| (*a - *b).abs() <= 1e-12 * duration.max(1.0));
    let mut samples = Vec::with_capacity(times.len());
    let mut labels = Vec::with_capacity(times.len());
    for &t in &times {
        let j = (stops.partition_point(|&s| s <= t).saturating_sub(1)).min(laws.len() - 1);
        let phase = laws[j].phase(t - stops[j]);
        let point = stretches[j].point(robot, paths, phase.s)?;
        samples.push(assemble(robot, t, duration, &phase, &point, guards)?);
        labels.push(stretches[j].label(phase.s));
    }
    let trajectory = Trajectory {
        joint_names: robot.joint_names(),
        duration,
        samples,
    };
    Ok((trajectory, labels, stops))
}

/// The run's record: moves, blends with their times (from the labelled samples), stops.
fn outcome(
    robot: &Robot,
    start: crate::JointVector,
    moves: &[moves::PlannedMove],
    trajectory: Trajectory,
    sample_moves: Vec<i32>,
    stops: Vec<f64>,
) -> ProgramRun {
    let position = |q: &[f64]| -> [f64; 3] { chain_frames(robot, q).tool_position().into() };
    let move_outcomes: Vec<MoveOutcome> = moves
        .iter()
        .map(|m| MoveOutcome {
            kind: m.kind,
            start: m.start.to_vec(),
            end: m.end.to_vec(),
            corner: position(&m.end),
            blend: m.blend,
        })
        .collect();
    let mut blends = Vec::new();
    let mut previous = 0;
    let mut enter = None;
    for (smp, &label) in trajectory.samples.iter().zip(&sample_moves) {
        match (label, enter) {
            (-1, None) => enter = Some((previous, smp.t)),
            (l, Some((after, t_enter))) if l != -1 => {
                let m: &MoveOutcome = &move_outcomes[after as usize - 1];
                blends.push(BlendOutcome {
                    after: after as usize,
                    corner: m.corner,
                    radius: m.blend,
                    t_enter,
                    t_leave: smp.t,
                });
                enter = None;
            }
            _ => {}
        }
        if label != -1 {
            previous = label;
        }
    }
    ProgramRun {
        trajectory,
        sample_moves,
        start_position: position(&start),
        moves: move_outcomes,
        blends,
        stops,
    }
}
