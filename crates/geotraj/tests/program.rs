//! Motion programs: targets reached at rest, lines on their lines, joint moves on their joint
//! lines, arcs on their circles, blends inside their spheres and continuous, limits held, and
//! every malformed program an error naming its move.

use geotraj::error::ProgramError;
use geotraj::kinematics::forward_kinematics;
use geotraj::paper::{TABLE3_GOAL, TABLE3_START};
use geotraj::program::{run_program, Program, ProgramOptions, ProgramRun};
use geotraj::robot::builtin::rs06l;
use geotraj::trajectory::TrajectorySample;
use geotraj::{Error, Robot};
use nalgebra::{Rotation3, UnitQuaternion, Vector3};

const Q2: [f64; 6] = [-1.1, -0.2, -1.7, 0.2, -0.7, -0.4];
const Q3: [f64; 6] = [-0.9, -0.45, -2.0, 0.1, -0.5, -0.3];
const Q4: [f64; 6] = [-1.25, -0.35, -1.75, 0.0, -0.6, -0.6];

fn list(q: &[f64]) -> String {
    format!(
        "[{}]",
        q.iter()
            .map(|x| format!("{x:?}"))
            .collect::<Vec<_>>()
            .join(", ")
    )
}

/// `to_pose = [...]` of the tool pose at `q`.
fn pose_of(robot: &Robot, q: &[f64]) -> String {
    let t = forward_kinematics(robot, q);
    let r = UnitQuaternion::from_rotation_matrix(&t.rotation);
    let p = t.translation.vector;
    list(&[p.x, p.y, p.z, r.i, r.j, r.k, r.w])
}

fn tool(robot: &Robot, q: &[f64]) -> Vector3<f64> {
    forward_kinematics(robot, q).translation.vector
}

fn run(text: &str) -> Result<ProgramRun, Error> {
    run_program(
        &rs06l(),
        &Program::from_toml(text)?,
        &ProgramOptions::default(),
    )
}

fn program_error(text: &str) -> ProgramError {
    match run(text) {
        Err(Error::Program(p)) => *p,
        Err(e) => panic!("not a program error: {e}"),
        Ok(_) => panic!("the program ran"),
    }
}

const LIMITS: &str = "[limits]\nmax_velocity = 1.0\nmax_acceleration = 2.0\n";

/// Four moves: a line to a pose, a joint move to joints, a line to joints, a joint move to a
/// pose; every corner blended with `blend` (the last stops).
fn four_moves(robot: &Robot, blend: f64) -> String {
    format!(
        "start = {}\n{LIMITS}\
         [[move]]\nkind = \"line\"\nto_pose = {}\nblend = {blend}\n\
         [[move]]\nkind = \"joint\"\nto = {}\nblend = {blend}\n\
         [[move]]\nkind = \"line\"\nto = {}\nblend = {blend}\n\
         [[move]]\nkind = \"joint\"\nto_pose = {}\n",
        list(&TABLE3_START),
        pose_of(robot, &TABLE3_GOAL),
        list(&Q2),
        list(&Q3),
        pose_of(robot, &Q4),
    )
}

/// Distance of `p` from the segment `a`-`b`.
fn line_distance(p: &Vector3<f64>, a: &Vector3<f64>, b: &Vector3<f64>) -> f64 {
    let d = b - a;
    let t = ((p - a).dot(&d) / d.norm_squared()).clamp(0.0, 1.0);
    (p - (a + t * d)).norm()
}

/// Distance of `q` from the joint-space segment `a`-`b` (the joint metric's geodesic).
fn joint_line_distance(q: &[f64], a: &[f64], b: &[f64]) -> f64 {
    let d: Vec<f64> = a.iter().zip(b).map(|(x, y)| y - x).collect();
    let dd: f64 = d.iter().map(|x| x * x).sum();
    let t = (q
        .iter()
        .zip(a)
        .zip(&d)
        .map(|((q, a), d)| (q - a) * d)
        .sum::<f64>()
        / dd)
        .clamp(0.0, 1.0);
    q.iter()
        .zip(a)
        .zip(&d)
        .map(|((q, a), d)| (q - a - t * d).powi(2))
        .sum::<f64>()
        .sqrt()
}

