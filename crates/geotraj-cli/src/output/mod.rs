//! Trajectory files: CSV and ROS-style JSON, the atomic writing of every file, and the
//! streaming of samples to a file or stdout.

pub mod atomic;
mod csv;
pub mod stream;

pub use csv::trajectory_csv;
