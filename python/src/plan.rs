//! `geotraj.Plan`: a planned move as float64 numpy arrays, built once.

use crate::arrays::{array1, array2, array3};
use geotraj::planner::{Plan as LibraryPlan, PlanSummary};
use geotraj::Robot as LibraryRobot;
use numpy::{PyArray1, PyArray2, PyArray3};
use pyo3::exceptions::{PyKeyError, PyTypeError};
use pyo3::prelude::*;
use pyo3::types::{PyDict, PyTuple};

/// A planned move in flat row-major buffers, made on the thread that planned it (no GIL
/// needed), turned into numpy arrays by [`PlanData::into_python`] (without copying them).
pub struct PlanData {
    samples: usize,
    dof: usize,
    t: Vec<f64>,
    q: Vec<f64>,
    dq: Vec<f64>,
    ddq: Vec<f64>,
    dddq: Vec<f64>,
    tool_position: Vec<f64>,
    tool_rotation: Vec<f64>,
    start: Vec<f64>,
    goal: Vec<f64>,
    joint_names: Vec<String>,
    summary: PlanSummary,
    metric: String,
    residual: f64,
    limit_violation: Option<String>,
    duration: f64,
}

impl PlanData {
    /// The buffers and summary of `plan`, a move of `robot`.
    pub fn new(robot: &LibraryRobot, plan: &LibraryPlan) -> PlanData {
        let samples = &plan.trajectory.samples;
        let n = robot.dof();
        let m = samples.len();
        let mut data = PlanData {
            samples: m,
            dof: n,
            t: Vec::with_capacity(m),
            q: Vec::with_capacity(m * n),
            dq: Vec::with_capacity(m * n),
            ddq: Vec::with_capacity(m * n),
            dddq: Vec::with_capacity(m * n),
            tool_position: Vec::with_capacity(m * 3),
            tool_rotation: Vec::with_capacity(m * 9),
            start: plan.start().to_vec(),
            goal: plan.goal().to_vec(),
            joint_names: plan.trajectory.joint_names.clone(),
            summary: PlanSummary::of(robot, plan),
            metric: plan.metric.to_string(),
            residual: plan.report().residual,
            limit_violation: plan.limit_violation.as_ref().map(|e| e.to_string()),
            duration: plan.trajectory.duration,
        };
        for s in samples {
            data.t.push(s.t);
            data.q.extend_from_slice(&s.q);
            data.dq.extend_from_slice(&s.qd);
            data.ddq.extend_from_slice(&s.qdd);
            data.dddq.extend_from_slice(&s.qddd);
            data.tool_position.extend(s.tool.position.iter());
            let r = &s.tool.rotation;
            for i in 0..3 {
                for j in 0..3 {
                    data.tool_rotation.push(r[(i, j)]);
                }
            }
        }
        data
    }

    /// The Python object.
    pub fn into_python(self, py: Python<'_>) -> PyResult<Plan> {
        let (m, n) = (self.samples, self.dof);
        let s = &self.summary;
        let report = PyDict::new(py);
        report.set_item("length", s.length)?;
        report.set_item("speed_spread", s.speed_spread)?;
        report.set_item("joint_line_length", s.joint_line_length)?;
        report.set_item("endpoint_error", s.endpoint_error)?;
        report.set_item("line_deviation", s.line_distance)?;
        report.set_item("line_tracking", s.line_tracking)?;
        report.set_item("orientation_error", s.orientation_error)?;
        report.set_item("peak_speed", s.peak_speed)?;
        report.set_item("peak_acceleration", s.peak_acceleration)?;
        report.set_item("peak_jerk", s.peak_jerk)?;
        report.set_item("solved_by", s.solved_by)?;
        report.set_item("iterations", s.iterations)?;
        report.set_item("steps", s.steps)?;
        report.set_item("evaluations", s.evaluations)?;
        report.set_item("residual", self.residual)?;
        report.set_item("solve_time_s", s.solve_time)?;
        report.set_item("sample_time_s", s.sample_time)?;
        report.set_item("samples", s.samples)?;
        report.set_item("metric", &self.metric)?;
        report.set_item("limit_violation", &self.limit_violation)?;
        report.set_item("metric_choice", s.metric_choice.map(|c| c.to_string()))?;
        Ok(Plan {
            t: array1(py, self.t).unbind(),
            q: array2(py, m, n, self.q).unbind(),
            dq: array2(py, m, n, self.dq).unbind(),
            ddq: array2(py, m, n, self.ddq).unbind(),
            dddq: array2(py, m, n, self.dddq).unbind(),
            tool_position: array2(py, m, 3, self.tool_position).unbind(),
            tool_rotation: array3(py, m, self.tool_rotation).unbind(),
            start: array1(py, self.start).unbind(),
            goal: array1(py, self.goal).unbind(),
            joint_names: self.joint_names,
            report: report.unbind(),
            duration: self.duration,
            samples: m,
        })
    }
}

/// A planned move: the samples of the geodesic trajectory as float64 numpy arrays (built once
/// when the plan is made; every access returns the same array) and the solver's report.
#[pyclass(frozen, module = "geotraj")]
pub struct Plan {
    t: Py<PyArray1<f64>>,
    q: Py<PyArray2<f64>>,
    dq: Py<PyArray2<f64>>,
    ddq: Py<PyArray2<f64>>,
    dddq: Py<PyArray2<f64>>,
    tool_position: Py<PyArray2<f64>>,
    tool_rotation: Py<PyArray3<f64>>,
    start: Py<PyArray1<f64>>,
    goal: Py<PyArray1<f64>>,
    joint_names: Vec<String>,
    report: Py<PyDict>,
    duration: f64,
    samples: usize,
}

