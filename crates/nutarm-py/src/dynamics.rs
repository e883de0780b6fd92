//! Dynamics on `Robot`: inverse and forward dynamics, the mass and Coriolis matrices,
//! the bodies' inertias and the effort, velocity and acceleration limits. Every
//! per-joint input (qd, qdd, tau) and the wrench is one row for all configurations
//! or one row per configuration, shaped like q.

use numpy::PyArrayDyn;
use pyo3::prelude::*;

use pyo3::types::PyDict;

use nutarm_core::algo::dynamics::batch::{self, MotionRows, PerRow, WrenchRows};
use nutarm_core::algo::Frame;
use nutarm_core::lie::Vec3;
use nutarm_core::{Model, MotionLimits};

use crate::convert::{leading_shape, new_array, read, shape_str, Values};
use crate::description_types::BodyPy;
use crate::errors::{to_py, OrPy};
use crate::options::{self as opts, Dynamics, Keywords};
use crate::robot::{gravity_vector, Configs, Robot};

/// Reads an input of `width` values per configuration: (width,) or the shape of q's
/// leading axes followed by (width,).
pub(crate) fn per_row<'py>(
    obj: &Bound<'py, PyAny>,
    what: &str,
    width: usize,
    c: &Configs<'_>,
) -> PyResult<Values<'py>> {
    let v = read(obj, what)?;
    if matches!(&v, Values::Flat(f) if f.len() == width) {
        // One row, the common call: no shape list and no message to build.
        return Ok(v);
    }
    let expected = if width == 6 {
        "a wrench has 6 values (m, f)".to_string()
    } else {
        format!("the arm has {width} joints")
    };
    let lead = leading_shape(&v.shape(), width, what, &expected)?;
    if !lead.is_empty() && lead != c.lead {
        return Err(to_py(nutarm_core::Error::ArrayShape {
            what: what.into(),
            got: v.shape(),
            needs: format!(
                " but q has leading shape {}: give one row ({width},) or one per configuration",
                shape_str(&c.lead)
            ),
        }));
    }
    Ok(v)
}

/// The count of configurations, for `PerRow`.
pub(crate) fn count(c: &Configs<'_>) -> usize {
    c.lead.iter().product()
}

/// A per-joint input checked for the batch.
pub(crate) fn joint_rows<'a>(
    model: &Model,
    what: &str,
    v: &'a Values<'_>,
    c: &Configs<'_>,
) -> PyResult<PerRow<'a>> {
    PerRow::new(what, v.as_slice(), model.dof(), count(c)).or_py()
}

/// The inputs of the dynamics that take a motion (inverse dynamics, joint wrenches,
/// bearing loads): q̇, q̈ and the optional tool wrench, each one row or one per
/// configuration of the batch.
pub(crate) struct Motion<'py> {
    qd: Values<'py>,
    qdd: Values<'py>,
    wrench: Option<Values<'py>>,
}

impl<'py> Motion<'py> {
    /// q̇, q̈ and the wrench of `o` as Python gives them, shaped for the batch `c`.
    pub(crate) fn read(
        model: &Model,
        qd: &Bound<'py, PyAny>,
        qdd: &Bound<'py, PyAny>,
        o: &Dynamics<'py>,
        c: &Configs<'_>,
    ) -> PyResult<Motion<'py>> {
        let n = model.dof();
        Ok(Motion {
            qd: per_row(qd, "qd", n, c)?,
            qdd: per_row(qdd, "qdd", n, c)?,
            wrench: o
                .wrench
                .as_ref()
                .map(|w| per_row(w, "wrench", 6, c))
                .transpose()?,
        })
    }

    /// The core's batch inputs: these rows checked for `c`, with gravity `g` and the
    /// wrench in `frame`.
    pub(crate) fn rows(
        &self,
        model: &Model,
        c: &Configs<'_>,
        g: Vec3,
        frame: Frame,
    ) -> PyResult<MotionRows<'_>> {
        let wrench = self.wrench.as_ref().map(|w| {
            let rows = PerRow::new("wrench", w.as_slice(), 6, count(c)).or_py()?;
            Ok::<_, PyErr>(WrenchRows { rows, frame })
        });
        Ok(MotionRows {
            qd: joint_rows(model, "qd", &self.qd, c)?,
            qdd: joint_rows(model, "qdd", &self.qdd, c)?,
            g,
            wrench: wrench.transpose()?,
        })
    }
}

