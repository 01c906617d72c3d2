//! Polynomial interpolation on the Chebyshev-Lobatto points of `s in [0, 1]`: the nodes, the
//! differentiation matrices, barycentric evaluation, the last Chebyshev coefficients and
//! Clenshaw-Curtis quadrature. The spectral machinery of [`super::preconditioned_iteration`].
//!
//! With `x_j = cos(j pi / N)` and `s_j = (1 - x_j) / 2`, `j = 0..N` (ascending in `s`), a
//! function sampled at the nodes is represented by its degree-`N` interpolant. For the analytic
//! functions a geodesic is made of, the interpolant converges geometrically in `N`
//! (Trefethen, *Spectral Methods in MATLAB*, SIAM 2000, ch. 6; *Approximation Theory and
//! Approximation Practice*, SIAM 2013, ch. 8).

use crate::linalg::complex::{real, Complex};
use crate::linalg::instruction_set::{fastest, runs_avx};
use crate::linalg::real_eigen::{
    complex_pair_of_block, quasi_triangular_eigenvector, MAX_EIGENVECTOR_CONDITION,
};
use crate::linalg::{EigenBlock, JointVector};
use std::f64::consts::PI;
use std::sync::OnceLock;

/// The highest degree [`ChebyshevGrid::cached`] holds.
pub const MAX_CACHED_DEGREE: usize = 128;

/// The Chebyshev-Lobatto grid of degree `N` on `[0, 1]` with its operators.
#[derive(Clone, Debug)]
pub struct ChebyshevGrid {
    degree: usize,
    nodes: Vec<f64>,
    /// `d/ds` at the nodes, row-major `(N + 1) x (N + 1)`.
    first: Vec<f64>,
    /// `d^2/ds^2` at the nodes, row-major `(N + 1) x (N + 1)`.
    second: Vec<f64>,
    /// The inverse of the interior block `second[1..N, 1..N]`, row-major `(N - 1) x (N - 1)`:
    /// the discrete Green's operator of `u'' = f` with `u(0) = u(1) = 0`.
    interior_inverse: Vec<f64>,
    /// Clenshaw-Curtis weights on `[0, 1]`.
    weights: Vec<f64>,
    /// `w_j cos(j k pi / N)` for `k = N - 1` and `k = N`, `w_0 = w_N = 1/2`, else 1: the rows
    /// of the discrete cosine transform that give the last two coefficients, row-major
    /// `2 x (N + 1)`.
    tail_rows: Vec<f64>,
    /// The first-derivative operator of the interior problem, block-diagonalized by its
    /// eigenvectors.
    drift: Option<DriftOperator>,
}

/// `a b` for row-major `m x m` matrices.
fn product(a: &[f64], b: &[f64], m: usize) -> Vec<f64> {
    let mut c = vec![0.0; m * m];
    for i in 0..m {
        for k in 0..m {
            let aik = a[i * m + k];
            for j in 0..m {
                c[i * m + j] += aik * b[k * m + j];
            }
        }
    }
    c
}

/// The interior problem `X (D^2)^T - A X D^T = G` (one column of `X` per interior node, `A`
/// a matrix acting on the joints) reduced to `X - A X S^T = G E^T` with `E = (D^2)_int^{-1}`
/// and `S = E D_int`, and `S^T` brought to real block-diagonal form `V Lambda V^{-1}` (its
/// eigenvectors, real and imaginary parts side by side for a complex pair). With `Y = X V`
/// it reads `Y - A Y Lambda = G E^T V`, whose columns decouple: `(I - lambda A) y_k = r_k`
/// for a real eigenvalue, and `(I - lambda A) z = r_k + i r_{k+1}` with `z = y_k + i y_{k+1}`
/// for a pair `Lambda_b = [[a, b], [-b, a]]`, `lambda = a + i b`.
///
/// The eigenvectors come from the real Schur form `S^T = U T U^T` (Golub and Van Loan,
/// *Matrix Computations*, 4th ed., §7.5, §7.6.1: back substitution in `T - lambda I`). They
/// are well conditioned (the real `V` stored here, unit columns: 2-norm condition 5.6 at
/// degree 10, 9.8 at 20, 35 at 128; an operator whose `V` has a 1-norm condition above
/// [`MAX_EIGENVECTOR_CONDITION`] is refused), so nothing is lost against the Bartels-Stewart
/// sweep on `T` (§7.6.3) that this replaces, and the sweep's coupling sums between columns (a
/// third of the solve) are gone.
#[derive(Clone, Debug)]
pub struct DriftOperator {
    /// `V^T E`, row-major: the columns of `G E^T V` are `apply(vt_e, G)`.
    pub(crate) vt_e: Vec<f64>,
    /// `V^{-T}`, row-major: `X = Y V^{-1}` is `apply(v_inv_t, Y)`.
    pub(crate) v_inv_t: Vec<f64>,
    /// The diagonal blocks of `Lambda`, in order.
    pub(crate) blocks: Vec<EigenBlock>,
}