/// Lines on their lines and joint moves on their joint lines, for every sample labelled with
/// a move; returns the worst distances (m, rad).
fn geodesic_deviation(robot: &Robot, run: &ProgramRun) -> (f64, f64) {
    let (mut line, mut joint) = (0.0f64, 0.0f64);
    for (smp, &label) in run.trajectory.samples.iter().zip(&run.sample_moves) {
        if label < 1 {
            continue;
        }
        let m = &run.moves[label as usize - 1];
        match m.kind {
            geotraj::program::MoveKind::Line => {
                let d = line_distance(
                    &smp.tool.position,
                    &tool(robot, &m.start),
                    &tool(robot, &m.end),
                );
                line = line.max(d);
            }
            geotraj::program::MoveKind::Joint => {
                joint = joint.max(joint_line_distance(&smp.q, &m.start, &m.end));
            }
            geotraj::program::MoveKind::Arc => {}
        }
    }
    (line, joint)
}

/// The largest jump of velocity and acceleration between consecutive samples, each relative
/// to the bound `limit x dt + 1e-9` (a value above 1 breaks continuity).
fn jumps(samples: &[TrajectorySample], a_max: f64, j_max: f64) -> (f64, f64) {
    let (mut v, mut a) = (0.0f64, 0.0f64);
    for w in samples.windows(2) {
        let dt = w[1].t - w[0].t;
        for i in 0..w[0].q.len() {
            v = v.max((w[1].qd[i] - w[0].qd[i]).abs() / (a_max * dt + 1e-9));
            a = a.max((w[1].qdd[i] - w[0].qdd[i]).abs() / (j_max * dt + 1e-9));
        }
    }
    (v, a)
}

/// The largest magnitude of `f` at the samples plus its largest change between two.
fn peak(
    samples: &[TrajectorySample],
    f: impl Fn(&TrajectorySample) -> &geotraj::JointVector,
) -> f64 {
    let at = samples.iter().map(|s| f(s).max_abs()).fold(0.0, f64::max);
    let change = samples
        .windows(2)
        .map(|w| f(&w[1]).sub(f(&w[0])).max_abs())
        .fold(0.0, f64::max);
    at + change
}

#[test]
fn without_blends_every_target_is_reached_at_rest_on_straight_lines() {
    let robot = rs06l();
    let run = run(&four_moves(&robot, 0.0)).unwrap();
    assert_eq!(run.stops.len(), 5);
    assert!(run.blends.is_empty());
    // The stops are samples: there the arm is at rest at the move's target.
    let targets = [
        tool(&robot, &TABLE3_GOAL),
        tool(&robot, &Q2),
        tool(&robot, &Q3),
        tool(&robot, &Q4),
    ];
    for (k, &t) in run.stops[1..].iter().enumerate() {
        let smp = run
            .trajectory
            .samples
            .iter()
            .find(|s| s.t == t)
            .expect("a sample at every stop");
        assert!(smp.qd.max_abs() < 1e-12, "move {} not at rest", k + 1);
        assert!(
            (smp.tool.position - targets[k]).norm() < 1e-10,
            "move {}: {:e}",
            k + 1,
            (smp.tool.position - targets[k]).norm()
        );
        let target = forward_kinematics(&robot, &[TABLE3_GOAL, Q2, Q3, Q4][k]);
        let r = (smp.tool.rotation - target.rotation.matrix()).norm();
        assert!(r < 1e-10, "move {}: rotation off by {r:e}", k + 1);
    }
    // Joint targets exactly.
    let smp = |t: f64| run.trajectory.samples.iter().find(|s| s.t == t).unwrap();
    for (k, q) in [(2, Q2), (3, Q3)] {
        let s = smp(run.stops[k]);
        for i in 0..6 {
            assert!((s.q[i] - q[i]).abs() < 1e-10, "move {k} joint {i}");
        }
    }
    let (line, joint) = geodesic_deviation(&robot, &run);
    assert!(line < 1e-9, "line deviation {line:e} m");
    assert!(joint < 1e-9, "joint-line deviation {joint:e} rad");
    // Every sample labelled with a move, the labels in order.
    assert!(run.sample_moves.iter().all(|&m| (1..=4).contains(&m)));
    assert!(run.sample_moves.windows(2).all(|w| w[0] <= w[1]));
    // Limits held.
    for smp in &run.trajectory.samples {
        assert!(smp.qd.max_abs() <= 1.0 && smp.qdd.max_abs() <= 2.0);
    }
}

