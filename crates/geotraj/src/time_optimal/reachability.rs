//! Reachability analysis (Pham and Pham 2018, "A new approach to time-optimal path
//! parameterization based on reachability analysis", IEEE T-RO 34(3), sections III-IV): on a
//! grid `0 = s_0 < ... < s_N = 1` with `x_i = s_d(s_i)^2` and a constant `u_i` on
//! `[s_i, s_{i+1}]`, `x_{i+1} = x_i + 2 h u_i` (exact for constant `u`). The backward pass
//! computes the controllable sets `K_i = [x_lo_i, x_hi_i]` from `K_N = {0}` (rest at the end):
//! the `x_i` from which some admissible `u_i` leads into `K_{i+1}`; the forward pass starts at
//! `x_0 = 0` and takes the largest admissible `u_i` that stays controllable. The result is
//! time-optimal on the grid (Pham 2018, Theorem 2).
//!
//! Constraints on segment `i` are imposed with that segment's `u_i` at three points: `s_i`
//! (with `x_i`), the midpoint (with `x_i + h u_i`) and `s_{i+1}` (with `x_{i+1}`), each linear
//! in `(u_i, x_i)`. This is TOPP-RA's first-order interpolation scheme with a midpoint added,
//! and with an optional known slope of `u` along the segment ([`segment_motion`]): the
//! motion actually output on the segment then meets every limit at both ends and in the
//! middle, and in between up to `O(h^2)`, which the margin covers (see
//! [`super::TimeOptimalOptions::margin`]).

use super::constraints::{PointConstraints, Source};
use super::lp::{add_half_plane, feasible_x, u_range, Line, Stage};
use crate::error::Error;
use crate::limits::LimitKind;
use crate::robot::Robot;

/// The stages of every segment, their lines stored one after the other.
#[derive(Clone, Debug, Default)]
pub(crate) struct Stages {
    upper: Vec<Line>,
    lower: Vec<Line>,
    /// `(upper end, lower end)` of each stage's lines.
    ends: Vec<(usize, usize)>,
    x_range: Vec<(f64, f64)>,
}

impl Stages {
    /// Room for `n` stages of up to `lines` lines on each side.
    pub fn with_capacity(n: usize, lines: usize) -> Stages {
        Stages {
            upper: Vec::with_capacity(n * lines),
            lower: Vec::with_capacity(n * lines),
            ends: Vec::with_capacity(n),
            x_range: Vec::with_capacity(n),
        }
    }

    /// Appends the stage of a segment of length `h` from the constraints at its start, middle
    /// and end, the limits tightened by `margin`; `x_max` are the speed bounds at its start
    /// and middle; `slope` is the segment's `du/ds` (see [`segment_motion`]).
    pub fn push(
        &mut self,
        points: [PointConstraints; 3],
        h: f64,
        margin: f64,
        x_max: [f64; 2],
        slope: f64,
    ) {
        let mut range = (0.0, x_max[0]);
        for (theta, pc) in [0.0, 0.5, 1.0].into_iter().zip(points) {
            let (du, dx) = segment_motion(h, slope, theta);
            let limit = 1.0 - margin;
            for b in pc.bounds {
                // x at the point is x_i + 2 theta h u_i + dx, u there is u_i + du.
                let alpha = b.a + 2.0 * theta * h * b.b;
                let c = b.c + b.a * du + b.b * dx;
                if alpha != 0.0 {
                    // |alpha u + b x + c| <= limit: u between (+-limit - c - b x) / alpha.
                    let inv = 1.0 / alpha;
                    let slope = -b.b * inv;
                    let (hi, lo) = ((limit - c) * inv, (-limit - c) * inv);
                    let (up, low) = if alpha > 0.0 { (hi, lo) } else { (lo, hi) };
                    self.upper.push(Line {
                        intercept: up,
                        slope,
                    });
                    self.lower.push(Line {
                        intercept: low,
                        slope,
                    });
                } else {
                    let (up, low) = (&mut self.upper, &mut self.lower);
                    add_half_plane(alpha, b.b, limit - c, up, low, &mut range);
                    add_half_plane(-alpha, -b.b, limit + c, up, low, &mut range);
                }
            }
        }
        let (_, dx_mid) = segment_motion(h, slope, 0.5);
        let (up, low) = (&mut self.upper, &mut self.lower);
        if x_max[1].is_finite() {
            add_half_plane(h, 1.0, x_max[1] - dx_mid, up, low, &mut range);
        }
        if slope > 0.0 {
            // x at the midpoint stays non-negative: x_i + h u_i + dx_mid >= 0.
            add_half_plane(-h, -1.0, dx_mid, up, low, &mut range);
        }
        self.ends.push((self.upper.len(), self.lower.len()));
        self.x_range.push(range);
    }

    /// The number of stages.
    pub fn len(&self) -> usize {
        self.ends.len()
    }

