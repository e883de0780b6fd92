//! The IK's keywords: the numeric solver's (`IkOptions`, for `ik` and `ik_batch`) and
//! the seed's gradient descent's (`GradientOptions`, for `ik_gradient`), each built
//! from `options=` (a `nutarm.IkOptions` or `GradientOptions`) or the core's `Default`,
//! with the keywords given, as the task's and the planner's are.

use pyo3::prelude::*;
use pyo3::types::PyDict;

use nutarm_core::algo::ik::rrpr::seed_descent::{GradientOptions, GradientStop};
use nutarm_core::algo::ik::IkOptions;
use nutarm_core::Error;

use super::{fields, Keywords};
use crate::errors::to_py;
use crate::ik::{count, vec3};
use crate::robot::Robot;

/// The numeric IK's settings (`algo::ik::IkOptions`); `tool_axis` None is the robot's.
#[pyclass(frozen, eq, from_py_object, module = "nutarm", name = "IkOptions")]
#[derive(Clone, Debug, Default, PartialEq)]
pub struct IkOptionsPy {
    /// The core's options; their `tool_axis` is unused when `tool_axis` is None.
    pub(crate) options: IkOptions,
    pub(crate) tool_axis: Option<[f64; 3]>,
}

/// The seed's gradient descent's settings (`rrpr::seed_descent::GradientOptions`).
#[pyclass(
    frozen,
    eq,
    from_py_object,
    module = "nutarm",
    name = "GradientOptions"
)]
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct GradientOptionsPy(pub(crate) GradientOptions);

/// The numeric IK's keywords (`options=` and `IkOptions`' fields but `all_solutions`,
/// which only `ik` takes).
pub(crate) const IK: &[&str] = &[
    "options",
    "position_tolerance",
    "orientation_tolerance",
    "max_iterations",
    "restarts",
    "seed",
    "tool_axis",
];

/// `ik`'s one more: collect every distinct solution.
pub(crate) const IK_ALL: &[&str] = &["all_solutions"];

/// The axis task's target direction (not an option: part of the target).
pub(crate) const IK_AXIS: &[&str] = &["axis"];

/// The keywords of the `IkOptions` constructor: `IK` less `options=`, and `IK_ALL`.
pub(crate) const IK_FIELDS: &[&[&str]] = &[fields(IK), IK_ALL];

/// A count keyword as usize, `default` when not given; a negative one is an error
/// naming it.
fn counted(kw: &Keywords<'_, '_>, name: &'static str, default: usize) -> PyResult<usize> {
    count(name, kw.or(name, default as i64)?)
}

/// The numeric IK's options for `ik`: `options=` or the core's default with the
/// keywords given, on `robot`'s tool axis unless one is given.
pub(crate) fn ik(robot: &Robot, kw: &Keywords<'_, '_>) -> PyResult<IkOptions> {
    let t = ik_over(kw, kw.or("options", IkOptionsPy::default())?)?;
    Ok(IkOptions {
        tool_axis: t.tool_axis.unwrap_or(robot.model.tool_axis()),
        ..t.options
    })
}

/// `ik`'s options for `ik_batch`, which gives one solution per target.
pub(crate) fn ik_batch(robot: &Robot, kw: &Keywords<'_, '_>) -> PyResult<IkOptions> {
    let o = ik(robot, kw)?;
    if o.all_solutions {
        return Err(to_py(Error::Conflict {
            given: "all_solutions",
            with: "ik_batch",
            instead: "ik_batch gives one solution per target; Robot.ik collects them all",
        }));
    }
    Ok(o)
}

/// `d` with the numeric IK's keywords given.
pub(crate) fn ik_over(kw: &Keywords<'_, '_>, d: IkOptionsPy) -> PyResult<IkOptionsPy> {
    let o = d.options;
    Ok(IkOptionsPy {
        tool_axis: vec3(kw.or("tool_axis", None)?, "tool_axis")?.or(d.tool_axis),
        options: IkOptions {
            position_tolerance: kw.or("position_tolerance", o.position_tolerance)?,
            orientation_tolerance: kw.or("orientation_tolerance", o.orientation_tolerance)?,
            max_iterations: counted(kw, "max_iterations", o.max_iterations)?,
            restarts: counted(kw, "restarts", o.restarts)?,
            seed: counted(kw, "seed", o.seed as usize)? as u64,
            all_solutions: kw.or("all_solutions", o.all_solutions)?,
            ..o
        },
    })
}

/// The seed's gradient descent's keywords (`options=` and `GradientOptions`').
pub(crate) const GRADIENT: &[&str] = &[
    "options",
    "rate",
    "threshold",
    "gradient_stop",
    "max_iterations",
    "record_q_history",
    "position_tolerance",
];

/// The keywords of the `GradientOptions` constructor: `GRADIENT` less `options=`.
pub(crate) const GRADIENT_FIELDS: &[&[&str]] = &[fields(GRADIENT)];

/// The gradient descent's options: `options=` or the core's default, with the
/// keywords given.
pub(crate) fn gradient(kw: &Keywords<'_, '_>) -> PyResult<GradientOptions> {
    gradient_over(kw, kw.or("options", GradientOptionsPy::default())?.0)
}

/// `d` with the gradient descent's keywords given.
pub(crate) fn gradient_over(
    kw: &Keywords<'_, '_>,
    d: GradientOptions,
) -> PyResult<GradientOptions> {
    let stop = match kw.or::<Option<String>>("gradient_stop", None)?.as_deref() {
        None => d.stop,
        Some(s) if s == GradientStop::Step.name() => GradientStop::Step,
        Some(s) if s == GradientStop::Error.name() => GradientStop::Error,
        Some(other) => {
            return Err(to_py(Error::UnknownChoice {
                name: "gradient_stop".into(),
                value: other.into(),
                choices: "\"step\" (the seed's rule) or \"error\"",
            }))
        }
    };
    Ok(GradientOptions {
        rate: kw.or("rate", d.rate)?,
        threshold: kw.or("threshold", d.threshold)?,
        stop,
        max_iterations: counted(kw, "max_iterations", d.max_iterations)?,
        record_q: kw.or("record_q_history", d.record_q)?,
        position_tolerance: kw.or("position_tolerance", d.position_tolerance)?,
    })
}

/// The IK methods' defaults by keyword, from the core, for `option_defaults`.
pub(crate) fn ik_defaults(py: Python<'_>) -> PyResult<Bound<'_, PyDict>> {
    let (lm, gd) = (IkOptions::default(), GradientOptions::default());
    let numeric = PyDict::new(py);
    numeric.set_item("position_tolerance", lm.position_tolerance)?;
    numeric.set_item("orientation_tolerance", lm.orientation_tolerance)?;
    numeric.set_item("max_iterations", lm.max_iterations)?;
    numeric.set_item("restarts", lm.restarts)?;
    numeric.set_item("seed", lm.seed)?;
    let all = numeric.copy()?;
    all.set_item("all_solutions", lm.all_solutions)?;
    let gradient = PyDict::new(py);
    gradient.set_item("rate", gd.rate)?;
    gradient.set_item("threshold", gd.threshold)?;
    gradient.set_item("gradient_stop", gd.stop.name())?;
    gradient.set_item("max_iterations", gd.max_iterations)?;
    gradient.set_item("record_q_history", gd.record_q)?;
    gradient.set_item("position_tolerance", gd.position_tolerance)?;
    let d = PyDict::new(py);
    d.set_item("ik", all)?;
    d.set_item("ik_batch", numeric)?;
    d.set_item("ik_gradient", gradient)?;
    Ok(d)
}
