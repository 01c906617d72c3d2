//! The sensitivity of the shooting map, `dq(1)/dv0`, for Newton's method.

use super::dopri5::{integrate_dopri5, Dopri5Options};
use super::integrator::{integrate_on_grid, Integrator};
use crate::error::Error;
use crate::geodesic::state::PathState;
use crate::geodesic::system::{GeodesicSystem, Guards};
use crate::linalg::{JointMatrix, JointVector};
use crate::metric::Metric;
use crate::robot::Robot;

/// Tolerance of the coarse integration whose step sequence the difference quotients use:
/// Newton needs the Jacobian to a few digits only (an error `e` in it slows convergence to a
/// rate of about `e` per iteration), not to the endpoint tolerance.
const COARSE_TOLERANCE: f64 = 1e-7;

/// `dq(1)/dv0` at `(q0, v0)` by forward differences of the shooting map on a frozen step
/// sequence (the map is smooth in `v0` then, which an adaptive sequence is not). DOPRI5 uses
/// the steps of a coarse adaptive run; RK4 its own fixed steps. Returns the Jacobian and the
/// right-hand-side evaluations spent.
pub fn shooting_jacobian(
    robot: &Robot,
    metric: &Metric,
    guards: Guards,
    integrator: &Integrator,
    q0: &JointVector,
    v0: &JointVector,
) -> Result<(JointMatrix, usize), Error> {
    let n = q0.len();
    let sys = GeodesicSystem::new(robot, metric, guards, v0);
    let y0 = PathState { q: *q0, v: *v0 };
    let (grid, base, mut evaluations) = match integrator {
        Integrator::Rk4 { steps } => {
            let grid: Vec<f64> = (0..=*steps).map(|k| k as f64 / *steps as f64).collect();
            let end = integrate_on_grid(&sys, &y0, integrator, &grid)?;
            (grid, end.q, 4 * steps)
        }
        Integrator::Dopri5(_) => {
            let coarse = Dopri5Options {
                rtol: COARSE_TOLERANCE,
                atol: COARSE_TOLERANCE,
                ..Default::default()
            };
            let (path, evals) = integrate_dopri5(&sys, &y0, &coarse)?;
            (path.grid(), path.end().q, evals)
        }
    };
    let stages = match integrator {
        Integrator::Rk4 { .. } => 4,
        Integrator::Dopri5(_) => 6,
    };
    let mut jac = JointMatrix::zeros(n);
    for j in 0..n {
        // Relative step 1e-5: it balances truncation against the integration's round-off,
        // which a stiff metric (pose + lambda * joint on a redundant arm) amplifies. On 50
        // random Panda moves (pose + 1e-3 joint) 1e-7 left 7 unconverged, 1e-5 none.
        let delta = 1e-5 * v0[j].abs().max(1e-2 * v0.max_abs()).max(1e-7);
        let mut vp = *v0;
        vp[j] += delta;
        let sys = GeodesicSystem::new(robot, metric, guards, &vp);
        let end = integrate_on_grid(&sys, &PathState { q: *q0, v: vp }, integrator, &grid)?;
        evaluations += stages * (grid.len() - 1) + 1;
        for i in 0..n {
            jac.set(i, j, (end.q[i] - base[i]) / delta);
        }
    }
    Ok((jac, evaluations))
}

/// Broyden's rank-one update of `jac` after a step `dv` that changed the residual by `df`:
/// `J += (df - J dv) dv^T / (dv^T dv)`.
pub fn broyden_update(jac: &mut JointMatrix, dv: &JointVector, df: &JointVector) {
    let dd = dv.dot(dv);
    if dd.is_nan() || dd <= 0.0 {
        return;
    }
    let r = df.sub(&jac.mul_vector(dv));
    for i in 0..dv.len() {
        for j in 0..dv.len() {
            jac.add_to(i, j, r[i] * dv[j] / dd);
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn broyden_update_satisfies_the_secant_equation_and_leaves_orthogonal_directions() {
        let mut jac =
            JointMatrix::from_fn(3, |i, j| if i == j { 2.0 } else { 0.1 * (i + j) as f64 });
        let before = jac;
        let dv = JointVector::from_slice(&[0.3, -0.2, 0.5]).unwrap();
        let df = JointVector::from_slice(&[1.0, 0.4, -0.7]).unwrap();
        broyden_update(&mut jac, &dv, &df);
        assert!(jac.mul_vector(&dv).sub(&df).max_abs() < 1e-14);
        // A direction orthogonal to dv is mapped as before.
        let w = JointVector::from_slice(&[0.2, 0.3, 0.0]).unwrap();
        assert!(w.dot(&dv).abs() < 1e-15);
        assert!(jac.mul_vector(&w).sub(&before.mul_vector(&w)).max_abs() < 1e-14);
    }
}