#[test]
fn with_blends_the_moves_stay_on_their_geodesics_and_the_blends_in_their_spheres() {
    let robot = rs06l();
    let blend = 0.01;
    let run = run(&four_moves(&robot, blend)).unwrap();
    assert_eq!(run.blends.len(), 3);
    assert_eq!(
        run.stops.len(),
        2,
        "the arm stops only at the start and the end"
    );
    let (line, joint) = geodesic_deviation(&robot, &run);
    assert!(line < 1e-9, "line deviation {line:e} m");
    assert!(joint < 1e-9, "joint-line deviation {joint:e} rad");
    // Inside a blend the tool stays within the radius of its corner; outside every sphere.
    for (smp, &label) in run.trajectory.samples.iter().zip(&run.sample_moves) {
        let nearest = run
            .blends
            .iter()
            .map(|b| (smp.tool.position - Vector3::from(b.corner)).norm())
            .fold(f64::INFINITY, f64::min);
        if label == -1 {
            assert!(
                nearest <= blend * (1.0 + 1e-9),
                "{nearest} at t = {}",
                smp.t
            );
            // Never at rest inside a blend.
            assert!(
                smp.qd.max_abs() > 1e-6,
                "stopped in a blend at t = {}",
                smp.t
            );
        } else {
            assert!(
                nearest >= blend * (1.0 - 1e-9),
                "{nearest} at t = {}",
                smp.t
            );
        }
    }
    // Continuous velocity: no jump larger than a_max dt; every limit held.
    let (v, _) = jumps(&run.trajectory.samples, 2.0, f64::INFINITY);
    assert!(v <= 1.0, "velocity jump {v} x (a_max dt + 1e-9)");
    for smp in &run.trajectory.samples {
        assert!(smp.qd.max_abs() <= 1.0 && smp.qdd.max_abs() <= 2.0);
    }
    // Blending is faster than stopping at every corner.
    let stopped = run_program(
        &robot,
        &Program::from_toml(&four_moves(&robot, 0.0)).unwrap(),
        &ProgramOptions::default(),
    )
    .unwrap();
    assert!(run.trajectory.duration < stopped.trajectory.duration);
}

#[test]
fn a_duration_law_with_blends_is_continuous_in_acceleration() {
    let robot = rs06l();
    let text = four_moves(&robot, 0.01)
        .replace(LIMITS, "time_law = \"quintic\"\n")
        .replace("kind = ", "duration = 1.5\nkind = ");
    let run = run(&text).unwrap();
    assert!((run.trajectory.duration - 6.0).abs() < 1e-12);
    let samples = &run.trajectory.samples;
    // The largest jerk and acceleration between two samples: at most the largest at the
    // samples plus the largest change between consecutive samples.
    let jerk = peak(samples, |s| &s.qddd);
    let accel = peak(samples, |s| &s.qdd);
    let (v, a) = jumps(samples, accel, jerk);
    assert!(v <= 1.0, "velocity jump {v}");
    assert!(a <= 1.0, "acceleration jump {a} x (max jerk dt + 1e-9)");
    let (line, joint) = geodesic_deviation(&robot, &run);
    assert!(line < 1e-9 && joint < 1e-9, "{line:e} {joint:e}");
    // At rest at both ends, with zero acceleration (the quintic law).
    for s in [&samples[0], samples.last().unwrap()] {
        assert!(s.qd.max_abs() < 1e-12 && s.qdd.max_abs() < 1e-12);
    }
}

