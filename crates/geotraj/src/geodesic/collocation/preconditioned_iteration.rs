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
//! `r_i = G(q_i) a_i + b(q_i, v_i)` ([`geodesic_residual`]: for the kinetic metric one Newton-Euler
//! pass, run for two nodes at once in paired lanes). The acceleration correction
//! `da_i = -G_i^{-1} r_i` is turned into a path correction with zero ends by the equation
//! linearized in the velocity and frozen at the middle of the path, `dq'' - A dq' = da`
//! ([`super::frozen_linearization`]). Without `A` this is Picard's iteration `Q'' = f(Q, Q')`,
//! which contracts by about `|Gamma(v, .)| / pi` per step (0.2 to 0.3 on the Panda's kinetic move);
//! with it, 0.05 to 0.08. Anderson mixing (Walker and Ni, SIAM J. Numer. Anal. 49, 2011) takes a
//! little more off. `G` is evaluated exactly on a coarse grid along the path (of degree
//! [`FIRST_METRIC_DEGREE`] on the joint line, [`METRIC_DEGREE`] later), interpolated to the
//! first grid's nodes and inverted there; a finer grid interpolates those
//! inverses (`G` only preconditions, and `G(q(s))` is as smooth as the path). `G` is sampled again
//! when the path has moved [`REFRESH_DISTANCE`] since.
//!
//! It starts at degree [`START_DEGREE`] on the joint-space line, iterates until the correction
//! falls below the grid's own discretization error, then moves to the degree the decay of the
//! Chebyshev coefficients asks for, and stops when both the correction and the last
//! coefficients are below the tolerance. It does not converge on every problem (long moves in
//! strongly curved metrics, such as the pose metric in millimetres; near singularities): it then
//! fails fast with [`Error::CollocationNoConvergence`], and [`crate::geodesic::solve_geodesic`] falls back to
//! shooting.

use super::anderson::Anderson;
use super::chebyshev::{ChebyshevGrid, MAX_CACHED_DEGREE};
use super::frozen_linearization::{velocity_coupling, FrozenCoupling, FrozenSolver};
use super::refinement::{grid_of, half_degree_tail, next_degree, regrid};
use crate::error::Error;
use crate::linalg::cholesky::inverse_factored;
use crate::linalg::instruction_set::fastest;
use crate::linalg::joint_vector::max_abs_of;
use crate::linalg::spd_inverse::spd_inverse_in_place;
use crate::linalg::{JointMatrix, JointVector};
use crate::metric::{
    geodesic_residual, geodesic_residual_pair, metric_tensor, Metric, MetricFactor,
};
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
    /// When the solve must stop ([`Error::SolveTimeExceeded`]), checked once per iteration;
    /// `None`: no time budget. [`crate::geodesic::solve_geodesic`] sets it from its guards.
    pub deadline: Option<crate::geodesic::Deadline>,
}