impl DriftOperator {
    /// From the row-major interior blocks `e = (D^2)_int^{-1}` and `d = D_int` (`m x m`);
    /// `None` when the Schur iteration does not converge, an eigenvalue is repeated, a
    /// 2 x 2 block's eigenvalues are (nearly) real, or `V` cannot be inverted.
    fn new(e: &[f64], d: &[f64], m: usize) -> Option<DriftOperator> {
        use nalgebra::DMatrix;
        let e = DMatrix::from_row_slice(m, m, e);
        let d = DMatrix::from_row_slice(m, m, d);
        let st = (&e * &d).transpose();
        let scale = st.amax();
        let (u, t) = nalgebra::linalg::Schur::try_new(st.clone(), 1e-15 * scale, 10_000)?.unpack();
        let mut spans = Vec::new();
        let mut k = 0;
        while k < m {
            let size = if k + 1 < m && t[(k + 1, k)].abs() > 1e-14 * scale {
                2
            } else {
                1
            };
            spans.push((k, size));
            k += size;
        }
        let mut v = DMatrix::zeros(m, m);
        let mut blocks = Vec::with_capacity(spans.len());
        for (index, &(k, size)) in spans.iter().enumerate() {
            let (lambda, p) = if size == 1 {
                (real(t[(k, k)]), [real(1.0), real(0.0)])
            } else {
                complex_pair_of_block(t[(k, k)], t[(k, k + 1)], t[(k + 1, k)], t[(k + 1, k + 1)])?
            };
            let x = quasi_triangular_eigenvector(|i, j| t[(i, j)], m, &spans, index, lambda, p)?;
            // The eigenvector of S^T is U x, scaled to unit length.
            let column: Vec<Complex> = (0..m)
                .map(|i| {
                    x.iter().enumerate().fold(real(0.0), |acc, (j, xj)| {
                        Complex::new(acc.re + u[(i, j)] * xj.re, acc.im + u[(i, j)] * xj.im)
                    })
                })
                .collect();
            let norm = column
                .iter()
                .map(|z| z.re * z.re + z.im * z.im)
                .sum::<f64>()
                .sqrt();
            for (i, z) in column.iter().enumerate() {
                v[(i, k)] = z.re / norm;
                if size == 2 {
                    v[(i, k + 1)] = z.im / norm;
                }
            }
            blocks.push(if size == 1 {
                EigenBlock::Real {
                    k,
                    lambda: lambda.re,
                }
            } else {
                EigenBlock::Pair { k, lambda }
            });
        }
        let v_inv = v.clone().try_inverse()?;
        // A (nearly) repeated eigenvalue shows as an ill-conditioned V.
        let one_norm = |a: &DMatrix<f64>| {
            (0..m)
                .map(|j| a.column(j).iter().map(|x| x.abs()).sum::<f64>())
                .fold(0.0, f64::max)
        };
        if one_norm(&v) * one_norm(&v_inv) > MAX_EIGENVECTOR_CONDITION {
            return None;
        }
        let row_major = |a: &DMatrix<f64>| -> Vec<f64> {
            (0..m)
                .flat_map(|i| (0..m).map(move |j| a[(i, j)]))
                .collect()
        };
        let op = DriftOperator {
            vt_e: row_major(&(v.transpose() * &e)),
            v_inv_t: row_major(&v_inv.transpose()),
            blocks,
        };
        op.vt_e
            .iter()
            .chain(&op.v_inv_t)
            .all(|x| x.is_finite())
            .then_some(op)
    }
}

