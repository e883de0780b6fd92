//! The tool axis, a model property: the direction, in the tool frame, along which the
//! tool points into the work. Task checks and axis IK use it unless told otherwise.

use pyo3::prelude::*;

use crate::convert::new_array;
use crate::errors::OrPy;
use crate::robot::Robot;

#[pymethods]
impl Robot {
    /// (3,) unit vector in the tool frame: +x for the nut arm's family (its socket
    /// points along the forearm), +z for other chains unless built with another.
    #[getter]
    fn tool_axis<'py>(&self, py: Python<'py>) -> PyResult<Bound<'py, numpy::PyArrayDyn<f64>>> {
        new_array(py, &[3], |out| {
            out.copy_from_slice(&self.model.tool_axis());
            Ok(())
        })
    }

    /// The same robot with another tool axis (normalised; zero raises `ModelError`).
    fn with_tool_axis(&self, axis: [f64; 3]) -> PyResult<Robot> {
        let model = (*self.model).clone().with_tool_axis(axis).or_py()?;
        Ok(self.derived(model, &format!("with_tool_axis({axis:?})")))
    }
}
