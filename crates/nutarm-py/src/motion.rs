//! Motion planning on `Robot`: the core's RRT-Connect with the GIL released; the path
//! goes to `nutarm.motion.Plan`, which times it (the timing layer is Python's: toppra).

use numpy::PyArray2;
use pyo3::prelude::*;

use nutarm_core::collision::CollisionOptions;
use nutarm_core::motion::{self, PlanOptions};

use crate::robot::Robot;
use crate::scene::Scene;

/// (path (K, dof), iterations, tree nodes, motion-bound weights, (search s, shortcut s)).
type RawPlan<'py> = (
    Bound<'py, PyArray2<f64>>,
    usize,
    usize,
    Vec<f64>,
    (f64, f64),
);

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
        ..PlanOptions::default()
    }
}

#[pymethods]
impl Robot {
    /// The raw planner: (path (K, dof), iterations, tree nodes, motion-bound weights,
    /// (search seconds, shortcut seconds)).
    /// `Robot.plan` (in nutarm.motion) wraps it into a `Plan`.
    #[pyo3(signature = (scene, start, goal, seed = 0, resolution = 0.002, step = 1.5,
        max_iterations = 20000, max_time = 10.0, shortcut_rounds = 100,
        self_collision = true, check_base = false, single_joint_samples = true,
        dynamic_domain = None, keep_blocked_part = true))]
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
        single_joint_samples: bool,
        dynamic_domain: Option<f64>,
        keep_blocked_part: bool,
    ) -> PyResult<RawPlan<'py>> {
        let mut options = plan_options(
            seed,
            resolution,
            step,
            max_iterations,
            max_time,
            shortcut_rounds,
            self_collision,
            check_base,
        );
        options.single_joint_samples = single_joint_samples;
        options.dynamic_domain = dynamic_domain;
        options.keep_blocked_part = keep_blocked_part;
        let g = self.collision_geometry()?;
        let (m, s) = (&*self.model, &*scene.scene);
        let planned = py
            .detach(|| motion::plan(m, g, s, &start, &goal, &options))
            .map_err(crate::errors::plan_to_py)?;
        let path = PyArray2::from_vec2(py, &planned.path)?;
        let seconds = (planned.search_seconds, planned.shortcut_seconds);
        Ok((
            path,
            planned.iterations,
            planned.nodes,
            planned.bound,
            seconds,
        ))
    }
}
