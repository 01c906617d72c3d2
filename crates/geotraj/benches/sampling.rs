//! `cargo bench --bench sampling`: the cost of a sample against the forward kinematics of its
//! configuration, side by side, on the paper's move (RS06L, pose metric, Table 3, 5 s):
//! bare FK ([`chain_frames`], all frames, and [`forward_kinematics`], the tool pose, which
//! sampling uses) at the 1 kHz trajectory's 5001 configurations; the streamed
//! samples ([`Sampler`], every derivative and the tool pose) at 100 Hz to 100 kHz and the
//! collected ones ([`sample_trajectory`]) at 1 and 10 kHz, each reported per sample
//! (the streamed ones with and without the path's one-time preparation)
//! (criterion's throughput in elements); and the CSV and JSON writers on the 5001 samples
//! into `io::sink` (the formatting alone) and into memory.

use criterion::{criterion_group, criterion_main, BatchSize, Criterion, Throughput};
use geotraj::geodesic::{solve_geodesic, BoundaryValueOptions, Guards};
use geotraj::kinematics::{chain_frames, forward_kinematics};
use geotraj::metric::Metric;
use geotraj::paper::{DURATION, TABLE3_GOAL, TABLE3_START};
use geotraj::robot::builtin::rs06l;
use geotraj::trajectory::{sample_trajectory, CsvWriter, JsonWriter, Sampler, SamplingOptions};
use std::hint::black_box;

fn bench_sampling(c: &mut Criterion) {
    let robot = rs06l();
    let metric = Metric::pose(1e-3);
    let geodesic = solve_geodesic(
        &robot,
        &metric,
        &TABLE3_START,
        &TABLE3_GOAL,
        &BoundaryValueOptions::default(),
    )
    .unwrap();
    let guards = Guards::default();
    let at_1khz = SamplingOptions::uniform(DURATION, 1000.0);
    let trajectory = sample_trajectory(&robot, &metric, &geodesic, &at_1khz, &guards).unwrap();
    let configurations: Vec<Vec<f64>> = trajectory.samples.iter().map(|s| s.q.to_vec()).collect();
    let names = trajectory.joint_names.clone();

    let mut group = c.benchmark_group("paper_sampling");
    group.sample_size(20);
    group.throughput(Throughput::Elements(configurations.len() as u64));
    group.bench_function(
        "forward kinematics (chain_frames) at the 5001 configurations",
        |b| {
            b.iter(|| {
                for q in &configurations {
                    black_box(chain_frames(&robot, black_box(q)));
                }
            })
        },
    );
    group.bench_function(
        "forward kinematics (forward_kinematics, the tool pose) at the 5001 configurations",
        |b| {
            b.iter(|| {
                for q in &configurations {
                    black_box(forward_kinematics(&robot, black_box(q)));
                }
            })
        },
    );
    for rate in [100.0, 1e3, 1e4, 1e5] {
        let options = SamplingOptions::uniform(DURATION, rate);
        let count = options.sample_count();
        group.throughput(Throughput::Elements(count as u64));
        group.bench_function(format!("streamed samples at {rate} Hz ({count})"), |b| {
            b.iter(|| {
                Sampler::new(&robot, &metric, &geodesic, &options, &guards)
                    .unwrap()
                    .try_for_each_sample(|s| {
                        black_box(s);
                        Ok::<(), geotraj::Error>(())
                    })
                    .unwrap()
            })
        });
        // The same without the path's preparation (exact values at the integrator's steps,
        // once per path whatever the rate): the cost per sample alone.
        let name = format!("streamed samples at {rate} Hz ({count}), path prepared");
        group.bench_function(name, |b| {
            b.iter_batched(
                || Sampler::new(&robot, &metric, &geodesic, &options, &guards).unwrap(),
                |sampler| {
                    sampler
                        .try_for_each_sample(|s| {
                            black_box(s);
                            Ok::<(), geotraj::Error>(())
                        })
                        .unwrap()
                },
                BatchSize::LargeInput,
            )
        });
    }
    for rate in [1e3, 1e4] {
        let options = SamplingOptions::uniform(DURATION, rate);
        let count = options.sample_count();
        group.throughput(Throughput::Elements(count as u64));
        group.bench_function(format!("sample_trajectory at {rate} Hz ({count})"), |b| {
            b.iter(|| sample_trajectory(&robot, &metric, &geodesic, &options, &guards).unwrap())
        });
    }
    group.throughput(Throughput::Elements(trajectory.samples.len() as u64));
    group.bench_function("CSV of the 5001 samples into io::sink", |b| {
        b.iter(|| {
            let mut w = CsvWriter::new(std::io::sink(), names.len()).unwrap();
            for s in &trajectory.samples {
                w.write_sample(s).unwrap();
            }
            w.finish().unwrap()
        })
    });
    group.bench_function("JSON of the 5001 samples into io::sink", |b| {
        b.iter(|| {
            let mut w = JsonWriter::new(std::io::sink(), &names).unwrap();
            for s in &trajectory.samples {
                w.write_sample(s).unwrap();
            }
            w.finish().unwrap()
        })
    });
    group.bench_function("CSV of the 5001 samples into a Vec", |b| {
        b.iter(|| {
            let mut w = CsvWriter::new(Vec::with_capacity(4 << 20), names.len()).unwrap();
            for s in &trajectory.samples {
                w.write_sample(s).unwrap();
            }
            w.finish().unwrap()
        })
    });
    group.finish();
}

criterion_group!(benches, bench_sampling);
criterion_main!(benches);
