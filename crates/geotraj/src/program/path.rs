//! The program's path: between two stops, one curve in joint space made of the moves' paths
//! cut at the blend spheres and the blend curves that join them, on one parameter
//! `sigma in [0, 1]` (docs/programs.md, section "Blends").
//!
//! Move `k` has a weight `w_k` (its joint-space length under the optimal law, its duration
//! under a duration law). Its remaining part `s in [s_in, s_out]` takes `w_k (s_out - s_in)` of
//! the stretch's raw parameter, the blend after it `w_k (1 - s_out) + w_{k+1} s_in'`; dividing
//! by the total `W` gives `sigma`. On a move's part `ds/dsigma = W / w_k` is constant, so the
//! `n`-th derivative with respect to `sigma` is the `n`-th with respect to `s` times
//! `(W / w_k)^n`: outside the spheres the path is the move's own.

use super::blend::{BlendCurve, EndState};
use super::moves::{MoveGeometry, PlannedMove};
use crate::error::{Error, ProgramError};
use crate::geodesic::Guards;
use crate::kinematics::{chain_frames, tool_motion, SpatialVector, ToolMotion};
use crate::linalg::JointVector;
use crate::robot::Robot;
use crate::trajectory::{PathInterpolant, PathPoint};
use nalgebra::Vector3;

/// Every move's path, evaluated in its own parameter `s`: a geodesic's interpolant, or the
/// arc's through its exact nodes.
pub(crate) struct MovePaths<'a> {
    robot: &'a Robot,
    paths: Vec<PathInterpolant<'a>>,
}

impl<'a> MovePaths<'a> {
    pub(crate) fn new(
        robot: &'a Robot,
        moves: &'a [PlannedMove],
        guards: &'a Guards,
    ) -> Result<MovePaths<'a>, Error> {
        let paths = moves
            .iter()
            .map(|m| match &m.geometry {
                MoveGeometry::Geodesic { geodesic, metric } => {
                    PathInterpolant::new(robot, metric, geodesic, guards)
                }
                MoveGeometry::Arc(arc) => Ok(PathInterpolant::from_points(
                    robot.dof(),
                    &arc.grid,
                    &arc.points,
                )),
            })
            .collect::<Result<Vec<_>, _>>()?;
        Ok(MovePaths { robot, paths })
    }

    /// Move `k` (0-based) at `s`.
    pub(crate) fn point(&self, k: usize, s: f64) -> Result<PathPoint, Error> {
        self.paths[k].point(s)
    }

    /// The tool position of move `k` at `s`.
    pub(crate) fn tool_position(&self, k: usize, s: f64) -> Result<Vector3<f64>, Error> {
        let p = self.point(k, s)?;
        Ok(chain_frames(self.robot, &p.q).tool_position())
    }
}

/// What a piece of a stretch is.
#[derive(Clone, Debug)]
pub(crate) enum PieceKind {
    /// Move `index` (0-based) on `s in [s0, s1]`.
    Move { index: usize, s0: f64, s1: f64 },
    /// A blend.
    Blend { curve: Box<BlendCurve> },
}

/// A piece on `[start, start + length]` of the raw parameter.
#[derive(Clone, Debug)]
pub(crate) struct Piece {
    pub start: f64,
    pub length: f64,
    pub kind: PieceKind,
}

/// The path between two stops.
#[derive(Clone, Debug)]
pub(crate) struct Stretch {
    pub pieces: Vec<Piece>,
    /// The raw parameter's total `W`.
    pub total: f64,
    /// The moves it covers (0-based, first and last).
    pub first: usize,
    pub last: usize,
}

/// Where the tool leaves (`exit`) and enters (`entry`) the moves around the blended corners.
#[derive(Clone, Copy, Debug)]
struct Cut {
    s_in: f64,
    s_out: f64,
}

