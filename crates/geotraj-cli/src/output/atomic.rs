//! Every file the tool writes goes through [`write_atomically`]: the bytes go to a temporary
//! file beside the target (same folder, so the same filesystem), which is flushed to disk
//! (`sync_all`) and then renamed over the target. A reader sees the old file or the whole new
//! one, never a part.
//!
//! On a failure (full disk, file-size limit, permission) the temporary file is removed and the
//! target keeps its previous content. On SIGINT (Ctrl-C) or SIGTERM, [`install_signal_cleanup`]
//! removes the temporary files still open and exits with 130 or 143 (128 + the signal number,
//! as a shell reports it). SIGKILL cannot be caught: the target then still holds its previous
//! content (the rename is the only step that touches it), but a temporary file
//! `.NAME.PID.N.tmp` may stay behind.

use crate::error::CliError;
use std::collections::BTreeSet;
use std::io::Write;
use std::path::{Path, PathBuf};
use std::sync::atomic::{AtomicU64, Ordering};
use std::sync::{Mutex, MutexGuard};

/// The temporary files being written, removed by the signal handler. Holding its lock orders
/// a write's rename against a signal: the handler exits while holding it, so a file renamed
/// before is complete and a file not renamed is removed.
static PENDING: Mutex<BTreeSet<PathBuf>> = Mutex::new(BTreeSet::new());

/// Distinguishes the temporary files of one process.
static COUNTER: AtomicU64 = AtomicU64::new(0);

fn pending() -> MutexGuard<'static, BTreeSet<PathBuf>> {
    // A panic while holding the lock leaves the set as it was: still usable.
    PENDING.lock().unwrap_or_else(|e| e.into_inner())
}

/// Removes the temporary files of interrupted writes and exits `128 + signal` on SIGINT and
/// SIGTERM. Catches SIGXFSZ too, so that a write past a file-size limit (`ulimit -f`) fails
/// with an error (and is cleaned up) instead of ending the process. Call once, before any
/// write; without it a signal ends the process as usual (and may leave a temporary file, as
/// SIGKILL does).
pub fn install_signal_cleanup() -> std::io::Result<()> {
    use signal_hook::consts::{SIGINT, SIGTERM, SIGXFSZ};
    let mut signals = signal_hook::iterator::Signals::new([SIGINT, SIGTERM, SIGXFSZ])?;
    std::thread::Builder::new()
        .name("signal-cleanup".into())
        .spawn(move || {
            for signal in signals.forever() {
                if signal == SIGXFSZ {
                    // The write that crossed the limit returns EFBIG; its caller cleans up.
                    continue;
                }
                let files = pending();
                for f in files.iter() {
                    let _ = std::fs::remove_file(f);
                }
                // Exits with the lock held: no write renames or starts after this point.
                std::process::exit(128 + signal);
            }
        })?;
    Ok(())
}

/// The temporary file for `target`: `.NAME.PID.N.tmp` in the same folder.
fn temporary_path(target: &Path) -> PathBuf {
    let name = target
        .file_name()
        .map(|n| n.to_string_lossy().into_owned())
        .unwrap_or_else(|| "output".into());
    let n = COUNTER.fetch_add(1, Ordering::Relaxed);
    target.with_file_name(format!(".{name}.{}.{n}.tmp", std::process::id()))
}

fn io_error<'a>(
    action: &'static str,
    path: &'a Path,
) -> impl FnOnce(std::io::Error) -> CliError + 'a {
    move |source| CliError::Io {
        action,
        path: path.to_path_buf(),
        source,
    }
}

/// Writes `bytes` to `path` atomically (module docs), creating its folder.
///
/// Errors: [`CliError::Io`] naming the target (the folder cannot be created, the temporary file
/// cannot be written or flushed, the rename fails); the target is then unchanged and the
/// temporary file removed.
pub fn write_atomically(path: &Path, bytes: &[u8]) -> Result<(), CliError> {
    if let Some(dir) = path.parent().filter(|d| !d.as_os_str().is_empty()) {
        std::fs::create_dir_all(dir).map_err(io_error("cannot create directory", dir))?;
    }
    replace_file(path, bytes).map_err(io_error("cannot write", path))
}

