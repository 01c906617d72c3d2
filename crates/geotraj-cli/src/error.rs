//! Errors of the command-line tool: the library's, files, and argument values.

use std::path::PathBuf;
use thiserror::Error;

/// A failure that ends the command with a one-line message and exit code 1.
#[derive(Debug, Error)]
pub enum CliError {
    /// The library refused or failed.
    #[error(transparent)]
    Library(#[from] geotraj::Error),
    /// A robot model that is not valid.
    #[error("robot {origin}: {source}")]
    Robot {
        /// File or name.
        origin: String,
        /// Why.
        source: geotraj::RobotError,
    },
    /// A file that cannot be read or written.
    #[error("{action} {path}: {source}")]
    Io {
        /// "cannot read", "cannot write".
        action: &'static str,
        /// The file.
        path: PathBuf,
        /// The OS error.
        source: std::io::Error,
    },
    /// A robot file that does not parse.
    #[error("robot file {path}: {message}")]
    RobotFile {
        /// The file.
        path: PathBuf,
        /// The parser's message.
        message: String,
    },
    /// `--robot NAME` with an unknown name.
    #[error("unknown robot {name:?}: not a file, and not one of the built-in robots ({known})")]
    UnknownRobot {
        /// The name given.
        name: String,
        /// The built-in names.
        known: String,
    },
    /// An argument value that does not parse or is out of range.
    #[error("{flag}: {message}")]
    Argument {
        /// The flag.
        flag: String,
        /// What is wrong.
        message: String,
    },
    /// The path meets a kinematic singularity ([`geotraj::Error::Singularity`]) at time `t`.
    #[error("{}", singularity_message(source, *t))]
    Singularity {
        /// Time (s) of the move where the integration stopped.
        t: f64,
        /// The library's error.
        source: geotraj::Error,
    },
    /// A library error with the flag that avoids it.
    #[error("{source}; {hint}")]
    Hinted {
        /// The library's error.
        source: geotraj::Error,
        /// What to do.
        hint: &'static str,
    },
    /// A computed output that is not finite although every input was: the inputs (or the
    /// model's numbers) are too large for double precision.
    #[error("{quantity} is not finite at {place}: {cause}")]
    Overflow {
        /// What overflowed, as printed ("C(q, qd) qd", "M(q)", "the tool position").
        quantity: &'static str,
        /// The first entry that is not finite ("joint 1 (panda_joint1)", "entry (1, 2)").
        place: String,
        /// Which inputs are too large, with their magnitudes.
        cause: String,
    },
    /// Jobs of a batch failed (their errors are on their result lines).
    #[error("{failed} of {jobs} jobs failed; their errors are in {out}")]
    BatchFailed {
        /// Jobs that failed.
        failed: usize,
        /// Jobs read.
        jobs: usize,
        /// The results file.
        out: PathBuf,
    },
    /// Writing a plot failed.
    #[error("plot: {0}")]
    Plot(String),
    /// A trajectory file larger than the free space where it goes, refused before sampling.
    #[error(
        "{target}: the trajectory would take about {} ({samples} samples of about {:.0} bytes \
         each), more than the {} free there; lower --rate or --duration, or write elsewhere",
        byte_size(*bytes),
        *bytes as f64 / *samples as f64,
        byte_size(*available)
    )]
    OutputTooLarge {
        /// The file (or "stdout").
        target: String,
        /// Estimated size (bytes).
        bytes: u64,
        /// Number of samples.
        samples: usize,
        /// Free space for an unprivileged user on the file's filesystem (bytes).
        available: u64,
    },
}

/// `bytes` in bytes and in the largest decimal unit that keeps it at least 1: "7.0 GB
/// (7000000000 bytes)".
pub fn byte_size(bytes: u64) -> String {
    let units = [(1e12, "TB"), (1e9, "GB"), (1e6, "MB"), (1e3, "kB")];
    match units.iter().find(|(scale, _)| bytes as f64 >= *scale) {
        Some((scale, unit)) => format!("{:.1} {unit} ({bytes} bytes)", bytes as f64 / scale),
        None => format!("{bytes} bytes"),
    }
}

impl CliError {
    /// An argument error.
    pub fn argument(flag: &str, message: impl Into<String>) -> CliError {
        CliError::Argument {
            flag: flag.to_string(),
            message: message.into(),
        }
    }
}

/// The command-line wording of a singularity: the time on the move, the flags that avoid it.
fn singularity_message(error: &geotraj::Error, t: f64) -> String {
    let geotraj::Error::Singularity {
        kind,
        closeness,
        s,
        tool_position: [x, y, z],
        sigma_min,
        straight_line,
        regularized,
        cause,
        ..
    } = error
    else {
        return error.to_string();
    };
    let path = if *straight_line {
        "the straight tool line"
    } else {
        "the geodesic"
    };
    let hint = if *regularized {
        "raise --lambda to bound the joint speed more tightly"
    } else {
        "the pose metric needs unbounded joint speed there: use --metric pose+joint \
         (joint-term weight --lambda), or --metric auto to let the planner choose the least \
         regularization within the velocity limits"
    };
    format!(
        "{path} comes within {} of a {kind} singularity at t = {t:.3} s (path parameter \
         s = {s:.4}), tool at ({x:.4}, {y:.4}, {z:.4}) m; smallest singular value of the \
         weighted Jacobian {sigma_min:.3e} ({cause}); {hint}",
        kind.describe_closeness(*closeness)
    )
}
