//! `geotraj.Robot`: an immutable arm (built-in, URDF or TOML robot file) and what can be
//! computed of it.

use crate::arrays::{array1, array2, vector_of};
use crate::errors::library_error;
use crate::options::named_options;
use crate::plan::{Plan, PlanData};
use geotraj::dynamics::{inverse_dynamics, mass_matrix};
use geotraj::ik::{
    analytic_ik, numerical_ik, AnalyticIkOptions, NumericalIkOptions, SphericalWristArm,
};
use geotraj::kinematics::forward_kinematics;
use geotraj::planner::{Endpoint, Planner};
use geotraj::pose::{pose_from_quaternion, QuaternionNorm};
use geotraj::robot::builtin::{builtin_robot, BUILTIN_ROBOTS};
use geotraj::robot::description::RobotDescription;
use geotraj::robot::urdf::robot_from_urdf;
use geotraj::Robot as LibraryRobot;
use nalgebra::{IsometryMatrix3, Vector3};
use numpy::{PyArray1, PyArray2};
use pyo3::prelude::*;
use pyo3::types::{PyDict, PyTuple};
use std::path::PathBuf;
use std::sync::Arc;

/// Standard gravity along -z of the world frame (m/s^2), as `geotraj dynamics`.
const GRAVITY: f64 = 9.81;

/// The names of the built-in robots.
#[pyfunction]
pub fn builtin_robots() -> Vec<&'static str> {
    BUILTIN_ROBOTS.iter().map(|r| r.name).collect()
}

fn read(path: &PathBuf) -> PyResult<String> {
    std::fs::read_to_string(path)
        .map_err(|e| library_error(format!("cannot read {}: {e}", path.display())))
}

/// A tool pose `[x, y, z, qx, qy, qz, qw]` (m, unit quaternion, ROS order).
pub fn pose_argument(name: &str, value: &Bound<'_, PyAny>) -> PyResult<IsometryMatrix3<f64>> {
    let v = vector_of(name, value, 7, "x, y, z, qx, qy, qz, qw")?;
    pose_from_quaternion(
        [v[0], v[1], v[2]],
        [v[3], v[4], v[5], v[6]],
        QuaternionNorm::RequireUnit,
    )
    .map_err(|e| library_error(format!("{name}: {e}")))
}

/// A serial robot arm: an immutable kinematic and dynamic model.
#[pyclass(frozen, module = "geotraj")]
pub struct Robot {
    inner: Arc<LibraryRobot>,
}

impl Robot {
    /// The library's robot.
    pub fn library(&self) -> &Arc<LibraryRobot> {
        &self.inner
    }

    /// A joint vector argument of this robot (length checked, named).
    pub fn joints(&self, name: &str, value: &Bound<'_, PyAny>) -> PyResult<Vec<f64>> {
        let what = format!("one value per joint, {} joints", self.inner.dof());
        vector_of(name, value, self.inner.dof(), &what)
    }

    /// A joint vector argument with finite values (no limits checked).
    fn finite_joints(&self, name: &str, value: &Bound<'_, PyAny>) -> PyResult<Vec<f64>> {
        let v = self.joints(name, value)?;
        self.inner
            .check_joint_values(name, &v)
            .map_err(library_error)?;
        Ok(v)
    }

    fn plan_between(
        &self,
        py: Python<'_>,
        from: Endpoint,
        to: Endpoint,
        options: Option<&Bound<'_, PyDict>>,
    ) -> PyResult<Plan> {
        let options = named_options(options)?
            .plan_options(&self.inner)
            .map_err(library_error)?;
        let robot = &*self.inner;
        let data = py
            .detach(|| {
                Planner::new(robot, options)
                    .plan(from, to)
                    .map(|plan| PlanData::new(robot, &plan))
            })
            .map_err(library_error)?;
        data.into_python(py)
    }
}

#[pymethods]
impl Robot {
    /// A built-in robot by name (see `geotraj.builtin_robots()`): rs06l, puma560, ur5, ur5e,
    /// kr6r900, irb120, panda.
    #[staticmethod]
    fn builtin(name: &str) -> PyResult<Robot> {
        builtin_robot(name)
            .map(|r| Robot { inner: Arc::new(r) })
            .ok_or_else(|| {
                library_error(format!(
                    "unknown robot {name:?}: not one of the built-in robots ({})",
                    builtin_robots().join(", ")
                ))
            })
    }