impl Default for CollocationOptions {
    fn default() -> Self {
        CollocationOptions {
            tolerance: 1e-12,
            max_degree: super::chebyshev::MAX_CACHED_DEGREE,
            max_iterations: 60,
            singular_threshold: crate::metric::DEFAULT_SINGULAR_THRESHOLD,
            deadline: None,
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
    /// Newton solves of the continuation in the goal (`geodesic::collocation::continuation`), failed ones
    /// too; 0 when the preconditioned iteration from the joint line solved it.
    pub continuation_solves: usize,
}

/// How one degree's iterations ended.
struct Level {
    iterations: usize,
    correction: f64,
}

/// `G` evaluated exactly at the nodes of a coarse grid along the path.
struct MetricSamples {
    grid: &'static ChebyshevGrid,
    g: Vec<JointMatrix>,
    /// Metric evaluations these samples and those they were refreshed from took.
    evaluations: usize,
}

/// [`Error::SingularMetric`] at `s` and `q`.
fn singular_at(s: f64, q: &JointVector, reciprocal_condition: f64, threshold: f64) -> Error {
    Error::SingularMetric {
        s,
        q: q.to_vec(),
        reciprocal_condition,
        threshold,
    }
}

impl MetricSamples {
    /// `G` at the nodes of the degree-[`METRIC_DEGREE`] grid ([`FIRST_METRIC_DEGREE`] without
    /// `previous` samples; of `grid` itself when that is no finer), along the interpolant
    /// through `q` on `grid`; the ends, which never move, are taken from `previous` when there
    /// are such samples. Whether `G` is singular is judged at the collocation nodes,
    /// by [`MetricSamples::inverse_at_nodes`].
    fn along(
        robot: &Robot,
        metric: &Metric,
        grid: &'static ChebyshevGrid,
        q: &[JointVector],
        previous: Option<&MetricSamples>,
    ) -> MetricSamples {
        let degree = if previous.is_some() {
            METRIC_DEGREE
        } else {
            FIRST_METRIC_DEGREE
        };
        let coarse = match ChebyshevGrid::cached(degree) {
            Some(c) if c.degree() < grid.degree() => c,
            _ => grid,
        };
        let mut g = Vec::with_capacity(coarse.nodes().len());
        let last = coarse.degree();
        let mut fresh = 0;
        for (k, &s) in coarse.nodes().iter().enumerate() {
            // The ends of the path never move: their samples are kept.
            if let Some(p) = previous {
                if k == 0 || k == last {
                    g.push(if k == 0 { p.g[0] } else { p.g[p.g.len() - 1] });
                    continue;
                }
            }
            let qs = grid.interpolate(q, s);
            fresh += 1;
            g.push(metric_tensor(robot, metric, &qs));
        }
        let evaluations = previous.map_or(0, |p| p.evaluations) + fresh;
        MetricSamples {
            grid: coarse,
            g,
            evaluations,
        }
    }

    /// `G^{-1}` at every node of `grid` (node values `q`), from `G` interpolated there, into
    /// `out` (resized; its allocation is reused); where the interpolated `G` is singular by
    /// [`MetricFactor::new`]'s test (not positive definite, or a Jacobi-scaled reciprocal
    /// condition below `threshold`), `G` is evaluated exactly (and [`Error::SingularMetric`]
    /// returned when that is singular too).
    fn inverse_at_nodes(
        &self,
        robot: &Robot,
        metric: &Metric,
        threshold: f64,
        grid: &ChebyshevGrid,
        q: &[JointVector],
        out: &mut Vec<JointMatrix>,
    ) -> Result<(), Error> {
        let mut weights = [0.0; MAX_CACHED_DEGREE + 1];
        let weights = &mut weights[..self.g.len()];
        // Interpolated and inverted in place.
        let zero = JointMatrix::zeros(self.g[0].dim());
        out.clear();
        out.resize(grid.nodes().len(), zero);
        for (i, (&s, g)) in grid.nodes().iter().zip(out.iter_mut()).enumerate() {
            let inverted = fastest!({
                self.grid.interpolation_weights(s, weights);
                // Where the grids share a node, one weight is 1 and the others 0.
                for (w, gj) in weights.iter().zip(&self.g).filter(|(w, _)| **w != 0.0) {
                    g.accumulate(*w, gj);
                }
                spd_inverse_in_place(g)
            });
            match inverted {
                Ok(reciprocal_condition) if reciprocal_condition >= threshold => {}
                _ => {
                    let mut exact = metric_tensor(robot, metric, &q[i]);
                    MetricFactor::new(&mut exact, threshold)
                        .map_err(|e| singular_at(s, &q[i], e.reciprocal_condition, threshold))?;
                    *g = inverse_factored(&exact);
                }
            }
        }
        Ok(())
    }
}

/// The interpolants through `values` (one matrix per node of `from`) at the nodes of `to`.
fn interpolate_matrices(
    from: &ChebyshevGrid,
    values: &[JointMatrix],
    to: &ChebyshevGrid,
) -> Vec<JointMatrix> {
    let mut weights = vec![0.0; values.len()];
    let mut out = vec![JointMatrix::zeros(values[0].dim()); to.nodes().len()];
    fastest!({
        for (&s, m) in to.nodes().iter().zip(out.iter_mut()) {
            from.interpolation_weights(s, &mut weights);
            // Nested grids share nodes, where one weight is 1 and the others 0.
            for (w, v) in weights.iter().zip(values).filter(|(w, _)| **w != 0.0) {
                m.accumulate(*w, v);
            }
        }
    });
    out
}

/// A stage's working vectors, handed from one degree to the next: `dq/ds` and `d^2q/ds^2` at
/// the nodes; the acceleration correction, the path correction and the frozen solve's scratch
/// at the interior nodes.
struct NodeVectors {
    v: Vec<JointVector>,
    a: Vec<JointVector>,
    da: Vec<JointVector>,
    dq: Vec<JointVector>,
    work: Vec<JointVector>,
}

impl NodeVectors {
    /// Empty, with room for a grid of `nodes` nodes.
    fn with_capacity(nodes: usize) -> NodeVectors {
        let room = || Vec::with_capacity(nodes);
        NodeVectors {
            v: room(),
            a: room(),
            da: room(),
            dq: room(),
            work: room(),
        }
    }

    /// Sized for the grid of `degree` (zeros of length `dof` where they are new; the values
    /// kept are overwritten before they are read).
    fn resize(&mut self, dof: usize, degree: usize) {
        let zero = JointVector::zeros(dof);
        self.v.resize(degree + 1, zero);
        self.a.resize(degree + 1, zero);
        for interior in [&mut self.da, &mut self.dq, &mut self.work] {
            interior.resize(degree - 1, zero);
        }
    }
}

/// The problem at one degree: grid, node values, the preconditioner (`G^{-1}` at the nodes,
/// interpolated from exact samples, and the frozen linearization) and the working vectors.
struct Stage<'a> {
    robot: &'a Robot,
    metric: &'a Metric,
    threshold: f64,
    grid: &'static ChebyshevGrid,
    q: Vec<JointVector>,
    samples: MetricSamples,
    /// `G^{-1}` at every node.
    inverse: Vec<JointMatrix>,
    /// The frozen velocity coupling `A` in its eigen and Schur forms (`None` when that failed:
    /// the plain preconditioner is used), and its solver on this grid (boxed: a few kB each,
    /// which moving the stage would copy).
    coupling: Option<Box<FrozenCoupling>>,
    frozen: Option<Box<FrozenSolver>>,
    v: Vec<JointVector>,
    a: Vec<JointVector>,
    da: Vec<JointVector>,
    dq: Vec<JointVector>,
    /// Scratch of the frozen solve.
    work: Vec<JointVector>,
    /// Distance moved (sum of corrections) since `G` was sampled.
    moved: f64,
    evaluations: usize,
}

/// When the path has moved this far (rad or m) since `G` was sampled, it is sampled
/// again (measured on the Panda: the first step from the joint line moves 0.14 rad, the later
/// ones less than 0.01).
const REFRESH_DISTANCE: f64 = 1e-2;
/// The degree of the grid on which `G` is evaluated exactly (interpolated in between).
const METRIC_DEGREE: usize = 4;
/// The same for the first samples, along the joint line: the first step moves the path far
/// from them (see [`REFRESH_DISTANCE`]), and a cubic through them preconditions that step as
/// well as a quartic (the same iterations on the Panda's move and one evaluation fewer; over
/// 30 random moves on each robot, 2 to 4 fewer evaluations on average). A quadratic does not
/// precondition every move well enough: on a KR16 move collocation then fails.
const FIRST_METRIC_DEGREE: usize = 3;

impl<'a> Stage<'a> {
    /// The first stage on `grid` from node values `q`: samples `G`, inverts it at the nodes and
    /// evaluates the frozen coupling at the middle node.
    fn first(
        robot: &'a Robot,
        metric: &'a Metric,
        threshold: f64,
        grid: &'static ChebyshevGrid,
        q: Vec<JointVector>,
    ) -> Result<Stage<'a>, Error> {
        let samples = MetricSamples::along(robot, metric, grid, &q, None);
        let mut inverse = Vec::new();
        samples.inverse_at_nodes(robot, metric, threshold, grid, &q, &mut inverse)?;
        let n = grid.degree();
        // Room for the next degree too, which is at most twice this one.
        let mut vectors = NodeVectors::with_capacity(2 * n + 1);
        vectors.resize(robot.dof(), n);
        grid.differentiate(&q, &mut vectors.v);
        let mid = n / 2;
        let coupling = FrozenCoupling::new(&velocity_coupling(
            robot,
            metric,
            &inverse[mid],
            &q[mid],
            &vectors.v[mid],
        ))
        .map(Box::new);
        let evaluations = samples.evaluations + robot.dof() + 1;
        let mut stage = Stage::with(
            robot, metric, threshold, grid, q, samples, coupling, vectors,
        );
        stage.inverse = inverse;
        stage.evaluations = evaluations;
        Ok(stage)
    }

