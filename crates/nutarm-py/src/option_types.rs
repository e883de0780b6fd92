//! The core's option structs as frozen Python classes: `nutarm.PlanOptions`,
//! `TaskOptions` and `CollisionOptions` (the IK's, `IkOptions` and `GradientOptions`:
//! `ik.rs`). Each constructor takes the keywords the
//! methods take (built by `options.rs`, the one path from keywords to a struct, over
//! the core's `Default`), each field has a read-only getter, and the repr is a call of
//! the constructor that makes an equal object.

use pyo3::prelude::*;
use pyo3::types::{PyDict, PyString};

use nutarm_core::collision::CollisionOptions;
use nutarm_core::motion::PlanOptions;

use crate::options::{self as opts, CollisionOptionsPy, Keywords, PlanOptionsPy, TaskOptionsPy};

#[pymethods]
impl CollisionOptionsPy {
    #[new]
    #[pyo3(signature = (**keywords))]
    fn new(keywords: Option<&Bound<'_, PyDict>>) -> PyResult<Self> {
        let kw = Keywords::new("CollisionOptions", keywords, &[opts::COLLISION])?;
        Ok(CollisionOptionsPy(opts::collision(
            &kw,
            CollisionOptions::default(),
        )?))
    }
    #[getter]
    fn self_collision(&self) -> bool {
        self.0.self_collision
    }
    #[getter]
    fn check_base(&self) -> bool {
        self.0.check_base
    }
    fn __repr__(slf: &Bound<'_, Self>) -> PyResult<String> {
        fields_repr(slf, "CollisionOptions", &[opts::COLLISION])
    }
    fn __getnewargs_ex__<'py>(slf: &Bound<'py, Self>) -> PyResult<NewArgs<'py>> {
        new_args(slf, &[opts::COLLISION])
    }
}

#[pymethods]
impl PlanOptionsPy {
    #[new]
    #[pyo3(signature = (**keywords))]
    fn new(keywords: Option<&Bound<'_, PyDict>>) -> PyResult<Self> {
        let kw = Keywords::new("PlanOptions", keywords, &[opts::PLAN_FIELDS])?;
        Ok(PlanOptionsPy(opts::plan_over(&kw, PlanOptions::default())?))
    }
    /// These options with the keywords given replaced.
    #[pyo3(signature = (**keywords))]
    fn replace(&self, keywords: Option<&Bound<'_, PyDict>>) -> PyResult<Self> {
        let kw = Keywords::new("PlanOptions.replace", keywords, &[opts::PLAN_FIELDS])?;
        Ok(PlanOptionsPy(opts::plan_over(&kw, self.0)?))
    }
    /// VAMP's RRT-Connect settings in nutarm's units (`PlanOptions::vamp_like`).
    #[staticmethod]
    fn vamp_like() -> Self {
        PlanOptionsPy(PlanOptions::vamp_like())
    }
    #[getter]
    fn seed(&self) -> u64 {
        self.0.seed
    }
    #[getter]
    fn resolution(&self) -> f64 {
        self.0.resolution
    }
    #[getter]
    fn step(&self) -> f64 {
        self.0.step
    }
    #[getter]
    fn max_iterations(&self) -> usize {
        self.0.max_iterations
    }
    #[getter]
    fn max_time(&self) -> f64 {
        self.0.max_time
    }
    #[getter]
    fn shortcut_rounds(&self) -> usize {
        self.0.shortcut_rounds
    }
    #[getter]
    fn collision(&self) -> CollisionOptionsPy {
        CollisionOptionsPy(self.0.collision)
    }
    #[getter]
    fn self_collision(&self) -> bool {
        self.0.collision.self_collision
    }
    #[getter]
    fn check_base(&self) -> bool {
        self.0.collision.check_base
    }
    #[getter]
    fn single_joint_samples(&self) -> bool {
        self.0.single_joint_samples
    }
    #[getter]
    fn dynamic_domain(&self) -> Option<f64> {
        self.0.dynamic_domain
    }
    #[getter]
    fn keep_blocked_part(&self) -> bool {
        self.0.keep_blocked_part
    }
    fn __repr__(slf: &Bound<'_, Self>) -> PyResult<String> {
        fields_repr(slf, "PlanOptions", &[opts::PLAN_FIELDS])
    }
    fn __getnewargs_ex__<'py>(slf: &Bound<'py, Self>) -> PyResult<NewArgs<'py>> {
        new_args(slf, &[opts::PLAN_FIELDS])
    }
}

