//! `Robot.seat_collision`: the task check's collision verdict at one posture, for the
//! viewer (a socket resting on its nut within the seat is no collision there).

use pyo3::prelude::*;
use pyo3::types::PyDict;

use nutarm_core::task::{self, Failure, TaskOptions};

use crate::errors::OrPy;
use crate::robot::Robot;
use crate::scene::Scene;
use crate::task::nut_arg;

#[pymethods]
impl Robot {
    /// What `check_task` calls a collision at `q` with the socket on `nut` (a `Nut` or
    /// the name of one of the scene's): None when the robot touches nothing, or only
    /// where the socket seats (within the nut's `seat`); else a dict with the robot
    /// `part` (shape name) and its `link`, the `other` it hits, the `depth` (m) and the
    /// `reason` sentence.
    #[pyo3(signature = (q, scene, nut, *, tool_axis = None))]
    fn seat_collision<'py>(
        &self,
        py: Python<'py>,
        q: Vec<f64>,
        scene: &Scene,
        nut: &Bound<'py, PyAny>,
        tool_axis: Option<[f64; 3]>,
    ) -> PyResult<Option<Bound<'py, PyDict>>> {
        let defaults = TaskOptions::for_model(&self.model);
        let opts = TaskOptions {
            tool_axis: tool_axis.unwrap_or(defaults.tool_axis),
            ..defaults
        };
        let (nut, g) = (nut_arg(scene, nut)?, self.collision_geometry()?);
        let hit = py
            .detach(|| task::seat_collision(&self.model, g, &scene.scene, &nut, &q, &opts))
            .or_py()?;
        let Some(failure @ Failure::Collision { part, other, depth }) = &hit else {
            return Ok(None);
        };
        let link = g
            .shapes()
            .iter()
            .find(|s| &s.name == part)
            .map(|s| g.link_names()[s.link].clone());
        let d = PyDict::new(py);
        d.set_item("part", part)?;
        d.set_item("link", link)?;
        d.set_item("other", other)?;
        d.set_item("depth", depth)?;
        d.set_item("reason", failure.to_string())?;
        Ok(Some(d))
    }
}