/// The largest `s` (`from_end`) or smallest (`!from_end`) where the tool of move `k` is
/// `radius` from `corner`: a scan in steps of 1/64 from the end, then bisection. `None` when the
/// whole move is inside the sphere.
fn sphere_crossing(
    paths: &MovePaths,
    k: usize,
    corner: &Vector3<f64>,
    radius: f64,
    from_end: bool,
) -> Result<Option<f64>, Error> {
    let at = |j: f64| if from_end { 1.0 - j } else { j };
    let inside = |s: f64| -> Result<bool, Error> {
        Ok((paths.tool_position(k, s)? - corner).norm() < radius)
    };
    let steps = 64;
    let mut previous = 0.0;
    for i in 1..=steps {
        let j = i as f64 / steps as f64;
        if !inside(at(j))? {
            let (mut a, mut b) = (previous, j);
            for _ in 0..60 {
                let m = 0.5 * (a + b);
                if inside(at(m))? {
                    a = m;
                } else {
                    b = m;
                }
            }
            return Ok(Some(at(b)));
        }
        previous = j;
    }
    Ok(None)
}

/// The stretches of a program: a new one after every move with blend 0. `weights[k]` is move
/// `k`'s weight. Errors: overlapping blends, blends larger than half a move, and blend curves
/// that leave their sphere, each naming the moves.
pub(crate) fn stretches(
    robot: &Robot,
    moves: &[PlannedMove],
    paths: &MovePaths,
    weights: &[f64],
) -> Result<Vec<Stretch>, Error> {
    let n = robot.dof();
    let corner: Vec<Vector3<f64>> = moves
        .iter()
        .map(|m| chain_frames(robot, &m.end).tool_position())
        .collect();
    // Overlapping spheres at consecutive corners.
    for k in 1..moves.len() {
        let (r0, r1) = (moves[k - 1].blend, moves[k].blend);
        let distance = (corner[k] - corner[k - 1]).norm();
        if r0 > 0.0 && r1 > 0.0 && distance < r0 + r1 {
            return Err(Box::new(ProgramError::BlendsOverlap {
                first: k,
                second: k + 1,
                distance,
                radius_first: r0,
                radius_second: r1,
            })
            .into());
        }
    }
    let mut cuts = vec![
        Cut {
            s_in: 0.0,
            s_out: 1.0
        };
        moves.len()
    ];
    for k in 0..moves.len() {
        let radius = moves[k].blend;
        if radius == 0.0 {
            continue;
        }
        let too_large = |m: usize| -> Result<Error, Error> {
            Ok(Box::new(ProgramError::BlendTooLarge {
                index: k + 1,
                move_index: m + 1,
                radius,
                distance: (paths.tool_position(m, 0.5)? - corner[k]).norm(),
            })
            .into())
        };
        let exit = sphere_crossing(paths, k, &corner[k], radius, true)?;
        match exit {
            Some(s) if s >= 0.5 => cuts[k].s_out = s,
            _ => return Err(too_large(k)?),
        }
        let entry = sphere_crossing(paths, k + 1, &corner[k], radius, false)?;
        match entry {
            Some(s) if s <= 0.5 => cuts[k + 1].s_in = s,
            _ => return Err(too_large(k + 1)?),
        }
    }
    let mut out = Vec::new();
    let mut first = 0;
    let mut pieces = Vec::new();
    let mut raw = 0.0;
    for k in 0..moves.len() {
        let (w, cut) = (weights[k], cuts[k]);
        let length = w * (cut.s_out - cut.s_in);
        if length > 0.0 {
            pieces.push(Piece {
                start: raw,
                length,
                kind: PieceKind::Move {
                    index: k,
                    s0: cut.s_in,
                    s1: cut.s_out,
                },
            });
            raw += length;
        }
        if moves[k].blend > 0.0 {
            let (w1, next) = (weights[k + 1], cuts[k + 1]);
            let length = w * (1.0 - cut.s_out) + w1 * next.s_in;
            // Derivatives in the blend's parameter u: d/du = (length / w) d/ds on move k,
            // (length / w1) d/ds on move k + 1.
            let end = |p: PathPoint, scale: f64| EndState {
                q: p.q,
                d1: p.v.scaled(scale),
                d2: p.a.scaled(scale * scale),
                d3: p.j.scaled(scale * scale * scale),
            };
            let a = end(paths.point(k, cut.s_out)?, length / w);
            let b = end(paths.point(k + 1, next.s_in)?, length / w1);
            let curve = BlendCurve::new(n, &a, &b);
            check_inside(robot, &curve, &corner[k], moves[k].blend, k + 1)?;
            pieces.push(Piece {
                start: raw,
                length,
                kind: PieceKind::Blend {
                    curve: Box::new(curve),
                },
            });
            raw += length;
        } else {
            out.push(Stretch {
                pieces: std::mem::take(&mut pieces),
                total: raw,
                first,
                last: k,
            });
            first = k + 1;
            raw = 0.0;
        }
    }
    Ok(out)
}

