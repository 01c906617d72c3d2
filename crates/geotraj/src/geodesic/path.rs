//! A geodesic as a dense path `s -> (q(s), dq/ds(s))` on `[0, 1]`: the integrator's steps with
//! their continuous extension.

use super::collocation::chebyshev::ChebyshevGrid;
use super::state::PathState;
use crate::linalg::JointVector;

/// One step `[s0, s0 + h]` in Hairer's form: with `theta = (s - s0) / h`,
/// `y = c1 + theta (c2 + (1 - theta) (c3 + theta (c4 + (1 - theta) c5)))`.
/// Dormand-Prince 5(4) fills all five (4th-order dense output); a cubic Hermite step
/// (for RK4) has `c5 = 0`.
#[derive(Clone, Copy, Debug)]
pub struct PathStep {
    /// Start of the step.
    pub s0: f64,
    /// Length of the step.
    pub h: f64,
    /// The five coefficients.
    pub c: [PathState; 5],
}

impl PathStep {
    /// The cubic Hermite step through `y0`, `y1` with derivatives `f0`, `f1`.
    pub fn hermite(
        s0: f64,
        h: f64,
        y0: &PathState,
        f0: &PathState,
        y1: &PathState,
        f1: &PathState,
    ) -> PathStep {
        let c2 = y1.sub(y0);
        let c3 = PathState::combination(&[(h, f0), (-1.0, &c2)]);
        let c4 = PathState::combination(&[(1.0, &c2), (-h, f1), (-1.0, &c3)]);
        let zero = PathState::combination(&[(0.0, y0)]);
        PathStep {
            s0,
            h,
            c: [*y0, c2, c3, c4, zero],
        }
    }

    /// The state at `s` (meant for `s` inside the step).
    pub fn eval(&self, s: f64) -> PathState {
        let th = (s - self.s0) / self.h;
        let th1 = 1.0 - th;
        let [c1, c2, c3, c4, c5] = &self.c;
        let mut out = *c1;
        let at =
            |a: f64, b: f64, c: f64, d: f64, e: f64| a + th * (b + th1 * (c + th * (d + th1 * e)));
        for i in 0..c1.q.len() {
            out.q[i] = at(c1.q[i], c2.q[i], c3.q[i], c4.q[i], c5.q[i]);
            out.v[i] = at(c1.v[i], c2.v[i], c3.v[i], c4.v[i], c5.v[i]);
        }
        out
    }
}

/// A dense geodesic on `[0, 1]`: either an integrator's steps with their continuous extension
/// (shooting), or one polynomial per joint through its values at Chebyshev-Lobatto nodes
/// (collocation).
#[derive(Clone, Debug)]
pub struct GeodesicPath {
    form: Form,
}

#[derive(Clone, Debug)]
enum Form {
    Steps {
        steps: Vec<PathStep>,
        end: PathState,
    },
    Polynomial {
        grid: &'static ChebyshevGrid,
        q: Vec<JointVector>,
        v: Vec<JointVector>,
    },
}

/// Nodes (in `[0, 1]`) and weights of 3-point Gauss-Legendre quadrature, exact for degree 5.
pub(crate) fn gauss_legendre_3() -> [(f64, f64); 3] {
    let d = 0.5 * 0.6f64.sqrt();
    [
        (0.5 - d, 5.0 / 18.0),
        (0.5, 8.0 / 18.0),
        (0.5 + d, 5.0 / 18.0),
    ]
}

impl GeodesicPath {
    /// A path from its steps (in order, covering `[0, 1]`) and its end state.
    pub fn new(steps: Vec<PathStep>, end: PathState) -> GeodesicPath {
        GeodesicPath {
            form: Form::Steps { steps, end },
        }
    }

    /// The interpolating polynomial through `q` at the nodes of `grid`, with `v` its
    /// derivative there.
    pub(crate) fn polynomial(
        grid: &'static ChebyshevGrid,
        q: Vec<JointVector>,
        v: Vec<JointVector>,
    ) -> GeodesicPath {
        GeodesicPath {
            form: Form::Polynomial { grid, q, v },
        }
    }

