//! What the structure carries, on `Robot`: the joint reaction wrenches and the bearing
//! loads they put on each joint (core: `algo::dynamics::wrenches`), and the drives'
//! reflected rotor inertia (`Model::with_armature`).

use numpy::PyArrayDyn;
use pyo3::prelude::*;
use pyo3::types::PyDict;

use nutarm_core::algo::dynamics::batch;
use nutarm_core::algo::dynamics::wrenches::{WrenchFrame, BEARING_COLUMNS};

use crate::dynamics::Motion;
use crate::errors::OrPy;
use crate::options::{self as opts, Keywords};
use crate::robot::{gravity_vector, Robot};

#[pymethods]
impl Robot {
    /// The reflected rotor inertia per joint, J_rotor·N² (kg·m², kg for a slider).
    #[getter]
    fn armature(&self) -> Vec<f64> {
        self.model.armature().to_vec()
    }

    /// The same chain with this armature per joint (J_rotor·N², kg·m² or kg for a
    /// slider): added to the mass matrix's diagonal and to τ as armature · q̈.
    fn with_armature(&self, armature: Vec<f64>) -> PyResult<Robot> {
        let model = (*self.model).clone().with_armature(armature).or_py()?;
        Ok(self.derived(model, "with_armature(...)"))
    }

    /// The wrench (m, f) each joint's parent transmits to its child under the motion
    /// (q, q̇, q̈) and gravity `g`, shape (..., dof, 6), in `wrench_frame`: "joint"
    /// (the child link's frame at the joint, Pinocchio's `data.f`) or "world" (base
    /// axes at the joint's origin). `wrench` is the tool's on its environment, in
    /// `frame` as for `jacobian`.
    #[pyo3(signature = (q, qd, qdd, g = None, **options))]
    fn joint_wrenches<'py>(
        &self,
        q: &Bound<'py, PyAny>,
        qd: &Bound<'py, PyAny>,
        qdd: &Bound<'py, PyAny>,
        g: Option<&Bound<'py, PyAny>>,
        options: Option<&Bound<'py, PyDict>>,
    ) -> PyResult<Bound<'py, PyArrayDyn<f64>>> {
        let kw = Keywords::new(
            "joint_wrenches",
            options,
            &[opts::DYNAMICS, opts::WRENCH_FRAME],
        )?;
        let (o, out_frame) = (
            opts::dynamics(&kw)?,
            opts::choice::<WrenchFrame>(&kw, "wrench_frame")?,
        );
        let (g, c) = (gravity_vector(g)?, self.configs_with(q, o.limits)?);
        let motion = Motion::read(&self.model, qd, qdd, &o, &c)?;
        let rows = motion.rows(&self.model, &c, g, o.frame)?;
        self.run_batch(q.py(), &c, &[self.model.dof(), 6], move |m, r, out| {
            batch::joint_wrenches_batch(m, r, &rows, out_frame, out)
        })
    }

    /// Per joint, shape (..., dof, 4): the effort along the joint (as
    /// `inverse_dynamics`), then what its bearing carries: the axial force (N), the
    /// radial force (N) and the tilting moment (N·m; a prismatic joint's guide carries
    /// every moment).
    #[pyo3(signature = (q, qd, qdd, g = None, **options))]
    fn bearing_loads<'py>(
        &self,
        q: &Bound<'py, PyAny>,
        qd: &Bound<'py, PyAny>,
        qdd: &Bound<'py, PyAny>,
        g: Option<&Bound<'py, PyAny>>,
        options: Option<&Bound<'py, PyDict>>,
    ) -> PyResult<Bound<'py, PyArrayDyn<f64>>> {
        let o = opts::dynamics(&Keywords::new("bearing_loads", options, &[opts::DYNAMICS])?)?;
        let (g, c) = (gravity_vector(g)?, self.configs_with(q, o.limits)?);
        let motion = Motion::read(&self.model, qd, qdd, &o, &c)?;
        let rows = motion.rows(&self.model, &c, g, o.frame)?;
        let width = [self.model.dof(), BEARING_COLUMNS];
        self.run_batch(q.py(), &c, &width, move |m, r, out| {
            batch::bearing_loads_batch(m, r, &rows, out)
        })
    }
}
