//! Motion planning on `Robot`: the core's RRT-Connect with the GIL released; the path
//! goes to `nutarm.motion.Plan`, which times it (the timing layer is Python's: toppra).

use pyo3::prelude::*;
use pyo3::types::PyDict;

use nutarm_core::motion;

use crate::options::{self as opts, Keywords};
use crate::plan_types::PlannedPy;
use crate::robot::Robot;
use crate::scene::Scene;

#[pymethods]
impl Robot {
    /// The raw planner's `Planned`; `Robot.plan` (in nutarm.motion) times it as a `Plan`.
    #[pyo3(signature = (scene, start, goal, **options))]
    fn _plan_path(
        &self,
        py: Python<'_>,
        scene: &Scene,
        start: Vec<f64>,
        goal: Vec<f64>,
        options: Option<&Bound<'_, PyDict>>,
    ) -> PyResult<PlannedPy> {
        let options = opts::plan(&Keywords::new("_plan_path", options, &[opts::PLAN])?)?;
        let (g, m, s) = (self.collision_geometry()?, &*self.model, &*scene.scene);
        let planned = py
            .detach(|| motion::plan(m, g, s, &start, &goal, &options))
            .map_err(crate::errors::plan_to_py)?;
        Ok(PlannedPy { planned, options })
    }
}
