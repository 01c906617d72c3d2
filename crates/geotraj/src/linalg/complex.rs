//! Complex numbers for the few complex products the collocation preconditioner needs (the
//! complex eigenvalues of its grid operator): nalgebra's (`num-complex`'s) `Complex<f64>`, and
//! the inverse of a complex `2 x 2` matrix.

/// A complex number.
pub type Complex = nalgebra::Complex<f64>;

/// `re + 0 i`.
#[inline]
pub fn real(re: f64) -> Complex {
    Complex::new(re, 0.0)
}

/// True when both parts are finite.
#[inline]
pub fn is_finite(z: Complex) -> bool {
    z.re.is_finite() && z.im.is_finite()
}

/// The inverse of the complex `2 x 2` matrix `[[a, b], [c, d]]` (row-major) by its adjugate,
/// `[[d, -b], [-c, a]] / (a d - b c)`; not finite when the matrix is singular.
#[inline]
pub fn complex_inverse_2x2([a, b, c, d]: [Complex; 4]) -> [Complex; 4] {
    let r = (a * d - b * c).inv();
    [d * r, -b * r, -c * r, a * r]
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn products_and_reciprocals_follow_the_definitions() {
        let (a, b) = (Complex::new(1.5, -2.0), Complex::new(0.25, 3.0));
        assert_eq!(a * b, Complex::new(1.5 * 0.25 + 6.0, 4.5 - 0.5));
        let r = a * a.inv();
        assert!((r.re - 1.0).abs() < 1e-15 && r.im.abs() < 1e-15);
        assert!(!Complex::new(0.0, 0.0).inv().re.is_finite());
        assert_eq!(a - b, Complex::new(1.25, -5.0));
        // M M^-1 = I for a complex matrix, and a singular one is not finite.
        let m =
            [(1.0, 2.0), (0.5, -1.0), (-3.0, 0.25), (2.0, 1.0)].map(|(x, y)| Complex::new(x, y));
        let inv = complex_inverse_2x2(m);
        for (i, j) in [(0, 0), (0, 1), (1, 0), (1, 1)] {
            let z = m[2 * i] * inv[j] + m[2 * i + 1] * inv[2 + j];
            let expected = if i == j { 1.0 } else { 0.0 };
            assert!((z.re - expected).abs() < 1e-15 && z.im.abs() < 1e-15);
        }
        let singular = complex_inverse_2x2([1.0, 2.0, 2.0, 4.0].map(real));
        assert!(!is_finite(singular[0]));
    }
}
