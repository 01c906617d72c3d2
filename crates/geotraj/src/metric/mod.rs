//! Riemannian metrics on joint space, in the one form of docs/design.md section 3: at `(q, qd)` a
//! metric supplies `G(q)` (eq. 11) and `b(q, qd) = G Gamma(qd, qd)` (eq. 5 multiplied by `G`),
//! so that the geodesic equation reads `G qdd + b = 0` and needs one Cholesky solve, no
//! Christoffel tensor. Sums of metrics add both.

mod christoffel;
mod joint;
mod pose;
mod residual;
mod spec;

pub use christoffel::{christoffel_symbols, metric_tensor_derivative, Christoffel};
pub use joint::JointMetric;
pub use pose::{PoseMetric, MAX_LENGTH_SCALE, MIN_LENGTH_SCALE};
pub(crate) use residual::geodesic_residual_pair;
pub use residual::{geodesic_residual, ResidualGeometry};
pub use spec::{is_auto_metric, parse_metric, MetricSpecError, AUTO_METRIC};

use crate::dynamics::{
    add_composite_rigid_body, newton_euler_in_link_frames, recursive_newton_euler_derivative,
    require_inertials, SpatialChain,
};
use crate::error::Error;
use crate::kinematics::{
    chain_frames, jacobian, tool_motion, velocity_product, velocity_terms, ChainFrames, Jacobian,
    SpatialVector, ToolMotion,
};
use crate::linalg::cholesky::{factor_in_place, solve_factored};
use crate::linalg::{JointMatrix, JointVector};
use crate::robot::Robot;
use nalgebra::Vector3;

/// One kind of metric.
#[derive(Clone, Debug, PartialEq)]
pub enum MetricTerm {
    /// The paper's pose metric (eqs. 10, 12).
    Pose(PoseMetric),
    /// A constant diagonal joint-space metric.
    Joint(JointMetric),
    /// The kinetic-energy metric `G = M(q)`, `b = C(q, qd) qd` (the paper's ref. \[21\]):
    /// geodesics are the arm's free, minimum-energy motions. Needs every moving link's inertial.
    Kinetic,
}

/// A term with its (positive) weight.
#[derive(Clone, Debug, PartialEq)]
pub struct WeightedTerm {
    /// Multiplies both `G` and `b` of the term.
    pub weight: f64,
    /// The term.
    pub term: MetricTerm,
}

/// A metric: a positive combination of terms, `G = sum w_k G_k`, `b = sum w_k b_k`.
#[derive(Clone, Debug, PartialEq)]
pub struct Metric {
    terms: Vec<WeightedTerm>,
}

impl Metric {
    /// The pose metric alone.
    pub fn pose(length_scale: f64) -> Metric {
        Metric::from_term(MetricTerm::Pose(PoseMetric { length_scale }))
    }

    /// The identity joint metric for `n` joints.
    pub fn joint(n: usize) -> Metric {
        Metric::from_term(MetricTerm::Joint(JointMetric::identity(n)))
    }

    /// The kinetic-energy metric alone.
    pub fn kinetic() -> Metric {
        Metric::from_term(MetricTerm::Kinetic)
    }

    /// A single term with weight 1.
    pub fn from_term(term: MetricTerm) -> Metric {
        Metric {
            terms: vec![WeightedTerm { weight: 1.0, term }],
        }
    }

    /// A metric from weighted terms (checked by [`Metric::validate`]).
    pub fn from_terms(terms: Vec<WeightedTerm>) -> Metric {
        Metric { terms }
    }

    /// `self + weight * term`.
    pub fn plus(mut self, weight: f64, term: MetricTerm) -> Metric {
        self.terms.push(WeightedTerm { weight, term });
        self
    }

    /// The terms.
    pub fn terms(&self) -> &[WeightedTerm] {
        &self.terms
    }

    /// The pose term, if the metric has exactly one term and it is a pose term.
    pub fn as_pure_pose(&self) -> Option<PoseMetric> {
        match self.terms.as_slice() {
            [WeightedTerm {
                term: MetricTerm::Pose(p),
                ..
            }] => Some(*p),
            _ => None,
        }
    }

