//! The circular move: the tool on the circle through its start, a via point and its target, at
//! a uniform angle rate, its orientation turning uniformly about one fixed axis.
//!
//! This is the geodesic of a task-space metric in cylindrical coordinates about the circle's
//! axis, pulled back to joint space as the pose metric is (docs/programs.md, section "Arcs"):
//! with `(r, phi, z)` the cylindrical coordinates of the tool position about the axis and the
//! tool rotation `R`, the metric `dr^2 + (R_c dphi)^2 + dz^2 + L^2 |R^T dR|^2` is flat in these
//! coordinates (the constant `R_c` is the circle's radius), so its geodesics are straight in
//! `(r, phi, z)` and uniform rotations in `R`; the one from the start to the target through the
//! via point keeps `r = R_c`, `z = 0` and advances `phi` uniformly. Where the tool Jacobian is
//! invertible (a 6-joint arm away from singularities) the pull-back `G = J_c^T W J_c` is a
//! local isometry, so the joint-space geodesic is the preimage of that curve: `q(s)` with
//! `FK(q(s)) = X(s)`. It is computed here from the kinematics directly (Newton on the pose,
//! continued from the start, so the branch is the start's), and its derivatives from the
//! Jacobian: `J q' = V`, `J q'' = A - Jdot q'`, `J q''' = Jerk - (2 Jdot q'' + Jddot q')`, with
//! `V, A, Jerk` the circle's, which puts the tool on the circle to the precision of the Newton
//! solve (about 1e-15 m) instead of that of a boundary-value solve.

use crate::error::{Error, ProgramError};
use crate::kinematics::{chain_frames, jacobian, tool_motion, SpatialVector, ToolMotion};
use crate::linalg::JointVector;
use crate::robot::Robot;
use crate::trajectory::PathPoint;
use nalgebra::{IsometryMatrix3, Matrix3, Matrix6, Rotation3, Vector3, Vector6};

/// Distance (m) below which two of the arc's points count as equal, and the relative sine of
/// the angle at the via point below which the three are collinear.
const COINCIDENT: f64 = 1e-9;

/// The largest step (rad of circle angle and of tool rotation) between the arc's nodes: the
/// exact points between which its path is interpolated by septic Hermite polynomials, as a
/// geodesic's between integrator steps (the interpolation error, of order `h^8`, stays below
/// 1e-12 m of the circle).
const NODE_SPACING: f64 = 0.02;

/// An arc's circle and the arm's configurations along it.
#[derive(Clone, Debug)]
pub(crate) struct ArcPath {
    center: Vector3<f64>,
    radius: f64,
    /// Unit vectors in the circle's plane: `e1` towards the start, `e2 = n x e1`.
    e1: Vector3<f64>,
    e2: Vector3<f64>,
    /// The angle from the start to the target (rad, positive about `n`).
    angle: f64,
    /// Start orientation and the body-frame rotation vector to the target orientation.
    rotation0: Rotation3<f64>,
    omega: Vector3<f64>,
    /// The configurations at `s = i / (nodes.len() - 1)`, seeds of the Newton solves.
    nodes: Vec<JointVector>,
    /// The exact path points there, the nodes of the arc's interpolant.
    pub(crate) grid: Vec<f64>,
    pub(crate) points: Vec<PathPoint>,
}

