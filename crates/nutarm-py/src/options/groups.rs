//! The keyword groups of the dynamics, IK, build, scene and placement methods: each
//! builds its core option struct from the core's `Default` through `Keywords`, and
//! `defaults` reports those defaults for the stubs test.

use pyo3::prelude::*;
use pyo3::types::PyDict;

use nutarm_core::algo::dynamics::wrenches::WrenchFrame;
use nutarm_core::algo::ik::rrpr::seed_descent::{GradientOptions, GradientStop};
use nutarm_core::algo::ik::IkOptions;
use nutarm_core::algo::Frame;
use nutarm_core::Error;

use super::Keywords;
use crate::errors::to_py;
use crate::ik::{count, vec3};
use crate::robot::{LimitPolicy, Robot};

/// A choice keyword (`frame="space"`) parsed by the core's `FromStr`, its `Default`
/// when not given.
pub(crate) fn choice<T>(kw: &Keywords<'_, '_>, name: &'static str) -> PyResult<T>
where
    T: std::str::FromStr<Err = Error> + Default,
{
    match kw.or::<Option<String>>(name, None)? {
        None => Ok(T::default()),
        Some(s) => s.parse().map_err(to_py),
    }
}

/// A count keyword as usize, `default` when not given; a negative one is an error
/// naming it.
fn counted(kw: &Keywords<'_, '_>, name: &'static str, default: usize) -> PyResult<usize> {
    count(name, kw.or(name, default as i64)?)
}

/// The dynamics' keywords: the tool's `wrench` on its environment, the `frame` it is
/// given in (as for `jacobian`) and the joint-limit policy for q.
pub(crate) const DYNAMICS: &[&str] = &["wrench", "frame", "limits"];

/// `joint_wrenches`' frame of its output.
pub(crate) const WRENCH_FRAME: &[&str] = &["wrench_frame"];

/// The dynamics' options (`DYNAMICS`); the wrench stays Python's until it is read per row.
pub(crate) struct Dynamics<'py> {
    pub wrench: Option<Bound<'py, PyAny>>,
    pub frame: Frame,
    pub limits: LimitPolicy,
}

pub(crate) fn dynamics<'py>(kw: &Keywords<'_, 'py>) -> PyResult<Dynamics<'py>> {
    let limits = match kw.or::<Option<String>>("limits", None)? {
        None => LimitPolicy::default(),
        Some(s) => LimitPolicy::parse(&s)?,
    };
    Ok(Dynamics {
        wrench: kw.value("wrench")?,
        frame: choice(kw, "frame")?,
        limits,
    })
}

/// The numeric IK's keywords (`IkOptions` but `all_solutions`, which only `ik` takes).
pub(crate) const IK: &[&str] = &[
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

/// The numeric IK's options, `robot`'s tool axis unless `tool_axis` is given.
pub(crate) fn ik(robot: &Robot, kw: &Keywords<'_, '_>) -> PyResult<IkOptions> {
    let d = IkOptions::default();
    let tool_axis = vec3(kw.or("tool_axis", None)?, "tool_axis")?;
    Ok(IkOptions {
        position_tolerance: kw.or("position_tolerance", d.position_tolerance)?,
        orientation_tolerance: kw.or("orientation_tolerance", d.orientation_tolerance)?,
        max_iterations: counted(kw, "max_iterations", d.max_iterations)?,
        restarts: counted(kw, "restarts", d.restarts)?,
        seed: counted(kw, "seed", d.seed as usize)? as u64,
        tool_axis: tool_axis.unwrap_or(robot.model.tool_axis()),
        all_solutions: kw.or("all_solutions", d.all_solutions)?,
    })
}

/// The seed's gradient descent's keywords (`GradientOptions`).
pub(crate) const GRADIENT: &[&str] = &[
    "rate",
    "threshold",
    "gradient_stop",
    "max_iterations",
    "record_q_history",
    "position_tolerance",
];

pub(crate) fn gradient(kw: &Keywords<'_, '_>) -> PyResult<GradientOptions> {
    let d = GradientOptions::default();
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

/// The defaults of the methods whose options these groups build, by method and
/// keyword, from the core (the stubs test checks `_core.pyi` against them).
pub(crate) fn groups_defaults<'py>(py: Python<'py>) -> PyResult<Bound<'py, PyDict>> {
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
    let dynamics = PyDict::new(py);
    dynamics.set_item("frame", Frame::default().name())?;
    dynamics.set_item("limits", LimitPolicy::default().name())?;
    let d = PyDict::new(py);
    d.set_item("ik", all)?;
    d.set_item("ik_batch", numeric)?;
    d.set_item("ik_gradient", gradient)?;
    d.set_item("inverse_dynamics", dynamics.copy()?)?;
    d.set_item("bearing_loads", dynamics.copy()?)?;
    dynamics.set_item("wrench_frame", WrenchFrame::default().name())?;
    d.set_item("joint_wrenches", dynamics)?;
    Ok(d)
}
