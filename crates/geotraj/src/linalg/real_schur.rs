//! The real Schur form `A = Q T Q^T` of a small joint-space matrix, and solves with the shifted
//! matrices `I - lambda T` (`lambda` real or complex) by block back substitution: the
//! collocation preconditioner's systems `(I - lambda A) z = r`, one per eigenvalue `lambda` of
//! the grid's drift operator, all from one decomposition of `A` (Golub and Van Loan,
//! *Matrix Computations*, 4th ed., §7.4 for the form, §7.6.3 for its use in Sylvester
//! equations).

use super::complex::{complex_inverse_2x2, complex_mul, complex_recip, Complex};
use super::joint_matrix::JointMatrix;
use super::joint_vector::MAX_JOINTS;

/// `A = Q T Q^T` with `Q` orthogonal and `T` upper quasi-triangular: 1 x 1 and 2 x 2 diagonal
/// blocks, zero below them.
#[derive(Clone, Debug)]
pub struct RealSchur {
    n: usize,
    q: JointMatrix,
    t: JointMatrix,
    /// The diagonal blocks of `T` as (first row, size 1 or 2), in order.
    blocks: [(usize, usize); MAX_JOINTS],
    block_count: usize,
}

/// The inverses of the diagonal blocks of `I - lambda T` for one `lambda`, for
/// [`RealSchur::solve_shifted`] and [`RealSchur::solve_shifted_real`].
#[derive(Clone, Copy, Debug)]
pub struct ShiftedBlocks {
    lambda: Complex,
    /// Per block of `T`, its inverse row-major (`[0]` alone for a 1 x 1 block).
    inverse: [[Complex; 4]; MAX_JOINTS],
}

impl RealSchur {
    /// The decomposition of `a`; `None` when the Schur iteration does not converge, the
    /// result is not finite, or `T` is not quasi-triangular (two adjacent non-zero
    /// sub-diagonal entries).
    pub fn new(a: &JointMatrix) -> Option<RealSchur> {
        let n = a.dim();
        let mut t = [[0.0; MAX_JOINTS]; MAX_JOINTS];
        for (i, row) in t.iter_mut().enumerate().take(n) {
            row[..n].copy_from_slice(a.row(i));
        }
        let scale = t[..n]
            .iter()
            .flat_map(|r| r[..n].iter())
            .fold(0.0_f64, |m, x| m.max(x.abs()));
        if !scale.is_finite() {
            return None;
        }
        // `Q^T`, accumulated by rows: `Q <- Q P` is `Q^T <- P Q^T`.
        let mut qt = [[0.0; MAX_JOINTS]; MAX_JOINTS];
        for (i, row) in qt.iter_mut().enumerate().take(n) {
            row[i] = 1.0;
        }
        match n {
            0..=4 => reduce_in_lanes::<4>(&mut t, &mut qt, n)?,
            5..=8 => reduce_in_lanes::<8>(&mut t, &mut qt, n)?,
            _ => reduce_in_lanes::<MAX_JOINTS>(&mut t, &mut qt, n)?,
        }
        let tiny = 1e-14 * scale;
        let t = |i: usize, j: usize| t[i][j];
        let mut blocks = [(0, 0); MAX_JOINTS];
        let mut block_count = 0;
        let mut k = 0;
        while k < n {
            let size = if k + 1 < n && t(k + 1, k).abs() > tiny {
                if k + 2 < n && t(k + 2, k + 1).abs() > tiny {
                    return None;
                }
                2
            } else {
                1
            };
            blocks[block_count] = (k, size);
            block_count += 1;
            k += size;
        }
        let mut tq = JointMatrix::zeros(n);
        for &(start, size) in &blocks[..block_count] {
            for i in start..start + size {
                for j in start..n {
                    tq.set(i, j, t(i, j));
                }
            }
        }
        let q = JointMatrix::from_fn(n, |i, j| qt[j][i]);
        if !q.is_finite() || !tq.is_finite() {
            return None;
        }
        Some(RealSchur {
            n,
            q,
            t: tq,
            blocks,
            block_count,
        })
    }

    /// `Q`, orthogonal.
    pub fn q(&self) -> &JointMatrix {
        &self.q
    }

    /// `T`, upper quasi-triangular.
    pub fn t(&self) -> &JointMatrix {
        &self.t
    }

    /// The diagonal blocks of `T` as (first row, size 1 or 2), in order.
    pub fn blocks(&self) -> &[(usize, usize)] {
        &self.blocks[..self.block_count]
    }

