//! The trajectory as CSV text ([`geotraj::trajectory::CsvWriter`] documents the columns and
//! the number format).

use geotraj::trajectory::{write_csv, Trajectory};

/// The whole CSV text.
pub fn trajectory_csv(trajectory: &Trajectory) -> String {
    let mut out = Vec::new();
    write_csv(trajectory, &mut out).expect("writing to memory does not fail");
    String::from_utf8(out).expect("the CSV is ASCII")
}
