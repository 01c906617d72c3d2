//! The trajectory as JSON with the field names of ROS `trajectory_msgs/JointTrajectory`
//! (`joint_names`, `points[].positions`, `velocities`, `accelerations`,
//! `time_from_start: {sec, nanosec}`) plus `jerks`, written point by point as the samples come
//! ([`JsonWriter`]).
//!
//! The text is that of `serde_json::to_string_pretty` on those fields (two-space indent, one
//! value per line, numbers in their shortest round-trip form by the `zmij` crate, which
//! `serde_json` prints with; `-0.0` written as `0.0`); `tests/trajectory_text.rs` compares the
//! two.

use super::{Trajectory, TrajectorySample};
use std::io::Write;

/// `t` (s, non-negative) as whole seconds and nanoseconds, rounded to the nearest nanosecond:
/// `(floor(round(1e9 t) / 1e9), round(1e9 t) mod 1e9)`.
pub fn ros_duration(t: f64) -> (i64, u32) {
    let total = (t * 1e9).round() as i64;
    (
        total.div_euclid(1_000_000_000),
        total.rem_euclid(1_000_000_000) as u32,
    )
}

/// `text` as a JSON string literal, escaped as `serde_json` escapes it (`\"`, `\\`, `\b`, `\f`,
/// `\n`, `\r`, `\t`, other control characters as `\u00XX`).
fn push_json_string(out: &mut Vec<u8>, text: &str) {
    out.push(b'"');
    for c in text.chars() {
        match c {
            '"' => out.extend_from_slice(b"\\\""),
            '\\' => out.extend_from_slice(b"\\\\"),
            '\u{8}' => out.extend_from_slice(b"\\b"),
            '\u{c}' => out.extend_from_slice(b"\\f"),
            '\n' => out.extend_from_slice(b"\\n"),
            '\r' => out.extend_from_slice(b"\\r"),
            '\t' => out.extend_from_slice(b"\\t"),
            c if (c as u32) < 0x20 => {
                out.extend_from_slice(format!("\\u{:04x}", c as u32).as_bytes());
            }
            c => {
                let mut buf = [0u8; 4];
                out.extend_from_slice(c.encode_utf8(&mut buf).as_bytes());
            }
        }
    }
    out.push(b'"');
}

/// Writes the opening (joint names) on creation, one point per
/// [`JsonWriter::write_sample`] (formatted into a reused buffer, handed to `out` in one
/// `write_all`), and the closing brackets on [`JsonWriter::finish`].
pub struct JsonWriter<W: Write> {
    out: W,
    n: usize,
    points: usize,
    text: Vec<u8>,
    number: zmij::Buffer,
}

impl<W: Write> JsonWriter<W> {
    /// Writes the opening of the message, with `joint_names`.
    pub fn new(mut out: W, joint_names: &[String]) -> std::io::Result<JsonWriter<W>> {
        let mut text = Vec::with_capacity(1024);
        text.extend_from_slice(b"{\n  \"joint_names\": [");
        for (k, name) in joint_names.iter().enumerate() {
            text.extend_from_slice(if k == 0 { b"\n    " } else { b",\n    " });
            push_json_string(&mut text, name);
        }
        text.extend_from_slice(if joint_names.is_empty() {
            b"],\n  \"points\": ["
        } else {
            b"\n  ],\n  \"points\": ["
        });
        out.write_all(&text)?;
        Ok(JsonWriter {
            out,
            n: joint_names.len(),
            points: 0,
            text,
            number: zmij::Buffer::new(),
        })
    }

    /// The text of the point of `s` (with the separator before it) in the writer's buffer,
    /// not written.
    pub fn format_sample(&mut self, s: &TrajectorySample) -> &[u8] {
        let text = &mut self.text;
        let number = &mut self.number;
        text.clear();
        text.extend_from_slice(if self.points == 0 {
            b"\n    {"
        } else {
            b",\n    {"
        });
        for (k, (name, v)) in [
            ("positions", &s.q),
            ("velocities", &s.qd),
            ("accelerations", &s.qdd),
            ("jerks", &s.qddd),
        ]
        .into_iter()
        .enumerate()
        {
            text.extend_from_slice(if k == 0 {
                b"\n      \""
            } else {
                b",\n      \""
            });
            text.extend_from_slice(name.as_bytes());
            text.extend_from_slice(b"\": [");
            for (i, x) in v[..self.n].iter().enumerate() {
                text.extend_from_slice(if i == 0 {
                    b"\n        "
                } else {
                    b",\n        "
                });
                // `x + 0.0` turns -0 into 0 and changes no other value.
                text.extend_from_slice(number.format(x + 0.0).as_bytes());
            }
            text.extend_from_slice(if self.n == 0 { b"]" } else { b"\n      ]" });
        }
        let (sec, nanosec) = ros_duration(s.t);
        text.extend_from_slice(b",\n      \"time_from_start\": {\n        \"sec\": ");
        text.extend_from_slice(sec.to_string().as_bytes());
        text.extend_from_slice(b",\n        \"nanosec\": ");
        text.extend_from_slice(nanosec.to_string().as_bytes());
        text.extend_from_slice(b"\n      }\n    }");
        &self.text
    }

    /// Writes the point of `s`.
    pub fn write_sample(&mut self, s: &TrajectorySample) -> std::io::Result<()> {
        self.format_sample(s);
        self.points += 1;
        self.out.write_all(&self.text)
    }

    /// Writes the closing brackets, flushes and returns the output.
    pub fn finish(mut self) -> std::io::Result<W> {
        self.out.write_all(if self.points == 0 {
            b"]\n}"
        } else {
            b"\n  ]\n}"
        })?;
        self.out.flush()?;
        Ok(self.out)
    }
}

/// Writes the whole JSON of `trajectory` to `out`.
pub fn write_json(trajectory: &Trajectory, out: impl Write) -> std::io::Result<()> {
    let mut w = JsonWriter::new(out, &trajectory.joint_names)?;
    for s in &trajectory.samples {
        w.write_sample(s)?;
    }
    w.finish().map(drop)
}