#[test]
fn blends_are_c2_in_path_terms_at_the_sphere_boundaries() {
    // Under the duration law with the uniform law s = t / T inside a stretch, the joint
    // velocity and acceleration are the path's derivatives times constants: a jump in the
    // path's first or second derivative at a sphere boundary would show as a jump between
    // consecutive samples much larger than the largest jerk times dt.
    let robot = rs06l();
    let text = four_moves(&robot, 0.01)
        .replace(LIMITS, "time_law = \"uniform\"\n")
        .replace("kind = ", "duration = 2.0\nkind = ");
    let run = run(&text).unwrap();
    let samples = &run.trajectory.samples;
    // The largest jerk and acceleration between two samples: at most the largest at the
    // samples plus the largest change between consecutive samples.
    let jerk = peak(samples, |s| &s.qddd);
    let accel = peak(samples, |s| &s.qdd);
    let (v, a) = jumps(samples, accel, jerk);
    assert!(v <= 1.0 && a <= 1.0, "jumps {v} {a}");
    // The moves outside the blends take their own durations: the first move's part before
    // its sphere is traversed at its own uniform speed.
    assert!((run.trajectory.duration - 8.0).abs() < 1e-12);
}

/// The circle through three points, independently: the centre solves
/// `(c - a).(b - a) = |b - a|^2 / 2`, `(c - a).(d - a) = |d - a|^2 / 2`, `(c - a).n = 0`.
fn circle(a: Vector3<f64>, b: Vector3<f64>, d: Vector3<f64>) -> (Vector3<f64>, Vector3<f64>, f64) {
    let (u, w) = (b - a, d - a);
    let n = u.cross(&w).normalize();
    let m = nalgebra::Matrix3::from_rows(&[u.transpose(), w.transpose(), n.transpose()]);
    let rhs = Vector3::new(u.norm_squared() / 2.0, w.norm_squared() / 2.0, 0.0);
    let c = a + m.lu().solve(&rhs).unwrap();
    (c, n, (a - c).norm())
}

/// Runs a single arc from the paper's start through `via` to `end` with the start's
/// orientation turned by `turn` (rad) about world z, and checks the tool on the circle, the
/// orientation turning uniformly with the angle, and the target reached. Returns the angle
/// swept (rad).
fn check_arc(via: Vector3<f64>, end: Vector3<f64>, turn: f64) -> f64 {
    let robot = rs06l();
    let start = forward_kinematics(&robot, &TABLE3_START);
    let p0 = start.translation.vector;
    let r0 = start.rotation;
    let r1 = Rotation3::from_axis_angle(&Vector3::z_axis(), turn) * r0;
    let q1 = UnitQuaternion::from_rotation_matrix(&r1);
    let text = format!(
        "start = {}\n{LIMITS}[[move]]\nkind = \"arc\"\nvia = {}\nto_pose = {}\n",
        list(&TABLE3_START),
        list(via.as_slice()),
        list(&[end.x, end.y, end.z, q1.i, q1.j, q1.k, q1.w]),
    );
    let run = run(&text).unwrap();
    let (c, n, radius) = circle(p0, via, end);
    let e1 = (p0 - c) / radius;
    let e2 = n.cross(&e1);
    let angle = |p: &Vector3<f64>| {
        let d = p - c;
        d.dot(&e2)
            .atan2(d.dot(&e1))
            .rem_euclid(std::f64::consts::TAU)
    };
    let total = angle(&end);
    let omega = (r0.inverse() * r1).scaled_axis();
    let mut worst = (0.0f64, 0.0f64);
    for smp in &run.trajectory.samples {
        let d = smp.tool.position - c;
        let off_plane = d.dot(&n);
        let in_plane = (d - off_plane * n).norm() - radius;
        worst.0 = worst.0.max(off_plane.hypot(in_plane));
        let mut f = angle(&smp.tool.position) / total;
        if f > 1.0 + 1e-6 {
            f = 0.0; // just below angle 0 at the start
        }
        let expected = r0 * Rotation3::new(f * omega);
        worst.1 = worst.1.max((smp.tool.rotation - expected.matrix()).norm());
    }
    assert!(worst.0 < 1e-9, "off the circle by {:e} m", worst.0);
    assert!(worst.1 < 1e-9, "orientation off by {:e}", worst.1);
    let last = run.trajectory.samples.last().unwrap();
    assert!((last.tool.position - end).norm() < 1e-10);
    assert!(last.qd.max_abs() < 1e-12);
    assert!(run.sample_moves.iter().all(|&m| m == 1));
    total
}

