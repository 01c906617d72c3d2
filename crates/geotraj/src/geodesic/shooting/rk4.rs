//! The classical fourth-order Runge-Kutta method with a fixed step, as in the paper (section 6).

use crate::error::Error;
use crate::geodesic::path::{GeodesicPath, PathStep};
use crate::geodesic::state::PathState;
use crate::geodesic::system::GeodesicSystem;

/// One RK4 step of length `h` from `(s, y)` with `f0 = f(s, y)`.
pub fn rk4_step(
    sys: &GeodesicSystem,
    s: f64,
    y: &PathState,
    f0: &PathState,
    h: f64,
) -> Result<PathState, Error> {
    let k2 = sys.derivative(s + 0.5 * h, &y.add_scaled(0.5 * h, f0))?;
    let k3 = sys.derivative(s + 0.5 * h, &y.add_scaled(0.5 * h, &k2))?;
    let k4 = sys.derivative(s + h, &y.add_scaled(h, &k3))?;
    Ok(PathState::combination(&[
        (1.0, y),
        (h / 6.0, f0),
        (h / 3.0, &k2),
        (h / 3.0, &k3),
        (h / 6.0, &k4),
    ]))
}

/// Integrates `[0, 1]` in `steps` equal steps; the dense path is cubic Hermite on each step.
pub fn integrate_rk4(
    sys: &GeodesicSystem,
    y0: &PathState,
    steps: usize,
) -> Result<(GeodesicPath, usize), Error> {
    let h = 1.0 / steps as f64;
    let mut y = *y0;
    let mut f = sys.derivative(0.0, &y)?;
    // `steps` is at most `MAX_RK4_STEPS` (checked by `Integrator::validate`).
    let mut path = Vec::with_capacity(steps);
    for k in 0..steps {
        sys.check_deadline()?;
        let s = k as f64 * h;
        let y1 = rk4_step(sys, s, &y, &f, h)?;
        let f1 = sys.derivative(s + h, &y1)?;
        path.push(PathStep::hermite(s, h, &y, &f, &y1, &f1));
        (y, f) = (y1, f1);
    }
    Ok((GeodesicPath::new(path, y), 4 * steps + 1))
}

/// The end state after RK4 over the given step boundaries.
pub fn rk4_on_grid(sys: &GeodesicSystem, y0: &PathState, grid: &[f64]) -> Result<PathState, Error> {
    let mut y = *y0;
    for w in grid.windows(2) {
        sys.check_deadline()?;
        let f = sys.derivative(w[0], &y)?;
        y = rk4_step(sys, w[0], &y, &f, w[1] - w[0])?;
    }
    Ok(y)
}

/// The step-doubling (Richardson) estimate of the error in `q` of `path`, the `steps`-step RK4
/// path from `y0`, with the right-hand-side evaluations it took.
///
/// RK4 over the same interval with steps twice as long (on the path's even step boundaries,
/// the last step single when `steps` is odd) has a global error about `2^4 = 16` times
/// larger, so at those boundaries `q_N - q_true ~ (q_N/2 - q_N) / 15` (Hairer, Norsett and
/// Wanner, Solving ODEs I, section II.4). The estimate is the largest `|q_N/2 - q_N|_inf / 15`
/// over them. A one-step path is compared with two steps instead: `|q_1 - q_2|_inf 16 / 15`.
/// The cost is half an integration.
pub fn rk4_error_estimate(
    sys: &GeodesicSystem,
    y0: &PathState,
    path: &GeodesicPath,
    steps: usize,
) -> Result<(f64, usize), Error> {
    if steps == 1 {
        let (halved, evaluations) = integrate_rk4(sys, y0, 2)?;
        let diff = halved.end().q.sub(&path.end().q).max_abs();
        return Ok((diff * 16.0 / 15.0, evaluations));
    }
    let h = 1.0 / steps as f64;
    let fine = path.steps().unwrap_or(&[]);
    let mut y = *y0;
    let mut worst: f64 = 0.0;
    let mut evaluations = 0;
    let mut k = 0;
    while k < steps {
        sys.check_deadline()?;
        let width = if k + 2 <= steps { 2 } else { 1 };
        let f = sys.derivative(k as f64 * h, &y)?;
        y = rk4_step(sys, k as f64 * h, &y, &f, width as f64 * h)?;
        evaluations += 4;
        k += width;
        let reference = match fine.get(k) {
            Some(step) => step.c[0].q,
            None => path.end().q,
        };
        worst = worst.max(y.q.sub(&reference).max_abs());
    }
    Ok((worst / 15.0, evaluations))
}
