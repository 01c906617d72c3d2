//! The length of a path in a metric: `integral sqrt(v^T G(q) v) ds`.

use super::path::{gauss_legendre_3, GeodesicPath};
use crate::metric::{metric_tensor, Metric};
use crate::robot::Robot;

/// The metric speed `sqrt(v^T G(q) v)` (constant along a geodesic).
pub fn metric_speed(robot: &Robot, metric: &Metric, q: &[f64], v: &[f64]) -> f64 {
    let g = metric_tensor(robot, metric, q);
    let v = crate::linalg::JointVector::from_slice(v).expect("dof <= MAX_JOINTS");
    g.quadratic_form(&v, &v).max(0.0).sqrt()
}

/// Length of `path` in `metric`, by its own quadrature ([`GeodesicPath::quadrature`]), with
/// the largest relative deviation of the metric speed from its mean (a geodesic has constant
/// speed, so this measures the solution's fidelity).
pub fn path_length(robot: &Robot, metric: &Metric, path: &GeodesicPath) -> (f64, f64) {
    let mut length = 0.0;
    let (mut lo, mut hi) = (f64::INFINITY, 0.0_f64);
    for (s, w) in path.quadrature() {
        let y = path.eval(s);
        let speed = metric_speed(robot, metric, &y.q, &y.v);
        lo = lo.min(speed);
        hi = hi.max(speed);
        length += w * speed;
    }
    let spread = if length > 0.0 {
        (hi - lo) / length
    } else {
        0.0
    };
    (length, spread)
}

/// Length in `metric` of the joint-space straight line `q0 + s (q1 - q0)`, by 3-point
/// Gauss-Legendre quadrature on `segments` equal pieces: the baseline a geodesic must not
/// exceed (it is the shortest path in its metric).
pub fn joint_line_length(
    robot: &Robot,
    metric: &Metric,
    q0: &[f64],
    q1: &[f64],
    segments: usize,
) -> f64 {
    let dq: Vec<f64> = q0.iter().zip(q1).map(|(a, b)| b - a).collect();
    let h = 1.0 / segments as f64;
    let mut length = 0.0;
    for k in 0..segments {
        for (x, w) in gauss_legendre_3() {
            let s = (k as f64 + x) * h;
            let q: Vec<f64> = q0.iter().zip(&dq).map(|(a, d)| a + s * d).collect();
            length += w * h * metric_speed(robot, metric, &q, &dq);
        }
    }
    length
}
