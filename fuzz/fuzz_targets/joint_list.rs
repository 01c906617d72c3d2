//! Joint lists (`--from`, `--q`, ...) on arbitrary text: finite numbers or a typed error,
//! never a panic.
#![no_main]
use libfuzzer_sys::fuzz_target;

fuzz_target!(|data: &[u8]| {
    let Ok(text) = std::str::from_utf8(data) else {
        return;
    };
    if let Ok(values) = geotraj::text::parse_values(text) {
        assert!(!values.is_empty() && values.iter().all(|v| v.is_finite()));
        assert_eq!(values.len(), text.split(',').count());
    }
});
