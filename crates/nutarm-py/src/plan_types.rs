//! The planners' answers as frozen Python classes wrapping the core's own structs:
//! `Planned` (`motion::Planned`), `PlannedTask` (`motion::TaskPlan`), `PlannedJob`
//! (`job::JobPlan`) and their `PathSegment`s, each with the options it was planned
//! with. `nutarm.motion.Plan` and `nutarm.job.JobPlan` time them.

use numpy::{PyArray1, PyArray2};
use pyo3::prelude::*;

use nutarm_core::job::{JobPlan, JobSegment};
use nutarm_core::motion::{PlanOptions, Planned, TaskPlan};

use crate::options::PlanOptionsPy;
use crate::task::TaskResult;

/// Waypoints `start..=stop` of a plan's path: "free", "approach", "dwell" or "retract",
/// of tightening `step` in a job (None: a task's, or a job's last free motion).
#[pyclass(frozen, eq, module = "nutarm", name = "PathSegment")]
#[derive(Clone, Debug, PartialEq)]
pub struct PathSegment(JobSegment);

#[pymethods]
impl PathSegment {
    #[getter]
    fn name(&self) -> &'static str {
        self.0.name
    }
    #[getter]
    fn start(&self) -> usize {
        self.0.start
    }
    #[getter]
    fn stop(&self) -> usize {
        self.0.stop
    }
    #[getter]
    fn step(&self) -> Option<usize> {
        self.0.step
    }
    fn __repr__(&self) -> String {
        let s = &self.0;
        let step = s.step.map_or_else(|| "None".into(), |k| k.to_string());
        format!(
            "PathSegment(name='{}', start={}, stop={}, step={step})",
            s.name, s.start, s.stop
        )
    }
}

fn segments(s: impl Iterator<Item = JobSegment>) -> Vec<PathSegment> {
    s.map(PathSegment).collect()
}

fn task_results<'py>(
    py: Python<'py>,
    tasks: &[nutarm_core::task::TaskResult],
) -> PyResult<Vec<Bound<'py, TaskResult>>> {
    tasks
        .iter()
        .map(|t| Bound::new(py, TaskResult::build(py, t)?))
        .collect()
}

/// The search's effort in words, for the reprs.
fn effort(path: &[Vec<f64>], iterations: usize, nodes: usize) -> String {
    format!(
        "{} waypoints, {iterations} iterations, {nodes} nodes",
        path.len()
    )
}

/// A free path found by the planner (RRT-Connect, then shortcut) and what it took.
#[pyclass(frozen, module = "nutarm", name = "Planned")]
pub struct PlannedPy {
    pub(crate) planned: Planned,
    pub(crate) options: PlanOptions,
}

#[pymethods]
impl PlannedPy {
    /// (K, dof) waypoints, start first, joined by straight joint-space edges.
    #[getter]
    fn path<'py>(&self, py: Python<'py>) -> PyResult<Bound<'py, PyArray2<f64>>> {
        Ok(PyArray2::from_vec2(py, &self.planned.path)?)
    }
    #[getter]
    fn iterations(&self) -> usize {
        self.planned.iterations
    }
    #[getter]
    fn nodes(&self) -> usize {
        self.planned.nodes
    }
    /// The motion bound's weights (m per rad or m per m), as used for the edges.
    #[getter]
    fn bound<'py>(&self, py: Python<'py>) -> Bound<'py, PyArray1<f64>> {
        PyArray1::from_slice(py, &self.planned.bound)
    }
    /// Seconds finding the path (the core's clock).
    #[getter]
    fn search_seconds(&self) -> f64 {
        self.planned.search_seconds
    }
    /// Seconds shortening it.
    #[getter]
    fn shortcut_seconds(&self) -> f64 {
        self.planned.shortcut_seconds
    }
    #[getter]
    fn options(&self) -> PlanOptionsPy {
        PlanOptionsPy(self.options)
    }
    fn __repr__(&self) -> String {
        let p = &self.planned;
        format!(
            "Planned({}; search {:.4} s, shortcut {:.4} s)",
            effort(&p.path, p.iterations, p.nodes),
            p.search_seconds,
            p.shortcut_seconds
        )
    }
}

/// A nut task's motion: free to the standoff, approach, dwell, retract.
#[pyclass(frozen, module = "nutarm", name = "PlannedTask")]
pub struct PlannedTask {
    pub(crate) plan: TaskPlan,
    pub(crate) options: PlanOptions,
}

