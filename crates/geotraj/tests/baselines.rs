//! The traditional methods against the geodesic on the paper's move: the joint-space methods
//! leave the straight line by centimetres, the Cartesian line + IK is the geodesic (docs/design.md
//! section 4), and each baseline's own numbers are checked against closed forms.

use geotraj::baselines::{
    cartesian_line, joint_linear, joint_quintic, sampled_path_length, CartesianLineOptions,
};
use geotraj::error::LineBreak;
use geotraj::geodesic::{path_length, Guards};
use geotraj::kinematics::forward_kinematics;
use geotraj::metric::Metric;
use geotraj::paper::{DURATION, TABLE3_GOAL, TABLE3_START};
use geotraj::robot::builtin::rs06l;
use geotraj::trajectory::{
    cartesian_deviation, peak_joint_values, sample_trajectory, SamplingOptions, Trajectory,
};
use geotraj::Error;
use nalgebra::{IsometryMatrix3, Translation3};

mod common;
use common::{paper_move, PaperMove};

fn geodesic_trajectory(rate: f64) -> Trajectory {
    let PaperMove {
        robot,
        metric,
        geodesic: g,
    } = paper_move();
    sample_trajectory(
        &robot,
        &metric,
        &g,
        &SamplingOptions::uniform(DURATION, rate),
        &Guards::default(),
    )
    .unwrap()
}

#[test]
fn on_the_papers_move_only_the_geodesic_and_the_cartesian_line_stay_on_the_line() {
    let robot = rs06l();
    let rate = 200.0;
    let geodesic = geodesic_trajectory(rate);
    let linear = joint_linear(&robot, &TABLE3_START, &TABLE3_GOAL, DURATION, rate).unwrap();
    let quintic = joint_quintic(&robot, &TABLE3_START, &TABLE3_GOAL, DURATION, rate).unwrap();
    let goal = forward_kinematics(&robot, &TABLE3_GOAL);
    let line = cartesian_line(
        &robot,
        &TABLE3_START,
        &goal,
        &SamplingOptions::uniform(DURATION, rate),
        &CartesianLineOptions::default(),
    )
    .unwrap();
    let dev = cartesian_deviation(&geodesic);
    assert!(dev.line_distance < 1e-9, "{dev:?}");
    assert!(dev.orientation < 1e-9, "{dev:?}");
    for traj in [&linear, &quintic] {
        let d = cartesian_deviation(traj);
        assert!(d.line_distance > 1e-3, "{d:?}");
    }
    // Both joint-space methods trace the same joint line, so the same tool path.
    let (dl, dq) = (cartesian_deviation(&linear), cartesian_deviation(&quintic));
    assert!((dl.line_distance - dq.line_distance).abs() < 1e-4 * dl.line_distance);
    // The Cartesian baseline is the geodesic at every sample.
    assert_eq!(line.samples.len(), geodesic.samples.len());
    let gap = geodesic
        .samples
        .iter()
        .zip(&line.samples)
        .map(|(a, b)| {
            assert_eq!(a.t, b.t);
            a.q.sub(&b.q).max_abs()
        })
        .fold(0.0, f64::max);
    assert!(gap < 1e-8, "largest joint difference {gap:e} rad");
    assert!(cartesian_deviation(&line).line_distance < 1e-9);
}

