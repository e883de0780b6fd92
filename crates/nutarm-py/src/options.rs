//! Keyword arguments into the core's option structs, in one place. Every option starts
//! at the core's `Default` (a default is written once, in the core), a keyword given
//! replaces it (None counts as not given: every option that may be None defaults to
//! None), and a keyword the method does not take is a TypeError that names those it
//! does. The methods that take options receive them as `**options` and call here.

use pyo3::conversion::FromPyObjectOwned;
use pyo3::prelude::*;
use pyo3::types::PyDict;

use nutarm_core::collision::CollisionOptions;
use nutarm_core::motion::PlanOptions;
use nutarm_core::scene::Nut as CoreNut;
use nutarm_core::task::TaskOptions;
use nutarm_core::Error;

use crate::errors::to_py;
use crate::robot::{gravity_vector, Robot};

/// The planner's keywords (the fields of `PlanOptions` and its `CollisionOptions`).
pub(crate) const PLAN: &[&str] = &[
    "seed",
    "resolution",
    "step",
    "max_iterations",
    "max_time",
    "shortcut_rounds",
    "self_collision",
    "check_base",
    "single_joint_samples",
    "dynamic_domain",
    "keep_blocked_part",
];

/// The task check's keywords inside a plan: its gravity and its own resolution (the
/// collision options are the plan's).
pub(crate) const PLAN_TASK: &[&str] = &["gravity", "task_resolution"];

/// The task check's keywords (`TaskOptions`).
pub(crate) const TASK: &[&str] = &[
    "tool_axis",
    "gravity",
    "resolution",
    "self_collision",
    "check_base",
    "seeds",
    "method",
    "stiffness",
];

/// The fields `check_tasks` shares among nuts given as arrays (`Nut`'s).
pub(crate) const SHARED_NUT: &[&str] = &[
    "positions",
    "axes",
    "torque",
    "push",
    "tolerance",
    "standoff",
    "seat",
];

/// A method's keyword arguments, checked against the names it takes.
pub(crate) struct Keywords<'a, 'py> {
    method: &'static str,
    given: Option<&'a Bound<'py, PyDict>>,
}

impl<'a, 'py> Keywords<'a, 'py> {
    /// `given` for `method`, which takes the keywords of `groups`.
    pub(crate) fn new(
        method: &'static str,
        given: Option<&'a Bound<'py, PyDict>>,
        groups: &[&[&'static str]],
    ) -> PyResult<Self> {
        let known = || groups.iter().flat_map(|g| g.iter()).copied();
        for key in given.iter().flat_map(|d| d.keys()) {
            let name: String = key.extract()?;
            if !known().any(|k| k == name) {
                return Err(to_py(Error::UnknownKeyword {
                    method,
                    name,
                    known: known().map(String::from).collect(),
                }));
            }
        }
        Ok(Keywords { method, given })
    }

    /// The value given for `name`, if one was (None counts as not given).
    pub(crate) fn value(&self, name: &str) -> PyResult<Option<Bound<'py, PyAny>>> {
        let Some(d) = self.given else {
            return Ok(None);
        };
        Ok(d.get_item(name)?.filter(|v| !v.is_none()))
    }

    /// The value given for `name` as a `T`, or `default`.
    pub(crate) fn or<T: FromPyObjectOwned<'py>>(
        &self,
        name: &'static str,
        default: T,
    ) -> PyResult<T> {
        match self.value(name)? {
            None => Ok(default),
            Some(v) => v.extract::<T>().map_err(|_| {
                to_py(Error::WrongType {
                    what: format!("{}() keyword '{name}'", self.method),
                    expected: expected::<T>(),
                    got: v.repr().map_or_else(|_| "?".into(), |r| r.to_string()),
                })
            }),
        }
    }
}

/// What a keyword of type `T` takes, in words.
fn expected<T>() -> &'static str {
    match std::any::type_name::<T>() {
        "u64" | "usize" => "a whole number ≥ 0",
        "f64" | "core::option::Option<f64>" => "a real number",
        "bool" => "True or False",
        "[f64; 3]" | "core::option::Option<[f64; 3]>" => "three real numbers",
        "alloc::string::String" => "text",
        _ => "a value of its kind",
    }
}

/// The planner's options.
pub(crate) fn plan(kw: &Keywords<'_, '_>) -> PyResult<PlanOptions> {
    let d = PlanOptions::default();
    Ok(PlanOptions {
        seed: kw.or("seed", d.seed)?,
        resolution: kw.or("resolution", d.resolution)?,
        step: kw.or("step", d.step)?,
        max_iterations: kw.or("max_iterations", d.max_iterations)?,
        max_time: kw.or("max_time", d.max_time)?,
        shortcut_rounds: kw.or("shortcut_rounds", d.shortcut_rounds)?,
        collision: collision(kw, d.collision)?,
        single_joint_samples: kw.or("single_joint_samples", d.single_joint_samples)?,
        dynamic_domain: kw.or("dynamic_domain", d.dynamic_domain)?,
        keep_blocked_part: kw.or("keep_blocked_part", d.keep_blocked_part)?,
    })
}