impl ChebyshevGrid {
    /// The grid of degree `degree` (`N + 1 = degree + 1` nodes); `None` for a degree below 2
    /// (no interior node) or when the interior block cannot be inverted.
    pub fn new(degree: usize) -> Option<ChebyshevGrid> {
        if degree < 2 {
            return None;
        }
        let n = degree;
        let m = n + 1;
        let angle = |j: usize| PI * j as f64 / n as f64;
        // s_j = (1 - cos(j pi / N)) / 2 = sin^2(j pi / 2N), accurate near both ends.
        let nodes: Vec<f64> = (0..m)
            .map(|j| {
                let h = (0.5 * angle(j)).sin();
                h * h
            })
            .collect();
        // Trefethen's cheb (Spectral Methods in MATLAB, p. 53): for x,
        // D_ij = (c_i / c_j) (-1)^(i+j) / (x_i - x_j), c_0 = c_N = 2, c_i = 1 otherwise,
        // with x_i - x_j = 2 sin((i + j) pi / 2N) sin((j - i) pi / 2N) for accuracy, and the
        // diagonal by the negative sum (exact derivative of constants). d/ds = -2 d/dx.
        let c = |i: usize| if i == 0 || i == n { 2.0 } else { 1.0 };
        let mut first = vec![0.0; m * m];
        for i in 0..m {
            let mut sum = 0.0;
            for j in 0..m {
                if i != j {
                    let dx = 2.0 * (0.5 * angle(i + j)).sin() * (0.5 * (angle(j) - angle(i))).sin();
                    let sign = if (i + j) % 2 == 0 { 1.0 } else { -1.0 };
                    let d = -2.0 * sign * c(i) / (c(j) * dx);
                    first[i * m + j] = d;
                    sum += d;
                }
            }
            first[i * m + i] = -sum;
        }
        let second = product(&first, &first, m);
        let interior: Vec<f64> = (1..n)
            .flat_map(|i| (1..n).map(move |j| (i, j)))
            .map(|(i, j)| second[i * m + j])
            .collect();
        let interior_inverse = invert(&interior, n - 1)?;
        let row = |k: usize| -> Vec<f64> {
            (0..m)
                .map(|j| {
                    let w = if j == 0 || j == n { 0.5 } else { 1.0 };
                    // cos(j k pi / N) with the angle reduced exactly to [0, 2N).
                    w * (PI * ((j * k) % (2 * n)) as f64 / n as f64).cos()
                })
                .collect()
        };
        let interior_first: Vec<f64> = (1..n)
            .flat_map(|i| (1..n).map(move |j| (i, j)))
            .map(|(i, j)| first[i * m + j])
            .collect();
        let drift = DriftOperator::new(&interior_inverse, &interior_first, n - 1);
        Some(ChebyshevGrid {
            drift,
            tail_rows: [row(n - 1), row(n)].concat(),
            degree,
            nodes,
            first,
            second,
            interior_inverse,
            weights: clenshaw_curtis(n),
        })
    }

