//! The result classes of inverse kinematics, as Python sees them.

use numpy::{PyArray1, PyArrayDyn};
use pyo3::prelude::*;
use pyo3::types::PyDict;

use nutarm_core::algo::ik;
use nutarm_core::algo::ik::rrpr::batch::{RowSolution, RowStatus};
use nutarm_core::algo::ik::rrpr::seed_descent::GradientResult;

use crate::convert::new_array;

/// The outcome of one IK solve. `converged` is true only if the forward kinematics of
/// `q` meets both tolerances; `reason` says in words why the solver stopped.
#[pyclass(frozen, module = "nutarm", name = "IkResult")]
pub struct IkResult {
    pub(super) outcome: Outcome,
    #[pyo3(get)]
    pub(super) converged: bool,
    /// ‖p(q) − p*‖ in m.
    #[pyo3(get)]
    pub(super) position_error: f64,
    /// Angle (rad) to the target orientation (pose) or tool axis (axis); 0 for position.
    #[pyo3(get)]
    pub(super) orientation_error: f64,
    #[pyo3(get)]
    pub(super) iterations: usize,
    #[pyo3(get)]
    pub(super) restarts: usize,
    /// "converged", "iteration limit", "stalled", or for `ik_gradient` "threshold",
    /// "iteration limit", "diverged".
    #[pyo3(get)]
    pub(super) stop: &'static str,
    #[pyo3(get)]
    pub(super) method: &'static str,
    /// The gradient method's ‖x(θ_k) − X‖ per iteration (planar, m); None for LM.
    #[pyo3(get)]
    pub(super) history: Option<Vec<f64>>,
    /// The gradient method's q_k for k = 0..=iterations, with record_q_history=True.
    pub(super) q_history: Option<Vec<[f64; 4]>>,
}

impl IkResult {
    pub(super) fn from_lm(r: ik::IkResult) -> IkResult {
        IkResult {
            converged: r.converged,
            position_error: r.position_error,
            orientation_error: r.orientation_error,
            iterations: r.iterations,
            restarts: r.restarts,
            stop: r.stop.name(),
            method: "lm",
            history: None,
            q_history: None,
            outcome: Outcome::Lm(r),
        }
    }

    pub(super) fn from_gradient(r: GradientResult, names: &[&str]) -> IkResult {
        let solutions = if r.converged {
            vec![r.q.to_vec()]
        } else {
            vec![]
        };
        IkResult {
            outcome: Outcome::Gradient {
                q: r.q.to_vec(),
                solutions,
                reason: r.describe(names),
            },
            converged: r.converged,
            position_error: r.position_error,
            orientation_error: 0.0,
            iterations: r.iterations,
            restarts: 0,
            stop: r.end().name(),
            method: "gradient",
            history: Some(r.history),
            q_history: r.options.record_q.then_some(r.q_history),
        }
    }
}

/// What a solve found, with its words. LM's are put into words only when asked:
/// formatting its numbers costs a tenth of a 4-joint solve.
pub(super) enum Outcome {
    Lm(ik::IkResult),
    Gradient {
        q: Vec<f64>,
        solutions: Vec<Vec<f64>>,
        reason: String,
    },
}

impl Outcome {
    fn q(&self) -> &[f64] {
        match self {
            Outcome::Lm(r) => &r.q,
            Outcome::Gradient { q, .. } => q,
        }
    }

    fn solutions(&self) -> &[Vec<f64>] {
        match self {
            Outcome::Lm(r) => &r.solutions,
            Outcome::Gradient { solutions, .. } => solutions,
        }
    }
}

#[pymethods]
impl IkResult {
    /// The joint values (rad, m for prismatic joints), always within the limits for LM.
    #[getter]
    fn q<'py>(&self, py: Python<'py>) -> Bound<'py, PyArray1<f64>> {
        PyArray1::from_slice(py, self.outcome.q())
    }

    /// Why the solver stopped, in words, with the errors against the tolerances.
    #[getter]
    fn reason(&self) -> String {
        match &self.outcome {
            Outcome::Lm(r) => r.to_string(),
            Outcome::Gradient { reason, .. } => reason.clone(),
        }
    }

    /// What `solutions` are: distinct ones, or samples of a continuous family.
    #[getter]
    fn solutions_summary(&self) -> String {
        match &self.outcome {
            Outcome::Lm(r) => r.solutions_summary(),
            Outcome::Gradient { .. } => "the descent gives one answer".into(),
        }
    }

    /// (iterations + 1, 4) joint values q_k of the gradient method, q_0 = (yaw, 0, 0, 0)
    /// first and `q` last; None unless asked with record_q_history=True.
    #[getter]
    fn q_history<'py>(&self, py: Python<'py>) -> PyResult<Option<Bound<'py, PyArrayDyn<f64>>>> {
        let Some(h) = &self.q_history else {
            return Ok(None);
        };
        new_array(py, &[h.len(), 4], |o| {
            o.copy_from_slice(h.as_flattened());
            Ok(())
        })
        .map(Some)
    }

    /// Every distinct converged solution found (with all_solutions=True, all restarts).
    #[getter]
    fn solutions<'py>(&self, py: Python<'py>) -> Vec<Bound<'py, PyArray1<f64>>> {
        self.outcome
            .solutions()
            .iter()
            .map(|s| PyArray1::from_slice(py, s))
            .collect()
    }

    fn __repr__(&self) -> String {
        format!(
            "IkResult(converged={}, position_error={:.3e}, orientation_error={:.3e}, iterations={}, \
             restarts={}, stop='{}', q={:?})",
            if self.converged { "True" } else { "False" },
            self.position_error,
            self.orientation_error,
            self.iterations,
            self.restarts,
            self.stop,
            self.outcome.q()
        )
    }
}