/// Limits from an optional sequence, one per joint; `None` keeps `own`.
fn limit_list(
    model: &Model,
    what: &str,
    given: Option<Vec<Option<f64>>>,
    own: impl Fn(&MotionLimits) -> f64,
) -> PyResult<Vec<f64>> {
    match given {
        None => Ok(model.motion_limits().iter().map(own).collect()),
        Some(v) => {
            model.check_len(what, v.len()).or_py()?;
            Ok(v.into_iter().map(|x| x.unwrap_or(f64::INFINITY)).collect())
        }
    }
}

/// Effort, velocity and acceleration limits as Python gives them, one value per joint
/// each (a list left `None`: keep the model's own; a `None` entry: unlimited).
#[derive(Default)]
pub struct LimitLists {
    pub efforts: Option<Vec<Option<f64>>>,
    pub velocities: Option<Vec<Option<f64>>>,
    pub accelerations: Option<Vec<Option<f64>>>,
}

/// The model with these effort, velocity and acceleration limits.
pub fn with_motion_limits(model: Model, given: LimitLists) -> PyResult<Model> {
    let e = limit_list(&model, "efforts", given.efforts, |l| l.effort)?;
    let v = limit_list(&model, "velocities", given.velocities, |l| l.velocity)?;
    let a = limit_list(&model, "accelerations", given.accelerations, |l| {
        l.acceleration
    })?;
    let limits = (0..model.dof())
        .map(|i| MotionLimits {
            effort: e[i],
            velocity: v[i],
            acceleration: a[i],
        })
        .collect();
    model.with_motion_limits(limits).or_py()
}

impl Robot {
    fn limit_array<'py>(
        &self,
        py: Python<'py>,
        pick: impl Fn(&MotionLimits) -> f64,
    ) -> PyResult<Bound<'py, PyArrayDyn<f64>>> {
        let limits = self.model.motion_limits();
        new_array(py, &[limits.len()], |out| {
            out.iter_mut().zip(limits).for_each(|(o, l)| *o = pick(l));
            Ok(())
        })
    }
}

