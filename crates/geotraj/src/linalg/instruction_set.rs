//! The hot kernels compiled twice, and the one the processor can run chosen at run time
//! (function multiversioning, as `memchr` and `simdutf` do it).
//!
//! The crate is built for the target's baseline (x86-64: SSE2), so that it runs on every
//! x86-64 processor, including the AVX-less Atom, Celeron and Pentium parts of many controller
//! PCs. [`fastest!`] runs a kernel in a copy of itself compiled with AVX enabled as well, when
//! the processor has it. The copy uses the three-operand VEX forms of the same scalar and
//! 128-bit instructions, which drops most register copies, and 256-bit vectors where the
//! compiler finds independent lanes (the Chebyshev grid's matrix products). The wrapped
//! kernels are the dynamics (`M`, the Newton-Euler passes), the collocation's grid products,
//! node inverses and frozen solve, and the real Schur form; the Panda's kinetic
//! boundary-value solve and `M` run more than 15 % slower without them (measured side by
//! side, `cargo bench -p geotraj --bench dynamics`), which is why this module exists.
//!
//! **The results are the same to the bit, and keeping them so is an invariant of the crate:
//! never call `f64::mul_add` in a wrapped kernel, and never reorder a sum.** Rust does not
//! contract floating-point expressions and the compiler does not reorder floating-point
//! sums, so both copies round every operation the same way. A test runs each wrapped kernel
//! both ways and compares the bits. Across machines the last bits can still differ through
//! the platform's libm (glibc runs FMA code for `cos`, `sin` and the like where the processor
//! has FMA, and the Chebyshev nodes are cosines).
//!
//! The choice is made by `std::arch::is_x86_feature_detected!`, which caches the CPUID
//! answer: a load and a branch per call. On other targets [`fastest!`] just calls the kernel.

/// `fastest!(expression)`: the expression evaluated by [`run_fastest`], in a closure marked
/// `#[inline(always)]` so that each copy gets its own compilation of it (a closure left to
/// the inliner is compiled once, for the baseline, and merely called from the AVX copy).
///
/// The expression is a closure's body: a `return` or `?` in it leaves the closure, not the
/// function around it, so the wrapped kernels are written as functions of their own
/// (`..._kernel`) where they return early.
macro_rules! fastest {
    ($body:expr) => {
        $crate::linalg::instruction_set::run_fastest(
            #[inline(always)]
            || $body,
        )
    };
}
pub(crate) use fastest;

/// Runs `kernel`, compiled with AVX when the processor has it. Call it through
/// [`fastest!`], which marks the closure `#[inline(always)]`.
///
/// Only what is inlined into `kernel` is compiled with AVX. A function it calls out of line
/// runs as compiled for itself (the baseline, or its own `fastest!`), so the wrapped kernels
/// mark their inner functions `#[inline(always)]` where it counts.
#[inline(always)]
pub(crate) fn run_fastest<R>(kernel: impl FnOnce() -> R) -> R {
    #[cfg(test)]
    if BASELINE_ONLY.with(|b| b.get()) {
        return kernel();
    }
    #[cfg(target_arch = "x86_64")]
    {
        if std::arch::is_x86_feature_detected!("avx") {
            #[cfg(test)]
            AVX_RUNS.with(|n| n.set(n.get() + 1));
            // SAFETY: the processor has AVX (checked just above), the one feature
            // `with_avx` is compiled for.
            return unsafe { with_avx(kernel) };
        }
    }
    kernel()
}

/// Whether [`fastest!`] runs the AVX copies (for a kernel whose best blocking depends on the
/// registers there are: AVX's 16 registers of four lanes hold twice as many values as SSE2's
/// 16 of two).
#[inline(always)]
pub(crate) fn runs_avx() -> bool {
    #[cfg(test)]
    if BASELINE_ONLY.with(|b| b.get()) {
        return false;
    }
    #[cfg(target_arch = "x86_64")]
    {
        std::arch::is_x86_feature_detected!("avx")
    }
    #[cfg(not(target_arch = "x86_64"))]
    {
        false
    }
}

/// `kernel()`, with everything inlined into it compiled for AVX.
///
/// # Safety
/// The processor must have AVX.
#[cfg(target_arch = "x86_64")]
#[target_feature(enable = "avx")]
unsafe fn with_avx<R>(kernel: impl FnOnce() -> R) -> R {
    kernel()
}

#[cfg(test)]
thread_local! {
    /// Set by [`baseline`] on this thread: every kernel takes its baseline copy.
    static BASELINE_ONLY: std::cell::Cell<bool> = const { std::cell::Cell::new(false) };
    /// The kernels run in their AVX copy on this thread.
    #[cfg_attr(not(target_arch = "x86_64"), allow(dead_code))]
    static AVX_RUNS: std::cell::Cell<usize> = const { std::cell::Cell::new(0) };
}

