//! The boundary-value problem by Chebyshev spectral collocation: the whole geodesic at once, as
//! one polynomial per joint through `q0` and `q1`, whose covariant residual
//! `G(q) q'' + b(q, q')` (eq. 5 multiplied by `G`) vanishes at the Chebyshev-Lobatto nodes.
//!
//! Why: the geodesic is analytic, so a degree-20 interpolant already holds it to 1e-13 on an
//! ordinary move, where an adaptive Runge-Kutta method needs hundreds of right-hand sides per
//! integration and shooting needs several integrations per Newton step. The endpoints are
//! exact by construction.
//!
//! The iteration (a preconditioned residual iteration, Anderson-accelerated): with `Q` the node
//! values, `V = D Q`, `A = D^2 Q`, the residual at each interior node is
//! `r_i = G(q_i) a_i + b(q_i, v_i)` ([`geodesic_residual`]: for the kinetic metric one
//! Newton-Euler pass). The acceleration correction `da_i = -G_i^{-1} r_i` is turned into a
//! path correction with zero ends by the equation linearized in the velocity and frozen at the
//! middle of the path, `dq'' - A dq' = da` ([`super::frozen_linearization`]). Without `A` this
//! is Picard's iteration `Q'' = f(Q, Q')`, which contracts by about `|Gamma(v, .)| / pi` per
//! step (0.2 to 0.3 on the Panda's kinetic move); with it, 0.05 to 0.08. Anderson mixing
//! (Walker and Ni, SIAM J. Numer. Anal. 49, 2011) takes a little more off. `G` and `A` are
//! evaluated again when the path has moved [`REFRESH_DISTANCE`] since; on a finer grid `G` is
//! interpolated from the coarser one (it only preconditions).
//!
//! It starts at degree [`START_DEGREE`] on the joint-space line, iterates until the correction
//! falls below the grid's own discretization error, then moves to the degree the decay of the
//! Chebyshev coefficients asks for, and stops when both the correction and the last
//! coefficients are below the tolerance. It does not converge on every problem (long moves in
//! strongly curved metrics, such as the pose metric in millimetres; near singularities): it then
//! fails fast with [`Error::NoConvergence`], and [`super::solve_geodesic`] falls back to
//! shooting.

use super::chebyshev::ChebyshevGrid;
use super::frozen_linearization::{velocity_coupling, FrozenSolver};
use crate::error::Error;
use crate::linalg::cholesky::solve_factored;
use crate::linalg::{JointMatrix, JointVector};
use crate::metric::{geodesic_residual, metric_tensor, Metric, MetricFactor, MetricSingularity};
use crate::robot::Robot;

/// Options of the collocation solve.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct CollocationOptions {
    /// The accuracy asked for (rad or m): the last correction and the size of the last
    /// Chebyshev coefficients must both fall below it.
    pub tolerance: f64,
    /// The highest polynomial degree tried.
    pub max_degree: usize,
    /// Most iterations at one degree.
    pub max_iterations: usize,
    /// `G` with a Jacobi-scaled reciprocal condition below this at a node is singular.
    pub singular_threshold: f64,
}

impl Default for CollocationOptions {
    fn default() -> Self {
        CollocationOptions {
            tolerance: 1e-12,
            max_degree: super::chebyshev::MAX_CACHED_DEGREE,
            max_iterations: 60,
            singular_threshold: crate::metric::DEFAULT_SINGULAR_THRESHOLD,
        }
    }
}

/// The first degree: cheap iterations far from the solution.
const START_DEGREE: usize = 10;
/// Past the first iterations, a correction shrinking by less than this factor counts as
/// divergence.
const DIVERGENCE_RATIO: f64 = 0.9;
/// Iterations at the start degree before divergence is judged.
const GRACE_ITERATIONS: usize = 4;
/// Columns of Anderson's history.
const ANDERSON_DEPTH: usize = 3;