impl ArcPath {
    /// The arc of move `index` (1-based, for errors) from `q0` through `via` to the pose
    /// `target`. Errors: [`ProgramError::NoCircle`] for collinear or coincident points,
    /// [`ProgramError::ArcNotFollowed`] where the kinematics cannot follow the circle (a
    /// singularity, a joint limit, an arm without exactly 6 joints).
    pub(crate) fn new(
        robot: &Robot,
        index: usize,
        q0: &JointVector,
        via: [f64; 3],
        target: &IsometryMatrix3<f64>,
    ) -> Result<ArcPath, Error> {
        let fail = |s: f64, cause: String| -> Error {
            Box::new(ProgramError::ArcNotFollowed { index, s, cause }).into()
        };
        if robot.dof() != 6 {
            return Err(fail(
                0.0,
                format!(
                    "arcs need an arm of 6 joints (its tool Jacobian square), this one has {}",
                    robot.dof()
                ),
            ));
        }
        let start = chain_frames(robot, q0).tool;
        let p0 = start.translation.vector;
        let p1 = target.translation.vector;
        let pv = Vector3::from(via);
        let no_circle = |why| -> Error {
            Box::new(ProgramError::NoCircle {
                index,
                start: p0.into(),
                via,
                end: p1.into(),
                why,
            })
            .into()
        };
        if !pv.iter().all(|x| x.is_finite()) {
            return Err(no_circle("has a via point that is not finite"));
        }
        let u = pv - p0;
        let w = p1 - p0;
        if u.norm() < COINCIDENT || (pv - p1).norm() < COINCIDENT {
            return Err(no_circle("has a via point equal to an end"));
        }
        if w.norm() < COINCIDENT {
            return Err(no_circle("has its target equal to its start"));
        }
        let uxw = u.cross(&w);
        if uxw.norm() < COINCIDENT * u.norm() * w.norm() {
            return Err(no_circle("are collinear"));
        }
        // Circumcentre relative to p0: ((|u|^2 w - |w|^2 u) x (u x w)) / (2 |u x w|^2).
        let center = p0
            + (u.norm_squared() * w - w.norm_squared() * u).cross(&uxw)
                / (2.0 * uxw.norm_squared());
        let normal = uxw.normalize();
        let radius = (p0 - center).norm();
        let e1 = (p0 - center) / radius;
        let e2 = normal.cross(&e1);
        let angle_of = |p: Vector3<f64>| {
            let d = p - center;
            d.dot(&e2)
                .atan2(d.dot(&e1))
                .rem_euclid(std::f64::consts::TAU)
        };
        // With n = u x w the points are in counter-clockwise order about n: the via point comes
        // before the target.
        let angle = angle_of(p1);
        let rotation0 = Rotation3::from_matrix_unchecked(*start.rotation.matrix());
        let omega = rotation_vector(&(rotation0.matrix().transpose() * target.rotation.matrix()));
        let mut arc = ArcPath {
            center,
            radius,
            e1,
            e2,
            angle,
            rotation0,
            omega,
            nodes: Vec::new(),
            grid: Vec::new(),
            points: Vec::new(),
        };
        // Continuation from the start: steps of at most NODE_SPACING of circle angle and of
        // tool rotation, each seeded from the one before.
        let steps = ((angle.max(omega.norm()) / NODE_SPACING).ceil() as usize).max(16);
        let mut q = *q0;
        arc.nodes.push(q);
        for i in 1..=steps {
            let s = i as f64 / steps as f64;
            let next = arc.solve(robot, s, &q).map_err(|c| fail(s, c))?;
            let jump = next.sub(&q).max_abs();
            if jump > 0.2 {
                return Err(fail(
                    s,
                    format!(
                        "a joint moves {jump:.3} rad over {:.4} rad of the circle (a singularity \
                         on the way)",
                        angle / steps as f64
                    ),
                ));
            }
            robot
                .check_configuration("arc configuration", &next)
                .map_err(|e| fail(s, e.to_string()))?;
            q = next;
            arc.nodes.push(q);
        }
        arc.grid = (0..=steps).map(|i| i as f64 / steps as f64).collect();
        arc.points = arc
            .grid
            .iter()
            .map(|&s| arc.exact_point(robot, index, s))
            .collect::<Result<Vec<_>, _>>()?;
        Ok(arc)
    }

    /// The configuration at the end of the arc.
    pub(crate) fn end(&self) -> JointVector {
        *self.nodes.last().expect("at least the start")
    }

    /// The tool pose on the arc at `s in [0, 1]`: position and rotation.
    pub(crate) fn pose(&self, s: f64) -> (Vector3<f64>, Matrix3<f64>) {
        let theta = s * self.angle;
        let radial = theta.cos() * self.e1 + theta.sin() * self.e2;
        let rotation = self.rotation0 * Rotation3::new(s * self.omega);
        (self.center + self.radius * radial, *rotation.matrix())
    }

