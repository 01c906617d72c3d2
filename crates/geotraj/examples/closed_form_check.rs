//! The boundary-value solve with and without the closed-form check (docs/design.md section 4),
//! side by side on the paper's move and random non-singular moves of the RS06L, the UR5 and the KR16 (its vendored URDF)
//! under the pose metric: the median solve time of each method, alternating the two on every
//! repetition, and the tool's largest distance from the straight line and the endpoint error of
//! each solution.
//!
//! `cargo run --release -p geotraj --example closed_form_check [-- REPEATS]`

use geotraj::geodesic::{solve_geodesic, BoundaryValueOptions, Geodesic};
use geotraj::kinematics::forward_kinematics;
use geotraj::metric::Metric;
use geotraj::paper::{TABLE3_GOAL, TABLE3_START};
use geotraj::robot::builtin::builtin_robot;
use geotraj::robot::urdf::robot_from_urdf;
use geotraj::Robot;
use rand::rngs::StdRng;
use rand::{RngExt, SeedableRng};
use std::time::Instant;

/// The tool's largest distance (m) from the segment between its end positions, at 2001 points.
fn line_distance(robot: &Robot, g: &Geodesic) -> f64 {
    let p0 = forward_kinematics(robot, &g.path.start().q)
        .translation
        .vector;
    let p1 = forward_kinematics(robot, &g.path.end().q)
        .translation
        .vector;
    let d = p1 - p0;
    (0..=2000)
        .map(|k| {
            let p = forward_kinematics(robot, &g.path.eval(k as f64 / 2000.0).q)
                .translation
                .vector;
            let t = ((p - p0).dot(&d) / d.norm_squared()).clamp(0.0, 1.0);
            (p - (p0 + t * d)).norm()
        })
        .fold(0.0, f64::max)
}

fn median(mut x: Vec<f64>) -> f64 {
    x.sort_by(f64::total_cmp);
    x[x.len() / 2]
}

fn main() {
    let repeats: usize = std::env::args()
        .nth(1)
        .and_then(|a| a.parse().ok())
        .unwrap_or(200);
    let metric = Metric::pose(1e-3);
    let mut moves: Vec<(String, Robot, Vec<f64>, Vec<f64>)> = vec![(
        "rs06l paper move".into(),
        builtin_robot("rs06l").unwrap(),
        TABLE3_START.to_vec(),
        TABLE3_GOAL.to_vec(),
    )];
    let mut rng = StdRng::seed_from_u64(5);
    let kr16 = std::fs::read_to_string(concat!(
        env!("CARGO_MANIFEST_DIR"),
        "/tests/data/robots/kuka_kr16_2.urdf"
    ))
    .map_err(|e| e.to_string())
    .and_then(|text| robot_from_urdf(&text, None, Some("tool0")).map_err(|e| e.to_string()));
    let robots = [
        (
            "rs06l",
            builtin_robot("rs06l").ok_or("no rs06l".to_string()),
        ),
        ("ur5", builtin_robot("ur5").ok_or("no ur5".to_string())),
        ("kr16", kr16),
    ];
    for (name, robot) in robots {
        let robot = match robot {
            Ok(r) => r,
            Err(e) => {
                eprintln!("{name}: {e}");
                continue;
            }
        };
        let mut found = 0;
        while found < 3 {
            let q0: Vec<f64> = robot
                .joints()
                .iter()
                .map(|j| {
                    let (lo, hi) = (j.limits.lower.max(-3.0), j.limits.upper.min(3.0));
                    rng.random_range(lo + 0.2 * (hi - lo)..hi - 0.2 * (hi - lo))
                })
                .collect();
            let q1: Vec<f64> = q0.iter().map(|x| x + rng.random_range(-0.4..0.4)).collect();
            let full = BoundaryValueOptions {
                check_closed_form: false,
                ..Default::default()
            };
            // Non-singular moves only: those the full solve plans.
            if solve_geodesic(&robot, &metric, &q0, &q1, &full).is_ok() {
                found += 1;
                moves.push((format!("{name} random move {found}"), robot.clone(), q0, q1));
            }
        }
    }
    println!(
        "{:<22} {:>11} {:>11} {:>7}  {:>9} {:>9}  {:>9} {:>9}  solved by (new)",
        "move", "full (us)", "check (us)", "ratio", "line full", "line new", "end full", "end new"
    );
    for (name, robot, q0, q1) in &moves {
        let full = BoundaryValueOptions {
            check_closed_form: false,
            ..Default::default()
        };
        let checked = BoundaryValueOptions::default();
        let (mut t_full, mut t_new) = (Vec::new(), Vec::new());
        for _ in 0..repeats {
            let t = Instant::now();
            let a = solve_geodesic(robot, &metric, q0, q1, &full);
            t_full.push(t.elapsed().as_secs_f64() * 1e6);
            std::hint::black_box(a.ok());
            let t = Instant::now();
            let b = solve_geodesic(robot, &metric, q0, q1, &checked);
            t_new.push(t.elapsed().as_secs_f64() * 1e6);
            std::hint::black_box(b.ok());
        }
        let a = solve_geodesic(robot, &metric, q0, q1, &full).unwrap();
        let b = solve_geodesic(robot, &metric, q0, q1, &checked).unwrap();
        let end = |g: &Geodesic| {
            g.path
                .end()
                .q
                .iter()
                .zip(q1)
                .map(|(x, y)| (x - y).abs())
                .fold(0.0, f64::max)
        };
        let (mf, mn) = (median(t_full), median(t_new));
        println!(
            "{name:<22} {mf:>11.1} {mn:>11.1} {:>7.2}  {:>9.1e} {:>9.1e}  {:>9.1e} {:>9.1e}  {:?}",
            mf / mn,
            line_distance(robot, &a),
            line_distance(robot, &b),
            end(&a),
            end(&b),
            b.report.method
        );
    }
}
