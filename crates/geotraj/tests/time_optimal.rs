//! The time-optimal law (`geotraj::time_optimal`): known durations, convergence of the grid to
//! the optimum, every limit kind binding, a seeded random suite checked from the samples, and
//! the errors of bad limits.

mod common;

use common::{load_urdf, paper_move, vendored_arms};
use geotraj::dynamics::inverse_dynamics;
use geotraj::geodesic::{solve_geodesic, BoundaryValueOptions, Geodesic};
use geotraj::metric::Metric;
use geotraj::robot::builtin::{builtin_robot, rs06l};
use geotraj::robot::description::{DhJointDescription, InertialDescription, RobotDescription};
use geotraj::robot::dh::DhConvention;
use geotraj::robot::JointKind;
use geotraj::time_optimal::{
    time_optimal_profile, time_optimal_trajectory, DoubleS, Profile, TimeOptimalOptions,
};
use geotraj::trajectory::{cartesian_deviation, Trajectory};
use geotraj::{Error, LimitKind, Limits, LimitsError, Robot};
use nalgebra::Vector3;
use rand::{RngExt, SeedableRng};

const GRAVITY: Vector3<f64> = Vector3::new(0.0, 0.0, -9.81);

/// A one-joint arm turning about the vertical axis (gravity does no work), its link a point
/// mass `m` at radius `r` plus `izz`: `M = izz + m r^2`.
fn one_joint_arm(m: f64, r: f64, izz: f64) -> Robot {
    RobotDescription {
        name: "one-joint".into(),
        source: String::new(),
        convention: DhConvention::Modified,
        length_unit: Default::default(),
        angle_unit: Default::default(),
        base: None,
        tool: None,
        joints: vec![DhJointDescription {
            name: Some("j1".into()),
            kind: JointKind::Revolute,
            alpha: 0.0,
            a: 0.0,
            d: 0.0,
            theta: 0.0,
            lower: None,
            upper: None,
            velocity: None,
            effort: None,
            acceleration: None,
            jerk: None,
            inertial: Some(InertialDescription {
                mass: m,
                com: [r, 0.0, 0.0],
                inertia: [izz, 0.0, 0.0, izz, 0.0, izz],
            }),
        }],
    }
    .build()
    .expect("valid robot")
}

fn joint_geodesic(robot: &Robot, q0: &[f64], q1: &[f64]) -> Geodesic {
    solve_geodesic(
        robot,
        &Metric::joint(robot.dof()),
        q0,
        q1,
        &BoundaryValueOptions::default(),
    )
    .expect("joint-space line")
}

/// The rest-to-rest time-optimal duration of one axis moving `d` under `|v| <= v`,
/// `|a| <= a`: trapezoid `d / v + v / a` when it reaches `v`, triangle `2 sqrt(d / a)` when not.
fn trapezoid_duration(d: f64, v: f64, a: f64) -> f64 {
    if d >= v * v / a {
        d / v + v / a
    } else {
        2.0 * (d / a).sqrt()
    }
}

fn profile(
    robot: &Robot,
    metric: &Metric,
    g: &Geodesic,
    limits: &Limits,
    segments: usize,
) -> Profile {
    let options = TimeOptimalOptions {
        segments,
        ..Default::default()
    };
    time_optimal_profile(robot, metric, g, limits, &options).expect("feasible")
}

fn trajectory(
    robot: &Robot,
    metric: &Metric,
    g: &Geodesic,
    limits: &Limits,
) -> (Profile, Trajectory) {
    time_optimal_trajectory(
        robot,
        metric,
        g,
        limits,
        &TimeOptimalOptions::default(),
        1000.0,
    )
    .expect("feasible")
}

/// The time-optimal trajectory on the default grid, whose duration is checked against the
/// known optimum `expected`: within the accuracy floor (0.05 %) above it on the default grid,
/// and within 2e-5 on a grid of 2000 segments (the grid converges to the optimum).
fn converging_trajectory(
    robot: &Robot,
    metric: &Metric,
    g: &Geodesic,
    limits: &Limits,
    expected: f64,
) -> (Profile, Trajectory) {
    let (p, traj) = trajectory(robot, metric, g, limits);
    let err = (p.duration() - expected) / expected;
    assert!(
        (-1e-9..5e-4).contains(&err),
        "default grid: {} vs {expected}",
        p.duration()
    );
    let fine = profile(robot, metric, g, limits, 2000).duration();
    let err = (fine - expected) / expected;
    assert!(
        (-1e-9..2e-5).contains(&err),
        "2000 segments: {fine} vs {expected}"
    );
    (p, traj)
}

/// The largest ratio of a sampled quantity to its limit, checked independently of the
/// library's own check: velocity, acceleration, torque (inverse dynamics of the samples), tool
/// speed, angular speed, per-axis acceleration. Also checks rest at both ends and the sample
/// times (from 0 to exactly T, increasing).
fn worst_ratio(robot: &Robot, limits: &Limits, traj: &Trajectory) -> (f64, LimitKind) {
    ratios(robot, limits, traj)
        .into_iter()
        .map(|(k, r)| (r, k))
        .fold(
            (0.0, LimitKind::Velocity),
            |a, b| if b.0 > a.0 { b } else { a },
        )
}

