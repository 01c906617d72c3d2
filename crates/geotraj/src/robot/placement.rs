//! A fixed rigid transform (a joint's origin, the tool frame) stored for fast composition
//! `parent * placement`, the step of forward kinematics that every dynamics algorithm repeats
//! per joint.

use super::{Joint, JointKind};
use crate::linalg::lanes::{Lanes, Vec3};
use crate::linalg::sin_cos::sin_cos;
use nalgebra::{IsometryMatrix3, Matrix3, Rotation3, Translation3, UnitVector3, Vector3};
use std::ops::Neg;

/// The rotation of a [`Placement`], by its exact sparsity. Robot descriptions mostly place
/// joints without rotation or with a rotation about one coordinate axis (a URDF `rpy` with one
/// non-zero angle, a DH row's `RotX(alpha)`), for which `R_parent * R` needs 0 or 12
/// multiplications instead of 27. Only entries that are exactly 0 or 1 are skipped, so the
/// product equals the dense one (up to the sign of zeros), with one exception: a rotation
/// within [`QUARTER_TURN_TOLERANCE`] of a quarter turn about a coordinate axis is taken as
/// that turn, which needs no multiplication at all. Such a rotation is almost always the
/// turn itself, written as the angle `pi/2` rounded to `f64` (`1.5707963267948966`, whose
/// cosine is 6.1e-17; six of the Panda's seven joint origins); the model moves by at most
/// 9e-16 rad.
#[derive(Clone, Copy, Debug, PartialEq)]
enum PlacementRotation {
    /// The identity.
    Identity,
    /// A quarter turn about a coordinate axis: a signed permutation of the other two axes.
    QuarterTurn(QuarterTurn),
    /// A rotation that leaves coordinate axis `k` fixed: column and row `k` are `e_k`, and the
    /// other two axes `(k + 1, k + 2) mod 3` mix by the 2 x 2 block
    /// `[[r11, r12], [r21, r22]]` (row major).
    Planar { k: usize, block: [f64; 4] },
    /// Any other rotation.
    General(Matrix3<f64>),
}

/// How far (in each entry) a rotation about a coordinate axis may be from an exact quarter turn
/// and still be taken as one: four machine epsilons (8.9e-16). The cosine of the rounded
/// angle `pi/2` is 6.1e-17. The same relative tolerance makes a translation entry zero (a
/// DH row's `d cos(alpha)` for `alpha = pi/2` leaves about `1e-17 d`).
const QUARTER_TURN_TOLERANCE: f64 = 4.0 * f64::EPSILON;

/// A quarter turn about a coordinate axis: `Plus*` by +90 degrees, `Minus*` by -90.
#[derive(Clone, Copy, Debug, PartialEq)]
enum QuarterTurn {
    PlusX,
    MinusX,
    PlusY,
    MinusY,
    PlusZ,
    MinusZ,
}

impl QuarterTurn {
    /// The turn about coordinate axis `k`, +90 degrees when `positive`.
    fn new(k: usize, positive: bool) -> QuarterTurn {
        use QuarterTurn::*;
        [[MinusX, PlusX], [MinusY, PlusY], [MinusZ, PlusZ]][k][positive as usize]
    }

    /// The turn back.
    #[inline(always)]
    fn inverse(self) -> QuarterTurn {
        use QuarterTurn::*;
        match self {
            PlusX => MinusX,
            MinusX => PlusX,
            PlusY => MinusY,
            MinusY => PlusY,
            PlusZ => MinusZ,
            MinusZ => PlusZ,
        }
    }

    /// `R u` on the components `u = [u_0, u_1, u_2]` (numbers, lanes or the columns of a
    /// matrix): for the turn about axis `k`, with `(a, b) = (k + 1, k + 2) mod 3`,
    /// `R e_a = +-e_b` and `R e_b = -+e_a`, so that `(R u)_a = -+u_b` and `(R u)_b = +-u_a`.
    #[inline(always)]
    fn apply<T: Copy + Neg<Output = T>>(self, u: [T; 3]) -> [T; 3] {
        use QuarterTurn::*;
        let [x, y, z] = u;
        match self {
            PlusX => [x, -z, y],
            MinusX => [x, z, -y],
            PlusY => [z, y, -x],
            MinusY => [-z, y, x],
            PlusZ => [-y, x, z],
            MinusZ => [y, -x, z],
        }
    }
}