#[test]
fn arcs_follow_their_circles_with_uniformly_turning_orientation() {
    let robot = rs06l();
    let p0 = tool(&robot, &TABLE3_START);
    let r = 0.05;
    let c = p0 - Vector3::new(r, 0.0, 0.0);
    let on = |theta: f64| c + r * Vector3::new(theta.cos(), theta.sin(), 0.0);
    use std::f64::consts::{FRAC_PI_2, FRAC_PI_4, PI};
    let quarter = check_arc(on(FRAC_PI_4), on(FRAC_PI_2), 0.2);
    assert!((quarter - FRAC_PI_2).abs() < 1e-9);
    let half = check_arc(on(FRAC_PI_2), on(PI), -0.3);
    assert!((half - PI).abs() < 1e-9);
    // The paper's start and end, through a via point 3 cm off their line.
    let p1 = tool(&robot, &TABLE3_GOAL);
    let via = 0.5 * (p0 + p1) + Vector3::new(0.0, 0.0, 0.03);
    check_arc(via, p1, 0.1);
}

#[test]
fn an_arc_without_a_circle_is_an_error() {
    let robot = rs06l();
    let p0 = tool(&robot, &TABLE3_START);
    let p1 = tool(&robot, &TABLE3_GOAL);
    let text = |via: Vector3<f64>| {
        format!(
            "start = {}\n{LIMITS}[[move]]\nkind = \"joint\"\nto = {}\n[[move]]\nkind = \"arc\"\nvia = {}\nto = {}\n",
            list(&TABLE3_GOAL),
            list(&Q2),
            list(via.as_slice()),
            list(&TABLE3_GOAL),
        )
    };
    let _ = (p0, p1);
    let q2 = tool(&robot, &Q2);
    // Collinear: the via point on the line from the start (Q2's tool) to the target.
    let mid = 0.5 * (q2 + tool(&robot, &TABLE3_GOAL));
    match program_error(&text(mid)) {
        ProgramError::NoCircle { index: 2, why, .. } => assert_eq!(why, "are collinear"),
        e => panic!("{e}"),
    }
    match program_error(&text(q2)) {
        ProgramError::NoCircle { index: 2, why, .. } => {
            assert_eq!(why, "has a via point equal to an end")
        }
        e => panic!("{e}"),
    }
}