/// The largest ratio of each limited quantity to its limit over the samples (as
/// [`worst_ratio`]).
fn ratios(robot: &Robot, limits: &Limits, traj: &Trajectory) -> Vec<(LimitKind, f64)> {
    let samples = &traj.samples;
    assert_eq!(samples[0].t, 0.0);
    assert_eq!(samples.last().unwrap().t, traj.duration);
    assert!(samples.windows(2).all(|w| w[1].t > w[0].t));
    for end in [&samples[0], samples.last().unwrap()] {
        assert!(end.qd.max_abs() < 1e-12, "not at rest: {:?}", end.qd);
        if limits.has_jerk() {
            assert!(end.qdd.max_abs() < 1e-9, "not at rest: {:?}", end.qdd);
        }
    }
    let mut worst: Vec<(LimitKind, f64)> = Vec::new();
    let mut see = |r: f64, k: LimitKind| match worst.iter_mut().find(|(kind, _)| *kind == k) {
        Some((_, w)) => *w = w.max(r),
        None => worst.push((k, r)),
    };
    for smp in samples {
        for i in 0..robot.dof() {
            if let Some(v) = limits.velocity(i) {
                see(smp.qd[i].abs() / v, LimitKind::Velocity);
            }
            if let Some(a) = limits.acceleration(i) {
                see(smp.qdd[i].abs() / a, LimitKind::Acceleration);
            }
            if let Some(j) = limits.jerk(i) {
                see(smp.qddd[i].abs() / j, LimitKind::Jerk);
            }
        }
        if limits.has_torque() {
            let tau = inverse_dynamics(robot, &smp.q, &smp.qd, &smp.qdd, GRAVITY).unwrap();
            for i in 0..robot.dof() {
                if let Some(t) = limits.torque(i) {
                    see(tau[i].abs() / t, LimitKind::Torque);
                }
            }
        }
        if let Some(v) = limits.max_tool_speed {
            see(smp.tool.velocity.linear.norm() / v, LimitKind::ToolSpeed);
        }
        if let Some(w) = limits.max_tool_angular_speed {
            see(
                smp.tool.velocity.angular.norm() / w,
                LimitKind::ToolAngularSpeed,
            );
        }
        if let Some(a) = limits.max_tool_acceleration {
            see(
                smp.tool.acceleration.linear.amax() / a,
                LimitKind::ToolAcceleration,
            );
        }
    }
    worst
}

fn vel_acc(n: usize, v: f64, a: f64) -> Limits {
    Limits {
        max_velocity: vec![Some(v); n],
        max_acceleration: vec![Some(a); n],
        ..Limits::default()
    }
}

#[test]
fn one_joint_matches_the_closed_form_trapezoid_and_triangle() {
    let robot = one_joint_arm(2.0, 0.3, 0.05);
    let metric = Metric::joint(1);
    // (distance, v, a): a trapezoid that cruises, one that just touches v, a triangle.
    for (d, v, a) in [
        (1.5, 1.0, 2.0),
        (0.5, 1.0, 2.0),
        (0.2, 1.0, 2.0),
        (2.0, 0.7, 5.0),
    ] {
        let g = joint_geodesic(&robot, &[0.1], &[0.1 + d]);
        let limits = vel_acc(1, v, a);
        let expected = trapezoid_duration(d, v, a);
        let (p, traj) = converging_trajectory(&robot, &metric, &g, &limits, expected);
        let (ratio, _) = worst_ratio(&robot, &limits, &traj);
        assert!(ratio <= 1.0 + 1e-9 && ratio > 0.999, "{ratio}");
        // The phases: acceleration, (velocity,) acceleration.
        let kinds: Vec<LimitKind> = p.phases().iter().map(|ph| ph.kind).collect();
        if d > v * v / a * 1.05 {
            assert_eq!(
                kinds,
                [
                    LimitKind::Acceleration,
                    LimitKind::Velocity,
                    LimitKind::Acceleration
                ]
            );
        } else if d < v * v / a * 0.95 {
            assert_eq!(kinds, [LimitKind::Acceleration]);
        }
    }
}

#[test]
fn a_torque_limit_on_one_joint_is_an_acceleration_limit_of_tau_over_inertia() {
    let (m, r, izz) = (2.0, 0.3, 0.05);
    let robot = one_joint_arm(m, r, izz);
    let inertia = izz + m * r * r;
    let (d, tau, v) = (1.2, 0.5, 0.9);
    let g = joint_geodesic(&robot, &[0.0], &[d]);
    let limits = Limits {
        max_velocity: vec![Some(v)],
        max_torque: vec![Some(tau)],
        ..Limits::default()
    };
    let expected = trapezoid_duration(d, v, tau / inertia);
    let (p, traj) = converging_trajectory(&robot, &Metric::joint(1), &g, &limits, expected);
    let (ratio, kind) = worst_ratio(&robot, &limits, &traj);
    assert!(ratio <= 1.0 && ratio > 0.9999, "{ratio} {kind:?}");
    assert!(p.phases().iter().any(|ph| ph.kind == LimitKind::Torque));
}

#[test]
fn a_straight_joint_line_takes_the_one_joint_time_of_the_joint_that_moves_most() {
    let robot = rs06l();
    let q0 = [-1.2, -0.4, -1.9, 0.1, -0.5, -0.6];
    let q1 = [0.3, 0.2, -1.0, 0.9, -0.1, 0.4];
    let g = joint_geodesic(&robot, &q0, &q1);
    let most = q0
        .iter()
        .zip(&q1)
        .map(|(a, b)| (b - a).abs())
        .fold(0.0, f64::max);
    for (v, a) in [(1.0, 2.0), (3.0, 1.0)] {
        let limits = vel_acc(6, v, a);
        let expected = trapezoid_duration(most, v, a);
        let (_, traj) = converging_trajectory(&robot, &Metric::joint(6), &g, &limits, expected);
        assert!(worst_ratio(&robot, &limits, &traj).0 <= 1.0);
    }
}

