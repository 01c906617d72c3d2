//! The hot kernels compiled twice, and the one the processor can run chosen at run time
//! (function multiversioning, as `memchr` and `simdutf` do it).
//!
//! The crate is built for the target's baseline (x86-64: SSE2), so that it runs on every
//! x86-64 processor, including the AVX-less Atom and Celeron boards of many controller PCs.
//! [`fastest!`] runs a kernel in a copy of itself compiled with AVX enabled as well, when the
//! processor has it (every Intel core since Sandy Bridge, every AMD core since Bulldozer). The
//! copy uses the three-operand VEX forms of the same scalar and 128-bit instructions, which
//! drops most register copies, and 256-bit vectors where the compiler finds independent lanes
//! (the Chebyshev grid's matrix products). Measured on the Panda: `M` 4.47k -> 3.7k
//! instructions, `C qd` 3.30k -> 2.68k, the kinetic boundary-value solve 0.834M -> 0.64M.
//!
//! **The results are the same to the bit.** Neither copy fuses a multiply and an add (Rust
//! does not contract floating-point expressions, and the crate calls no `mul_add`), and the
//! compiler does not reorder floating-point sums, so both copies round every operation the
//! same way. A test runs each wrapped kernel both ways and compares the bits.
//!
//! The choice is made by `std::arch::is_x86_feature_detected!`, which caches the CPUID
//! answer: a load and a branch per call. On other targets [`fastest!`] just calls the kernel.

/// `fastest!(expression)`: the expression evaluated by [`run_fastest`], in a closure marked
/// `#[inline(always)]` so that each copy gets its own compilation of it (a closure left to
/// the inliner is compiled once, for the baseline, and merely called from the AVX copy).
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
/// Only what is inlined into `kernel` is compiled with AVX: the wrapped kernels keep their
/// inner functions `#[inline]` or `#[inline(always)]`.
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
    use crate::dynamics::{coriolis_vector, gravity_torques, inverse_dynamics, mass_matrix};
    use crate::geodesic::{solve_geodesic, BoundaryValueOptions, Geodesic, SolvedBy};
    use crate::metric::{geodesic_residual, geodesic_residual_pair, Metric, MetricTerm};
    use crate::robot::urdf::shared_panda;
    use nalgebra::Vector3;
    use rand::{RngExt, SeedableRng};

    /// The bits of every value, so that `-0.0` and `0.0` (or two NaNs) are told apart.
    fn bits(values: &[f64]) -> Vec<u64> {
        values.iter().map(|x| x.to_bits()).collect()
    }

    /// Where the processor has AVX, each wrapped kernel runs once in each copy; both must
    /// give the same bits (see the module docs). Elsewhere both calls take the baseline copy
    /// and the test checks nothing more than determinism.
    #[test]
    fn both_copies_give_the_same_bits() {
        let robot = shared_panda();
        let kinetic = Metric::kinetic();
        let mixed = Metric::pose(1.0).plus(0.1, MetricTerm::Kinetic);
        let mut rng = rand::rngs::StdRng::seed_from_u64(17);
        let limits: Vec<_> = robot.joints().iter().map(|j| j.limits).collect();
        let mut state = || -> Vec<f64> {
            limits
                .iter()
                .map(|l| rng.random_range(l.lower.max(-2.5)..l.upper.min(2.5)))
                .collect()
        };
        let g = Vector3::new(0.0, 0.0, -9.81);
        for _ in 0..50 {
            let (q, qd, qdd, q2) = (state(), state(), state(), state());
            let both = |f: &dyn Fn() -> Vec<f64>| (bits(&f()), bits(&baseline(f)));
            let checks: [(&str, &dyn Fn() -> Vec<f64>); 6] = [
                ("M", &|| {
                    let m = mass_matrix(&robot, &q).unwrap();
                    (0..m.dim()).flat_map(|i| m.row(i).to_vec()).collect()
                }),
                ("C qd", &|| {
                    coriolis_vector(&robot, &q, &qd).unwrap().to_vec()
                }),
                ("tau", &|| {
                    inverse_dynamics(&robot, &q, &qd, &qdd, g).unwrap().to_vec()
                }),
                ("gravity", &|| {
                    gravity_torques(&robot, &q, g).unwrap().to_vec()
                }),
                ("residual", &|| {
                    geodesic_residual(&robot, &mixed, &q, &qd, &qdd).to_vec()
                }),
                ("pair", &|| {
                    let r =
                        geodesic_residual_pair(&robot, &kinetic, [&q, &q2], [&qd, &q], [&qdd, &qd]);
                    [r[0].to_vec(), r[1].to_vec()].concat()
                }),
            ];
            for (name, f) in checks {
                #[cfg(target_arch = "x86_64")]
                let before = AVX_RUNS.with(|n| n.get());
                let (fast, slow) = both(f);
                assert_eq!(fast, slow, "{name} at q = {q:?}");
                #[cfg(target_arch = "x86_64")]
                if std::arch::is_x86_feature_detected!("avx") {
                    assert!(
                        AVX_RUNS.with(|n| n.get()) > before,
                        "{name}: no AVX copy ran"
                    );
                }
            }
        }
        // A whole kinetic solve (the bench move): its path, sampled.
        let options = BoundaryValueOptions::default();
        let q0 = [0.0, -0.5, 0.0, -2.0, 0.0, 1.5, 0.5];
        let q1 = [0.5, -0.2, 0.3, -1.8, 0.2, 1.8, 0.8];
        let solve = || solve_geodesic(&robot, &kinetic, &q0, &q1, &options).unwrap();
        let (fast, slow) = (solve(), baseline(solve));
        assert!(matches!(fast.report.method, SolvedBy::Collocation { .. }));
        assert_eq!(fast.report.evaluations, slow.report.evaluations);
        let path = |g: &Geodesic| -> Vec<u64> {
            (0..=40)
                .flat_map(|k| {
                    let x = g.path.eval(k as f64 / 40.0);
                    [bits(&x.q), bits(&x.v)].concat()
                })
                .collect()
        };
        assert_eq!(path(&fast), path(&slow));
    }
}
