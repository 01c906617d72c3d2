//! The kinetic-energy metric on the real URDFs of `tests/data/robots`: conservation along its
//! geodesics, zero inverse-dynamics torque, minimality against the joint line, and sums.

use geotraj::details::geodesic::solve_by_collocation;
use geotraj::dynamics::inverse_dynamics;
use geotraj::geodesic::{
    joint_line_length, path_length, solve_geodesic, BoundaryValueOptions, CollocationOptions,
    Guards, GuessUsed, SolveReport, SolvedBy,
};
use geotraj::metric::{
    christoffel_symbols, geodesic_terms, metric_tensor, JointMetric, Metric, MetricTerm,
};
use geotraj::robot::builtin::rs06l;
use geotraj::robot::urdf::robot_from_urdf;
use geotraj::trajectory::{sample_trajectory, SamplingOptions};
use geotraj::JointVector;
use geotraj::{Error, Robot};
use nalgebra::Vector3;
use rand::rngs::StdRng;
use rand::{RngExt, SeedableRng};

mod common;
use common::{load_urdf, vendored_arms};

/// A random configuration well inside the limits: each joint in its limits cut to [-3, 3] rad,
/// less 15% at each end.
fn random_configuration(robot: &Robot, rng: &mut StdRng) -> Vec<f64> {
    robot
        .joints()
        .iter()
        .map(|j| {
            let (lo, hi) = (j.limits.lower.max(-3.0), j.limits.upper.min(3.0));
            let margin = 0.15 * (hi - lo);
            rng.random_range(lo + margin..hi - margin)
        })
        .collect()
}

/// A random configuration well inside the limits, and a goal within 0.4 rad of it.
fn random_move(robot: &Robot, rng: &mut StdRng) -> (Vec<f64>, Vec<f64>) {
    let q0 = random_configuration(robot, rng);
    let q1: Vec<f64> = q0
        .iter()
        .zip(robot.joints())
        .map(|(q, j)| {
            (q + rng.random_range(-0.4..0.4)).clamp(j.limits.lower + 0.01, j.limits.upper - 0.01)
        })
        .collect();
    (q0, q1)
}

/// Two independent random configurations well inside the limits: moves of up to about 4 rad
/// per joint.
fn random_far_move(robot: &Robot, rng: &mut StdRng) -> (Vec<f64>, Vec<f64>) {
    let q0 = random_configuration(robot, rng);
    (q0, random_configuration(robot, rng))
}

/// The bound on inverse dynamics without gravity along a sampled kinetic geodesic.
#[derive(Clone, Copy)]
enum TorqueBound {
    /// At most this many N m.
    Absolute(f64),
    /// At most this fraction of the largest inertial torque `|M(q) qdd|` along the path.
    RelativeToInertial(f64),
}

