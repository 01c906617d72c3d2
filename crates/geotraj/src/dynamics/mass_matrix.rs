//! The joint-space inertia matrix `M(q)` by the composite-rigid-body algorithm (Featherstone
//! 2008, ch. 6, §6.2 and Table 6.2).

use super::chain::{check_configuration, SpatialChain};
use super::spatial_inertia::SpatialInertia;
use crate::error::Error;
use crate::linalg::JointMatrix;
use crate::robot::Robot;

/// `M(q)`, the symmetric positive definite joint-space inertia matrix with kinetic energy
/// `T = 1/2 qd^T M(q) qd` (§6.1), of `robot` at `q`.
///
/// Fails with [`Error::JointCount`] when `q` has the wrong length and
/// [`Error::MissingInertial`] when a moving link has no mass properties.
// The closure, unlike the function item's call shim, can be marked `#[inline(always)]`, which
// compiles CRBA into the chain's AVX copy (`crate::linalg::instruction_set`).
#[allow(clippy::redundant_closure)]
pub fn mass_matrix(robot: &Robot, q: &[f64]) -> Result<JointMatrix, Error> {
    check_configuration(robot, q)?;
    Ok(SpatialChain::with(
        robot,
        q,
        #[inline(always)]
        |chain| composite_rigid_body(chain),
    ))
}

/// The composite-rigid-body algorithm on a chain in one fixed frame.
///
/// The composite inertia of the links that joint `i` moves, `I^c_i = sum_{k >= i} I_k`
/// (Table 6.2 accumulates `I^c_{lambda(i)} += ^{lambda(i)}X_i^* I^c_i ^iX_{lambda(i)}`; here
/// all inertias share one frame and the transform is the identity), gives
/// `M_ji = M_ij = S_j^T I^c_i S_i` for `j <= i`: the joint-`j` force needed to give the
/// composite body `i` the unit motion `S_i`. Cost: `n` inertia-times-motion products and
/// `n (n + 1) / 2` six-dimensional dot products.
///
/// Table 6.2 as printed, in link coordinates, needs no world poses and keeps the links'
/// inertias constant, but it carries each column's force down the chain: `n (n - 1) / 2`
/// force transforms and `n - 1` inertia transforms. Written with the placements' sparsity
/// (a quarter turn moves entries, a joint about `z` mixes two), it counted 4.1k-4.6k
/// instructions for the Panda's `M` in the eighth session, against 3.87k for this form
/// (earlier link-frame variants: 5.2k-5.8k).
#[inline(always)]
pub fn composite_rigid_body(chain: &SpatialChain) -> JointMatrix {
    let n = chain.dof();
    let mut m = JointMatrix::zeros(n);
    let mut composite = SpatialInertia::zero();
    for i in (0..n).rev() {
        composite += chain.body[i].spatial_inertia();
        let f = composite.apply(&chain.axis[i]);
        for j in 0..i + 1 {
            let mji = chain.axis[j].dot(&f);
            m.set(j, i, mji);
            m.set(i, j, mji);
        }
    }
    m
}
