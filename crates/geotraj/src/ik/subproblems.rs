//! Paden-Kahan subproblems: closed-form rotations about known axes, the building blocks of the
//! analytic inverse kinematics (Murray, Li and Sastry, *A Mathematical Introduction to Robotic
//! Manipulation*, 1994, section 3.2.2; Paden 1986).
//!
//! Every function takes unit axis directions and returns angles for the right-handed rotation
//! `rot(w, theta)` about them; none allocates. Degenerate inputs (a vector on the axis) give a
//! well-defined angle (0 from `atan2(0, 0)`) that the caller flags as a singularity.

pub(crate) use crate::kinematics::Line;
use nalgebra::Vector3;

/// An angle with its cosine and sine, so that a rotation by it costs no trigonometry.
#[derive(Clone, Copy, Debug, PartialEq)]
pub(crate) struct Angle {
    /// The angle (rad).
    pub value: f64,
    /// `cos(value)`.
    pub cos: f64,
    /// `sin(value)`.
    pub sin: f64,
}

impl Angle {
    /// `value` and its cosine and sine.
    #[inline]
    pub fn new(value: f64) -> Angle {
        let (sin, cos) = value.sin_cos();
        Angle { value, cos, sin }
    }

    /// `atan2(y, x)`, with cosine and sine from `(x, y)` (angle 0 for `(0, 0)`).
    #[inline]
    pub fn atan2(y: f64, x: f64) -> Angle {
        let r = (x * x + y * y).sqrt();
        if r > 0.0 {
            Angle {
                value: y.atan2(x),
                cos: x / r,
                sin: y / r,
            }
        } else {
            Angle::new(0.0)
        }
    }

    /// `-self`.
    #[inline]
    pub fn neg(self) -> Angle {
        Angle {
            value: -self.value,
            cos: self.cos,
            sin: -self.sin,
        }
    }
}

/// `rot(w, a) v` by Rodrigues' formula, `w` a unit vector.
#[inline]
pub(crate) fn rotate_by(w: &Vector3<f64>, a: Angle, v: &Vector3<f64>) -> Vector3<f64> {
    v * a.cos + w.cross(v) * a.sin + w * (w.dot(v) * (1.0 - a.cos))
}

/// The point `p` rotated by `a` about `line`.
#[inline]
pub(crate) fn rotate_point_by(line: &Line, a: Angle, p: &Vector3<f64>) -> Vector3<f64> {
    line.point + rotate_by(&line.direction, a, &(p - line.point))
}

/// The component of `v` perpendicular to the unit vector `w`.
#[inline]
pub(crate) fn perpendicular(w: &Vector3<f64>, v: &Vector3<f64>) -> Vector3<f64> {
    v - w * w.dot(v)
}

/// Subproblem 1: the angle `theta` with `rot(w, theta) u = v` for vectors `u`, `v` at equal
/// angles to `w`: `theta = atan2(w . (u' x v'), u' . v')` with `u'`, `v'` the parts of `u`, `v`
/// perpendicular to `w`. When they are not at equal angles it is the rotation that best aligns
/// them; when `u'` or `v'` vanishes every angle fits and 0 is returned.
#[inline]
pub(crate) fn rotation_angle(w: &Vector3<f64>, u: &Vector3<f64>, v: &Vector3<f64>) -> Angle {
    let (up, vp) = (perpendicular(w, u), perpendicular(w, v));
    Angle::atan2(w.dot(&up.cross(&vp)), up.dot(&vp))
}

/// Subproblem 1 for points: rotation about `line` taking point `p` to point `q`.
#[inline]
pub(crate) fn point_rotation_angle(line: &Line, p: &Vector3<f64>, q: &Vector3<f64>) -> Angle {
    rotation_angle(&line.direction, &(p - line.point), &(q - line.point))
}

/// The solutions of `a cos(theta) + b sin(theta) = k`: `theta = phi +- half` with
/// `phi = atan2(b, a)` and `half = acos(k / r)`, `r = hypot(a, b)`.
#[derive(Clone, Copy, Debug, PartialEq)]
pub(crate) struct HarmonicSolution {
    /// `atan2(b, a)`.
    pub phi: f64,
    /// `hypot(a, b)`: the amplitude.
    pub amplitude: f64,
    /// `|k| - r`: positive when there is no solution.
    pub excess: f64,
    /// `acos(clamp(k / r, -1, 1))` (0 when `r = 0`).
    pub half: f64,
}

