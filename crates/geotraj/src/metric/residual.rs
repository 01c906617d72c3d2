//! The covariant residual `G(q) qdd + b(q, qd)` of a path (eq. 5 multiplied by `G`), with the
//! geometry at `q` computed once for any number of velocities and accelerations: what the
//! collocation solver evaluates at every node, and several times at one node for its
//! linearization.

use super::{weighted_jt, Metric, MetricTerm, PoseWeights};
use crate::dynamics::{
    add_composite_rigid_body, newton_euler_in_link_frames, newton_euler_in_link_frames_pair,
    SpatialChain,
};
use crate::kinematics::{chain_frames, jacobian, velocity_product, ChainFrames, Jacobian};
use crate::linalg::{JointMatrix, JointVector};
use crate::robot::Robot;
use nalgebra::Vector3;

/// The parts of a metric at one configuration `q` that the residual needs: the frames and the
/// Jacobian for pose terms, the links' rigid bodies for a kinetic term (for `M` by CRBA; its
/// `M qdd + C qd` is the Newton-Euler pass in link coordinates at `q`).
pub struct ResidualGeometry<'a> {
    robot: &'a Robot,
    metric: &'a Metric,
    q: JointVector,
    dof: usize,
    pose: Option<PoseGeometry>,
    kinetic: Option<(f64, SpatialChain)>,
}

/// What the pose terms need: their combined weights, the frames and the Jacobian.
struct PoseGeometry {
    weights: PoseWeights,
    frames: ChainFrames,
    jacobian: Jacobian,
}

impl<'a> ResidualGeometry<'a> {
    /// The geometry of `metric` for `robot` at `q`. A kinetic term needs inertial data on every
    /// moving link (checked by `Metric::validate`; a link without it counts as massless here).
    ///
    /// # Panics
    /// If `q.len() != robot.dof()`.
    pub fn new(robot: &'a Robot, metric: &'a Metric, q: &[f64]) -> ResidualGeometry<'a> {
        assert_eq!(q.len(), robot.dof(), "ResidualGeometry::new: q");
        let at = JointVector::from_fn(q.len(), |i| q[i]);
        match metric.pose_weights() {
            Some(weights) => {
                let frames = chain_frames(robot, q);
                let kinetic = metric
                    .kinetic_weight()
                    .map(|w| (w, SpatialChain::from_frames(robot, &frames)));
                let jacobian = jacobian(&frames);
                ResidualGeometry {
                    robot,
                    metric,
                    q: at,
                    dof: robot.dof(),
                    pose: Some(PoseGeometry {
                        weights,
                        frames,
                        jacobian,
                    }),
                    kinetic,
                }
            }
            None => ResidualGeometry {
                robot,
                metric,
                q: at,
                dof: robot.dof(),
                pose: None,
                kinetic: metric
                    .kinetic_weight()
                    .map(|w| (w, SpatialChain::at(robot, q))),
            },
        }
    }

    /// `G(q) qdd + b(q, qd)`, computed without forming `G`: for the pose terms
    /// `J^T W (J qdd + Jdot qd)` (the tool's acceleration pulled back), for the joint terms
    /// `K qdd`, and for the kinetic term inverse dynamics without gravity, `M qdd + C qd`, by
    /// one Newton-Euler pass. Zero exactly on a geodesic. Allocates nothing.
    ///
    /// # Panics
    /// If `qd` or `qdd` do not have `q`'s length.
    pub fn residual(&self, qd: &[f64], qdd: &[f64]) -> JointVector {
        let mut r = residual_of_parts(self.metric, self.dof, self.pose.as_ref(), qd, qdd);
        if let Some((w, _)) = &self.kinetic {
            let kinetic =
                newton_euler_in_link_frames::<true>(self.robot, &self.q, qd, qdd, Vector3::zeros());
            r.accumulate(*w, &kinetic);
        }
        r
    }

    /// `G(q)` (eq. 11) from the same geometry.
    pub fn metric_tensor(&self) -> JointMatrix {
        let mut g = JointMatrix::zeros(self.dof);
        if let Some(p) = &self.pose {
            super::weighted_jtj_into(p.weights, &p.jacobian, &mut g);
        }
        self.metric.add_joint_terms(&mut g);
        if let Some((w, chain)) = &self.kinetic {
            add_composite_rigid_body(chain, *w, &mut g);
        }
        g
    }
}