    /// The grid of `degree`, built once per process and shared (the grids are pure functions
    /// of the degree; building one costs `O(N^3)`). `None` as for [`ChebyshevGrid::new`] or
    /// above `MAX_CACHED_DEGREE` (128).
    pub fn cached(degree: usize) -> Option<&'static ChebyshevGrid> {
        static GRIDS: [OnceLock<Option<ChebyshevGrid>>; MAX_CACHED_DEGREE + 1] =
            [const { OnceLock::new() }; MAX_CACHED_DEGREE + 1];
        GRIDS
            .get(degree)?
            .get_or_init(|| ChebyshevGrid::new(degree))
            .as_ref()
    }

    /// The interior problem's first-derivative operator in eigen form, if it was computed.
    pub fn drift(&self) -> Option<&DriftOperator> {
        self.drift.as_ref()
    }

    /// The degree `N`.
    pub fn degree(&self) -> usize {
        self.degree
    }

    /// The nodes `s_0 = 0 < s_1 < ... < s_N = 1`.
    pub fn nodes(&self) -> &[f64] {
        &self.nodes
    }

    /// Clenshaw-Curtis quadrature weights on `[0, 1]` at the nodes (exact for degree `N`).
    pub fn weights(&self) -> &[f64] {
        &self.weights
    }

    /// The first-derivative matrix `D` at the nodes, row-major `(N + 1) x (N + 1)`: row `i` gives
    /// the derivative at node `i` of the interpolant through the node values.
    pub fn first_derivative_matrix(&self) -> &[f64] {
        &self.first
    }

    /// The second-derivative matrix `D^2` at the nodes, row-major `(N + 1) x (N + 1)`.
    pub fn second_derivative_matrix(&self) -> &[f64] {
        &self.second
    }

    /// The first derivative at every node of the interpolant through `values`.
    pub fn differentiate(&self, values: &[JointVector], out: &mut [JointVector]) {
        apply(&self.first, values, out);
    }

    /// The second derivative at every node of the interpolant through `values`.
    pub fn second_derivative(&self, values: &[JointVector], out: &mut [JointVector]) {
        apply(&self.second, values, out);
    }

    /// The second derivative at the interior nodes only (`out[1..N]`; the ends of `out` are
    /// left as they are), as [`ChebyshevGrid::second_derivative`].
    ///
    /// # Panics
    /// If `values` or `out` does not hold one vector per node.
    pub fn second_derivative_inside(&self, values: &[JointVector], out: &mut [JointVector]) {
        let m = self.degree + 1;
        assert!(
            values.len() == m && out.len() == m,
            "second_derivative_inside: {} values and {} outputs for {m} nodes",
            values.len(),
            out.len()
        );
        apply(
            &self.second[m..self.degree * m],
            values,
            &mut out[1..self.degree],
        );
    }

    /// The correction `u` at the interior nodes with `u'' = f` at the interior nodes and
    /// `u(0) = u(1) = 0`; `f` and `out` hold the `N - 1` interior values.
    pub fn solve_interior(&self, f: &[JointVector], out: &mut [JointVector]) {
        apply(&self.interior_inverse, f, out);
    }

    /// The interpolant through `values` (one per node) at `s`, by the barycentric formula of
    /// the second kind with weights `(-1)^j delta_j`, `delta_0 = delta_N = 1/2`
    /// (Berrut and Trefethen, SIAM Review 46, 2004, eq. 5.2; stable for any `s`).
    pub fn interpolate(&self, values: &[JointVector], s: f64) -> JointVector {
        fastest!(self.interpolate_kernel(values, s))
    }

    /// [`ChebyshevGrid::interpolate`], compiled into each copy of
    /// [`crate::linalg::instruction_set`]'s kernels.
    #[inline(always)]
    fn interpolate_kernel(&self, values: &[JointVector], s: f64) -> JointVector {
        let n = values[0].len();
        let mut num = JointVector::zeros(n);
        let mut den = 0.0;
        for (j, (&sj, v)) in self.nodes.iter().zip(values).enumerate() {
            let d = s - sj;
            if d == 0.0 {
                return *v;
            }
            let mut w = if j % 2 == 0 { 1.0 } else { -1.0 };
            if j == 0 || j == self.degree {
                w *= 0.5;
            }
            let t = w / d;
            den += t;
            num.accumulate(t, v);
        }
        num.scaled(1.0 / den)
    }

    /// The barycentric weights `w_j(s)` with `p(s) = sum_j w_j(s) p_j` for the interpolant
    /// through node values `p_j` (the formula of [`ChebyshevGrid::interpolate`]); `out` holds
    /// one weight per node.
    pub fn interpolation_weights(&self, s: f64, out: &mut [f64]) {
        let mut den = 0.0;
        for (j, (&sj, o)) in self.nodes.iter().zip(out.iter_mut()).enumerate() {
            let d = s - sj;
            if d == 0.0 {
                out.iter_mut().for_each(|x| *x = 0.0);
                out[j] = 1.0;
                return;
            }
            let mut w = if j % 2 == 0 { 1.0 } else { -1.0 };
            if j == 0 || j == self.degree {
                w *= 0.5;
            }
            *o = w / d;
            den += *o;
        }
        out.iter_mut().for_each(|x| *x /= den);
    }

    /// `max_i (|a_{N-1,i}| + |a_{N,i}|)`: the size of the last two Chebyshev coefficients of
    /// the interpolant through `values`, over the components. For a resolved function it
    /// bounds the interpolation error (the coefficients decay geometrically).
    pub fn tail(&self, values: &[JointVector]) -> f64 {
        fastest!(self.tail_kernel(values))
    }

    /// [`ChebyshevGrid::tail`], compiled into each copy of [`crate::linalg::instruction_set`]'s
    /// kernels.
    #[inline(always)]
    fn tail_kernel(&self, values: &[JointVector]) -> f64 {
        let n = self.degree as f64;
        let mut last = [JointVector::zeros(values[0].len()); 2];
        apply(&self.tail_rows, values, &mut last);
        // a_{N-1} = (2 / N) sum'' ..., a_N = (1 / N) sum'' ...
        JointVector::from_fn(values[0].len(), |i| {
            (2.0 * last[0][i]).abs() / n + last[1][i].abs() / n
        })
        .max_abs()
    }
}