/// True when `path` exists and is neither a regular file nor a folder: a device such as
/// `/dev/null` or `/dev/stdout`, or a pipe. Such a target is a stream, not a file to replace.
pub fn is_stream(path: &Path) -> bool {
    std::fs::metadata(path).is_ok_and(|m| !m.is_file() && !m.is_dir())
}

/// Replaces `path` (in an existing folder) by a file holding `bytes`, atomically (module
/// docs). On an error the target is unchanged and the temporary file removed. A device or a
/// pipe (`/dev/null`, `/dev/stdout`) is written directly: renaming over it would replace the
/// device itself.
pub fn replace_file(path: &Path, bytes: &[u8]) -> std::io::Result<()> {
    replace_file_with(path, |w| w.write_all(bytes))
}

/// Writes `path` atomically (module docs) with what `write` writes to it, creating its folder:
/// the streaming form of [`write_atomically`]. `write` gets a buffered writer on the temporary
/// file (or on the device); if it fails, or the flush or rename does, the target keeps its
/// previous content and the temporary file is removed.
///
/// Errors: [`CliError::Io`] naming the target for a failed write, flush or rename; an error
/// of `write` other than a write error ([`CliError`] carried through [`StreamError`]) as is.
pub fn write_atomically_with(
    path: &Path,
    write: impl FnOnce(&mut dyn Write) -> Result<(), StreamError>,
) -> Result<(), CliError> {
    if let Some(dir) = path.parent().filter(|d| !d.as_os_str().is_empty()) {
        std::fs::create_dir_all(dir).map_err(io_error("cannot create directory", dir))?;
    }
    let mut inner: Option<CliError> = None;
    let result = replace_file_with(path, |w| match write(w) {
        Ok(()) => Ok(()),
        Err(StreamError::Io(e)) => Err(e),
        Err(StreamError::Cli(e)) => {
            inner = Some(e);
            Err(std::io::Error::other("stopped by an error of the content"))
        }
    });
    match (result, inner) {
        (_, Some(e)) => Err(e),
        (r, None) => r.map_err(io_error("cannot write", path)),
    }
}

/// Why a streaming write ([`write_atomically_with`]) stopped: the output failed, or the
/// content did (a limit violation found mid-stream).
#[derive(Debug)]
pub enum StreamError {
    /// Writing failed.
    Io(std::io::Error),
    /// The content is wrong: the file is not replaced.
    Cli(CliError),
}

impl From<std::io::Error> for StreamError {
    fn from(e: std::io::Error) -> Self {
        StreamError::Io(e)
    }
}

/// [`replace_file`] with the content written by `write` through a buffer.
fn replace_file_with(
    path: &Path,
    write: impl FnOnce(&mut dyn Write) -> std::io::Result<()>,
) -> std::io::Result<()> {
    if is_stream(path) {
        let stream = std::fs::OpenOptions::new().write(true).open(path)?;
        let mut buffered = std::io::BufWriter::with_capacity(WRITE_BUFFER, stream);
        return write(&mut buffered).and_then(|()| buffered.flush());
    }
    let temp = temporary_path(path);
    let file = {
        let mut files = pending();
        let file = std::fs::OpenOptions::new()
            .write(true)
            .create_new(true)
            .open(&temp)?;
        files.insert(temp.clone());
        file
    };
    let mut buffered = std::io::BufWriter::with_capacity(WRITE_BUFFER, file);
    let written = write(&mut buffered)
        .and_then(|()| buffered.flush())
        .and_then(|()| buffered.get_ref().sync_all());
    drop(buffered);
    let mut files = pending();
    let result = written.and_then(|()| std::fs::rename(&temp, path));
    if result.is_err() {
        let _ = std::fs::remove_file(&temp);
    }
    files.remove(&temp);
    result
}

/// The write buffer of a streamed file (bytes): large enough that each system call moves
/// many lines, small against the memory a plan may use.
pub const WRITE_BUFFER: usize = 1 << 20;

/// The trajectory file formats `plan --out` accepts, by extension (compared without case).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum TrajectoryFormat {
    /// `.csv`.
    Csv,
    /// `.json`: ROS `JointTrajectory` fields.
    Json,
}

