//! `Robot.task_verdicts`: the task check's verdicts and the chosen postures' efforts
//! for a scene's nuts, without the reasons (the design sweep's query), as a frozen
//! `TaskVerdicts`.

use numpy::{PyArray1, PyArray2, PyArrayMethods};
use pyo3::prelude::*;
use pyo3::types::PyDict;

use nutarm_core::task;

use crate::errors::OrPy;
use crate::options::{self as opts, Keywords};
use crate::robot::Robot;
use crate::scene::Scene;

/// The verdict-only task check of a scene's nuts, in the scene's order.
#[pyclass(frozen, module = "nutarm", name = "TaskVerdicts")]
pub struct TaskVerdicts {
    /// Per nut, the chosen posture's efforts; None where infeasible.
    found: Vec<Option<Vec<f64>>>,
    dof: usize,
}

#[pymethods]
impl TaskVerdicts {
    /// (N,) whether each nut is feasible.
    #[getter]
    fn feasible<'py>(&self, py: Python<'py>) -> Bound<'py, PyArray1<bool>> {
        PyArray1::from_iter(py, self.found.iter().map(Option::is_some))
    }

    /// (N, dof) the best posture's efforts (N·m, or N for a slide), NaN rows where
    /// infeasible.
    #[getter]
    fn efforts<'py>(&self, py: Python<'py>) -> PyResult<Bound<'py, PyArray2<f64>>> {
        let nan = vec![f64::NAN; self.dof];
        let flat = self.found.iter().flat_map(|e| e.as_ref().unwrap_or(&nan));
        PyArray1::from_iter(py, flat.copied()).reshape([self.found.len(), self.dof])
    }

    fn __repr__(&self) -> String {
        let feasible = self.found.iter().filter(|e| e.is_some()).count();
        format!(
            "TaskVerdicts({feasible} of {} nuts feasible)",
            self.found.len()
        )
    }
}

#[pymethods]
impl Robot {
    /// The scene's nuts' verdicts and efforts with `check_tasks`' options (keywords or
    /// `options=TaskOptions`): the same verdicts, the best posture's efforts.
    #[pyo3(signature = (scene, **options))]
    fn task_verdicts(
        &self,
        py: Python<'_>,
        scene: &Scene,
        options: Option<&Bound<'_, PyDict>>,
    ) -> PyResult<TaskVerdicts> {
        let opts = opts::task(
            self,
            &Keywords::new("task_verdicts", options, &[opts::TASK])?,
        )?;
        let (g, nuts) = (self.collision_geometry()?, scene.scene.nuts());
        let found = py
            .detach(|| task::feasibility_batch(&self.model, g, &scene.scene, nuts, &opts))
            .or_py()?;
        let dof = self.model.dof();
        Ok(TaskVerdicts { found, dof })
    }
}