    /// Checks the weights and every term's parameters against `robot`.
    pub fn validate(&self, robot: &Robot) -> Result<(), Error> {
        if self.terms.is_empty() {
            return Err(Error::InvalidParameter {
                name: "number of metric terms",
                requirement: "at least 1",
                value: 0.0,
            });
        }
        for t in &self.terms {
            Error::require_positive("metric weight", "positive and finite", t.weight)?;
            // The weight a term puts on G's entries: with it the entries and their products in
            // the solvers stay finite.
            let effective = match &t.term {
                MetricTerm::Pose(p) => {
                    p.validate()?;
                    t.weight * p.linear_weight().max(p.angular_weight())
                }
                _ => t.weight,
            };
            if !(1e-150..=1e150).contains(&effective) {
                return Err(Error::InvalidParameter {
                    name: "metric term weight (for a pose term: times 1/L^2)",
                    requirement: "from 1e-150 to 1e150, so that G and the products of its \
                                  entries stay finite",
                    value: effective,
                });
            }
            match &t.term {
                MetricTerm::Pose(p) => p.validate()?,
                MetricTerm::Joint(k) => k.validate(robot.dof())?,
                MetricTerm::Kinetic => require_inertials(robot)?,
            }
        }
        Ok(())
    }
}

/// A human description: `pose (L = 0.001 m) + 0.001 * joint`.
impl std::fmt::Display for Metric {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        for (k, t) in self.terms().iter().enumerate() {
            if k > 0 {
                f.write_str(" + ")?;
            }
            if t.weight != 1.0 {
                write!(f, "{} * ", t.weight)?;
            }
            match &t.term {
                MetricTerm::Pose(p) => write!(f, "pose (L = {} m)", p.length_scale)?,
                MetricTerm::Joint(_) => f.write_str("joint")?,
                MetricTerm::Kinetic => f.write_str("kinetic")?,
            }
        }
        Ok(())
    }
}

/// `G(q)` and `b(q, qd)` at one point of the tangent bundle.
#[derive(Clone, Copy, Debug)]
pub struct GeodesicTerms {
    /// The metric tensor `G(q)` (eq. 11).
    pub g: JointMatrix,
    /// `b(q, qd) = G Gamma(qd, qd)`.
    pub b: JointVector,
}

/// The pose terms of a metric combined: all pose terms share `J`, so
/// `sum_k w_k J^T W_k J = J^T diag(wl I, wa I) J` with `wl = sum w_k / L_k^2`, `wa = 2 sum w_k`.
#[derive(Clone, Copy, Debug)]
struct PoseWeights {
    linear: f64,
    angular: f64,
}

impl Metric {
    fn pose_weights(&self) -> Option<PoseWeights> {
        let mut out: Option<PoseWeights> = None;
        for t in &self.terms {
            if let MetricTerm::Pose(p) = &t.term {
                let w = out.get_or_insert(PoseWeights {
                    linear: 0.0,
                    angular: 0.0,
                });
                w.linear += t.weight * p.linear_weight();
                w.angular += t.weight * p.angular_weight();
            }
        }
        out
    }

    /// The summed weight of the kinetic-energy terms, if any.
    fn kinetic_weight(&self) -> Option<f64> {
        let w: f64 = self
            .terms
            .iter()
            .filter(|t| matches!(t.term, MetricTerm::Kinetic))
            .map(|t| t.weight)
            .sum();
        (w > 0.0).then_some(w)
    }

    /// Adds the constant (joint) terms' `K` into `g`.
    fn add_joint_terms(&self, g: &mut JointMatrix) {
        for t in &self.terms {
            if let MetricTerm::Joint(k) = &t.term {
                for i in 0..g.dim() {
                    g.add_to(i, i, t.weight * k.weights[i]);
                }
            }
        }
    }
}

/// Writes `J^T diag(wl I, wa I) J` (symmetric) into `g`.
fn weighted_jtj_into(w: PoseWeights, j: &Jacobian, g: &mut JointMatrix) {
    let n = j.dof();
    for r in 0..n {
        for c in r..n {
            let v = w.linear * j.linear[r].dot(&j.linear[c])
                + w.angular * j.angular[r].dot(&j.angular[c]);
            g.set(r, c, v);
            g.set(c, r, v);
        }
    }
}

/// `J^T diag(wl I, wa I) (f; m)`.
fn weighted_jt(
    w: PoseWeights,
    j: &Jacobian,
    f: &nalgebra::Vector3<f64>,
    m: &nalgebra::Vector3<f64>,
) -> JointVector {
    j.weighted_transpose_mul(w.linear, f, w.angular, m)
}

/// Writes `G(q)` into `g` (zero on entry) from the Jacobian at `q` and, for a kinetic term,
/// the links' spatial inertias at `q`.
fn metric_tensor_into(
    metric: &Metric,
    jac: &Jacobian,
    chain: Option<&SpatialChain>,
    g: &mut JointMatrix,
) {
    if let Some(w) = metric.pose_weights() {
        weighted_jtj_into(w, jac, g);
    }
    metric.add_joint_terms(g);
    if let (Some(w), Some(chain)) = (metric.kinetic_weight(), chain) {
        add_composite_rigid_body(chain, w, g);
    }
}