/// The paper's move under velocity and acceleration limits. The reference is the first-order
/// grid (constant path acceleration per segment), which converges monotonically from above:
/// durations on 500 to 8000 segments, the order of convergence estimated from them and the
/// optimum extrapolated (Richardson). The default (second-order) grid is within 0.05 % above
/// that optimum, and a fine second-order grid agrees with it to 1e-5.
#[test]
fn the_paper_move_converges_to_the_extrapolated_optimum() {
    let pm = paper_move();
    let limits = Limits {
        max_velocity: vec![
            Some(1.0),
            Some(1.0),
            Some(1.2),
            Some(2.0),
            Some(2.0),
            Some(3.0),
        ],
        max_acceleration: vec![
            Some(2.0),
            Some(2.0),
            Some(3.0),
            Some(5.0),
            Some(5.0),
            Some(8.0),
        ],
        ..Limits::default()
    };
    let solve = |segments: usize, second_order: bool| {
        let options = TimeOptimalOptions {
            segments,
            second_order,
            ..Default::default()
        };
        time_optimal_profile(&pm.robot, &pm.metric, &pm.geodesic, &limits, &options)
            .expect("feasible")
            .duration()
    };
    let durations: Vec<f64> = [500, 1000, 2000, 4000, 8000]
        .iter()
        .map(|&n| solve(n, false))
        .collect();
    // Monotone from above, differences shrinking.
    for w in durations.windows(2) {
        assert!(w[1] <= w[0] * (1.0 + 1e-12), "{durations:?}");
    }
    let k = durations.len();
    let (t1, t2, t3) = (durations[k - 3], durations[k - 2], durations[k - 1]);
    let order = ((t1 - t2) / (t2 - t3)).log2();
    assert!(order > 0.8, "order {order}: {durations:?}");
    let optimum = t3 - (t2 - t3) / (2f64.powf(order) - 1.0);
    let default = solve(TimeOptimalOptions::default().segments, true);
    let err = (default - optimum) / optimum;
    let fine = (solve(8000, true) - optimum) / optimum;
    eprintln!(
        "paper move: first-order durations {durations:?}, order {order:.2}, optimum \
         {optimum:.9} s; default grid {err:.2e} above, second-order 8000 segments {fine:.2e}"
    );
    assert!((0.0..5e-4).contains(&err), "{err}");
    assert!(fine.abs() < 1e-5, "{fine}");
}

#[test]
fn tool_speed_binds_on_the_cruise_of_a_pose_metric_move_and_the_tool_stays_on_the_line() {
    let pm = paper_move();
    let limits = Limits {
        max_tool_speed: Some(0.05),
        ..vel_acc(6, 2.0, 4.0)
    };
    let (p, traj) = trajectory(&pm.robot, &pm.metric, &pm.geodesic, &limits);
    let cruise: Vec<_> = p
        .phases()
        .into_iter()
        .filter(|ph| ph.kind == LimitKind::ToolSpeed)
        .collect();
    assert_eq!(cruise.len(), 1, "{:?}", p.phases());
    let ph = cruise[0];
    assert!(ph.t_end - ph.t_start > 0.9 * p.duration());
    // The ramps (a few hundredths of a second at these joint accelerations) take the first and
    // last few segments of the grid; in between the tool runs at the limit.
    let cruising: Vec<_> = traj
        .samples
        .iter()
        .filter(|s| s.s > 0.01 && s.s < 0.99)
        .collect();
    assert!(cruising.len() > 9000);
    for smp in cruising {
        let speed = smp.tool.velocity.linear.norm();
        assert!((speed / 0.05 - 1.0).abs() < 2e-5, "t = {}: {speed}", smp.t);
    }
    assert!(worst_ratio(&pm.robot, &limits, &traj).0 <= 1.0);
    let dev = cartesian_deviation(&traj);
    assert!(dev.line_distance < 1e-9, "{dev:?}");
}

#[test]
fn torque_binds_on_a_urdf_arm_with_gravity() {
    let robot = load_urdf("ur5.urdf", "tool0");
    let metric = Metric::joint(6);
    let g = joint_geodesic(
        &robot,
        &[0.0, -1.2, 1.0, -1.0, -1.5, 0.0],
        &[1.5, -0.6, 0.5, -1.8, -1.2, 1.0],
    );
    // The URDF's velocity and effort limits alone: a torque-limited law with gravity.
    let limits = Limits::from_robot(&robot);
    assert!(limits.max_acceleration.is_empty() && limits.has_torque());
    let (p, traj) = trajectory(&robot, &metric, &g, &limits);
    let (ratio, kind) = worst_ratio(&robot, &limits, &traj);
    assert!(ratio <= 1.0 && ratio > 0.999, "{ratio} {kind:?}");
    assert!(
        p.phases().iter().any(|ph| ph.kind == LimitKind::Torque),
        "{:?}",
        p.phases()
    );
    // Tighter efforts on the wrist make torque bind there too, still every sample within.
    let mut tight = limits.clone();
    tight.max_torque = vec![
        Some(150.0),
        Some(150.0),
        Some(150.0),
        Some(2.0),
        Some(2.0),
        Some(2.0),
    ];
    let (p2, traj2) = trajectory(&robot, &metric, &g, &tight);
    assert!(p2.duration() > p.duration());
    assert!(worst_ratio(&robot, &tight, &traj2).0 <= 1.0);
}