    /// The chain of a URDF file from `base` (default: the root link) to `tip` (default: the
    /// single leaf).
    #[staticmethod]
    #[pyo3(signature = (path, base=None, tip=None))]
    fn from_urdf(path: PathBuf, base: Option<&str>, tip: Option<&str>) -> PyResult<Robot> {
        let text = read(&path)?;
        robot_from_urdf(&text, base, tip)
            .map(|r| Robot { inner: Arc::new(r) })
            .map_err(|e| library_error(format!("robot {}: {e}", path.display())))
    }

    /// A TOML robot file (a DH table with limits and optional inertials; see docs/robots.md).
    #[staticmethod]
    fn from_file(path: PathBuf) -> PyResult<Robot> {
        let text = read(&path)?;
        let description: RobotDescription = toml::from_str(&text).map_err(|e| {
            let message = e
                .to_string()
                .split_whitespace()
                .collect::<Vec<_>>()
                .join(" ");
            library_error(format!("robot file {}: {message}", path.display()))
        })?;
        description
            .build()
            .map(|r| Robot { inner: Arc::new(r) })
            .map_err(|e| library_error(format!("robot {}: {e}", path.display())))
    }

    /// The robot's name.
    #[getter]
    fn name(&self) -> String {
        self.inner.name().to_string()
    }

    /// The number of joints.
    #[getter]
    fn dof(&self) -> usize {
        self.inner.dof()
    }

    /// The joint names, base to tip.
    #[getter]
    fn joint_names(&self) -> Vec<String> {
        self.inner.joint_names()
    }

