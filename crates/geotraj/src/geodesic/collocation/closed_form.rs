//! The closed form of docs/design.md section 4 checked as a collocation solution: the inverse
//! kinematics of the straight tool line with uniformly turning orientation, sampled at
//! Chebyshev-Lobatto nodes, accepted when its interpolating polynomial satisfies the geodesic
//! equation there as well as a converged collocation solve would.
//!
//! The tool pose along the line is `P(s) = P0 + s (P1 - P0)`, `R(s) = exp(s [w]) R0` with
//! `w = log(R1 R0^T)` (world frame): constant twist `xi = [P1 - P0; w]`, zero tool acceleration.
//! Under the pose metric the geodesic equation multiplied by `G = J^T W J` reads
//! `J^T W A = 0` with `A = J q'' + Jdot q'` the tool acceleration (metric/pose.rs), so for an
//! invertible 6 x 6 `J` the geodesic is exactly the path with `A = 0`: this line.
//!
//! The node values `Q` come from Newton's method on the pose error, node after node from the
//! start. The check is the collocation solver's own convergence test applied to `Q`
//! ([`super::preconditioned_iteration`]): with `V = D Q`, `A = D^2 Q` (the interpolant's
//! derivatives, not the closed form's), the covariant residual `r_i = G(q_i) a_i + b(q_i, v_i)`
//! of the metric, the acceleration correction `da_i = -G_i^{-1} r_i` and the path correction
//! `dq'' = da`, `dq(0) = dq(1) = 0`; the polynomial is accepted when `|dq|_inf` and its last two
//! Chebyshev coefficients are below the tolerance and its end is the goal. Nothing in the test
//! assumes the pose metric: for a metric with joint or kinetic terms, a path near a singularity
//! (where the node values stop being smooth or Newton stops converging), or a goal on another
//! inverse-kinematics branch than the line from the start, it fails, and the caller solves the
//! problem in full.

use super::chebyshev::ChebyshevGrid;
use super::preconditioned_iteration::CollocationSolution;
use crate::geodesic::{check_deadline, Deadline};
use crate::kinematics::{chain_frames, jacobian, velocity_product, ChainFrames};
use crate::linalg::JointVector;
use crate::metric::{solve_metric, Metric, ResidualGeometry};
use crate::robot::Robot;
use nalgebra::{Matrix6, Rotation3, Vector3, Vector6};

/// The first degree sampled; the degree doubles from there (each grid holds the previous
/// one's nodes) until the last Chebyshev coefficients fall below the tolerance.
const FIRST_DEGREE: usize = 16;
/// The highest degree tried: a closed form that needs more is close to a singularity, where the
/// full solve (and its diagnosis) takes over.
const MAX_DEGREE: usize = 64;
/// Newton iterations per node, at most.
const MAX_NEWTON: usize = 8;

/// Why the closed form was not accepted (the caller then runs the full solve).
#[derive(Clone, Copy, Debug, PartialEq)]
pub(crate) enum Rejection {
    /// Not a non-redundant arm: the closed form is exact only for 6 joints.
    NotSixJoints,
    /// Newton on the pose error did not converge at the node at `s` (a singular Jacobian).
    InverseKinematics { s: f64 },
    /// The line from the start ends away from the goal (another branch), by this much (rad).
    OtherBranch { distance: f64 },
    /// The interpolant is not resolved at the highest degree (last coefficients, rad).
    Unresolved { tail: f64 },
    /// `G` is singular at a node.
    SingularMetric,
    /// The collocation correction (rad or m) is above the tolerance: not the geodesic.
    NotGeodesic { correction: f64 },
    /// The solve's deadline passed (the full solve that follows reports it).
    Deadline,
}

/// The tool line of the closed form: start pose and the twist per unit path parameter.
struct ToolLine {
    p0: Vector3<f64>,
    r0: Rotation3<f64>,
    dp: Vector3<f64>,
    w: Vector3<f64>,
}

impl ToolLine {
    fn new(start: &ChainFrames, goal: &ChainFrames) -> ToolLine {
        let r0 = start.tool.rotation;
        ToolLine {
            p0: start.tool_position(),
            r0,
            dp: goal.tool_position() - start.tool_position(),
            w: rotation_log(&(goal.tool.rotation * r0.inverse())),
        }
    }