#[test]
fn the_cartesian_lines_finite_differences_approach_the_geodesics_derivatives() {
    // Second-order differences: errors of order h^2 times the next derivative, h = 1 ms.
    let robot = rs06l();
    let rate = 1000.0;
    let geodesic = geodesic_trajectory(rate);
    let goal = forward_kinematics(&robot, &TABLE3_GOAL);
    let line = cartesian_line(
        &robot,
        &TABLE3_START,
        &goal,
        &SamplingOptions::uniform(DURATION, rate),
        &CartesianLineOptions::default(),
    )
    .unwrap();
    // Largest difference of derivative `order` over the samples `range`.
    let gap = |order: usize, range: std::ops::Range<usize>| {
        geodesic.samples[range.clone()]
            .iter()
            .zip(&line.samples[range])
            .map(|(a, b)| {
                let (x, y) = match order {
                    1 => (a.qd, b.qd),
                    2 => (a.qdd, b.qdd),
                    _ => (a.qddd, b.qddd),
                };
                x.sub(&y).max_abs()
            })
            .fold(0.0, f64::max)
    };
    let m = geodesic.samples.len();
    let interior = 3..m - 3;
    // The IK solutions carry errors e ~ 1e-11 rad (tolerance 1e-12 m and rad); the k-th
    // difference amplifies them by ~1/h^k (h = 1 ms) on top of the O(h^2) truncation:
    // velocity ~1e-8, acceleration ~1e-5, jerk ~1e-2 inside; the one-sided stencils at the
    // ends, applied repeatedly, are worse.
    let (v, a, j) = (
        gap(1, interior.clone()),
        gap(2, interior.clone()),
        gap(3, interior),
    );
    assert!(v < 1e-7, "joint velocity differs by {v:e} rad/s");
    assert!(a < 1e-5, "joint acceleration differs by {a:e} rad/s^2");
    assert!(j < 1e-2, "joint jerk differs by {j:e} rad/s^3");
    let (v_all, a_all) = (gap(1, 0..m), gap(2, 0..m));
    assert!(v_all < 1e-6 && a_all < 1e-3, "{v_all:e} {a_all:e}");
    // Lengths agree, and the joint-space line is longer in the pose metric.
    let metric = Metric::pose(1e-3);
    let (lg, ll) = (
        sampled_path_length(&robot, &metric, &geodesic),
        sampled_path_length(&robot, &metric, &line),
    );
    assert!((lg - ll).abs() < 1e-8 * lg, "{lg} vs {ll}");
    let linear = joint_linear(&robot, &TABLE3_START, &TABLE3_GOAL, DURATION, rate).unwrap();
    assert!(sampled_path_length(&robot, &metric, &linear) > lg * (1.0 + 1e-3));
}

#[test]
fn sampled_length_matches_the_quadrature_and_the_joint_metric_closed_form() {
    let PaperMove {
        robot,
        metric,
        geodesic: g,
    } = paper_move();
    let traj = sample_trajectory(
        &robot,
        &metric,
        &g,
        &SamplingOptions::uniform(DURATION, 100.0),
        &Guards::default(),
    )
    .unwrap();
    let (exact, _) = path_length(&robot, &metric, &g.path);
    assert!((sampled_path_length(&robot, &metric, &traj) - exact).abs() < 1e-9 * exact);
    let linear = joint_linear(&robot, &TABLE3_START, &TABLE3_GOAL, DURATION, 100.0).unwrap();
    let dq = TABLE3_START
        .iter()
        .zip(&TABLE3_GOAL)
        .map(|(a, b)| (a - b).powi(2))
        .sum::<f64>()
        .sqrt();
    let l = sampled_path_length(&robot, &Metric::joint(6), &linear);
    assert!((l - dq).abs() < 1e-13, "{l} vs {dq}");
}