/// The spatial inertias at `q` when the metric has a kinetic term.
fn kinetic_chain(robot: &Robot, metric: &Metric, frames: &ChainFrames) -> Option<SpatialChain> {
    metric
        .kinetic_weight()
        .map(|_| SpatialChain::from_frames(robot, frames))
}

/// The metric's ingredients at the configuration of `frames`: the Jacobian, the links' spatial
/// inertias (for a kinetic term) and `G`.
struct MetricAt {
    jac: Jacobian,
    chain: Option<SpatialChain>,
    g: JointMatrix,
}

fn metric_at(robot: &Robot, metric: &Metric, frames: &ChainFrames) -> MetricAt {
    let jac = jacobian(frames);
    let chain = kinetic_chain(robot, metric, frames);
    let mut g = JointMatrix::zeros(frames.dof());
    metric_tensor_into(metric, &jac, chain.as_ref(), &mut g);
    MetricAt { jac, chain, g }
}

/// `b(q, qd)` from the shared kinematics: `J^T W Jdot qd` for the pose terms (`c = Jdot qd`,
/// given when the metric has pose terms) plus the kinetic term's [`kinetic_bias`].
fn geodesic_bias(
    robot: &Robot,
    metric: &Metric,
    jac: &Jacobian,
    c: Option<&SpatialVector>,
    q: &[f64],
    qd: &[f64],
) -> JointVector {
    let b = match (metric.pose_weights(), c) {
        (Some(w), Some(c)) => weighted_jt(w, jac, &c.linear, &c.angular),
        _ => JointVector::zeros(jac.dof()),
    };
    match kinetic_bias(robot, metric, q, qd) {
        Some(kinetic) => b.add_scaled(1.0, &kinetic),
        None => b,
    }
}

/// `w C(q, qd) qd` when the metric has a kinetic term of weight `w`: Newton-Euler in link
/// coordinates with `qdd = 0` and no gravity ([`crate::dynamics::coriolis_vector`]).
#[inline(always)]
fn kinetic_bias(robot: &Robot, metric: &Metric, q: &[f64], qd: &[f64]) -> Option<JointVector> {
    metric.kinetic_weight().map(|w| {
        let c = newton_euler_in_link_frames::<false>(robot, q, qd, &[], Vector3::zeros());
        if w == 1.0 {
            c
        } else {
            c.scaled(w)
        }
    })
}

/// `G(q)` of a metric without pose terms: its joint terms plus `w M(q)` by CRBA, with the links'
/// bodies built in place (no frames or Jacobian are kept).
fn metric_without_pose(robot: &Robot, metric: &Metric, q: &[f64]) -> JointMatrix {
    let mut g = JointMatrix::zeros(robot.dof());
    metric.add_joint_terms(&mut g);
    if let Some(w) = metric.kinetic_weight() {
        SpatialChain::with(
            robot,
            q,
            #[inline(always)]
            |chain| add_composite_rigid_body(chain, w, &mut g),
        );
    }
    g
}

/// `G(q)` and `b(q, qd)` of a metric without pose terms ([`metric_without_pose`]): `b` is the
/// kinetic term's [`kinetic_bias`] (the joint terms have no `b`).
fn terms_without_pose(
    robot: &Robot,
    metric: &Metric,
    q: &[f64],
    qd: &[f64],
) -> (JointMatrix, JointVector) {
    let g = metric_without_pose(robot, metric, q);
    let b = kinetic_bias(robot, metric, q, qd);
    (g, b.unwrap_or_else(|| JointVector::zeros(robot.dof())))
}

/// `Jdot qd` when the metric has pose terms.
fn pose_bias(metric: &Metric, frames: &ChainFrames, qd: &[f64]) -> Option<SpatialVector> {
    metric.pose_weights().map(|_| velocity_product(frames, qd))
}

/// `G(q)` (eq. 11): for the pose term `J^T W J`, for the joint term `K`.
///
/// # Panics
/// If `q.len() != robot.dof()`.
pub fn metric_tensor(robot: &Robot, metric: &Metric, q: &[f64]) -> JointMatrix {
    if metric.pose_weights().is_some() {
        return ResidualGeometry::new(robot, metric, q).metric_tensor();
    }
    metric_without_pose(robot, metric, q)
}

