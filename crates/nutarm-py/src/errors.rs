//! Python exceptions: every core error becomes a subclass of `NutarmError`, which is
//! itself a `ValueError`, so that `except ValueError` still catches them.

use nutarm_core::Error;
use pyo3::exceptions::{PyUserWarning, PyValueError};
use pyo3::prelude::*;
use pyo3::{create_exception, PyErr};

create_exception!(
    nutarm,
    NutarmError,
    PyValueError,
    "Base of every nutarm error; also a ValueError."
);
create_exception!(
    nutarm,
    ShapeError,
    NutarmError,
    "An input has the wrong shape or number of values."
);
create_exception!(
    nutarm,
    NonFiniteError,
    NutarmError,
    "A NaN or infinity where a finite number is needed."
);
create_exception!(
    nutarm,
    JointLimitError,
    NutarmError,
    "A joint value outside that joint's limits."
);
create_exception!(
    nutarm,
    ModelError,
    NutarmError,
    "A robot description that cannot be built."
);
create_exception!(
    nutarm,
    ParseError,
    ModelError,
    "A model file (URDF or TOML) that cannot be read; the message names the file, line and element."
);
create_exception!(
    nutarm,
    ConventionError,
    ModelError,
    "A DH convention other than 'standard' or 'modified'."
);
create_exception!(
    nutarm,
    PlanningError,
    NutarmError,
    "No motion plan: `reason` is start_collision, goal_collision, limits, task (then `failures` and `reasons` are the task check's) or exhausted."
);
create_exception!(
    nutarm,
    JointLimitWarning,
    PyUserWarning,
    "A joint value outside its limits (limits='warn')."
);

/// The Python exception for a core error, carrying the core's message.
pub fn to_py(e: Error) -> PyErr {
    let msg = e.to_string();
    match e {
        Error::Shape { .. } => ShapeError::new_err(msg),
        Error::NonFinite { .. } => NonFiniteError::new_err(msg),
        Error::OutOfLimits { .. } => JointLimitError::new_err(msg),
        Error::Model(_) | Error::MotionLimit { .. } => ModelError::new_err(msg),
        Error::Parse { .. } => ParseError::new_err(msg),
        Error::UnknownConvention(_) => ConventionError::new_err(msg),
        Error::Plan(f) => Python::attach(|py| {
            let e = PlanningError::new_err(msg);
            // The code lets callers branch without parsing the message.
            let _ = e.value(py).setattr("reason", f.code());
            if let nutarm_core::motion::PlanFailure::Task { failures, .. } = &f {
                let codes: Vec<&str> = failures.iter().map(|x| x.code()).collect();
                let reasons: Vec<String> = failures.iter().map(|x| x.to_string()).collect();
                let _ = e.value(py).setattr("failures", codes);
                let _ = e.value(py).setattr("reasons", reasons);
            }
            e
        }),
        _ => NutarmError::new_err(msg),
    }
}

/// `?`-friendly conversion of core results.
pub trait OrPy<T> {
    fn or_py(self) -> PyResult<T>;
}

impl<T> OrPy<T> for Result<T, Error> {
    fn or_py(self) -> PyResult<T> {
        self.map_err(to_py)
    }
}

pub fn register(m: &Bound<'_, PyModule>) -> PyResult<()> {
    let py = m.py();
    m.add("NutarmError", py.get_type::<NutarmError>())?;
    m.add("ShapeError", py.get_type::<ShapeError>())?;
    m.add("NonFiniteError", py.get_type::<NonFiniteError>())?;
    m.add("JointLimitError", py.get_type::<JointLimitError>())?;
    m.add("ModelError", py.get_type::<ModelError>())?;
    m.add("ParseError", py.get_type::<ParseError>())?;
    m.add("ConventionError", py.get_type::<ConventionError>())?;
    m.add("PlanningError", py.get_type::<PlanningError>())?;
    m.add("JointLimitWarning", py.get_type::<JointLimitWarning>())?;
    Ok(())
}