#[pymethods]
impl Plan {
    /// Sample times, shape (N,), s.
    #[getter]
    fn t(&self, py: Python<'_>) -> Py<PyArray1<f64>> {
        self.t.clone_ref(py)
    }

    /// Joint positions, shape (N, n), rad (m for prismatic joints).
    #[getter]
    fn q(&self, py: Python<'_>) -> Py<PyArray2<f64>> {
        self.q.clone_ref(py)
    }

    /// Joint velocities, shape (N, n), rad/s.
    #[getter]
    fn dq(&self, py: Python<'_>) -> Py<PyArray2<f64>> {
        self.dq.clone_ref(py)
    }

    /// Joint accelerations, shape (N, n), rad/s^2.
    #[getter]
    fn ddq(&self, py: Python<'_>) -> Py<PyArray2<f64>> {
        self.ddq.clone_ref(py)
    }

    /// Joint jerks, shape (N, n), rad/s^3.
    #[getter]
    fn dddq(&self, py: Python<'_>) -> Py<PyArray2<f64>> {
        self.dddq.clone_ref(py)
    }

    /// Tool positions in the world frame, shape (N, 3), m.
    #[getter]
    fn tool_position(&self, py: Python<'_>) -> Py<PyArray2<f64>> {
        self.tool_position.clone_ref(py)
    }

    /// Tool orientations, shape (N, 3, 3): rotation matrices whose columns are the tool axes
    /// n, o, a in the world frame.
    #[getter]
    fn tool_rotation(&self, py: Python<'_>) -> Py<PyArray3<f64>> {
        self.tool_rotation.clone_ref(py)
    }

    /// The start configuration, shape (n,) (for a pose start, the branch chosen).
    #[getter]
    fn start(&self, py: Python<'_>) -> Py<PyArray1<f64>> {
        self.start.clone_ref(py)
    }

    /// The goal configuration, shape (n,) (for a pose goal, the branch chosen).
    #[getter]
    fn goal(&self, py: Python<'_>) -> Py<PyArray1<f64>> {
        self.goal.clone_ref(py)
    }

    /// The joint names, base to tip.
    #[getter]
    fn joint_names(&self) -> Vec<String> {
        self.joint_names.clone()
    }

    /// The duration of the move, s.
    #[getter]
    fn duration(&self) -> f64 {
        self.duration
    }

    /// The summary: length, speed_spread, joint_line_length, endpoint_error, line_deviation,
    /// line_tracking, orientation_error, peak_speed, peak_acceleration, peak_jerk, solved_by,
    /// iterations, steps, evaluations, residual, solve_time_s, sample_time_s, samples, metric, limit_violation
    /// (the message, or None), metric_choice (with metric="auto": the metric taken, else None).
    #[getter]
    fn report(&self, py: Python<'_>) -> Py<PyDict> {
        self.report.clone_ref(py)
    }

    /// The number of samples.
    fn __len__(&self) -> usize {
        self.samples
    }

    /// Pickling (for multiprocessing and Ray): the arrays, names and report.
    fn __reduce__<'py>(slf: &Bound<'py, Self>) -> PyResult<Bound<'py, PyTuple>> {
        let py = slf.py();
        let p = slf.get();
        let state = PyDict::new(py);
        state.set_item("t", &p.t)?;
        state.set_item("q", &p.q)?;
        state.set_item("dq", &p.dq)?;
        state.set_item("ddq", &p.ddq)?;
        state.set_item("dddq", &p.dddq)?;
        state.set_item("tool_position", &p.tool_position)?;
        state.set_item("tool_rotation", &p.tool_rotation)?;
        state.set_item("start", &p.start)?;
        state.set_item("goal", &p.goal)?;
        state.set_item("joint_names", &p.joint_names)?;
        state.set_item("report", &p.report)?;
        state.set_item("duration", p.duration)?;
        let rebuild = py.import("geotraj._geotraj")?.getattr("_plan_from_state")?;
        PyTuple::new(
            py,
            [rebuild.into_any(), PyTuple::new(py, [state])?.into_any()],
        )
    }

    fn __repr__(&self) -> String {
        format!(
            "Plan({} samples over {} s, {} joints)",
            self.samples,
            self.duration,
            self.joint_names.len()
        )
    }
}

/// A plan from the state `Plan.__reduce__` gives (unpickling).
#[pyfunction]
pub fn _plan_from_state(state: &Bound<'_, PyDict>) -> PyResult<Plan> {
    fn item<'py, T: for<'a> FromPyObject<'a, 'py>>(
        state: &Bound<'py, PyDict>,
        key: &str,
    ) -> PyResult<T> {
        state
            .get_item(key)?
            .ok_or_else(|| PyKeyError::new_err(key.to_string()))?
            .extract()
            .map_err(|_| PyTypeError::new_err(format!("plan state: {key} has the wrong type")))
    }
    let t: Py<PyArray1<f64>> = item(state, "t")?;
    let samples = t.bind(state.py()).len()?;
    Ok(Plan {
        t,
        q: item(state, "q")?,
        dq: item(state, "dq")?,
        ddq: item(state, "ddq")?,
        dddq: item(state, "dddq")?,
        tool_position: item(state, "tool_position")?,
        tool_rotation: item(state, "tool_rotation")?,
        start: item(state, "start")?,
        goal: item(state, "goal")?,
        joint_names: item(state, "joint_names")?,
        report: item(state, "report")?,
        duration: item(state, "duration")?,
        samples,
    })
}
