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
    }
}