/// A converged collocation solution.
#[derive(Clone, Debug)]
pub struct CollocationSolution {
    /// The final grid.
    pub grid: &'static ChebyshevGrid,
    /// `q` at its nodes.
    pub q: Vec<JointVector>,
    /// `dq/ds` at its nodes (the derivative of the interpolant).
    pub v: Vec<JointVector>,
    /// Iterations at all degrees.
    pub iterations: usize,
    /// Residual evaluations at all degrees.
    pub evaluations: usize,
    /// The last correction `|dQ|_inf`.
    pub correction: f64,
    /// The size of the last two Chebyshev coefficients of `q`.
    pub tail: f64,
}

/// How one degree's iterations ended.
struct Level {
    iterations: usize,
    correction: f64,
}

/// Anderson mixing of the fixed-point map `x -> x + f(x)` with a short history.
struct Anderson {
    /// Differences of successive iterates and of successive corrections.
    dx: Vec<Vec<f64>>,
    df: Vec<Vec<f64>>,
    last: Option<(Vec<f64>, Vec<f64>)>,
}

impl Anderson {
    fn new() -> Anderson {
        Anderson {
            dx: Vec::new(),
            df: Vec::new(),
            last: None,
        }
    }

    /// The next iterate from `x` and its correction `f`: `x + f - (dX + dF) gamma` with
    /// `gamma = argmin |f - dF gamma|`.
    fn next(&mut self, x: &[f64], f: &[f64]) -> Vec<f64> {
        if let Some((px, pf)) = self.last.take() {
            if self.dx.len() == ANDERSON_DEPTH {
                self.dx.remove(0);
                self.df.remove(0);
            }
            self.dx
                .push(x.iter().zip(&px).map(|(a, b)| a - b).collect());
            self.df
                .push(f.iter().zip(&pf).map(|(a, b)| a - b).collect());
        }
        self.last = Some((x.to_vec(), f.to_vec()));
        let mut out: Vec<f64> = x.iter().zip(f).map(|(a, b)| a + b).collect();
        if let Some(gamma) = least_squares(&self.df, f) {
            for ((g, dx), df) in gamma.iter().zip(&self.dx).zip(&self.df) {
                for ((o, a), b) in out.iter_mut().zip(dx).zip(df) {
                    *o -= g * (a + b);
                }
            }
        }
        out
    }

    fn reset(&mut self) {
        self.dx.clear();
        self.df.clear();
        self.last = None;
    }
}

/// `argmin |b - sum_j gamma_j a_j|` by the normal equations (at most [`ANDERSON_DEPTH`]
/// columns); `None` without columns or when they are (nearly) dependent.
fn least_squares(a: &[Vec<f64>], b: &[f64]) -> Option<Vec<f64>> {
    let m = a.len();
    if m == 0 {
        return None;
    }
    let dot = |x: &[f64], y: &[f64]| x.iter().zip(y).map(|(p, q)| p * q).sum::<f64>();
    let mut g = JointMatrix::zeros(m);
    let mut rhs = JointVector::zeros(m);
    for i in 0..m {
        for j in i..m {
            let v = dot(&a[i], &a[j]);
            g.set(i, j, v);
            g.set(j, i, v);
        }
        rhs[i] = dot(&a[i], b);
    }
    let mut l = g;
    let scale = (0..m).map(|i| g.get(i, i)).fold(0.0, f64::max);
    if scale <= 0.0 || !scale.is_finite() {
        return None;
    }
    crate::linalg::cholesky::factor_in_place(&mut l).ok()?;
    // Reject a history whose normal matrix is close to singular.
    let min_pivot = (0..m)
        .map(|i| l.get(i, i) * l.get(i, i))
        .fold(f64::INFINITY, f64::min);
    if min_pivot < 1e-12 * scale {
        return None;
    }
    Some(solve_factored(&l, &rhs).to_vec())
}

/// The Cholesky factor of `g`, with [`MetricFactor::new`]'s singularity test.
fn cholesky_factor(g: &JointMatrix, threshold: f64) -> Result<JointMatrix, MetricSingularity> {
    let mut l = *g;
    MetricFactor::new(&mut l, threshold)?;
    Ok(l)
}