    /// Stage `i`.
    pub fn get(&self, i: usize) -> Stage<'_> {
        let (u0, l0) = if i == 0 { (0, 0) } else { self.ends[i - 1] };
        let (u1, l1) = self.ends[i];
        Stage {
            upper: &self.upper[u0..u1],
            lower: &self.lower[l0..l1],
            x_lo: self.x_range[i].0,
            x_hi: self.x_range[i].1,
        }
    }

    /// Empties the list, keeping its memory.
    pub fn clear(&mut self) {
        self.upper.clear();
        self.lower.clear();
        self.ends.clear();
        self.x_range.clear();
    }
}

/// How a segment of length `h` with path acceleration `u(s) = u_i + slope (s - s_mid)` departs
/// at `s = s_i + theta h` from the constant-`u_i` motion: `(u - u_i, x - x_i - 2 theta h u_i)`
/// `= (slope h (theta - 1/2), slope h^2 (theta^2 - theta))`, from `dx/ds = 2 u`. Both ends
/// keep `x_{i+1} = x_i + 2 h u_i`; both offsets are constants, so every constraint stays
/// linear in `(u_i, x_i)`.
pub(crate) fn segment_motion(h: f64, slope: f64, theta: f64) -> (f64, f64) {
    (
        slope * h * (theta - 0.5),
        slope * h * h * (theta * theta - theta),
    )
}

/// The grid solution: `x_i` at the `N + 1` grid points, `u_i` on the `N` segments.
pub(crate) struct GridSolution {
    pub x: Vec<f64>,
    pub u: Vec<f64>,
}

/// Backward and forward passes over `n` segments of length `h`, `stage(i, out)` appending the
/// stage of segment `i` to `out`. The backward pass stores every stage in `stages` (emptied
/// first; stage `i` at `n - 1 - i`), the forward pass reads them back. Fails with the index of
/// the segment where no admissible motion exists.
pub(crate) fn solve(
    n: usize,
    h: f64,
    stages: &mut Stages,
    stage: impl Fn(usize, &mut Stages),
) -> Result<GridSolution, usize> {
    stages.clear();
    let mut sets = vec![(0.0, 0.0); n + 1];
    for i in (0..n).rev() {
        stage(i, stages);
        let last = stages.len() - 1;
        sets[i] = feasible_x(&stages.get(last), h, sets[i + 1]).ok_or(i)?;
    }
    if sets[0].0 > 0.0 {
        return Err(0);
    }
    let mut x = vec![0.0; n + 1];
    let mut u = vec![0.0; n];
    for i in 0..n {
        let (_, hi) = u_range(&stages.get(n - 1 - i), h, sets[i + 1], x[i]);
        let next = if i + 1 == n {
            0.0
        } else {
            (x[i] + 2.0 * h * hi).clamp(sets[i + 1].0, sets[i + 1].1)
        };
        u[i] = (next - x[i]) / (2.0 * h);
        x[i + 1] = next;
    }
    Ok(GridSolution { x, u })
}

/// The error for segment `[s, s + h]` without admissible motion: the limit that cannot be met
/// at rest (a torque above its limit against gravity alone) or, failing that, the first
/// constraint whose removal makes the segment feasible, with its value there.
#[allow(clippy::too_many_arguments)]
pub(crate) fn infeasible(
    robot: &Robot,
    s: f64,
    points: [PointConstraints; 3],
    h: f64,
    margin: f64,
    x_max: [f64; 2],
    next: (f64, f64),
) -> Error {
    let error = |source: Source, s: f64, value: f64, limit: f64| Error::InfeasibleLimits {
        kind: source.0,
        joint: source.1.map(|j| j + 1),
        name: match source.1 {
            Some(j) => format!("joint {} ({})", j + 1, robot.joints()[j].name),
            None => "the tool".to_string(),
        },
        s,
        value,
        limit,
    };
    for (theta, pc) in [0.0, 0.5, 1.0].into_iter().zip(points) {
        for (b, &(limit, source)) in pc.bounds.iter().zip(pc.table) {
            if b.c.abs() > 1.0 - margin {
                return error(source, s + theta * h, b.c.abs() * limit, limit);
            }
        }
    }
    for (k, theta) in [0.0, 0.5, 1.0].into_iter().enumerate() {
        for drop in 0..points[k].bounds.len() {
            let mut kept = points[k].bounds.to_vec();
            let b = kept.remove(drop);
            let mut table = points[k].table.to_vec();
            let (limit, source) = table.remove(drop);
            let mut reduced = points;
            reduced[k].bounds = &kept;
            reduced[k].table = &table;
            let mut stages = Stages::default();
            stages.push(reduced, h, margin, x_max, 0.0);
            let stage = stages.get(0);
            if let Some((lo, _)) = feasible_x(&stage, h, next) {
                let (ulo, uhi) = u_range(&stage, h, next, lo);
                let u = 0.5 * (ulo + uhi);
                let x = lo + 2.0 * theta * h * u;
                let value = (b.a * u + b.b * x + b.c).abs() * limit;
                return error(source, s + theta * h, value, limit);
            }
        }
    }
    error(
        (LimitKind::Velocity, None),
        s,
        f64::INFINITY,
        x_max[0].sqrt(),
    )
}
