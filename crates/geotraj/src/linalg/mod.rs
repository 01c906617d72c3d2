//! Small dense joint-space linear algebra stored inline, so that the geodesic right-hand side
//! allocates nothing. 3-D quantities use `nalgebra`.

pub mod cholesky;
pub mod complex_lu;
pub mod dense_lu;
pub mod joint_matrix;
pub mod joint_vector;
pub mod lu;
pub(crate) mod sin_cos;

pub use cholesky::{Cholesky, NotPositiveDefinite};
pub use complex_lu::ComplexLu;
pub use dense_lu::DenseLu;
pub use joint_matrix::JointMatrix;
pub use joint_vector::{JointVector, MAX_JOINTS};
pub use lu::Lu;
