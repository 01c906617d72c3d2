//! Singularities: the weighted singular values against a reference SVD and the metric tensor,
//! the wrist / elbow / shoulder classification against closed forms and the Jacobian's rank,
//! and the move through the RS06L's wrist singularity (plain pose metric: a named error;
//! regularized: a bounded-speed trajectory).

use geotraj::geodesic::{path_length, solve_geodesic, BoundaryValueOptions, Guards};
use geotraj::ik::{AnalyticIkOptions, SphericalWristArm};
use geotraj::kinematics::{
    chain_frames, classify_singularity, jacobian, spherical_wrist_measures,
    weighted_singular_values, SingularityKind, TwistWeights,
};
use geotraj::metric::{metric_tensor, Metric};
use geotraj::robot::builtin::{builtin_robot, rs06l};
use geotraj::robot::dh::{robot_from_dh, DhConvention, DhRow};
use geotraj::robot::{JointKind, JointLimits};
use geotraj::trajectory::{
    cartesian_deviation, check_limits, peak_joint_values, sample_trajectory, SamplingOptions,
};
use geotraj::{Error, Robot};
use nalgebra::{DMatrix, Vector3};
use rand::rngs::StdRng;
use rand::{RngExt, SeedableRng};
use std::f64::consts::FRAC_PI_2;

mod common;
use common::pose_plus_joint;

/// The wrist-crossing move of the brief: joint 5 goes from -0.4 to +0.4 rad, so every path
/// between the two configurations crosses the wrist singularity q5 = 0 (the wrist branch
/// flips), and the straight tool line from the start runs into it.
const CROSS_FROM: [f64; 6] = [0.2, -0.4, -2.2, 0.3, -0.4, 0.2];
const CROSS_TO: [f64; 6] = [0.3, -0.3, -2.1, 0.2, 0.4, 0.1];

/// Stated bound on the regularized crossing's peak joint speed over 5 s (rad/s); the plain
/// pose metric exceeds 17 rad/s before its integration is stopped (85 rad per unit path
/// parameter).
const CROSSING_SPEED_BOUND: f64 = 0.5;

/// The singular values of the 6 x n matrix `W^{1/2} J` by nalgebra's dynamic SVD, descending.
fn reference_singular_values(robot: &Robot, q: &[f64], w: TwistWeights) -> Vec<f64> {
    let rows = jacobian(&chain_frames(robot, q)).to_rows();
    let n = robot.dof();
    let m = DMatrix::from_fn(6, n, |r, c| {
        let k = if r < 3 { w.linear } else { w.angular };
        k.sqrt() * rows[r][c]
    });
    let mut s: Vec<f64> = m
        .svd(false, false)
        .singular_values
        .iter()
        .copied()
        .collect();
    s.sort_by(|a, b| b.total_cmp(a));
    s
}

fn four_joint_arm() -> Robot {
    let rows: Vec<DhRow> = [
        (0.0, 0.0, 0.3),
        (FRAC_PI_2, 0.1, 0.0),
        (0.0, 0.4, 0.0),
        (-FRAC_PI_2, 0.0, 0.3),
    ]
    .iter()
    .enumerate()
    .map(|(i, &(alpha, a, d))| DhRow {
        name: format!("j{}", i + 1),
        kind: JointKind::Revolute,
        alpha,
        a,
        d,
        theta_offset: 0.0,
        limits: JointLimits::position(-3.0, 3.0),
    })
    .collect();
    robot_from_dh(
        "four",
        "test",
        DhConvention::Modified,
        &rows,
        Default::default(),
    )
    .unwrap()
}

