//! The nut task on `Robot`: `check_task` (one nut, given or named) and `check_tasks`
//! (the scene's nuts, a list, or arrays of positions and axes), the GIL released and
//! the nuts spread over cores; results as `TaskResult` and `TaskCandidate`.

use numpy::PyArray1;
use pyo3::prelude::*;
use pyo3::types::PyDict;

use nutarm_core::scene::Nut as CoreNut;
use nutarm_core::task::{self, Candidate};
use nutarm_core::Error;

use crate::errors::{to_py, OrPy};
use crate::options::{self as opts, Keywords};
use crate::robot::Robot;
use crate::scene::{nut_arg, Scene};

/// One posture considered for a nut, with every check's outcome.
#[pyclass(frozen, module = "nutarm", name = "TaskCandidate")]
pub struct TaskCandidate {
    /// "front" / "back" (closed form) or "ik k" (numeric search).
    #[pyo3(get)]
    label: String,
    q: Vec<f64>,
    #[pyo3(get)]
    feasible: bool,
    /// The failed checks' codes: reach, axis, limits, collision, approach, effort.
    #[pyo3(get)]
    failures: Vec<&'static str>,
    /// One sentence per failure, with its numbers.
    #[pyo3(get)]
    reasons: Vec<String>,
    /// Angle between the tool axis and −axis at the seat, rad.
    #[pyo3(get)]
    misalignment: f64,
    /// Smallest distance (m) from the scene to the robot less its seating tip.
    #[pyo3(get)]
    clearance: f64,
    efforts: Vec<f64>,
    margins: Vec<f64>,
    /// min over joints of margin / effort limit (1 when nothing is limited).
    #[pyo3(get)]
    margin_ratio: f64,
    /// The index of the joint with that smallest ratio (None when nothing is limited).
    #[pyo3(get)]
    worst_joint: Option<usize>,
    unheld: [f64; 6],
    /// Approach postures checked for collision.
    #[pyo3(get)]
    approach_checks: usize,
    deflection: Option<[f64; 6]>,
}

impl From<&Candidate> for TaskCandidate {
    fn from(c: &Candidate) -> Self {
        TaskCandidate {
            label: c.label.clone(),
            q: c.q.clone(),
            feasible: c.feasible,
            failures: c.failures.iter().map(|f| f.code()).collect(),
            reasons: c.failures.iter().map(|f| f.to_string()).collect(),
            misalignment: c.misalignment,
            clearance: c.clearance,
            efforts: c.efforts.clone(),
            margins: c.margins.clone(),
            margin_ratio: c.margin_ratio,
            worst_joint: c.worst_joint,
            unheld: c.unheld_wrench,
            approach_checks: c.approach_checks,
            deflection: c.deflection.as_ref().map(|d| d.twist),
        }
    }
}

#[pymethods]
impl TaskCandidate {
    /// The posture (rad, m for the slider).
    #[getter]
    fn q<'py>(&self, py: Python<'py>) -> Bound<'py, PyArray1<f64>> {
        PyArray1::from_slice(py, &self.q)
    }
    /// τ = J_worldᵀ F + gravity_torques(q) per joint (N·m, N).
    #[getter]
    fn efforts<'py>(&self, py: Python<'py>) -> Bound<'py, PyArray1<f64>> {
        PyArray1::from_slice(py, &self.efforts)
    }
    /// Effort limit − |τ| per joint (inf where unlimited).
    #[getter]
    fn margins<'py>(&self, py: Python<'py>) -> Bound<'py, PyArray1<f64>> {
        PyArray1::from_slice(py, &self.margins)
    }
    /// The part (m, f) of the tightening wrench outside the range of J_world.
    #[getter]
    fn unheld_wrench<'py>(&self, py: Python<'py>) -> Bound<'py, PyArray1<f64>> {
        PyArray1::from_slice(py, &self.unheld)
    }
    /// The tool's deflection twist (δθ, δp), world frame, under the nut's wrench; None
    /// unless the stiffness check was asked for.
    #[getter]
    fn deflection<'py>(&self, py: Python<'py>) -> Option<Bound<'py, PyArray1<f64>>> {
        self.deflection.map(|d| PyArray1::from_slice(py, &d))
    }
    fn __repr__(&self) -> String {
        format!(
            "TaskCandidate('{}', feasible={}, failures={:?})",
            self.label, self.feasible, self.failures
        )
    }
}

/// Can the arm tighten this nut, and how: the best candidate's answer, and every
/// candidate in rank order (feasible first, then within limits, fewer failures, larger
/// worst effort margin ratio, larger clearance).
#[pyclass(frozen, module = "nutarm", name = "TaskResult")]
pub struct TaskResult {
    #[pyo3(get)]
    nut: String,
    #[pyo3(get)]
    feasible: bool,
    #[pyo3(get)]
    failures: Vec<&'static str>,
    #[pyo3(get)]
    reasons: Vec<String>,
    candidates: Vec<Py<TaskCandidate>>,
}

impl TaskResult {
    pub(crate) fn build(py: Python<'_>, r: &task::TaskResult) -> PyResult<TaskResult> {
        let failures = r.failures();
        Ok(TaskResult {
            nut: r.nut.clone(),
            feasible: r.feasible(),
            failures: failures.iter().map(|f| f.code()).collect(),
            reasons: failures.iter().map(|f| f.to_string()).collect(),
            candidates: r
                .candidates
                .iter()
                .map(|c| Py::new(py, TaskCandidate::from(c)))
                .collect::<PyResult<_>>()?,
        })
    }