/// Solves `a cos(theta) + b sin(theta) = k`.
pub(crate) fn harmonic_equation(a: f64, b: f64, k: f64) -> HarmonicSolution {
    let amplitude = a.hypot(b);
    let ratio = if amplitude > 0.0 { k / amplitude } else { 0.0 };
    HarmonicSolution {
        phi: b.atan2(a),
        amplitude,
        excess: k.abs() - amplitude,
        half: ratio.clamp(-1.0, 1.0).acos(),
    }
}

/// Subproblem 2 for two intersecting axes through the origin: the pairs `(theta_a, theta_b)`
/// with `rot(w_a, theta_a) rot(w_b, theta_b) p = q` (`|p| = |q|`, `w_a` not parallel to `w_b`).
///
/// The intermediate vector `z = rot(w_b, theta_b) p = rot(w_a, -theta_a) q` satisfies
/// `w_a . z = w_a . q` and `w_b . z = w_b . p`, so
/// `z = alpha w_a + beta w_b +- gamma (w_a x w_b)` with
/// `alpha = (w_a.q - c w_b.p) / (1 - c^2)`, `beta = (w_b.p - c w_a.q) / (1 - c^2)`,
/// `c = w_a . w_b` and `gamma^2 = (|p|^2 - alpha^2 - beta^2 - 2 alpha beta c) / |w_a x w_b|^2`.
#[derive(Clone, Copy, Debug, PartialEq)]
pub(crate) struct TwoAxisSolution {
    /// The two solutions `(theta_a, theta_b)`, for `+gamma` and `-gamma` (equal when
    /// `gamma = 0`).
    pub solutions: [(Angle, Angle); 2],
    /// `gamma^2`, negative when there is no solution (it was clamped to 0 for `solutions`).
    pub gamma_squared: f64,
}

/// Solves subproblem 2 (see [`TwoAxisSolution`]); only the first `count` (1 or 2) solutions are
/// computed, the others are left at 0.
pub(crate) fn two_axis_rotation(
    w_a: &Vector3<f64>,
    w_b: &Vector3<f64>,
    p: &Vector3<f64>,
    q: &Vector3<f64>,
    count: usize,
) -> TwoAxisSolution {
    let c = w_a.dot(w_b);
    let cross = w_a.cross(w_b);
    let s2 = cross.norm_squared();
    let (aq, bp) = (w_a.dot(q), w_b.dot(p));
    let alpha = (aq - c * bp) / s2;
    let beta = (bp - c * aq) / s2;
    let gamma_squared =
        (p.norm_squared() - alpha * alpha - beta * beta - 2.0 * alpha * beta * c) / s2;
    let gamma = gamma_squared.max(0.0).sqrt();
    let solve = |g: f64| {
        let z = w_a * alpha + w_b * beta + cross * g;
        (rotation_angle(w_a, &z, q), rotation_angle(w_b, p, &z))
    };
    let zero = (Angle::new(0.0), Angle::new(0.0));
    TwoAxisSolution {
        solutions: [solve(gamma), if count > 1 { solve(-gamma) } else { zero }],
        gamma_squared,
    }
}

/// Subproblem 3 in the plane perpendicular to the axis: the angles `theta` that put the
/// point `p`, rotated about `line`, at distance `delta_perp` from point `q`, both distances
/// measured perpendicular to the axis. With `u'`, `v'` the perpendicular parts of `p - r`,
/// `q - r` (`r` on the line), the law of cosines gives `theta = theta0 +- beta`,
/// `theta0 = atan2(w . (u' x v'), u' . v')`,
/// `cos(beta) = (|u'|^2 + |v'|^2 - delta_perp^2) / (2 |u'| |v'|)`.
#[derive(Clone, Copy, Debug, PartialEq)]
pub(crate) struct DistanceSolution {
    /// `theta0`.
    pub center: f64,
    /// `beta`, from the cosine clamped to `[-1, 1]`.
    pub half: f64,
    /// `delta_perp - (|u'| + |v'|)`: positive when the target is too far.
    pub beyond_outer: f64,
    /// `||u'| - |v'|| - delta_perp`: positive when the target is too near.
    pub inside_inner: f64,
}