/// `f()` with every kernel it runs on this thread in its baseline copy, for the tests that
/// compare the two copies.
#[cfg(test)]
pub(crate) fn baseline<R>(f: impl FnOnce() -> R) -> R {
    struct Restore(bool);
    impl Drop for Restore {
        fn drop(&mut self) {
            BASELINE_ONLY.with(|b| b.set(self.0));
        }
    }
    let _restore = Restore(BASELINE_ONLY.with(|b| b.replace(true)));
    f()
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::dynamics::link_frames::tests::{chain_of, mixed_chain};
    use crate::dynamics::{
        coriolis_vector, gravity_torques, inverse_dynamics, mass_matrix, mass_matrix_and_coriolis,
        mass_matrix_to,
    };
    use crate::geodesic::collocation::chebyshev::ChebyshevGrid;
    use crate::geodesic::{solve_geodesic, BoundaryValueOptions, Geodesic};
    use crate::linalg::spd_inverse::spd_inverse_in_place;
    use crate::linalg::{JointMatrix, JointVector, RealSchur};
    use crate::metric::{
        geodesic_acceleration, geodesic_residual, geodesic_residual_pair, Metric, MetricTerm,
    };
    use crate::robot::urdf::shared_panda;
    use crate::robot::JointKind;
    use crate::Robot;
    use nalgebra::Vector3;
    use rand::rngs::StdRng;
    use rand::{RngExt, SeedableRng};

    /// The bits of every value, so that `-0.0` and `0.0` (or two NaNs) are told apart.
    fn bits(values: &[f64]) -> Vec<u64> {
        values.iter().map(|x| x.to_bits()).collect()
    }

    fn matrix_bits(m: &JointMatrix) -> Vec<u64> {
        (0..m.dim()).flat_map(|i| bits(m.row(i))).collect()
    }

    /// `f()` in both copies, and the check that the AVX copy ran where the processor has it.
    fn both(name: &str, f: &dyn Fn() -> Vec<u64>) {
        #[cfg(target_arch = "x86_64")]
        let before = AVX_RUNS.with(|n| n.get());
        let fast = f();
        #[cfg(target_arch = "x86_64")]
        if std::arch::is_x86_feature_detected!("avx") {
            assert!(
                AVX_RUNS.with(|n| n.get()) > before,
                "{name}: no AVX copy ran"
            );
        }
        let slow = baseline(f);
        assert_eq!(fast, slow, "{name}");
    }

    /// The Panda, a 3-joint and a 12-joint chain, and a 5-joint chain of revolute and
    /// prismatic joints about and along `z` and other axes: the kernels' 4-, 8- and 12-lane
    /// forms and every branch of the recursions.
    fn robots() -> Vec<Robot> {
        let slanted = Vector3::new(-0.6, 0.2, 0.4);
        let long: Vec<_> = (0..12)
            .map(|i| match i % 3 {
                0 => (JointKind::Revolute, Vector3::z()),
                1 => (JointKind::Revolute, slanted),
                _ => (JointKind::Prismatic, Vector3::new(0.3, -0.5, 0.8)),
            })
            .collect();
        vec![
            shared_panda(),
            mixed_chain(),
            chain_of(&long[..3]),
            chain_of(&long),
        ]
    }

    fn values(rng: &mut StdRng, n: usize, size: f64) -> Vec<f64> {
        (0..n).map(|_| rng.random_range(-size..size)).collect()
    }

    /// Where the processor has AVX, each wrapped kernel runs once in each copy; both must
    /// give the same bits (see the module docs). Elsewhere both calls take the baseline copy
    /// and the test checks nothing more than determinism.
    #[test]
    fn both_copies_of_the_dynamics_give_the_same_bits() {
        let mut rng = StdRng::seed_from_u64(17);
        let g = Vector3::new(0.3, -0.2, -9.81);
        for robot in robots() {
            let n = robot.dof();
            let kinetic = Metric::kinetic();
            let mixed = Metric::pose(1.0).plus(0.1, MetricTerm::Kinetic);
            for trial in 0..30 {
                let [q, qd, qdd, q2] = [0; 4].map(|_| values(&mut rng, n, 2.5));
                let at = format!("{n} joints, trial {trial}");
                both(&format!("M, {at}"), &|| {
                    matrix_bits(&mass_matrix(&robot, &q).unwrap())
                });
                both(&format!("M into a buffer, {at}"), &|| {
                    let mut m = JointMatrix::zeros(n);
                    mass_matrix_to(&robot, &q, &mut m).unwrap();
                    matrix_bits(&m)
                });
                both(&format!("M and C qd, {at}"), &|| {
                    let (m, c) = mass_matrix_and_coriolis(&robot, &q, &qd).unwrap();
                    [matrix_bits(&m), bits(&c)].concat()
                });
                both(&format!("C qd, {at}"), &|| {
                    bits(&coriolis_vector(&robot, &q, &qd).unwrap())
                });
                both(&format!("tau, {at}"), &|| {
                    bits(&inverse_dynamics(&robot, &q, &qd, &qdd, g).unwrap())
                });
                both(&format!("gravity, {at}"), &|| {
                    bits(&gravity_torques(&robot, &q, g).unwrap())
                });
                for (name, metric) in [("kinetic", &kinetic), ("pose + kinetic", &mixed)] {
                    both(&format!("{name} geodesic acceleration, {at}"), &|| {
                        match geodesic_acceleration(&robot, metric, &q, &qd, 1e-12) {
                            Ok(a) => bits(&a),
                            Err(_) => vec![],
                        }
                    });
                    both(&format!("{name} residual, {at}"), &|| {
                        bits(&geodesic_residual(&robot, metric, &q, &qd, &qdd))
                    });
                    both(&format!("{name} residual pair, {at}"), &|| {
                        let r = geodesic_residual_pair(
                            &robot,
                            metric,
                            [&q, &q2],
                            [&qd, &q],
                            [&qdd, &qd],
                        );
                        [bits(&r[0]), bits(&r[1])].concat()
                    });
                }
            }
        }
    }

    #[test]
    fn both_copies_of_the_linear_algebra_give_the_same_bits() {
        let mut rng = StdRng::seed_from_u64(29);
        for n in 1..=crate::MAX_JOINTS {
            for trial in 0..20 {
                let at = format!("n = {n}, trial {trial}");
                let a = JointMatrix::from_fn(n, |_, _| rng.random_range(-1.0..1.0));
                both(&format!("Schur form, {at}"), &|| match RealSchur::new(&a) {
                    Some(s) => [matrix_bits(s.t()), matrix_bits(s.q())].concat(),
                    None => vec![],
                });
                // A A^T + 0.1 I: symmetric positive definite.
                let spd = JointMatrix::from_fn(n, |i, j| {
                    (0..n).map(|k| a.get(i, k) * a.get(j, k)).sum::<f64>()
                        + if i == j { 0.1 } else { 0.0 }
                });
                both(&format!("SPD inverse, {at}"), &|| {
                    let mut m = spd;
                    let rc = spd_inverse_in_place(&mut m).unwrap();
                    [matrix_bits(&m), bits(&[rc])].concat()
                });
            }
        }
        // The Chebyshev grid's products, interpolation and tail, even and odd node counts.
        for degree in [5, 10, 20, 33] {
            let grid = ChebyshevGrid::cached(degree).unwrap();
            for len in [3, 7, 12] {
                let path: Vec<JointVector> = grid
                    .nodes()
                    .iter()
                    .map(|&s| JointVector::from_fn(len, |i| (s * (i + 1) as f64).sin()))
                    .collect();
                let at = format!("degree {degree}, {len} joints");
                both(&format!("derivative, {at}"), &|| {
                    let mut out = path.clone();
                    grid.differentiate(&path, &mut out);
                    out.iter().flat_map(|v| bits(v)).collect()
                });
                both(&format!("interpolation and tail, {at}"), &|| {
                    let mut out = bits(&grid.interpolate(&path, 0.123));
                    out.push(grid.tail(&path).to_bits());
                    out
                });
            }
        }
    }

    /// Whole kinetic solves (the Panda's bench move, a move of the 5-joint chain): their
    /// paths, sampled.
    #[test]
    fn both_copies_of_a_solve_give_the_same_path() {
        let options = BoundaryValueOptions::default();
        let panda = shared_panda();
        let chain = mixed_chain();
        let moves: [(&Robot, Vec<f64>, Vec<f64>); 2] = [
            (
                &panda,
                vec![0.0, -0.5, 0.0, -2.0, 0.0, 1.5, 0.5],
                vec![0.5, -0.2, 0.3, -1.8, 0.2, 1.8, 0.8],
            ),
            (
                &chain,
                vec![0.2, 0.1, -0.4, 0.3, 0.5],
                vec![0.6, -0.2, 0.1, 0.1, -0.3],
            ),
        ];
        let path = |g: &Geodesic| -> Vec<u64> {
            (0..=40)
                .flat_map(|k| {
                    let x = g.path.eval(k as f64 / 40.0);
                    [bits(&x.q), bits(&x.v)].concat()
                })
                .collect()
        };
        // (The pose metric's shooting runs no wrapped kernel: see the module docs.)
        for (robot, q0, q1) in &moves {
            let solve = || solve_geodesic(robot, &Metric::kinetic(), q0, q1, &options).unwrap();
            let n = robot.dof();
            both(&format!("kinetic solve, {n} joints"), &|| {
                let g = solve();
                let mut out = path(&g);
                out.push(g.report.evaluations as u64);
                out
            });
        }
    }
}