/// `out_i = sum_j a_ij values_j` with `a` row-major `out.len() x values.len()`: a small
/// matrix product, four or two rows at a time (each `values_j` loaded once for them) in lanes
/// of 4, 8 or 12 as the vectors' length needs. Four rows where their sums fit in the
/// registers: lanes of 4, and lanes of 8 with AVX (eight 256-bit registers; with SSE2 they
/// would be sixteen of 128 bits, all there are, and spill). Each sum runs over `j` in order, so the blocking does not change the
/// bits.
pub(crate) fn apply(a: &[f64], values: &[JointVector], out: &mut [JointVector]) {
    let len = values.first().map_or(0, |v| v.len());
    if len > 4 && len <= 8 && runs_avx() {
        return fastest!(apply_lanes::<8, true>(a, values, out));
    }
    fastest!(match len {
        0..=4 => apply_lanes::<4, true>(a, values, out),
        5..=8 => apply_lanes::<8, false>(a, values, out),
        _ => apply_lanes::<{ crate::linalg::MAX_JOINTS }, false>(a, values, out),
    })
}

#[inline(always)]
fn apply_lanes<const W: usize, const FOUR_ROWS: bool>(
    a: &[f64],
    values: &[JointVector],
    out: &mut [JointVector],
) {
    let cols = values.len();
    debug_assert_eq!(a.len(), out.len() * cols, "apply: a row of `a` per output");
    if cols == 0 {
        return;
    }
    let len = values[0].len();
    // Four rows at a time while there are four (with `FOUR_ROWS`), then two and one.
    let blocked = if FOUR_ROWS { out.len() / 4 * 4 } else { 0 };
    let (a4, a_rest) = a.split_at(blocked * cols);
    let (out4, out_rest) = out.split_at_mut(blocked);
    for (r, o) in a4.chunks_exact(4 * cols).zip(out4.chunks_exact_mut(4)) {
        let (r0, r) = r.split_at(cols);
        let (r1, r) = r.split_at(cols);
        let (r2, r3) = r.split_at(cols);
        let mut acc = [[0.0; W]; 4];
        for ((((x0, x1), x2), x3), v) in r0.iter().zip(r1).zip(r2).zip(r3).zip(values) {
            let v = v.lanes();
            for l in 0..W {
                acc[0][l] += x0 * v[l];
                acc[1][l] += x1 * v[l];
                acc[2][l] += x2 * v[l];
                acc[3][l] += x3 * v[l];
            }
        }
        for (o, acc) in o.iter_mut().zip(&acc) {
            *o = JointVector::from_lanes(len, acc);
        }
    }
    let mut rows = a_rest.chunks_exact(cols).zip(out_rest.iter_mut());
    loop {
        let Some((r0, o0)) = rows.next() else { return };
        let mut acc0 = [0.0; W];
        match rows.next() {
            Some((r1, o1)) => {
                let mut acc1 = [0.0; W];
                for ((x0, x1), v) in r0.iter().zip(r1).zip(values) {
                    let v = v.lanes();
                    for l in 0..W {
                        acc0[l] += x0 * v[l];
                        acc1[l] += x1 * v[l];
                    }
                }
                *o0 = JointVector::from_lanes(len, &acc0);
                *o1 = JointVector::from_lanes(len, &acc1);
            }
            None => {
                for (x0, v) in r0.iter().zip(values) {
                    let v = v.lanes();
                    for l in 0..W {
                        acc0[l] += x0 * v[l];
                    }
                }
                *o0 = JointVector::from_lanes(len, &acc0);
                return;
            }
        }
    }
}

