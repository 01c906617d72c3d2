//! `sample_trajectory` (Hermite interpolation between exact values at the integrator's steps)
//! against `sample_at` (every derivative evaluated exactly at the sample) on every sample.

use geotraj::geodesic::{solve_geodesic, BoundaryValueOptions, Guards, Integrator};
use geotraj::metric::Metric;
use geotraj::paper::{TABLE3_GOAL, TABLE3_START};
use geotraj::robot::builtin::{builtin_robot, rs06l};
use geotraj::time_law::TimeLaw;
use geotraj::trajectory::{sample_at, sample_trajectory, SamplingOptions};
use geotraj::Robot;

mod common;
use common::{load_urdf, paper_move, pose_plus_joint, PaperMove};

/// Largest error of the interpolated samples relative to the largest exact magnitude, for
/// q (absolute, rad), qd, qdd, qddd and the tool's velocity, acceleration and jerk.
fn errors(
    robot: &Robot,
    metric: &Metric,
    q0: &[f64],
    q1: &[f64],
    law: TimeLaw,
    integrator: Integrator,
) -> [f64; 7] {
    let options = BoundaryValueOptions {
        integrator,
        ..Default::default()
    };
    let g = solve_geodesic(robot, metric, q0, q1, &options).unwrap();
    let sampling = SamplingOptions {
        duration: 3.0,
        rate: 250.0,
        time_law: law,
    };
    let guards = Guards::default();
    let fast = sample_trajectory(robot, metric, &g, &sampling, &guards).unwrap();
    let mut err = [0.0_f64; 7];
    let mut scale = [0.0_f64; 7];
    for s in &fast.samples {
        let e = sample_at(robot, metric, &g, &sampling, &guards, s.t).unwrap();
        let pairs = [
            (&s.q, &e.q),
            (&s.qd, &e.qd),
            (&s.qdd, &e.qdd),
            (&s.qddd, &e.qddd),
        ];
        for (k, (a, b)) in pairs.iter().enumerate() {
            err[k] = err[k].max(a.sub(b).max_abs());
            scale[k] = scale[k].max(b.max_abs());
        }
        let tool = [
            (s.tool.velocity, e.tool.velocity),
            (s.tool.acceleration, e.tool.acceleration),
            (s.tool.jerk, e.tool.jerk),
        ];
        for (k, (a, b)) in tool.iter().enumerate() {
            let d = (a.linear - b.linear)
                .abs()
                .max()
                .max((a.angular - b.angular).abs().max());
            err[4 + k] = err[4 + k].max(d);
            scale[4 + k] = scale[4 + k].max(b.linear.abs().max().max(b.angular.abs().max()));
        }
    }
    let mut rel = err;
    for k in 1..7 {
        rel[k] = err[k] / scale[k].max(1e-300);
    }
    // The tool's acceleration and jerk on a straight line are rounding noise: judge them
    // against the velocity's scale.
    for k in 5..7 {
        rel[k] = err[k] / scale[4].max(1e-300);
    }
    eprintln!(
        "{} {law:?}: {:?}",
        robot.name(),
        rel.map(|x| format!("{x:.1e}"))
    );
    rel
}

/// Bounds for DOPRI5 paths (measured worst: the Panda's regularized geodesic, qdd 5.7e-8 and
/// qddd 5.7e-5 of their largest values; the paper's move 2.2e-9 and 4.5e-7).
const DOPRI5_BOUNDS: [f64; 7] = [1e-11, 1e-10, 1e-7, 1e-4, 1e-11, 1e-10, 1e-7];
/// A fixed-step (RK4) path is sampled by exact evaluation at every sample: no error at all.
const RK4_BOUNDS: [f64; 7] = [0.0; 7];

fn check(rel: [f64; 7], what: &str, bounds: [f64; 7]) {
    let names = [
        "q (rad)",
        "qd",
        "qdd",
        "qddd",
        "tool velocity",
        "tool acceleration",
        "tool jerk",
    ];
    for k in 0..7 {
        assert!(
            rel[k] <= bounds[k],
            "{what}: {} error {:e} above {:e}",
            names[k],
            rel[k],
            bounds[k]
        );
    }
}

#[test]
fn interpolated_samples_match_exact_ones_on_the_paper_move() {
    let robot = rs06l();
    for law in [TimeLaw::Uniform, TimeLaw::Quintic, TimeLaw::Septic] {
        check(
            errors(
                &robot,
                &Metric::pose(1e-3),
                &TABLE3_START,
                &TABLE3_GOAL,
                law,
                Integrator::default(),
            ),
            "paper",
            DOPRI5_BOUNDS,
        );
    }
}

#[test]
fn interpolated_samples_match_exact_ones_for_other_metrics_and_arms() {
    let panda = builtin_robot("panda").unwrap();
    let regularized = pose_plus_joint(7, 1e-3);
    let q0 = [0.0, -0.5, 0.0, -2.0, 0.0, 1.5, 0.5];
    let q1 = [0.5, -0.2, 0.3, -1.8, 0.2, 1.8, 0.8];
    check(
        errors(
            &panda,
            &regularized,
            &q0,
            &q1,
            TimeLaw::Uniform,
            Integrator::default(),
        ),
        "panda pose+joint",
        DOPRI5_BOUNDS,
    );
    let ur5 = load_urdf("ur5.urdf", "tool0");
    let (a, b) = (
        [0.0, -1.0, 1.0, 0.0, 1.0, 0.0],
        [0.5, -1.2, 1.3, 0.2, 1.1, 0.3],
    );
    check(
        errors(
            &ur5,
            &Metric::kinetic(),
            &a,
            &b,
            TimeLaw::Quintic,
            Integrator::default(),
        ),
        "ur5 kinetic",
        DOPRI5_BOUNDS,
    );
    let rs = rs06l();
    check(
        errors(
            &rs,
            &Metric::pose(1.0),
            &TABLE3_START,
            &TABLE3_GOAL,
            TimeLaw::Uniform,
            // 400 steps: 200 leave a path error of 4e-10 rad, above the tolerance 1e-10.
            Integrator::Rk4 { steps: 400 },
        ),
        "rs06l rk4",
        RK4_BOUNDS,
    );
}

