//! The motion-program file (as `geotraj run PROGRAM.toml` reads it) on arbitrary text: a
//! program or a typed error naming the move, never a panic. A parsed program's limits are
//! also built for a 6-joint arm (the checks `run_program` makes before planning).
#![no_main]
use geotraj::program::Program;
use libfuzzer_sys::fuzz_target;

fuzz_target!(|data: &[u8]| {
    let Ok(text) = std::str::from_utf8(data) else {
        return;
    };
    if let Ok(program) = Program::from_toml(text) {
        if let Ok(limits) = program.limits.limits(6) {
            let _ = limits.validate(6);
        }
    }
});