    /// The tool pose `(P(s), R(s))` on the line.
    fn at(&self, s: f64) -> (Vector3<f64>, Rotation3<f64>) {
        (
            self.p0 + s * self.dp,
            Rotation3::from_scaled_axis(s * self.w) * self.r0,
        )
    }

    /// The twist `xi = [P1 - P0; w]` per unit path parameter.
    fn twist(&self) -> Vector6<f64> {
        Vector6::new(
            self.dp.x, self.dp.y, self.dp.z, self.w.x, self.w.y, self.w.z,
        )
    }
}

/// The pose error `[P - P(f); log(R R(f)^T)]` of the frames `f` from the pose `(P, R)` (world
/// frame).
fn pose_error(target: &(Vector3<f64>, Rotation3<f64>), f: &ChainFrames) -> Vector6<f64> {
    let p = target.0 - f.tool_position();
    let w = rotation_log(&(target.1 * f.tool.rotation.inverse()));
    Vector6::new(p.x, p.y, p.z, w.x, w.y, w.z)
}

/// `log(R)` as a rotation vector, accurate to rounding for small angles: with
/// `u = vee(R - R^T) / 2 = sin(theta) axis` and `c = (tr R - 1) / 2 = cos(theta)`,
/// `theta = atan2(|u|, c)` and `log R = u theta / sin(theta)`. (The angle from `acos(c)` alone
/// loses half the digits near 0, which would stall Newton at about 1e-8.) Past a quarter turn,
/// where `|u|` shrinks again, nalgebra's axis-angle.
fn rotation_log(r: &Rotation3<f64>) -> Vector3<f64> {
    let m = r.matrix();
    let u = 0.5
        * Vector3::new(
            m[(2, 1)] - m[(1, 2)],
            m[(0, 2)] - m[(2, 0)],
            m[(1, 0)] - m[(0, 1)],
        );
    let c = 0.5 * (m.trace() - 1.0);
    if c <= 0.0 {
        return r.scaled_axis();
    }
    let sin = u.norm();
    let theta = sin.atan2(c);
    if sin == 0.0 {
        return u;
    }
    u * (theta / sin)
}

/// The LU factors of a 6 x 6 Jacobian.
type JacobianFactors = nalgebra::LU<f64, nalgebra::U6, nalgebra::U6>;

/// The 6 x 6 Jacobian at `f` as a matrix (rows: linear, then angular velocity).
fn jacobian_matrix(f: &ChainFrames) -> Matrix6<f64> {
    let j = jacobian(f);
    Matrix6::from_fn(|r, c| {
        if r < 3 {
            j.linear[c][r]
        } else {
            j.angular[c][r - 3]
        }
    })
}

/// Newton's method on the pose error stops after a step below this (rad): the error left is
/// about the step's square times the curvature of the kinematics, far below the tolerance.
const CONVERGED_STEP: f64 = 1e-9;

/// The node on the tool line at `s` by Newton's method from `guess`, with the LU factors of
/// its last Jacobian, counting forward kinematics in `evaluations`; `None` when it does not
/// converge.
fn node_on_line(
    robot: &Robot,
    line: &ToolLine,
    s: f64,
    guess: &JointVector,
    evaluations: &mut usize,
) -> Option<(JointVector, JacobianFactors, ChainFrames)> {
    let target = line.at(s);
    let mut q = *guess;
    for _ in 0..MAX_NEWTON {
        let f = chain_frames(robot, &q);
        *evaluations += 1;
        let e = pose_error(&target, &f);
        let lu = jacobian_matrix(&f).lu();
        let dq = lu.solve(&e)?;
        let step = dq.amax();
        if !step.is_finite() || step > 1.0 {
            return None;
        }
        for i in 0..6 {
            q[i] += dq[i];
        }
        if step <= CONVERGED_STEP {
            return Some((q, lu, f));
        }
    }
    None
}