    fn best<'py>(&self, py: Python<'py>) -> Option<&Bound<'py, TaskCandidate>> {
        self.candidates.first().map(|c| c.bind(py))
    }
}

#[pymethods]
impl TaskResult {
    #[getter]
    fn candidates<'py>(&self, py: Python<'py>) -> Vec<Bound<'py, TaskCandidate>> {
        self.candidates.iter().map(|c| c.bind(py).clone()).collect()
    }
    /// The chosen posture, or None when no posture reaches the nut.
    #[getter]
    fn q<'py>(&self, py: Python<'py>) -> Option<Bound<'py, PyArray1<f64>>> {
        self.best(py).map(|c| c.get().q(py))
    }
    #[getter]
    fn misalignment(&self, py: Python<'_>) -> Option<f64> {
        self.best(py).map(|c| c.get().misalignment)
    }
    #[getter]
    fn clearance(&self, py: Python<'_>) -> Option<f64> {
        self.best(py).map(|c| c.get().clearance)
    }
    #[getter]
    fn efforts<'py>(&self, py: Python<'py>) -> Option<Bound<'py, PyArray1<f64>>> {
        self.best(py).map(|c| c.get().efforts(py))
    }
    #[getter]
    fn margins<'py>(&self, py: Python<'py>) -> Option<Bound<'py, PyArray1<f64>>> {
        self.best(py).map(|c| c.get().margins(py))
    }
    #[getter]
    fn unheld_wrench<'py>(&self, py: Python<'py>) -> Option<Bound<'py, PyArray1<f64>>> {
        self.best(py).map(|c| c.get().unheld_wrench(py))
    }
    #[getter]
    fn deflection<'py>(&self, py: Python<'py>) -> Option<Bound<'py, PyArray1<f64>>> {
        self.best(py).and_then(|c| c.get().deflection(py))
    }
    /// The chosen posture's smallest (limit − |τ|) / limit, and its joint's index.
    #[getter]
    fn margin_ratio(&self, py: Python<'_>) -> Option<f64> {
        self.best(py).map(|c| c.get().margin_ratio)
    }
    #[getter]
    fn worst_joint(&self, py: Python<'_>) -> Option<usize> {
        self.best(py).and_then(|c| c.get().worst_joint)
    }
    fn __repr__(&self) -> String {
        format!(
            "TaskResult('{}', feasible={}, failures={:?})",
            self.nut, self.feasible, self.failures
        )
    }
}

#[pymethods]
impl Robot {
    /// Can the arm tighten `nut` (a `Nut` or the name of one of the scene's) here?
    #[pyo3(signature = (scene, nut, **options))]
    fn check_task(
        &self,
        py: Python<'_>,
        scene: &Scene,
        nut: &Bound<'_, PyAny>,
        options: Option<&Bound<'_, PyDict>>,
    ) -> PyResult<TaskResult> {
        let opts = opts::task(self, &Keywords::new("check_task", options, &[opts::TASK])?)?;
        let (nut, g) = (nut_arg(scene, nut)?, self.collision_geometry()?);
        let r = py
            .detach(|| task::check_task(&self.model, g, &scene.scene, &nut, &opts))
            .or_py()?;
        TaskResult::build(py, &r)
    }

    /// `check_task` for many nuts on all cores: the scene's (`nuts=None`), a list of
    /// `Nut`s or names, or (N, 3) `positions` and `axes` sharing the other fields.
    #[pyo3(signature = (scene, nuts = None, **options))]
    fn check_tasks(
        &self,
        py: Python<'_>,
        scene: &Scene,
        nuts: Option<Vec<Bound<'_, PyAny>>>,
        options: Option<&Bound<'_, PyDict>>,
    ) -> PyResult<Vec<TaskResult>> {
        let kw = Keywords::new("check_tasks", options, &[opts::TASK, opts::SHARED_NUT])?;
        let opts = opts::task(self, &kw)?;
        let positions: Option<Vec<[f64; 3]>> = kw.or("positions", None)?;
        let axes: Option<Vec<[f64; 3]>> = kw.or("axes", None)?;
        let list =
            match (nuts, positions, axes) {
                (Some(n), None, None) => n
                    .iter()
                    .map(|n| nut_arg(scene, n))
                    .collect::<PyResult<_>>()?,
                (None, Some(p), Some(a)) => arrays(&kw, &p, &a)?,
                (None, None, None) => scene.scene.nuts().to_vec(),
                _ => return Err(to_py(Error::Conflict {
                    given: "nuts, positions and axes",
                    with: "each other in this combination",
                    instead:
                        "give nuts, or positions and axes together, or neither (the scene's nuts)",
                })),
            };
        let g = self.collision_geometry()?;
        let rs = py
            .detach(|| task::check_tasks(&self.model, g, &scene.scene, &list, &opts))
            .or_py()?;
        rs.iter().map(|r| TaskResult::build(py, r)).collect()
    }
}

/// Nuts "0", "1", … at `positions` along `axes`, the other fields shared.
fn arrays(
    kw: &Keywords<'_, '_>,
    positions: &[[f64; 3]],
    axes: &[[f64; 3]],
) -> PyResult<Vec<CoreNut>> {
    if positions.len() != axes.len() {
        return Err(to_py(Error::Shape {
            what: "axes".into(),
            got: axes.len(),
            expected: positions.len(),
            counted: nutarm_core::error::Counted::OnePer("position"),
        }));
    }
    positions
        .iter()
        .zip(axes)
        .enumerate()
        .map(|(k, (p, a))| opts::shared_nut(kw, &k.to_string(), *p, *a))
        .collect()
}
