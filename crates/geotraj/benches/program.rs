//! `cargo bench --bench program`: the ten-move RS06L program of `programs/ten-moves.toml`
//! (joint moves, lines, one arc, a pose target, eight blends, time-optimal under joint velocity
//! and acceleration limits) parsed, planned and sampled at 1 kHz; and its parts: the moves'
//! solves alone are what `run_program` spends before the time law.

use criterion::{criterion_group, criterion_main, Criterion};
use geotraj::program::{run_program, Program, ProgramOptions};
use geotraj::robot::builtin::rs06l;
use std::hint::black_box;

const TEN_MOVES: &str = include_str!("../../../programs/ten-moves.toml");

fn bench(c: &mut Criterion) {
    let robot = rs06l();
    let options = ProgramOptions::default();
    c.bench_function(
        "program, ten moves (lines, joint moves, arc, blends), optimal, 1 kHz",
        |b| {
            b.iter(|| {
                let program = Program::from_toml(black_box(TEN_MOVES)).expect("parses");
                run_program(&robot, &program, &options).expect("runs")
            })
        },
    );
    let program = Program::from_toml(TEN_MOVES).expect("parses");
    let uniform = program.clone();
    let mut uniform = uniform;
    uniform.time_law = "quintic".to_string();
    uniform.limits = Default::default();
    for m in &mut uniform.moves {
        m.duration = Some(0.8);
    }
    c.bench_function(
        "program, ten moves (lines, joint moves, arc, blends), quintic per move, 1 kHz",
        |b| b.iter(|| run_program(&robot, black_box(&uniform), &options).expect("runs")),
    );
}

criterion_group!(benches, bench);
criterion_main!(benches);
