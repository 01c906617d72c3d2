//! The kinetic-energy boundary-value solve on 30 seeded random moves (up to 1 rad per joint,
//! inside the limits) for each URDF of `tests/data/robots/`: how many fall back from collocation
//! to shooting, and the mean evaluations, iterations and final degree of the rest.
//!
//! With `-- far`, each goal is drawn independently of its start inside the same limits (moves
//! of up to about 4 rad per joint), not within 1 rad of it.
//!
//! `cargo run --release -p geotraj --example survey [-- far]` (`VERBOSE=1` prints every move).

use geotraj::geodesic::{solve_geodesic, BoundaryValueOptions, SolvedBy};
use geotraj::metric::Metric;
use geotraj::robot::urdf::robot_from_urdf;
use rand::rngs::StdRng;
use rand::{RngExt, SeedableRng};

const MOVES: usize = 30;

fn main() {
    let arms = [
        ("panda.urdf", "panda_link8"),
        ("kuka_kr16_2.urdf", "tool0"),
        ("ur5.urdf", "tool0"),
        ("kuka_iiwa.urdf", "lbr_iiwa_link_7"),
    ];
    let verbose = std::env::var_os("VERBOSE").is_some();
    let far = std::env::args().nth(1).as_deref() == Some("far");
    let dir = concat!(env!("CARGO_MANIFEST_DIR"), "/tests/data/robots/");
    for (file, tip) in arms {
        let robot = match std::fs::read_to_string(format!("{dir}{file}"))
            .map_err(|e| e.to_string())
            .and_then(|text| robot_from_urdf(&text, None, Some(tip)).map_err(|e| e.to_string()))
        {
            Ok(robot) => robot,
            Err(e) => {
                eprintln!("{file}: {e}");
                continue;
            }
        };
        let mut rng = StdRng::seed_from_u64(11);
        let (mut solved, mut fallbacks) = (0, 0);
        let (mut evaluations, mut iterations, mut degrees) = (0, 0, 0);
        let start = std::time::Instant::now();
        let inside = |robot: &geotraj::robot::Robot, rng: &mut StdRng| -> Vec<f64> {
            robot
                .joints()
                .iter()
                .map(|j| {
                    let (lo, hi) = (j.limits.lower.max(-3.0), j.limits.upper.min(3.0));
                    let margin = 0.15 * (hi - lo);
                    rng.random_range(lo + margin..hi - margin)
                })
                .collect()
        };
        for _ in 0..MOVES {
            let q0 = inside(&robot, &mut rng);
            let q1: Vec<f64> = if far {
                inside(&robot, &mut rng)
            } else {
                q0.iter()
                    .zip(robot.joints())
                    .map(|(x, j)| {
                        (x + rng.random_range(-1.0..1.0))
                            .clamp(j.limits.lower + 0.01, j.limits.upper - 0.01)
                    })
                    .collect()
            };
            let options = BoundaryValueOptions::default();
            match solve_geodesic(&robot, &Metric::kinetic(), &q0, &q1, &options) {
                Ok(g) => {
                    solved += 1;
                    let SolvedBy::Collocation { degree, .. } = g.report.method else {
                        fallbacks += 1;
                        continue;
                    };
                    evaluations += g.report.evaluations;
                    iterations += g.report.iterations;
                    degrees += degree;
                    if verbose {
                        let largest = q0
                            .iter()
                            .zip(&q1)
                            .map(|(a, b)| (a - b).abs())
                            .fold(0.0, f64::max);
                        println!(
                            "{file}: largest joint move {largest:.2} rad, degree {degree}, \
                             {} iterations, {} evaluations",
                            g.report.iterations, g.report.evaluations
                        );
                    }
                }
                Err(e) => eprintln!("{file}: {e}"),
            }
        }
        let collocated = (solved - fallbacks).max(1) as f64;
        println!(
            "{file}: solved {solved} of {MOVES}, fallbacks {fallbacks}, mean evaluations {:.0}, \
             iterations {:.1}, degree {:.1}, {:.0} us per move",
            evaluations as f64 / collocated,
            iterations as f64 / collocated,
            degrees as f64 / collocated,
            start.elapsed().as_secs_f64() * 1e6 / MOVES as f64
        );
    }
}