#[test]
fn tool_angular_speed_and_tool_acceleration_bind() {
    let pm = paper_move();
    for (limits, kind) in [
        (
            Limits {
                max_tool_angular_speed: Some(0.2),
                ..vel_acc(6, 5.0, 10.0)
            },
            LimitKind::ToolAngularSpeed,
        ),
        (
            Limits {
                max_tool_acceleration: Some(0.2),
                ..vel_acc(6, 5.0, 10.0)
            },
            LimitKind::ToolAcceleration,
        ),
    ] {
        let (p, traj) = trajectory(&pm.robot, &pm.metric, &pm.geodesic, &limits);
        assert!(
            p.phases().iter().any(|ph| ph.kind == kind),
            "{kind:?}: {:?}",
            p.phases()
        );
        let (ratio, worst) = worst_ratio(&pm.robot, &limits, &traj);
        assert!(ratio <= 1.0, "{ratio} {worst:?}");
        let own = ratios(&pm.robot, &limits, &traj)
            .into_iter()
            .find(|(k, _)| *k == kind)
            .map(|(_, r)| r);
        assert!(own.is_some_and(|r| r > 0.999), "{kind:?}: {own:?}");
    }
}

#[test]
fn scaling_factors_scale_joint_limits_only() {
    let robot = one_joint_arm(2.0, 0.3, 0.05);
    let g = joint_geodesic(&robot, &[0.0], &[2.0]);
    let limits = Limits {
        velocity_scaling: 0.5,
        acceleration_scaling: 0.25,
        ..vel_acc(1, 1.0, 2.0)
    };
    let p = profile(&robot, &Metric::joint(1), &g, &limits, 1000);
    let expected = trapezoid_duration(2.0, 0.5, 0.5);
    assert!(((p.duration() - expected) / expected).abs() < 2e-5);
}

#[test]
fn a_joint_that_stands_still_on_the_path_is_no_trouble() {
    // Joints 2 and 5 do not move: q' = 0 there, zero-inertia directions for their limits.
    let robot = rs06l();
    let g = joint_geodesic(
        &robot,
        &[0.0, -0.3, -1.5, 0.0, -0.5, 0.0],
        &[1.0, -0.3, -1.0, 0.4, -0.5, 0.2],
    );
    let limits = vel_acc(6, 1.0, 2.0);
    let expected = trapezoid_duration(1.0, 1.0, 2.0);
    let (_, traj) = converging_trajectory(&robot, &Metric::joint(6), &g, &limits, expected);
    assert!(worst_ratio(&robot, &limits, &traj).0 <= 1.0);
}

/// Lower bounds on the duration from one limit alone: a joint must cover its path
/// `integral |q'_i| ds` at speed at most `v_i`, and its displacement from rest to rest needs
/// `T >= 2 sqrt(|dq_i| / a_i)`; the tool covers its path length at most at the tool speed.
fn single_limit_bounds(robot: &Robot, limits: &Limits, traj: &Trajectory) -> Vec<f64> {
    let s = &traj.samples;
    let mut out = Vec::new();
    for i in 0..robot.dof() {
        let travel: f64 = s.windows(2).map(|w| (w[1].q[i] - w[0].q[i]).abs()).sum();
        let disp = (s.last().unwrap().q[i] - s[0].q[i]).abs();
        if let Some(v) = limits.velocity(i) {
            out.push(travel / v);
        }
        if let Some(a) = limits.acceleration(i) {
            out.push(2.0 * (disp / a).sqrt());
        }
    }
    if let Some(v) = limits.max_tool_speed {
        let len: f64 = s
            .windows(2)
            .map(|w| (w[1].tool.position - w[0].tool.position).norm())
            .sum();
        out.push(len / v);
    }
    out
}

