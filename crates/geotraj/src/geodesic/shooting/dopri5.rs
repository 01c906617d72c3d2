//! The Dormand-Prince 5(4) embedded Runge-Kutta pair with step-size control and its 4th-order
//! continuous extension (Hairer, Norsett, Wanner, *Solving Ordinary Differential Equations I*,
//! section II.5 and II.6; the coefficients of their code DOPRI5).

use crate::error::Error;
use crate::geodesic::path::{GeodesicPath, PathStep};
use crate::geodesic::state::PathState;
use crate::geodesic::system::GeodesicSystem;

const C2: f64 = 1.0 / 5.0;
const C3: f64 = 3.0 / 10.0;
const C4: f64 = 4.0 / 5.0;
const C5: f64 = 8.0 / 9.0;
const A21: f64 = 1.0 / 5.0;
const A31: f64 = 3.0 / 40.0;
const A32: f64 = 9.0 / 40.0;
const A41: f64 = 44.0 / 45.0;
const A42: f64 = -56.0 / 15.0;
const A43: f64 = 32.0 / 9.0;
const A51: f64 = 19372.0 / 6561.0;
const A52: f64 = -25360.0 / 2187.0;
const A53: f64 = 64448.0 / 6561.0;
const A54: f64 = -212.0 / 729.0;
const A61: f64 = 9017.0 / 3168.0;
const A62: f64 = -355.0 / 33.0;
const A63: f64 = 46732.0 / 5247.0;
const A64: f64 = 49.0 / 176.0;
const A65: f64 = -5103.0 / 18656.0;
const A71: f64 = 35.0 / 384.0;
const A73: f64 = 500.0 / 1113.0;
const A74: f64 = 125.0 / 192.0;
const A75: f64 = -2187.0 / 6784.0;
const A76: f64 = 11.0 / 84.0;
const E1: f64 = 71.0 / 57600.0;
const E3: f64 = -71.0 / 16695.0;
const E4: f64 = 71.0 / 1920.0;
const E5: f64 = -17253.0 / 339200.0;
const E6: f64 = 22.0 / 525.0;
const E7: f64 = -1.0 / 40.0;
const D1: f64 = -12715105075.0 / 11282082432.0;
const D3: f64 = 87487479700.0 / 32700410799.0;
const D4: f64 = -10690763975.0 / 1880347072.0;
const D5: f64 = 701980252875.0 / 199316789632.0;
const D6: f64 = -1453857185.0 / 822651844.0;
const D7: f64 = 69997945.0 / 29380423.0;

/// Tolerances and limits of the adaptive integration.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Dopri5Options {
    /// Relative tolerance per component.
    pub rtol: f64,
    /// Absolute tolerance per component (rad, or rad per unit path parameter).
    pub atol: f64,
    /// Most steps before giving up.
    pub max_steps: usize,
}

impl Default for Dopri5Options {
    fn default() -> Self {
        Dopri5Options {
            rtol: 1e-12,
            atol: 1e-12,
            max_steps: 100_000,
        }
    }
}

/// One Dormand-Prince step: the 5th-order solution, `f` there (FSAL), the error estimate and
/// the dense-output coefficients.
struct Step {
    y1: PathState,
    f1: PathState,
    err: PathState,
    dense: PathStep,
}

fn step(
    sys: &GeodesicSystem,
    s: f64,
    y: &PathState,
    k1: &PathState,
    h: f64,
) -> Result<Step, Error> {
    let k2 = sys.derivative(s + C2 * h, &y.add_scaled(h * A21, k1))?;
    let k3 = sys.derivative(
        s + C3 * h,
        &PathState::combination(&[(1.0, y), (h * A31, k1), (h * A32, &k2)]),
    )?;
    let k4 = sys.derivative(
        s + C4 * h,
        &PathState::combination(&[(1.0, y), (h * A41, k1), (h * A42, &k2), (h * A43, &k3)]),
    )?;
    let k5 = sys.derivative(
        s + C5 * h,
        &PathState::combination(&[
            (1.0, y),
            (h * A51, k1),
            (h * A52, &k2),
            (h * A53, &k3),
            (h * A54, &k4),
        ]),
    )?;
    let k6 = sys.derivative(
        s + h,
        &PathState::combination(&[
            (1.0, y),
            (h * A61, k1),
            (h * A62, &k2),
            (h * A63, &k3),
            (h * A64, &k4),
            (h * A65, &k5),
        ]),
    )?;
    let y1 = PathState::combination(&[
        (1.0, y),
        (h * A71, k1),
        (h * A73, &k3),
        (h * A74, &k4),
        (h * A75, &k5),
        (h * A76, &k6),
    ]);
    let k7 = sys.derivative(s + h, &y1)?;
    let err = PathState::combination(&[
        (h * E1, k1),
        (h * E3, &k3),
        (h * E4, &k4),
        (h * E5, &k5),
        (h * E6, &k6),
        (h * E7, &k7),
    ]);
    let c2 = y1.sub(y);
    let c3 = PathState::combination(&[(h, k1), (-1.0, &c2)]);
    let c4 = PathState::combination(&[(1.0, &c2), (-h, &k7), (-1.0, &c3)]);
    let c5 = PathState::combination(&[
        (h * D1, k1),
        (h * D3, &k3),
        (h * D4, &k4),
        (h * D5, &k5),
        (h * D6, &k6),
        (h * D7, &k7),
    ]);
    Ok(Step {
        y1,
        f1: k7,
        err,
        dense: PathStep {
            s0: s,
            h,
            c: [*y, c2, c3, c4, c5],
        },
    })
}