    /// The inverted diagonal blocks of `I - lambda T`; `None` when one is singular (or its
    /// inverse not finite): `1 / lambda` is then an eigenvalue of `A`.
    pub fn shifted(&self, lambda: Complex) -> Option<ShiftedBlocks> {
        let mut inverse = [[(0.0, 0.0); 4]; MAX_JOINTS];
        let entry = |i: usize, j: usize| -> Complex {
            let x = self.t.get(i, j);
            let one = if i == j { 1.0 } else { 0.0 };
            (one - lambda.0 * x, -lambda.1 * x)
        };
        for (inv, &(s, size)) in inverse.iter_mut().zip(&self.blocks[..self.block_count]) {
            if size == 1 {
                inv[0] = complex_recip(entry(s, s));
            } else {
                *inv = complex_inverse_2x2([
                    entry(s, s),
                    entry(s, s + 1),
                    entry(s + 1, s),
                    entry(s + 1, s + 1),
                ]);
            }
            if inv.iter().any(|z| !(z.0.is_finite() && z.1.is_finite())) {
                return None;
            }
        }
        Some(ShiftedBlocks { lambda, inverse })
    }

    /// Solves `(I - lambda T) z = b` in place (`re`, `im`: the parts of `b`, then of `z`;
    /// length `n`) by back substitution over the blocks:
    /// `z_b = (I - lambda T_bb)^{-1} (b_b + lambda sum_{j after b} T_bj z_j)`.
    pub fn solve_shifted(&self, shift: &ShiftedBlocks, re: &mut [f64], im: &mut [f64]) {
        let n = self.n;
        let (lr, li) = shift.lambda;
        for (inv, &(s, size)) in shift.inverse[..self.block_count]
            .iter()
            .zip(&self.blocks[..self.block_count])
            .rev()
        {
            let mut rhs = [(0.0, 0.0); 2];
            for (r, i) in rhs.iter_mut().zip(s..s + size) {
                let row = &self.t.row(i)[s + size..n];
                let (mut sr, mut si) = (0.0, 0.0);
                for ((t, zr), zi) in row.iter().zip(&re[s + size..n]).zip(&im[s + size..n]) {
                    sr += t * zr;
                    si += t * zi;
                }
                // b_i + lambda (sr + i si).
                *r = (re[i] + lr * sr - li * si, im[i] + lr * si + li * sr);
            }
            if size == 1 {
                (re[s], im[s]) = complex_mul(inv[0], rhs[0]);
            } else {
                let add = |x: Complex, y: Complex| (x.0 + y.0, x.1 + y.1);
                let z0 = add(complex_mul(inv[0], rhs[0]), complex_mul(inv[1], rhs[1]));
                let z1 = add(complex_mul(inv[2], rhs[0]), complex_mul(inv[3], rhs[1]));
                (re[s], im[s]) = z0;
                (re[s + 1], im[s + 1]) = z1;
            }
        }
    }

    /// Solves `(I - t T) z = b` in place for a real shift `t` (the blocks of
    /// [`RealSchur::shifted`] at `(t, 0)`).
    pub fn solve_shifted_real(&self, shift: &ShiftedBlocks, b: &mut [f64]) {
        let n = self.n;
        let t = shift.lambda.0;
        for (inv, &(s, size)) in shift.inverse[..self.block_count]
            .iter()
            .zip(&self.blocks[..self.block_count])
            .rev()
        {
            let mut rhs = [0.0; 2];
            for (r, i) in rhs.iter_mut().zip(s..s + size) {
                let row = &self.t.row(i)[s + size..n];
                let sum: f64 = row.iter().zip(&b[s + size..n]).map(|(x, z)| x * z).sum();
                *r = b[i] + t * sum;
            }
            if size == 1 {
                b[s] = inv[0].0 * rhs[0];
            } else {
                b[s] = inv[0].0 * rhs[0] + inv[1].0 * rhs[1];
                b[s + 1] = inv[2].0 * rhs[0] + inv[3].0 * rhs[1];
            }
        }
    }
}

type Square = [[f64; MAX_JOINTS]; MAX_JOINTS];

/// The Householder reflector `P = I - beta v v^T` with `P x = (alpha, 0, ..)`, `v[0] = 1`;
/// `None` when `x` is already of that form.
#[inline(always)]
fn reflector<const K: usize>(x: [f64; K]) -> Option<([f64; K], f64)> {
    let tail: f64 = x[1..].iter().map(|v| v * v).sum();
    if tail == 0.0 {
        return None;
    }
    let norm = (x[0] * x[0] + tail).sqrt();
    let alpha = if x[0] > 0.0 { -norm } else { norm };
    let v0 = x[0] - alpha;
    let mut v = x;
    v[0] = 1.0;
    for vi in &mut v[1..] {
        *vi /= v0;
    }
    let vv = 1.0 + tail / (v0 * v0);
    Some((v, 2.0 / vv))
}

