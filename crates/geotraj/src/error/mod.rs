//! Errors: every failure the library can report, each with the numbers that explain it.

mod attempt;
pub(crate) mod ik;
mod limits;
mod pose;
mod program;
mod text;

pub use attempt::{Attempt, AttemptFailure};
pub use ik::{IkError, LimitViolation, ReachSide};
pub use limits::LimitsError;
pub use pose::PoseError;
pub use program::ProgramError;
pub use text::{PoseTextError, ValuesError};

use crate::branch::{Branch, Singularities, SingularityKind};
use thiserror::Error;

/// A robot description that cannot be a valid serial chain.
#[derive(Clone, Debug, PartialEq, Error)]
pub enum RobotError {
    /// The chain has no joints.
    #[error("the robot has no joints")]
    NoJoints,
    /// More joints than [`crate::linalg::MAX_JOINTS`].
    #[error("the robot has {count} joints; at most {max} are supported")]
    TooManyJoints {
        /// Joints in the description.
        count: usize,
        /// The supported maximum.
        max: usize,
    },
    /// Two joints share a name.
    #[error("two joints are named {0:?}")]
    DuplicateJointName(String),
    /// A NaN or infinite number in the description.
    #[error("{place} is not finite")]
    NotFinite {
        /// Where the number is.
        place: String,
    },
    /// A joint axis that is not a finite unit vector.
    #[error("{joint} axis {axis:?} is not a unit vector")]
    BadAxis {
        /// The joint.
        joint: String,
        /// The axis given.
        axis: [f64; 3],
    },
    /// `lower > upper`.
    #[error("{joint} lower limit {} > upper limit {}", readable(*lower), readable(*upper))]
    LimitsInverted {
        /// The joint.
        joint: String,
        /// Lower position limit.
        lower: f64,
        /// Upper position limit.
        upper: f64,
    },
    /// A velocity or effort limit that is not positive.
    #[error("{joint} {what} limit {} is not positive", readable(*value))]
    BadLimit {
        /// The joint.
        joint: String,
        /// "velocity", "effort", "acceleration" or "jerk".
        what: &'static str,
        /// The limit given.
        value: f64,
    },
    /// The number of links is not the number of joints plus one.
    #[error("{joints} joints need {} links (base first), got {links}", joints + 1)]
    LinkCount {
        /// Joints.
        joints: usize,
        /// Links given.
        links: usize,
    },
    /// A link mass that is not positive.
    #[error("link {link} has mass {mass} kg; a mass must be positive")]
    BadMass {
        /// The link.
        link: String,
        /// The mass given.
        mass: f64,
    },
    /// An inertia tensor that no rigid body has.
    #[error("link {link}: {reason}")]
    BadInertia {
        /// The link.
        link: String,
        /// What is wrong with it.
        reason: String,
    },
    /// A robot description with a value the library cannot use.
    #[error("{0}")]
    Description(String),
    /// A URDF that cannot be read as a serial chain.
    #[error(transparent)]
    Urdf(#[from] UrdfError),
    /// A visual (a shape drawn for a link) that cannot be drawn.
    #[error("link {link:?} visual: {reason}")]
    BadVisual {
        /// The link.
        link: String,
        /// What is wrong.
        reason: String,
    },
}

/// A URDF document that cannot be turned into a serial chain ([`crate::robot::urdf`]).
#[derive(Clone, Debug, PartialEq, Error)]
pub enum UrdfError {
    /// The text is not well-formed XML.
    #[error("the URDF is not well-formed XML: {0}")]
    Xml(String),
    /// The root element is not `<robot>`.
    #[error("the document's root element is <{0}>, not <robot>")]
    NotRobot(String),
    /// A required attribute is missing.
    #[error("{element} has no {attribute:?} attribute")]
    MissingAttribute {
        /// The element (`joint "j1" <origin>`).
        element: String,
        /// The attribute.
        attribute: &'static str,
    },
    /// A required child element is missing.
    #[error("{element} has no <{child}> element")]
    MissingElement {
        /// The element (`joint "j1"`).
        element: String,
        /// The child element's tag.
        child: &'static str,
    },
    /// An attribute that does not hold the finite number(s) expected.
    #[error("{element} attribute {attribute:?} = {text:?} is not {expected}")]
    BadNumber {
        /// The element.
        element: String,
        /// The attribute.
        attribute: &'static str,
        /// Its text.
        text: String,
        /// What it must be ("a finite number", "3 finite numbers").
        expected: &'static str,
    },
    /// Two `<link>` elements share a name.
    #[error("two links are named {0:?}")]
    DuplicateLink(String),
    /// Two `<joint>` elements share a name.
    #[error("two joints are named {0:?}")]
    DuplicateJoint(String),
    /// A joint names a parent or child link that is not defined.
    #[error("joint {joint:?} refers to link {link:?}, which the URDF does not define")]
    UndefinedLink {
        /// The joint.
        joint: String,
        /// The missing link.
        link: String,
    },
    /// A joint type that URDF does not define.
    #[error("joint {joint:?} has type {kind:?}, which is not a URDF joint type")]
    UnknownJointType {
        /// The joint.
        joint: String,
        /// The type attribute.
        kind: String,
    },
    /// A link that is the child of two joints.
    #[error("link {link:?} is the child of two joints, {first:?} and {second:?}")]
    SeveralParents {
        /// The link.
        link: String,
        /// One parent joint.
        first: String,
        /// The other.
        second: String,
    },
    /// The links do not form a single tree: several roots, or none (a cycle).
    #[error("the links do not form one tree: {} root links {roots:?}", roots.len())]
    NotATree {
        /// The links without a parent joint.
        roots: Vec<String>,
    },
    /// A base or tip link name that the URDF does not define.
    #[error("the {role} link {link:?} is not in the URDF")]
    UnknownLink {
        /// "base" or "tip".
        role: &'static str,
        /// The name asked for.
        link: String,
    },
    /// The tip link is not a descendant of the base link.
    #[error("tip link {tip:?} is not below base link {base:?}")]
    TipNotBelowBase {
        /// The base link.
        base: String,
        /// The tip link.
        tip: String,
    },
    /// No tip was given and the tree below the base has several leaves.
    #[error(
        "no tip link given and the tree below {base:?} has several leaves: {leaves:?}; choose one"
    )]
    AmbiguousTip {
        /// The base link.
        base: String,
        /// The leaf links below it.
        leaves: Vec<String>,
    },
    /// A mimic joint on the chain (its motion is not an independent coordinate).
    #[error("joint {joint:?} on the chain mimics joint {mimicked:?}; mimic joints are supported only off the chain")]
    MimicOnChain {
        /// The mimic joint.
        joint: String,
        /// The joint it follows.
        mimicked: String,
    },
    /// A floating or planar joint on the chain.
    #[error("joint {joint:?} on the chain is {kind}; only revolute, continuous, prismatic and fixed joints are supported")]
    UnsupportedJoint {
        /// The joint.
        joint: String,
        /// Its type.
        kind: &'static str,
    },
    /// A moving joint on the chain whose axis is the zero vector.
    #[error("joint {joint:?} has a zero axis")]
    ZeroAxis {
        /// The joint.
        joint: String,
    },
}

