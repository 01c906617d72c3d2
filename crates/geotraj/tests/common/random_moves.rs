//! Seeded random moves within the joint limits, shared by `tests/precheck.rs`,
//! `tests/auto_metric.rs`, `examples/precheck_bench.rs` and `examples/auto_survey.rs`.
//!
//! A move: `q0` uniform within each joint's limits (clipped to `[-pi, pi]`), `q1 = q0 + U(-1, 1)`
//! per joint, each joint of `q1` drawn again until it is within its limits.
#![allow(dead_code)] // Each user takes a different part.

use geotraj::Robot;
use rand::rngs::StdRng;
use rand::{RngExt, SeedableRng};
use std::f64::consts::PI;

/// `count` seeded random moves of `robot` (module docs).
pub fn random_moves(robot: &Robot, seed: u64, count: usize) -> Vec<(Vec<f64>, Vec<f64>)> {
    let mut rng = StdRng::seed_from_u64(seed);
    (0..count)
        .map(|_| {
            let q0: Vec<f64> = robot
                .joints()
                .iter()
                .map(|j| rng.random_range(j.limits.lower.max(-PI)..j.limits.upper.min(PI)))
                .collect();
            let q1: Vec<f64> = q0
                .iter()
                .zip(robot.joints())
                .map(|(q, j)| loop {
                    let x = q + rng.random_range(-1.0..1.0);
                    if j.limits.contains(x) {
                        break x;
                    }
                })
                .collect();
            (q0, q1)
        })
        .collect()
}