#[test]
fn weighted_singular_values_match_a_reference_svd() {
    let mut rng = StdRng::seed_from_u64(41);
    for robot in [rs06l(), builtin_robot("panda").unwrap(), four_joint_arm()] {
        let n = robot.dof();
        for _ in 0..20 {
            let q: Vec<f64> = (0..n).map(|_| rng.random_range(-2.5..2.5)).collect();
            for w in [TwistWeights::pose(1e-3), TwistWeights::pose(1.0)] {
                let ours =
                    weighted_singular_values(&jacobian(&chain_frames(&robot, &q)), w).unwrap();
                let reference = reference_singular_values(&robot, &q, w);
                assert_eq!(ours.count, n.min(6));
                assert_eq!(reference.len(), n.min(6));
                for (k, r) in reference.iter().enumerate() {
                    assert!(
                        (ours.values[k] - r).abs() <= 1e-12 * reference[0],
                        "{} q = {q:?}: value {k}: {} vs {r}",
                        robot.name(),
                        ours.values[k]
                    );
                }
                assert_eq!(ours.smallest, ours.values[ours.count - 1]);
                // The weakest direction is a unit vector that W^{1/2} J nearly misses:
                // |(W^{1/2} J)^T u| = sigma_min.
                let u = ours.weakest_direction;
                let unit: f64 = u.iter().map(|x| x * x).sum::<f64>().sqrt();
                assert!((unit - 1.0).abs() < 1e-12);
                let jac = jacobian(&chain_frames(&robot, &q));
                let (sl, sa) = (w.linear.sqrt(), w.angular.sqrt());
                let image: f64 = (0..n)
                    .map(|j| {
                        let c = sl * jac.linear[j].dot(&Vector3::new(u[0], u[1], u[2]))
                            + sa * jac.angular[j].dot(&Vector3::new(u[3], u[4], u[5]));
                        c * c
                    })
                    .sum::<f64>()
                    .sqrt();
                assert!(
                    (image - ours.smallest).abs() <= 1e-10 * reference[0],
                    "{image} vs {}",
                    ours.smallest
                );
            }
        }
    }
}

#[test]
fn the_smallest_singular_value_squared_is_the_smallest_eigenvalue_of_the_pose_metric() {
    let robot = rs06l();
    let mut rng = StdRng::seed_from_u64(7);
    for _ in 0..20 {
        let q: Vec<f64> = (0..6).map(|_| rng.random_range(-2.5..2.5)).collect();
        let g = metric_tensor(&robot, &Metric::pose(1e-3), &q);
        let g = DMatrix::from_fn(6, 6, |r, c| g.get(r, c));
        let eig = g.symmetric_eigen().eigenvalues;
        let lo = eig.iter().copied().fold(f64::INFINITY, f64::min);
        let hi = eig.iter().copied().fold(0.0, f64::max);
        let s = weighted_singular_values(
            &jacobian(&chain_frames(&robot, &q)),
            TwistWeights::pose(1e-3),
        )
        .unwrap();
        assert!(
            (s.smallest * s.smallest - lo).abs() <= 1e-9 * hi,
            "{} vs {lo}",
            s.smallest * s.smallest
        );
    }
}

#[test]
fn the_rs06l_wrist_angle_is_joint_5() {
    // Axes 4 and 5 and axes 5 and 6 are perpendicular, so axes 4 and 6 make the angle q5.
    let robot = rs06l();
    let arm = SphericalWristArm::new(&robot, &AnalyticIkOptions::default()).unwrap();
    let mut rng = StdRng::seed_from_u64(3);
    for _ in 0..20 {
        let mut q: Vec<f64> = (0..6).map(|_| rng.random_range(-2.5..2.5)).collect();
        q[4] = rng.random_range(-1.5..1.5);
        let m = spherical_wrist_measures(arm.wrist(), &chain_frames(&robot, &q));
        assert!(
            (m.wrist_angle - q[4].abs()).abs() < 1e-12,
            "{m:?} q5 = {}",
            q[4]
        );
        assert!((m.wrist_sine - q[4].sin().abs()).abs() < 1e-12);
        // No shoulder offset: the shoulder measure is the wrist centre's distance from axis 1
        // (the world z axis through the origin).
        let c = m.wrist_centre;
        assert!((m.shoulder_distance - c.x.hypot(c.y)).abs() < 1e-12);
    }
    let q = [0.3, -0.5, -2.0, 0.7, 2e-4, -0.4];
    let p = classify_singularity(&robot, &q, TwistWeights::pose(1e-3)).unwrap();
    assert_eq!(p.kind, SingularityKind::Wrist);
    assert!((p.closeness - 2e-4).abs() < 1e-12, "{p:?}");
}

/// Bisection for a root of `f` on `[a, b]` (a sign change).
fn bisect(mut a: f64, mut b: f64, f: impl Fn(f64) -> f64) -> f64 {
    let fa = f(a);
    assert!(fa * f(b) < 0.0, "no sign change on [{a}, {b}]");
    for _ in 0..200 {
        let m = 0.5 * (a + b);
        if (f(m) > 0.0) == (fa > 0.0) {
            a = m;
        } else {
            b = m;
        }
    }
    0.5 * (a + b)
}