/// `G` at every node of a grid (ends included), for interpolation onto the next grid.
struct MetricSamples {
    grid: &'static ChebyshevGrid,
    g: Vec<JointMatrix>,
}

/// The problem at one degree: grid, node values, the metric at the nodes (exact, or
/// interpolated from the previous degree: it only preconditions) and the frozen linearization.
struct Stage<'a> {
    robot: &'a Robot,
    metric: &'a Metric,
    threshold: f64,
    grid: &'static ChebyshevGrid,
    q: Vec<JointVector>,
    /// `G` at every node.
    g: Vec<JointMatrix>,
    /// Cholesky factors of `G` at the interior nodes.
    factors: Vec<JointMatrix>,
    /// The frozen velocity coupling `A`, and its solver on this grid.
    coupling: Option<JointMatrix>,
    frozen: Option<FrozenSolver>,
    v: Vec<JointVector>,
    a: Vec<JointVector>,
    da: Vec<JointVector>,
    dq: Vec<JointVector>,
    /// Distance moved (sum of corrections) since `G` and the coefficients were evaluated.
    moved: f64,
    evaluations: usize,
}

/// When the path has moved this far (rad or m) since `G` and the frozen coefficients were
/// evaluated, they are evaluated again (measured on the Panda: the first step from the joint
/// line moves 0.14 rad, the later ones less than 0.01).
const REFRESH_DISTANCE: f64 = 1e-2;
/// The degree of the grid on which `G` is evaluated exactly (interpolated on finer grids).
const METRIC_DEGREE: usize = 4;

