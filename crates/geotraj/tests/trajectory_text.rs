//! The streamed samples ([`Sampler`]) against the collected ones ([`sample_trajectory`]), and
//! the CSV and JSON writers against independent readers: `serde_json`'s pretty printer of the
//! same ROS fields, and every CSV number parsed back and compared bit for bit.

use geotraj::geodesic::{Guards, Integrator};
use geotraj::paper::{DURATION, TABLE3_GOAL, TABLE3_START};
use geotraj::time_law::TimeLaw;
use geotraj::trajectory::{
    csv_header, csv_line_bound, ros_duration, sample_trajectory, write_csv, write_json, Sampler,
    SamplingOptions, Trajectory, MAX_SAMPLES, MAX_STREAMED_SAMPLES,
};

mod common;
use common::paper_move;

fn paper_trajectory(rate: f64, law: TimeLaw) -> Trajectory {
    let m = paper_move();
    let options = SamplingOptions {
        duration: DURATION,
        rate,
        time_law: law,
    };
    sample_trajectory(
        &m.robot,
        &m.metric,
        &m.geodesic,
        &options,
        &Guards::default(),
    )
    .unwrap()
}

#[test]
fn streamed_samples_equal_the_collected_ones_in_order_and_out_of_order() {
    let m = paper_move();
    let guards = Guards::default();
    for (rate, law) in [(1000.0, TimeLaw::Uniform), (333.0, TimeLaw::Quintic)] {
        let options = SamplingOptions {
            duration: DURATION,
            rate,
            time_law: law,
        };
        let collected =
            sample_trajectory(&m.robot, &m.metric, &m.geodesic, &options, &guards).unwrap();
        let streamed: Vec<_> = Sampler::new(&m.robot, &m.metric, &m.geodesic, &options, &guards)
            .unwrap()
            .map(Result::unwrap)
            .collect();
        assert_eq!(streamed, collected.samples, "{rate} Hz");
        // Random access (backwards, then jumps) finds the same steps as the forward walk.
        let mut sampler =
            Sampler::streamed(&m.robot, &m.metric, &m.geodesic, &options, &guards).unwrap();
        let n = sampler.sample_count();
        assert_eq!(n, collected.samples.len());
        for k in (0..n).rev().step_by(7).chain((0..n).step_by(131)) {
            assert_eq!(sampler.sample(k).unwrap(), collected.samples[k], "k = {k}");
        }
    }
}

#[test]
fn sample_times_follow_the_grid_and_end_at_the_duration() {
    for (duration, rate) in [
        (5.0, 1000.0),
        (1.0, 3.0),
        (0.7, 10.0),
        (2.5, 0.3),
        (1e-3, 1.0),
    ] {
        let o = SamplingOptions::uniform(duration, rate);
        let t = o.times();
        assert_eq!(o.sample_count(), t.len(), "{duration} s at {rate} Hz");
        assert_eq!(*t.last().unwrap(), duration);
        for (k, tk) in t[..t.len() - 1].iter().enumerate() {
            assert_eq!(*tk, k as f64 / rate);
            assert!(*tk < duration);
        }
        // Closed form: floor(T rate) + 1 grid points, plus T unless it is one of them.
        let m = (duration * rate).floor() as usize;
        let on_grid = (m as f64 / rate - duration).abs() <= 1e-9 * duration;
        assert_eq!(t.len(), m + 1 + usize::from(!on_grid));
    }
}

#[test]
fn the_caps_are_checked_before_sampling_and_name_the_count() {
    let in_memory = SamplingOptions::uniform(1e4, 1e3);
    let e = in_memory.validate().unwrap_err().to_string();
    assert!(
        e.contains("10000000") && e.contains(&MAX_SAMPLES.to_string()),
        "{e}"
    );
    in_memory.validate_streamed().unwrap();
    let huge = SamplingOptions::uniform(1e5, 1e5);
    let e = huge.validate_streamed().unwrap_err().to_string();
    assert!(
        e.contains("10000000000") && e.contains(&MAX_STREAMED_SAMPLES.to_string()),
        "{e}"
    );
    let m = paper_move();
    let guards = Guards::default();
    assert!(Sampler::new(&m.robot, &m.metric, &m.geodesic, &in_memory, &guards).is_err());
    let sampler = Sampler::streamed(&m.robot, &m.metric, &m.geodesic, &in_memory, &guards);
    assert_eq!(sampler.unwrap().sample_count(), 10_000_001);
}

#[test]
fn every_csv_number_reads_back_to_the_sample_bit_for_bit() {
    for (rate, law) in [(1000.0, TimeLaw::Uniform), (250.0, TimeLaw::Septic)] {
        let traj = paper_trajectory(rate, law);
        let mut out = Vec::new();
        write_csv(&traj, &mut out).unwrap();
        let text = String::from_utf8(out).unwrap();
        let mut lines = text.lines();
        assert_eq!(lines.next().unwrap(), csv_header(6));
        let mut rows = 0;
        for (line, s) in lines.zip(&traj.samples) {
            assert!(line.len() < csv_line_bound(6));
            let values: Vec<f64> = line.split(',').map(|x| x.parse().unwrap()).collect();
            let mut expected = vec![s.t];
            for v in [&s.q, &s.qd, &s.qdd, &s.qddd] {
                // Joint values: -0 is written as 0.
                expected.extend(v.iter().map(|x| x + 0.0));
            }
            expected.extend(s.tool.position.iter());
            for c in 0..3 {
                for r in 0..3 {
                    expected.push(s.tool.rotation[(r, c)]);
                }
            }
            assert_eq!(values.len(), expected.len());
            for (a, b) in values.iter().zip(&expected) {
                assert_eq!(a.to_bits(), b.to_bits(), "t = {}: {line}", s.t);
            }
            rows += 1;
        }
        assert_eq!(rows, traj.samples.len());
    }
}