/// The translation of a [`Placement`], by its exact sparsity: joint origins mostly lie on one
/// coordinate axis of the parent (a DH row's `a` or `d`), or at its origin, so that a cross
/// product with it needs 2 multiplications or none instead of 6. Only entries that are 0 are
/// skipped, or within [`QUARTER_TURN_TOLERANCE`] of 0 relative to the largest entry (rounding
/// residue; the placement holds them as 0).
#[derive(Clone, Copy, Debug, PartialEq)]
enum PlacementTranslation {
    /// `t = 0`.
    Zero,
    /// `t = d e_k`.
    Axis { k: usize, d: f64 },
    /// Any other translation.
    General,
}

/// A rigid transform `[R | t]` in the form that makes `parent * self` cheap.
#[derive(Clone, Copy, Debug, PartialEq)]
pub(crate) struct Placement {
    rotation: PlacementRotation,
    translation: Vector3<f64>,
    sparsity: PlacementTranslation,
}

impl Placement {
    /// The placement of `t`.
    pub(crate) fn new(t: &IsometryMatrix3<f64>) -> Placement {
        let r = t.rotation.matrix();
        let rotation = if *r == Matrix3::identity() {
            PlacementRotation::Identity
        } else if let Some(k) = (0..3).find(|&k| {
            (0..3).all(|j| {
                let e = if j == k { 1.0 } else { 0.0 };
                r[(k, j)] == e && r[(j, k)] == e
            })
        }) {
            let (a, b) = ((k + 1) % 3, (k + 2) % 3);
            let block = [r[(a, a)], r[(a, b)], r[(b, a)], r[(b, b)]];
            // A quarter turn written as the rounded angle (a URDF `rpy` of
            // 1.5707963267948966, a DH `alpha` of pi/2) has cosines of about 6e-17 where the
            // exact turn has 0: within QUARTER_TURN_TOLERANCE it is taken as the exact one.
            let near = |x: f64, y: f64| (x - y).abs() <= QUARTER_TURN_TOLERANCE;
            if near(block[0], 0.0) && near(block[3], 0.0) {
                if near(block[1], -1.0) && near(block[2], 1.0) {
                    PlacementRotation::QuarterTurn(QuarterTurn::new(k, true))
                } else if near(block[1], 1.0) && near(block[2], -1.0) {
                    PlacementRotation::QuarterTurn(QuarterTurn::new(k, false))
                } else {
                    PlacementRotation::Planar { k, block }
                }
            } else {
                PlacementRotation::Planar { k, block }
            }
        } else {
            PlacementRotation::General(*r)
        };
        // Entries below the tolerance relative to the largest are rounding residue, as in a
        // DH row's `d cos(alpha)` at a quarter turn: zero.
        let mut t = t.translation.vector;
        let largest = t.amax();
        t.apply(|x| {
            if x.abs() <= QUARTER_TURN_TOLERANCE * largest {
                *x = 0.0;
            }
        });
        let nonzero: Vec<usize> = (0..3).filter(|&k| t[k] != 0.0).collect();
        let sparsity = match nonzero[..] {
            [] => PlacementTranslation::Zero,
            [k] => PlacementTranslation::Axis { k, d: t[k] },
            _ => PlacementTranslation::General,
        };
        Placement {
            rotation,
            translation: t,
            sparsity,
        }
    }

    /// `v + w x t`: the velocity `v` of the parent's origin carried to the placed frame's origin
    /// on a body turning at `w` (parent coordinates), skipping the zero entries of `t`: the
    /// translation part of a motion transform (Featherstone 2008, eq. 2.24, `v - r x w` with
    /// `r = t`). For one evaluation or two in lanes ([`Lanes`]).
    #[inline(always)]
    pub(crate) fn shift_motion<L: Lanes>(&self, w: &Vec3<L>, v: &Vec3<L>) -> Vec3<L> {
        // w x (d e_x) = d (0, w_z, -w_y), w x (d e_y) = d (-w_z, 0, w_x),
        // w x (d e_z) = d (w_y, -w_x, 0).
        match self.sparsity {
            PlacementTranslation::Zero => *v,
            PlacementTranslation::Axis { k: 0, d } => Vec3::new(v.x, v.y + w.z * d, v.z - w.y * d),
            PlacementTranslation::Axis { k: 1, d } => Vec3::new(v.x - w.z * d, v.y, v.z + w.x * d),
            PlacementTranslation::Axis { d, .. } => Vec3::new(v.x + w.y * d, v.y - w.x * d, v.z),
            PlacementTranslation::General => *v + w.cross_constant(&self.translation),
        }
    }