/// The accepted extensions, for messages.
pub const TRAJECTORY_EXTENSIONS: &str = ".csv, .json";

impl TrajectoryFormat {
    /// The format of `path` by its extension, case-insensitively; an unknown or missing
    /// extension is an error naming the accepted ones, except that a device or pipe without
    /// one (`/dev/null`, `/dev/stdout`) gets CSV.
    pub fn of(flag: &str, path: &Path) -> Result<TrajectoryFormat, CliError> {
        let ext = path
            .extension()
            .map(|e| e.to_string_lossy().to_ascii_lowercase());
        match ext.as_deref() {
            Some("csv") => Ok(TrajectoryFormat::Csv),
            Some("json") => Ok(TrajectoryFormat::Json),
            None if is_stream(path) => Ok(TrajectoryFormat::Csv),
            other => Err(CliError::argument(
                flag,
                format!(
                    "{}: {}; accepted: {TRAJECTORY_EXTENSIONS} (in any case)",
                    path.display(),
                    match other {
                        Some(e) => format!("unknown extension .{e}"),
                        None => "no extension".to_string(),
                    }
                ),
            )),
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn dir(name: &str) -> PathBuf {
        let d = std::env::temp_dir().join(format!("geotraj-atomic-{}-{name}", std::process::id()));
        let _ = std::fs::remove_dir_all(&d);
        std::fs::create_dir_all(&d).unwrap();
        d
    }

    fn entries(d: &Path) -> Vec<String> {
        let mut v: Vec<String> = std::fs::read_dir(d)
            .unwrap()
            .map(|e| e.unwrap().file_name().to_string_lossy().into_owned())
            .collect();
        v.sort();
        v
    }

    #[test]
    fn replaces_the_target_and_leaves_nothing_beside_it() {
        let d = dir("replace");
        let target = d.join("a.csv");
        std::fs::write(&target, b"old").unwrap();
        write_atomically(&target, b"new content").unwrap();
        assert_eq!(std::fs::read(&target).unwrap(), b"new content");
        assert_eq!(entries(&d), vec!["a.csv"]);
    }

    #[test]
    fn a_failed_rename_keeps_the_target_and_removes_the_temporary_file() {
        // The target is a non-empty directory: the temporary file is written, the rename fails.
        let d = dir("failed-rename");
        let target = d.join("busy.csv");
        std::fs::create_dir(&target).unwrap();
        std::fs::write(target.join("inside"), b"kept").unwrap();
        let e = write_atomically(&target, b"new").unwrap_err();
        assert!(e.to_string().contains("busy.csv"), "{e}");
        assert_eq!(std::fs::read(target.join("inside")).unwrap(), b"kept");
        assert_eq!(entries(&d), vec!["busy.csv"]);
        // Other tests may be writing at the same time: only this folder's files count.
        assert!(!pending().iter().any(|p| p.starts_with(&d)));
    }

    #[test]
    fn a_device_is_written_directly_and_stays_a_device() {
        use std::os::unix::fs::FileTypeExt;
        let null = Path::new("/dev/null");
        assert_eq!(
            TrajectoryFormat::of("--out", null).unwrap(),
            TrajectoryFormat::Csv
        );
        write_atomically(null, b"discarded").unwrap();
        assert!(std::fs::metadata(null)
            .unwrap()
            .file_type()
            .is_char_device());
    }

    #[test]
    fn formats_by_extension_in_any_case_and_unknown_ones_are_errors() {
        let f = |p: &str| TrajectoryFormat::of("--out", Path::new(p));
        assert_eq!(f("x.csv").unwrap(), TrajectoryFormat::Csv);
        assert_eq!(f("X.JSON").unwrap(), TrajectoryFormat::Json);
        assert_eq!(f("dir.v2/x.Csv").unwrap(), TrajectoryFormat::Csv);
        let e = f("x.txt").unwrap_err().to_string();
        assert!(e.contains(".txt") && e.contains(".csv, .json"), "{e}");
        let e = f("trajectory").unwrap_err().to_string();
        assert!(e.contains("no extension"), "{e}");
    }
}
