//! The job's planning for `nutarm.job`: the transfer paths between seats and the
//! chained plan, with the GIL released (the orders of a pass are `job_pattern.rs`).
//! `Scene.jobs` reads the file's `[[job]]` tables.

use numpy::PyArray2;
use pyo3::prelude::*;
use pyo3::types::PyDict;

use nutarm_core::job::{self, Tightening};
use nutarm_core::motion::PlanOptions;
use nutarm_core::scene::Nut;
use nutarm_core::task::TaskOptions;

use crate::options::{self as opts, Keywords};
use crate::plan_types::PlannedJob;
use crate::robot::Robot;
use crate::scene::nut_arg;
use crate::scene::Scene;

/// The job's module-level pieces: its steps and the orders of a pass (`job_pattern.rs`).
pub fn register(m: &Bound<'_, PyModule>) -> PyResult<()> {
    m.add_class::<TighteningPy>()?;
    crate::job_pattern::register(m)
}

/// One tightening of a job (the core's `Tightening`): the nut (an index into the job's
/// nuts), the pass (from 0) and the fraction of the nut's torque and push.
#[pyclass(frozen, module = "nutarm", name = "Tightening")]
pub struct TighteningPy(Tightening);

#[pymethods]
impl TighteningPy {
    #[new]
    fn new(nut: usize, pass_index: usize, fraction: f64) -> TighteningPy {
        TighteningPy(Tightening {
            nut,
            pass: pass_index,
            fraction,
        })
    }
    #[getter]
    fn nut(&self) -> usize {
        self.0.nut
    }
    #[getter]
    fn pass_index(&self) -> usize {
        self.0.pass
    }
    #[getter]
    fn fraction(&self) -> f64 {
        self.0.fraction
    }
    fn __repr__(&self) -> String {
        let t = &self.0;
        format!(
            "Tightening(nut={}, pass_index={}, fraction={})",
            t.nut, t.pass, t.fraction
        )
    }
}

/// Transfer paths: `[i][j]` from place i (start, then each seat) to place j (each
/// seat, then park); None from a seat to itself.
type RawTransfers<'py> = Vec<Vec<Option<Bound<'py, PyArray2<f64>>>>>;

/// The core's view of a job on this robot and scene.
fn job_world<'a>(
    robot: &'a Robot,
    scene: &'a Scene,
    nuts: &'a [Nut],
    options: &'a PlanOptions,
    task: &'a TaskOptions,
) -> PyResult<job::JobWorld<'a>> {
    Ok(job::JobWorld {
        model: &robot.model,
        geometry: robot.collision_geometry()?,
        scene: &scene.scene,
        nuts,
        options,
        task,
    })
}

#[pymethods]
impl Robot {
    /// The raw job planner's `PlannedJob`; `nutarm.job.plan_job` times it as a `JobPlan`.
    #[pyo3(signature = (scene, nuts, steps, start, park, **options))]
    fn _plan_job(
        slf: &Bound<'_, Self>,
        scene: &Scene,
        nuts: Vec<Bound<'_, PyAny>>,
        steps: Vec<PyRef<'_, TighteningPy>>,
        start: Vec<f64>,
        park: Vec<f64>,
        options: Option<&Bound<'_, PyDict>>,
    ) -> PyResult<PlannedJob> {
        let (py, robot) = (slf.py(), slf.get());
        let kw = Keywords::new("_plan_job", options, &[opts::PLAN, opts::PLAN_TASK])?;
        let options = opts::plan(&kw)?;
        let task = opts::plan_task(robot, &kw, &options)?;
        let nuts = nuts
            .iter()
            .map(|n| nut_arg(scene, n))
            .collect::<PyResult<Vec<_>>>()?;
        let steps: Vec<Tightening> = steps.iter().map(|t| t.0).collect();
        let world = job_world(robot, scene, &nuts, &options, &task)?;
        let plan = py
            .detach(|| job::plan_job(&world, &steps, &start, &park))
            .map_err(crate::errors::plan_to_py)?;
        Ok(PlannedJob { plan, options })
    }

    /// The raw transfer paths of a job between its start, seats and park.
    #[pyo3(signature = (scene, nuts, start, park, **options))]
    fn _job_transfers<'py>(
        &self,
        py: Python<'py>,
        scene: &Scene,
        nuts: Vec<Bound<'_, PyAny>>,
        start: Vec<f64>,
        park: Vec<f64>,
        options: Option<&Bound<'_, PyDict>>,
    ) -> PyResult<RawTransfers<'py>> {
        let kw = Keywords::new("_job_transfers", options, &[opts::PLAN, opts::PLAN_TASK])?;
        let options = opts::plan(&kw)?;
        let task = opts::plan_task(self, &kw, &options)?;
        let nuts = nuts
            .iter()
            .map(|n| nut_arg(scene, n))
            .collect::<PyResult<Vec<_>>>()?;
        let world = job_world(self, scene, &nuts, &options, &task)?;
        let paths = py
            .detach(|| job::transfers(&world, &start, &park))
            .map_err(crate::errors::plan_to_py)?;
        paths
            .iter()
            .map(|row| {
                row.iter()
                    .map(|p| p.as_ref().map(|p| PyArray2::from_vec2(py, p)).transpose())
                    .collect::<Result<Vec<_>, _>>()
                    .map_err(PyErr::from)
            })
            .collect()
    }
}

#[pymethods]
impl Scene {
    /// The jobs written in the scene file (`[[job]]`): dicts of name, nuts (empty: every
    /// nut), pattern, passes (fractions of each nut's torque) and check_pass.
    #[getter]
    fn jobs<'py>(&self, py: Python<'py>) -> PyResult<Vec<Bound<'py, PyDict>>> {
        self.scene
            .jobs()
            .iter()
            .map(|j| {
                let d = PyDict::new(py);
                d.set_item("name", &j.name)?;
                d.set_item("nuts", &j.nuts)?;
                d.set_item("pattern", j.pattern.name())?;
                d.set_item("passes", &j.passes)?;
                d.set_item("check_pass", j.check_pass)?;
                Ok(d)
            })
            .collect()
    }
}