/// The covariant residual `G(q) qdd + b(q, qd)` of a path with velocity `qd` and acceleration
/// `qdd` at `q`: zero exactly on a geodesic (eq. 5 multiplied by `G`). Computed without forming
/// `G`: for the pose terms `J^T W (J qdd + Jdot qd)` (the tool's acceleration pulled back), for
/// the joint terms `K qdd`, and for the kinetic term inverse dynamics without gravity
/// `M qdd + C qd` by one Newton-Euler pass. It is what collocation drives to zero; for the
/// kinetic metric it is the joint torque the motion would need. Allocates nothing.
///
/// Without pose terms the kinetic term is the Newton-Euler recursion in link coordinates
/// (Featherstone 2008, Table 5.1 as written), which needs no world poses; with them this is
/// [`ResidualGeometry::residual`] on a fresh geometry.
///
/// # Panics
/// If `q`, `qd` or `qdd` do not have `robot.dof()` entries.
pub fn geodesic_residual(
    robot: &Robot,
    metric: &Metric,
    q: &[f64],
    qd: &[f64],
    qdd: &[f64],
) -> JointVector {
    if metric.pose_weights().is_some() {
        return ResidualGeometry::new(robot, metric, q).residual(qd, qdd);
    }
    let n = robot.dof();
    let mut r = match metric.kinetic_weight() {
        Some(w) => {
            assert!(
                q.len() == n && qd.len() == n && qdd.len() == n,
                "geodesic_residual: lengths"
            );
            // `M qdd + C qd` by Newton-Euler in link coordinates: without pose terms no world
            // geometry is needed.
            let kinetic = newton_euler_in_link_frames::<true>(robot, q, qd, qdd, Vector3::zeros());
            if w == 1.0 {
                kinetic
            } else {
                kinetic.scaled(w)
            }
        }
        None => JointVector::zeros(n),
    };
    add_joint_terms(metric, qdd, &mut r);
    r
}

/// [`geodesic_residual`] at two states `(q[k], qd[k], qdd[k])`, `k = 0, 1`. Without pose terms
/// the kinetic term of both comes from one Newton-Euler pass in paired lanes
/// ([`newton_euler_in_link_frames_pair`]: the same operations on both states, at about the
/// cost of one); with pose terms, or without a kinetic term, it is two evaluations.
///
/// # Panics
/// As [`geodesic_residual`], for either state.
pub(crate) fn geodesic_residual_pair(
    robot: &Robot,
    metric: &Metric,
    q: [&[f64]; 2],
    qd: [&[f64]; 2],
    qdd: [&[f64]; 2],
) -> [JointVector; 2] {
    let weight = match metric.kinetic_weight() {
        Some(w) if metric.pose_weights().is_none() => w,
        _ => return [0, 1].map(|k| geodesic_residual(robot, metric, q[k], qd[k], qdd[k])),
    };
    let mut r = newton_euler_in_link_frames_pair::<true>(robot, q, qd, qdd, Vector3::zeros());
    for (rk, qdd) in r.iter_mut().zip(qdd) {
        if weight != 1.0 {
            *rk = rk.scaled(weight);
        }
        add_joint_terms(metric, qdd, rk);
    }
    r
}

/// `r += K qdd` for the joint terms of `metric` (weights included).
#[inline(always)]
fn add_joint_terms(metric: &Metric, qdd: &[f64], r: &mut JointVector) {
    for t in &metric.terms {
        if let MetricTerm::Joint(k) = &t.term {
            for i in 0..r.len() {
                r[i] += t.weight * k.weights[i] * qdd[i];
            }
        }
    }
}