/// The unweighted Jacobian's smallest singular value (L = 1 m): zero at every singularity.
fn sigma_min(robot: &Robot, q: &[f64]) -> f64 {
    weighted_singular_values(&jacobian(&chain_frames(robot, q)), TwistWeights::pose(1.0))
        .unwrap()
        .smallest
}

#[test]
fn elbow_and_shoulder_singularities_of_the_rs06l_are_found_and_the_jacobian_agrees() {
    let robot = rs06l();
    let arm = SphericalWristArm::new(&robot, &AnalyticIkOptions::default()).unwrap();
    let centre = |q: &[f64]| {
        let f = chain_frames(&robot, q);
        f.tool
            .transform_point(&arm.wrist_centre_in_tool().into())
            .coords
    };
    // Elbow: the signed elbow angle (axis 2 seen from axis 3 against the wrist centre)
    // changes sign where the arm is stretched.
    let signed_elbow = |q3: f64| {
        let q = [0.2, -0.6, q3, 0.4, 0.8, 0.1];
        let f = chain_frames(&robot, &q);
        let (w2, p2, p3) = (f.axis[1], f.joint_origin[1], f.joint_origin[2]);
        w2.dot(&(p2 - p3).cross(&(centre(&q) - p3)))
    };
    let mut found = 0;
    for (a, b) in [(-3.0, -0.5), (-0.5, 0.5), (0.5, 3.0)] {
        if signed_elbow(a) * signed_elbow(b) >= 0.0 {
            continue;
        }
        found += 1;
        let q3 = bisect(a, b, signed_elbow);
        let q = [0.2, -0.6, q3, 0.4, 0.8, 0.1];
        let p = classify_singularity(&robot, &q, TwistWeights::pose(1e-3)).unwrap();
        assert_eq!(p.kind, SingularityKind::Elbow, "q3 = {q3}: {p:?}");
        assert!(p.closeness < 1e-9, "{p:?}");
        assert!(sigma_min(&robot, &q) < 1e-9, "J is singular at the elbow");
        // Away from it the Jacobian is fine and the elbow is not the nearest.
        let mut away = q;
        away[2] += 0.5;
        assert!(sigma_min(&robot, &away) > 1e-3);
    }
    assert!(found >= 1, "the elbow's signed angle changes sign over q3");
    // Shoulder: the wrist centre crosses axis 1 as q2 varies (the arm reaches over the top).
    let q_of = |q2: f64| [0.2, q2, -1.2, 0.4, 0.8, 0.1];
    let signed_shoulder = |q2: f64| {
        let q = q_of(q2);
        let f = chain_frames(&robot, &q);
        let normal = f.axis[0].cross(&f.axis[1]).normalize();
        normal.dot(&(centre(&q) - f.joint_origin[0]))
    };
    let grid: Vec<f64> = (0..=60).map(|k| -3.0 + 0.1 * k as f64).collect();
    let pair = grid
        .windows(2)
        .find(|w| signed_shoulder(w[0]) * signed_shoulder(w[1]) < 0.0)
        .expect("the wrist centre crosses axis 1");
    let q2 = bisect(pair[0], pair[1], signed_shoulder);
    let q = q_of(q2);
    let p = classify_singularity(&robot, &q, TwistWeights::pose(1e-3)).unwrap();
    assert_eq!(p.kind, SingularityKind::Shoulder, "{p:?}");
    assert!(p.closeness < 1e-9, "{p:?}");
    let c = centre(&q);
    assert!(c.x.hypot(c.y) < 1e-9, "on axis 1");
    assert!(
        sigma_min(&robot, &q) < 1e-9,
        "J is singular at the shoulder"
    );
}

