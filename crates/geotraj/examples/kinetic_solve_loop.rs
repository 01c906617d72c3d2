//! The Panda's kinetic-energy boundary-value solve of `benches/dynamics.rs`, `N` times in one
//! loop (default 500): prints the solve's report and the mean time per solve. Short runs of two
//! checkouts, alternated, compare their speed where criterion's longer runs straddle a busy
//! machine's quick and slow phases; the difference between the times of two counts of `N` is
//! the marginal cost of a solve.
//!
//! `cargo run --release -p geotraj --example kinetic_solve_loop -- 500`

use geotraj::geodesic::{solve_geodesic, BoundaryValueOptions};
use geotraj::metric::Metric;
use geotraj::robot::urdf::robot_from_urdf;
use std::hint::black_box;

fn main() {
    let path = concat!(env!("CARGO_MANIFEST_DIR"), "/tests/data/robots/panda.urdf");
    let text = std::fs::read_to_string(path).expect("tests/data/robots/panda.urdf");
    let robot = robot_from_urdf(&text, None, Some("panda_link8")).expect("the Panda loads");
    let q0 = [0.0, -0.5, 0.0, -2.0, 0.0, 1.5, 0.5];
    let q1 = [0.5, -0.2, 0.3, -1.8, 0.2, 1.8, 0.8];
    let kinetic = Metric::kinetic();
    let options = BoundaryValueOptions::default();
    let n: usize = match std::env::args().nth(1) {
        Some(s) => s.parse().expect("the number of solves"),
        None => 500,
    };
    let solved = solve_geodesic(&robot, &kinetic, &q0, &q1, &options).expect("the move solves");
    eprintln!("{:?}", solved.report);
    let start = std::time::Instant::now();
    for _ in 0..n {
        black_box(solve_geodesic(&robot, &kinetic, black_box(&q0), &q1, &options).ok());
    }
    let per_solve = start.elapsed().as_secs_f64() * 1e6 / n.max(1) as f64;
    eprintln!("{per_solve:.1} us per solve");
}