impl<'a> Stage<'a> {
    /// The stage on `grid` from node values `q`; `G` interpolated from `previous` when given
    /// (evaluated exactly otherwise), and the frozen coefficients carried over when given
    /// (evaluated at the middle node otherwise).
    fn new(
        robot: &'a Robot,
        metric: &'a Metric,
        threshold: f64,
        grid: &'static ChebyshevGrid,
        q: Vec<JointVector>,
        previous: Option<&MetricSamples>,
        coupling: Option<JointMatrix>,
    ) -> Result<Stage<'a>, Error> {
        let n = grid.degree();
        let zero = JointVector::zeros(robot.dof());
        let mut stage = Stage {
            robot,
            metric,
            threshold,
            grid,
            q,
            g: Vec::new(),
            factors: Vec::new(),
            coupling,
            frozen: None,
            v: vec![zero; n + 1],
            a: vec![zero; n + 1],
            da: vec![zero; n - 1],
            dq: vec![zero; n - 1],
            moved: 0.0,
            evaluations: 0,
        };
        let interpolated = previous.and_then(|p| stage.interpolate_metric(p));
        match interpolated {
            Some(()) => {}
            None => stage.evaluate_metric()?,
        }
        match stage.coupling {
            Some(_) => stage.build_frozen(),
            None => stage.evaluate_coupling(),
        }
        Ok(stage)
    }

    /// `G` at every node, and its factors at the interior nodes: evaluated exactly at the
    /// nodes of the degree-[`METRIC_DEGREE`] grid (a subset of this one's when the degrees
    /// divide) and interpolated in between, or exactly everywhere when that fails or the grid
    /// is no finer. `G(q(s))` is as smooth as the path, and only preconditions.
    fn evaluate_metric(&mut self) -> Result<(), Error> {
        if self.grid.degree() > METRIC_DEGREE {
            if let Some(coarse) = ChebyshevGrid::cached(METRIC_DEGREE) {
                let (robot, metric) = (self.robot, self.metric);
                let samples = MetricSamples {
                    grid: coarse,
                    g: coarse
                        .nodes()
                        .iter()
                        .map(|&s| metric_tensor(robot, metric, &self.grid.interpolate(&self.q, s)))
                        .collect(),
                };
                self.evaluations += coarse.nodes().len();
                if self.interpolate_metric(&samples).is_some() {
                    return Ok(());
                }
            }
        }
        let (robot, metric) = (self.robot, self.metric);
        self.g = self
            .q
            .iter()
            .map(|q| metric_tensor(robot, metric, q))
            .collect();
        self.evaluations += self.q.len();
        let n = self.grid.degree();
        self.factors = (1..n)
            .map(|i| {
                cholesky_factor(&self.g[i], self.threshold).map_err(|e| Error::SingularMetric {
                    s: self.grid.nodes()[i],
                    q: self.q[i].to_vec(),
                    reciprocal_condition: e.reciprocal_condition,
                    threshold: self.threshold,
                })
            })
            .collect::<Result<Vec<_>, _>>()?;
        Ok(())
    }

    /// `G` at every node interpolated from `previous`; `None` when an interpolated `G` is not
    /// positive definite.
    fn interpolate_metric(&mut self, previous: &MetricSamples) -> Option<()> {
        let mut weights = vec![0.0; previous.g.len()];
        let dim = self.robot.dof();
        self.g = self
            .grid
            .nodes()
            .iter()
            .map(|&s| {
                previous.grid.interpolation_weights(s, &mut weights);
                let mut g = JointMatrix::zeros(dim);
                for (w, gj) in weights.iter().zip(&previous.g) {
                    g.accumulate(*w, gj);
                }
                g
            })
            .collect();
        let n = self.grid.degree();
        self.factors = (1..n)
            .map(|i| cholesky_factor(&self.g[i], self.threshold).ok())
            .collect::<Option<Vec<_>>>()?;
        Some(())
    }

    /// `A` at the middle node, and the solver.
    fn evaluate_coupling(&mut self) {
        let n = self.grid.degree();
        self.grid.differentiate(&self.q, &mut self.v);
        let mid = n / 2;
        self.coupling = Some(velocity_coupling(
            self.robot,
            self.metric,
            &self.factors[mid - 1],
            &self.q[mid],
            &self.v[mid],
        ));
        self.evaluations += self.robot.dof() + 2;
        self.build_frozen();
    }

    fn build_frozen(&mut self) {
        self.frozen = match (self.grid.drift(), self.coupling) {
            (Some(op), Some(a)) => FrozenSolver::new(op, a),
            _ => None,
        };
    }

    /// `G` at the nodes, moved out for the next grid.
    fn take_samples(&mut self) -> MetricSamples {
        MetricSamples {
            grid: self.grid,
            g: std::mem::take(&mut self.g),
        }
    }

    /// The interior node values, flattened.
    fn flat(&self) -> Vec<f64> {
        let n = self.grid.degree();
        self.q[1..n]
            .iter()
            .flat_map(|q| q.iter().copied())
            .collect()
    }

    fn set_flat(&mut self, x: &[f64]) {
        let dof = self.robot.dof();
        let n = self.grid.degree();
        for (i, q) in self.q[1..n].iter_mut().enumerate() {
            q.copy_from_slice(&x[i * dof..(i + 1) * dof]);
        }
    }

    /// The correction `dQ` at the interior nodes for the current `Q` (flattened), and
    /// `|dQ|_inf`. Re-evaluates `G` and the frozen coefficients first when the path has moved
    /// [`REFRESH_DISTANCE`] since they were evaluated.
    fn correction(&mut self) -> Result<(Vec<f64>, f64), Error> {
        let n = self.grid.degree();
        // Only G: the coupling evaluated on the joint line preconditions as well (measured:
        // the same 11 iterations on the Panda's move, 9 evaluations fewer).
        if self.moved > REFRESH_DISTANCE {
            self.moved = 0.0;
            self.evaluate_metric()?;
        }
        self.grid.differentiate(&self.q, &mut self.v);
        self.grid.second_derivative(&self.q, &mut self.a);
        for i in 1..n {
            let r = geodesic_residual(self.robot, self.metric, &self.q[i], &self.v[i], &self.a[i]);
            self.da[i - 1] = solve_factored(&self.factors[i - 1], &r).scaled(-1.0);
        }
        self.evaluations += n - 1;
        match &self.frozen {
            Some(f) => f.solve(&self.da, &mut self.dq),
            None => self.grid.solve_interior(&self.da, &mut self.dq),
        }
        let flat: Vec<f64> = self.dq.iter().flat_map(|d| d.iter().copied()).collect();
        let size = flat.iter().fold(0.0_f64, |m, x| m.max(x.abs()));
        self.moved += size;
        Ok((flat, size))
    }

    /// Iterates until the correction is below `target` (or, with `until_resolved`, below a
    /// tenth of the grid's own discretization error, the tail). A correction whose square
    /// over the previous one (the error left after applying it, for linear convergence) is
    /// below `target` also ends it. `grace` iterations may pass before a slowly shrinking
    /// correction counts as divergence.
    fn iterate(
        &mut self,
        target: f64,
        options: &CollocationOptions,
        speed_limit: f64,
        grace: usize,
        done: usize,
        until_resolved: bool,
    ) -> Result<Level, Error> {
        let mut anderson = Anderson::new();
        let mut previous = f64::INFINITY;
        let mut x = self.flat();
        for k in 0..options.max_iterations {
            self.set_flat(&x);
            let (f, size) = self.correction()?;
            let speed = self.v.iter().fold(0.0_f64, |m, v| m.max(v.max_abs()));
            let fail = |detail: String| Error::NoConvergence {
                iterations: done + k + 1,
                residual: size,
                tolerance: options.tolerance,
                detail,
            };
            if !size.is_finite() || speed > speed_limit {
                return Err(fail(format!(
                    "; collocation at degree {} ran away (joint speed {speed:.3e})",
                    self.grid.degree()
                )));
            }
            let ratio = size / previous;
            let resolved = until_resolved && size <= 0.1 * self.grid.tail(&self.q);
            let predicted = previous.is_finite() && ratio < 0.5 && ratio * size <= target;
            if size <= target || resolved || predicted {
                // Take the last correction too: it is the cheapest accuracy there is.
                let y: Vec<f64> = x.iter().zip(&f).map(|(a, b)| a + b).collect();
                self.set_flat(&y);
                self.grid.differentiate(&self.q, &mut self.v);
                return Ok(Level {
                    iterations: k + 1,
                    correction: if predicted { ratio * size } else { size },
                });
            }
            if k >= grace && size > DIVERGENCE_RATIO * previous {
                if anderson.dx.is_empty() {
                    return Err(fail(format!(
                        "; collocation at degree {} does not contract (correction {size:.3e} \
                         after {previous:.3e})",
                        self.grid.degree()
                    )));
                }
                // The mixing may have gone wrong: restart it from a plain step.
                anderson.reset();
            }
            previous = size;
            x = anderson.next(&x, &f);
        }
        Err(Error::NoConvergence {
            iterations: done + options.max_iterations,
            residual: previous,
            tolerance: options.tolerance,
            detail: format!(
                "; collocation at degree {} did not converge in {} iterations",
                self.grid.degree(),
                options.max_iterations
            ),
        })
    }
}