/// Any failure of a library call.
#[derive(Clone, Debug, PartialEq, Error)]
pub enum Error {
    /// The robot model is invalid.
    #[error(transparent)]
    Robot(#[from] RobotError),
    /// A joint vector with the wrong length.
    #[error("{what} has {got} joint values; the robot has {expected} joints")]
    JointCount {
        /// Which input.
        what: String,
        /// Joints of the robot.
        expected: usize,
        /// Values given.
        got: usize,
    },
    /// Moving links without mass properties, asked for by a dynamics algorithm.
    #[error(
        "the dynamics need the mass properties of every moving link; no inertial data for {}",
        links.iter().zip(names).map(|(i, n)| format!("link {i} ({n})")).collect::<Vec<_>>().join(", ")
    )]
    MissingInertial {
        /// Indices into [`crate::Robot::links`] (1 is the link moved by the first joint).
        links: Vec<usize>,
        /// Their names.
        names: Vec<String>,
    },
    /// A NaN or infinite joint value.
    #[error("{what}: joint {joint} ({name}) value {value} is not finite")]
    NotFinite {
        /// Which input.
        what: String,
        /// 1-based joint index.
        joint: usize,
        /// Joint name.
        name: String,
        /// The value.
        value: f64,
    },
    /// A configuration outside the position limits.
    #[error(
        "{what}: joint {joint} ({name}) = {} is outside its limits [{}, {}]",
        readable(*value),
        readable(*lower),
        readable(*upper)
    )]
    OutsideLimits {
        /// Which input.
        what: String,
        /// 1-based joint index.
        joint: usize,
        /// Joint name.
        name: String,
        /// The value.
        value: f64,
        /// Lower limit.
        lower: f64,
        /// Upper limit.
        upper: f64,
    },
    /// A parameter outside its domain (duration, rate, tolerance, weight, length scale, ...).
    #[error("{name} must be {requirement}, got {}", readable(*value))]
    InvalidParameter {
        /// The parameter.
        name: &'static str,
        /// What it must be ("positive and finite").
        requirement: &'static str,
        /// The value given.
        value: f64,
    },
    /// A metric text that does not parse ([`crate::metric::parse_metric`]).
    #[error("metric: {0}")]
    Metric(#[from] crate::metric::MetricSpecError),
    /// A name (of a time law, a boundary-value method, ...) that is not one of the known ones.
    #[error("unknown {what} {name:?}; use {known}")]
    UnknownName {
        /// What was named ("time law", "method").
        what: &'static str,
        /// The name given.
        name: String,
        /// The known names, as a phrase ("uniform, quintic or septic").
        known: &'static str,
    },
    /// The worker threads of a batch could not be started.
    #[error("cannot start {threads} worker threads: {reason}")]
    ThreadPool {
        /// Threads asked for (0: one per core).
        threads: usize,
        /// The operating system's reason.
        reason: String,
    },
    /// The metric is singular (not positive definite) or nearly so.
    #[error(
        "the metric is singular at path parameter s = {s} (q = {q:?}): reciprocal condition \
         {reciprocal_condition:e} is below {threshold:e}{hint}",
        hint = if *.reciprocal_condition > 0.0 { "; the configuration is at or near a kinematic \
         singularity: try the regularized metric pose+joint" } else { "; the metric has a null \
         direction there: add a joint-metric term (pose+joint)" }
    )]
    SingularMetric {
        /// Path parameter in [0, 1] where it happened.
        s: f64,
        /// The joint configuration.
        q: Vec<f64>,
        /// Estimate of 1/cond(G) (0 when G is not positive definite).
        reciprocal_condition: f64,
        /// The threshold under which G counts as singular.
        threshold: f64,
    },
    /// An integration whose joint speed ran away (it approached a singularity).
    #[error(
        "the integration ran away at path parameter s = {s}: joint {joint} speed {speed:.3e} \
         exceeds {limit:.3e} (in path units, rad per unit path parameter); the path is heading \
         into a singularity"
    )]
    Runaway {
        /// Path parameter in [0, 1].
        s: f64,
        /// The configuration where it stopped.
        q: Vec<f64>,
        /// 1-based joint index.
        joint: usize,
        /// Its speed `|dq/ds|`.
        speed: f64,
        /// The bound it crossed.
        limit: f64,
    },
    /// The path meets a kinematic singularity: the integration stopped (`cause`, a
    /// [`Error::Runaway`] or [`Error::SingularMetric`]) near the configuration `q`, which is
    /// classified by [`crate::kinematics::classify_singularity`].
    #[error(
        "{path} comes within {place} of a {kind} singularity at path parameter s = {s:.4}, tool \
         at ({x:.4}, {y:.4}, {z:.4}) m, where the smallest singular value of the weighted \
         Jacobian is {sigma_min:.3e} ({cause}); {hint}",
        path = if *.straight_line { "the straight tool line" } else { "the geodesic" },
        place = kind.describe_closeness(*.closeness),
        x = tool_position[0], y = tool_position[1], z = tool_position[2],
        hint = if *.regularized {
            "a larger joint-term weight lambda bounds the joint speed more tightly"
        } else {
            "the pose metric needs unbounded joint speed there: use the regularized metric \
             pose + lambda * joint"
        }
    )]
    Singularity {
        /// Which singularity.
        kind: SingularityKind,
        /// How close (the kind's unit: rad for the wrist, m for elbow and shoulder).
        closeness: f64,
        /// Path parameter in [0, 1] where the integration stopped.
        s: f64,
        /// The configuration there.
        q: Vec<f64>,
        /// The tool position there (m).
        tool_position: [f64; 3],
        /// Smallest singular value of `W^{1/2} J` there.
        sigma_min: f64,
        /// True when the path was the straight tool line (the closed-form start of docs/design.md
        /// section 4), false for a later shooting attempt.
        straight_line: bool,
        /// True when the metric has a joint term.
        regularized: bool,
        /// What stopped the integration.
        cause: Box<Error>,
    },
    /// A metric that cannot be positive definite for this robot: pose terms alone have rank at
    /// most 6, so with more than 6 joints `G` is singular at every configuration.
    #[error(
        "the metric has rank at most {rank} but the robot has {joints} joints: G is singular at \
         every configuration (the tool pose leaves {} self-motion direction(s) free); add a \
         joint-metric term, e.g. the regularized metric pose + lambda * joint",
        joints - rank
    )]
    RankDeficientMetric {
        /// Joints of the robot.
        joints: usize,
        /// Largest rank of the metric.
        rank: usize,
    },
    /// A move whose two ends are poses: the branch of neither end is fixed.
    #[error(
        "both ends of the move are poses, but a move needs a configuration at one end: give \
         it as joint values (the branch of the other end is then chosen as the shortest \
         geodesic from it)"
    )]
    PoseAtBothEnds,
    /// The adaptive integrator could not meet its tolerance.
    #[error("the integrator's step size fell to {step:e} at path parameter s = {s}")]
    StepSizeUnderflow {
        /// Path parameter.
        s: f64,
        /// The step size.
        step: f64,
    },
    /// The boundary-value problem did not converge.
    #[error(
        "the boundary-value problem did not converge: endpoint error {residual:.3e} rad after \
         {iterations} Newton iterations (tolerance {tolerance:.1e}){detail}"
    )]
    NoConvergence {
        /// Newton iterations done.
        iterations: usize,
        /// Best `|q(T) - q1|_inf` reached.
        residual: f64,
        /// The tolerance asked for.
        tolerance: f64,
        /// What stopped it.
        detail: String,
    },
    /// No attempt of [`crate::geodesic::solve_geodesic`] solved the boundary-value problem:
    /// shooting did not converge after collocation failed. Each failure, in the order tried.
    #[error(
        "no method solved the boundary-value problem: {}",
        attempt::describe_failures(attempts)
    )]
    Unsolved {
        /// The attempts that failed, first tried first.
        attempts: Vec<AttemptFailure>,
    },
    /// The solve ran out of its work budget ([`crate::geodesic::Deadline`],
    /// [`crate::planner::PlanOptions::max_solve_time`]): the attempt running when it ran out,
    /// and the attempts that had failed before it, first tried first.
    #[error(
        "the solve did not finish within its time budget of {budget} s{}{}",
        during.map(|a| format!(" (stopped during {a})")).unwrap_or_default(),
        if failed.is_empty() { String::new() } else {
            format!("; failed before: {}", attempt::describe_failures(failed))
        }
    )]
    SolveTimeExceeded {
        /// The budget (s).
        budget: f64,
        /// The attempt that was running.
        during: Option<Attempt>,
        /// The attempts that failed before it.
        failed: Vec<AttemptFailure>,
    },
    /// The singular-value decomposition of a weighted Jacobian did not converge within its
    /// iteration cap, or the matrix was not finite.
    #[error(
        "the singular values of the weighted Jacobian could not be computed: {}",
        if *.finite { format!("no convergence in {max_iterations} iterations") }
        else { "it has a NaN or infinite entry".to_string() }
    )]
    SingularValuesFailed {
        /// False when the matrix had a NaN or infinite entry.
        finite: bool,
        /// The iteration cap.
        max_iterations: usize,
    },
    /// The collocation solve of the boundary-value problem did not converge (it does not
    /// contract, runs away, or needs a polynomial above the highest degree).
    #[error(
        "collocation did not converge: last correction {correction:.3e} rad after {iterations} \
         iterations (tolerance {tolerance:.1e}){detail}"
    )]
    CollocationNoConvergence {
        /// Iterations done, at all degrees.
        iterations: usize,
        /// The last correction `|dQ|_inf` (rad or m).
        correction: f64,
        /// The tolerance asked for.
        tolerance: f64,
        /// What stopped it.
        detail: String,
    },
    /// A trajectory sample outside a joint limit.
    #[error(
        "{kind} limit violated: joint {joint} ({name}) = {} at t = {t} s (limit {})",
        readable(*value),
        readable(*limit)
    )]
    LimitViolation {
        /// "position" or "velocity".
        kind: &'static str,
        /// 1-based joint index.
        joint: usize,
        /// Joint name.
        name: String,
        /// Time (s).
        t: f64,
        /// The value.
        value: f64,
        /// The limit it crosses.
        limit: f64,
    },
    /// Inverse kinematics failed: the goal pose is out of reach (with the distance), reachable
    /// only outside the joint limits (naming the joints), or the numerical solver did not
    /// converge. Boxed because [`IkError`] can itself hold an [`Error`](enum@Error) (an invalid seed);
    /// [`From<IkError>`] unwraps that case instead of nesting it.
    #[error(transparent)]
    Ik(Box<IkError>),
    /// A goal pose that cannot be built from the numbers given (non-unit quaternion, NaN).
    #[error(transparent)]
    Pose(#[from] PoseError),
    /// Limits that cannot be used (a bad value, a wrong length, a joint with neither an
    /// acceleration nor a torque limit).
    #[error(transparent)]
    Limits(#[from] LimitsError),
    /// No motion along the path meets the limits: at path parameter `s` the limit of `kind`
    /// needs at least `value` even at the slowest admissible motion (for example the gravity
    /// torque at rest above the torque limit).
    #[error(
        "the {kind} limit cannot be met at s = {s:.6} of the path: {name} needs {} even at \
         the slowest motion there, above the limit {}",
        readable(*value),
        readable(*limit)
    )]
    InfeasibleLimits {
        /// The limit that cannot be met.
        kind: crate::limits::LimitKind,
        /// The joint (1-based), for a per-joint limit.
        joint: Option<usize>,
        /// The joint's name, or "the tool".
        name: String,
        /// Path parameter in `[0, 1]`.
        s: f64,
        /// The smallest magnitude the limited quantity takes there.
        value: f64,
        /// The limit.
        limit: f64,
    },
    /// The goal pose is exactly on a singularity in some of its inverse-kinematics solutions:
    /// there the solution is not isolated (wrist: only `q4 +- q6` is fixed; shoulder: `q1` is
    /// free) or the pose metric is degenerate (elbow), so "the shortest branch" is not defined.
    #[error(
        "the goal pose is on {} in the {} solution{}: the pose metric is singular there{}; move \
         the goal off the singularity, give a joint goal, or allow singular goals (then the \
         regularized metric pose + lambda * joint is used)",
        describe_singularities(singularities),
        branches.iter().map(|b| b.to_string()).collect::<Vec<_>>().join("; "),
        if branches.len() == 1 { "" } else { "s" },
        if singularities.wrist || singularities.shoulder {
            " and the inverse-kinematics solution is not isolated"
        } else {
            ""
        }
    )]
    SingularGoal {
        /// Every singularity flagged, over the singular solutions.
        singularities: Singularities,
        /// The branches of the singular solutions.
        branches: Vec<Branch>,
    },
    /// The Cartesian straight-line baseline could not follow the line
    /// ([`crate::baselines::cartesian_line`]).
    #[error("the Cartesian straight line could not be followed at t = {t} s (s = {s}): {cause}")]
    CartesianLineBroken {
        /// Time of the sample (s).
        t: f64,
        /// Line parameter of the sample, in `[0, 1]`.
        s: f64,
        /// Why.
        cause: LineBreak,
    },
    /// No candidate goal configuration could be reached by a geodesic.
    #[error(
        "no geodesic reached any of the {tried} inverse-kinematics solutions of the goal pose; \
         for the one nearest the start ({label}): {error}"
    )]
    NoBranchReached {
        /// Candidates tried.
        tried: usize,
        /// Label of the candidate with the smallest length bound.
        label: String,
        /// Why its geodesic failed.
        error: Box<Error>,
    },
    /// The two ends of a pose-metric move lie on different inverse-kinematics branches and
    /// the straight tool line from the start reaches the goal pose on the start's branch, at
    /// another configuration than the goal: a path of the tool pose along which the branch
    /// changes crosses the singularity between the branches, so no non-singular pose-metric
    /// geodesic joins them ([`crate::planner::branch_change`]).
    #[error("{}", crate::planner::describe_branch_change(start, goal))]
    BranchChange {
        /// The singularity between the first differing postures (elbow, shoulder, wrist).
        kind: SingularityKind,
        /// The start's branch.
        start: Branch,
        /// The goal's branch.
        goal: Branch,
    },
    /// A motion program that cannot be run ([`crate::program`]).
    #[error(transparent)]
    Program(#[from] Box<ProgramError>),
    /// Fixed-step RK4 has no error control: its path's error, estimated by step doubling
    /// ([`crate::geodesic::BoundaryValueOptions::tolerance`] bounds it), was too large.
    #[error(
        "RK4 with {steps} steps has an estimated path error of {estimated_error:e} rad, above the \
         tolerance {tolerance:e} rad; {}",
        if *suggested_steps <= crate::geodesic::MAX_RK4_STEPS {
            format!(
                "use about {suggested_steps} RK4 steps (--rk4-steps) or the adaptive integrator \
                 (--integrator dopri5)"
            )
        } else {
            format!(
                "about {suggested_steps} RK4 steps would be needed, more than the cap {}: use \
                 the adaptive integrator (--integrator dopri5)",
                crate::geodesic::MAX_RK4_STEPS
            )
        }
    )]
    Rk4StepsTooFew {
        /// The step count used.
        steps: usize,
        /// The estimated error of the path, `max |q_N - q_N/2|_inf / 15` over the shared step
        /// boundaries (rad or m).
        estimated_error: f64,
        /// The accepted error (rad or m).
        tolerance: f64,
        /// A step count whose estimated error is about half the tolerance (fourth order:
        /// `steps (2 estimated_error / tolerance)^(1/4)`).
        suggested_steps: usize,
    },
}