/// Numeric IK for many targets: arrays with one row per target.
#[pyclass(frozen, module = "nutarm", name = "IkBatchResult")]
pub struct IkBatchResult {
    pub(super) rows: usize,
    pub(super) dof: usize,
    pub(super) q: Vec<f64>,
    pub(super) converged: Vec<bool>,
    pub(super) position_error: Vec<f64>,
    pub(super) orientation_error: Vec<f64>,
    pub(super) iterations: Vec<f64>,
    #[pyo3(get)]
    pub(super) stop: Vec<&'static str>,
}

impl IkBatchResult {
    /// The numeric IK's answers, one per row, for a chain of `dof` joints.
    pub(super) fn from_lm(results: &[ik::IkResult], dof: usize) -> IkBatchResult {
        IkBatchResult {
            rows: results.len(),
            dof,
            q: results.iter().flat_map(|r| r.q.iter().copied()).collect(),
            converged: results.iter().map(|r| r.converged).collect(),
            position_error: results.iter().map(|r| r.position_error).collect(),
            orientation_error: results.iter().map(|r| r.orientation_error).collect(),
            iterations: results.iter().map(|r| r.iterations as f64).collect(),
            stop: results.iter().map(|r| r.stop.name()).collect(),
        }
    }
}

#[pymethods]
impl IkBatchResult {
    /// (N, dof) joint values.
    #[getter]
    fn q<'py>(&self, py: Python<'py>) -> PyResult<Bound<'py, PyArrayDyn<f64>>> {
        new_array(py, &[self.rows, self.dof], |o| {
            o.copy_from_slice(&self.q);
            Ok(())
        })
    }
    /// (N,) bool: FK of that row meets both tolerances.
    #[getter]
    fn converged<'py>(&self, py: Python<'py>) -> Bound<'py, PyArray1<bool>> {
        PyArray1::from_slice(py, &self.converged)
    }
    #[getter]
    fn position_error<'py>(&self, py: Python<'py>) -> Bound<'py, PyArray1<f64>> {
        PyArray1::from_slice(py, &self.position_error)
    }
    #[getter]
    fn orientation_error<'py>(&self, py: Python<'py>) -> Bound<'py, PyArray1<f64>> {
        PyArray1::from_slice(py, &self.orientation_error)
    }
    #[getter]
    fn iterations<'py>(&self, py: Python<'py>) -> Bound<'py, PyArray1<f64>> {
        PyArray1::from_slice(py, &self.iterations)
    }
    fn __len__(&self) -> usize {
        self.rows
    }
    fn __repr__(&self) -> String {
        let ok = self.converged.iter().filter(|c| **c).count();
        format!("IkBatchResult({} targets, {ok} converged)", self.rows)
    }
}

/// One closed-form solution and whether the joint limits allow it.
#[pyclass(frozen, module = "nutarm", name = "IkBranch")]
pub struct IkBranch {
    /// "front" (boom towards the target) or "back" (yaw + π, over the back).
    #[pyo3(get)]
    pub(super) branch: &'static str,
    pub(super) q: [f64; 4],
    #[pyo3(get)]
    pub(super) within_limits: bool,
    /// The name of the first joint outside its limits, or None.
    #[pyo3(get)]
    pub(super) blocked_by: Option<String>,
    /// The limit it breaks, in words, or None.
    #[pyo3(get)]
    pub(super) message: Option<String>,
}

#[pymethods]
impl IkBranch {
    #[getter]
    fn q<'py>(&self, py: Python<'py>) -> Bound<'py, PyArray1<f64>> {
        PyArray1::from_slice(py, &self.q)
    }
    fn __repr__(&self) -> String {
        match &self.message {
            None => format!("IkBranch('{}', q={:?}, within limits)", self.branch, self.q),
            Some(m) => format!("IkBranch('{}', q={:?}, {m})", self.branch, self.q),
        }
    }
}

/// Closed arcs (from, to) of tool pitch, rad.
type Arcs = Vec<(f64, f64)>;