/// The node values on `grid`. From a coarser grid of half the degree (`previous`), whose
/// nodes are every other node of `grid`, the values at the new nodes by Newton from its
/// interpolant; for the first grid, node after node from the start, predicted from the
/// previous node by its closed-form velocity `v = J^{-1} xi` and acceleration
/// `a = -J^{-1} Jdot v` (zero tool acceleration). `q0` and `q1` are set exactly at the ends
/// once the last node is within `end_tolerance` of `q1`.
fn node_values(
    robot: &Robot,
    line: &ToolLine,
    grid: &ChebyshevGrid,
    previous: Option<(&ChebyshevGrid, &[JointVector])>,
    ends: (&JointVector, &JointVector),
    end_tolerance: f64,
    evaluations: &mut usize,
) -> Result<Vec<JointVector>, Rejection> {
    let (q0, q1) = ends;
    let nodes = grid.nodes();
    let mut q = Vec::with_capacity(nodes.len());
    q.push(*q0);
    let xi = line.twist();
    let mut last: Option<(JacobianFactors, ChainFrames)> = None;
    for k in 1..nodes.len() {
        let s = nodes[k];
        let guess = match previous {
            Some((_, values)) if k % 2 == 0 => {
                q.push(values[k / 2]);
                continue;
            }
            Some((coarse, values)) => coarse.interpolate(values, s),
            None => {
                let (lu, f) = match last.take() {
                    Some(x) => x,
                    None => {
                        let f = chain_frames(robot, &q[k - 1]);
                        (jacobian_matrix(&f).lu(), f)
                    }
                };
                let rejected = Rejection::InverseKinematics { s: nodes[k - 1] };
                let v = lu.solve(&xi).ok_or(rejected)?;
                let c = velocity_product(&f, v.as_slice());
                let bias = Vector6::new(
                    c.linear.x,
                    c.linear.y,
                    c.linear.z,
                    c.angular.x,
                    c.angular.y,
                    c.angular.z,
                );
                let a = lu.solve(&bias).ok_or(rejected)?;
                let h = s - nodes[k - 1];
                let from = q[k - 1];
                JointVector::from_fn(6, |i| from[i] + h * v[i] - 0.5 * h * h * a[i])
            }
        };
        let (node, lu, f) = node_on_line(robot, line, s, &guess, evaluations)
            .ok_or(Rejection::InverseKinematics { s })?;
        last = Some((lu, f));
        q.push(node);
    }
    let end = nodes.len() - 1;
    let distance = q[end].sub(q1).max_abs();
    if distance.is_nan() || distance > end_tolerance {
        return Err(Rejection::OtherBranch { distance });
    }
    q[end] = *q1;
    Ok(q)
}

/// The collocation correction of the polynomial through `q` on `grid` in `metric`: the largest
/// `|dq|` with `dq'' = -G^{-1} (G a + b)` at the interior nodes and zero ends, `a` and the
/// velocity `v` from the interpolant. Returns `v` with it.
fn correction(
    robot: &Robot,
    metric: &Metric,
    grid: &ChebyshevGrid,
    q: &[JointVector],
    singular_threshold: f64,
) -> Result<(f64, Vec<JointVector>), Rejection> {
    let m = q.len();
    let n = q[0].len();
    let mut v = vec![JointVector::zeros(n); m];
    let mut a = vec![JointVector::zeros(n); m];
    grid.differentiate(q, &mut v);
    grid.second_derivative_inside(q, &mut a);
    let mut da = Vec::with_capacity(m - 2);
    for i in 1..m - 1 {
        let geometry = ResidualGeometry::new(robot, metric, &q[i]);
        let r = geometry.residual(&v[i], &a[i]);
        let g = geometry.metric_tensor();
        let step =
            solve_metric(&g, &r, singular_threshold).map_err(|_| Rejection::SingularMetric)?;
        da.push(step.scaled(-1.0));
    }
    let mut dq = vec![JointVector::zeros(n); m - 2];
    grid.solve_interior(&da, &mut dq);
    let largest = dq.iter().map(|x| x.max_abs()).fold(0.0, f64::max);
    if !largest.is_finite() {
        return Err(Rejection::NotGeodesic {
            correction: largest,
        });
    }
    Ok((largest, v))
}