    /// `n + t x f`: the moment `n` about the placed frame's origin of a force `f` re-taken
    /// about the parent's origin (parent coordinates), skipping the zero entries of `t`: the
    /// translation part of a force transform (Featherstone 2008, eq. 2.25).
    #[inline(always)]
    pub(crate) fn shift_force<L: Lanes>(&self, n: &Vec3<L>, f: &Vec3<L>) -> Vec3<L> {
        // (d e_x) x f = d (0, -f_z, f_y), (d e_y) x f = d (f_z, 0, -f_x),
        // (d e_z) x f = d (-f_y, f_x, 0).
        match self.sparsity {
            PlacementTranslation::Zero => *n,
            PlacementTranslation::Axis { k: 0, d } => Vec3::new(n.x, n.y - f.z * d, n.z + f.y * d),
            PlacementTranslation::Axis { k: 1, d } => Vec3::new(n.x + f.z * d, n.y, n.z - f.x * d),
            PlacementTranslation::Axis { d, .. } => Vec3::new(n.x - f.y * d, n.y + f.x * d, n.z),
            PlacementTranslation::General => *n + Vec3::constant_cross(&self.translation, f),
        }
    }

    /// `R^T u` for each `u`: parent coordinates re-expressed on the placed frame's axes,
    /// skipping the rotation's zero and unit entries (one match for all the vectors); the
    /// rotation `E = R^T` of a Plücker transform (Featherstone 2008, eq. 2.24).
    #[inline(always)]
    pub(crate) fn rotate_inverse<L: Lanes, const N: usize>(&self, u: [Vec3<L>; N]) -> [Vec3<L>; N] {
        // With `(a, b) = (k + 1, k + 2) mod 3`: `(R^T u)_a = b0 u_a + b2 u_b` and
        // `(R^T u)_b = b1 u_a + b3 u_b`.
        match self.rotation {
            PlacementRotation::Identity => u,
            PlacementRotation::QuarterTurn(turn) => u.map(|u| {
                let [x, y, z] = turn.inverse().apply([u.x, u.y, u.z]);
                Vec3::new(x, y, z)
            }),
            PlacementRotation::Planar { k: 0, block: b } => {
                u.map(|u| Vec3::new(u.x, u.y * b[0] + u.z * b[2], u.y * b[1] + u.z * b[3]))
            }
            PlacementRotation::Planar { k: 1, block: b } => {
                u.map(|u| Vec3::new(u.z * b[1] + u.x * b[3], u.y, u.z * b[0] + u.x * b[2]))
            }
            PlacementRotation::Planar { block: b, .. } => {
                u.map(|u| Vec3::new(u.x * b[0] + u.y * b[2], u.x * b[1] + u.y * b[3], u.z))
            }
            PlacementRotation::General(m) => u.map(|u| u.transformed_by_transpose(&m)),
        }
    }

    /// `R u` for each `u`: the placed frame's coordinates re-expressed on the parent's axes,
    /// skipping the rotation's zero and unit entries (`E^T` in eq. 2.25's force transform).
    #[inline(always)]
    pub(crate) fn rotate<L: Lanes, const N: usize>(&self, u: [Vec3<L>; N]) -> [Vec3<L>; N] {
        // `(R u)_a = b0 u_a + b1 u_b` and `(R u)_b = b2 u_a + b3 u_b`.
        match self.rotation {
            PlacementRotation::Identity => u,
            PlacementRotation::QuarterTurn(turn) => u.map(|u| {
                let [x, y, z] = turn.apply([u.x, u.y, u.z]);
                Vec3::new(x, y, z)
            }),
            PlacementRotation::Planar { k: 0, block: b } => {
                u.map(|u| Vec3::new(u.x, u.y * b[0] + u.z * b[1], u.y * b[2] + u.z * b[3]))
            }
            PlacementRotation::Planar { k: 1, block: b } => {
                u.map(|u| Vec3::new(u.z * b[2] + u.x * b[3], u.y, u.z * b[0] + u.x * b[1]))
            }
            PlacementRotation::Planar { block: b, .. } => {
                u.map(|u| Vec3::new(u.x * b[0] + u.y * b[1], u.x * b[2] + u.y * b[3], u.z))
            }
            PlacementRotation::General(m) => u.map(|u| u.transformed(&m)),
        }
    }