/// Clenshaw-Curtis weights for the Lobatto points, scaled to `[0, 1]` (Trefethen,
/// *Spectral Methods in MATLAB*, clencurt, p. 128).
fn clenshaw_curtis(n: usize) -> Vec<f64> {
    let m = n + 1;
    let mut w = vec![0.0; m];
    let theta = |j: usize| PI * j as f64 / n as f64;
    let inner = 1..n;
    let mut v = vec![1.0; n.saturating_sub(1)];
    if n % 2 == 0 {
        let end = 1.0 / (n * n - 1) as f64;
        w[0] = end;
        w[n] = end;
        for k in 1..n / 2 {
            for (j, vj) in inner.clone().zip(v.iter_mut()) {
                *vj -= 2.0 * (2.0 * k as f64 * theta(j)).cos() / (4 * k * k - 1) as f64;
            }
        }
        for (j, vj) in inner.clone().zip(v.iter_mut()) {
            *vj -= (n as f64 * theta(j)).cos() / (n * n - 1) as f64;
        }
    } else {
        let end = 1.0 / (n * n) as f64;
        w[0] = end;
        w[n] = end;
        for k in 1..=(n - 1) / 2 {
            for (j, vj) in inner.clone().zip(v.iter_mut()) {
                *vj -= 2.0 * (2.0 * k as f64 * theta(j)).cos() / (4 * k * k - 1) as f64;
            }
        }
    }
    for (j, vj) in inner.zip(&v) {
        w[j] = 2.0 * vj / n as f64;
    }
    // From [-1, 1] to [0, 1].
    w.iter().map(|x| 0.5 * x).collect()
}

/// The inverse of the `m x m` row-major matrix `a` by Gauss-Jordan elimination with partial
/// pivoting; `None` when a pivot vanishes.
fn invert(a: &[f64], m: usize) -> Option<Vec<f64>> {
    let w = 2 * m;
    let mut aug = vec![0.0; m * w];
    for i in 0..m {
        aug[i * w..i * w + m].copy_from_slice(&a[i * m..(i + 1) * m]);
        aug[i * w + m + i] = 1.0;
    }
    for c in 0..m {
        let p = (c..m).max_by(|&i, &j| aug[i * w + c].abs().total_cmp(&aug[j * w + c].abs()))?;
        if aug[p * w + c] == 0.0 || !aug[p * w + c].is_finite() {
            return None;
        }
        if p != c {
            for k in 0..w {
                aug.swap(c * w + k, p * w + k);
            }
        }
        let pivot = aug[c * w + c];
        for k in 0..w {
            aug[c * w + k] /= pivot;
        }
        for r in 0..m {
            let f = aug[r * w + c];
            if r != c && f != 0.0 {
                for k in 0..w {
                    aug[r * w + k] -= f * aug[c * w + k];
                }
            }
        }
    }
    Some(
        (0..m)
            .flat_map(|i| aug[i * w + m..(i + 1) * w].to_vec())
            .collect(),
    )
}

#[cfg(test)]
mod tests {
    use super::*;

    /// The row-major interior block `[1..N, 1..N]` of an `(N + 1) x (N + 1)` matrix.
    fn interior(a: &[f64], n: usize) -> Vec<f64> {
        (1..n)
            .flat_map(|i| (1..n).map(move |j| a[i * (n + 1) + j]))
            .collect()
    }