#[pymethods]
impl PlannedTask {
    /// (K, dof) waypoints, start first (the dwell is the seated posture twice).
    #[getter]
    fn path<'py>(&self, py: Python<'py>) -> PyResult<Bound<'py, PyArray2<f64>>> {
        Ok(PyArray2::from_vec2(py, &self.plan.path)?)
    }
    #[getter]
    fn segments(&self) -> Vec<PathSegment> {
        segments(self.plan.segments.iter().map(|s| JobSegment {
            name: s.name,
            start: s.start,
            stop: s.stop,
            step: None,
        }))
    }
    #[getter]
    fn iterations(&self) -> usize {
        self.plan.iterations
    }
    #[getter]
    fn nodes(&self) -> usize {
        self.plan.nodes
    }
    #[getter]
    fn bound<'py>(&self, py: Python<'py>) -> Bound<'py, PyArray1<f64>> {
        PyArray1::from_slice(py, &self.plan.bound)
    }
    /// What the socket applies during the dwell: (m, f), world frame at the tool point.
    #[getter]
    fn wrench<'py>(&self, py: Python<'py>) -> Bound<'py, PyArray1<f64>> {
        PyArray1::from_slice(py, &self.plan.wrench)
    }
    /// The task check's answer for the nut.
    #[getter]
    fn task<'py>(&self, py: Python<'py>) -> PyResult<Bound<'py, TaskResult>> {
        Bound::new(py, TaskResult::build(py, &self.plan.task)?)
    }
    #[getter]
    fn options(&self) -> PlanOptionsPy {
        PlanOptionsPy(self.options)
    }
    fn __repr__(&self) -> String {
        let p = &self.plan;
        format!(
            "PlannedTask(nut '{}': {})",
            p.task.nut,
            effort(&p.path, p.iterations, p.nodes)
        )
    }
}

/// A job's chained motion through every tightening, start to park.
#[pyclass(frozen, module = "nutarm", name = "PlannedJob")]
pub struct PlannedJob {
    pub(crate) plan: JobPlan,
    pub(crate) options: PlanOptions,
}

#[pymethods]
impl PlannedJob {
    /// (K, dof) waypoints, start first.
    #[getter]
    fn path<'py>(&self, py: Python<'py>) -> PyResult<Bound<'py, PyArray2<f64>>> {
        Ok(PyArray2::from_vec2(py, &self.plan.path)?)
    }
    #[getter]
    fn segments(&self) -> Vec<PathSegment> {
        segments(self.plan.segments.iter().cloned())
    }
    /// (steps, 6): each tightening's (m, f), world frame at the tool point.
    #[getter]
    fn wrenches<'py>(&self, py: Python<'py>) -> PyResult<Bound<'py, PyArray2<f64>>> {
        let rows: Vec<Vec<f64>> = self.plan.wrenches.iter().map(|w| w.to_vec()).collect();
        if rows.is_empty() {
            return Ok(PyArray2::zeros(py, [0, 6], false));
        }
        Ok(PyArray2::from_vec2(py, &rows)?)
    }
    /// Each nut's task answer, in the order of the job's nuts.
    #[getter]
    fn tasks<'py>(&self, py: Python<'py>) -> PyResult<Vec<Bound<'py, TaskResult>>> {
        task_results(py, &self.plan.tasks)
    }
    #[getter]
    fn iterations(&self) -> usize {
        self.plan.iterations
    }
    #[getter]
    fn nodes(&self) -> usize {
        self.plan.nodes
    }
    #[getter]
    fn bound<'py>(&self, py: Python<'py>) -> Bound<'py, PyArray1<f64>> {
        PyArray1::from_slice(py, &self.plan.bound)
    }
    #[getter]
    fn options(&self) -> PlanOptionsPy {
        PlanOptionsPy(self.options)
    }
    fn __repr__(&self) -> String {
        let p = &self.plan;
        format!(
            "PlannedJob({} tightenings: {})",
            p.wrenches.len(),
            effort(&p.path, p.iterations, p.nodes)
        )
    }
}

pub fn register(m: &Bound<'_, PyModule>) -> PyResult<()> {
    m.add_class::<PathSegment>()?;
    m.add_class::<PlannedPy>()?;
    m.add_class::<PlannedTask>()?;
    m.add_class::<PlannedJob>()?;
    // The sweep's verdict-only answer (task_verdict.rs), a result class like these.
    m.add_class::<crate::task_verdict::TaskVerdicts>()
}