fn collision(kw: &Keywords<'_, '_>, d: CollisionOptions) -> PyResult<CollisionOptions> {
    Ok(CollisionOptions {
        self_collision: kw.or("self_collision", d.self_collision)?,
        check_base: kw.or("check_base", d.check_base)?,
    })
}

/// The task check inside a plan: `robot`'s defaults with the plan's collision options,
/// `gravity` and `task_resolution`.
pub(crate) fn plan_task(robot: &Robot, kw: &Keywords<'_, '_>) -> PyResult<TaskOptions> {
    let d = TaskOptions::for_model(&robot.model);
    Ok(TaskOptions {
        gravity: gravity_vector(kw.value("gravity")?.as_ref())?,
        resolution: kw.or("task_resolution", d.resolution)?,
        collision: collision(kw, d.collision)?,
        ..d
    })
}

/// The task check's options, `robot`'s tool axis unless `tool_axis` is given.
pub(crate) fn task(robot: &Robot, kw: &Keywords<'_, '_>) -> PyResult<TaskOptions> {
    let d = TaskOptions::for_model(&robot.model);
    let closed_form = match kw.or("method", "auto".to_string())?.as_str() {
        "auto" => true,
        "numeric" => false,
        other => {
            return Err(to_py(Error::UnknownChoice {
                name: "method".into(),
                value: other.into(),
                choices: "\"auto\" (the closed form where the arm has one) or \"numeric\"",
            }))
        }
    };
    Ok(TaskOptions {
        tool_axis: kw.or("tool_axis", d.tool_axis)?,
        gravity: gravity_vector(kw.value("gravity")?.as_ref())?,
        resolution: kw.or("resolution", d.resolution)?,
        collision: collision(kw, d.collision)?,
        seeds: kw.or("seeds", d.seeds)?,
        closed_form,
        stiffness: crate::task::stiffness_check(kw.value("stiffness")?.as_ref())?,
        ..d
    })
}

/// A nut at `position` along `axis` named `name`, with the fields `check_tasks` shares
/// among nuts given as arrays, each the core's `Nut` default unless given.
pub(crate) fn shared_nut(
    kw: &Keywords<'_, '_>,
    name: &str,
    position: [f64; 3],
    axis: [f64; 3],
) -> PyResult<CoreNut> {
    let d = CoreNut::new(name, position, axis);
    Ok(CoreNut {
        torque: kw.or("torque", d.torque)?,
        push: kw.or("push", d.push)?,
        tolerance: kw.or("tolerance", d.tolerance)?,
        standoff: kw.or("standoff", d.standoff)?,
        seat: kw.or("seat", d.seat)?,
        ..d
    })
}

/// The defaults that the signatures of `check_task` and `check_tasks` document, from
/// the core (the stubs test checks `_core.pyi` against them).
pub(crate) fn defaults<'py>(py: Python<'py>) -> PyResult<Bound<'py, PyDict>> {
    let (t, n) = (
        TaskOptions::default(),
        CoreNut::new("", [0.0; 3], [1.0, 0.0, 0.0]),
    );
    let check = PyDict::new(py);
    check.set_item("resolution", t.resolution)?;
    check.set_item("self_collision", t.collision.self_collision)?;
    check.set_item("check_base", t.collision.check_base)?;
    check.set_item("seeds", t.seeds)?;
    check.set_item("method", if t.closed_form { "auto" } else { "numeric" })?;
    let many = check.copy()?;
    many.set_item("torque", n.torque)?;
    many.set_item("push", n.push)?;
    many.set_item("tolerance", n.tolerance)?;
    many.set_item("standoff", n.standoff)?;
    many.set_item("seat", n.seat)?;
    let d = PyDict::new(py);
    d.set_item("check_task", check)?;
    d.set_item("check_tasks", many)?;
    Ok(d)
}

/// The planner's defaults that the Python wrappers' signatures (`nutarm.motion.plan`,
/// `plan_task`, `nutarm.job.plan_job`) repeat; a test checks them against these.
pub(crate) fn plan_defaults<'py>(py: Python<'py>) -> PyResult<Bound<'py, PyDict>> {
    let p = PlanOptions::default();
    let plan = PyDict::new(py);
    plan.set_item("seed", p.seed)?;
    plan.set_item("resolution", p.resolution)?;
    plan.set_item("step", p.step)?;
    plan.set_item("max_iterations", p.max_iterations)?;
    plan.set_item("max_time", p.max_time)?;
    plan.set_item("shortcut_rounds", p.shortcut_rounds)?;
    plan.set_item("self_collision", p.collision.self_collision)?;
    plan.set_item("check_base", p.collision.check_base)?;
    Ok(plan)
}

// The keywords of the dynamics, IK, build, scene and placement methods, each group
// building a core option struct from its `Default` as the task's and the planner's do.
mod groups;
pub(crate) use groups::*;