#[test]
fn malformed_programs_name_the_move() {
    let robot = rs06l();
    let base = four_moves(&robot, 0.0);
    // An unknown key in move 2.
    let e = program_error(&base.replacen("kind = \"joint\"", "kind = \"joint\"\nspeed = 2", 1));
    match &e {
        ProgramError::Parse { index, message } => {
            assert_eq!(*index, Some(2));
            assert!(message.contains("speed"), "{message}");
        }
        e => panic!("{e}"),
    }
    assert!(e.to_string().starts_with("move 2: "), "{e}");
    // A missing target in move 3.
    let e = program_error(&base.replacen(&format!("to = {}\n", list(&Q3)), "", 1));
    assert_eq!(e, ProgramError::MissingTarget { index: 3 });
    // Both targets in move 2.
    let both = base.replacen(
        &format!("to = {}\n", list(&Q2)),
        &format!("to = {}\nto_pose = {}\n", list(&Q2), pose_of(&robot, &Q2)),
        1,
    );
    assert_eq!(program_error(&both), ProgramError::BothTargets { index: 2 });
    // A blend on the last move.
    let e = program_error(&format!("{base}blend = 0.01\n"));
    assert_eq!(
        e,
        ProgramError::BlendOnLastMove {
            index: 4,
            radius: 0.01
        }
    );
    // An unreachable pose in move 1.
    let far = base.replacen(
        &pose_of(&robot, &TABLE3_GOAL),
        "[5.0, 0.0, 0.0, 0.0, 0.0, 0.0, 1.0]",
        1,
    );
    match program_error(&far) {
        ProgramError::Move { index: 1, source } => {
            assert!(matches!(*source, Error::Ik(_)), "{source}")
        }
        e => panic!("{e}"),
    }
    // Overlapping blends at the first two corners.
    match program_error(&four_moves(&robot, 5.0)) {
        ProgramError::BlendsOverlap {
            first: 1,
            second: 2,
            ..
        } => {}
        e => panic!("{e}"),
    }
    // A blend larger than half of a move.
    let large = base.replacen("blend = 0\n", "blend = 0.3\n", 1);
    match program_error(&large) {
        ProgramError::BlendTooLarge { index: 1, .. } => {}
        e => panic!("{e}"),
    }
    // A duration under the optimal law.
    match program_error(&base.replacen("kind = \"line\"", "kind = \"line\"\nduration = 2.0", 1)) {
        ProgramError::Inconsistent { index: 1, .. } => {}
        e => panic!("{e}"),
    }
}

#[test]
fn the_ten_move_program_is_continuous_and_within_its_limits() {
    let robot = rs06l();
    let text = include_str!("../../../programs/ten-moves.toml");
    let run = run(text).unwrap();
    assert_eq!(run.moves.len(), 10);
    assert_eq!(run.blends.len(), 8);
    let v_max = [1.0, 1.0, 1.2, 2.0, 2.0, 3.0];
    let a_max = [2.0, 2.0, 3.0, 5.0, 5.0, 8.0];
    let samples = &run.trajectory.samples;
    for w in samples.windows(2) {
        let dt = w[1].t - w[0].t;
        assert!(dt <= 1e-3 + 1e-12);
        for i in 0..6 {
            // The velocity jump between consecutive 1 kHz samples is at most a_max dt + 1e-9.
            let jump = (w[1].qd[i] - w[0].qd[i]).abs();
            assert!(
                jump <= a_max[i] * dt + 1e-9,
                "joint {i} at t = {}: {jump}",
                w[0].t
            );
        }
    }
    for s in samples {
        for i in 0..6 {
            assert!(s.qd[i].abs() <= v_max[i] && s.qdd[i].abs() <= a_max[i]);
        }
    }
    let (line, joint) = geodesic_deviation(&robot, &run);
    assert!(line < 1e-9 && joint < 1e-9, "{line:e} {joint:e}");
    // Inside each blend the tool stays within the radius of its corner.
    for (s, &m) in samples.iter().zip(&run.sample_moves) {
        if m == -1 {
            let d = run
                .blends
                .iter()
                .map(|b| (s.tool.position - Vector3::from(b.corner)).norm())
                .fold(f64::INFINITY, f64::min);
            assert!(d <= 0.02 * (1.0 + 1e-9));
        }
    }
    // The arc (move 3) stays on its circle outside its blend spheres.
    let m3 = &run.moves[2];
    let via = Vector3::new(
        0.43785452110558143,
        -1.2216617514413133,
        -0.7390868088115581,
    );
    let (c, n, radius) = circle(tool(&robot, &m3.start), via, tool(&robot, &m3.end));
    for (s, &m) in samples.iter().zip(&run.sample_moves) {
        if m == 3 {
            let d = s.tool.position - c;
            let off = d.dot(&n);
            let r = (d - off * n).norm() - radius;
            assert!(off.hypot(r) < 1e-9, "{:e}", off.hypot(r));
        }
    }
}
