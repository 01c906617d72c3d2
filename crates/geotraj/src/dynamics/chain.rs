//! The chain at one configuration, in the spatial quantities the dynamics algorithms use:
//! every joint's motion subspace `S_i` and every moving link's spatial inertia `I_i`, all in one
//! fixed Plücker frame.

use super::spatial::Motion;
use super::spatial_inertia::RigidBody;
use crate::error::Error;
use crate::kinematics::ChainFrames;
use crate::linalg::instruction_set::fastest;
use crate::linalg::MAX_JOINTS;
use crate::robot::Robot;
use nalgebra::Vector3;

/// Joint axes and link inertias of a robot at a configuration `q`, in the fixed frame with world
/// axes and reference point `O` = the base link's origin (world coordinates relative to the
/// base keep the parallel-axis terms small for a robot placed far from the world origin).
///
/// Featherstone's algorithms (2008, Tables 5.1 and 6.2) work in link coordinates and carry
/// every quantity across joints with the transforms `^iX_{lambda(i)}`. Expressed in one fixed
/// frame instead, those transforms are the identity: the configuration enters only through
/// `S_i` and `I_i` computed here from the world link poses of [`crate::kinematics::chain_frames`], and the
/// recursions become plain sums. The joint-space results (`M`, `C qd`, `tau`) do not depend on
/// the frame. Each `I_i` is kept by the link's mass, centre of mass and central inertia
/// ([`RigidBody`]), the form in which the recursions apply it most cheaply.
///
/// The motion subspace of joint `i` (a unit twist; Table 4.1) with world axis `z_i`
/// through the point `o_i` is `S_i = [z_i; (o_i - O) x z_i]` (revolute) or `[0; z_i]`
/// (prismatic).
///
/// The storage has room for [`MAX_JOINTS`] joints, of which the first `n` are used (the rest
/// stays zero); [`SpatialChain::axes`] and [`SpatialChain::bodies`] give only those.
#[derive(Clone, Copy)]
pub struct SpatialChain {
    /// Number of joints; entries `0..n` of `axis` and `body` are the chain's.
    n: usize,
    /// Reference point `O` of the Plücker coordinates: the base origin (world, m).
    pub reference: Vector3<f64>,
    /// Motion subspace `S_i` of joint `i`.
    axis: [Motion; MAX_JOINTS],
    /// Link `i + 1` (the link joint `i` moves), whose spatial inertia about `O` is `I_i`.
    body: [RigidBody; MAX_JOINTS],
}

impl std::fmt::Debug for SpatialChain {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.debug_struct("SpatialChain")
            .field("reference", &self.reference)
            .field("axes", &self.axes())
            .field("bodies", &self.bodies())
            .finish()
    }
}

impl SpatialChain {
    /// The chain of `robot` at `q`. Fails with [`Error::JointCount`] when `q` does not have
    /// `robot.dof()` values and with [`Error::MissingInertial`] when a moving link has no mass
    /// properties (the base link's are never used: it does not move).
    pub fn new(robot: &Robot, q: &[f64]) -> Result<SpatialChain, Error> {
        check_configuration(robot, q)?;
        Ok(SpatialChain::at(robot, q))
    }

    /// As [`SpatialChain::new`] without its checks, for the callers that made them (returning
    /// the chain itself rather than a `Result` saves copying it). One pass over the joints: each
    /// step of forward kinematics (the paper's eq. 8) gives the joint's `S_i` and the link's
    /// `I_i` at once, without keeping the frames ([`SpatialChain::from_frames`] computes the
    /// same from [`crate::kinematics::chain_frames`], operation for operation).
    #[inline]
    pub(crate) fn at(robot: &Robot, q: &[f64]) -> SpatialChain {
        let mut chain = SpatialChain::empty(robot.base().translation.vector);
        chain.fill(robot, q);
        chain
    }

