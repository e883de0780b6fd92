//! The IK's option classes: `nutarm.IkOptions` (`Robot.ik` and `ik_batch`) and
//! `GradientOptions` (`Robot.ik_gradient`), as the planner's and the task's are.

use pyo3::prelude::*;
use pyo3::types::PyDict;

use nutarm_core::algo::ik::rrpr::seed_descent::GradientOptions;

use super::{fields_repr, new_args, NewArgs};
use crate::options::{self as opts, GradientOptionsPy, IkOptionsPy, Keywords};

#[pymethods]
impl IkOptionsPy {
    #[new]
    #[pyo3(signature = (**keywords))]
    fn new(keywords: Option<&Bound<'_, PyDict>>) -> PyResult<Self> {
        let kw = Keywords::new("IkOptions", keywords, opts::IK_FIELDS)?;
        opts::ik_over(&kw, IkOptionsPy::default())
    }
    /// These options with the keywords given replaced.
    #[pyo3(signature = (**keywords))]
    fn replace(&self, keywords: Option<&Bound<'_, PyDict>>) -> PyResult<Self> {
        let kw = Keywords::new("IkOptions.replace", keywords, opts::IK_FIELDS)?;
        opts::ik_over(&kw, self.clone())
    }
    /// m.
    #[getter]
    fn position_tolerance(&self) -> f64 {
        self.options.position_tolerance
    }
    /// rad.
    #[getter]
    fn orientation_tolerance(&self) -> f64 {
        self.options.orientation_tolerance
    }
    #[getter]
    fn max_iterations(&self) -> usize {
        self.options.max_iterations
    }
    #[getter]
    fn restarts(&self) -> usize {
        self.options.restarts
    }
    #[getter]
    fn seed(&self) -> u64 {
        self.options.seed
    }
    /// The axis task's tool axis in the tool frame; None: the robot's.
    #[getter]
    fn tool_axis(&self) -> Option<(f64, f64, f64)> {
        self.tool_axis.map(|[x, y, z]| (x, y, z))
    }
    #[getter]
    fn all_solutions(&self) -> bool {
        self.options.all_solutions
    }
    fn __repr__(slf: &Bound<'_, Self>) -> PyResult<String> {
        fields_repr(slf, "IkOptions", opts::IK_FIELDS)
    }
    fn __getnewargs_ex__<'py>(slf: &Bound<'py, Self>) -> PyResult<NewArgs<'py>> {
        new_args(slf, opts::IK_FIELDS)
    }
}

#[pymethods]
impl GradientOptionsPy {
    #[new]
    #[pyo3(signature = (**keywords))]
    fn new(keywords: Option<&Bound<'_, PyDict>>) -> PyResult<Self> {
        let kw = Keywords::new("GradientOptions", keywords, opts::GRADIENT_FIELDS)?;
        let o = opts::gradient_over(&kw, GradientOptions::default())?;
        Ok(GradientOptionsPy(o))
    }
    /// These options with the keywords given replaced.
    #[pyo3(signature = (**keywords))]
    fn replace(&self, keywords: Option<&Bound<'_, PyDict>>) -> PyResult<Self> {
        let kw = Keywords::new("GradientOptions.replace", keywords, opts::GRADIENT_FIELDS)?;
        Ok(GradientOptionsPy(opts::gradient_over(&kw, self.0)?))
    }
    #[getter]
    fn rate(&self) -> f64 {
        self.0.rate
    }
    #[getter]
    fn threshold(&self) -> f64 {
        self.0.threshold
    }
    /// "step" (the seed's rule) or "error".
    #[getter]
    fn gradient_stop(&self) -> &'static str {
        self.0.stop.name()
    }
    #[getter]
    fn max_iterations(&self) -> usize {
        self.0.max_iterations
    }
    #[getter]
    fn record_q_history(&self) -> bool {
        self.0.record_q
    }
    /// m.
    #[getter]
    fn position_tolerance(&self) -> f64 {
        self.0.position_tolerance
    }
    fn __repr__(slf: &Bound<'_, Self>) -> PyResult<String> {
        fields_repr(slf, "GradientOptions", opts::GRADIENT_FIELDS)
    }
    fn __getnewargs_ex__<'py>(slf: &Bound<'py, Self>) -> PyResult<NewArgs<'py>> {
        new_args(slf, opts::GRADIENT_FIELDS)
    }
}

pub fn register(m: &Bound<'_, PyModule>) -> PyResult<()> {
    m.add_class::<IkOptionsPy>()?;
    m.add_class::<GradientOptionsPy>()
}