#[derive(serde::Serialize)]
struct RosDuration {
    sec: i64,
    nanosec: u32,
}

#[derive(serde::Serialize)]
struct Point {
    positions: Vec<f64>,
    velocities: Vec<f64>,
    accelerations: Vec<f64>,
    jerks: Vec<f64>,
    time_from_start: RosDuration,
}

#[derive(serde::Serialize)]
struct JointTrajectory<'a> {
    joint_names: &'a [String],
    points: Vec<Point>,
}

/// The JSON text as `serde_json` prints the ROS message of `traj`.
fn serde_text(traj: &Trajectory) -> String {
    let plus_zero = |v: &[f64]| v.iter().map(|x| x + 0.0).collect::<Vec<_>>();
    let msg = JointTrajectory {
        joint_names: &traj.joint_names,
        points: traj
            .samples
            .iter()
            .map(|s| {
                let (sec, nanosec) = ros_duration(s.t);
                Point {
                    positions: plus_zero(&s.q),
                    velocities: plus_zero(&s.qd),
                    accelerations: plus_zero(&s.qdd),
                    jerks: plus_zero(&s.qddd),
                    time_from_start: RosDuration { sec, nanosec },
                }
            })
            .collect(),
    };
    serde_json::to_string_pretty(&msg).unwrap()
}

#[test]
fn json_is_the_text_serde_json_prints_and_reads_back_exactly() {
    let mut traj = paper_trajectory(100.0, TimeLaw::Quintic);
    let mut out = Vec::new();
    write_json(&traj, &mut out).unwrap();
    assert_eq!(String::from_utf8(out.clone()).unwrap(), serde_text(&traj));
    // Every number (one per line, the joint values of each point in order) read back with
    // Rust's correctly rounded parser is the sample's value to the bit.
    let text = String::from_utf8(out).unwrap();
    let numbers: Vec<f64> = text
        .lines()
        .map(|l| l.trim().trim_end_matches(','))
        .filter(|l| !l.is_empty() && !l.contains(['"', '{', '}', '[', ']']))
        .map(|l| l.parse().unwrap())
        .collect();
    let expected: Vec<f64> = traj
        .samples
        .iter()
        .flat_map(|s| [s.q, s.qd, s.qdd, s.qddd])
        .flat_map(|v| v.iter().map(|x| x + 0.0).collect::<Vec<_>>())
        .collect();
    assert_eq!(numbers.len(), expected.len());
    for (a, b) in numbers.iter().zip(&expected) {
        assert_eq!(a.to_bits(), b.to_bits());
    }
    // Names that need escaping, and no samples at all.
    traj.joint_names = [
        "a\"b",
        "c\\d\n",
        "\u{1}é",
        "\t\r",
        "\u{8}\u{c}\u{1f}",
        "\u{7f}/",
    ]
    .map(String::from)
    .to_vec();
    traj.samples.truncate(2);
    let mut out = Vec::new();
    write_json(&traj, &mut out).unwrap();
    assert_eq!(String::from_utf8(out).unwrap(), serde_text(&traj));
    traj.samples.clear();
    let mut out = Vec::new();
    write_json(&traj, &mut out).unwrap();
    assert_eq!(String::from_utf8(out).unwrap(), serde_text(&traj));
}

#[test]
fn ros_durations_split_into_seconds_and_nanoseconds() {
    assert_eq!(ros_duration(4.999), (4, 999_000_000));
    assert_eq!(ros_duration(5.0), (5, 0));
    assert_eq!(ros_duration(0.0), (0, 0));
    assert_eq!(ros_duration(1234.5678901234), (1234, 567_890_123));
}

#[test]
fn a_fixed_step_path_streams_as_it_collects() {
    let m = paper_move();
    let options = geotraj::geodesic::BoundaryValueOptions {
        // Enough steps for a path error within the default tolerance (1e-10 rad).
        integrator: Integrator::Rk4 { steps: 400 },
        ..Default::default()
    };
    let g = geotraj::geodesic::solve_geodesic(
        &m.robot,
        &m.metric,
        &TABLE3_START,
        &TABLE3_GOAL,
        &options,
    )
    .unwrap();
    let sampling = SamplingOptions::uniform(1.0, 200.0);
    let guards = Guards::default();
    let collected = sample_trajectory(&m.robot, &m.metric, &g, &sampling, &guards).unwrap();
    let streamed: Vec<_> = Sampler::new(&m.robot, &m.metric, &g, &sampling, &guards)
        .unwrap()
        .map(Result::unwrap)
        .collect();
    assert_eq!(streamed, collected.samples);
}
