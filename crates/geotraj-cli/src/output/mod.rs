//! Trajectory files: CSV and ROS-style JSON, and the atomic writing of every file.

pub mod atomic;
mod csv;
mod json;

pub use csv::trajectory_csv;
pub use json::trajectory_json;
