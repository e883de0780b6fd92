//! `Robot._plan_task`: the core's nut-task motion (free, approach, dwell, retract) with
//! the GIL released; `nutarm.motion.plan_task` wraps it into a `Plan` and times it.

use numpy::PyArray2;
use pyo3::prelude::*;

use nutarm_core::motion;

use crate::motion::plan_options;
use crate::robot::Robot;
use crate::scene::Scene;
use crate::task::{nut_arg, task_options, TaskResult};

/// (path (K, dof), segments (name, start, stop), iterations, tree nodes, motion-bound
/// weights, the dwell's wrench (m, f) in the world frame, the task's answer).
type RawTaskPlan<'py> = (
    Bound<'py, PyArray2<f64>>,
    Vec<(&'static str, usize, usize)>,
    usize,
    usize,
    Vec<f64>,
    [f64; 6],
    TaskResult,
);

#[pymethods]
impl Robot {
    /// The raw task planner; `Robot.plan_task` (in nutarm.motion) wraps it into a `Plan`.
    #[pyo3(signature = (scene, nut, start, seed = 0, resolution = 0.002, step = 1.5,
        max_iterations = 20000, max_time = 10.0, shortcut_rounds = 100,
        self_collision = true, check_base = false, gravity = None, task_resolution = 1e-3))]
    #[allow(clippy::too_many_arguments)]
    fn _plan_task<'py>(
        &self,
        py: Python<'py>,
        scene: &Scene,
        nut: &Bound<'_, PyAny>,
        start: Vec<f64>,
        seed: u64,
        resolution: f64,
        step: f64,
        max_iterations: usize,
        max_time: f64,
        shortcut_rounds: usize,
        self_collision: bool,
        check_base: bool,
        gravity: Option<&Bound<'_, PyAny>>,
        task_resolution: f64,
    ) -> PyResult<RawTaskPlan<'py>> {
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
        let task = task_options(
            self,
            None,
            gravity,
            task_resolution,
            self_collision,
            check_base,
            8,
            "auto",
        )?;
        let (nut, g) = (nut_arg(scene, nut)?, self.collision_geometry()?);
        let (m, s) = (&*self.model, &*scene.scene);
        let planned = py
            .detach(|| motion::plan_task(m, g, s, &nut, &start, &options, &task))
            .map_err(crate::errors::plan_to_py)?;
        let segments = planned
            .segments
            .iter()
            .map(|x| (x.name, x.start, x.stop))
            .collect();
        Ok((
            PyArray2::from_vec2(py, &planned.path)?,
            segments,
            planned.iterations,
            planned.nodes,
            planned.bound,
            planned.wrench,
            TaskResult::build(py, &planned.task)?,
        ))
    }
}