/// Why inverse kinematics along a Cartesian line stopped.
#[derive(Clone, Debug, PartialEq)]
pub enum LineBreak {
    /// The numerical solver did not converge at the sample.
    Ik(Box<IkError>),
    /// The solution jumped (a branch change near a singularity).
    JointJump {
        /// 1-based joint index.
        joint: usize,
        /// Its change since the previous sample (rad or m).
        step: f64,
        /// The largest change allowed per sample.
        limit: f64,
    },
}

impl std::fmt::Display for LineBreak {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        match self {
            LineBreak::Ik(e) => write!(f, "{e}"),
            LineBreak::JointJump { joint, step, limit } => write!(
                f,
                "joint {joint} moved {step:.3e} in one sample (more than {limit:.3e}): the \
                 inverse kinematics jumped to another branch near a singularity"
            ),
        }
    }
}

/// "a wrist singularity (axes 4 and 6 aligned)", joined with "and".
fn describe_singularities(s: &Singularities) -> String {
    let mut kinds = Vec::new();
    if s.wrist {
        kinds.push("a wrist singularity (axes 4 and 6 aligned)");
    }
    if s.elbow {
        kinds.push("an elbow singularity (arm stretched or folded)");
    }
    if s.shoulder {
        kinds.push("a shoulder singularity (wrist centre on axis 1)");
    }
    if kinds.is_empty() {
        "a singularity".to_string()
    } else {
        kinds.join(" and ")
    }
}