    /// The next stage on a finer `grid` from node values `q`, keeping this stage's samples of
    /// `G` and its coupling; `G^{-1}` at the new nodes is interpolated from this stage's nodes
    /// (a polynomial of this stage's degree through exact inverses: as good a preconditioner
    /// as inverting there, measured, at a fraction of the cost).
    fn refine(self, grid: &'static ChebyshevGrid, q: Vec<JointVector>) -> Stage<'a> {
        let inverse = interpolate_matrices(self.grid, &self.inverse, grid);
        let mut vectors = NodeVectors {
            v: self.v,
            a: self.a,
            da: self.da,
            dq: self.dq,
            work: self.work,
        };
        vectors.resize(self.robot.dof(), grid.degree());
        let mut stage = Stage::with(
            self.robot,
            self.metric,
            self.threshold,
            grid,
            q,
            self.samples,
            self.coupling,
            vectors,
        );
        stage.inverse = inverse;
        stage
    }

    #[allow(clippy::too_many_arguments)]
    fn with(
        robot: &'a Robot,
        metric: &'a Metric,
        threshold: f64,
        grid: &'static ChebyshevGrid,
        q: Vec<JointVector>,
        samples: MetricSamples,
        coupling: Option<Box<FrozenCoupling>>,
        vectors: NodeVectors,
    ) -> Stage<'a> {
        let NodeVectors { v, a, da, dq, work } = vectors;
        Stage {
            robot,
            metric,
            threshold,
            grid,
            q,
            samples,
            inverse: Vec::new(),
            frozen: grid
                .drift()
                .zip(coupling.as_ref())
                .and_then(|(op, coupling)| FrozenSolver::new(op, coupling))
                .map(Box::new),
            coupling,
            v,
            a,
            da,
            dq,
            work,
            moved: 0.0,
            evaluations: 0,
        }
    }