    #[test]
    fn every_degree_has_a_drift_operator_that_block_diagonalizes_its_operator() {
        for degree in 2..=MAX_CACHED_DEGREE {
            let grid = ChebyshevGrid::cached(degree).unwrap();
            let op = grid
                .drift()
                .unwrap_or_else(|| panic!("degree {degree}: no drift operator"));
            let m = degree - 1;
            // The stored factors give V^T = (V^T E) (D^2)_int and V^{-1} = (V^{-T})^T;
            // V^{-1} S^T V must be the block-diagonal Lambda, S^T = D_int^T E^T.
            let vt = product(&op.vt_e, &interior(&grid.second, degree), m);
            let transpose =
                |a: &[f64]| -> Vec<f64> { (0..m * m).map(|x| a[(x % m) * m + x / m]).collect() };
            let s = product(&grid.interior_inverse, &interior(&grid.first, degree), m);
            let lambda = product(
                &product(&transpose(&op.v_inv_t), &transpose(&s), m),
                &transpose(&vt),
                m,
            );
            let mut expected = vec![0.0; m * m];
            let mut covered = 0;
            for block in &op.blocks {
                match *block {
                    EigenBlock::Real { k, lambda } => {
                        assert_eq!(k, covered);
                        expected[k * m + k] = lambda;
                        covered += 1;
                    }
                    EigenBlock::Pair {
                        k,
                        lambda: Complex { re: a, im: b },
                    } => {
                        assert_eq!(k, covered);
                        assert!(b > 0.0, "degree {degree}: pair {k} is real");
                        expected[k * m + k] = a;
                        expected[k * m + k + 1] = b;
                        expected[(k + 1) * m + k] = -b;
                        expected[(k + 1) * m + k + 1] = a;
                        covered += 2;
                    }
                }
            }
            assert_eq!(covered, m, "degree {degree}");
            // Relative to the spectral radius (the largest |lambda|, about 1 / (2 pi)).
            let scale = expected.iter().fold(0.0_f64, |x, y| x.max(y.abs()));
            for (i, (got, want)) in lambda.iter().zip(&expected).enumerate() {
                assert!(
                    (got - want).abs() < 1e-12 * scale,
                    "degree {degree}, entry ({}, {}): {got} against {want}",
                    i / m,
                    i % m
                );
            }
        }
    }

    #[test]
    fn an_operator_with_a_repeated_eigenvalue_is_refused() {
        // S = E D with a Jordan block (eigenvalue 0.5 twice, one eigenvector) and with a
        // multiple of the identity (eigenvectors fine, but the back substitution meets the
        // same eigenvalue): neither gives a drift operator.
        let identity = [1.0, 0.0, 0.0, 0.0, 1.0, 0.0, 0.0, 0.0, 1.0];
        let jordan = [0.5, 1.0, 0.0, 0.0, 0.5, 0.0, 0.0, 0.0, 0.2];
        assert!(DriftOperator::new(&identity, &jordan, 3).is_none());
        let scaled = [0.5, 0.0, 0.0, 0.0, 0.5, 0.0, 0.0, 0.0, 0.5];
        assert!(DriftOperator::new(&identity, &scaled, 3).is_none());
        // Distinct eigenvalues are accepted.
        let distinct = [0.5, 1.0, 0.0, 0.0, 0.3, 0.0, 0.0, 0.0, 0.2];
        assert!(DriftOperator::new(&identity, &distinct, 3).is_some());
    }

    fn sampled(grid: &ChebyshevGrid, f: impl Fn(f64) -> f64) -> Vec<JointVector> {
        grid.nodes()
            .iter()
            .map(|&s| JointVector::from_fn(1, |_| f(s)))
            .collect()
    }

