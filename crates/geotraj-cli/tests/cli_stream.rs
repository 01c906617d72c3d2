//! `plan` streams its samples to a file or stdout: the bytes equal those of the trajectory
//! held in memory (the path `--report` takes, and `geotraj paper`'s file), a limit violation
//! mid-stream keeps the previous file, and requests beyond the cap or the free space are
//! refused before any sampling, with the size they would write.

mod common;
use common::{fails_with_one_line, geotraj, succeeds, temp_dir};
use std::time::{Duration, Instant};

const FROM: &str = "-1.73173,-0.43816,-1.93838,0.06514,-0.53183,-0.65825";
const TO: &str = "-1.33122,-0.38488,-1.89743,0.05567,-0.52889,-0.55279";

fn plan(extra: &[&str]) -> (String, String) {
    let mut args = vec!["plan", "--robot", "rs06l", "--from", FROM, "--to", TO];
    args.extend_from_slice(extra);
    succeeds(&args)
}

#[test]
fn streaming_output_equals_the_in_memory_output_byte_for_byte_on_the_papers_move() {
    let dir = temp_dir("stream-equal");
    let p = |name: &str| dir.join(name).to_string_lossy().into_owned();
    for law in ["uniform", "quintic"] {
        for ext in ["csv", "json"] {
            let streamed = p(&format!("streamed-{law}.{ext}"));
            let held = p(&format!("held-{law}.{ext}"));
            let report = p(&format!("report-{law}-{ext}.html"));
            plan(&["--time-law", law, "--out", &streamed]);
            // With --report the trajectory is sampled into memory, then written.
            plan(&["--time-law", law, "--out", &held, "--report", &report]);
            let (a, b) = (
                std::fs::read(&streamed).unwrap(),
                std::fs::read(&held).unwrap(),
            );
            assert!(a.len() > 100_000, "{law} {ext}: {} bytes", a.len());
            assert!(a == b, "{law} {ext}: streamed and in-memory files differ");
        }
        // stdout streams too (two passes), the same bytes as the file.
        let (stdout, _) = plan(&["--time-law", law]);
        let file = std::fs::read(p(&format!("streamed-{law}.csv"))).unwrap();
        assert!(
            stdout.as_bytes() == file,
            "{law}: stdout differs from the file"
        );
    }
    // `geotraj paper` writes the paper's move (1 kHz, uniform, L = 1 mm) from memory.
    let paper_dir = p("paper");
    succeeds(&["paper", "--out", &paper_dir]);
    let paper = std::fs::read(dir.join("paper").join("trajectory.csv")).unwrap();
    let (stdout, _) = plan(&[]);
    assert!(
        stdout.as_bytes() == paper,
        "plan's stream differs from paper's file"
    );
}

/// `plan` of the move on the UR5 (velocity limits 180 deg/s) in `duration` s, quintic.
fn ur5_quintic(duration: &str, extra: &[&str]) -> std::process::Output {
    let mut args = vec![
        "plan",
        "--robot",
        "ur5",
        "--from",
        FROM,
        "--to",
        TO,
        "--time-law",
        "quintic",
        "--duration",
        duration,
    ];
    args.extend_from_slice(extra);
    geotraj(&args)
}

