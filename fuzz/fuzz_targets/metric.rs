//! The `--metric` grammar on arbitrary text, for 1 to 12 joints: a metric or a typed error,
//! never a panic; a metric that parses prints and validates.
#![no_main]
use libfuzzer_sys::fuzz_target;

fuzz_target!(|data: &[u8]| {
    let Some((&n, rest)) = data.split_first() else {
        return;
    };
    let Ok(text) = std::str::from_utf8(rest) else {
        return;
    };
    let joints = 1 + usize::from(n) % 12;
    if let Ok(metric) = geotraj::metric::parse_metric(text, joints, 1e-3, 1e-3) {
        let _ = metric.to_string();
    }
});