    /// Lower position limits, shape (n,), rad (m for prismatic joints).
    #[getter]
    fn lower_limits<'py>(&self, py: Python<'py>) -> Bound<'py, PyArray1<f64>> {
        array1(
            py,
            self.inner.joints().iter().map(|j| j.limits.lower).collect(),
        )
    }

    /// Upper position limits, shape (n,).
    #[getter]
    fn upper_limits<'py>(&self, py: Python<'py>) -> Bound<'py, PyArray1<f64>> {
        array1(
            py,
            self.inner.joints().iter().map(|j| j.limits.upper).collect(),
        )
    }

    /// Plans the geodesic trajectory from configuration `q0` to configuration `q1`.
    ///
    /// Options (keyword only, the command line's names and defaults): duration=5.0 (s),
    /// rate=1000.0 (Hz), metric=None (text such as "pose", "kinetic", "pose+1e-3*joint";
    /// None: the robot's default), time_law="uniform" ("quintic", "septic", "optimal"),
    /// integrator="dopri5" ("rk4"), rk4_steps=2000, integration_tolerance=1e-12,
    /// tolerance=1e-10 (rad), method="auto" ("shooting", "collocation"), lambda_=1e-3,
    /// length_scale=1e-3 (m), all_branches=False, allow_singular_goal=False,
    /// allow_limit_violations=False, max_solve_time=5.0 (s); the limits of the "optimal" time
    /// law over the robot's own: max_velocity, max_acceleration, max_jerk, max_torque (one
    /// number or one per joint), max_tool_speed, max_tool_angular_speed,
    /// max_tool_acceleration, velocity_scaling=1.0, acceleration_scaling=1.0. Raises
    /// geotraj.Error when the move cannot be planned.
    #[pyo3(signature = (q0, q1, **options))]
    fn plan(
        &self,
        py: Python<'_>,
        q0: &Bound<'_, PyAny>,
        q1: &Bound<'_, PyAny>,
        options: Option<&Bound<'_, PyDict>>,
    ) -> PyResult<Plan> {
        let from = Endpoint::Joints(self.joints("q0", q0)?);
        let to = Endpoint::Joints(self.joints("q1", q1)?);
        self.plan_between(py, from, to, options)
    }

    /// Plans the geodesic trajectory from configuration `q0` to the tool pose
    /// `pose = [x, y, z, qx, qy, qz, qw]` (m, unit quaternion): every inverse-kinematics branch
    /// is a candidate and the shortest geodesic wins. Options as `plan`.
    #[pyo3(signature = (q0, pose, **options))]
    fn plan_to_pose(
        &self,
        py: Python<'_>,
        q0: &Bound<'_, PyAny>,
        pose: &Bound<'_, PyAny>,
        options: Option<&Bound<'_, PyDict>>,
    ) -> PyResult<Plan> {
        let from = Endpoint::Joints(self.joints("q0", q0)?);
        let to = Endpoint::Pose(pose_argument("pose", pose)?);
        self.plan_between(py, from, to, options)
    }

    /// Forward kinematics: the tool's position (3,) in m and rotation (3, 3) (columns n, o, a)
    /// at configuration `q`.
    fn fk<'py>(&self, py: Python<'py>, q: &Bound<'py, PyAny>) -> PyResult<Bound<'py, PyTuple>> {
        let q = self.joints("q", q)?;
        let q = self
            .inner
            .check_joint_values("q", &q)
            .map_err(library_error)?;
        let pose = forward_kinematics(&self.inner, &q);
        let p = pose.translation.vector;
        let r = pose.rotation.matrix();
        let rows: Vec<f64> = (0..3)
            .flat_map(|i| (0..3).map(move |j| r[(i, j)]))
            .collect();
        PyTuple::new(
            py,
            [
                array1(py, vec![p.x, p.y, p.z]).into_any(),
                array2(py, 3, 3, rows).into_any(),
            ],
        )
    }

    /// Inverse kinematics of `pose = [x, y, z, qx, qy, qz, qw]`: every analytic solution
    /// inside the joint limits for a spherical-wrist arm, else the numerical solution from
    /// `seed` (default: zeros clamped into the limits). A list of (n,) arrays; raises
    /// geotraj.Error when the pose is out of reach or every solution is outside the limits.
    #[pyo3(signature = (pose, seed=None))]
    fn ik<'py>(
        &self,
        py: Python<'py>,
        pose: &Bound<'py, PyAny>,
        seed: Option<&Bound<'py, PyAny>>,
    ) -> PyResult<Vec<Bound<'py, PyArray1<f64>>>> {
        let pose = pose_argument("pose", pose)?;
        let robot = &*self.inner;
        if let Ok(arm) = SphericalWristArm::new(robot, &AnalyticIkOptions::default()) {
            let solutions = analytic_ik(&arm, &pose)
                .and_then(|s| s.within_limits())
                .map_err(|e| library_error(geotraj::Error::from(e)))?;
            return Ok(solutions.iter().map(|s| array1(py, s.q.to_vec())).collect());
        }
        let seed = match seed {
            Some(s) => self.joints("seed", s)?,
            None => robot
                .joints()
                .iter()
                .map(|j| 0.0f64.clamp(j.limits.lower, j.limits.upper))
                .collect(),
        };
        let solution = numerical_ik(robot, &pose, &seed, &NumericalIkOptions::default())
            .map_err(|e| library_error(geotraj::Error::from(e)))?;
        Ok(vec![array1(py, solution.q.to_vec())])
    }

    /// The joint-space mass matrix M(q), shape (n, n) (kg m^2 for revolute joints).
    fn mass_matrix<'py>(
        &self,
        py: Python<'py>,
        q: &Bound<'py, PyAny>,
    ) -> PyResult<Bound<'py, PyArray2<f64>>> {
        let q = self.finite_joints("q", q)?;
        let m = mass_matrix(&self.inner, &q).map_err(library_error)?;
        let n = self.inner.dof();
        let values = (0..n).flat_map(|i| m.row(i).to_vec()).collect();
        Ok(array2(py, n, n, values))
    }

    /// Inverse dynamics tau = M(q) qdd + C(q, qd) qd + g(q), shape (n,) (N m), with gravity
    /// 9.81 m/s^2 along -z of the world frame (`gravity` overrides it, shape (3,)).
    #[pyo3(signature = (q, qd, qdd, gravity=None))]
    fn inverse_dynamics<'py>(
        &self,
        py: Python<'py>,
        q: &Bound<'py, PyAny>,
        qd: &Bound<'py, PyAny>,
        qdd: &Bound<'py, PyAny>,
        gravity: Option<&Bound<'py, PyAny>>,
    ) -> PyResult<Bound<'py, PyArray1<f64>>> {
        let q = self.finite_joints("q", q)?;
        let qd = self.finite_joints("qd", qd)?;
        let qdd = self.finite_joints("qdd", qdd)?;
        let g = match gravity {
            Some(g) => Vector3::from_column_slice(&vector_of("gravity", g, 3, "m/s^2")?),
            None => Vector3::new(0.0, 0.0, -GRAVITY),
        };
        let tau = inverse_dynamics(&self.inner, &q, &qd, &qdd, g).map_err(library_error)?;
        Ok(array1(py, tau.to_vec()))
    }

    fn __repr__(&self) -> String {
        format!(
            "Robot({:?}, {} joints)",
            self.inner.name(),
            self.inner.dof()
        )
    }
}