/// Solves the kinetic geodesic from `q0` to `q1` and checks, at 401 samples of a 2 s
/// traversal: that it reaches the goal, `qd^T M qd` constant to 1e-10 relative, zero torque by
/// inverse dynamics without gravity within `torque`; and that it is no longer than the joint
/// line in the kinetic metric.
fn check_kinetic_geodesic(
    robot: &Robot,
    q0: &[f64],
    q1: &[f64],
    torque: TorqueBound,
    what: &str,
) -> SolveReport {
    let metric = Metric::kinetic();
    let g = solve_geodesic(robot, &metric, q0, q1, &BoundaryValueOptions::default())
        .unwrap_or_else(|e| panic!("{what}: {e}"));
    assert!(g.report.residual <= 1e-10, "{what}: {:?}", g.report);
    let traj = sample_trajectory(
        robot,
        &metric,
        &g,
        &SamplingOptions::uniform(2.0, 200.0),
        &Guards::default(),
    )
    .unwrap();
    let last = traj.samples.last().unwrap();
    let reached = last
        .q
        .iter()
        .zip(q1)
        .map(|(a, b)| (a - b).abs())
        .fold(0.0, f64::max);
    assert!(
        reached <= 1e-10,
        "{what}: ends {reached:e} rad from the goal"
    );
    let energy = |s: &geotraj::trajectory::TrajectorySample| {
        metric_tensor(robot, &metric, &s.q).quadratic_form(&s.qd, &s.qd)
    };
    let e0 = energy(&traj.samples[0]);
    let (mut largest_torque, mut inertial) = (0.0_f64, 0.0_f64);
    for s in &traj.samples {
        let rel = (energy(s) - e0).abs() / e0;
        assert!(
            rel < 1e-10,
            "{what}: qd^T M qd drifts by {rel:e} at t = {} ({:?})",
            s.t,
            g.report
        );
        let tau = inverse_dynamics(robot, &s.q, &s.qd, &s.qdd, Vector3::zeros()).unwrap();
        largest_torque = largest_torque.max(tau.max_abs());
        let m = metric_tensor(robot, &metric, &s.q);
        inertial = inertial.max(m.mul_vector(&s.qdd).max_abs());
    }
    let bound = match torque {
        TorqueBound::Absolute(b) => b,
        TorqueBound::RelativeToInertial(f) => f * inertial,
    };
    assert!(
        largest_torque < bound,
        "{what}: torque {largest_torque:e} N m (bound {bound:e}; largest |M qdd| {inertial:e} \
         N m; {:?})",
        g.report
    );
    let (length, _) = path_length(robot, &metric, &g.path);
    let line = joint_line_length(robot, &metric, q0, q1, 64);
    assert!(
        length <= line * (1.0 + 1e-12),
        "{what}: geodesic {length} longer than the joint line {line}"
    );
    g.report
}

#[test]
fn kinetic_geodesics_conserve_energy_need_no_torque_and_beat_the_joint_line() {
    let mut rng = StdRng::seed_from_u64(5);
    for robot in vendored_arms() {
        for k in 0..4 {
            let (q0, q1) = random_move(&robot, &mut rng);
            let what = format!("{} move {k}", robot.name());
            check_kinetic_geodesic(&robot, &q0, &q1, TorqueBound::Absolute(1e-9), &what);
        }
    }
}

/// The torque bound on long moves. Their inertial torques `M qdd` reach 46 N m (0.45 N m on
/// the moves of the test above), and the sampled `qdd` (septic Hermite interpolation between
/// exact points, `trajectory`) carries about 5e-11 to 2.4e-9 of them as error, as it does on
/// the shorter moves (measured; up to 9e-9 N m on the KR16).
const FAR_TORQUE: TorqueBound = TorqueBound::RelativeToInertial(1e-8);

#[test]
fn kinetic_geodesics_between_independent_configurations_within_the_limits() {
    // Long moves (up to about 4 rad per joint), on which the collocation from the joint line
    // does not contract for about half of the pairs (15 of these 24): they are solved by Newton collocation
    // with continuation in the goal, and by shooting from its start where one polynomial of
    // degree 64 does not resolve the geodesic.
    let mut rng = StdRng::seed_from_u64(17);
    let (mut by_continuation, mut by_seeded_shooting) = (0, 0);
    for robot in vendored_arms() {
        for k in 0..6 {
            let (q0, q1) = random_far_move(&robot, &mut rng);
            let what = format!("{} far move {k}", robot.name());
            let report = check_kinetic_geodesic(&robot, &q0, &q1, FAR_TORQUE, &what);
            match report.method {
                SolvedBy::Collocation {
                    continuation_solves,
                    ..
                } if continuation_solves > 0 => {
                    // The direct collocation, with `solve_geodesic`'s own runaway guard, had
                    // failed on it.
                    let (a, b) = (
                        JointVector::from_slice(&q0).unwrap(),
                        JointVector::from_slice(&q1).unwrap(),
                    );
                    let limit = Guards::default().runaway_factor * b.sub(&a).max_abs().max(1e-3);
                    let options = CollocationOptions::default();
                    let kinetic = Metric::kinetic();
                    let direct = solve_by_collocation(&robot, &kinetic, &a, &b, &options, limit);
                    assert!(
                        matches!(
                            &direct,
                            Err(Error::CollocationNoConvergence { tolerance, .. })
                                if *tolerance == options.tolerance
                        ),
                        "{what}: continued although the direct collocation gives {:?}",
                        direct.map(|c| c.iterations)
                    );
                    by_continuation += 1;
                }
                SolvedBy::Shooting if report.guess == GuessUsed::Collocation => {
                    by_seeded_shooting += 1
                }
                _ => {}
            }
        }
    }
    // The test must exercise both long-move paths, not only moves the direct solve handles.
    assert!(
        by_continuation >= 2 && by_seeded_shooting >= 2,
        "of 24 far moves, {by_continuation} were solved by the continuation and \
         {by_seeded_shooting} by shooting from its start"
    );
}

