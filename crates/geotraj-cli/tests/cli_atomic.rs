//! Output files are replaced atomically: a write that fails (a file-size limit) or a process
//! ended by SIGTERM or SIGINT mid-write leaves the previous file byte for byte and no temporary
//! file; SIGKILL leaves the previous file (a temporary file may remain: it cannot be caught).

mod common;
use common::{fails_with_one_line, temp_dir};
use std::path::{Path, PathBuf};
use std::process::{Command, Stdio};
use std::time::{Duration, Instant};

const FROM: &str = "-1.73173,-0.43816,-1.93838,0.06514,-0.53183,-0.65825";
const TO: &str = "-1.33122,-0.38488,-1.89743,0.05567,-0.52889,-0.55279";
const PREVIOUS: &[u8] = b"t,q1\n0,1\n(the previous file)\n";

fn entries(dir: &Path) -> Vec<String> {
    let mut v: Vec<String> = std::fs::read_dir(dir)
        .unwrap()
        .map(|e| e.unwrap().file_name().to_string_lossy().into_owned())
        .collect();
    v.sort();
    v
}

fn plan_args(out: &Path, rate: &str) -> Vec<String> {
    [
        "plan", "--robot", "rs06l", "--from", FROM, "--to", TO, "--rate", rate, "--out",
    ]
    .iter()
    .map(|s| s.to_string())
    .chain([out.to_str().unwrap().to_string()])
    .collect()
}

#[test]
fn a_write_past_the_file_size_limit_keeps_the_previous_file_and_leaves_no_temporary() {
    for name in ["move.csv", "move.json"] {
        let dir = temp_dir(&format!("ulimit-{name}"));
        let target = dir.join(name);
        std::fs::write(&target, PREVIOUS).unwrap();
        // 64 blocks of 512 bytes: the 1 kHz move's file (about 3 MB) does not fit.
        let out = Command::new("sh")
            .arg("-c")
            .arg("ulimit -f 64; exec \"$0\" \"$@\"")
            .arg(env!("CARGO_BIN_EXE_geotraj"))
            .args(plan_args(&target, "1000"))
            .output()
            .unwrap();
        let stderr = String::from_utf8_lossy(&out.stderr);
        assert_eq!(out.status.code(), Some(1), "{stderr}");
        assert!(
            stderr.contains("cannot write") && stderr.contains(name),
            "{stderr}"
        );
        assert_eq!(std::fs::read(&target).unwrap(), PREVIOUS);
        assert_eq!(entries(&dir), vec![name.to_string()]);
    }
}

#[test]
fn an_unknown_extension_is_refused_before_planning_and_writes_nothing() {
    let dir = temp_dir("extension");
    let target = dir.join("move.txt");
    let e = fails_with_one_line(
        &plan_args(&target, "100")
            .iter()
            .map(|s| s.as_str())
            .collect::<Vec<_>>(),
    );
    assert!(e.contains(".txt") && e.contains(".csv, .json"), "{e}");
    assert!(entries(&dir).is_empty());
    // Upper case is the same format.
    let target = dir.join("MOVE.JSON");
    let out = common::geotraj(
        &plan_args(&target, "10")
            .iter()
            .map(|s| s.as_str())
            .collect::<Vec<_>>(),
    );
    assert!(out.status.success());
    let v: serde_json::Value = serde_json::from_slice(&std::fs::read(&target).unwrap()).unwrap();
    assert_eq!(v["points"].as_array().unwrap().len(), 51);
}

/// Starts a large write (the move at `rate`) over the previous file and sends `signal` as soon
/// as the temporary file exists. Returns the exit status and whether the signal arrived while
/// the temporary file existed (false: the process had already finished).
fn kill_mid_write(dir: &Path, target: &PathBuf, signal: &str) -> (std::process::ExitStatus, bool) {
    std::fs::write(target, PREVIOUS).unwrap();
    let mut child = Command::new(env!("CARGO_BIN_EXE_geotraj"))
        .args(plan_args(target, "40000"))
        .stdout(Stdio::null())
        .stderr(Stdio::null())
        .spawn()
        .unwrap();
    let t0 = Instant::now();
    let mut mid_write = false;
    while t0.elapsed() < Duration::from_secs(60) {
        if child.try_wait().unwrap().is_some() {
            break;
        }
        if entries(dir).iter().any(|e| e.ends_with(".tmp")) {
            let sent = Command::new("kill")
                .args([signal, &child.id().to_string()])
                .status()
                .unwrap();
            assert!(sent.success());
            mid_write = true;
            break;
        }
        std::thread::sleep(Duration::from_micros(200));
    }
    let status = child.wait().unwrap();
    // Still mid-write only if the rename had not happened when the signal arrived.
    let mid_write = mid_write && std::fs::read(target).unwrap() == PREVIOUS;
    (status, mid_write)
}

#[test]
fn sigterm_and_sigint_mid_write_keep_the_previous_file_and_remove_the_temporary() {
    for (signal, code) in [("-TERM", 143), ("-INT", 130)] {
        let dir = temp_dir(&format!("signal{signal}"));
        let target = dir.join("move.csv");
        let mut caught = 0;
        for _ in 0..10 {
            let (status, mid_write) = kill_mid_write(&dir, &target, signal);
            if mid_write {
                caught += 1;
                assert_eq!(status.code(), Some(code), "{signal}: {status:?}");
            }
            // Either way: the previous file or the complete new one, and nothing beside it.
            let bytes = std::fs::read(&target).unwrap();
            assert!(bytes == PREVIOUS || bytes.ends_with(b"\n") && bytes.len() > 1 << 20);
            assert_eq!(entries(&dir), vec!["move.csv".to_string()], "{signal}");
            if caught > 0 {
                break;
            }
        }
        assert!(
            caught > 0,
            "{signal}: the write always finished before the signal"
        );
    }
}

#[test]
fn sigkill_mid_write_keeps_the_previous_file() {
    let dir = temp_dir("sigkill");
    let target = dir.join("move.csv");
    let mut caught = false;
    for _ in 0..10 {
        let (status, mid_write) = kill_mid_write(&dir, &target, "-KILL");
        if mid_write {
            assert_eq!(status.code(), None, "{status:?}");
            assert_eq!(std::fs::read(&target).unwrap(), PREVIOUS);
            caught = true;
            break;
        }
    }
    assert!(caught, "the write always finished before the signal");
}