#[pymethods]
impl Robot {
    /// Effort limits per joint (N·m, N for prismatic joints), `inf` where unlimited.
    #[getter]
    fn effort_limits<'py>(&self, py: Python<'py>) -> PyResult<Bound<'py, PyArrayDyn<f64>>> {
        self.limit_array(py, |l| l.effort)
    }

    /// Velocity limits per joint (rad/s or m/s), `inf` where unlimited.
    #[getter]
    fn velocity_limits<'py>(&self, py: Python<'py>) -> PyResult<Bound<'py, PyArrayDyn<f64>>> {
        self.limit_array(py, |l| l.velocity)
    }

    /// Acceleration limits per joint (rad/s² or m/s²), `inf` where unlimited.
    #[getter]
    fn acceleration_limits<'py>(&self, py: Python<'py>) -> PyResult<Bound<'py, PyArrayDyn<f64>>> {
        self.limit_array(py, |l| l.acceleration)
    }

    /// The rigid bodies (`Body`: link, and its inertia's mass in kg, centre of mass in
    /// m and 3×3 rotational inertia about it in kg·m², in the link's frame); link 0 is
    /// the base.
    #[getter]
    fn inertias(&self) -> Vec<BodyPy> {
        self.model.bodies().iter().cloned().map(BodyPy).collect()
    }

    /// The same chain with other effort, velocity or acceleration limits: a sequence of
    /// one value per joint (`None` or `inf` in it: unlimited); an argument left `None`
    /// keeps the robot's own.
    #[pyo3(signature = (*, efforts = None, velocities = None, accelerations = None))]
    fn with_motion_limits(
        &self,
        efforts: Option<Vec<Option<f64>>>,
        velocities: Option<Vec<Option<f64>>>,
        accelerations: Option<Vec<Option<f64>>>,
    ) -> PyResult<Robot> {
        let model = (*self.model).clone();
        let given = LimitLists {
            efforts,
            velocities,
            accelerations,
        };
        let model = with_motion_limits(model, given)?;
        Ok(self.derived(model, "with_motion_limits(...)"))
    }

    /// Inverse dynamics (recursive Newton–Euler), shape (..., dof): the efforts τ = M q̈
    /// + C q̇ + g(q) that give the motion, under gravity `g` (a magnitude along −z,
    /// default 9.81 m/s², or a 3-vector). With `wrench` F = (m, f), the wrench the tool
    /// applies to its environment expressed in `frame` as for `jacobian`, τ gains Jᵀ F.
    #[pyo3(signature = (q, qd, qdd, g = None, **options))]
    fn inverse_dynamics<'py>(
        &self,
        q: &Bound<'py, PyAny>,
        qd: &Bound<'py, PyAny>,
        qdd: &Bound<'py, PyAny>,
        g: Option<&Bound<'py, PyAny>>,
        options: Option<&Bound<'py, PyDict>>,
    ) -> PyResult<Bound<'py, PyArrayDyn<f64>>> {
        let o = opts::dynamics(&Keywords::new(
            "inverse_dynamics",
            options,
            &[opts::DYNAMICS],
        )?)?;
        let (g, c) = (gravity_vector(g)?, self.configs_with(q, o.limits)?);
        let motion = Motion::read(&self.model, qd, qdd, &o, &c)?;
        let rows = motion.rows(&self.model, &c, g, o.frame)?;
        self.run_batch(q.py(), &c, &[self.model.dof()], move |m, r, out| {
            batch::inverse_dynamics_batch(m, r, &rows, out)
        })
    }

    /// The joint-space mass matrix M(q) (composite rigid body), shape (..., dof, dof).
    #[pyo3(signature = (q, *, limits = "warn"))]
    fn mass_matrix<'py>(
        &self,
        q: &Bound<'py, PyAny>,
        limits: &str,
    ) -> PyResult<Bound<'py, PyArrayDyn<f64>>> {
        let c = self.configs(q, limits)?;
        let n = self.model.dof();
        self.run_batch(q.py(), &c, &[n, n], |m, r, o| {
            batch::mass_matrix_batch(m, r, o)
        })
    }

    /// C(q, q̇) q̇ + g(q), shape (..., dof): inverse dynamics at q̈ = 0.
    #[pyo3(signature = (q, qd, g = None, *, limits = "warn"))]
    fn nonlinear_effects<'py>(
        &self,
        q: &Bound<'py, PyAny>,
        qd: &Bound<'py, PyAny>,
        g: Option<&Bound<'py, PyAny>>,
        limits: &str,
    ) -> PyResult<Bound<'py, PyArrayDyn<f64>>> {
        let g = gravity_vector(g)?;
        let c = self.configs(q, limits)?;
        let n = self.model.dof();
        let qd = per_row(qd, "qd", n, &c)?;
        let qd = joint_rows(&self.model, "qd", &qd, &c)?;
        self.run_batch(q.py(), &c, &[n], move |m, rows, o| {
            batch::nonlinear_effects_batch(m, rows, &qd, g, o)
        })
    }

    /// The Coriolis matrix C(q, q̇), shape (..., dof, dof), with C q̇ the velocity-product
    /// efforts and Ṁ − 2C skew-symmetric (Pinocchio's `computeCoriolisMatrix`).
    #[pyo3(signature = (q, qd, *, limits = "warn"))]
    fn coriolis_matrix<'py>(
        &self,
        q: &Bound<'py, PyAny>,
        qd: &Bound<'py, PyAny>,
        limits: &str,
    ) -> PyResult<Bound<'py, PyArrayDyn<f64>>> {
        let c = self.configs(q, limits)?;
        let n = self.model.dof();
        let qd = per_row(qd, "qd", n, &c)?;
        let qd = joint_rows(&self.model, "qd", &qd, &c)?;
        self.run_batch(q.py(), &c, &[n, n], move |m, rows, o| {
            batch::coriolis_matrix_batch(m, rows, &qd, o)
        })
    }

    /// Forward dynamics (articulated body), shape (..., dof): the accelerations q̈ that
    /// the efforts `tau` give at (q, q̇) under gravity `g`.
    #[pyo3(signature = (q, qd, tau, g = None, *, limits = "warn"))]
    fn forward_dynamics<'py>(
        &self,
        q: &Bound<'py, PyAny>,
        qd: &Bound<'py, PyAny>,
        tau: &Bound<'py, PyAny>,
        g: Option<&Bound<'py, PyAny>>,
        limits: &str,
    ) -> PyResult<Bound<'py, PyArrayDyn<f64>>> {
        let g = gravity_vector(g)?;
        let c = self.configs(q, limits)?;
        let n = self.model.dof();
        let (qd, tau) = (per_row(qd, "qd", n, &c)?, per_row(tau, "tau", n, &c)?);
        let (qd, tau) = (
            joint_rows(&self.model, "qd", &qd, &c)?,
            joint_rows(&self.model, "tau", &tau, &c)?,
        );
        self.run_batch(q.py(), &c, &[n], move |m, rows, o| {
            batch::forward_dynamics_batch(m, rows, &qd, &tau, g, o)
        })
    }
}
