//! Mass properties of one rigid link.

use nalgebra::{Matrix3, Vector3};

/// Mass, centre of mass and rotational inertia of a rigid link, in the link's own frame.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Inertial {
    /// Mass (kg).
    pub mass: f64,
    /// Centre of mass in the link frame (m).
    pub center_of_mass: Vector3<f64>,
    /// Inertia tensor about the centre of mass, axes of the link frame (kg m^2).
    pub inertia: Matrix3<f64>,
}

/// A link of the chain: the rigid body moved by one joint (or the fixed base).
#[derive(Clone, Debug, PartialEq)]
pub struct Link {
    /// Name (the URDF link name, or a generated one for DH robots).
    pub name: String,
    /// Mass properties, where the robot description gives them.
    pub inertial: Option<Inertial>,
}

/// A link's mass properties in the form the dynamics algorithms rotate into world axes at
/// every configuration, computed once per robot. With `l_1 <= l_2 <= l_3` the principal moments
/// of `I_c` and `e_k` its principal axes,
/// `I_c = l_1 1 + sum_{k = 2, 3} a_k a_k^T` with `a_k = sqrt(l_k - l_1) e_k`,
/// so that `R I_c R^T = l_1 1 + sum_k (R a_k)(R a_k)^T` needs two rotated vectors instead of
/// two 3 x 3 matrix products. A link without mass properties is massless here.
#[derive(Clone, Copy, Debug, PartialEq)]
pub(crate) struct MassDistribution {
    /// Mass (kg).
    pub mass: f64,
    /// Centre of mass in the link frame (m).
    pub center_of_mass: Vector3<f64>,
    /// The smallest principal moment `l_1` (kg m^2).
    pub least_moment: f64,
    /// `a_2` and `a_3` (sqrt(kg) m), in the link frame.
    pub axes: [Vector3<f64>; 2],
    /// The rotational inertia `I_c` about the centre of mass, link axes (kg m^2), for the
    /// recursions that work in link coordinates.
    pub inertia: Matrix3<f64>,
}

impl MassDistribution {
    /// The form of `inertial`, or of a massless link.
    pub(crate) fn new(inertial: Option<&Inertial>) -> MassDistribution {
        let Some(inertial) = inertial else {
            return MassDistribution {
                mass: 0.0,
                center_of_mass: Vector3::zeros(),
                least_moment: 0.0,
                axes: [Vector3::zeros(); 2],
                inertia: Matrix3::zeros(),
            };
        };
        let eigen = inertial.inertia.symmetric_eigen();
        let mut order = [0, 1, 2];
        order.sort_by(|&a, &b| eigen.eigenvalues[a].total_cmp(&eigen.eigenvalues[b]));
        let least = eigen.eigenvalues[order[0]];
        let axis = |k: usize| {
            let l = eigen.eigenvalues[order[k]];
            eigen.eigenvectors.column(order[k]) * (l - least).max(0.0).sqrt()
        };
        MassDistribution {
            mass: inertial.mass,
            center_of_mass: inertial.center_of_mass,
            least_moment: least,
            axes: [axis(1), axis(2)],
            inertia: inertial.inertia,
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn recomposed(d: &MassDistribution) -> Matrix3<f64> {
        Matrix3::from_diagonal_element(d.least_moment)
            + d.axes
                .iter()
                .map(|a| a * a.transpose())
                .sum::<Matrix3<f64>>()
    }

    #[test]
    fn the_principal_form_recomposes_the_inertia_tensor() {
        let tensors = [
            Matrix3::new(0.7, -1e-4, 7e-3, -1e-4, 0.71, 0.02, 7e-3, 0.02, 9e-3),
            Matrix3::from_diagonal(&Vector3::new(0.2, 0.1, 0.15)),
            Matrix3::from_diagonal_element(0.4),
        ];
        for inertia in tensors {
            let inertial = Inertial {
                mass: 2.0,
                center_of_mass: Vector3::new(0.1, -0.2, 0.3),
                inertia,
            };
            let d = MassDistribution::new(Some(&inertial));
            assert_eq!((d.mass, d.center_of_mass), (2.0, inertial.center_of_mass));
            let err = (recomposed(&d) - inertia).abs().max();
            assert!(err < 1e-15 * inertia.abs().max(), "{err:e} for {inertia}");
        }
        let massless = MassDistribution::new(None);
        assert_eq!(
            (massless.mass, recomposed(&massless)),
            (0.0, Matrix3::zeros())
        );
    }
}