    /// Newton's method on the pose at `s` from `seed`; the message says why it failed.
    fn solve(&self, robot: &Robot, s: f64, seed: &JointVector) -> Result<JointVector, String> {
        let (p, r) = self.pose(s);
        let mut q = *seed;
        let mut residual = (f64::INFINITY, f64::INFINITY);
        for _ in 0..30 {
            let frames = chain_frames(robot, &q);
            let dp = p - frames.tool_position();
            let dr = rotation_vector(&(r * frames.tool.rotation.matrix().transpose()));
            let e = Vector6::new(dp.x, dp.y, dp.z, dr.x, dr.y, dr.z);
            let dq = jacobian_matrix(&frames)
                .lu()
                .solve(&e)
                .ok_or_else(|| "the tool Jacobian is singular there".to_string())?;
            for i in 0..6 {
                q[i] += dq[i];
            }
            residual = (dp.norm(), dr.norm());
            if residual.0 < 1e-13 && residual.1 < 1e-13 {
                return Ok(q);
            }
        }
        Err(format!(
            "Newton's method on the pose did not converge (the circle leaves the workspace or \
             passes a singularity): position error \
             {:.3e} m, rotation error {:.3e} rad",
            residual.0, residual.1
        ))
    }

    /// The path point at `s`: `q` by Newton from the nearest node, its derivatives from the
    /// Jacobian (module docs).
    fn exact_point(&self, robot: &Robot, index: usize, s: f64) -> Result<PathPoint, Error> {
        let s = s.clamp(0.0, 1.0);
        let m = self.nodes.len() - 1;
        let seed = &self.nodes[((s * m as f64).round() as usize).min(m)];
        let fail = |cause: String| -> Error {
            Box::new(ProgramError::ArcNotFollowed { index, s, cause }).into()
        };
        let q = self.solve(robot, s, seed).map_err(fail)?;
        let theta = s * self.angle;
        let radial = theta.cos() * self.e1 + theta.sin() * self.e2;
        let tangent = -theta.sin() * self.e1 + theta.cos() * self.e2;
        let (ra, a2) = (self.radius * self.angle, self.angle * self.angle);
        let tool = ToolMotion {
            velocity: SpatialVector {
                linear: ra * tangent,
                angular: self.rotation0 * self.omega,
            },
            acceleration: SpatialVector {
                linear: -ra * self.angle * radial,
                angular: Vector3::zeros(),
            },
            jerk: SpatialVector {
                linear: -ra * a2 * tangent,
                angular: Vector3::zeros(),
            },
        };
        let frames = chain_frames(robot, &q);
        let lu = jacobian_matrix(&frames).lu();
        let solve = |x: Vector6<f64>| -> Result<JointVector, Error> {
            let y = lu
                .solve(&x)
                .ok_or_else(|| fail("the tool Jacobian is singular there".to_string()))?;
            Ok(JointVector::from_fn(6, |i| y[i]))
        };
        let six = |v: &SpatialVector| {
            Vector6::new(
                v.linear.x,
                v.linear.y,
                v.linear.z,
                v.angular.x,
                v.angular.y,
                v.angular.z,
            )
        };
        let zero = JointVector::zeros(6);
        let v = solve(six(&tool.velocity))?;
        let first = tool_motion(&frames, &v, &zero, &zero);
        let a = solve(six(&tool.acceleration) - six(&first.acceleration))?;
        let second = tool_motion(&frames, &v, &a, &zero);
        let j = solve(six(&tool.jerk) - six(&second.jerk))?;
        Ok(PathPoint { q, v, a, j, tool })
    }
}

/// The 6 x 6 geometric Jacobian, linear rows first.
fn jacobian_matrix(frames: &crate::kinematics::ChainFrames) -> Matrix6<f64> {
    let jac = jacobian(frames);
    Matrix6::from_fn(|r, c| {
        if r < 3 {
            jac.linear[c][r]
        } else {
            jac.angular[c][r - 3]
        }
    })
}

/// The rotation vector `theta a` of a rotation matrix, from its quaternion `(w, v)` as
/// `2 atan2(|v|, w) v / |v|`: accurate at small angles too (where `acos` of the trace loses
/// half the digits).
fn rotation_vector(m: &Matrix3<f64>) -> Vector3<f64> {
    let q = nalgebra::UnitQuaternion::from_rotation_matrix(&Rotation3::from_matrix_unchecked(*m));
    let (w, v) = (q.w, q.imag());
    let (w, v) = if w < 0.0 { (-w, -v) } else { (w, v) };
    let s = v.norm();
    if s == 0.0 {
        return Vector3::zeros();
    }
    v * (2.0 * s.atan2(w) / s)
}