/// The grid of `degree`, as an error when it cannot be built.
fn grid_of(degree: usize, tolerance: f64) -> Result<&'static ChebyshevGrid, Error> {
    ChebyshevGrid::cached(degree).ok_or_else(|| Error::NoConvergence {
        iterations: 0,
        residual: f64::INFINITY,
        tolerance,
        detail: format!("; no collocation grid of degree {degree}"),
    })
}

/// The degree whose last coefficients should fall below `tolerance / 10`, from the geometric
/// decay of the coefficients at `degree` (the tail `tail` at `degree` and `half_tail` at
/// `degree / 2`); between `degree + 4` and `max`.
fn next_degree(degree: usize, tail: f64, half_tail: f64, tolerance: f64, max: usize) -> usize {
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

/// The tail of the interpolant through `q` (on `grid`) re-sampled at half the degree.
fn half_degree_tail(grid: &ChebyshevGrid, q: &[JointVector]) -> f64 {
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

/// Solves the geodesic from `q0` to `q1` by collocation (the method is described in the
/// module docs of `geodesic::collocation`).
/// `speed_limit` bounds `|dq/ds|_inf` at the nodes (the runaway guard).
///
/// Errors: [`Error::SingularMetric`] when `G` is singular at a node; [`Error::NoConvergence`]
/// when the iteration does not contract, does not reach the tolerance, or the geodesic is not
/// resolved at `max_degree`.
pub fn solve_by_collocation(
    robot: &Robot,
    metric: &Metric,
    q0: &JointVector,
    q1: &JointVector,
    options: &CollocationOptions,
    speed_limit: f64,
) -> Result<CollocationSolution, Error> {
    let tol = options.tolerance;
    let mut degree = START_DEGREE.min(options.max_degree.max(2));
    let grid = grid_of(degree, tol)?;
    // Start on the joint-space line.
    let q: Vec<JointVector> = grid
        .nodes()
        .iter()
        .map(|&s| JointVector::from_fn(q0.len(), |i| q0[i] + s * (q1[i] - q0[i])))
        .collect();
    let mut stage = Stage::new(
        robot,
        metric,
        options.singular_threshold,
        grid,
        q,
        None,
        None,
    )?;
    let mut iterations = 0;
    let mut evaluations = 0;
    // At the start degree, iterate until the correction is below the discretization error
    // (estimated by the tail as it goes), then move up.
    let target = tol;
    let mut until_resolved = true;
    let mut grace = GRACE_ITERATIONS;
    loop {
        let level = stage.iterate(
            target,
            options,
            speed_limit,
            grace,
            iterations,
            until_resolved,
        )?;
        iterations += level.iterations;
        evaluations += std::mem::take(&mut stage.evaluations);
        let tail = stage.grid.tail(&stage.q);
        if level.correction <= tol && tail <= tol {
            return Ok(CollocationSolution {
                v: stage.v,
                q: stage.q,
                grid: stage.grid,
                iterations,
                evaluations,
                correction: level.correction,
                tail,
            });
        }
        if tail <= tol {
            // Resolved at this degree: just iterate further.
            until_resolved = false;
            grace = 0;
            continue;
        }
        if degree >= options.max_degree {
            return Err(Error::NoConvergence {
                iterations,
                residual: tail,
                tolerance: tol,
                detail: format!(
                    "; the geodesic is not resolved by a polynomial of degree {degree} \
                     (last Chebyshev coefficients {tail:.3e})"
                ),
            });
        }
        let half_tail = half_degree_tail(stage.grid, &stage.q);
        degree = next_degree(degree, tail, half_tail, tol, options.max_degree).min(2 * degree);
        let grid = grid_of(degree, tol)?;
        let mut q: Vec<JointVector> = grid
            .nodes()
            .iter()
            .map(|&s| stage.grid.interpolate(&stage.q, s))
            .collect();
        // Keep the ends exact.
        q[0] = *q0;
        q[degree] = *q1;
        let samples = stage.take_samples();
        evaluations += std::mem::take(&mut stage.evaluations);
        stage = Stage::new(
            robot,
            metric,
            options.singular_threshold,
            grid,
            q,
            Some(&samples),
            stage.coupling,
        )?;
        grace = 1;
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

    #[test]
    fn least_squares_rejects_dependent_columns() {
        let a = vec![vec![1.0, 0.0, 0.0], vec![2.0, 0.0, 0.0]];
        assert!(least_squares(&a, &[1.0, 1.0, 0.0]).is_none());
        let a = vec![vec![1.0, 0.0, 0.0], vec![0.0, 1.0, 0.0]];
        let g = least_squares(&a, &[1.0, 2.0, 3.0]).unwrap();
        assert!((g[0] - 1.0).abs() < 1e-15 && (g[1] - 2.0).abs() < 1e-15);
    }
}