/// RMS of `e_i / (atol + rtol max(|y0_i|, |y1_i|))`.
fn error_norm(opts: &Dopri5Options, y0: &PathState, y1: &PathState, e: &PathState) -> f64 {
    let n = y0.q.len();
    let mut sum = 0.0;
    for i in 0..n {
        for (a, b, d) in [(y0.q[i], y1.q[i], e.q[i]), (y0.v[i], y1.v[i], e.v[i])] {
            let sk = opts.atol + opts.rtol * a.abs().max(b.abs());
            sum += (d / sk).powi(2);
        }
    }
    (sum / (2 * n) as f64).sqrt()
}

/// Hairer's starting step size (HINIT).
fn initial_step(
    sys: &GeodesicSystem,
    opts: &Dopri5Options,
    y0: &PathState,
    f0: &PathState,
) -> Result<f64, Error> {
    let d0 = error_norm(opts, y0, y0, y0);
    let d1 = error_norm(opts, y0, y0, f0);
    let h0 = if d0 < 1e-5 || d1 < 1e-5 {
        1e-6
    } else {
        0.01 * d0 / d1
    };
    let h0 = h0.min(1.0);
    let y1 = y0.add_scaled(h0, f0);
    let f1 = sys.derivative(h0, &y1)?;
    let d2 = error_norm(opts, y0, y0, &f1.sub(f0)) / h0;
    let h1 = if d1.max(d2) <= 1e-15 {
        (h0 * 1e-3).max(1e-6)
    } else {
        (0.01 / d1.max(d2)).powf(0.2)
    };
    Ok((100.0 * h0).min(h1).min(1.0))
}

/// Integrates `[0, 1]` adaptively; returns the dense path and the number of right-hand-side
/// evaluations.
pub fn integrate_dopri5(
    sys: &GeodesicSystem,
    y0: &PathState,
    opts: &Dopri5Options,
) -> Result<(GeodesicPath, usize), Error> {
    let mut f = sys.derivative(0.0, y0)?;
    let mut evals = 1;
    let mut h = initial_step(sys, opts, y0, &f)?;
    evals += 1;
    let (mut s, mut y) = (0.0, *y0);
    let mut steps = Vec::new();
    let mut rejected_last = false;
    while s < 1.0 {
        if steps.len() >= opts.max_steps {
            return Err(Error::StepSizeUnderflow { s, step: h });
        }
        if h < 1e-12 {
            return Err(Error::StepSizeUnderflow { s, step: h });
        }
        sys.check_deadline()?;
        let last = s + h >= 1.0 - 1e-12;
        let h_try = if last { 1.0 - s } else { h };
        let st = step(sys, s, &y, &f, h_try)?;
        evals += 6;
        let err = error_norm(opts, &y, &st.y1, &st.err);
        if err <= 1.0 {
            steps.push(st.dense);
            s = if last { 1.0 } else { s + h_try };
            y = st.y1;
            f = st.f1;
            let fac = if err == 0.0 {
                5.0
            } else {
                (0.9 * err.powf(-0.2)).clamp(0.2, 5.0)
            };
            h = h_try * if rejected_last { fac.min(1.0) } else { fac };
            rejected_last = false;
        } else {
            h = h_try * (0.9 * err.powf(-0.2)).clamp(0.2, 1.0);
            rejected_last = true;
        }
    }
    Ok((GeodesicPath::new(steps, y), evals))
}

/// The end state of Dormand-Prince steps over the given boundaries (no error control): the
/// shooting map with a frozen step sequence, smooth in the initial state, for difference
/// quotients.
pub fn dopri5_on_grid(
    sys: &GeodesicSystem,
    y0: &PathState,
    grid: &[f64],
) -> Result<PathState, Error> {
    let mut y = *y0;
    let mut f = sys.derivative(0.0, &y)?;
    for w in grid.windows(2) {
        sys.check_deadline()?;
        let st = step(sys, w[0], &y, &f, w[1] - w[0])?;
        (y, f) = (st.y1, st.f1);
    }
    Ok(y)
}

/// Dormand-Prince steps over the given boundaries (no error control) with their dense output:
/// the path of the frozen-step shooting map of [`dopri5_on_grid`], and its evaluation count.
pub fn dopri5_path_on_grid(
    sys: &GeodesicSystem,
    y0: &PathState,
    grid: &[f64],
) -> Result<(GeodesicPath, usize), Error> {
    let mut y = *y0;
    let mut f = sys.derivative(0.0, &y)?;
    let mut steps = Vec::with_capacity(grid.len().saturating_sub(1));
    for w in grid.windows(2) {
        sys.check_deadline()?;
        let st = step(sys, w[0], &y, &f, w[1] - w[0])?;
        steps.push(st.dense);
        (y, f) = (st.y1, st.f1);
    }
    let evaluations = 6 * steps.len() + 1;
    Ok((GeodesicPath::new(steps, y), evaluations))
}
