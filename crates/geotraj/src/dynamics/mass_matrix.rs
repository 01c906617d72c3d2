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
/// [`mass_matrix_to`] writes the same matrix into a buffer the caller keeps.
pub fn mass_matrix(robot: &Robot, q: &[f64]) -> Result<JointMatrix, Error> {
    check_configuration(robot, q)?;
    let mut m = JointMatrix::zeros(robot.dof());
    mass_matrix_to_kernel(robot, q, &mut m);
    Ok(m)
}

/// [`mass_matrix`] written into `m`, for loops that evaluate `M(q)` often: it saves zeroing a
/// [`JointMatrix`] (1.2 kB with room for [`crate::linalg::MAX_JOINTS`] joints) and copying it
/// out, for the Panda 3.47k instructions against 3.83k and about 10% of the time in
/// alternating runs. `m` takes `robot.dof()` rows whatever its size before; on an error it is
/// left as it was.
pub fn mass_matrix_to(robot: &Robot, q: &[f64], m: &mut JointMatrix) -> Result<(), Error> {
    check_configuration(robot, q)?;
    if m.dim() != robot.dof() {
        // Entries outside the `n x n` block stay zero (`JointMatrix`'s `PartialEq` sees them).
        *m = JointMatrix::zeros(robot.dof());
    }
    mass_matrix_to_kernel(robot, q, m);
    Ok(())
}

/// CRBA into `m` (already `robot.dof()` square) for a checked `robot` and `q`.
// The closure, unlike the function item's call shim, can be marked `#[inline(always)]`, which
// compiles CRBA into the chain's AVX copy (`crate::linalg::instruction_set`).
#[allow(clippy::redundant_closure)]
#[inline(always)]
fn mass_matrix_to_kernel(robot: &Robot, q: &[f64], m: &mut JointMatrix) {
    SpatialChain::with(
        robot,
        q,
        #[inline(always)]
        |chain| composite_rigid_body_to(chain, m),
    )
}

/// The composite-rigid-body algorithm on a chain in one fixed frame: `M(q)` of the chain.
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
/// instructions for the Panda's `M` in the eighth session, against 3.87k for this form then
/// (3.83k now; earlier link-frame variants: 5.2k-5.8k).
#[inline(always)]
pub fn composite_rigid_body(chain: &SpatialChain) -> JointMatrix {
    let mut m = JointMatrix::zeros(chain.dof());
    composite_rigid_body_to(chain, &mut m);
    m
}

/// [`composite_rigid_body`] written into `m`, whose `n x n` entries it sets (all of them).
///
/// # Panics
/// If `m` is not the chain's size.
#[inline(always)]
pub fn composite_rigid_body_to(chain: &SpatialChain, m: &mut JointMatrix) {
    assert_eq!(m.dim(), chain.dof(), "composite_rigid_body_to: matrix size");
    composite_rigid_body_entries(chain, |j, i, mji| {
        m.set(j, i, mji);
        m.set(i, j, mji);
    });
}

/// `g += w M(q)`, with [`composite_rigid_body`]'s `M(q)` added entry by entry as it is
/// computed: the metric's kinetic term (`w` its weight) without a matrix in between. Each
/// entry is rounded as in `g.accumulate(w, &composite_rigid_body(chain))`.
///
/// # Panics
/// If `g` is not the chain's size.
#[inline(always)]
pub fn add_composite_rigid_body(chain: &SpatialChain, w: f64, g: &mut JointMatrix) {
    assert_eq!(
        g.dim(),
        chain.dof(),
        "add_composite_rigid_body: matrix size"
    );
    composite_rigid_body_entries(chain, |j, i, mji| {
        g.add_to(j, i, w * mji);
        if i != j {
            g.add_to(i, j, w * mji);
        }
    });
}

/// CRBA's recursion: calls `entry(j, i, M_ji)` for every `j <= i`, `i` from the tip down.
#[inline(always)]
fn composite_rigid_body_entries(chain: &SpatialChain, mut entry: impl FnMut(usize, usize, f64)) {
    let (axes, bodies) = (chain.axes(), chain.bodies());
    let mut composite = SpatialInertia::zero();
    for i in (0..axes.len()).rev() {
        composite += bodies[i].spatial_inertia();
        let f = composite.apply(&axes[i]);
        for j in 0..i + 1 {
            entry(j, i, axes[j].dot(&f));
        }
    }
}