    /// `parent * self`.
    #[inline(always)]
    pub(crate) fn after(&self, parent: &IsometryMatrix3<f64>) -> IsometryMatrix3<f64> {
        let p = parent.rotation.matrix();
        let (x, y, z) = (p.column(0), p.column(1), p.column(2));
        let t = &self.translation;
        let o = &parent.translation.vector;
        let origin = match self.sparsity {
            PlacementTranslation::Zero => *o,
            PlacementTranslation::Axis { k: 0, d } => o + x * d,
            PlacementTranslation::Axis { k: 1, d } => o + y * d,
            PlacementTranslation::Axis { d, .. } => o + z * d,
            PlacementTranslation::General => o + x * t.x + y * t.y + z * t.z,
        };
        let columns = match self.rotation {
            PlacementRotation::Identity => [x.into_owned(), y.into_owned(), z.into_owned()],
            // Column j of `P R` is `sum_i R_ij p_i`: `R^T` applied to the columns `p_i`.
            PlacementRotation::QuarterTurn(turn) => {
                turn.inverse()
                    .apply([x.into_owned(), y.into_owned(), z.into_owned()])
            }
            // Fixing x: the y and z columns mix; fixing y: z and x; fixing z: x and y.
            PlacementRotation::Planar { k: 0, block: b } => {
                [x.into_owned(), y * b[0] + z * b[2], y * b[1] + z * b[3]]
            }
            PlacementRotation::Planar { k: 1, block: b } => {
                [z * b[1] + x * b[3], y.into_owned(), z * b[0] + x * b[2]]
            }
            PlacementRotation::Planar { block: b, .. } => {
                [x * b[0] + y * b[2], x * b[1] + y * b[3], z.into_owned()]
            }
            PlacementRotation::General(m) => {
                let r = p * m;
                [
                    r.column(0).into_owned(),
                    r.column(1).into_owned(),
                    r.column(2).into_owned(),
                ]
            }
        };
        IsometryMatrix3::from_parts(
            Translation3::from(origin),
            Rotation3::from_matrix_unchecked(Matrix3::from_columns(&columns)),
        )
    }
}

/// What forward kinematics needs of one joint, computed once: its origin, its kind and axis,
/// and whether it moves about (or along) the z axis of its frame, the DH case, whose motion has
/// a cheaper product.
#[derive(Clone, Copy, Debug, PartialEq)]
pub(crate) struct JointStep {
    /// The joint's origin on its parent link.
    pub origin: Placement,
    /// Whether the joint axis is exactly `z`.
    pub about_z: bool,
    /// Revolute or prismatic.
    pub kind: JointKind,
    /// The joint's unit axis in its own frame.
    pub axis: UnitVector3<f64>,
}

/// The world geometry of one joint and the link it moves, at one joint value: one step of
/// forward kinematics (the paper's eq. 8), `T_i = T_{i-1} origin_i motion_i(q_i)`.
#[derive(Clone, Copy, Debug)]
pub(crate) struct LinkStep {
    /// World position of the joint frame's origin (on the joint axis, fixed in the parent).
    pub joint_origin: Vector3<f64>,
    /// World unit axis `z_i` of the joint.
    pub axis: Vector3<f64>,
    /// World pose `T_i` of the link the joint moves.
    pub link: IsometryMatrix3<f64>,
}

impl JointStep {
    /// The step of `joint`.
    pub(crate) fn new(joint: &Joint) -> JointStep {
        JointStep {
            origin: Placement::new(&joint.origin),
            about_z: joint.axis.into_inner() == Vector3::z(),
            kind: joint.kind,
            axis: joint.axis,
        }
    }

    /// Whether the joint is revolute.
    #[inline(always)]
    pub(crate) fn revolute(&self) -> bool {
        self.kind == JointKind::Revolute
    }