#[test]
fn joint_space_baselines_have_their_closed_form_derivatives() {
    let robot = rs06l();
    let t_total = 2.0;
    let delta: Vec<f64> = TABLE3_START
        .iter()
        .zip(&TABLE3_GOAL)
        .map(|(a, b)| b - a)
        .collect();
    let linear = joint_linear(&robot, &TABLE3_START, &TABLE3_GOAL, t_total, 10.0).unwrap();
    assert_eq!(linear.samples.len(), 21);
    for s in &linear.samples {
        for j in 0..6 {
            assert!((s.qd[j] - delta[j] / t_total).abs() < 1e-15);
            assert_eq!(s.qdd[j], 0.0);
        }
    }
    let mid = &linear.samples[10];
    assert!((mid.q[0] - 0.5 * (TABLE3_START[0] + TABLE3_GOAL[0])).abs() < 1e-15);
    let quintic = joint_quintic(&robot, &TABLE3_START, &TABLE3_GOAL, t_total, 10.0).unwrap();
    let (first, last) = (&quintic.samples[0], quintic.samples.last().unwrap());
    assert!(first.qd.max_abs() == 0.0 && first.qdd.max_abs() == 0.0);
    assert!(last.qd.max_abs() < 1e-15 && last.qdd.max_abs() < 1e-14);
    assert!(last
        .q
        .iter()
        .zip(&TABLE3_GOAL)
        .all(|(a, b)| (a - b).abs() < 1e-15));
    // jtraj's peak speed: 15/8 of the mean, at mid-time.
    let peaks = peak_joint_values(&quintic);
    let mean = delta.iter().fold(0.0f64, |m, d| m.max(d.abs())) / t_total;
    assert!((peaks.velocity.0 - 15.0 / 8.0 * mean).abs() < 1e-12);
    assert!((peaks.velocity.2 - 1.0).abs() < 1e-12);
    // The tool velocity is J qd: compare with a central difference of the tool position at
    // 1 kHz (truncation error h^2 x''' / 6, about 1e-7 relative here).
    let fine = joint_quintic(&robot, &TABLE3_START, &TABLE3_GOAL, t_total, 1000.0).unwrap();
    for k in [300, 1000, 1700] {
        let (a, b, c) = (&fine.samples[k - 1], &fine.samples[k], &fine.samples[k + 1]);
        let fd = (c.tool.position - a.tool.position) / (c.t - a.t);
        let v = b.tool.velocity.linear;
        assert!((fd - v).norm() < 1e-5 * v.norm(), "{fd} vs {v}");
    }
}

#[test]
fn baseline_errors_name_the_input_and_the_time() {
    let robot = rs06l();
    let outside = [0.0, 0.0, 4.0, 0.0, 0.0, 0.0];
    assert!(matches!(
        joint_linear(&robot, &TABLE3_START, &outside, 1.0, 10.0),
        Err(Error::OutsideLimits { joint: 3, .. })
    ));
    assert!(matches!(
        joint_quintic(&robot, &TABLE3_START, &TABLE3_GOAL, -1.0, 10.0),
        Err(Error::InvalidParameter {
            name: "duration",
            ..
        })
    ));
    // A goal 3 m away: the line leaves the workspace part-way.
    let far = IsometryMatrix3::from_parts(
        Translation3::new(3.0, -1.0, -0.8),
        forward_kinematics(&robot, &TABLE3_GOAL).rotation,
    );
    let sampling = SamplingOptions::uniform(1.0, 50.0);
    let err = cartesian_line(
        &robot,
        &TABLE3_START,
        &far,
        &sampling,
        &CartesianLineOptions::default(),
    )
    .unwrap_err();
    match &err {
        Error::CartesianLineBroken { t, s, .. } => assert!(*t > 0.0 && *t < 1.0 && *s > 0.0),
        other => panic!("{other:?}"),
    }
    assert!(
        err.to_string().contains("could not be followed at t = "),
        "{err}"
    );
    // A joint-step limit smaller than one sample's motion: a jump, naming the joint.
    let goal = forward_kinematics(&robot, &TABLE3_GOAL);
    let err = cartesian_line(
        &robot,
        &TABLE3_START,
        &goal,
        &sampling,
        &CartesianLineOptions {
            max_joint_step: 1e-4,
            ..Default::default()
        },
    )
    .unwrap_err();
    match &err {
        Error::CartesianLineBroken {
            cause: LineBreak::JointJump { joint, step, limit },
            ..
        } => {
            assert!((1..=6).contains(joint));
            assert!(*step > *limit);
        }
        other => panic!("{other:?}"),
    }
    assert!(matches!(
        cartesian_line(
            &robot,
            &TABLE3_START,
            &goal,
            &sampling,
            &CartesianLineOptions {
                max_joint_step: 0.0,
                ..Default::default()
            },
        ),
        Err(Error::InvalidParameter { .. })
    ));
}
