//! `Robot.ik_gradient`: the seed report's gradient descent, for its forensics; not a
//! general IK method (that is `Robot.ik`).

use pyo3::prelude::*;

use pyo3::types::PyDict;

use nutarm_core::algo::ik::rrpr::seed_descent::gradient_descent;
use nutarm_core::lie::Se3;

use super::targets::{point, read_targets};
use super::IkResult;
use crate::errors::OrPy;
use crate::options::{self as opts, Keywords};
use crate::robot::Robot;

#[pymethods]
impl Robot {
    /// The seed report's gradient descent on the planar (radial, height) position of a
    /// nut-arm-shaped chain, from θ = 0 with `rate` and stopping `threshold`
    /// (gradient_stop="step": ‖θ_{k+1} − θ_k‖, the seed's rule; "error": ‖x − X‖), then
    /// the yaw from atan2. `target` is a 3-vector (or a pose, whose position is used).
    /// `history` holds its error per iteration, and with `record_q_history=True`
    /// `q_history` its every iterate; threshold=0 runs all of max_iterations.
    /// `converged` means within position_tolerance (m) and the joint limits.
    /// `options=` (a `nutarm.GradientOptions`) starts from those options instead of the
    /// defaults; keywords given beside it replace its fields.
    #[pyo3(signature = (target, **options))]
    fn ik_gradient(
        &self,
        py: Python<'_>,
        target: &Bound<'_, PyAny>,
        options: Option<&Bound<'_, PyDict>>,
    ) -> PyResult<IkResult> {
        let o = opts::gradient(&Keywords::new("ik_gradient", options, &[opts::GRADIENT])?)?;
        let rows = read_targets(target, false)?;
        let p = match rows.per_row {
            16 => Se3::from_matrix_slice(rows.values()).trans,
            _ => point(rows.values()),
        };
        let g = self.geometry()?;
        let r = py.detach(|| gradient_descent(g, p, &o));
        Ok(IkResult::from_gradient(r.or_py()?, &self.names()))
    }
}

/// The core's option defaults by method and keyword, for the methods whose keywords
/// `crate::options` builds into the core's options: the stubs test checks `_core.pyi`
/// (and the motion wrappers) against them.
#[pyfunction]
pub fn option_defaults(py: Python<'_>) -> PyResult<Bound<'_, PyDict>> {
    let d = crate::options::groups_defaults(py)?;
    for (method, defaults) in crate::options::defaults(py)? {
        d.set_item(method, defaults)?;
    }
    Ok(d)
}
