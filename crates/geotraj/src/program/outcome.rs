//! [`ProgramRun`]: the trajectory of a whole program, the move each sample belongs to, and
//! what each move and blend did.

use super::spec::MoveKind;
use crate::trajectory::Trajectory;

/// One move of a run.
#[derive(Clone, Debug, PartialEq)]
pub struct MoveOutcome {
    /// Its kind.
    pub kind: MoveKind,
    /// Configuration at its start (rad, m).
    pub start: Vec<f64>,
    /// Configuration at its target (the chosen branch for a pose target).
    pub end: Vec<f64>,
    /// Tool position at its target, the corner (m).
    pub corner: [f64; 3],
    /// Blend radius at its target (m), 0 for a stop.
    pub blend: f64,
}

/// One blend of a run.
#[derive(Clone, Debug, PartialEq)]
pub struct BlendOutcome {
    /// The blend joins move `after` to move `after + 1` (1-based).
    pub after: usize,
    /// The corner, the centre of the blend sphere (m).
    pub corner: [f64; 3],
    /// The sphere's radius (m).
    pub radius: f64,
    /// Time the tool enters the sphere on move `after` (s).
    pub t_enter: f64,
    /// Time it leaves the sphere on move `after + 1` (s).
    pub t_leave: f64,
}

/// A program's trajectory.
#[derive(Clone, Debug, PartialEq)]
pub struct ProgramRun {
    /// The whole program as one trajectory: samples at `k / rate` and at every stop (where the
    /// arm is at rest at a target), the last at the end.
    pub trajectory: Trajectory,
    /// For each sample, the 1-based index of the move it belongs to, `-1` inside a blend.
    pub sample_moves: Vec<i32>,
    /// Tool position at the start (m).
    pub start_position: [f64; 3],
    /// Every move.
    pub moves: Vec<MoveOutcome>,
    /// Every blend.
    pub blends: Vec<BlendOutcome>,
    /// Times (s) of the stops: the start, every target without a blend, the end.
    pub stops: Vec<f64>,
}