#[test]
fn other_arms_get_the_generic_kind_with_the_smallest_singular_value() {
    let robot = builtin_robot("panda").unwrap();
    let q = [0.1, -0.3, 0.2, -1.8, 0.3, 1.6, 0.4];
    let w = TwistWeights::pose(1e-3);
    let p = classify_singularity(&robot, &q, w).unwrap();
    assert_eq!(p.kind, SingularityKind::Other);
    let reference = reference_singular_values(&robot, &q, w);
    assert!((p.closeness - reference[5]).abs() <= 1e-12 * reference[0]);
    assert!((p.sine - reference[5] / reference[0]).abs() < 1e-12);
    // The Panda stretched straight up (q = 0 but q4 = 0) loses a direction: sigma_min = 0.
    let straight = [0.0; 7];
    assert!(sigma_min(&robot, &straight) < 1e-9);
    assert!(sigma_min(&robot, &q) > 1e-2);
}

#[test]
fn the_plain_pose_metric_names_the_wrist_singularity_the_straight_line_meets() {
    let robot = rs06l();
    let err = solve_geodesic(
        &robot,
        &Metric::pose(1e-3),
        &CROSS_FROM,
        &CROSS_TO,
        &BoundaryValueOptions::default(),
    )
    .unwrap_err();
    let message = err.to_string();
    let Error::Singularity {
        kind,
        closeness,
        s,
        q,
        tool_position,
        sigma_min,
        straight_line,
        regularized,
        cause,
    } = err
    else {
        panic!("expected a singularity, got {err:?}");
    };
    assert_eq!(kind, SingularityKind::Wrist);
    assert!(straight_line && !regularized);
    assert!(s > 0.3 && s < 0.7, "the line meets it mid-move: s = {s}");
    // Close: the axes are within 0.02 rad of aligned, joint 5 near 0 (mod pi).
    assert!(closeness < 0.02, "{closeness}");
    assert!(q[4].sin().abs() < 0.02, "q5 = {}", q[4]);
    let p = chain_frames(&robot, &q).tool_position();
    assert_eq!(tool_position, [p.x, p.y, p.z]);
    // The tool is on the straight line between the end poses, where s says.
    let p0 = chain_frames(&robot, &CROSS_FROM).tool_position();
    let p1 = chain_frames(&robot, &CROSS_TO).tool_position();
    assert!((p - (p0 + s * (p1 - p0))).norm() < 1e-6, "off the line");
    assert!(sigma_min < 0.02);
    assert!(matches!(
        *cause,
        Error::Runaway { .. } | Error::SingularMetric { .. }
    ));
    for word in [
        "wrist singularity",
        "straight tool line",
        "pose + lambda * joint",
    ] {
        assert!(message.contains(word), "{word:?} missing from: {message}");
    }
}

#[test]
fn the_regularized_metric_crosses_the_wrist_singularity_with_bounded_joint_speed() {
    let robot = rs06l();
    let lambda: f64 = 1e-3;
    let metric = pose_plus_joint(6, 1e-3);
    let g = solve_geodesic(
        &robot,
        &metric,
        &CROSS_FROM,
        &CROSS_TO,
        &BoundaryValueOptions::default(),
    )
    .unwrap();
    assert!(g.report.residual <= 1e-10);
    assert!(g.path.end().q.sub(&g.goal).max_abs() <= 1e-10);
    // It does go through: q5 changes sign along the path.
    let q5: Vec<f64> = (0..=100)
        .map(|k| g.path.eval(k as f64 / 100.0).q[4])
        .collect();
    assert!(q5[0] < 0.0 && q5[100] > 0.0);
    let sampling = SamplingOptions::uniform(5.0, 200.0);
    let traj = sample_trajectory(&robot, &metric, &g, &sampling, &Guards::default()).unwrap();
    let peaks = peak_joint_values(&traj);
    assert!(
        peaks.velocity.0 < CROSSING_SPEED_BOUND,
        "peak joint speed {} rad/s",
        peaks.velocity.0
    );
    // The theorem behind the bound: lambda |v|^2 <= |v|_G^2 = length^2 (per unit path
    // parameter), so |v| <= length / sqrt(lambda).
    let (length, _) = path_length(&robot, &metric, &g.path);
    assert!(peaks.velocity.0 * sampling.duration <= length / lambda.sqrt());
    // How far it leaves the line: the position stays on it, the orientation yields.
    let dev = cartesian_deviation(&traj);
    assert!(dev.line_distance < 1e-6, "{dev:?}");
    assert!(dev.orientation < 2e-2, "{dev:?}");
    check_limits(&robot, &traj).unwrap();
}
