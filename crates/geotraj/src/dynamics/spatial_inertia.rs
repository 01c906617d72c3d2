//! The spatial inertia of a rigid body (Featherstone 2008, §2.12, eq. 2.63) in the fixed
//! Plücker frame of [`super::spatial`], stored by its ten parameters: about the reference point
//! `O` ([`SpatialInertia`], whose parameters add) or about the centre of mass ([`RigidBody`],
//! with which the recursions apply it most cheaply).

use super::spatial::{Force, Motion};
use crate::linalg::lanes::{Lanes, Vec3};
use crate::robot::{Inertial, MassDistribution};
use nalgebra::{IsometryMatrix3, Matrix3, Vector3};
use std::ops::{Add, AddAssign};

/// The 6 x 6 spatial inertia about the reference point `O` (eq. 2.63 with `c` the centre of
/// mass relative to `O`):
/// `I = [I_c + m c~ c~^T, m c~; m c~^T, m 1]`, stored as `m`, the first moment `h = m c` and the
/// rotational inertia about `O`, `I_O = I_c - m c~ c~` (parallel-axis theorem), all world axes.
///
/// Inertias of bodies expressed in the same frame add parameter by parameter, which is what
/// makes the composite inertias of the CRBA (§6.2) a running sum here.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct SpatialInertia {
    /// Mass `m` (kg).
    pub mass: f64,
    /// First moment of mass `h = m c` about `O` (kg m).
    pub first_moment: Vector3<f64>,
    /// Rotational inertia about `O`, world axes (kg m^2).
    pub rotational: Matrix3<f64>,
}

impl SpatialInertia {
    /// The inertia of nothing.
    pub fn zero() -> SpatialInertia {
        SpatialInertia {
            mass: 0.0,
            first_moment: Vector3::zeros(),
            rotational: Matrix3::zeros(),
        }
    }

    /// The inertia of a link whose frame has world pose `pose`, about the reference point
    /// `reference` (world coordinates): the link's centre of mass `c = pose * c_link - reference`
    /// and its central inertia `I_c = R I_link R^T` rotated into world axes.
    pub fn of_link(
        inertial: &Inertial,
        pose: &IsometryMatrix3<f64>,
        reference: &Vector3<f64>,
    ) -> SpatialInertia {
        let r = pose.rotation.matrix();
        let c = r * inertial.center_of_mass + pose.translation.vector - reference;
        let central = r * inertial.inertia * r.transpose();
        let m = inertial.mass;
        // -c~ c~ = |c|^2 1 - c c^T.
        let parallel = Matrix3::from_diagonal_element(c.norm_squared()) - c * c.transpose();
        SpatialInertia {
            mass: m,
            first_moment: c * m,
            rotational: central + parallel * m,
        }
    }

    /// `I v`: the momentum of the body moving with `v = [w; v_O]`:
    /// `[I_O w + h x v_O; m v_O - h x w]`.
    #[inline]
    pub fn apply(&self, v: &Motion) -> Force {
        let h = &self.first_moment;
        Force {
            moment: self.rotational * v.angular + h.cross(&v.linear),
            force: v.linear * self.mass - h.cross(&v.angular),
        }
    }
}

impl Add for SpatialInertia {
    type Output = SpatialInertia;
    #[inline]
    fn add(self, o: SpatialInertia) -> SpatialInertia {
        SpatialInertia {
            mass: self.mass + o.mass,
            first_moment: self.first_moment + o.first_moment,
            rotational: self.rotational + o.rotational,
        }
    }
}

impl AddAssign for SpatialInertia {
    #[inline]
    fn add_assign(&mut self, o: SpatialInertia) {
        *self = *self + o;
    }
}

/// A rigid body at one configuration by the ten parameters of its spatial inertia taken about
/// its centre of mass: the mass `m`, the centre of mass `c` relative to the reference point `O`
/// and the rotational inertia `I_c` about `c`, world axes. The spatial inertia about `O` is
/// [`RigidBody::spatial_inertia`]; applied through `c` instead (Newton and Euler's equations,
/// §2.13), it costs fewer operations than the 6 x 6 product.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct RigidBody {
    /// Mass `m` (kg).
    pub mass: f64,
    /// Centre of mass `c` relative to `O`, world axes (m).
    pub center_of_mass: Vector3<f64>,
    /// Rotational inertia `I_c` about the centre of mass, world axes (kg m^2).
    pub central: Matrix3<f64>,
}

impl RigidBody {
    /// A massless body.
    pub fn zero() -> RigidBody {
        RigidBody {
            mass: 0.0,
            center_of_mass: Vector3::zeros(),
            central: Matrix3::zeros(),
        }
    }