#[test]
fn a_limit_violation_mid_stream_is_an_error_and_keeps_the_previous_file() {
    let dir = temp_dir("stream-violation");
    for ext in ["csv", "json"] {
        let target = dir.join(format!("move.{ext}"));
        std::fs::write(&target, b"previous").unwrap();
        let t = target.to_string_lossy().into_owned();
        // A quintic law starts at rest: the velocity limit is crossed mid-move.
        let out = ur5_quintic("0.2", &["--out", &t]);
        let e = String::from_utf8_lossy(&out.stderr).to_string();
        assert!(!out.status.success(), "{e}");
        assert!(e.starts_with("error: velocity limit violated"), "{e}");
        let at: f64 = e
            .split("t = ")
            .nth(1)
            .unwrap()
            .split(' ')
            .next()
            .unwrap()
            .parse()
            .unwrap();
        assert!(at > 0.01 && at < 0.19, "{e}");
        assert_eq!(std::fs::read(&target).unwrap(), b"previous");
        let names: Vec<_> = std::fs::read_dir(&dir)
            .unwrap()
            .map(|e| e.unwrap().file_name().to_string_lossy().into_owned())
            .collect();
        assert!(names.iter().all(|n| !n.ends_with(".tmp")), "{names:?}");
        // Reported instead of enforced: the file is written, the warning names the violation.
        let out = ur5_quintic("0.2", &["--out", &t, "--allow-limit-violations"]);
        assert!(out.status.success());
        let e = String::from_utf8_lossy(&out.stderr).to_string();
        assert!(
            e.contains("velocity limit violated: joint 1 (shoulder_pan) = "),
            "{e}"
        );
        assert!(e.contains(&format!("at t = {at} s")), "{e}");
        assert!(std::fs::metadata(&target).unwrap().len() > 1000);
    }
    // To stdout the first pass finds the violation: an error and no output at all.
    let out = ur5_quintic("0.2", &[]);
    assert!(!out.status.success());
    assert!(out.stdout.is_empty());
}

/// Free bytes on the filesystem of `dir`, by `df`.
fn free_bytes(dir: &std::path::Path) -> f64 {
    let out = std::process::Command::new("df")
        .args(["-B1", "--output=avail"])
        .arg(dir)
        .output()
        .unwrap();
    String::from_utf8(out.stdout)
        .unwrap()
        .lines()
        .nth(1)
        .unwrap()
        .trim()
        .parse()
        .unwrap()
}

#[test]
fn oversized_requests_are_refused_up_front_naming_their_size() {
    let t0 = Instant::now();
    // Beyond the streaming cap, to stdout.
    let e = fails_with_one_line(&[
        "plan",
        "--robot",
        "rs06l",
        "--from",
        FROM,
        "--to",
        TO,
        "--rate",
        "1e5",
        "--duration",
        "1e5",
    ]);
    assert!(
        e.contains("number of samples") && e.contains("10000000000"),
        "{e}"
    );
    assert!(e.contains("at most 1000000000"), "{e}");
    // Beyond the in-memory cap when a report needs the samples held.
    let dir = temp_dir("stream-refuse");
    let report = dir.join("r.html").to_string_lossy().into_owned();
    let e = fails_with_one_line(&[
        "plan",
        "--robot",
        "rs06l",
        "--from",
        FROM,
        "--to",
        TO,
        "--rate",
        "1e4",
        "--duration",
        "1e3",
        "--report",
        &report,
    ]);
    assert!(
        e.contains("10000000") && e.contains("at most 1000000 "),
        "{e}"
    );
    assert!(t0.elapsed() < Duration::from_secs(2), "{:?}", t0.elapsed());
    // Beyond the free space: a CSV line of the RS06L is over 500 bytes, so three times the
    // free space over 500 bytes of samples cannot fit (within the cap while the disk has
    // less than about 160 GB free; above that the cap refuses, as checked above).
    let free = free_bytes(&dir);
    let samples = (3.0 * free / 500.0).ceil().min(1e9 - 1.0);
    let duration = format!("{}", (samples / 1e5).ceil());
    let out = dir.join("huge.csv").to_string_lossy().into_owned();
    let t0 = Instant::now();
    let e = fails_with_one_line(&[
        "plan",
        "--robot",
        "rs06l",
        "--from",
        FROM,
        "--to",
        TO,
        "--rate",
        "1e5",
        "--duration",
        &duration,
        "--out",
        &out,
    ]);
    assert!(t0.elapsed() < Duration::from_secs(2), "{:?}", t0.elapsed());
    if 3.0 * free / 500.0 < 1e9 - 1.0 {
        assert!(e.contains("huge.csv") && e.contains("free there"), "{e}");
        let bytes: f64 = e
            .split(" (")
            .nth(1)
            .unwrap()
            .split(' ')
            .next()
            .unwrap()
            .parse()
            .unwrap();
        assert!(bytes > free, "{e}: {bytes} <= {free}");
    }
    assert!(!std::path::Path::new(&out).exists());
}
