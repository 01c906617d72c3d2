//! Why a motion program cannot be run ([`crate::program`]). Moves are named by their 1-based
//! index in the program (`move 1` is the first `[[move]]` table).

use thiserror::Error;

/// A motion program that does not parse, is inconsistent, or one of whose moves fails.
#[derive(Clone, Debug, PartialEq, Error)]
pub enum ProgramError {
    /// The text is not a valid program (TOML syntax, an unknown key, a wrong type). `index`
    /// names the move whose table holds the error, when it is in one.
    #[error("{}program does not parse: {message}", move_prefix(*index))]
    Parse {
        /// 1-based index of the move, or `None` outside the `[[move]]` tables.
        index: Option<usize>,
        /// The parser's message.
        message: String,
    },
    /// A program without moves.
    #[error("the program has no moves: add at least one [[move]] table")]
    NoMoves,
    /// A move with neither `to` nor `to_pose`.
    #[error(
        "move {index}: no target: give `to` (joint values) or `to_pose` (x, y, z, qx, qy, qz, qw)"
    )]
    MissingTarget {
        /// 1-based index of the move.
        index: usize,
    },
    /// A move with both `to` and `to_pose`.
    #[error("move {index}: both `to` and `to_pose` are given; a move has one target")]
    BothTargets {
        /// 1-based index of the move.
        index: usize,
    },
    /// A key that does not belong to the move's kind (`via` on a line, a missing `via` on an
    /// arc, a `duration` under the optimal time law, ...).
    #[error("move {index}: {message}")]
    Inconsistent {
        /// 1-based index of the move.
        index: usize,
        /// What is wrong.
        message: String,
    },
    /// A blend radius on the last move, where the program ends at rest.
    #[error("move {index}: blend {radius} m on the last move: the program ends at rest there, so its blend must be 0 or left out")]
    BlendOnLastMove {
        /// 1-based index of the move.
        index: usize,
        /// The radius given (m).
        radius: f64,
    },
    /// A blend radius that is negative or not finite.
    #[error("move {index}: blend radius {radius} m must be finite and not negative")]
    BadBlend {
        /// 1-based index of the move.
        index: usize,
        /// The radius given (m).
        radius: f64,
    },
    /// The blend spheres of two consecutive corners intersect.
    #[error(
        "the blends of moves {first} and {second} overlap: their corners are {distance:.6} m apart, \
         less than the sum of the radii {radius_first} m + {radius_second} m"
    )]
    BlendsOverlap {
        /// 1-based index of the first move (its corner is its target).
        first: usize,
        /// 1-based index of the next move.
        second: usize,
        /// Distance between the two corners (m).
        distance: f64,
        /// Blend radius at the first corner (m).
        radius_first: f64,
        /// Blend radius at the second corner (m).
        radius_second: f64,
    },
    /// A blend sphere that reaches past the middle of one of the moves it joins.
    #[error(
        "the blend of move {index} (radius {radius} m) is larger than half of move {move_index}: \
         the tool at the middle of move {move_index} is only {distance:.6} m from the corner"
    )]
    BlendTooLarge {
        /// 1-based index of the move whose end is blended.
        index: usize,
        /// 1-based index of the move the sphere reaches past the middle of.
        move_index: usize,
        /// The radius (m).
        radius: f64,
        /// The tool's distance from the corner at the middle of that move (m).
        distance: f64,
    },
    /// The joint-space blend curve leaves the blend sphere (a sharp reversal at the corner).
    #[error(
        "move {index}: the blend curve of radius {radius} m leaves its sphere (the tool reaches \
         {distance:.6} m from the corner); use a smaller radius or no blend at this corner"
    )]
    BlendLeavesSphere {
        /// 1-based index of the move whose end is blended.
        index: usize,
        /// The radius (m).
        radius: f64,
        /// The largest distance from the corner found along the blend (m).
        distance: f64,
    },
    /// Start, via point and target of an arc on one line (or two of them equal): no circle.
    #[error(
        "move {index}: the arc's start ({}), via point ({}) and target ({}) {why}",
        point(start),
        point(via),
        point(end)
    )]
    NoCircle {
        /// 1-based index of the move.
        index: usize,
        /// Tool position at the start (m).
        start: [f64; 3],
        /// The via point (m).
        via: [f64; 3],
        /// The target position (m).
        end: [f64; 3],
        /// "are collinear", "has a via point equal to an end".
        why: &'static str,
    },
    /// The arm cannot follow the arc's circle (inverse kinematics fails along it).
    #[error("move {index}: the arm cannot follow the arc at angle fraction {s:.4}: {cause}")]
    ArcNotFollowed {
        /// 1-based index of the move.
        index: usize,
        /// Fraction of the arc's angle where it fails.
        s: f64,
        /// Why.
        cause: String,
    },
    /// A move whose planning failed: the library's error for it.
    #[error("move {index}: {source}")]
    Move {
        /// 1-based index of the move.
        index: usize,
        /// The error.
        source: Box<crate::Error>,
    },
}

fn move_prefix(index: Option<usize>) -> String {
    index.map_or_else(String::new, |i| format!("move {i}: "))
}

fn point(p: &[f64; 3]) -> String {
    format!("{:.6}, {:.6}, {:.6}", p[0], p[1], p[2])
}