    /// The state at `s`, clamped to `[0, 1]`.
    pub fn eval(&self, s: f64) -> PathState {
        let s = s.clamp(0.0, 1.0);
        match &self.form {
            Form::Steps { steps, end } => {
                if s >= 1.0 {
                    return *end;
                }
                // The last step whose start is <= s.
                let k = steps.partition_point(|st| st.s0 <= s).saturating_sub(1);
                steps[k].eval(s)
            }
            Form::Polynomial { grid, q, v } => PathState {
                q: grid.interpolate(q, s),
                v: grid.interpolate(v, s),
            },
        }
    }

    /// The state at `s = 0`.
    pub fn start(&self) -> PathState {
        match &self.form {
            Form::Steps { steps, .. } => steps[0].c[0],
            Form::Polynomial { q, v, .. } => PathState { q: q[0], v: v[0] },
        }
    }

    /// The state at `s = 1`.
    pub fn end(&self) -> PathState {
        match &self.form {
            Form::Steps { end, .. } => *end,
            Form::Polynomial { q, v, .. } => PathState {
                q: q[q.len() - 1],
                v: v[v.len() - 1],
            },
        }
    }

    /// The integrator's steps; `None` for a collocation polynomial.
    pub fn steps(&self) -> Option<&[PathStep]> {
        match &self.form {
            Form::Steps { steps, .. } => Some(steps),
            Form::Polynomial { .. } => None,
        }
    }

    /// The points where the path carries its full accuracy: the step boundaries
    /// `0 = s_0 < ... < s_m = 1`, or the collocation nodes.
    pub fn grid(&self) -> Vec<f64> {
        match &self.form {
            Form::Steps { steps, .. } => {
                let mut g: Vec<f64> = steps.iter().map(|s| s.s0).collect();
                g.push(1.0);
                g
            }
            Form::Polynomial { grid, .. } => grid.nodes().to_vec(),
        }
    }

    /// The nodes for Hermite interpolation between exact values ([`crate::trajectory`]): the
    /// step boundaries, or for a collocation polynomial (exact everywhere) `2N + 1` equally
    /// spaced points. Their spacing `1 / 2N` is a third of the widest Chebyshev interval
    /// (about `pi / 2N`), and unlike the nodes themselves, which crowd to `pi^2 / 8N^2` at the
    /// ends, it does not magnify the rounding of the node values in the interpolated
    /// derivatives.
    pub fn interpolation_nodes(&self) -> Vec<f64> {
        match &self.form {
            Form::Steps { .. } => self.grid(),
            Form::Polynomial { grid, .. } => {
                let m = 2 * grid.degree();
                (0..=m).map(|k| k as f64 / m as f64).collect()
            }
        }
    }

    /// Quadrature points and weights on `[0, 1]` matched to the path: 3-point Gauss-Legendre
    /// on every step, or Clenshaw-Curtis on the collocation nodes (spectrally accurate for
    /// the polynomial path).
    pub fn quadrature(&self) -> Vec<(f64, f64)> {
        match &self.form {
            Form::Steps { steps, .. } => steps
                .iter()
                .flat_map(|st| {
                    gauss_legendre_3()
                        .into_iter()
                        .map(move |(x, w)| (st.s0 + x * st.h, w * st.h))
                })
                .collect(),
            Form::Polynomial { grid, .. } => grid
                .nodes()
                .iter()
                .copied()
                .zip(grid.weights().iter().copied())
                .collect(),
        }
    }

    /// True for the steps of a fixed-step integration (RK4): every step as long as the
    /// first.
    pub fn has_equal_steps(&self) -> bool {
        match &self.form {
            Form::Steps { steps, .. } => steps
                .iter()
                .all(|s| (s.h - steps[0].h).abs() <= 1e-12 * steps[0].h),
            Form::Polynomial { .. } => false,
        }
    }

    /// Largest `|dq/ds|_inf` over [`GeodesicPath::grid`].
    pub fn peak_speed(&self) -> f64 {
        match &self.form {
            Form::Steps { steps, end } => steps
                .iter()
                .map(|st| st.c[0].v.max_abs())
                .fold(end.v.max_abs(), f64::max),
            Form::Polynomial { v, .. } => v.iter().map(|x| x.max_abs()).fold(0.0, f64::max),
        }
    }
}