    /// `f` of the chain [`SpatialChain::at`] `q`, built in place in this stack frame rather
    /// than returned (a chain is about 2 kB, and copying it costs as much as a joint's step),
    /// compiled for AVX when the processor has it ([`crate::linalg::instruction_set`]; mark
    /// `f` `#[inline(always)]` so that it is compiled into that copy too).
    #[inline(always)]
    pub(crate) fn with<R>(robot: &Robot, q: &[f64], f: impl FnOnce(&SpatialChain) -> R) -> R {
        fastest!({
            let mut chain = SpatialChain::empty(robot.base().translation.vector);
            chain.fill(robot, q);
            f(&chain)
        })
    }

    /// Sets every joint of an [`SpatialChain::empty`] chain of `robot` to its value in `q`.
    #[inline(always)]
    fn fill(&mut self, robot: &Robot, q: &[f64]) {
        let mut written = 0;
        SpatialChain::visit(robot, q, |i, s, body| {
            self.axis[i] = s;
            self.body[i] = body;
            written = i + 1;
        });
        self.n = written;
    }

    /// Calls `f(i, S_i, I_i)` for every joint `i` of `robot` at `q`, base to tip, in the
    /// Plücker frame of [`SpatialChain`] (reference point: the base origin): each step of
    /// forward kinematics (the paper's eq. 8, [`crate::kinematics::chain_frames`]'s step) gives
    /// the joint's motion subspace and its link's rigid body. The recursions run as loops of
    /// their own: fused into this one, a forward pass would keep too many values live.
    ///
    /// # Panics
    /// If `q.len() != robot.dof()`.
    #[inline(always)]
    fn visit(robot: &Robot, q: &[f64], mut f: impl FnMut(usize, Motion, RigidBody)) {
        let n = robot.dof();
        assert_eq!(
            q.len(),
            n,
            "SpatialChain: {} values for {n} joints",
            q.len()
        );
        let reference = robot.base().translation.vector;
        let mut parent = *robot.base();
        let bodies = &robot.mass_distributions()[1..];
        for (i, ((step, body), &qi)) in robot.joint_steps().iter().zip(bodies).zip(q).enumerate() {
            let link = step.apply(&parent, qi);
            f(
                i,
                motion_subspace(step.revolute(), &link.joint_origin, &link.axis, &reference),
                RigidBody::of_mass_distribution(body, &link.link, &reference),
            );
            parent = link.link;
        }
    }

    /// As [`SpatialChain::new`], from frames already computed at `q`; the robot must have been
    /// checked by [`require_inertials`] (links without inertial data count as massless here).
    pub fn from_frames(robot: &Robot, frames: &ChainFrames) -> SpatialChain {
        let n = frames.dof();
        let reference = frames.base_origin();
        let mut chain = SpatialChain::empty(reference);
        // Written field by field into the chain (a `&mut self` helper here makes the compiler
        // build the chain elsewhere and copy it out).
        let bodies = &robot.mass_distributions()[1..];
        for i in 0..n {
            chain.axis[i] = motion_subspace(
                frames.revolute[i],
                &frames.joint_origin[i],
                &frames.axis[i],
                &reference,
            );
            chain.body[i] =
                RigidBody::of_mass_distribution(&bodies[i], &frames.link[i], &reference);
        }
        chain.n = n;
        chain
    }

    /// A chain of no joints about the reference point `reference`, its storage zero until
    /// [`SpatialChain::fill`] or [`SpatialChain::from_frames`] writes it.
    #[inline(always)]
    fn empty(reference: Vector3<f64>) -> SpatialChain {
        SpatialChain {
            n: 0,
            reference,
            axis: [Motion::zero(); MAX_JOINTS],
            body: [RigidBody::zero(); MAX_JOINTS],
        }
    }

    /// Number of joints.
    pub fn dof(&self) -> usize {
        self.n
    }

    /// The motion subspaces `S_0 .. S_{n-1}` of the joints.
    #[inline(always)]
    pub fn axes(&self) -> &[Motion] {
        &self.axis[..self.n]
    }

    /// The moving links' rigid bodies, whose spatial inertias about `O` are `I_0 .. I_{n-1}`.
    #[inline(always)]
    pub fn bodies(&self) -> &[RigidBody] {
        &self.body[..self.n]
    }
}

