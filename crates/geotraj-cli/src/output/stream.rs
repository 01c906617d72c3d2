//! Streaming a trajectory to a file or stdout: the samples go from the
//! [`geotraj::trajectory::Sampler`] through a [`SampleWriter`] into a buffered writer one at a
//! time, so memory stays `O(1)` in the sample count (one sample, one line buffer, the write
//! buffer [`super::atomic::WRITE_BUFFER`]).
//!
//! Before any sampling, the output's size is estimated ([`estimate_size`]) and checked against
//! the free space of the target's filesystem ([`check_free_space`]); the sample count is
//! capped by [`geotraj::trajectory::MAX_STREAMED_SAMPLES`] in the library.

use super::atomic::TrajectoryFormat;
use crate::error::CliError;
use geotraj::trajectory::{CsvWriter, JsonWriter, Sampler, TrajectorySample};
use std::io::Write;
use std::path::Path;

/// The CSV or the JSON writer.
pub enum SampleWriter<W: Write> {
    /// CSV lines.
    Csv(CsvWriter<W>),
    /// ROS JointTrajectory points.
    Json(JsonWriter<W>),
}

impl<W: Write> SampleWriter<W> {
    /// Writes the header of `format` to `out`.
    pub fn new(
        format: TrajectoryFormat,
        out: W,
        joint_names: &[String],
    ) -> std::io::Result<SampleWriter<W>> {
        Ok(match format {
            TrajectoryFormat::Csv => SampleWriter::Csv(CsvWriter::new(out, joint_names.len())?),
            TrajectoryFormat::Json => SampleWriter::Json(JsonWriter::new(out, joint_names)?),
        })
    }

    /// Writes one sample.
    pub fn write_sample(&mut self, s: &TrajectorySample) -> std::io::Result<()> {
        match self {
            SampleWriter::Csv(w) => w.write_sample(s),
            SampleWriter::Json(w) => w.write_sample(s),
        }
    }

    /// The bytes one sample takes (its line or point, separator included).
    fn sample_bytes(&mut self, s: &TrajectorySample) -> usize {
        match self {
            SampleWriter::Csv(w) => w.format_sample(s).len(),
            SampleWriter::Json(w) => w.format_sample(s).len(),
        }
    }

    /// Writes the end (JSON's closing brackets) and flushes.
    pub fn finish(self) -> std::io::Result<W> {
        match self {
            SampleWriter::Csv(w) => w.finish(),
            SampleWriter::Json(w) => w.finish(),
        }
    }
}

/// Samples the estimate takes its mean line length from.
const ESTIMATE_SAMPLES: usize = 64;

/// The size (bytes) the whole output of `sampler` will have, estimated before sampling as
/// `header + closing + n * mean` with `mean` the mean length of the lines (points) of up to
/// 64 samples evenly spaced in `k` over the `n`, and the header and closing exact. A line's
/// length varies only with the digits its numbers need (at most [`geotraj::trajectory::csv_line_bound`]),
/// so the mean of a spread of samples is close to the whole's.
///
/// Errors: a sample that fails (as the stream itself would).
pub fn estimate_size(
    format: TrajectoryFormat,
    sampler: &mut Sampler,
    joint_names: &[String],
) -> Result<u64, geotraj::Error> {
    let mut ends = Vec::new();
    let n = sampler.sample_count();
    let mut writer = SampleWriter::new(format, &mut ends, joint_names).expect("writing to memory");
    let probes = n.min(ESTIMATE_SAMPLES);
    let mut total = 0usize;
    for i in 0..probes {
        let k = if probes == 1 {
            0
        } else {
            i * (n - 1) / (probes - 1)
        };
        total += writer.sample_bytes(&sampler.sample(k)?);
    }
    writer.finish().expect("writing to memory");
    let mean = total as f64 / probes as f64;
    Ok(ends.len() as u64 + (mean * n as f64).ceil() as u64)
}

/// The bytes an unprivileged user may still write on the filesystem of `path` (a file to be
/// created or replaced; its folder is asked): `f_bavail * f_frsize` of `statvfs(3)`.
pub fn available_space(path: &Path) -> std::io::Result<u64> {
    let dir = match path.parent().filter(|d| !d.as_os_str().is_empty()) {
        Some(d) => d,
        None => Path::new("."),
    };
    // The folder may not exist yet (it is created before writing): ask its nearest ancestor.
    let existing = dir
        .ancestors()
        .find(|d| d.exists())
        .unwrap_or(Path::new("."));
    let st = rustix::fs::statvfs(existing)?;
    Ok(st.f_bavail.saturating_mul(st.f_frsize))
}

/// The space left on the filesystem of stdout when it is a regular file (`> file`), else
/// `None` (a terminal or a pipe has no size to run out of).
pub fn stdout_available_space() -> Option<u64> {
    let stdout = std::io::stdout();
    let st = rustix::fs::fstat(&stdout).ok()?;
    if rustix::fs::FileType::from_raw_mode(st.st_mode) != rustix::fs::FileType::RegularFile {
        return None;
    }
    let vfs = rustix::fs::fstatvfs(&stdout).ok()?;
    Some(vfs.f_bavail.saturating_mul(vfs.f_frsize))
}

/// Refuses an output of `bytes` (of `samples` samples) that is larger than `available`.
/// A file being replaced frees its own size when renamed over, but only after the new one
/// is complete, so the whole new size must fit.
pub fn check_free_space(
    target: &str,
    bytes: u64,
    samples: usize,
    available: Option<u64>,
) -> Result<(), CliError> {
    match available {
        Some(available) if bytes > available => Err(CliError::OutputTooLarge {
            target: target.to_string(),
            bytes,
            samples,
            available,
        }),
        _ => Ok(()),
    }
}