/// `G(q)` and `b(q, qd)`; for the pose term `b = J^T W Jdot qd` (docs/design.md section 3), for the
/// joint term `b = 0`. Allocates nothing.
///
/// # Panics
/// If `q` or `qd` do not have `robot.dof()` entries.
pub fn geodesic_terms(robot: &Robot, metric: &Metric, q: &[f64], qd: &[f64]) -> GeodesicTerms {
    if metric.pose_weights().is_none() {
        let (g, b) = terms_without_pose(robot, metric, q, qd);
        return GeodesicTerms { g, b };
    }
    let frames = chain_frames(robot, q);
    let m = metric_at(robot, metric, &frames);
    let c = pose_bias(metric, &frames, qd);
    let b = geodesic_bias(robot, metric, &m.jac, c.as_ref(), q, qd);
    GeodesicTerms { g: m.g, b }
}

/// A metric tensor that is not (numerically) positive definite.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct MetricSingularity {
    /// Estimate of `1 / cond` of the Jacobi-scaled `G` (0 when not positive definite).
    pub reciprocal_condition: f64,
}

/// `G` factored in place (`G = L L^T`) with the reciprocal condition estimate of the
/// Jacobi-scaled `D G D`, `D = diag(G)^{-1/2}` (the scaling removes the unit mismatch between
/// position and orientation weights; `D L` is the factor of `D G D`). It borrows the storage
/// that held `G`, so the hot path copies no matrix.
#[derive(Debug)]
pub struct MetricFactor<'a> {
    l: &'a JointMatrix,
    /// Estimate of `1 / cond(D G D)`.
    pub reciprocal_condition: f64,
}

impl<'a> MetricFactor<'a> {
    /// Factors `g` in place (it then holds `L`); fails when `g` is not positive definite or
    /// its scaled reciprocal condition estimate is below `threshold`.
    pub fn new(
        g: &'a mut JointMatrix,
        threshold: f64,
    ) -> Result<MetricFactor<'a>, MetricSingularity> {
        let n = g.dim();
        let diag = JointVector::from_fn(n, |i| g.get(i, i));
        factor_in_place(g).map_err(|_| MetricSingularity {
            reciprocal_condition: 0.0,
        })?;
        // The factor of D G D has diagonal L_ii / sqrt(G_ii); compare its squares.
        let (mut lo, mut hi) = (f64::INFINITY, 0.0_f64);
        for i in 0..n {
            let scaled2 = g.get(i, i) * g.get(i, i) / diag[i];
            lo = lo.min(scaled2);
            hi = hi.max(scaled2);
        }
        let reciprocal_condition = if n == 0 { 1.0 } else { lo / hi };
        if reciprocal_condition.is_nan() || reciprocal_condition < threshold {
            return Err(MetricSingularity {
                reciprocal_condition,
            });
        }
        Ok(MetricFactor {
            l: g,
            reciprocal_condition,
        })
    }

    /// Solves `G x = rhs`.
    pub fn solve(&self, rhs: &JointVector) -> JointVector {
        solve_factored(self.l, rhs)
    }
}

/// Solves `G x = rhs`, failing when `G` is singular by [`MetricFactor::new`]'s test.
pub fn solve_metric(
    g: &JointMatrix,
    rhs: &JointVector,
    threshold: f64,
) -> Result<JointVector, MetricSingularity> {
    let mut l = *g;
    Ok(MetricFactor::new(&mut l, threshold)?.solve(rhs))
}

/// The default threshold of [`solve_metric`]: below it `G` counts as singular.
pub const DEFAULT_SINGULAR_THRESHOLD: f64 = 1e-12;

/// The reciprocal condition estimate of the Jacobi-scaled `G(q)` (0 if not positive definite):
/// how far `q` is from a singularity of the metric.
pub fn metric_reciprocal_condition(robot: &Robot, metric: &Metric, q: &[f64]) -> f64 {
    let mut g = metric_tensor(robot, metric, q);
    MetricFactor::new(&mut g, 0.0)
        .map_or_else(|e| e.reciprocal_condition, |f| f.reciprocal_condition)
}

/// The geodesic acceleration `qdd = -G^{-1} b` (eq. 5). Allocates nothing.
pub fn geodesic_acceleration(
    robot: &Robot,
    metric: &Metric,
    q: &[f64],
    qd: &[f64],
    threshold: f64,
) -> Result<JointVector, MetricSingularity> {
    if metric.pose_weights().is_none() {
        let (mut g, b) = terms_without_pose(robot, metric, q, qd);
        return Ok(MetricFactor::new(&mut g, threshold)?.solve(&b).scaled(-1.0));
    }
    let frames = chain_frames(robot, q);
    let mut m = metric_at(robot, metric, &frames);
    let factor = MetricFactor::new(&mut m.g, threshold)?;
    let c = pose_bias(metric, &frames, qd);
    Ok(factor
        .solve(&geodesic_bias(robot, metric, &m.jac, c.as_ref(), q, qd))
        .scaled(-1.0))
}

