//! `Robot._plan_task`: the core's nut-task motion (free, approach, dwell, retract) with
//! the GIL released; `nutarm.motion.plan_task` wraps it into a `Plan` and times it.

use pyo3::prelude::*;
use pyo3::types::PyDict;

use nutarm_core::motion;

use crate::options::{self as opts, Keywords};
use crate::plan_types::PlannedTask;
use crate::robot::Robot;
use crate::scene::nut_arg;
use crate::scene::Scene;

#[pymethods]
impl Robot {
    /// The raw task planner's `PlannedTask`; `Robot.plan_task` (in nutarm.motion) times
    /// it as a `Plan`.
    #[pyo3(signature = (scene, nut, start, **options))]
    fn _plan_task(
        &self,
        py: Python<'_>,
        scene: &Scene,
        nut: &Bound<'_, PyAny>,
        start: Vec<f64>,
        options: Option<&Bound<'_, PyDict>>,
    ) -> PyResult<PlannedTask> {
        let kw = Keywords::new("_plan_task", options, &[opts::PLAN, opts::PLAN_TASK])?;
        let options = opts::plan(&kw)?;
        let task = opts::plan_task(self, &kw, &options)?;
        let (nut, g) = (nut_arg(scene, nut)?, self.collision_geometry()?);
        let (m, s) = (&*self.model, &*scene.scene);
        let plan = py
            .detach(|| motion::plan_task(m, g, s, &nut, &start, &options, &task))
            .map_err(crate::errors::plan_to_py)?;
        Ok(PlannedTask { plan, options })
    }
}
