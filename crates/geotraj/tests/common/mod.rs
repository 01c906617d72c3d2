//! Helpers for the library's integration tests: the vendored URDFs, the paper's move solved in
//! its metric, and robots and metrics that several test files build.
#![allow(dead_code)] // Each test file uses a subset.

use geotraj::geodesic::{solve_geodesic, BoundaryValueOptions, Geodesic};
use geotraj::metric::{JointMetric, Metric, MetricTerm};
use geotraj::paper::{TABLE3_GOAL, TABLE3_START};
use geotraj::robot::builtin::rs06l;
use geotraj::robot::urdf::robot_from_urdf;
use geotraj::robot::JointLimits;
use geotraj::Robot;

/// The vendored URDFs (`tests/data/robots/README.md` names their sources and licences).
pub const ROBOTS: &str = concat!(env!("CARGO_MANIFEST_DIR"), "/tests/data/robots/");

/// The text of the vendored URDF `file`.
pub fn urdf_text(file: &str) -> String {
    let path = format!("{ROBOTS}{file}");
    std::fs::read_to_string(&path).unwrap_or_else(|e| panic!("cannot read {path}: {e}"))
}

/// The chain of the vendored URDF `file` from its root link to `tip`.
pub fn load_urdf(file: &str, tip: &str) -> Robot {
    robot_from_urdf(&urdf_text(file), None, Some(tip))
        .unwrap_or_else(|e| panic!("{file} -> {tip}: {e}"))
}

/// The chain of the vendored URDF `file` from `base` to `tip`.
pub fn load_urdf_between(file: &str, base: &str, tip: &str) -> Robot {
    robot_from_urdf(&urdf_text(file), Some(base), Some(tip))
        .unwrap_or_else(|e| panic!("{file} {base} -> {tip}: {e}"))
}

/// The four vendored arms, each to its flange or last link: Panda, UR5, LBR iiwa, KR 16-2.
pub fn vendored_arms() -> Vec<Robot> {
    vec![
        load_urdf("panda.urdf", "panda_link8"),
        load_urdf("ur5.urdf", "tool0"),
        load_urdf("kuka_iiwa.urdf", "lbr_iiwa_link_7"),
        load_urdf("kuka_kr16_2.urdf", "tool0"),
    ]
}

/// The paper's move: the RS06L from Table 3 at t = 0 to Table 3 at t = 5 s, in the pose metric
/// with the paper's length scale (L = 1 mm), solved with the default options.
pub struct PaperMove {
    /// The built-in RS06L.
    pub robot: Robot,
    /// `Metric::pose(1e-3)`.
    pub metric: Metric,
    /// The solved geodesic.
    pub geodesic: Geodesic,
}

/// Solves [`PaperMove`].
pub fn paper_move() -> PaperMove {
    let robot = rs06l();
    let metric = Metric::pose(1e-3);
    let geodesic = solve_geodesic(
        &robot,
        &metric,
        &TABLE3_START,
        &TABLE3_GOAL,
        &BoundaryValueOptions::default(),
    )
    .unwrap_or_else(|e| panic!("the paper's move: {e}"));
    PaperMove {
        robot,
        metric,
        geodesic,
    }
}

/// The regularized metric `pose (L = 1 mm) + lambda * joint` for `n` joints.
pub fn pose_plus_joint(n: usize, lambda: f64) -> Metric {
    Metric::pose(1e-3).plus(lambda, MetricTerm::Joint(JointMetric::identity(n)))
}

/// The built-in `rs06l` with the given position limits per joint.
pub fn rs06l_with_limits(limits: [(f64, f64); 6]) -> Robot {
    let mut spec = rs06l().spec().clone();
    spec.name = "rs06l-limits".into();
    for (joint, (lower, upper)) in spec.joints.iter_mut().zip(limits) {
        joint.limits = JointLimits::position(lower, upper);
    }
    Robot::new(spec).expect("valid limits")
}
pub mod random_cases;
