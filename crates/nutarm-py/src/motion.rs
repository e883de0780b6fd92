//! Motion planning on `Robot`: the core's RRT-Connect with the GIL released; the path
//! goes to `nutarm.motion.Plan`, which times it (the timing layer is Python's: toppra).

use numpy::PyArray2;
use pyo3::prelude::*;

use nutarm_core::collision::CollisionOptions;
use nutarm_core::motion::{self, PlanOptions};

use crate::robot::Robot;
use crate::scene::Scene;

/// (path (K, dof), iterations, tree nodes, motion-bound weights).
type RawPlan<'py> = (Bound<'py, PyArray2<f64>>, usize, usize, Vec<f64>);

/// The planner's options from the keyword arguments that `_plan_path` and
/// `_plan_task` share.
#[allow(clippy::too_many_arguments)]
pub(crate) fn plan_options(
    seed: u64,
    resolution: f64,
    step: f64,
    max_iterations: usize,
    max_time: f64,
    shortcut_rounds: usize,
    self_collision: bool,
    check_base: bool,
) -> PlanOptions {
    PlanOptions {
        seed,
        resolution,
        step,
        max_iterations,
        max_time,
        shortcut_rounds,
        collision: CollisionOptions {
            self_collision,
            check_base,
        },
    }
}

#[pymethods]
impl Robot {
    /// The raw planner: (path (K, dof), iterations, tree nodes, motion-bound weights).
    /// `Robot.plan` (in nutarm.motion) wraps it into a `Plan`.
    #[pyo3(signature = (scene, start, goal, seed = 0, resolution = 0.002, step = 1.5,
        max_iterations = 20000, max_time = 10.0, shortcut_rounds = 100,
        self_collision = true, check_base = false))]
    #[allow(clippy::too_many_arguments)]
    fn _plan_path<'py>(
        &self,
        py: Python<'py>,
        scene: &Scene,
        start: Vec<f64>,
        goal: Vec<f64>,
        seed: u64,
        resolution: f64,
        step: f64,
        max_iterations: usize,
        max_time: f64,
        shortcut_rounds: usize,
        self_collision: bool,
        check_base: bool,
    ) -> PyResult<RawPlan<'py>> {
        let options = plan_options(
            seed,
            resolution,
            step,
            max_iterations,
            max_time,
            shortcut_rounds,
            self_collision,
            check_base,
        );
        let g = self.collision_geometry()?;
        let (m, s) = (&*self.model, &*scene.scene);
        let planned = py
            .detach(|| motion::plan(m, g, s, &start, &goal, &options))
            .map_err(crate::errors::plan_to_py)?;
        let path = PyArray2::from_vec2(py, &planned.path)?;
        Ok((path, planned.iterations, planned.nodes, planned.bound))
    }
}