    /// The body of a link whose frame has world pose `pose = (R, p)`, about the reference point
    /// `reference`, from the form the robot keeps ([`MassDistribution`]):
    /// `c = R c_link + p - reference` and
    /// `I_c = R I_link R^T = l_1 1 + sum_k (R a_k)(R a_k)^T` (symmetric: six entries).
    #[inline]
    pub(crate) fn of_mass_distribution(
        body: &MassDistribution,
        pose: &IsometryMatrix3<f64>,
        reference: &Vector3<f64>,
    ) -> RigidBody {
        let r = pose.rotation.matrix();
        let c = r * body.center_of_mass + (pose.translation.vector - reference);
        let (a, b) = (r * body.axes[0], r * body.axes[1]);
        let l = body.least_moment;
        let entry = |j: usize, k: usize| a[j] * a[k] + b[j] * b[k];
        let (xx, yy, zz) = (entry(0, 0) + l, entry(1, 1) + l, entry(2, 2) + l);
        let (xy, xz, yz) = (entry(0, 1), entry(0, 2), entry(1, 2));
        RigidBody {
            mass: body.mass,
            center_of_mass: c,
            central: Matrix3::new(xx, xy, xz, xy, yy, yz, xz, yz, zz),
        }
    }

    /// The spatial inertia about `O` (eq. 2.63): `h = m c` and, by the parallel-axis theorem,
    /// `I_O = I_c + m (|c|^2 1 - c c^T)`.
    #[inline]
    pub fn spatial_inertia(&self) -> SpatialInertia {
        let c = &self.center_of_mass;
        let h = c * self.mass;
        let hc = h.dot(c);
        // Symmetric: six entries.
        let entry = |j: usize, k: usize| self.central[(j, k)] - h[j] * c[k];
        let (xx, yy, zz) = (entry(0, 0) + hc, entry(1, 1) + hc, entry(2, 2) + hc);
        let (xy, xz, yz) = (entry(0, 1), entry(0, 2), entry(1, 2));
        SpatialInertia {
            mass: self.mass,
            first_moment: h,
            rotational: Matrix3::new(xx, xy, xz, xy, yy, yz, xz, yz, zz),
        }
    }

    /// `I v`, the momentum of the body moving with `v = [w; v_O]`: the linear momentum
    /// `p = m v_c` with the centre of mass's velocity `v_c = v_O + w x c`, and the angular
    /// momentum about `O`, `I_c w + c x p`.
    #[inline]
    pub fn apply(&self, v: &Motion) -> Force {
        let c = &self.center_of_mass;
        let force = (v.linear + v.angular.cross(c)) * self.mass;
        Force {
            moment: self.central * v.angular + c.cross(&force),
            force,
        }
    }

    /// The net force `f = I a + v x* I v` that gives the body the velocity `v = [w; v_O]` and the
    /// spatial acceleration `a = [w'; a_O]` (the rigid-body equation of motion, §2.13), by
    /// Newton's and Euler's equations about the centre of mass: its acceleration is
    /// `a_c = a_O + w' x c + w x v_c` (`v_c = v_O + w x c`), the resultant `F = m a_c`, and the
    /// moment about `O` is `I_c w' + w x (I_c w) + c x F`.
    #[inline]
    pub fn net_force(&self, v: &Motion, a: &Motion) -> Force {
        let [w, v_o, w_dot, a_o] =
            [v.angular, v.linear, a.angular, a.linear].map(|u| Vec3::splat(&u));
        let (moment, force): (Vec3<f64>, _) = net_force_in_lanes(
            self.mass,
            &self.center_of_mass,
            &self.central,
            (w, v_o),
            (w_dot, a_o),
        );
        Force {
            moment: moment.lane(0),
            force: force.lane(0),
        }
    }
}

/// [`RigidBody::net_force`] of a body of mass `m`, centre of mass `c` and central inertia
/// `I_c` (all constant) for one motion or two in lanes ([`Lanes`]): from `v = [w; v_O]` and
/// `a = [w'; a_O]`, `a_c = a_O + w' x c + w x (v_O + w x c)`, `F = m a_c` and the moment
/// `I_c w' + w x (I_c w) + c x F`; returns `(moment, F)`.
#[inline(always)]
pub(crate) fn net_force_in_lanes<L: Lanes>(
    m: f64,
    c: &Vector3<f64>,
    central: &Matrix3<f64>,
    (w, v_o): (Vec3<L>, Vec3<L>),
    (w_dot, a_o): (Vec3<L>, Vec3<L>),
) -> (Vec3<L>, Vec3<L>) {
    let v_c = v_o + w.cross_constant(c);
    let force = (a_o + w_dot.cross_constant(c) + w.cross(&v_c)).scaled(m);
    let moment = w_dot.transformed(central)
        + w.cross(&w.transformed(central))
        + Vec3::constant_cross(c, &force);
    (moment, force)
}