/// `m <- P m` on rows `r..r + v.len()`, over the first `W` columns, for the reflector
/// `P = I - beta v v^T`: `s_j = beta sum_i v_i m_{r+i,j}` for every column at once, in lanes.
/// Where the callers apply `P` from the left to fewer columns, the others are zero in those
/// rows (below `T`'s sub-diagonal, or past `n`), so that they are left as they are, to the bit:
/// their `s_j` is a signed zero and `+0 - (+-0) = +0`.
#[inline(always)]
fn reflect_rows<const W: usize>(m: &mut Square, r: usize, v: &[f64], beta: f64) {
    // As `Iterator::sum` of f64, from -0.
    let mut s = [-0.0; W];
    for (vi, row) in v.iter().zip(&m[r..]) {
        for l in 0..W {
            s[l] += vi * row[l];
        }
    }
    for x in s.iter_mut() {
        *x *= beta;
    }
    for (vi, row) in v.iter().zip(&mut m[r..]) {
        for l in 0..W {
            row[l] -= s[l] * vi;
        }
    }
}

/// `A <- A P` on columns `r..r + v.len()`, rows `rows` (one row at a time).
#[inline(always)]
fn reflect_columns(t: &mut Square, r: usize, v: &[f64], beta: f64, rows: std::ops::Range<usize>) {
    let k = v.len();
    for row in &mut t[rows] {
        let s: f64 = (0..k).map(|i| v[i] * row[r + i]).sum::<f64>() * beta;
        for i in 0..k {
            row[r + i] -= s * v[i];
        }
    }
}

/// A similarity by the reflector `(v, beta)` on rows and columns `r..r + K`: `T <- P T` (all
/// columns, in lanes), `T <- T P` on rows `rows`, and `Q^T <- P Q^T`.
#[inline(always)]
fn reflect<const W: usize, const K: usize>(
    t: &mut Square,
    qt: &mut Square,
    r: usize,
    (v, beta): ([f64; K], f64),
    rows: std::ops::Range<usize>,
) {
    reflect_rows::<W>(t, r, &v, beta);
    reflect_columns(t, r, &v, beta, rows);
    reflect_rows::<W>(qt, r, &v, beta);
}

/// [`hessenberg`] then [`francis_qr`], with the left products in lanes of `W >= n`.
#[inline(always)]
fn reduce_in_lanes<const W: usize>(t: &mut Square, qt: &mut Square, n: usize) -> Option<()> {
    hessenberg::<W>(t, qt, n);
    francis_qr::<W>(t, qt, n)
}

/// Reduces `t` to upper Hessenberg form by Householder similarities, accumulated into `Q^T`
/// (`qt`; Golub and Van Loan, Algorithm 7.4.2).
#[inline(always)]
fn hessenberg<const W: usize>(t: &mut Square, qt: &mut Square, n: usize) {
    for k in 0..n.saturating_sub(2) {
        let len = n - k - 1;
        let mut x = [0.0; MAX_JOINTS];
        for (i, xi) in x.iter_mut().enumerate().take(len) {
            *xi = t[k + 1 + i][k];
        }
        let tail: f64 = x[1..len].iter().map(|v| v * v).sum();
        if tail == 0.0 {
            // Already reduced (or entries whose squares underflow): made exact zeros, which
            // the left products in lanes leave as they are.
            for row in &mut t[k + 2..n] {
                row[k] = 0.0;
            }
            continue;
        }
        let norm = (x[0] * x[0] + tail).sqrt();
        let alpha = if x[0] > 0.0 { -norm } else { norm };
        let v0 = x[0] - alpha;
        let mut v = x;
        v[0] = 1.0;
        for vi in &mut v[1..len] {
            *vi /= v0;
        }
        let beta = 2.0 / (1.0 + tail / (v0 * v0));
        let r = k + 1;
        // Columns before k are zero in rows r.. (below the sub-diagonal).
        reflect_rows::<W>(t, r, &v[..len], beta);
        reflect_columns(t, r, &v[..len], beta, 0..n);
        reflect_rows::<W>(qt, r, &v[..len], beta);
        for row in &mut t[k + 2..n] {
            row[k] = 0.0;
        }
    }
}