    /// The number of interior values (flattened).
    fn flat_len(&self) -> usize {
        (self.grid.degree() - 1) * self.robot.dof()
    }

    /// The interior node values, flattened into `out`.
    fn flatten_into(&self, out: &mut [f64]) {
        let dof = self.robot.dof();
        let n = self.grid.degree();
        for (chunk, q) in out.chunks_exact_mut(dof).zip(&self.q[1..n]) {
            chunk.copy_from_slice(q);
        }
    }

    fn set_flat(&mut self, x: &[f64]) {
        let dof = self.robot.dof();
        let n = self.grid.degree();
        for (q, chunk) in self.q[1..n].iter_mut().zip(x.chunks_exact(dof)) {
            q.copy_from_slice(chunk);
        }
    }

    /// The correction `dQ` at the interior nodes for the current `Q`, flattened into `out`,
    /// and `|dQ|_inf`. Samples `G` again (and inverts it at the nodes) first when the path
    /// has moved [`REFRESH_DISTANCE`] since it was sampled.
    fn correction(&mut self, out: &mut [f64]) -> Result<f64, Error> {
        let n = self.grid.degree();
        // Only G: the coupling evaluated on the joint line preconditions as well (measured:
        // the same 11 iterations on the Panda's move, 9 evaluations fewer).
        if self.moved > REFRESH_DISTANCE {
            self.moved = 0.0;
            let before = self.samples.evaluations;
            self.samples = MetricSamples::along(
                self.robot,
                self.metric,
                self.grid,
                &self.q,
                Some(&self.samples),
            );
            self.evaluations += self.samples.evaluations - before;
            self.samples.inverse_at_nodes(
                self.robot,
                self.metric,
                self.threshold,
                self.grid,
                &self.q,
                &mut self.inverse,
            )?;
        }
        self.grid.differentiate(&self.q, &mut self.v);
        // The residual needs the acceleration at the interior nodes only.
        self.grid.second_derivative_inside(&self.q, &mut self.a);
        fastest!(self.residual_corrections(n));
        self.evaluations += n - 1;
        match &self.frozen {
            Some(f) => f.solve(&self.da, &mut self.work, &mut self.dq),
            None => self.grid.solve_interior(&self.da, &mut self.dq),
        }
        let dof = self.robot.dof();
        for (chunk, d) in out.chunks_exact_mut(dof).zip(&self.dq) {
            chunk.copy_from_slice(d);
        }
        let size = fastest!(max_abs_of(&self.dq));
        self.moved += size;
        Ok(size)
    }

