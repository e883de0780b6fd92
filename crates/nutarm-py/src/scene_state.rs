//! Pickling: a scene goes to other processes as its obstacles (dicts, as `obstacles`
//! gives them), its nuts (plain tuples) and its base pose, read back exactly. (Its
//! `[[job]]` tables stay behind: planning a job is given its nuts and passes.)

use std::sync::Arc;

use pyo3::prelude::*;
use pyo3::types::{PyDict, PyTuple};

use nutarm_core::lie::{Se3, Vec3};
use nutarm_core::scene::{self as core, Obstacle};

use crate::errors::OrPy;
use crate::scene::Scene;
use crate::shapes::shape_from_state;

#[pymethods]
impl Scene {
    /// Pickling: the obstacles and nuts as plain data.
    fn __reduce__<'py>(slf: &Bound<'py, Self>) -> PyResult<Bound<'py, PyTuple>> {
        let py = slf.py();
        let me = slf.borrow();
        let obstacles: Vec<Bound<'py, PyDict>> = me.obstacles(py)?;
        let nuts: Vec<_> = me
            .scene
            .nuts()
            .iter()
            .map(|n| {
                (
                    n.name.clone(),
                    n.position,
                    n.axis,
                    [
                        n.torque,
                        n.push,
                        n.tolerance,
                        n.standoff,
                        n.seat,
                        n.breakaway,
                    ],
                )
            })
            .collect();
        let base = me.scene.base().map(|b| b.to_matrix());
        let rebuild = slf.get_type().getattr("_from_state")?;
        PyTuple::new(
            py,
            [
                rebuild,
                PyTuple::new(
                    py,
                    [
                        obstacles.into_pyobject(py)?.into_any(),
                        nuts.into_pyobject(py)?.into_any(),
                        base.into_pyobject(py)?.into_any(),
                    ],
                )?
                .into_any(),
            ],
        )
    }

    #[staticmethod]
    #[allow(clippy::type_complexity)]
    fn _from_state(
        obstacles: Vec<Bound<'_, PyDict>>,
        nuts: Vec<(String, Vec3, Vec3, [f64; 6])>,
        base: Option<[[f64; 4]; 4]>,
    ) -> PyResult<Scene> {
        let mut list = Vec::with_capacity(obstacles.len());
        for d in &obstacles {
            let name: String = d
                .get_item("name")?
                .map(|n| n.extract())
                .transpose()?
                .unwrap_or_default();
            let pose: [[f64; 4]; 4] = d
                .get_item("pose")?
                .map(|p| p.extract())
                .transpose()?
                .unwrap_or_default();
            let flat: Vec<f64> = pose.iter().flatten().copied().collect();
            list.push(Obstacle {
                name,
                shape: shape_from_state(d)?,
                pose: Se3::from_matrix_slice(&flat),
            });
        }
        let nuts = nuts
            .into_iter()
            .map(
                |(name, p, a, [torque, push, tolerance, standoff, seat, breakaway])| core::Nut {
                    torque,
                    push,
                    tolerance,
                    standoff,
                    seat,
                    breakaway,
                    ..core::Nut::new(&name, p, a)
                },
            )
            .collect();
        let base = base.map(|m| Se3::from_matrix_slice(&m.concat()));
        let scene = core::Scene::new(list, nuts)
            .or_py()?
            .with_base(base)
            .or_py()?;
        Ok(Scene {
            scene: Arc::new(scene),
        })
    }
}
