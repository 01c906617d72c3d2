//! The trajectory as CSV, one line per sample, written as the samples come
//! ([`CsvWriter`]): `t,q1..qN,dq1..dqN,ddq1..ddqN,dddq1..dddqN,x,y,z,nx,ny,nz,ox,oy,oz,ax,ay,az`
//! in s, rad (m for prismatic joints) and m.
//!
//! Every number is printed in its shortest form that reads back to the same `f64` (the
//! Schubfach algorithm of the `zmij` crate, the one `serde_json` prints with), and joint
//! values `-0.0` as `0.0`. A line has `4 N + 13` numbers; [`csv_line_bound`] bounds its length.

use super::{Trajectory, TrajectorySample};
use std::io::Write;

/// The header line (without newline) for `n` joints.
pub fn csv_header(n: usize) -> String {
    let mut cols = vec!["t".to_string()];
    for prefix in ["q", "dq", "ddq", "dddq"] {
        cols.extend((1..=n).map(|i| format!("{prefix}{i}")));
    }
    cols.extend(
        [
            "x", "y", "z", "nx", "ny", "nz", "ox", "oy", "oz", "ax", "ay", "az",
        ]
        .map(String::from),
    );
    cols.join(",")
}

/// The longest a data line for `n` joints can be (bytes, newline included): `4 n + 13`
/// numbers of at most 24 characters (`-d.ddddddddddddddddde-308`) and their separators.
pub fn csv_line_bound(n: usize) -> usize {
    (4 * n + 13) * 25
}

/// Writes the header on creation, then one line per [`CsvWriter::write_sample`], each
/// formatted into a reused line buffer and handed to `out` in one `write_all` (give it a
/// [`std::io::BufWriter`] for a file).
pub struct CsvWriter<W: Write> {
    out: W,
    n: usize,
    line: Vec<u8>,
    number: zmij::Buffer,
}

impl<W: Write> CsvWriter<W> {
    /// Writes the header line for `n` joints to `out`.
    pub fn new(mut out: W, n: usize) -> std::io::Result<CsvWriter<W>> {
        out.write_all(csv_header(n).as_bytes())?;
        out.write_all(b"\n")?;
        Ok(CsvWriter {
            out,
            n,
            line: Vec::with_capacity(csv_line_bound(n)),
            number: zmij::Buffer::new(),
        })
    }

    /// The line of `s` (with its newline) in the writer's line buffer, not written.
    pub fn format_sample(&mut self, s: &TrajectorySample) -> &[u8] {
        let line = &mut self.line;
        let number = &mut self.number;
        line.clear();
        line.extend_from_slice(number.format(s.t).as_bytes());
        for v in [&s.q, &s.qd, &s.qdd, &s.qddd] {
            for x in &v[..self.n] {
                line.push(b',');
                // `x + 0.0` turns -0 into 0 and changes no other value.
                line.extend_from_slice(number.format(x + 0.0).as_bytes());
            }
        }
        for x in s.tool.position.iter() {
            line.push(b',');
            line.extend_from_slice(number.format(*x).as_bytes());
        }
        for c in 0..3 {
            for r in 0..3 {
                line.push(b',');
                line.extend_from_slice(number.format(s.tool.rotation[(r, c)]).as_bytes());
            }
        }
        line.push(b'\n');
        &self.line
    }

    /// Writes the line of `s`.
    pub fn write_sample(&mut self, s: &TrajectorySample) -> std::io::Result<()> {
        self.format_sample(s);
        self.out.write_all(&self.line)
    }

    /// Flushes and returns the output.
    pub fn finish(mut self) -> std::io::Result<W> {
        self.out.flush()?;
        Ok(self.out)
    }
}

/// Writes the whole CSV of `trajectory` to `out`.
pub fn write_csv(trajectory: &Trajectory, out: impl Write) -> std::io::Result<()> {
    let mut w = CsvWriter::new(out, trajectory.joint_names.len())?;
    for s in &trajectory.samples {
        w.write_sample(s)?;
    }
    w.finish().map(drop)
}