    /// `dA_i = -G^{-T}_i r_i` at the interior nodes `i = 1..n` from the residuals `r_i` of
    /// the current path (velocities and accelerations already taken), into `self.da`: two
    /// nodes at a time (one paired Newton-Euler pass for the kinetic term), the last alone
    /// when the count is odd.
    #[inline(always)]
    fn residual_corrections(&mut self, n: usize) {
        let mut i = 1;
        while i < n {
            if i + 1 < n {
                let (q, v, a) = (&self.q, &self.v, &self.a);
                let r = geodesic_residual_pair(
                    self.robot,
                    self.metric,
                    [&q[i], &q[i + 1]],
                    [&v[i], &v[i + 1]],
                    [&a[i], &a[i + 1]],
                );
                for (k, r) in r.iter().enumerate() {
                    self.da[i - 1 + k] = self.inverse[i + k].transpose_mul_vector_scaled(-1.0, r);
                }
                i += 2;
            } else {
                let r =
                    geodesic_residual(self.robot, self.metric, &self.q[i], &self.v[i], &self.a[i]);
                self.da[i - 1] = self.inverse[i].transpose_mul_vector_scaled(-1.0, &r);
                i += 1;
            }
        }
    }

    /// Iterates until the correction is below `target` (or, with `until_resolved`, below a
    /// tenth of the grid's own discretization error, the tail; measured: stopping earlier costs
    /// the finer grid an iteration more than it saves). A correction
    /// whose square over the previous one (the error left after applying it, for linear
    /// convergence) is below `target` also ends it. `grace` iterations may pass before a
    /// slowly shrinking correction counts as divergence.
    fn iterate(
        &mut self,
        target: f64,
        options: &CollocationOptions,
        speed_limit: f64,
        grace: usize,
        done: usize,
        until_resolved: bool,
    ) -> Result<Level, Error> {
        let len = self.flat_len();
        let mut anderson = Anderson::new(len);
        let mut previous = f64::INFINITY;
        let mut x = vec![0.0; len];
        let mut f = vec![0.0; len];
        self.flatten_into(&mut x);
        for k in 0..options.max_iterations {
            crate::geodesic::check_deadline(options.deadline.as_ref())?;
            self.set_flat(&x);
            let size = self.correction(&mut f)?;
            let speed = fastest!(max_abs_of(&self.v));
            let fail = |detail: String| Error::CollocationNoConvergence {
                iterations: done + k + 1,
                correction: size,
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
            // The error left after taking this correction, for linear convergence.
            let left = if previous.is_finite() && ratio < 0.5 {
                ratio * size
            } else {
                f64::INFINITY
            };
            let resolved = until_resolved && size <= 0.1 * self.grid.tail(&self.q);
            if size <= target || resolved || left <= target {
                // Take the last correction too: it is the cheapest accuracy there is.
                for (a, b) in x.iter_mut().zip(&f) {
                    *a += b;
                }
                self.set_flat(&x);
                self.grid.differentiate(&self.q, &mut self.v);
                return Ok(Level {
                    iterations: k + 1,
                    correction: size.min(left),
                });
            }
            if k >= grace && size > DIVERGENCE_RATIO * previous {
                if anderson.is_empty() {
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
            anderson.advance(&mut x, &f);
        }
        Err(Error::CollocationNoConvergence {
            iterations: done + options.max_iterations,
            correction: previous,
            tolerance: options.tolerance,
            detail: format!(
                "; collocation at degree {} did not converge in {} iterations",
                self.grid.degree(),
                options.max_iterations
            ),
        })
    }
}

/// Solves the geodesic from `q0` to `q1` by collocation (the method is described in the
/// module docs of `geodesic::collocation::preconditioned_iteration`).
/// `speed_limit` bounds `|dq/ds|_inf` at the nodes (the runaway guard).
///
/// Errors: [`Error::SingularMetric`] when `G` is singular at a node;
/// [`Error::CollocationNoConvergence`]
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
    let mut stage = Stage::first(robot, metric, options.singular_threshold, grid, q)?;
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
                continuation_solves: 0,
            });
        }
        if tail <= tol {
            // Resolved at this degree: just iterate further.
            until_resolved = false;
            grace = 0;
            continue;
        }
        if degree >= options.max_degree {
            return Err(Error::CollocationNoConvergence {
                iterations,
                correction: level.correction,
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
        let q = regrid(stage.grid, &stage.q, grid, q0, q1);
        stage = stage.refine(grid, q);
        grace = 1;
    }
}