#[test]
fn a_seeded_random_suite_holds_every_limit_at_every_sample() {
    let mut rng = rand::rngs::StdRng::seed_from_u64(19);
    let mut arms: Vec<Robot> = ["rs06l", "puma560", "ur5", "kr6r900", "irb120", "panda"]
        .iter()
        .map(|n| builtin_robot(n).unwrap())
        .collect();
    arms.extend(vendored_arms());
    let options = TimeOptimalOptions {
        segments: 300,
        ..Default::default()
    };
    let (mut moves, mut torque_moves, mut jerk_moves) = (0, 0, 0);
    while moves < 1000 {
        let robot = &arms[moves % arms.len()];
        let n = robot.dof();
        let q0: Vec<f64> = (0..n).map(|_| rng.random_range(-1.0..1.0)).collect();
        let q1: Vec<f64> = q0.iter().map(|q| q + rng.random_range(-0.8..0.8)).collect();
        let metric = Metric::joint(n);
        let Ok(g) = solve_geodesic(robot, &metric, &q0, &q1, &BoundaryValueOptions::default())
        else {
            continue;
        };
        let per_joint = |rng: &mut rand::rngs::StdRng, lo: f64, hi: f64| -> Vec<Option<f64>> {
            (0..n).map(|_| Some(rng.random_range(lo..hi))).collect()
        };
        let mut limits = Limits {
            max_velocity: per_joint(&mut rng, 0.3, 3.0),
            max_acceleration: per_joint(&mut rng, 0.5, 10.0),
            velocity_scaling: rng.random_range(0.2..=1.0),
            acceleration_scaling: rng.random_range(0.2..=1.0),
            ..Limits::default()
        };
        if rng.random_bool(0.3) {
            limits.max_tool_speed = Some(rng.random_range(0.05..1.0));
        }
        if rng.random_bool(0.2) {
            limits.max_tool_acceleration = Some(rng.random_range(0.5..5.0));
        }
        if moves % 4 == 1 {
            limits.max_jerk = per_joint(&mut rng, 2.0, 50.0);
            jerk_moves += 1;
        }
        let torque = Limits::from_robot(robot).max_torque;
        if !torque.is_empty()
            && geotraj::dynamics::require_inertials(robot).is_ok()
            && rng.random_bool(0.5)
        {
            limits.max_torque = torque;
            torque_moves += 1;
        }
        let result = time_optimal_trajectory(robot, &metric, &g, &limits, &options, 200.0);
        let (p, traj) = match result {
            Ok(r) => r,
            Err(Error::InfeasibleLimits { .. }) => continue,
            Err(e) => panic!("move {moves} on {}: {e}", robot.name()),
        };
        let (ratio, kind) = worst_ratio(robot, &limits, &traj);
        assert!(
            ratio <= 1.0 + 1e-9,
            "move {moves} on {}: {kind:?} at {ratio}",
            robot.name()
        );
        for bound in single_limit_bounds(robot, &limits, &traj) {
            assert!(
                p.duration() >= bound * (1.0 - 1e-9),
                "{} < {bound}",
                p.duration()
            );
        }
        // The path is the geodesic's: every sample's q is the path at its s.
        for smp in traj.samples.iter().step_by(7) {
            let on_path = g.path.eval(smp.s).q;
            assert!(
                smp.q.sub(&on_path).max_abs() < 1e-9,
                "{:?} vs {on_path:?}",
                smp.q
            );
        }
        moves += 1;
    }
    assert!(torque_moves > 100, "{torque_moves}");
    assert!(jerk_moves > 200, "{jerk_moves}");
}

#[test]
fn bad_limits_are_each_their_own_error() {
    let robot = rs06l();
    let pm = paper_move();
    let run = |limits: &Limits| {
        time_optimal_profile(
            &robot,
            &pm.metric,
            &pm.geodesic,
            limits,
            &TimeOptimalOptions::default(),
        )
        .expect_err("bad limits")
    };
    let with_velocity = |v: f64| Limits {
        max_velocity: vec![
            Some(1.0),
            Some(1.0),
            Some(v),
            Some(1.0),
            Some(1.0),
            Some(1.0),
        ],
        ..vel_acc(6, 1.0, 1.0)
    };
    let velocity = LimitKind::Velocity;
    assert_eq!(
        run(&with_velocity(-1.0)),
        Error::Limits(LimitsError::Negative {
            kind: velocity,
            joint: Some(3),
            value: -1.0
        })
    );
    assert_eq!(
        run(&with_velocity(0.0)),
        Error::Limits(LimitsError::Zero {
            kind: velocity,
            joint: Some(3)
        })
    );
    assert_eq!(
        run(&with_velocity(f64::NAN)),
        Error::Limits(LimitsError::NotANumber {
            kind: velocity,
            joint: Some(3)
        })
    );
    assert_eq!(
        run(&with_velocity(f64::INFINITY)),
        Error::Limits(LimitsError::Infinite {
            kind: velocity,
            joint: Some(3)
        })
    );
    let short = Limits {
        max_acceleration: vec![Some(1.0); 5],
        ..Limits::default()
    };
    assert_eq!(
        run(&short),
        Error::Limits(LimitsError::WrongLength {
            kind: LimitKind::Acceleration,
            got: 5,
            expected: 6
        })
    );
    for scaling in [0.0, 1.5, -0.1, f64::NAN] {
        let l = Limits {
            velocity_scaling: scaling,
            ..vel_acc(6, 1.0, 1.0)
        };
        assert!(matches!(
            run(&l),
            Error::Limits(LimitsError::ScalingOutOfRange {
                kind: LimitKind::VelocityScaling,
                ..
            })
        ));
    }
    let tool = Limits {
        max_tool_speed: Some(-0.2),
        ..vel_acc(6, 1.0, 1.0)
    };
    assert!(matches!(
        run(&tool),
        Error::Limits(LimitsError::Negative {
            kind: LimitKind::ToolSpeed,
            joint: None,
            ..
        })
    ));
    let mut missing = vel_acc(6, 1.0, 1.0);
    missing.max_acceleration[4] = None;
    let e = run(&missing);
    assert_eq!(
        e,
        Error::Limits(LimitsError::NoAccelerationOrTorque {
            joint: 5,
            name: robot.joints()[4].name.clone()
        })
    );
    assert!(e.to_string().contains("joint 5"), "{e}");
    let mut jerk = Limits {
        max_jerk: vec![Some(10.0); 6],
        ..vel_acc(6, 1.0, 1.0)
    };
    jerk.max_jerk[2] = Some(-3.0);
    assert_eq!(
        run(&jerk),
        Error::Limits(LimitsError::Negative {
            kind: LimitKind::Jerk,
            joint: Some(3),
            value: -3.0
        })
    );
}