    /// The joint frame `T_{i-1} origin_i` and the link pose `T_i = T_{i-1} origin_i
    /// motion_i(q)` from the parent link's world pose `parent = T_{i-1}`. In the DH case (axis
    /// `z`), `R RotZ(q)` needs only the first two columns of `R` mixed by `(cos q, sin q)`;
    /// otherwise the dense product with [`Joint::motion`].
    #[inline(always)]
    pub(crate) fn apply(&self, parent: &IsometryMatrix3<f64>, q: f64) -> LinkStep {
        // `parent * joint.origin`, skipping the origin's zero rotation entries.
        let joint_frame = self.origin.after(parent);
        let joint_origin = joint_frame.translation.vector;
        if self.about_z {
            let r = joint_frame.rotation.matrix();
            let axis = r.column(2).into_owned();
            let link = match self.kind {
                JointKind::Revolute => {
                    let (s, c) = sin_cos(q);
                    let (x, y) = (r.column(0).into_owned(), r.column(1).into_owned());
                    let rot = Matrix3::from_columns(&[x * c + y * s, y * c - x * s, axis]);
                    IsometryMatrix3::from_parts(
                        joint_frame.translation,
                        Rotation3::from_matrix_unchecked(rot),
                    )
                }
                JointKind::Prismatic => IsometryMatrix3::from_parts(
                    Translation3::from(joint_origin + axis * q),
                    joint_frame.rotation,
                ),
            };
            LinkStep {
                joint_origin,
                axis,
                link,
            }
        } else {
            let motion = match self.kind {
                JointKind::Revolute => IsometryMatrix3::from_parts(
                    Translation3::identity(),
                    Rotation3::from_axis_angle(&self.axis, q),
                ),
                JointKind::Prismatic => IsometryMatrix3::from_parts(
                    Translation3::from(self.axis.into_inner() * q),
                    Rotation3::identity(),
                ),
            };
            LinkStep {
                joint_origin,
                axis: joint_frame.rotation * self.axis.into_inner(),
                link: joint_frame * motion,
            }
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn composition_matches_the_dense_product() {
        let parent = IsometryMatrix3::from_parts(
            Translation3::new(0.3, -1.2, 0.7),
            Rotation3::from_euler_angles(0.4, -1.1, 2.3),
        );
        let t = Translation3::new(0.1, 0.0, -0.25);
        let rotations = [
            Rotation3::identity(),
            Rotation3::from_axis_angle(&Vector3::x_axis(), -std::f64::consts::FRAC_PI_2),
            Rotation3::from_axis_angle(&Vector3::y_axis(), 0.8),
            Rotation3::from_axis_angle(&Vector3::z_axis(), -2.9),
            Rotation3::from_euler_angles(0.2, 0.3, -0.5),
        ];
        let kinds = ["Identity", "QuarterTurn", "Planar", "Planar", "General"];
        for (r, kind) in rotations.iter().zip(kinds) {
            let origin = IsometryMatrix3::from_parts(t, *r);
            let placement = Placement::new(&origin);
            assert!(format!("{:?}", placement.rotation).starts_with(kind));
            let (got, expected) = (placement.after(&parent), parent * origin);
            assert!(
                (got.rotation.matrix() - expected.rotation.matrix())
                    .abs()
                    .max()
                    < 1e-15
            );
            assert!((got.translation.vector - expected.translation.vector).norm() < 1e-15);
            let u = Vector3::new(0.3, -0.8, 1.7);
            let [back] = placement.rotate_inverse([Vec3::<f64>::splat(&u)]);
            assert!(
                (back.lane(0) - r.matrix().tr_mul(&u)).norm() < 1e-15,
                "{kind}"
            );
            let [forth] = placement.rotate([Vec3::<f64>::splat(&u)]);
            assert!((forth.lane(0) - r.matrix() * u).norm() < 1e-15, "{kind}");
        }
    }

    /// Quarter turns about each axis, both ways, as the rounded angle `pi/2` gives them: taken
    /// as exact turns, whose products match the dense ones to rounding; an angle 1e-9 away
    /// from a quarter turn is not one.
    #[test]
    fn quarter_turns_are_exact_signed_permutations() {
        use std::f64::consts::FRAC_PI_2;
        let parent = IsometryMatrix3::from_parts(
            Translation3::new(-0.4, 0.9, 1.3),
            Rotation3::from_euler_angles(-0.7, 0.5, 1.9),
        );
        let axes = [Vector3::x_axis(), Vector3::y_axis(), Vector3::z_axis()];
        let u = Vector3::new(0.3, -0.8, 1.7);
        let mut turns = Vec::new();
        for axis in axes {
            for angle in [FRAC_PI_2, -FRAC_PI_2] {
                let r = Rotation3::from_axis_angle(&axis, angle);
                // The rounded angle leaves cosines of about 6e-17 where the exact turn has 0.
                assert!(r.matrix().iter().any(|x| x.abs() > 0.0 && x.abs() < 1e-16));
                let origin = IsometryMatrix3::from_parts(Translation3::new(0.1, 0.0, 0.0), r);
                let placement = Placement::new(&origin);
                let PlacementRotation::QuarterTurn(turn) = placement.rotation else {
                    panic!("{axis:?} {angle}: {:?}", placement.rotation);
                };
                turns.push(turn);
                let (got, expected) = (placement.after(&parent), parent * origin);
                let error = (got.rotation.matrix() - expected.rotation.matrix())
                    .abs()
                    .max();
                assert!(error < 1e-15, "{turn:?}: {error:e}");
                let [forth] = placement.rotate([Vec3::<f64>::splat(&u)]);
                assert!((forth.lane(0) - r.matrix() * u).norm() < 1e-15, "{turn:?}");
                let [back] = placement.rotate_inverse([Vec3::<f64>::splat(&u)]);
                assert!(
                    (back.lane(0) - r.matrix().tr_mul(&u)).norm() < 1e-15,
                    "{turn:?}"
                );
                // Exact: the turn moves the entries of u without rounding them.
                for x in forth.lane(0).iter().chain(back.lane(0).iter()) {
                    assert!(u.iter().any(|y| x.abs() == y.abs()), "{turn:?}: {x}");
                }
            }
        }
        for (k, turn) in turns.iter().enumerate() {
            assert!(!turns[k + 1..].contains(turn), "{turns:?}");
        }
        assert_eq!(turns.len(), 6, "{turns:?}");
        // A DH row `RotX(alpha) TransX(a) RotZ(0) TransZ(d)` at `alpha = pi/2` leaves
        // `d cos(alpha)` (2e-17 m) in the translation: taken as the axis it is.
        let dh = Rotation3::from_axis_angle(&Vector3::x_axis(), FRAC_PI_2);
        let d = 0.316;
        let t = dh * Vector3::new(0.0, 0.0, d);
        assert!(t.z.abs() > 0.0 && t.z.abs() < 1e-16, "{t:?}");
        let placement = Placement::new(&IsometryMatrix3::from_parts(Translation3::from(t), dh));
        assert_eq!(
            placement.sparsity,
            PlacementTranslation::Axis { k: 1, d: -d },
            "{t:?}"
        );
        // Two entries of comparable size stay.
        let t = Translation3::new(1e-3, 0.0, -0.3);
        let placement = Placement::new(&IsometryMatrix3::from_parts(t, dh));
        assert_eq!(placement.sparsity, PlacementTranslation::General);
        let near = Rotation3::from_axis_angle(&Vector3::x_axis(), FRAC_PI_2 + 1e-9);
        let placement =
            Placement::new(&IsometryMatrix3::from_parts(Translation3::identity(), near));
        assert!(matches!(
            placement.rotation,
            PlacementRotation::Planar { k: 0, .. }
        ));
    }

    #[test]
    fn shifts_match_the_cross_products() {
        let (w, v) = (Vector3::new(0.3, -0.8, 1.7), Vector3::new(-1.1, 0.4, 0.9));
        let parent = IsometryMatrix3::from_parts(
            Translation3::new(0.3, -1.2, 0.7),
            Rotation3::from_euler_angles(0.4, -1.1, 2.3),
        );
        let translations = [
            Vector3::zeros(),
            Vector3::new(0.2, 0.0, 0.0),
            Vector3::new(0.0, -0.316, 0.0),
            Vector3::new(0.0, 0.0, 0.333),
            Vector3::new(-0.0825, 0.384, 0.0),
        ];
        let kinds = [
            "Zero",
            "Axis { k: 0",
            "Axis { k: 1",
            "Axis { k: 2",
            "General",
        ];
        for (t, kind) in translations.iter().zip(kinds) {
            let origin = IsometryMatrix3::from_parts(Translation3::from(*t), Rotation3::identity());
            let placement = Placement::new(&origin);
            assert!(format!("{:?}", placement.sparsity).starts_with(kind));
            let (wl, vl) = (Vec3::<f64>::splat(&w), Vec3::<f64>::splat(&v));
            assert_eq!(
                placement.shift_motion(&wl, &vl).lane(0),
                v + w.cross(t),
                "{kind}"
            );
            assert_eq!(
                placement.shift_force(&wl, &vl).lane(0),
                w + t.cross(&v),
                "{kind}"
            );
            let (got, expected) = (placement.after(&parent), parent * origin);
            assert!((got.translation.vector - expected.translation.vector).norm() < 1e-15);
        }
    }
}