/// The closed form from `q0` to `q1` as a collocation solution of `metric`'s geodesic equation
/// to `tolerance` (rad or m: the correction and the last Chebyshev coefficients), or why not.
/// `end_tolerance` (rad) bounds how far the line's end may be from `q1`; the `deadline` is
/// checked before each grid.
#[allow(clippy::too_many_arguments)]
pub(crate) fn closed_form_solution(
    robot: &Robot,
    metric: &Metric,
    q0: &JointVector,
    q1: &JointVector,
    tolerance: f64,
    end_tolerance: f64,
    singular_threshold: f64,
    deadline: Option<&Deadline>,
) -> Result<CollocationSolution, Rejection> {
    if robot.dof() != 6 {
        return Err(Rejection::NotSixJoints);
    }
    let on_time = || check_deadline(deadline).map_err(|_| Rejection::Deadline);
    on_time()?;
    let line = ToolLine::new(&chain_frames(robot, q0), &chain_frames(robot, q1));
    let mut evaluations = 0;
    let mut grid = ChebyshevGrid::cached(FIRST_DEGREE).ok_or(Rejection::Unresolved {
        tail: f64::INFINITY,
    })?;
    let ends = (q0, q1);
    let mut q = node_values(
        robot,
        &line,
        grid,
        None,
        ends,
        end_tolerance,
        &mut evaluations,
    )?;
    let mut iterations = 1;
    loop {
        let tail = grid.tail(&q);
        if tail <= tolerance {
            break;
        }
        let degree = 2 * grid.degree();
        if degree > MAX_DEGREE {
            return Err(Rejection::Unresolved { tail });
        }
        on_time()?;
        let finer = ChebyshevGrid::cached(degree).ok_or(Rejection::Unresolved { tail })?;
        let previous = Some((grid, q.as_slice()));
        q = node_values(
            robot,
            &line,
            finer,
            previous,
            ends,
            end_tolerance,
            &mut evaluations,
        )?;
        grid = finer;
        iterations += 1;
    }
    on_time()?;
    let (correction, v) = correction(robot, metric, grid, &q, singular_threshold)?;
    evaluations += grid.degree() - 1;
    if correction.is_nan() || correction > tolerance {
        return Err(Rejection::NotGeodesic { correction });
    }
    let tail = grid.tail(&q);
    Ok(CollocationSolution {
        grid,
        q,
        v,
        iterations,
        evaluations,
        correction,
        tail,
        continuation_solves: 0,
    })
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::geodesic::{solve_geodesic, BoundaryValueOptions, SolvedBy};
    use crate::metric::{JointMetric, MetricTerm};
    use crate::paper::{TABLE3_GOAL, TABLE3_START};
    use crate::robot::builtin::builtin_robot;

    fn vector(q: &[f64]) -> JointVector {
        JointVector::from_slice(q).unwrap()
    }

    fn check(
        robot: &Robot,
        metric: &Metric,
        q0: &[f64],
        q1: &[f64],
    ) -> Result<CollocationSolution, Rejection> {
        closed_form_solution(
            robot,
            metric,
            &vector(q0),
            &vector(q1),
            1e-12,
            1e-10,
            1e-12,
            None,
        )
    }

    #[test]
    fn the_paper_move_is_accepted_and_equals_the_shooting_solution() {
        let robot = builtin_robot("rs06l").unwrap();
        for length_scale in [1e-3, 1.0] {
            let metric = Metric::pose(length_scale);
            let c = check(&robot, &metric, &TABLE3_START, &TABLE3_GOAL).unwrap();
            assert!(
                c.correction <= 1e-12 && c.tail <= 1e-12,
                "{} {}",
                c.correction,
                c.tail
            );
            // The second algorithm: DOPRI5 shooting at its default tolerance, without the check.
            let full = BoundaryValueOptions {
                check_closed_form: false,
                ..Default::default()
            };
            let g = solve_geodesic(&robot, &metric, &TABLE3_START, &TABLE3_GOAL, &full).unwrap();
            assert_eq!(g.report.method, SolvedBy::Shooting);
            for k in 0..=50 {
                let s = k as f64 / 50.0;
                let a = c.grid.interpolate(&c.q, s);
                let b = g.path.eval(s).q;
                assert!(
                    a.sub(&b).max_abs() < 1e-10,
                    "s = {s}: {:e}",
                    a.sub(&b).max_abs()
                );
                let va = c.grid.interpolate(&c.v, s);
                assert!(va.sub(&g.path.eval(s).v).max_abs() < 1e-9, "s = {s}");
            }
        }
    }

    #[test]
    fn metrics_whose_geodesic_leaves_the_line_are_rejected() {
        let robot = builtin_robot("rs06l").unwrap();
        let joint = MetricTerm::Joint(JointMetric::identity(6));
        // Pose + joint at the default weight: the geodesic leaves the line by about 1e-10 rad.
        let pose_joint = Metric::pose(1e-3).plus(1e-3, joint.clone());
        let r = check(&robot, &pose_joint, &TABLE3_START, &TABLE3_GOAL);
        assert!(
            matches!(r, Err(Rejection::NotGeodesic { correction }) if correction > 1e-11),
            "{r:?}"
        );
        let pose_joint = Metric::pose(1.0).plus(1.0, joint);
        let r = check(&robot, &pose_joint, &TABLE3_START, &TABLE3_GOAL);
        assert!(
            matches!(r, Err(Rejection::NotGeodesic { correction }) if correction > 1e-4),
            "{r:?}"
        );
        let r = check(&robot, &Metric::joint(6), &TABLE3_START, &TABLE3_GOAL);
        assert!(matches!(r, Err(Rejection::NotGeodesic { .. })), "{r:?}");
    }

    #[test]
    fn the_kinetic_metric_is_rejected() {
        // The UR5 with its links' inertia (the built-in one has none).
        let urdf = include_str!(concat!(
            env!("CARGO_MANIFEST_DIR"),
            "/tests/data/robots/ur5.urdf"
        ));
        let robot = crate::robot::urdf::robot_from_urdf(urdf, None, Some("tool0")).unwrap();
        let q0 = [0.3, -1.2, 1.4, -0.6, 1.1, 0.2];
        let q1 = [0.8, -0.9, 1.0, -0.3, 1.4, 0.6];
        assert!(check(&robot, &Metric::pose(1e-3), &q0, &q1).is_ok());
        let r = check(&robot, &Metric::kinetic(), &q0, &q1);
        assert!(
            matches!(r, Err(Rejection::NotGeodesic { correction }) if correction > 1e-6),
            "{r:?}"
        );
    }

    #[test]
    fn a_redundant_arm_is_not_checked() {
        let robot = builtin_robot("panda").unwrap();
        let q0 = [0.0, -0.5, 0.0, -2.0, 0.0, 1.5, 0.8];
        let q1 = [0.3, -0.4, 0.1, -1.8, 0.1, 1.6, 0.9];
        let r = check(&robot, &Metric::pose(1e-3), &q0, &q1);
        assert_eq!(r.err(), Some(Rejection::NotSixJoints));
    }

    #[test]
    fn a_goal_on_another_branch_or_a_line_through_a_singularity_is_rejected() {
        let robot = builtin_robot("rs06l").unwrap();
        let metric = Metric::pose(1e-3);
        // The wrist flip: q4 + pi, -q5, q6 + pi reaches the same pose on the other wrist
        // branch; the line from the start (a point) cannot end there.
        let q0 = TABLE3_START;
        let mut q1 = q0;
        q1[3] += std::f64::consts::PI;
        q1[4] = -q1[4];
        q1[5] -= std::f64::consts::PI;
        let r = check(&robot, &metric, &q0, &q1);
        assert!(
            matches!(r, Err(Rejection::OtherBranch { distance }) if distance > 1.0),
            "{r:?}"
        );
        // Through the wrist singularity q5 = 0: the tool line from q5 = -0.3 to q5 = 0.3.
        let mut a = TABLE3_START;
        let mut b = TABLE3_START;
        a[4] = -0.3;
        b[4] = 0.3;
        let r = check(&robot, &metric, &a, &b);
        assert!(r.is_err(), "accepted a line through the wrist singularity");
        // And the full solve says why it cannot plan it, as without the check.
        let with = solve_geodesic(&robot, &metric, &a, &b, &BoundaryValueOptions::default());
        let without = BoundaryValueOptions {
            check_closed_form: false,
            ..Default::default()
        };
        let without = solve_geodesic(&robot, &metric, &a, &b, &without);
        assert_eq!(
            format!("{:?}", with.map(|g| g.report)),
            format!("{:?}", without.map(|g| g.report))
        );
    }
}