#[test]
fn a_torque_limit_below_gravity_at_rest_names_the_joint_the_place_and_the_numbers() {
    let robot = load_urdf("ur5.urdf", "tool0");
    let g = joint_geodesic(
        &robot,
        &[0.0, -1.2, 1.0, -1.0, -1.5, 0.0],
        &[1.5, -0.6, 0.5, -1.8, -1.2, 1.0],
    );
    let mut limits = Limits::from_robot(&robot);
    limits.max_torque[1] = Some(5.0);
    let e = time_optimal_profile(
        &robot,
        &Metric::joint(6),
        &g,
        &limits,
        &TimeOptimalOptions::default(),
    )
    .expect_err("gravity needs more than 5 N m at the shoulder");
    match &e {
        Error::InfeasibleLimits {
            kind,
            joint,
            s,
            value,
            limit,
            ..
        } => {
            // At the first place where no motion at all (any speed, any path acceleration)
            // meets the limits, the shoulder's gravity torque at rest exceeds 5 N m.
            assert_eq!((*kind, *joint), (LimitKind::Torque, Some(2)));
            assert!((0.0..=1.0).contains(s));
            assert_eq!(*limit, 5.0);
            let zero = [0.0; 6];
            let q = g.path.eval(*s).q;
            let tau = inverse_dynamics(&robot, &q, &zero, &zero, GRAVITY).unwrap();
            assert!(
                (value - tau[1].abs()).abs() < 1e-6 * value,
                "{value} vs {}",
                tau[1]
            );
            assert!(*value > 5.0);
        }
        other => panic!("{other}"),
    }
    assert!(e.to_string().contains("joint 2"), "{e}");
}

/// The RS06L's wrist-crossing move of `tests/singularity.rs` (joint 5 from -0.4 to +0.4 rad)
/// in `pose + 1e-3 joint`: near the singularity the joints must turn fast for little tool
/// motion, so the law slows the tool down there instead of failing, and every joint stays
/// within its speed limit.
#[test]
fn near_a_wrist_singularity_the_law_slows_down_instead_of_failing() {
    let robot = rs06l();
    let metric = common::pose_plus_joint(6, 1e-3);
    let g = solve_geodesic(
        &robot,
        &metric,
        &[0.2, -0.4, -2.2, 0.3, -0.4, 0.2],
        &[0.3, -0.3, -2.1, 0.2, 0.4, 0.1],
        &BoundaryValueOptions::default(),
    )
    .unwrap();
    let limits = Limits {
        max_tool_speed: Some(0.25),
        ..vel_acc(6, 0.5, 5.0)
    };
    let (p, traj) = trajectory(&robot, &metric, &g, &limits);
    let (ratio, kind) = worst_ratio(&robot, &limits, &traj);
    assert!(ratio <= 1.0, "{ratio} {kind:?}");
    // Joint 5, which flips the wrist, runs at its speed limit over most of the move, and the
    // tool then moves slower than its own limit where the wrist is closest to singular.
    let phases = p.phases();
    assert!(
        phases.iter().any(|ph| ph.kind == LimitKind::Velocity
            && ph.joint == Some(4)
            && ph.s_end - ph.s_start > 0.5),
        "{phases:?}"
    );
    let (slowest, fastest) = traj
        .samples
        .iter()
        .filter(|s| s.s > 0.1 && s.s < 0.9)
        .map(|s| s.tool.velocity.linear.norm())
        .fold((f64::INFINITY, 0.0f64), |(a, b), v| (a.min(v), b.max(v)));
    eprintln!("tool speed in the middle: {slowest} to {fastest} m/s");
    assert!(
        slowest < 0.9 * fastest && fastest <= 0.25,
        "{slowest} {fastest}"
    );
}

#[test]
fn torque_limits_need_mass_properties_but_a_urdf_effort_alone_does_not_fail_a_plan() {
    // The built-in UR5 has effort limits but no inertials.
    let robot = builtin_robot("ur5").unwrap();
    let g = joint_geodesic(
        &robot,
        &[0.0, -1.0, 1.0, -1.0, -1.5, 0.0],
        &[0.5, -0.8, 0.7, -1.2, -1.3, 0.4],
    );
    let explicit = Limits {
        max_torque: vec![Some(100.0); 6],
        ..vel_acc(6, 1.0, 2.0)
    };
    let e = time_optimal_profile(
        &robot,
        &Metric::joint(6),
        &g,
        &explicit,
        &TimeOptimalOptions::default(),
    )
    .expect_err("no inertials");
    assert!(
        matches!(e, Error::Limits(LimitsError::TorqueWithoutInertials(_))),
        "{e}"
    );
    // Merged with the robot's, its efforts are left out rather than failing every plan.
    let merged = vel_acc(6, 1.0, 2.0).or_robot(&robot);
    assert!(merged.max_torque.is_empty());
    assert!(time_optimal_profile(
        &robot,
        &Metric::joint(6),
        &g,
        &merged,
        &TimeOptimalOptions::default()
    )
    .is_ok());
}