/// Solves subproblem 3 (see [`DistanceSolution`]); `|u'|` and `|v'|` must not vanish.
pub(crate) fn rotation_to_distance(
    line: &Line,
    p: &Vector3<f64>,
    q: &Vector3<f64>,
    delta_perp: f64,
) -> DistanceSolution {
    let w = &line.direction;
    let up = perpendicular(w, &(p - line.point));
    let vp = perpendicular(w, &(q - line.point));
    let (nu, nv) = (up.norm(), vp.norm());
    let cos_beta = (nu * nu + nv * nv - delta_perp * delta_perp) / (2.0 * nu * nv);
    DistanceSolution {
        center: w.dot(&up.cross(&vp)).atan2(up.dot(&vp)),
        half: cos_beta.clamp(-1.0, 1.0).acos(),
        beyond_outer: delta_perp - (nu + nv),
        inside_inner: (nu - nv).abs() - delta_perp,
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use rand::rngs::StdRng;
    use rand::{RngExt, SeedableRng};

    fn random_unit(rng: &mut StdRng) -> Vector3<f64> {
        loop {
            let v = Vector3::new(
                rng.random_range(-1.0..1.0),
                rng.random_range(-1.0..1.0),
                rng.random_range(-1.0..1.0),
            );
            if v.norm() > 0.1 && v.norm() < 1.0 {
                return v.normalize();
            }
        }
    }

    #[test]
    fn rodrigues_matches_nalgebra() {
        let mut rng = StdRng::seed_from_u64(1);
        for _ in 0..100 {
            let w = random_unit(&mut rng);
            let v = random_unit(&mut rng) * 2.0;
            let t = rng.random_range(-4.0..4.0);
            let r = nalgebra::Rotation3::from_axis_angle(&nalgebra::Unit::new_unchecked(w), t);
            assert!((rotate_by(&w, Angle::new(t), &v) - r * v).norm() < 1e-14);
        }
    }

    #[test]
    fn subproblem_1_recovers_the_angle() {
        let mut rng = StdRng::seed_from_u64(2);
        for _ in 0..200 {
            let w = random_unit(&mut rng);
            let u = random_unit(&mut rng);
            let t = rng.random_range(-3.1..3.1);
            let v = rotate_by(&w, Angle::new(t), &u);
            let a = rotation_angle(&w, &u, &v);
            assert!((a.value - t).abs() < 1e-12);
            assert!((a.cos - t.cos()).abs() < 1e-12 && (a.sin - t.sin()).abs() < 1e-12);
        }
    }

    #[test]
    fn subproblem_2_finds_both_solutions() {
        let mut rng = StdRng::seed_from_u64(3);
        for _ in 0..200 {
            let (wa, wb) = (random_unit(&mut rng), random_unit(&mut rng));
            let p = random_unit(&mut rng);
            let (ta, tb) = (rng.random_range(-3.1..3.1), rng.random_range(-3.1..3.1));
            let q = rotate_by(&wa, Angle::new(ta), &rotate_by(&wb, Angle::new(tb), &p));
            let sol = two_axis_rotation(&wa, &wb, &p, &q, 2);
            assert!(sol.gamma_squared > -1e-12);
            let mut found = false;
            for (a, b) in sol.solutions.map(|(a, b)| (a.value, b.value)) {
                let image = rotate_by(&wa, Angle::new(a), &rotate_by(&wb, Angle::new(b), &p));
                assert!((image - q).norm() < 1e-9, "{image} vs {q}");
                found |= (a - ta).abs() < 1e-7 && (b - tb).abs() < 1e-7;
            }
            assert!(found, "({ta}, {tb}) not among {:?}", sol.solutions);
        }
    }

    #[test]
    fn subproblem_3_hits_the_distance() {
        let mut rng = StdRng::seed_from_u64(4);
        for _ in 0..200 {
            let line = Line {
                direction: random_unit(&mut rng),
                point: random_unit(&mut rng),
            };
            let (p, q) = (random_unit(&mut rng) * 1.5, random_unit(&mut rng) * 0.7);
            let t = rng.random_range(-3.1..3.1);
            let d = perpendicular(
                &line.direction,
                &(rotate_point_by(&line, Angle::new(t), &p) - q),
            )
            .norm();
            let sol = rotation_to_distance(&line, &p, &q, d);
            assert!(sol.beyond_outer <= 1e-12 && sol.inside_inner <= 1e-12);
            for theta in [sol.center + sol.half, sol.center - sol.half] {
                let got = perpendicular(
                    &line.direction,
                    &(rotate_point_by(&line, Angle::new(theta), &p) - q),
                );
                assert!((got.norm() - d).abs() < 1e-8);
            }
        }
    }

    #[test]
    fn harmonic_equation_solutions_and_excess() {
        let s = harmonic_equation(3.0, 4.0, 2.5);
        for t in [s.phi + s.half, s.phi - s.half] {
            assert!((3.0 * t.cos() + 4.0 * t.sin() - 2.5).abs() < 1e-14);
        }
        assert!((harmonic_equation(3.0, 4.0, 6.0).excess - 1.0).abs() < 1e-15);
    }
}