/// The closed form's answer for a nut-arm-shaped chain.
#[pyclass(frozen, module = "nutarm", name = "ClosedFormIk")]
pub struct ClosedFormIk {
    /// "pitch" (position + tool pitch), "position" or "pose".
    #[pyo3(get)]
    pub(super) task: &'static str,
    pub(super) pick: Option<[f64; 4]>,
    /// Every solution: both branches for "pitch"; for "position" each branch at its
    /// own middle of its widest pitch arc; for "pose" the one solution.
    #[pyo3(get)]
    pub(super) branches: Vec<Py<IkBranch>>,
    /// For "position": allowed front-plane tool pitches (rad) per branch as
    /// {"front": [(from, to), ...], "back": [...]} with from ∈ [−π, π) and to ≥ from; None otherwise.
    pub(super) pitch_intervals: Option<Vec<(&'static str, Arcs)>>,
    /// True when the target is on the base axis and the yaw came from q_near (or 0).
    #[pyo3(get)]
    pub(super) yaw_free: bool,
    /// For "pose": angle (rad) between the reached and the target orientation.
    #[pyo3(get)]
    pub(super) orientation_error: f64,
    /// Why nothing within limits exists, with numbers; None if reachable.
    #[pyo3(get)]
    pub(super) reason: Option<String>,
}

#[pymethods]
impl ClosedFormIk {
    /// The chosen solution within limits (None if unreachable): for "pitch" the front
    /// branch if allowed, else the back; for "position" the family's pick; for "pose"
    /// the unique solution.
    #[getter]
    fn q<'py>(&self, py: Python<'py>) -> Option<Bound<'py, PyArray1<f64>>> {
        self.pick.map(|q| PyArray1::from_slice(py, &q))
    }
    #[getter]
    fn reachable(&self) -> bool {
        self.pick.is_some()
    }
    /// For "position": the allowed front-plane tool pitches (rad) per branch,
    /// {"front": [(from, to), ...], "back": [...]}, from ∈ [−π, π) and to ≥ from (a
    /// single point has from = to); None for the other tasks.
    #[getter]
    fn pitch_intervals<'py>(&self, py: Python<'py>) -> PyResult<Option<Bound<'py, PyDict>>> {
        let Some(arcs) = &self.pitch_intervals else {
            return Ok(None);
        };
        let d = PyDict::new(py);
        for (side, a) in arcs {
            d.set_item(side, a.clone())?;
        }
        Ok(Some(d))
    }
    fn __repr__(&self) -> String {
        match (&self.pick, &self.reason) {
            (Some(q), _) => format!(
                "ClosedFormIk(task='{}', q={q:?}, {} branches)",
                self.task,
                self.branches.len()
            ),
            (None, Some(r)) => format!("ClosedFormIk(task='{}', unreachable: {r})", self.task),
            (None, None) => format!("ClosedFormIk(task='{}')", self.task),
        }
    }
}

/// The closed form's batch answer: q (N, 4) with NaN rows where unreachable.
#[pyclass(frozen, module = "nutarm", name = "ClosedFormBatch")]
pub struct ClosedFormBatch {
    pub(super) rows: Vec<RowSolution>,
    /// A batch of poses (orientation errors) rather than positions.
    pub(super) pose: bool,
}

#[pymethods]
impl ClosedFormBatch {
    /// (N, 4) joint values; rows that are unreachable are NaN (see `reachable`).
    #[getter]
    fn q<'py>(&self, py: Python<'py>) -> PyResult<Bound<'py, PyArrayDyn<f64>>> {
        new_array(py, &[self.rows.len(), 4], |o| {
            for (o, r) in o.chunks_exact_mut(4).zip(&self.rows) {
                o.copy_from_slice(&r.q);
            }
            Ok(())
        })
    }
    #[getter]
    fn reachable<'py>(&self, py: Python<'py>) -> Bound<'py, PyArray1<bool>> {
        let r: Vec<bool> = self
            .rows
            .iter()
            .map(|r| r.status == RowStatus::Solved)
            .collect();
        PyArray1::from_vec(py, r)
    }
    /// Per row: "solved", "beyond outer reach", "inside inner reach" or "blocked by a joint limit".
    #[getter]
    fn status(&self) -> Vec<String> {
        self.rows.iter().map(|r| r.status.to_string()).collect()
    }
    /// (N,) angles (rad) to the target orientations, for pose batches; None for positions.
    #[getter]
    fn orientation_error<'py>(&self, py: Python<'py>) -> Option<Bound<'py, PyArray1<f64>>> {
        self.pose.then(|| {
            let e: Vec<f64> = self.rows.iter().map(|r| r.orientation_error).collect();
            PyArray1::from_vec(py, e)
        })
    }
    fn __len__(&self) -> usize {
        self.rows.len()
    }
    fn __repr__(&self) -> String {
        let solved = self
            .rows
            .iter()
            .filter(|r| r.status == RowStatus::Solved)
            .count();
        format!(
            "ClosedFormBatch({} {}, {solved} solved)",
            self.rows.len(),
            if self.pose { "poses" } else { "positions" }
        )
    }
}