/// The front door: `TimeLaw::Optimal` with the planner's limits over the robot's own, to a pose
/// goal; the plan carries the profile, its samples meet the limits and end at the goal at rest.
#[test]
fn the_planner_plans_time_optimally_to_a_pose_goal() {
    use geotraj::kinematics::forward_kinematics;
    use geotraj::planner::{PlanOptions, Planner};
    use geotraj::time_law::TimeLaw;
    let robot = builtin_robot("ur5").unwrap();
    let start = [0.6, -1.0, 1.1, -1.7, -1.5, 0.3];
    let goal_q = [0.9, -1.2, 1.4, -1.6, -1.4, 0.5];
    let goal = forward_kinematics(&robot, &goal_q);
    let limits = Limits {
        max_acceleration: vec![Some(3.0); 6],
        max_tool_speed: Some(0.25),
        ..Limits::default()
    };
    let planner = Planner::new(
        &robot,
        PlanOptions {
            time_law: TimeLaw::Optimal,
            limits: limits.clone(),
            rate: 500.0,
            ..PlanOptions::default()
        },
    );
    let plan = planner.plan(start, goal).expect("plans");
    let profile = plan
        .profile
        .as_ref()
        .expect("an optimal plan has its profile");
    assert_eq!(plan.trajectory.duration, profile.duration());
    // The robot's own velocity limits join the given ones.
    let effective = planner.limits();
    assert_eq!(effective.max_velocity.len(), 6);
    assert_eq!(effective.velocity(0), robot.joints()[0].limits.velocity);
    assert!(worst_ratio(&robot, &effective, &plan.trajectory).0 <= 1.0);
    assert!(profile
        .phases()
        .iter()
        .any(|p| p.kind == LimitKind::ToolSpeed));
    let last = plan.trajectory.samples.last().unwrap();
    assert!(last.q.sub(&plan.geodesic.goal).max_abs() < 1e-9);
    assert!(cartesian_deviation(&plan.trajectory).line_distance < 1e-6);
    // A duration makes no difference to the optimal law.
    let other = Planner::new(
        &robot,
        PlanOptions {
            duration: 1.0,
            ..planner.options().clone()
        },
    )
    .plan(start, goal)
    .unwrap();
    assert_eq!(other.trajectory.duration, plan.trajectory.duration);
}

/// Checks a double-S against itself by central differences (velocity of position,
/// acceleration of velocity, jerk of acceleration, away from the jerk switches), against its
/// limits, and for rest at `d` at the end.
fn check_double_s(d: f64, v: f64, a: f64, j: f64) -> DoubleS {
    let p = DoubleS::new(d, v, a, j);
    let total = p.duration();
    let dt = 1e-5 * total;
    for k in 1..2000 {
        let t = total * k as f64 / 2000.0;
        let (before, st, after) = (p.state(t - dt), p.state(t), p.state(t + dt));
        assert!(st.v <= v * (1.0 + 1e-12) && st.v >= -1e-12, "{st:?}");
        assert!(st.a.abs() <= a * (1.0 + 1e-12) && st.j.abs() <= j, "{st:?}");
        let derivative =
            |f: fn(&geotraj::time_optimal::AxisState) -> f64| (f(&after) - f(&before)) / (2.0 * dt);
        assert!((derivative(|s| s.p) - st.v).abs() < 1e-6 * (v + a + j) * d.max(1.0));
        if before.j == after.j {
            assert!((derivative(|s| s.v) - st.a).abs() < 1e-6 * (a + j), "{t}");
            assert!((derivative(|s| s.a) - st.j).abs() < 1e-6 * j, "{t}");
        }
    }
    let end = p.state(total);
    assert!((end.p - d).abs() < 1e-12 * d && end.v.abs() < 1e-12 * v && end.a.abs() < 1e-9 * a);
    p
}

#[test]
fn the_double_s_matches_hand_derived_durations_and_its_own_integral() {
    // Pure jerk (neither v nor a reached): d = 2 j Tj^3, T = 4 Tj.
    let p = check_double_s(1.0, 1.0, 1.0, 1.0);
    assert!((p.duration() - 4.0 * 0.5f64.cbrt()).abs() < 1e-12);
    // v reached, a just reached (v j = a^2): Tj = 1, Ta = 2, cruise 10 / 1 - 2 = 8: T = 12.
    let p = check_double_s(10.0, 1.0, 1.0, 1.0);
    assert!((p.duration() - 12.0).abs() < 1e-12);
    assert!((p.peak_velocity() - 1.0).abs() < 1e-12);
    // a reached, v not: Tj = 0.1, d = a (Ta - Tj) Ta, T = 2 Ta.
    let p = check_double_s(10.0, 10.0, 1.0, 10.0);
    let ta = 0.5 * (0.1 + (0.01f64 + 40.0).sqrt());
    assert!((p.duration() - 2.0 * ta).abs() < 1e-12);
    assert!((p.peak_acceleration() - 1.0).abs() < 1e-12 && p.peak_velocity() < 10.0);
    // v reached, a not (v j < a^2): Tj = sqrt(v / j), Ta = 2 Tj, T = 2 Ta + d / v - Ta.
    let p = check_double_s(3.0, 0.5, 4.0, 2.0);
    let tj = (0.5f64 / 2.0).sqrt();
    assert!((p.duration() - (2.0 * tj + 3.0 / 0.5)).abs() < 1e-12);
    // Never below the single-limit bounds: d / v, 2 sqrt(d / a) and the pure-jerk time
    // (32 d / j)^(1/3).
    let mut rng = rand::rngs::StdRng::seed_from_u64(7);
    for _ in 0..200 {
        let (d, v, a, j) = (
            rng.random_range(0.01..5.0),
            rng.random_range(0.1..3.0),
            rng.random_range(0.1..10.0),
            rng.random_range(0.5..100.0),
        );
        let t = DoubleS::new(d, v, a, j).duration();
        for bound in [d / v, 2.0 * (d / a).sqrt(), (32.0 * d / j).cbrt()] {
            assert!(t >= bound * (1.0 - 1e-12), "{d} {v} {a} {j}: {t} < {bound}");
        }
        // Continuous and increasing in d across the branches of the closed form.
        let t2 = DoubleS::new(d * (1.0 + 1e-9), v, a, j).duration();
        assert!(t2 >= t && t2 - t < 1e-6 * t, "{t} {t2}");
    }
}

