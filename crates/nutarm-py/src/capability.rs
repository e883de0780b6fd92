//! Capability maps on `Robot`: `robot.capability_map(...)` and `CapabilityMap.lookup`.

use std::sync::Arc;

use numpy::{PyArray1, PyArrayDyn};
use pyo3::prelude::*;
use pyo3::types::PyDict;

use nutarm_core::algo::capability as core;

use crate::convert::{leading_shape, new_array, read};
use crate::errors::{to_py, OrPy};
use crate::options::{self as opts, Keywords};
use crate::robot::Robot;

/// The reachability index over the vertical half-plane at yaw 0 (see the core's note):
/// `r` (m, ≥ 0) and `z` (m) cell centres, `index` (len(z), len(r)), `directions`
/// (D, 3) and `capable` (len(z), len(r), D).
#[pyclass(module = "nutarm._core", frozen)]
pub struct CapabilityMap {
    map: Arc<core::CapabilityMap>,
}

fn array<'py>(
    py: Python<'py>,
    shape: &[usize],
    v: &[f64],
) -> PyResult<Bound<'py, PyArrayDyn<f64>>> {
    new_array(py, shape, |o| {
        o.copy_from_slice(v);
        Ok(())
    })
}

/// Reads (3,) or (N, 3) rows; the flag says whether one row was given.
fn rows3(obj: &Bound<'_, PyAny>, what: &str) -> PyResult<(Vec<[f64; 3]>, bool)> {
    let v = read(obj, what)?;
    let shape = v.shape();
    let lead = leading_shape(&shape, 3, what, "give (3,) or (N, 3)")?;
    if lead.len() > 1 {
        return Err(to_py(nutarm_core::Error::ArrayShape {
            what: what.into(),
            got: shape,
            needs: ": give (3,) or (N, 3)".into(),
        }));
    }
    let rows = v
        .as_slice()
        .chunks_exact(3)
        .map(|c| [c[0], c[1], c[2]])
        .collect();
    Ok((rows, lead.is_empty()))
}

#[pymethods]
impl CapabilityMap {
    #[getter]
    fn r<'py>(&self, py: Python<'py>) -> PyResult<Bound<'py, PyArrayDyn<f64>>> {
        array(py, &[self.map.r.len()], &self.map.r)
    }

    #[getter]
    fn z<'py>(&self, py: Python<'py>) -> PyResult<Bound<'py, PyArrayDyn<f64>>> {
        array(py, &[self.map.z.len()], &self.map.z)
    }

    #[getter]
    fn index<'py>(&self, py: Python<'py>) -> PyResult<Bound<'py, PyArrayDyn<f64>>> {
        array(py, &[self.map.z.len(), self.map.r.len()], &self.map.index)
    }

    #[getter]
    fn directions<'py>(&self, py: Python<'py>) -> PyResult<Bound<'py, PyArrayDyn<f64>>> {
        let flat: Vec<f64> = self.map.directions.iter().flatten().copied().collect();
        array(py, &[self.map.directions.len(), 3], &flat)
    }

    #[getter]
    fn capable<'py>(&self, py: Python<'py>) -> PyResult<Bound<'py, PyAny>> {
        let flat: Vec<f64> = self
            .map
            .capable
            .iter()
            .map(|&b| f64::from(u8::from(b)))
            .collect();
        let shape = [
            self.map.z.len(),
            self.map.r.len(),
            self.map.directions.len(),
        ];
        array(py, &shape, &flat)?.call_method1("astype", ("bool",))
    }

    #[getter]
    fn resolution(&self) -> f64 {
        self.map.options.resolution
    }

    #[getter]
    fn tolerance(&self) -> f64 {
        self.map.options.tolerance
    }

    /// Whether the socket can take the bolt direction `axis` at `position`, by the map
    /// (its cell and nearest sampled direction): a bool for (3,), a bool array for (N, 3).
    fn lookup<'py>(
        &self,
        py: Python<'py>,
        position: &Bound<'py, PyAny>,
        axis: &Bound<'py, PyAny>,
    ) -> PyResult<Bound<'py, PyAny>> {
        let ((p, one), (a, _)) = (rows3(position, "position")?, rows3(axis, "axis")?);
        let map = Arc::clone(&self.map);
        let out = py.detach(|| map.lookup_batch(&p, &a)).or_py()?;
        if one {
            return Ok(pyo3::types::PyBool::new(py, out[0]).to_owned().into_any());
        }
        Ok(PyArray1::<bool>::from_vec(py, out).into_any())
    }
}

#[pymethods]
impl Robot {
    /// The capability map (reachability index) of a nut-arm-family robot whose base
    /// yaw turns a full circle: `resolution` (m), `directions` sampled on the sphere,
    /// `tolerance` (rad) between the tool axis and −axis; each the core's
    /// `CapabilityOptions` default unless given.
    #[pyo3(signature = (**options))]
    fn capability_map(
        &self,
        py: Python<'_>,
        options: Option<&Bound<'_, PyDict>>,
    ) -> PyResult<CapabilityMap> {
        let kw = Keywords::new("capability_map", options, &[opts::CAPABILITY])?;
        let (options, model) = (opts::capability(&kw)?, Arc::clone(&self.model));
        let map = py
            .detach(|| core::capability_map(&model, &options))
            .or_py()?;
        Ok(CapabilityMap { map: Arc::new(map) })
    }
}