    #[test]
    fn derivatives_of_an_analytic_function_converge_spectrally() {
        // f = exp(sin(3 s)): f' and f'' in closed form.
        let f = |s: f64| (3.0 * s).sin().exp();
        let df = |s: f64| 3.0 * (3.0 * s).cos() * f(s);
        let ddf = |s: f64| {
            let c = (3.0 * s).cos();
            9.0 * (c * c - (3.0 * s).sin()) * f(s)
        };
        let grid = ChebyshevGrid::new(32).unwrap();
        let values = sampled(&grid, f);
        let mut d1 = values.clone();
        let mut d2 = values.clone();
        grid.differentiate(&values, &mut d1);
        grid.second_derivative(&values, &mut d2);
        for (k, &s) in grid.nodes().iter().enumerate() {
            assert!((d1[k][0] - df(s)).abs() < 1e-10, "f' at {s}");
            assert!((d2[k][0] - ddf(s)).abs() < 1e-8, "f'' at {s}");
        }
        // The interior rows alone are the same rows, and leave the ends untouched.
        let mut inside = vec![JointVector::from_fn(1, |_| 7.0); values.len()];
        grid.second_derivative_inside(&values, &mut inside);
        assert_eq!(&inside[1..32], &d2[1..32]);
        assert!(inside[0][0] == 7.0 && inside[32][0] == 7.0);
        for s in [0.013, 0.37, 0.5, 0.91] {
            assert!((grid.interpolate(&values, s)[0] - f(s)).abs() < 1e-13);
        }
        assert!(grid.tail(&values) < 1e-12);
        let coarse = ChebyshevGrid::new(8).unwrap();
        assert!(coarse.tail(&sampled(&coarse, f)) > 1e-6);
    }

    #[test]
    fn interior_solve_inverts_the_second_derivative_with_zero_ends() {
        // u = sin(pi s) s^2 vanishes at both ends; u'' in closed form.
        let u = |s: f64| (PI * s).sin() * s * s;
        let upp = |s: f64| (2.0 - PI * PI * s * s) * (PI * s).sin() + 4.0 * PI * s * (PI * s).cos();
        let grid = ChebyshevGrid::new(24).unwrap();
        let interior = &grid.nodes()[1..grid.degree()];
        let f: Vec<JointVector> = interior
            .iter()
            .map(|&s| JointVector::from_fn(1, |_| upp(s)))
            .collect();
        let mut out = f.clone();
        grid.solve_interior(&f, &mut out);
        for (k, &s) in interior.iter().enumerate() {
            assert!((out[k][0] - u(s)).abs() < 1e-12, "u at {s}");
        }
    }

    #[test]
    fn clenshaw_curtis_integrates_polynomials_and_smooth_functions() {
        for n in [2, 3, 8, 9, 20] {
            let grid = ChebyshevGrid::new(n).unwrap();
            let w = grid.weights();
            assert!((w.iter().sum::<f64>() - 1.0).abs() < 1e-14, "N = {n}");
            let cubic: f64 = w.iter().zip(grid.nodes()).map(|(w, s)| w * s * s * s).sum();
            if n >= 3 {
                assert!((cubic - 0.25).abs() < 1e-14, "N = {n}");
            }
        }
        let grid = ChebyshevGrid::new(20).unwrap();
        let exp: f64 = grid
            .weights()
            .iter()
            .zip(grid.nodes())
            .map(|(w, s)| w * s.exp())
            .sum();
        assert!((exp - (1f64.exp() - 1.0)).abs() < 1e-14);
    }

    #[test]
    fn apply_is_the_matrix_product_for_every_length_and_row_count() {
        for len in 1..=crate::linalg::MAX_JOINTS {
            // Row counts with every remainder after blocks of four.
            for (rows, cols) in [(1, 1), (2, 3), (4, 2), (5, 4), (6, 3), (7, 7), (21, 21)] {
                let a: Vec<f64> = (0..rows * cols).map(|k| (k as f64 * 0.37).sin()).collect();
                let values: Vec<JointVector> = (0..cols)
                    .map(|j| JointVector::from_fn(len, |i| ((i * 5 + j) as f64).cos()))
                    .collect();
                let mut out = vec![JointVector::zeros(len); rows];
                apply(&a, &values, &mut out);
                for (r, o) in out.iter().enumerate() {
                    for i in 0..len {
                        // The same sum in the same order, from +0: the same bits.
                        let expected =
                            (0..cols).fold(0.0, |s, j| s + a[r * cols + j] * values[j][i]);
                        assert_eq!(
                            o[i].to_bits(),
                            expected.to_bits(),
                            "len {len}, {rows}x{cols}"
                        );
                    }
                }
            }
        }
    }

    #[test]
    fn degree_below_two_is_refused() {
        assert!(ChebyshevGrid::new(1).is_none());
        assert!(ChebyshevGrid::new(0).is_none());
    }
}