#[test]
fn the_sum_pose_plus_kinetic_moves_between_the_pure_metrics_as_its_weight_grows() {
    // The pose part carries a small joint term so that 7-joint arms have a definite metric.
    let robot = load_urdf("panda.urdf", "panda_link8");
    let n = robot.dof();
    let pose = Metric::pose(1.0).plus(1e-3, MetricTerm::Joint(JointMetric::identity(n)));
    let kinetic = Metric::kinetic();
    let q0 = [0.0, -0.5, 0.0, -2.0, 0.0, 1.5, 0.5];
    let q1 = [0.5, -0.2, 0.3, -1.8, 0.2, 1.8, 0.8];
    let opts = BoundaryValueOptions::default();
    let lengths = |m: &Metric| {
        let g = solve_geodesic(&robot, m, &q0, &q1, &opts).unwrap();
        (
            path_length(&robot, &pose, &g.path).0,
            path_length(&robot, &kinetic, &g.path).0,
        )
    };
    let (pose_of_pose, kinetic_of_pose) = lengths(&pose);
    let (pose_of_kinetic, kinetic_of_kinetic) = lengths(&kinetic);
    let mut last = (pose_of_pose, kinetic_of_pose);
    for w in [0.1, 1.0, 10.0, 100.0] {
        let mut sum = pose.clone();
        sum = sum.plus(w, MetricTerm::Kinetic);
        let (p, k) = lengths(&sum);
        // Between the pure metrics' paths, and moving monotonically towards the kinetic one.
        assert!(
            p >= pose_of_pose * (1.0 - 1e-9) && p <= pose_of_kinetic * (1.0 + 1e-9),
            "w = {w}: pose length {p}"
        );
        assert!(
            k >= kinetic_of_kinetic * (1.0 - 1e-9) && k <= kinetic_of_pose * (1.0 + 1e-9),
            "w = {w}: kinetic length {k}"
        );
        assert!(
            p >= last.0 * (1.0 - 1e-9) && k <= last.1 * (1.0 + 1e-9),
            "w = {w}: not monotone"
        );
        last = (p, k);
    }
}

#[test]
fn kinetic_christoffel_symbols_reproduce_the_coriolis_vector() {
    let robot = load_urdf("ur5.urdf", "tool0");
    let metric = Metric::kinetic();
    let mut rng = StdRng::seed_from_u64(9);
    for _ in 0..5 {
        let (q, _) = random_move(&robot, &mut rng);
        let qd: Vec<f64> = (0..6).map(|_| rng.random_range(-1.0..1.0)).collect();
        let gamma = christoffel_symbols(&robot, &metric, &q).unwrap();
        let t = geodesic_terms(&robot, &metric, &q, &qd);
        let gg = t.g.mul_vector(&gamma.contract(&qd, &qd));
        assert!(
            gg.sub(&t.b).max_abs() <= 1e-6 * t.b.max_abs().max(1e-3),
            "{gg:?} vs {:?}",
            t.b
        );
    }
}

#[test]
fn the_kinetic_metric_without_inertial_data_names_the_links() {
    let robot = rs06l();
    let q = [0.1, -0.4, -2.2, 0.3, 0.5, 0.2];
    let err = solve_geodesic(
        &robot,
        &Metric::kinetic(),
        &q,
        &q,
        &BoundaryValueOptions::default(),
    )
    .unwrap_err();
    match &err {
        Error::MissingInertial { names, .. } => assert_eq!(names.len(), 6),
        other => panic!("expected MissingInertial, got {other:?}"),
    }
    assert!(err.to_string().contains("link 1"), "{err}");
}

