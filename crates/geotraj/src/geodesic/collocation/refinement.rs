//! Raising the collocation's degree: the grid of a degree, the degree the decay of the
//! Chebyshev coefficients asks for, and the path moved onto the finer grid.

use super::chebyshev::ChebyshevGrid;
use crate::error::Error;
use crate::linalg::JointVector;

/// The grid of `degree`, as an error when it cannot be built.
pub(super) fn grid_of(degree: usize, tolerance: f64) -> Result<&'static ChebyshevGrid, Error> {
    ChebyshevGrid::cached(degree).ok_or_else(|| Error::CollocationNoConvergence {
        iterations: 0,
        correction: f64::INFINITY,
        tolerance,
        detail: format!("; no collocation grid of degree {degree}"),
    })
}

/// The degree whose last coefficients should fall below `tolerance / 10`, from the geometric
/// decay of the coefficients at `degree` (the tail `tail` at `degree` and `half_tail` at
/// `degree / 2`); between `degree + 4` and `max`.
pub(super) fn next_degree(
    degree: usize,
    tail: f64,
    half_tail: f64,
    tolerance: f64,
    max: usize,
) -> usize {
    let low = degree + 4;
    let guess = if tail > 0.0 && half_tail > tail {
        let rate = (half_tail / tail).ln() / (degree - degree / 2) as f64;
        let more = ((tail / (0.1 * tolerance)).ln() / rate).ceil();
        if more.is_finite() && more > 0.0 {
            degree + more as usize
        } else {
            low
        }
    } else {
        2 * degree
    };
    guess.clamp(low, max.max(low))
}

/// The interpolant through `q` (on `grid`) at the nodes of `finer`, with the ends set
/// exactly to `start` and `end`.
pub(super) fn regrid(
    grid: &ChebyshevGrid,
    q: &[JointVector],
    finer: &ChebyshevGrid,
    start: &JointVector,
    end: &JointVector,
) -> Vec<JointVector> {
    let mut out: Vec<JointVector> = finer
        .nodes()
        .iter()
        .map(|&s| grid.interpolate(q, s))
        .collect();
    out[0] = *start;
    out[finer.degree()] = *end;
    out
}

/// The tail of the interpolant through `q` (on `grid`) re-sampled at half the degree.
pub(super) fn half_degree_tail(grid: &ChebyshevGrid, q: &[JointVector]) -> f64 {
    let half = grid.degree() / 2;
    match ChebyshevGrid::cached(half) {
        Some(h) => {
            let values: Vec<JointVector> =
                h.nodes().iter().map(|&s| grid.interpolate(q, s)).collect();
            h.tail(&values)
        }
        None => f64::INFINITY,
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn next_degree_follows_the_coefficient_decay() {
        // Coefficients falling 10x per degree: 1e-6 at 10, 1e-1 at 5 -> 1e-13 near 17.
        let d = next_degree(10, 1e-6, 1e-1, 1e-12, 128);
        assert!((16..=18).contains(&d), "{d}");
        // No decay information: double, within the limits.
        assert_eq!(next_degree(10, 1e-6, 1e-7, 1e-12, 128), 20);
        assert_eq!(next_degree(100, 1e-6, 1e-7, 1e-12, 128), 128);
    }
}
