//! The joint-space inertia matrix `M(q)` by the composite-rigid-body algorithm (Featherstone
//! 2008, ch. 6, §6.2 and Table 6.2).

use super::chain::{check_configuration, SpatialChain};
use crate::error::Error;
use crate::linalg::JointMatrix;
use crate::robot::Robot;
use nalgebra::Vector3;

/// `M(q)`, the symmetric positive definite joint-space inertia matrix with kinetic energy
/// `T = 1/2 qd^T M(q) qd` (§6.1), of `robot` at `q`.
///
/// Fails with [`Error::JointCount`] when `q` has the wrong length and
/// [`Error::MissingInertial`] when a moving link has no mass properties. `q` is not checked
/// for NaN (as in every dynamics kernel here: callers validate their inputs once, as the CLI
/// does with [`Robot::check_joint_values`]); a NaN `q` gives a NaN `M`.
/// [`mass_matrix_to`] writes the same matrix into a buffer the caller keeps.
// Inlined, the matrix is built where the caller keeps the result: one 1.2 kB copy fewer.
#[inline]
pub fn mass_matrix(robot: &Robot, q: &[f64]) -> Result<JointMatrix, Error> {
    check_configuration(robot, q)?;
    let mut m = JointMatrix::zeros(robot.dof());
    mass_matrix_to_kernel(robot, q, &mut m);
    Ok(m)
}

/// [`mass_matrix`] written into `m`, for loops that evaluate `M(q)` often: it saves zeroing a
/// [`JointMatrix`] (1.2 kB with room for [`crate::linalg::MAX_JOINTS`] joints) and copying it
/// out. `m` takes `robot.dof()` rows whatever its size before; on an error it is left as it
/// was.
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
/// composite body `i` the unit motion `S_i`. Cost: `n` inertia-times-motion products and `n`
/// rows of six-dimensional dot products, each taken in 4, 8 or 12 lanes at once (`n W` dot
/// products, of which `n (n + 1) / 2` are `M`'s entries: for the Panda 56 and 28).
///
/// Table 6.2 as printed, in link coordinates, needs no world poses and keeps the links'
/// inertias constant, but it carries each column's force down the chain: `n (n - 1) / 2`
/// force transforms and `n - 1` inertia transforms, more work than the fixed frame's sums.
#[inline(always)]
pub fn composite_rigid_body(chain: &SpatialChain) -> JointMatrix {
    let mut m = JointMatrix::zeros(chain.dof());
    composite_rigid_body_to(chain, &mut m);
    m
}

