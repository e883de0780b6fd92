//! `Robot.seat_collision` and `Robot.seat_probe`: the task check's collision verdict
//! at one posture, for the viewer (a socket resting on its nut within the seat is no
//! collision there). A drag makes one `SeatProbe` and calls it per frame, so the core
//! rebuilds nothing and allocates nothing per call.

use std::sync::{Arc, Mutex};

use pyo3::prelude::*;
use pyo3::types::PyDict;

use nutarm_core::geometry::RobotGeometry;
use nutarm_core::scene::Scene as CoreScene;
use nutarm_core::task::{self, TaskOptions};
use nutarm_core::Model;

use crate::errors::OrPy;
use crate::robot::Robot;
use crate::scene::nut_arg;
use crate::scene::Scene;

/// The seat verdict for one robot, scene and nut, made once and called per posture.
#[pyclass(module = "nutarm._core")]
pub struct SeatProbe {
    model: Arc<Model>,
    geometry: Arc<RobotGeometry>,
    scene: Arc<CoreScene>,
    /// Locked per call (a pyclass is shared across threads; its scratch is not).
    probe: Mutex<task::SeatProbe>,
}

#[pymethods]
impl Robot {
    /// A `SeatProbe` for `nut` (a `Nut` or the name of one of the scene's) in `scene`.
    #[pyo3(signature = (scene, nut, *, tool_axis = None))]
    fn seat_probe(
        &self,
        scene: &Scene,
        nut: &Bound<'_, PyAny>,
        tool_axis: Option<[f64; 3]>,
    ) -> PyResult<SeatProbe> {
        let defaults = TaskOptions::for_model(&self.model);
        let opts = TaskOptions {
            tool_axis: tool_axis.unwrap_or(defaults.tool_axis),
            ..defaults
        };
        let (nut, g) = (nut_arg(scene, nut)?, self.collision_geometry()?);
        let probe = task::SeatProbe::new(&self.model, g, &scene.scene, &nut, &opts).or_py()?;
        Ok(SeatProbe {
            model: Arc::clone(&self.model),
            geometry: Arc::clone(self.geometry.as_ref().expect("checked above")),
            scene: Arc::clone(&scene.scene),
            probe: Mutex::new(probe),
        })
    }

    /// What `check_task` calls a collision at `q` with the socket on `nut`: see
    /// `SeatProbe.__call__` (this makes one for the call).
    #[pyo3(signature = (q, scene, nut, *, tool_axis = None))]
    fn seat_collision<'py>(
        &self,
        py: Python<'py>,
        q: Vec<f64>,
        scene: &Scene,
        nut: &Bound<'py, PyAny>,
        tool_axis: Option<[f64; 3]>,
    ) -> PyResult<Option<Bound<'py, PyDict>>> {
        self.seat_probe(scene, nut, tool_axis)?.__call__(py, q)
    }
}

#[pymethods]
impl SeatProbe {
    /// None when the robot touches nothing at `q`, or only where the socket seats
    /// (within the nut's `seat`); else a dict with the robot `part` (shape name) and
    /// its `link`, the `other` it hits, the `depth` (m) and the `reason` sentence.
    fn __call__<'py>(
        &mut self,
        py: Python<'py>,
        q: Vec<f64>,
    ) -> PyResult<Option<Bound<'py, PyDict>>> {
        let (m, g, s) = (&*self.model, &*self.geometry, &*self.scene);
        let mut probe = self.probe.lock().unwrap_or_else(|e| e.into_inner());
        let p = &mut *probe;
        let Some(hit) = py.detach(|| p.hit(m, g, s, &q)).or_py()? else {
            return Ok(None);
        };
        let failure = probe.failure(m, g, s, &hit);
        let task::Failure::Collision { part, other, depth } = &failure else {
            unreachable!("a seat hit is a collision")
        };
        let link = &g.link_names()[probe.shape(g, &hit).link];
        let d = PyDict::new(py);
        d.set_item("part", part)?;
        d.set_item("link", link)?;
        d.set_item("other", other)?;
        d.set_item("depth", depth)?;
        d.set_item("reason", failure.to_string())?;
        Ok(Some(d))
    }
}