#[test]
fn inertials_of_a_standard_dh_robot_description_land_in_the_right_frames() {
    // The planar 2-link arm of tests/dynamics.rs as a robot file: standard DH puts frame i at the
    // far end of link i, so the centre of mass of link i sits at x = lc_i - l_i there.
    use geotraj::robot::description::{DhJointDescription, InertialDescription, RobotDescription};
    use geotraj::robot::dh::DhConvention;
    use geotraj::robot::JointKind;
    let (m1, m2, l1, l2, lc1, lc2, i1, i2) = (3.0, 2.0, 0.8, 0.6, 0.35, 0.3, 0.2, 0.1);
    let joint = |name: &str, a: f64, mass: f64, lc: f64, izz: f64| DhJointDescription {
        name: Some(name.into()),
        kind: JointKind::Revolute,
        alpha: 0.0,
        a,
        d: 0.0,
        theta: 0.0,
        lower: None,
        upper: None,
        velocity: None,
        effort: None,
        acceleration: None,
        jerk: None,
        inertial: Some(InertialDescription {
            mass,
            com: [lc - a, 0.0, 0.0],
            inertia: [0.01, 0.0, 0.0, izz, 0.0, izz],
        }),
    };
    let description = RobotDescription {
        name: "planar2".into(),
        source: String::new(),
        convention: DhConvention::Standard,
        length_unit: Default::default(),
        angle_unit: Default::default(),
        base: None,
        tool: None,
        joints: vec![
            joint("shoulder", l1, m1, lc1, i1),
            joint("elbow", l2, m2, lc2, i2),
        ],
    };
    let robot = description.build().unwrap();
    for q in [[0.3_f64, -0.7], [1.2, 2.0], [-2.0, 0.4]] {
        let c2 = q[1].cos();
        let m11 = m1 * lc1 * lc1 + m2 * (l1 * l1 + lc2 * lc2 + 2.0 * l1 * lc2 * c2) + i1 + i2;
        let m12 = m2 * (lc2 * lc2 + l1 * lc2 * c2) + i2;
        let m22 = m2 * lc2 * lc2 + i2;
        let m = metric_tensor(&robot, &Metric::kinetic(), &q);
        for (i, j, expected) in [(0, 0, m11), (0, 1, m12), (1, 0, m12), (1, 1, m22)] {
            assert!(
                (m.get(i, j) - expected).abs() < 1e-13,
                "M[{i}][{j}] = {} vs {expected}",
                m.get(i, j)
            );
        }
    }
}

#[test]
fn a_urdf_link_without_inertial_on_the_chain_is_refused_by_the_kinetic_metric() {
    let urdf = r#"<robot name="two">
      <link name="base"/>
      <link name="a"><inertial><mass value="1"/><origin xyz="0.1 0 0"/><inertia ixx="0.01" ixy="0" ixz="0" iyy="0.01" iyz="0" izz="0.01"/></inertial></link>
      <link name="b"/>
      <joint name="j1" type="revolute"><parent link="base"/><child link="a"/><axis xyz="0 0 1"/><limit lower="-3" upper="3" effort="1" velocity="1"/></joint>
      <joint name="j2" type="revolute"><parent link="a"/><child link="b"/><origin xyz="0.3 0 0"/><axis xyz="0 0 1"/><limit lower="-3" upper="3" effort="1" velocity="1"/></joint>
    </robot>"#;
    let robot = robot_from_urdf(urdf, None, None).unwrap();
    let err = solve_geodesic(
        &robot,
        &Metric::kinetic(),
        &[0.0, 0.1],
        &[0.2, 0.3],
        &BoundaryValueOptions::default(),
    )
    .unwrap_err();
    match &err {
        Error::MissingInertial { names, .. } => assert_eq!(names, &vec!["b".to_string()]),
        other => panic!("expected MissingInertial, got {other:?}"),
    }
    // The joint metric does not need inertia: the same robot plans with it.
    let g = solve_geodesic(
        &robot,
        &Metric::joint(2),
        &[0.0, 0.1],
        &[0.2, 0.3],
        &BoundaryValueOptions::default(),
    )
    .unwrap();
    assert!(g.report.residual <= 1e-10);
}
