//! The chain as the core holds it, for writers of other formats (MJCF): each joint's
//! placement and axis, the tool transform, each link's bodies merged into one, and the
//! named link frames. Read-only views; the numbers are the model's own.

use numpy::PyArrayDyn;
use pyo3::prelude::*;

use crate::convert::new_array;
use crate::description_types::{InertiaPy, LinkFramePy};
use crate::robot::Robot;

#[pymethods]
impl Robot {
    /// (dof, 4, 4): joint i's frame in link i's frame (link 0 is the base) at q = 0.
    #[getter]
    fn joint_placements<'py>(&self, py: Python<'py>) -> PyResult<Bound<'py, PyArrayDyn<f64>>> {
        let joints = self.model.joints();
        new_array(py, &[joints.len(), 4, 4], |out| {
            for (o, j) in out.chunks_exact_mut(16).zip(joints) {
                j.placement.write_matrix(o);
            }
            Ok(())
        })
    }

    /// (dof, 3): each joint's unit axis in its own frame, through its origin.
    #[getter]
    fn joint_axes<'py>(&self, py: Python<'py>) -> PyResult<Bound<'py, PyArrayDyn<f64>>> {
        let joints = self.model.joints();
        new_array(py, &[joints.len(), 3], |out| {
            for (o, j) in out.chunks_exact_mut(3).zip(joints) {
                o.copy_from_slice(&j.axis);
            }
            Ok(())
        })
    }

    /// (4, 4): the tool frame in the last link's frame.
    #[getter]
    fn tool_transform<'py>(&self, py: Python<'py>) -> PyResult<Bound<'py, PyArrayDyn<f64>>> {
        new_array(py, &[4, 4], |out| {
            self.model.tool().write_matrix(out);
            Ok(())
        })
    }

    /// Per link 0 (the base) … dof: its bodies merged, or None where it carries none.
    #[getter]
    fn link_inertias(&self) -> Vec<Option<InertiaPy>> {
        (0..=self.model.dof())
            .map(|k| self.model.link_inertia(k).map(InertiaPy))
            .collect()
    }

    /// Every named frame (`LinkFrame`: name, link index, 4×4 offset in that link's frame).
    #[getter]
    fn link_frames(&self) -> Vec<LinkFramePy> {
        self.model
            .frames()
            .iter()
            .cloned()
            .map(LinkFramePy)
            .collect()
    }
}