#[test]
fn a_duration_too_short_for_finite_derivatives_is_an_error_naming_the_duration() {
    // The path is fine; qd, qdd and qddd scale as 1/T, 1/T^2 and 1/T^3 and overflow.
    let PaperMove {
        robot,
        metric,
        geodesic: g,
    } = paper_move();
    let options = SamplingOptions::uniform(1e-120, 1e121);
    let short = |f: Result<_, geotraj::Error>| match f {
        Err(e @ geotraj::Error::InvalidParameter { .. }) => {
            let text = e.to_string();
            assert!(
                text.starts_with("duration (s) must be long enough"),
                "{text}"
            );
        }
        Err(e) => panic!("another error: {e}"),
        Ok(_) => panic!("no error"),
    };
    short(sample_at(&robot, &metric, &g, &options, &Guards::default(), 5e-121).map(|_| ()));
    let few = SamplingOptions::uniform(1e-120, 2e120);
    short(sample_trajectory(&robot, &metric, &g, &few, &Guards::default()).map(|_| ()));
    // A short but representable duration samples fine.
    let brisk = SamplingOptions::uniform(1e-3, 2e3);
    let traj = sample_trajectory(&robot, &metric, &g, &brisk, &Guards::default()).unwrap();
    assert_eq!(traj.samples.len(), 3);
    let last = traj.samples.last().unwrap();
    assert_eq!(last.t, 1e-3);
    for i in 0..6 {
        assert!((last.q[i] - TABLE3_GOAL[i]).abs() < 1e-10, "{:?}", last.q);
    }
    // Velocities scale as 1 / T: at 1 ms they are 5000 times the paper's 5 s move's.
    let v0 = g.initial_velocity.scaled(1e3);
    for i in 0..6 {
        assert!(
            (traj.samples[0].qd[i] - v0[i]).abs() < 1e-9 * v0.max_abs(),
            "{i}"
        );
    }
}

/// Largest `|qddd - D qdd|` over the interior samples relative to the peak `|qddd|`, with `D`
/// the fourth-order central difference `(-f(t+2dt) + 8 f(t+dt) - 8 f(t-dt) + f(t-2dt)) / 12 dt`.
fn jerk_inconsistency(traj: &geotraj::trajectory::Trajectory) -> f64 {
    let s = &traj.samples;
    let dt = s[1].t - s[0].t;
    let peak = s.iter().map(|x| x.qddd.max_abs()).fold(0.0, f64::max);
    let mut worst = 0.0_f64;
    // The last interval may be shorter than dt: stop before it.
    for i in 2..s.len() - 3 {
        for j in 0..s[i].q.len() {
            let d = (-s[i + 2].qdd[j] + 8.0 * s[i + 1].qdd[j] - 8.0 * s[i - 1].qdd[j]
                + s[i - 2].qdd[j])
                / (12.0 * dt);
            worst = worst.max((d - s[i].qddd[j]).abs());
        }
    }
    worst / peak
}

#[test]
fn rk4_jerk_is_the_derivative_of_its_acceleration() {
    // With Hermite pieces over every fixed step the jerk was off by up to 1e-4 of its peak
    // (8e-5 on the paper's move at 2000 steps).
    let rs = rs06l();
    let ur5 = builtin_robot("ur5").unwrap();
    let moves: [(&Robot, [f64; 6], [f64; 6]); 3] = [
        (&rs, TABLE3_START, TABLE3_GOAL),
        (
            &ur5,
            [0.6, -1.0, 1.1, -1.7, -1.5, 0.3],
            [0.2, -1.4, 1.6, -1.2, -1.2, 0.9],
        ),
        (
            &ur5,
            [0.1, -1.6, 1.9, -0.4, 1.1, -0.7],
            [0.9, -0.9, 1.0, -1.3, 1.6, 0.4],
        ),
    ];
    for (robot, q0, q1) in moves {
        for steps in [500, 2000] {
            let options = BoundaryValueOptions {
                integrator: Integrator::Rk4 { steps },
                ..Default::default()
            };
            let metric = Metric::pose(1e-3);
            let g = solve_geodesic(robot, &metric, &q0, &q1, &options).unwrap();
            for law in [TimeLaw::Uniform, TimeLaw::Septic] {
                let sampling = SamplingOptions {
                    duration: 5.0,
                    rate: 1000.0,
                    time_law: law,
                };
                let traj =
                    sample_trajectory(robot, &metric, &g, &sampling, &Guards::default()).unwrap();
                let r = jerk_inconsistency(&traj);
                assert!(r < 1e-6, "{} {steps} {law:?}: {r:e}", robot.name());
            }
        }
    }
}