/// The motion subspace of a joint with world axis `z` through the point `origin`, in Plücker
/// coordinates about `reference` (Table 4.1): `[z; (origin - reference) x z]` (revolute) or
/// `[0; z]` (prismatic).
#[inline(always)]
fn motion_subspace(
    revolute: bool,
    origin: &Vector3<f64>,
    z: &Vector3<f64>,
    reference: &Vector3<f64>,
) -> Motion {
    if revolute {
        Motion {
            angular: *z,
            linear: (origin - reference).cross(z),
        }
    } else {
        Motion {
            angular: Vector3::zeros(),
            linear: *z,
        }
    }
}

/// Checks that every moving link (`robot.links()[1..]`) has mass properties, which every
/// dynamics algorithm needs: [`Error::MissingInertial`] lists all the links that lack them.
/// A massless link is not accepted even where later masses would keep `M(q)` positive definite:
/// in a robot description it almost always means data that was never filled in (a URDF
/// importer lumps the inertials of fixed-joint children into their moving parent first).
pub fn require_inertials(robot: &Robot) -> Result<(), Error> {
    if robot.moving_links_have_inertials() {
        return Ok(());
    }
    let moving = &robot.links()[1..];
    let (links, names) = moving
        .iter()
        .enumerate()
        .filter(|(_, link)| link.inertial.is_none())
        .map(|(i, link)| (i + 1, link.name.clone()))
        .unzip();
    Err(Error::MissingInertial { links, names })
}

/// The checks of [`SpatialChain::new`]: `q` has `robot.dof()` values and every moving link has
/// mass properties.
pub(crate) fn check_configuration(robot: &Robot, q: &[f64]) -> Result<(), Error> {
    check_joint_count(robot, "q", q)?;
    require_inertials(robot)
}

/// [`Error::JointCount`] unless `values` has `robot.dof()` entries.
pub(crate) fn check_joint_count(robot: &Robot, what: &str, values: &[f64]) -> Result<(), Error> {
    if values.len() == robot.dof() {
        Ok(())
    } else {
        Err(Error::JointCount {
            what: what.to_string(),
            expected: robot.dof(),
            got: values.len(),
        })
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::dynamics::link_frames::tests::{chain_of, mixed_chain};
    use crate::dynamics::{mass_matrix, mass_matrix_to};
    use crate::kinematics::chain_frames;
    use crate::linalg::JointMatrix;
    use crate::robot::urdf::shared_panda;
    use crate::robot::JointKind;

    /// 1, 3, 5 (mixed), 7 (Panda) and 12 joints: the chain shows one axis and one body per
    /// joint, the same whether built in place or from frames, and `M` written into a
    /// full-size buffer of other values is `M` returned.
    #[test]
    fn a_chain_shows_one_axis_and_one_body_per_joint() {
        let slanted = Vector3::new(-0.6, 0.2, 0.4);
        let long: Vec<_> = (0..MAX_JOINTS)
            .map(|i| match i % 3 {
                0 => (JointKind::Revolute, Vector3::z()),
                1 => (JointKind::Revolute, slanted),
                _ => (JointKind::Prismatic, Vector3::new(0.3, -0.5, 0.8)),
            })
            .collect();
        let robots = [
            chain_of(&long[..1]),
            chain_of(&long[..3]),
            mixed_chain(),
            shared_panda(),
            chain_of(&long),
        ];
        for robot in robots {
            let n = robot.dof();
            let q: Vec<f64> = (0..n).map(|i| 0.3 * i as f64 - 1.1).collect();
            let chain = SpatialChain::new(&robot, &q).unwrap();
            assert_eq!(chain.dof(), n);
            assert_eq!((chain.axes().len(), chain.bodies().len()), (n, n));
            let from_frames = SpatialChain::from_frames(&robot, &chain_frames(&robot, &q));
            assert_eq!(from_frames.axes(), chain.axes(), "{n} joints");
            assert_eq!(from_frames.bodies(), chain.bodies(), "{n} joints");
            let mut m = JointMatrix::from_fn(MAX_JOINTS, |i, j| (i * MAX_JOINTS + j) as f64);
            mass_matrix_to(&robot, &q, &mut m).unwrap();
            assert!(m == mass_matrix(&robot, &q).unwrap(), "{n} joints");
        }
    }
}