/// Acceleration and jerk of the geodesic through one state, and the tool's motion along it
/// (derivatives with respect to the geodesic's own parameter).
#[derive(Clone, Copy, Debug)]
pub struct GeodesicDerivatives {
    /// `qdd = -G^{-1} b` (eq. 5).
    pub acceleration: JointVector,
    /// `qddd`, see [`geodesic_jerk`].
    pub jerk: JointVector,
    /// The tool's velocity, acceleration and jerk along the geodesic.
    pub tool: ToolMotion,
}

/// The geodesic acceleration and jerk at `(q, qd)`, from the frames at `q`, sharing the
/// kinematics and the factorization of `G`, and the tool's motion along the geodesic.
///
/// The jerk: differentiating `G qdd + b = 0` gives `G qddd + r = 0`, `r = d/dt (G qdd + b)` at
/// `qddd = 0`. Pose term: `G qdd + b = J^T W A` (tool acceleration `A`), so
/// `r = Jdot^T W A + J^T W A'` with `A'` the tool jerk at `qddd = 0`. Kinetic term:
/// `G qdd + b = M qdd + C qd` is inverse dynamics without gravity, and `r` its time derivative
/// at `qddd = 0` (RNEA carried one derivative further). Joint term: `r = 0`.
///
/// # Panics
/// If `q` or `qd` do not have `robot.dof()` entries.
pub fn geodesic_derivatives(
    robot: &Robot,
    metric: &Metric,
    q: &[f64],
    qd: &[f64],
    threshold: f64,
) -> Result<GeodesicDerivatives, MetricSingularity> {
    let frames = &chain_frames(robot, q);
    let n = frames.dof();
    let zero = JointVector::zeros(n);
    let mut m = metric_at(robot, metric, frames);
    let factor = MetricFactor::new(&mut m.g, threshold)?;
    let (jac, chain) = (&m.jac, m.chain.as_ref());
    let vt = metric.pose_weights().map(|_| velocity_terms(frames, qd));
    let c = vt.as_ref().map(|v| v.bias_acceleration);
    let qdd = factor
        .solve(&geodesic_bias(robot, metric, jac, c.as_ref(), q, qd))
        .scaled(-1.0);
    let mut tool = tool_motion(frames, qd, &qdd, &zero);
    let mut r = zero;
    if let (Some(w), Some(vt)) = (metric.pose_weights(), vt.as_ref()) {
        r = weighted_jt(
            w,
            &vt.jacobian_derivative,
            &tool.acceleration.linear,
            &tool.acceleration.angular,
        )
        .add_scaled(
            1.0,
            &weighted_jt(w, jac, &tool.jerk.linear, &tool.jerk.angular),
        );
    }
    if let (Some(w), Some(chain)) = (metric.kinetic_weight(), chain) {
        r = r.add_scaled(
            w,
            &recursive_newton_euler_derivative(chain, qd, &qdd, &zero, Vector3::zeros()),
        );
    }
    let qddd = factor.solve(&r).scaled(-1.0);
    // The tool jerk is affine in qddd: add J qddd to the jerk at qddd = 0.
    let (jl, ja) = jac.mul_vector(&qddd);
    tool.jerk.linear += jl;
    tool.jerk.angular += ja;
    Ok(GeodesicDerivatives {
        acceleration: qdd,
        jerk: qddd,
        tool,
    })
}

/// The geodesic jerk `qddd = d/dt qdd` along the geodesic through `(q, qd)`, exactly:
/// differentiating `G qdd + b = 0` gives `G qddd + r = 0` with `r = d/dt (G qdd + b)` at
/// `qddd = 0`. For the pose term `G qdd + b = J^T W A` (tool acceleration `A`), so
/// `r = Jdot^T W A + J^T W A'`, with `A'` the tool jerk at `qddd = 0`; for the joint term `r = 0`.
pub fn geodesic_jerk(
    robot: &Robot,
    metric: &Metric,
    q: &[f64],
    qd: &[f64],
    threshold: f64,
) -> Result<JointVector, MetricSingularity> {
    Ok(geodesic_derivatives(robot, metric, q, qd, threshold)?.jerk)
}