/// [`composite_rigid_body`] written into `m`, whose `n x n` entries it sets (all of them): each
/// row in one store of its lanes, then the entries left of the diagonal copied from the rows
/// above (`M` is symmetric). The lanes past `n` get `S_j . 0`: zero (of either sign) for a
/// finite chain, NaN for a chain at a NaN `q` (left so rather than cleared, which costs time in
/// every row).
///
/// # Panics
/// If `m` is not the chain's size.
#[inline(always)]
pub fn composite_rigid_body_to(chain: &SpatialChain, m: &mut JointMatrix) {
    assert_eq!(m.dim(), chain.dof(), "composite_rigid_body_to: matrix size");
    let rows = m.rows_mut();
    composite_rigid_body_rows(chain, |j, row| {
        rows[j][..row.len()].copy_from_slice(row);
        for i in 0..j {
            rows[j][i] = rows[i][j];
        }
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
    let n = chain.dof();
    composite_rigid_body_rows(chain, |j, row| {
        g.add_to(j, j, w * row[j]);
        for (i, &mji) in row.iter().enumerate().take(n).skip(j + 1) {
            let wm = w * mji;
            g.add_to(j, i, wm);
            g.add_to(i, j, wm);
        }
    });
}

/// CRBA's recursion: calls `row(j, r)` for every joint `j` from the base up, with
/// `r[i] = M_ji` for `i >= j` (the entries before `j` are not `M`'s; those from `n` on are
/// `S_j . 0`, zero of either sign for a finite `S_j`). `r` has 4, 8 or
/// [`crate::linalg::MAX_JOINTS`] lanes.
///
/// The tip-to-base pass forms the composite inertias and the forces `f_i = I^c_i S_i`, kept
/// component by component across the joints; row `j` is then `S_j^T [f_0 .. f_{n-1}]`, six
/// products in lanes over the joints `i` (4, 8 or 12 lanes as the joint count needs).
/// Each lane adds as [`super::spatial::Motion::dot`] does, so every entry has the same bits
/// as `S_j . f_i` taken one at a time.
#[inline(always)]
fn composite_rigid_body_rows(chain: &SpatialChain, row: impl FnMut(usize, &[f64])) {
    match chain.dof() {
        0..=4 => composite_rigid_body_rows_in::<4>(chain, row),
        5..=8 => composite_rigid_body_rows_in::<8>(chain, row),
        _ => composite_rigid_body_rows_in::<{ crate::linalg::MAX_JOINTS }>(chain, row),
    }
}

#[inline(always)]
fn composite_rigid_body_rows_in<const W: usize>(
    chain: &SpatialChain,
    mut row: impl FnMut(usize, &[f64]),
) {
    let (axes, bodies) = (chain.axes(), chain.bodies());
    let n = axes.len();
    // forces[k][i]: component k of f_i (moment, then force); zero past the last joint.
    let mut forces = [[0.0; W]; 6];
    let mut composite = CompositeInertia::zero();
    for i in (0..n).rev() {
        composite.add(&bodies[i]);
        let (moment, force) = composite.apply(&axes[i]);
        for k in 0..3 {
            forces[k][i] = moment[k];
            forces[k + 3][i] = force[k];
        }
    }
    for (j, s) in axes.iter().enumerate() {
        let (w, v) = (&s.angular, &s.linear);
        let mut r = [0.0; W];
        for (l, rl) in r.iter_mut().enumerate() {
            let moment = w[0] * forces[0][l] + w[1] * forces[1][l] + w[2] * forces[2][l];
            let force = v[0] * forces[3][l] + v[1] * forces[4][l] + v[2] * forces[5][l];
            *rl = moment + force;
        }
        row(j, &r);
    }
}

/// CRBA's composite inertia `I^c = [I_O, h~; h~^T, m 1]` about `O` (eq. 2.63), by its ten
/// parameters: the mass, the first moment `h` and the six entries of the symmetric `I_O`
/// (ten running sums rather than [`super::SpatialInertia`]'s thirteen).
#[derive(Clone, Copy)]
struct CompositeInertia {
    mass: f64,
    first_moment: Vector3<f64>,
    /// `I_O`'s entries `xx, yy, zz, xy, xz, yz`.
    rotational: [f64; 6],
}

impl CompositeInertia {
    #[inline(always)]
    fn zero() -> CompositeInertia {
        CompositeInertia {
            mass: 0.0,
            first_moment: Vector3::zeros(),
            rotational: [0.0; 6],
        }
    }

    /// Adds a body's spatial inertia about `O` ([`super::RigidBody::spatial_inertia`]: `h = m c`
    /// and, by the parallel-axis theorem, `I_O = I_c + (h . c) 1 - h c^T`), of whose symmetric
    /// `I_O` the six distinct entries are summed.
    #[inline(always)]
    fn add(&mut self, body: &super::RigidBody) {
        let inertia = body.spatial_inertia();
        let r = &inertia.rotational;
        let entries = [
            r[(0, 0)],
            r[(1, 1)],
            r[(2, 2)],
            r[(0, 1)],
            r[(0, 2)],
            r[(1, 2)],
        ];
        self.mass += inertia.mass;
        self.first_moment += inertia.first_moment;
        for (sum, e) in self.rotational.iter_mut().zip(entries) {
            *sum += e;
        }
    }

    /// `I s` for the motion `s = [w; v]`: the moment `I_O w + h x v` and the force
    /// `m v - h x w` (as [`super::SpatialInertia::apply`]).
    #[inline(always)]
    fn apply(&self, s: &super::spatial::Motion) -> (Vector3<f64>, Vector3<f64>) {
        let (w, v, h) = (&s.angular, &s.linear, &self.first_moment);
        let [xx, yy, zz, xy, xz, yz] = self.rotational;
        let iw = Vector3::new(
            xx * w[0] + xy * w[1] + xz * w[2],
            xy * w[0] + yy * w[1] + yz * w[2],
            xz * w[0] + yz * w[1] + zz * w[2],
        );
        (iw + h.cross(v), v * self.mass - h.cross(w))
    }
}
