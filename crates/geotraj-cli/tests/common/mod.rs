//! Helpers shared by the CLI's end-to-end tests: run the binary, expect success or one error
//! line, read a number off the summary.
#![allow(dead_code)] // Each test file uses a subset.

use std::path::PathBuf;
use std::process::{Command, Output};

/// Runs the `geotraj` binary with `args`.
pub fn geotraj(args: &[&str]) -> Output {
    Command::new(env!("CARGO_BIN_EXE_geotraj"))
        .args(args)
        .output()
        .expect("the binary runs")
}

/// A fresh directory under the system's temporary directory, unique to this process.
pub fn temp_dir(name: &str) -> PathBuf {
    let dir = std::env::temp_dir().join(format!("geotraj-cli-test-{}-{name}", std::process::id()));
    let _ = std::fs::remove_dir_all(&dir);
    std::fs::create_dir_all(&dir).unwrap();
    dir
}

/// Runs a command expected to succeed and returns (stdout, stderr).
pub fn succeeds(args: &[&str]) -> (String, String) {
    let out = geotraj(args);
    let stderr = String::from_utf8_lossy(&out.stderr).to_string();
    assert!(out.status.success(), "{args:?}: {stderr}");
    (String::from_utf8_lossy(&out.stdout).to_string(), stderr)
}

/// Runs a command expected to fail and returns its stderr, checking it is one `error:` line
/// and no panic.
pub fn fails_with_one_line(args: &[&str]) -> String {
    let out = geotraj(args);
    let stderr = String::from_utf8_lossy(&out.stderr).to_string();
    assert!(!out.status.success(), "{args:?} succeeded");
    assert!(stderr.starts_with("error: "), "{args:?}: {stderr}");
    assert_eq!(stderr.trim_end().lines().count(), 1, "{args:?}: {stderr}");
    assert!(!stderr.contains("panicked"), "{args:?} panicked: {stderr}");
    stderr
}

/// The number after `label` in a summary.
pub fn summary_value(summary: &str, label: &str) -> f64 {
    let line = summary
        .lines()
        .find(|l| l.starts_with(label))
        .unwrap_or_else(|| panic!("no {label:?} in {summary}"));
    line[label.len()..]
        .split_whitespace()
        .next()
        .unwrap()
        .parse()
        .unwrap()
}
