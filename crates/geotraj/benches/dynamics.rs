//! `cargo bench --bench dynamics`: M(q) (returned, and written into a buffer), C(q, qd) qd and
//! the kinetic-energy boundary-value solve (collocation, the default, and shooting) on the Panda
//! of `tests/data/robots/panda.urdf`; before and after them, the core's clock (on x86-64).

use criterion::{criterion_group, criterion_main, Criterion};
use geotraj::dynamics::{coriolis_vector, mass_matrix, mass_matrix_to};
use geotraj::geodesic::{solve_geodesic, BoundaryValueMethod, BoundaryValueOptions};
use geotraj::metric::{
    geodesic_acceleration, geodesic_residual, Metric, DEFAULT_SINGULAR_THRESHOLD,
};
use geotraj::robot::urdf::robot_from_urdf;
use geotraj::JointMatrix;
use std::hint::black_box;

fn panda() -> geotraj::Robot {
    let path = concat!(env!("CARGO_MANIFEST_DIR"), "/tests/data/robots/panda.urdf");
    let text = std::fs::read_to_string(path).expect("tests/data/robots/panda.urdf");
    robot_from_urdf(&text, None, Some("panda_link8")).unwrap()
}

/// 1000 additions, each on the result of the one before: one cycle each on every x86-64 core,
/// so that `1000 / t` (t in ns) is the clock in GHz the other benchmarks ran at. A busy
/// machine's clock can move between runs and within them; figures in cycles compare across
/// them.
#[cfg(target_arch = "x86_64")]
fn dependent_additions(mut x: u64) -> u64 {
    for _ in 0..125 {
        // SAFETY: register arithmetic only.
        unsafe {
            std::arch::asm!(
                "add {0}, 1", "add {0}, 1", "add {0}, 1", "add {0}, 1",
                "add {0}, 1", "add {0}, 1", "add {0}, 1", "add {0}, 1",
                inout(reg) x,
                options(nomem, nostack),
            );
        }
    }
    x
}

/// The clock, as [`dependent_additions`] measures it (`when`: before or after the others).
fn bench_clock(c: &mut Criterion, when: &str) {
    #[cfg(target_arch = "x86_64")]
    c.bench_function(&format!("clock {when}: 1000 dependent additions"), |b| {
        b.iter(|| dependent_additions(black_box(0)))
    });
    #[cfg(not(target_arch = "x86_64"))]
    let _ = (c, when);
}

fn bench_dynamics(c: &mut Criterion) {
    bench_clock(c, "before");
    let robot = panda();
    let q = [0.0, -0.5, 0.0, -2.0, 0.0, 1.5, 0.5];
    let qd = [0.1, -0.2, 0.3, 0.1, -0.1, 0.2, 0.05];
    c.bench_function("panda mass matrix (CRBA)", |b| {
        b.iter(|| mass_matrix(&robot, black_box(&q)).unwrap())
    });
    // The same matrix written into a buffer kept across calls, as a control loop would.
    let mut m = JointMatrix::zeros(robot.dof());
    c.bench_function("panda mass matrix into a buffer (CRBA)", |b| {
        b.iter(|| mass_matrix_to(&robot, black_box(&q), black_box(&mut m)).unwrap())
    });
    c.bench_function("panda C(q, qd) qd (RNEA)", |b| {
        b.iter(|| coriolis_vector(&robot, black_box(&q), &qd).unwrap())
    });
    let kinetic = Metric::kinetic();
    c.bench_function("panda kinetic geodesic acceleration", |b| {
        b.iter(|| {
            geodesic_acceleration(
                &robot,
                &kinetic,
                black_box(&q),
                &qd,
                DEFAULT_SINGULAR_THRESHOLD,
            )
            .unwrap()
        })
    });
    // The collocation solver's hot loop: `M qdd + C qd` by one Newton-Euler pass.
    let qdd = [0.3, 0.1, -0.2, 0.4, 0.1, -0.3, 0.2];
    c.bench_function("panda kinetic geodesic residual", |b| {
        b.iter(|| geodesic_residual(&robot, &kinetic, black_box(&q), &qd, &qdd))
    });
    let q1 = [0.5, -0.2, 0.3, -1.8, 0.2, 1.8, 0.8];
    let options = BoundaryValueOptions::default();
    c.bench_function("panda kinetic boundary-value solve", |b| {
        b.iter(|| solve_geodesic(&robot, &kinetic, black_box(&q), &q1, &options).unwrap())
    });
    // The same solve by shooting (DOPRI5 and Newton), the method before collocation.
    let shooting = BoundaryValueOptions {
        method: BoundaryValueMethod::Shooting,
        ..Default::default()
    };
    c.bench_function("panda kinetic boundary-value solve, shooting", |b| {
        b.iter(|| solve_geodesic(&robot, &kinetic, black_box(&q), &q1, &shooting).unwrap())
    });
    bench_clock(c, "after");
}

criterion_group!(benches, bench_dynamics);
criterion_main!(benches);