/// `G qdd + b` of the pose and joint terms from the parts of [`ResidualGeometry`] (see
/// [`ResidualGeometry::residual`]).
#[inline(always)]
fn residual_of_parts(
    metric: &Metric,
    n: usize,
    pose: Option<&PoseGeometry>,
    qd: &[f64],
    qdd: &[f64],
) -> JointVector {
    let mut r = JointVector::zeros(n);
    if let Some(p) = pose {
        let mut acc = velocity_product(&p.frames, qd);
        let (l, a) = p.jacobian.mul_vector(qdd);
        acc.linear += l;
        acc.angular += a;
        r = weighted_jt(p.weights, &p.jacobian, &acc.linear, &acc.angular);
    }
    add_joint_terms(metric, qdd, &mut r);
    r
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::dynamics::{composite_rigid_body, newton_euler_and_derivative};
    use crate::metric::JointMetric;

    use crate::robot::urdf::shared_panda as panda;

    /// The kinetic term runs in link coordinates; it must equal `w (M qdd + C qd) + K qdd` from
    /// the fixed-frame CRBA and the fixed-frame (differentiated) Newton-Euler pass, and the
    /// residual of a [`ResidualGeometry`] at the same configuration.
    #[test]
    fn the_kinetic_residual_is_m_qdd_plus_c_qd() {
        let robot = panda();
        let n = robot.dof();
        let q = [0.3, -0.7, 0.4, -2.1, 0.2, 1.4, -0.6];
        let qd = [0.5, -0.3, 0.8, 0.2, -0.9, 0.4, 1.1];
        let qdd = [-0.4, 1.2, 0.3, -0.8, 0.6, -1.5, 0.9];
        let joint = JointMetric::identity(n);
        for metric in [
            Metric::kinetic(),
            Metric::from_term(MetricTerm::Kinetic).plus(0.4, MetricTerm::Joint(joint)),
            Metric::joint(n).plus(2.5, MetricTerm::Kinetic),
        ] {
            let w = metric.kinetic_weight().unwrap();
            let chain = SpatialChain::new(&robot, &q).unwrap();
            let m = composite_rigid_body(&chain);
            let (c, _) =
                newton_euler_and_derivative(&chain, &qd, &[0.0; 7], &[0.0; 7], Vector3::zeros());
            let qdd_v = JointVector::from_slice(&qdd).unwrap();
            let mut expected = m.mul_vector(&qdd_v).add_scaled(1.0, &c).scaled(w);
            for t in &metric.terms {
                if let MetricTerm::Joint(k) = &t.term {
                    for i in 0..n {
                        expected[i] += t.weight * k.weights[i] * qdd[i];
                    }
                }
            }
            let got = geodesic_residual(&robot, &metric, &q, &qd, &qdd);
            let scale = expected.max_abs();
            assert!(
                got.sub(&expected).max_abs() < 1e-12 * scale,
                "{got:?} vs {expected:?}"
            );
            let geometry = ResidualGeometry::new(&robot, &metric, &q).residual(&qd, &qdd);
            assert!(geometry.sub(&got).max_abs() < 1e-12 * scale);
        }
    }

    /// The paired residual equals two single ones for every kind of metric: kinetic alone and
    /// kinetic with joint terms (the paired lanes), and with pose terms or without a kinetic
    /// term (where it must fall back to two evaluations). The lanes themselves are tested on
    /// every kind of joint in `dynamics::link_frames`.
    #[test]
    fn the_paired_residual_equals_two_single_ones() {
        let robot = panda();
        let n = robot.dof();
        let q = [
            [0.3, -0.7, 0.4, -2.1, 0.2, 1.4, -0.6],
            [-1.2, 0.5, 2.2, -0.4, 3.1, -2.6, 0.0],
        ];
        let qd = [
            [0.5, -0.3, 0.8, 0.2, -0.9, 0.4, 1.1],
            [-0.2, 0.7, -1.3, 0.6, 0.1, -0.5, 0.9],
        ];
        let qdd = [
            [-0.4, 1.2, 0.3, -0.8, 0.6, -1.5, 0.9],
            [1.1, -0.6, 0.2, 0.4, -1.9, 0.8, -0.3],
        ];
        for metric in [
            Metric::kinetic(),
            Metric::joint(n).plus(2.5, MetricTerm::Kinetic),
            Metric::pose(1.0).plus(0.1, MetricTerm::Kinetic),
            Metric::joint(n),
        ] {
            let both = geodesic_residual_pair(
                &robot,
                &metric,
                [&q[0], &q[1]],
                [&qd[0], &qd[1]],
                [&qdd[0], &qdd[1]],
            );
            for k in 0..2 {
                let one = geodesic_residual(&robot, &metric, &q[k], &qd[k], &qdd[k]);
                assert!(
                    both[k].sub(&one).max_abs() <= 1e-14 * one.max_abs(),
                    "lane {k}: {:?} vs {one:?}",
                    both[k]
                );
            }
        }
    }
}