#[cfg(test)]
mod tests {
    use super::*;
    use nalgebra::{Rotation3, Translation3};

    #[test]
    fn momentum_of_a_point_mass_is_m_v_and_r_x_m_v() {
        // A 2 kg point mass at world (1, 2, 3) on a body spinning about z through O at 0.5 rad/s
        // while O's body point moves at (0.1, 0, 0): p = m (v_O + w x c), L_O = c x p.
        let inertial = Inertial {
            mass: 2.0,
            center_of_mass: Vector3::new(0.0, 0.0, 1.0),
            inertia: Matrix3::zeros(),
        };
        let pose = IsometryMatrix3::from_parts(
            Translation3::new(1.0, 2.0, 2.0),
            Rotation3::from_euler_angles(0.0, 0.0, 0.7),
        );
        let i = SpatialInertia::of_link(&inertial, &pose, &Vector3::zeros());
        let v = Motion {
            angular: Vector3::new(0.0, 0.0, 0.5),
            linear: Vector3::new(0.1, 0.0, 0.0),
        };
        let c = Vector3::new(1.0, 2.0, 3.0);
        let p = (v.linear + v.angular.cross(&c)) * 2.0;
        let f = i.apply(&v);
        assert!((f.force - p).norm() < 1e-14, "{:?} vs {p:?}", f.force);
        assert!((f.moment - c.cross(&p)).norm() < 1e-14);
    }

    fn link() -> (Inertial, IsometryMatrix3<f64>, Vector3<f64>) {
        let inertial = Inertial {
            mass: 1.7,
            center_of_mass: Vector3::new(0.02, -0.15, 0.3),
            inertia: Matrix3::new(0.03, 0.002, -0.004, 0.002, 0.05, 0.001, -0.004, 0.001, 0.02),
        };
        let pose = IsometryMatrix3::from_parts(
            Translation3::new(0.4, -0.2, 1.1),
            Rotation3::from_euler_angles(0.3, -1.2, 2.0),
        );
        (inertial, pose, Vector3::new(0.1, 0.2, -0.3))
    }

    #[test]
    fn a_rigid_body_from_the_principal_form_has_the_spatial_inertia_of_its_link() {
        let (inertial, pose, reference) = link();
        let body = RigidBody::of_mass_distribution(
            &MassDistribution::new(Some(&inertial)),
            &pose,
            &reference,
        );
        let expected = SpatialInertia::of_link(&inertial, &pose, &reference);
        let got = body.spatial_inertia();
        assert!((got.mass - expected.mass).abs() < 1e-15);
        assert!((got.first_moment - expected.first_moment).norm() < 1e-15);
        let err = (got.rotational - expected.rotational).abs().max();
        assert!(err < 1e-14 * expected.rotational.abs().max(), "{err:e}");
        // The principal form reproduces R I_link R^T to rounding, exactly symmetric.
        let r = pose.rotation.matrix();
        let central = r * inertial.inertia * r.transpose();
        let err = (body.central - central).abs().max();
        assert!(err < 1e-14 * central.abs().max(), "{err:e}");
        assert_eq!(body.central, body.central.transpose());
    }

    #[test]
    fn a_rigid_body_applies_its_spatial_inertia() {
        let (inertial, pose, reference) = link();
        let body = RigidBody::of_mass_distribution(
            &MassDistribution::new(Some(&inertial)),
            &pose,
            &reference,
        );
        let inertia = body.spatial_inertia();
        let v = Motion {
            angular: Vector3::new(0.3, -0.5, 0.2),
            linear: Vector3::new(1.1, 0.4, -0.7),
        };
        let a = Motion {
            angular: Vector3::new(-0.2, 0.9, 0.1),
            linear: Vector3::new(0.5, -0.3, 9.8),
        };
        let close = |f: Force, g: Force| (f.moment - g.moment).norm() + (f.force - g.force).norm();
        assert!(close(body.apply(&v), inertia.apply(&v)) < 1e-14);
        let expected = inertia.apply(&a) + v.cross_force(&inertia.apply(&v));
        assert!(close(body.net_force(&v, &a), expected) < 1e-13);
    }
}
