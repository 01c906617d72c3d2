//! Small dense joint-space linear algebra stored inline, so that the geodesic right-hand side
//! allocates nothing. 3-D quantities use `nalgebra`.

pub mod cholesky;
pub mod complex;
pub(crate) mod instruction_set;
pub mod joint_matrix;
pub mod joint_vector;
pub(crate) mod lanes;
pub mod real_eigen;
pub mod real_schur;
pub(crate) mod sin_cos;
pub mod spd_inverse;

pub use cholesky::Cholesky;
pub use joint_matrix::JointMatrix;
pub use joint_vector::{JointVector, MAX_JOINTS};
pub use real_eigen::{EigenBlock, RealEigen};
pub use real_schur::RealSchur;