/// Drives the Hessenberg `t` to real Schur form by Francis double-shift QR steps with
/// deflation (Golub and Van Loan, Algorithms 7.5.1 and 7.5.2), accumulating into `Q^T` (`qt`). `2 x 2`
/// blocks are left as they converge (with real or complex eigenvalues). `None` after 60
/// steps without a deflation.
#[inline(always)]
fn francis_qr<const W: usize>(t: &mut Square, qt: &mut Square, n: usize) -> Option<()> {
    let mut hi = n;
    let mut steps = 0;
    while hi > 0 {
        let h = hi - 1;
        // The start of the unreduced window ending at h.
        let mut l = h;
        while l > 0 {
            let off = t[l][l - 1].abs();
            if off <= f64::EPSILON * (t[l - 1][l - 1].abs() + t[l][l].abs()) {
                t[l][l - 1] = 0.0;
                break;
            }
            l -= 1;
        }
        if l + 1 >= hi {
            hi = l;
            steps = 0;
            continue;
        }
        if l + 2 == hi {
            hi = l;
            steps = 0;
            continue;
        }
        steps += 1;
        if steps > 60 {
            return None;
        }
        // The double shift: the roots of x^2 - s x + p, the eigenvalues of the trailing
        // 2 x 2 block, or exceptional ones every tenth step.
        let (s, p) = if steps % 10 == 0 {
            let e = t[h][h - 1].abs() + t[h - 1][h - 2].abs();
            (1.5 * e, e * e)
        } else {
            (
                t[h - 1][h - 1] + t[h][h],
                t[h - 1][h - 1] * t[h][h] - t[h - 1][h] * t[h][h - 1],
            )
        };
        let mut x = t[l][l] * t[l][l] + t[l][l + 1] * t[l + 1][l] - s * t[l][l] + p;
        let mut y = t[l + 1][l] * (t[l][l] + t[l + 1][l + 1] - s);
        let mut z = t[l + 1][l] * t[l + 2][l + 1];
        for k in l..h - 1 {
            if let Some(refl) = reflector([x, y, z]) {
                // Columns before max(k - 1, l) are zero in rows k..k + 3.
                reflect::<W, 3>(t, qt, k, refl, 0..(k + 4).min(hi));
            }
            if k > l {
                t[k + 1][k - 1] = 0.0;
                t[k + 2][k - 1] = 0.0;
            }
            x = t[k + 1][k];
            y = t[k + 2][k];
            if k + 3 <= h {
                z = t[k + 3][k];
            }
        }
        if let Some(refl) = reflector([x, y]) {
            reflect::<W, 2>(t, qt, h - 1, refl, 0..hi);
        }
        t[h][h - 2] = 0.0;
    }
    Some(())
}

#[cfg(test)]
mod tests {
    use super::*;

    fn sample(n: usize, seed: f64) -> JointMatrix {
        JointMatrix::from_fn(n, |i, j| {
            ((i * 7 + j * 3) as f64 * seed).sin() + 0.2 * (i as f64 - j as f64)
        })
    }

    #[test]
    fn the_form_reproduces_the_matrix_with_an_orthogonal_q() {
        for n in [1, 2, 5, 7, 12] {
            let (err, orth) = check(&sample(n, 0.7));
            assert!(err < 1e-13 && orth < 1e-14, "n {n}: {err:e} {orth:e}");
        }
    }

    /// `(I - lambda T) z` for complex `z`.
    fn shifted_product(
        t: &JointMatrix,
        lambda: Complex,
        zr: &[f64],
        zi: &[f64],
    ) -> (Vec<f64>, Vec<f64>) {
        let n = t.dim();
        let mut out = (zr.to_vec(), zi.to_vec());
        for i in 0..n {
            let sr: f64 = (0..n).map(|j| t.get(i, j) * zr[j]).sum();
            let si: f64 = (0..n).map(|j| t.get(i, j) * zi[j]).sum();
            out.0[i] -= lambda.0 * sr - lambda.1 * si;
            out.1[i] -= lambda.0 * si + lambda.1 * sr;
        }
        out
    }

