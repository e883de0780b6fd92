//! Kinematics beyond the tool pose and Jacobian: a tool offset, and the manipulability
//! measures of the core's `algo::measures`, batched over q's leading axes.

use numpy::PyArrayDyn;
use pyo3::prelude::*;

use nutarm_core::algo::measures::{inverse_condition_batch, manipulability_batch, Rows6};
use nutarm_core::algo::Frame;

use crate::convert::read_pose;
use crate::errors::OrPy;
use crate::robot::Robot;

#[pymethods]
impl Robot {
    /// The names of the link frames that `fk(q, link=...)` and `jacobian(q, link=...)`
    /// take: a URDF's links, else link0 (the base) … linkN; and "tool".
    #[getter]
    fn link_names(&self) -> Vec<String> {
        self.model.frames().iter().map(|f| f.name.clone()).collect()
    }

    /// The same chain with its tool moved: the new tool frame is `tip_T_tool` (4×4) in
    /// the current tool frame (a gripper's fingertip, a socket's end).
    #[allow(non_snake_case)] // the Python keyword reads as the pose it is
    fn with_tool(&self, tip_T_tool: &Bound<'_, PyAny>) -> PyResult<Robot> {
        let t = read_pose(tip_T_tool, "tip_T_tool")?;
        let model = (*self.model).clone().with_tool(&t).or_py()?;
        Ok(self.derived(model, "with_tool(...)"))
    }

    /// Yoshikawa's manipulability, shape (...): the product of the singular values of
    /// the Jacobian in `frame` restricted to `rows` ("all", "angular" or "linear"),
    /// = √det(J Jᵀ) when the arm has at least as many joints as rows.
    #[pyo3(signature = (q, frame = "world", rows = "all", *, limits = "warn"))]
    fn manipulability<'py>(
        &self,
        q: &Bound<'py, PyAny>,
        frame: &str,
        rows: &str,
        limits: &str,
    ) -> PyResult<Bound<'py, PyArrayDyn<f64>>> {
        let (frame, rows): (Frame, Rows6) = (frame.parse().or_py()?, rows.parse().or_py()?);
        let c = self.configs(q, limits)?;
        self.run_batch(q.py(), &c, &[], move |m, r, o| {
            manipulability_batch(m, r, frame, rows, o)
        })
    }

    /// σ_min / σ_max of the Jacobian in `frame` made unit-free by the characteristic
    /// `length` (m): linear rows divided by it, prismatic columns multiplied by it.
    /// Shape (...); 1 is isotropic, 0 singular.
    #[pyo3(signature = (q, length, frame = "world", *, limits = "warn"))]
    fn inverse_condition_number<'py>(
        &self,
        q: &Bound<'py, PyAny>,
        length: f64,
        frame: &str,
        limits: &str,
    ) -> PyResult<Bound<'py, PyArrayDyn<f64>>> {
        let frame: Frame = frame.parse().or_py()?;
        let c = self.configs(q, limits)?;
        self.run_batch(q.py(), &c, &[], move |m, r, o| {
            inverse_condition_batch(m, r, frame, length, o)
        })
    }
}