impl From<IkError> for Error {
    fn from(e: IkError) -> Error {
        match e {
            IkError::Input(inner) => inner,
            other => Error::Ik(Box::new(other)),
        }
    }
}

impl Error {
    /// `Ok` when `value` is positive and finite, else [`Error::InvalidParameter`] with `name`
    /// and `requirement` (which says the unit, e.g. "positive and finite (s)").
    pub fn require_positive(
        name: &'static str,
        requirement: &'static str,
        value: f64,
    ) -> Result<(), Error> {
        if value > 0.0 && value.is_finite() {
            Ok(())
        } else {
            Err(Error::InvalidParameter {
                name,
                requirement,
                value,
            })
        }
    }
}

/// `x` as Rust prints it (the shortest form that reads back), except that a magnitude below
/// 1e-4 or from 1e16 up is printed with an exponent (`1e-120`, not 120 digits).
fn readable(x: f64) -> String {
    let m = x.abs();
    if m == 0.0 || !m.is_finite() || (1e-4..1e16).contains(&m) {
        format!("{x}")
    } else {
        format!("{x:e}")
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn numbers_in_messages_are_short_at_every_magnitude() {
        assert_eq!(readable(-2.9), "-2.9");
        assert_eq!(readable(0.0), "0");
        assert_eq!(readable(1e-120), "1e-120");
        assert_eq!(readable(1e300), "1e300");
        assert_eq!(readable(f64::NAN), "NaN");
        let e = Error::InvalidParameter {
            name: "duration",
            requirement: "positive",
            value: -1e-200,
        };
        assert_eq!(e.to_string(), "duration must be positive, got -1e-200");
    }
}