    #[test]
    fn shifted_solves_invert_the_shifted_matrix() {
        for n in [1, 3, 7, 12] {
            let s = RealSchur::new(&sample(n, 1.3)).unwrap();
            let zr: Vec<f64> = (0..n).map(|i| (i as f64 * 0.9).cos()).collect();
            let zi: Vec<f64> = (0..n).map(|i| (i as f64 * 0.4).sin() - 0.3).collect();
            for lambda in [(0.37, 0.0), (-0.2, 0.45), (0.05, -1.7)] {
                let (mut re, mut im) = shifted_product(s.t(), lambda, &zr, &zi);
                let shift = s.shifted(lambda).unwrap();
                s.solve_shifted(&shift, &mut re, &mut im);
                for i in 0..n {
                    assert!(
                        (re[i] - zr[i]).abs() + (im[i] - zi[i]).abs() < 1e-12,
                        "n {n}"
                    );
                }
                if lambda.1 == 0.0 {
                    let (mut b, _) = shifted_product(s.t(), lambda, &zr, &vec![0.0; n]);
                    s.solve_shifted_real(&shift, &mut b);
                    for i in 0..n {
                        assert!((b[i] - zr[i]).abs() < 1e-12, "n {n}, real shift");
                    }
                }
            }
        }
    }

    /// `|Q T Q^T - A|_max / |A|_max`, `|Q^T Q - I|_max` and whether `T` is zero below its
    /// blocks.
    fn check(a: &JointMatrix) -> (f64, f64) {
        let n = a.dim();
        let s = RealSchur::new(a).unwrap_or_else(|| panic!("no Schur form of {a:?}"));
        let (q, t) = (s.q(), s.t());
        let (mut err, mut orth) = (0.0_f64, 0.0_f64);
        for i in 0..n {
            for j in 0..n {
                let qtq: f64 = (0..n)
                    .map(|k| {
                        (0..n)
                            .map(|l| q.get(i, k) * t.get(k, l) * q.get(j, l))
                            .sum::<f64>()
                    })
                    .sum();
                err = err.max((qtq - a.get(i, j)).abs());
                let qq: f64 = (0..n).map(|k| q.get(k, i) * q.get(k, j)).sum();
                orth = orth.max((qq - if i == j { 1.0 } else { 0.0 }).abs());
                if i > j + 1 || (i == j + 1 && s.blocks[..s.block_count].iter().all(|b| b.0 != j)) {
                    assert_eq!(t.get(i, j), 0.0, "T[{i}][{j}] outside the blocks of {a:?}");
                }
            }
        }
        (err / a.max_abs().max(f64::MIN_POSITIVE), orth)
    }

    #[test]
    fn seeded_random_matrices_of_every_size_and_kind_decompose() {
        use rand::{RngExt, SeedableRng};
        let mut rng = rand::rngs::StdRng::seed_from_u64(5);
        for case in 0..600 {
            let n = 1 + case % MAX_JOINTS;
            let scale = 10f64.powi(rng.random_range(-6..=6));
            let a = match case % 5 {
                // General.
                0 | 1 => JointMatrix::from_fn(n, |_, _| scale * rng.random_range(-1.0..1.0)),
                // Symmetric: real eigenvalues.
                2 => {
                    let b = JointMatrix::from_fn(n, |_, _| rng.random_range(-1.0..1.0));
                    JointMatrix::from_fn(n, |i, j| scale * (b.get(i, j) + b.get(j, i)))
                }
                // Skew: imaginary pairs.
                3 => {
                    let b = JointMatrix::from_fn(n, |_, _| rng.random_range(-1.0..1.0));
                    JointMatrix::from_fn(n, |i, j| scale * (b.get(i, j) - b.get(j, i)))
                }
                // A Jordan-like block plus a small perturbation: repeated eigenvalues.
                _ => JointMatrix::from_fn(n, |i, j| {
                    let jordan = if i == j {
                        2.0
                    } else if j == i + 1 {
                        1.0
                    } else {
                        0.0
                    };
                    scale * (jordan + 1e-9 * rng.random_range(-1.0..1.0))
                }),
            };
            let (err, orth) = check(&a);
            assert!(err < 1e-13 && orth < 1e-13, "case {case}: {err:e} {orth:e}");
        }
        // The zero matrix and a diagonal one are already in Schur form.
        assert_eq!(check(&JointMatrix::zeros(7)).1, 0.0);
        let d = JointMatrix::from_fn(4, |i, j| if i == j { i as f64 } else { 0.0 });
        assert_eq!(check(&d), (0.0, 0.0));
    }

    #[test]
    fn a_shift_at_an_eigenvalue_is_refused() {
        // A = diag(2, 0.5): I - lambda A is singular at lambda = 1/2.
        let a = JointMatrix::from_fn(2, |i, j| if i == j { [2.0, 0.5][i] } else { 0.0 });
        let s = RealSchur::new(&a).unwrap();
        assert!(s.shifted((0.5, 0.0)).is_none());
        assert!(s.shifted((0.3, 0.1)).is_some());
        let bad = JointMatrix::from_fn(2, |_, _| f64::NAN);
        assert!(RealSchur::new(&bad).is_none());
    }
}