/// `Name(k=v, ...)` over the getters named `keywords` (those of the constructor).
fn fields_repr(obj: &Bound<'_, PyAny>, name: &str, keywords: &[&[&str]]) -> PyResult<String> {
    let args = keywords
        .iter()
        .flat_map(|g| g.iter())
        .map(|&k| {
            Ok(format!(
                "{k}={}",
                obj.getattr(PyString::new(obj.py(), k))?.repr()?
            ))
        })
        .collect::<PyResult<Vec<_>>>()?;
    Ok(format!("{name}({})", args.join(", ")))
}

/// Pickle's and copy's way to make the object again: `(args, kwargs)` of its
/// constructor, the getters named `keywords`.
type NewArgs<'py> = ((), Bound<'py, PyDict>);

fn new_args<'py>(obj: &Bound<'py, PyAny>, keywords: &[&[&str]]) -> PyResult<NewArgs<'py>> {
    let d = PyDict::new(obj.py());
    for &k in keywords.iter().flat_map(|g| g.iter()) {
        d.set_item(k, obj.getattr(PyString::new(obj.py(), k))?)?;
    }
    Ok(((), d))
}

#[pymethods]
impl TaskOptionsPy {
    #[new]
    #[pyo3(signature = (**keywords))]
    fn new(keywords: Option<&Bound<'_, PyDict>>) -> PyResult<Self> {
        let kw = Keywords::new("TaskOptions", keywords, &[opts::TASK_FIELDS])?;
        opts::task_over(&kw, TaskOptionsPy::default())
    }
    /// These options with the keywords given replaced.
    #[pyo3(signature = (**keywords))]
    fn replace(&self, keywords: Option<&Bound<'_, PyDict>>) -> PyResult<Self> {
        let kw = Keywords::new("TaskOptions.replace", keywords, &[opts::TASK_FIELDS])?;
        opts::task_over(&kw, self.clone())
    }
    /// The socket's direction in the tool frame; None: the robot's (`Robot.tool_axis`).
    #[getter]
    fn tool_axis(&self) -> Option<(f64, f64, f64)> {
        self.tool_axis.map(|[x, y, z]| (x, y, z))
    }
    /// m/s², world frame.
    #[getter]
    fn gravity(&self) -> (f64, f64, f64) {
        let [x, y, z] = self.options.gravity;
        (x, y, z)
    }
    #[getter]
    fn resolution(&self) -> f64 {
        self.options.resolution
    }
    #[getter]
    fn collision(&self) -> CollisionOptionsPy {
        CollisionOptionsPy(self.options.collision)
    }
    #[getter]
    fn self_collision(&self) -> bool {
        self.options.collision.self_collision
    }
    #[getter]
    fn check_base(&self) -> bool {
        self.options.collision.check_base
    }
    #[getter]
    fn seeds(&self) -> usize {
        self.options.seeds
    }
    /// The numeric IK's random seed.
    #[getter]
    fn seed(&self) -> u64 {
        self.options.seed
    }
    /// "auto" (the closed form where the arm has one) or "numeric".
    #[getter]
    fn method(&self) -> &'static str {
        opts::method_name(self.options.closed_form)
    }
    /// The stiffness check's {"play": m, "tilt": rad}, or None (not checked).
    #[getter]
    fn stiffness<'py>(&self, py: Python<'py>) -> PyResult<Option<Bound<'py, PyDict>>> {
        let Some(s) = self.options.stiffness else {
            return Ok(None);
        };
        let d = PyDict::new(py);
        d.set_item("play", s.play)?;
        d.set_item("tilt", s.tilt)?;
        Ok(Some(d))
    }
    fn __repr__(slf: &Bound<'_, Self>) -> PyResult<String> {
        fields_repr(slf, "TaskOptions", &[opts::TASK_FIELDS])
    }
    fn __getnewargs_ex__<'py>(slf: &Bound<'py, Self>) -> PyResult<NewArgs<'py>> {
        new_args(slf, &[opts::TASK_FIELDS])
    }
}

pub fn register(m: &Bound<'_, PyModule>) -> PyResult<()> {
    m.add_class::<CollisionOptionsPy>()?;
    m.add_class::<PlanOptionsPy>()?;
    m.add_class::<TaskOptionsPy>()?;
    ik::register(m)
}

mod ik;
