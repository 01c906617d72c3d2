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
    line: LineBuffer,
    number: zmij::Buffer,
}

/// A line being built: a buffer of fixed size (the longest line and the slack of one 16-byte
/// copy) and the length used, so that a number is copied in at most two fixed-size moves
/// instead of a variable-length copy.
pub(crate) struct LineBuffer {
    bytes: Vec<u8>,
    len: usize,
}

impl LineBuffer {
    /// Room for `capacity` bytes.
    pub(crate) fn new(capacity: usize) -> LineBuffer {
        LineBuffer {
            bytes: vec![0; capacity + 16],
            len: 0,
        }
    }

    pub(crate) fn clear(&mut self) {
        self.len = 0;
    }

    pub(crate) fn as_slice(&self) -> &[u8] {
        &self.bytes[..self.len]
    }

    /// Appends `text` (at most 32 bytes, as a number's): two overlapping 16- or 8-byte moves
    /// cover any length from 8 to 32.
    #[inline(always)]
    pub(crate) fn push_short(&mut self, text: &[u8]) {
        let (at, n) = (self.len, text.len());
        let dst = &mut self.bytes[at..at + n.max(16)];
        if n >= 16 {
            dst[..16].copy_from_slice(&text[..16]);
            dst[n - 16..n].copy_from_slice(&text[n - 16..]);
        } else if n >= 8 {
            dst[..8].copy_from_slice(&text[..8]);
            dst[n - 8..n].copy_from_slice(&text[n - 8..]);
        } else {
            for (d, s) in dst.iter_mut().zip(text) {
                *d = *s;
            }
        }
        self.len = at + n;
    }

    /// Appends one byte.
    #[inline(always)]
    pub(crate) fn push(&mut self, byte: u8) {
        self.bytes[self.len] = byte;
        self.len += 1;
    }
}

impl<W: Write> CsvWriter<W> {
    /// Writes the header line for `n` joints to `out`.
    pub fn new(mut out: W, n: usize) -> std::io::Result<CsvWriter<W>> {
        out.write_all(csv_header(n).as_bytes())?;
        out.write_all(b"\n")?;
        Ok(CsvWriter {
            out,
            n,
            line: LineBuffer::new(csv_line_bound(n)),
            number: zmij::Buffer::new(),
        })
    }

    /// The line of `s` (with its newline) in the writer's line buffer, not written.
    pub fn format_sample(&mut self, s: &TrajectorySample) -> &[u8] {
        let line = &mut self.line;
        let number = &mut self.number;
        line.clear();
        line.push_short(number.format(s.t).as_bytes());
        for v in [&s.q, &s.qd, &s.qdd, &s.qddd] {
            for x in &v[..self.n] {
                line.push(b',');
                // `x + 0.0` turns -0 into 0 and changes no other value.
                line.push_short(number.format(x + 0.0).as_bytes());
            }
        }
        for x in s.tool.position.iter() {
            line.push(b',');
            line.push_short(number.format(*x).as_bytes());
        }
        for c in 0..3 {
            for r in 0..3 {
                line.push(b',');
                line.push_short(number.format(s.tool.rotation[(r, c)]).as_bytes());
            }
        }
        line.push(b'\n');
        self.line.as_slice()
    }

    /// Writes the line of `s`.
    pub fn write_sample(&mut self, s: &TrajectorySample) -> std::io::Result<()> {
        self.format_sample(s);
        self.out.write_all(self.line.as_slice())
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