/// Checks that the blend curve's tool stays within `radius` of `corner` (at 65 points).
fn check_inside(
    robot: &Robot,
    curve: &BlendCurve,
    corner: &Vector3<f64>,
    radius: f64,
    index: usize,
) -> Result<(), Error> {
    let distance = (0..=64)
        .map(|i| {
            let [q, ..] = curve.eval(i as f64 / 64.0);
            (chain_frames(robot, &q).tool_position() - corner).norm()
        })
        .fold(0.0, f64::max);
    if distance > radius * (1.0 + 1e-9) {
        return Err(Box::new(ProgramError::BlendLeavesSphere {
            index,
            radius,
            distance,
        })
        .into());
    }
    Ok(())
}

impl Stretch {
    /// The piece holding `sigma`'s raw value.
    fn piece_at(&self, raw: f64) -> usize {
        self.pieces
            .partition_point(|p| p.start <= raw)
            .saturating_sub(1)
    }

    /// The move index a sample at `sigma` belongs to: 1-based, `-1` inside a blend.
    pub(crate) fn label(&self, sigma: f64) -> i32 {
        let raw = sigma.clamp(0.0, 1.0) * self.total;
        match &self.pieces[self.piece_at(raw)].kind {
            PieceKind::Move { index, .. } => *index as i32 + 1,
            PieceKind::Blend { .. } => -1,
        }
    }

    /// The path point at `sigma in [0, 1]`, derivatives with respect to `sigma`.
    pub(crate) fn point(
        &self,
        robot: &Robot,
        paths: &MovePaths,
        sigma: f64,
    ) -> Result<PathPoint, Error> {
        let raw = sigma.clamp(0.0, 1.0) * self.total;
        let piece = &self.pieces[self.piece_at(raw)];
        let u = ((raw - piece.start) / piece.length).clamp(0.0, 1.0);
        match &piece.kind {
            PieceKind::Move { index, s0, s1 } => {
                let p = paths.point(*index, s0 + u * (s1 - s0))?;
                // ds/dsigma = (s1 - s0) W / length = W / w_k.
                let k = (s1 - s0) * self.total / piece.length;
                Ok(scaled(&p, k))
            }
            PieceKind::Blend { curve, .. } => {
                let [q, d1, d2, d3] = curve.eval(u);
                let k = self.total / piece.length;
                let (v, a, j) = (d1.scaled(k), d2.scaled(k * k), d3.scaled(k * k * k));
                let frames = chain_frames(robot, &q);
                let tool = tool_motion(&frames, &v, &a, &j);
                Ok(PathPoint { q, v, a, j, tool })
            }
        }
    }
}

/// The path point with its parameter scaled: `n`-th derivatives times `k^n`.
fn scaled(p: &PathPoint, k: f64) -> PathPoint {
    let (k2, k3) = (k * k, k * k * k);
    let spatial = |v: &SpatialVector, f: f64| SpatialVector {
        linear: v.linear * f,
        angular: v.angular * f,
    };
    PathPoint {
        q: p.q,
        v: p.v.scaled(k),
        a: p.a.scaled(k2),
        j: p.j.scaled(k3),
        tool: ToolMotion {
            velocity: spatial(&p.tool.velocity, k),
            acceleration: spatial(&p.tool.acceleration, k2),
            jerk: spatial(&p.tool.jerk, k3),
        },
    }
}

/// Move `k`'s weight under the optimal law: its joint-space length, summed over 32 chords.
pub(crate) fn joint_length(paths: &MovePaths, k: usize) -> Result<f64, Error> {
    let mut previous: Option<JointVector> = None;
    let mut length = 0.0;
    for i in 0..=32 {
        let q = paths.point(k, i as f64 / 32.0)?.q;
        if let Some(p) = previous {
            length += q.sub(&p).norm();
        }
        previous = Some(q);
    }
    Ok(length)
}
