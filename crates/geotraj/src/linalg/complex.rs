//! Complex numbers as pairs of `f64`, for the few complex products the collocation
//! preconditioner needs (the complex eigenvalues of its grid operator).

/// A complex number as `(re, im)`.
pub type Complex = (f64, f64);

/// `a b`.
#[inline]
pub fn complex_mul(a: Complex, b: Complex) -> Complex {
    (a.0 * b.0 - a.1 * b.1, a.0 * b.1 + a.1 * b.0)
}

/// `1 / a`; infinite or NaN for `a = 0`.
#[inline]
pub fn complex_recip(a: Complex) -> Complex {
    let d = a.0 * a.0 + a.1 * a.1;
    (a.0 / d, -a.1 / d)
}

/// `a - b`.
#[inline]
pub fn complex_sub(a: Complex, b: Complex) -> Complex {
    (a.0 - b.0, a.1 - b.1)
}

/// The inverse of the complex `2 x 2` matrix `[[a, b], [c, d]]` (row-major) by its adjugate,
/// `[[d, -b], [-c, a]] / (a d - b c)`; not finite when the matrix is singular.
#[inline]
pub fn complex_inverse_2x2([a, b, c, d]: [Complex; 4]) -> [Complex; 4] {
    let r = complex_recip(complex_sub(complex_mul(a, d), complex_mul(b, c)));
    let neg = |z: Complex| (-z.0, -z.1);
    [
        complex_mul(d, r),
        complex_mul(neg(b), r),
        complex_mul(neg(c), r),
        complex_mul(a, r),
    ]
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn products_and_reciprocals_follow_the_definitions() {
        let (a, b) = ((1.5, -2.0), (0.25, 3.0));
        assert_eq!(complex_mul(a, b), (1.5 * 0.25 + 6.0, 4.5 - 0.5));
        let r = complex_mul(a, complex_recip(a));
        assert!((r.0 - 1.0).abs() < 1e-15 && r.1.abs() < 1e-15);
        assert!(!complex_recip((0.0, 0.0)).0.is_finite());
        assert_eq!(complex_sub(a, b), (1.25, -5.0));
        // M M^-1 = I for a complex matrix, and a singular one is not finite.
        let m = [(1.0, 2.0), (0.5, -1.0), (-3.0, 0.25), (2.0, 1.0)];
        let inv = complex_inverse_2x2(m);
        for (i, j) in [(0, 0), (0, 1), (1, 0), (1, 1)] {
            let x = complex_mul(m[2 * i], inv[j]);
            let y = complex_mul(m[2 * i + 1], inv[2 + j]);
            let expected = if i == j { 1.0 } else { 0.0 };
            assert!((x.0 + y.0 - expected).abs() < 1e-15 && (x.1 + y.1).abs() < 1e-15);
        }
        let singular = complex_inverse_2x2([(1.0, 0.0), (2.0, 0.0), (2.0, 0.0), (4.0, 0.0)]);
        assert!(!singular[0].0.is_finite());
    }
}
