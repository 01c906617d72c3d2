//! The specialised pieces behind the general entry points, for users who build their own
//! solver or check one: the collocation and continuation solvers on their own, the Chebyshev
//! grid, the closed-form and joint-line starts, the geodesic right-hand side and its
//! integration, and the singularity location. A planner needs none of them:
//! [`crate::planner::Planner`] and [`crate::geodesic::solve_geodesic`] choose and run them.

/// The geodesic solvers' building blocks (docs/design.md section 5).
pub mod geodesic {
    pub use crate::geodesic::collocation::chebyshev::ChebyshevGrid;
    pub use crate::geodesic::collocation::continuation::solve_by_continuation;
    pub use crate::geodesic::collocation::preconditioned_iteration::{
        solve_by_collocation, CollocationSolution,
    };
    pub use crate::geodesic::shooting::initial_guess::{
        closed_form_initial_velocity, joint_line_velocity,
    };
    pub use crate::geodesic::shooting::integrator::{integrate, integrate_on_grid};
    pub use crate::geodesic::singular_stop::{
        check_metric_rank, is_pure_pose, locate_singularity, pose_twist_weights,
    };
    pub use crate::geodesic::system::GeodesicSystem;
}

/// The joint-space factorizations the solvers use in place (allocation-free, fixed capacity).
pub mod linalg {
    pub use crate::linalg::cholesky::{Cholesky, NotPositiveDefinite};
    pub use crate::linalg::real_eigen::{EigenBlock, RealEigen};
    pub use crate::linalg::real_schur::RealSchur;
}