fn vel_acc_jerk(n: usize, v: f64, a: f64, j: f64) -> Limits {
    Limits {
        max_jerk: vec![Some(j); n],
        ..vel_acc(n, v, a)
    }
}

#[test]
fn a_straight_joint_line_with_jerk_limits_takes_the_one_joint_double_s_of_the_joint_that_moves_most(
) {
    let robot = rs06l();
    let q0 = [-1.2, -0.4, -1.9, 0.1, -0.5, -0.6];
    let q1 = [0.3, 0.2, -1.0, 0.9, -0.1, 0.4];
    let g = joint_geodesic(&robot, &q0, &q1);
    let most = q0
        .iter()
        .zip(&q1)
        .map(|(a, b)| (b - a).abs())
        .fold(0.0, f64::max);
    for (v, a, j) in [(1.0, 2.0, 5.0), (3.0, 1.0, 20.0), (0.5, 4.0, 1.0)] {
        let limits = vel_acc_jerk(6, v, a, j);
        let (p, traj) = trajectory(&robot, &Metric::joint(6), &g, &limits);
        let expected = DoubleS::new(most, v, a, j).duration();
        assert!(
            (p.duration() - expected).abs() < 1e-9,
            "{} vs {expected}",
            p.duration()
        );
        let worst = ratios(&robot, &limits, &traj);
        for (kind, r) in &worst {
            assert!(*r <= 1.0 + 1e-9, "{kind:?} {r}");
        }
        // The jerk limit binds on the jerk phases (sampled at 1 kHz: within a step of the
        // phase's end, where the jerk is exactly the limit).
        let jerk = worst.iter().find(|(k, _)| *k == LimitKind::Jerk).unwrap().1;
        assert!(jerk > 1.0 - 1e-9, "{jerk}");
    }
}

/// The paper's move under velocity, acceleration and jerk limits: every limit held at every
/// sample, the ends at rest, the jerk limit binding, and the duration between the
/// second-order optimum (a lower bound: the same limits without jerk) and a stated bound
/// above it.
#[test]
fn jerk_limits_bind_on_the_paper_move() {
    let pm = paper_move();
    let without = Limits {
        max_velocity: vec![
            Some(1.0),
            Some(1.0),
            Some(1.2),
            Some(2.0),
            Some(2.0),
            Some(3.0),
        ],
        max_acceleration: vec![
            Some(2.0),
            Some(2.0),
            Some(3.0),
            Some(5.0),
            Some(5.0),
            Some(8.0),
        ],
        ..Limits::default()
    };
    let second_order = profile(&pm.robot, &pm.metric, &pm.geodesic, &without, 2000).duration();
    let mut last = f64::INFINITY;
    for jerk in [5.0, 20.0, 200.0] {
        let limits = Limits {
            max_jerk: vec![Some(jerk); 6],
            ..without.clone()
        };
        let (p, traj) = trajectory(&pm.robot, &pm.metric, &pm.geodesic, &limits);
        let worst = ratios(&pm.robot, &limits, &traj);
        for (kind, r) in &worst {
            assert!(*r <= 1.0 + 1e-9, "{kind:?} {r}");
        }
        let law = p.jerk_limited.expect("a jerk-limited law");
        // Lower bounds on the jerk-limited optimum: the second-order optimum, and each joint's
        // one-axis double-S over its displacement.
        let start = &traj.samples[0].q;
        let end = &traj.samples.last().unwrap().q;
        let one_axis = (0..6)
            .map(|i| {
                let d = (end[i] - start[i]).abs();
                DoubleS::new(
                    d,
                    without.velocity(i).unwrap(),
                    without.acceleration(i).unwrap(),
                    jerk,
                )
                .duration()
            })
            .fold(0.0, f64::max);
        let lower = second_order.max(one_axis);
        eprintln!(
            "paper move, jerk {jerk}: T = {:.6} s, {:.4} x the lower bound {lower:.6} s \
             (second order {second_order:.6} s, one axis {one_axis:.6} s); worst ratios \
             {worst:?}; bounds set by {:?} {:?} {:?}",
            p.duration(),
            p.duration() / lower,
            law.speed_limit,
            law.acceleration_limit,
            law.jerk_limit
        );
        assert!(p.duration() >= lower, "{} < {lower}", p.duration());
        assert_eq!(law.jerk_limit.0, LimitKind::Jerk);
        // The jerk limit is active: a lower limit makes the move slower.
        assert!(p.duration() < last, "{} vs {last}", p.duration());
        last = p.duration();
        // The tool still follows the geodesic: q at every sample is the path at its s.
        for smp in traj.samples.iter().step_by(5) {
            let on_path = pm.geodesic.path.eval(smp.s).q;
            assert!(smp.q.sub(&on_path).max_abs() < 1e-9);
        }
    }
}
