//! Keyword arguments into the core's option structs, in one place. Every option starts
//! at the core's `Default` (a default is written once, in the core), a keyword given
//! replaces it (None counts as not given: every option that may be None defaults to
//! None), and a keyword the method does not take is a TypeError that names those it
//! does. The methods that take options receive them as `**options` and call here;
//! `options=` (a `nutarm.PlanOptions`, `TaskOptions`, `IkOptions` or
//! `GradientOptions`, `option_types.rs`) replaces
//! the core's `Default` as the start, the other keywords then replace its fields. The
//! option classes' constructors are built here too, so there is one path.

use pyo3::conversion::FromPyObjectOwned;
use pyo3::prelude::*;
use pyo3::types::PyDict;

use nutarm_core::collision::CollisionOptions;
use nutarm_core::motion::PlanOptions;
use nutarm_core::scene::Nut as CoreNut;
use nutarm_core::task::{StiffnessCheck, TaskOptions};
use nutarm_core::Error;

use crate::errors::to_py;
use crate::robot::{gravity_vector, Robot};

// The core's option structs as Python values (their methods: `option_types`), so that
// `options=` reads them here, where the keywords are read.

/// Whether the robot's links are tested against each other and the base against the
/// scene (`collision::CollisionOptions`).
#[pyclass(
    frozen,
    eq,
    from_py_object,
    module = "nutarm",
    name = "CollisionOptions"
)]
#[derive(Clone, Debug, Default, PartialEq)]
pub struct CollisionOptionsPy(pub(crate) CollisionOptions);

/// How to plan (`motion::PlanOptions`).
#[pyclass(frozen, eq, from_py_object, module = "nutarm", name = "PlanOptions")]
#[derive(Clone, Debug, Default, PartialEq)]
pub struct PlanOptionsPy(pub(crate) PlanOptions);

/// Settings of the task check (`task::TaskOptions`); `tool_axis` None is the robot's.
#[pyclass(frozen, eq, from_py_object, module = "nutarm", name = "TaskOptions")]
#[derive(Clone, Debug, Default, PartialEq)]
pub struct TaskOptionsPy {
    /// The core's options; their `tool_axis` is unused when `tool_axis` is None.
    pub(crate) options: TaskOptions,
    pub(crate) tool_axis: Option<[f64; 3]>,
}

/// The planner's keywords (`options=` and the fields of `PlanOptions` and its
/// `CollisionOptions`).
pub(crate) const PLAN: &[&str] = &[
    "options",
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

/// The collision queries' keywords (`options=` and `CollisionOptions`' fields).
pub(crate) const COLLIDE: &[&str] = &["options", "self_collision", "check_base"];

/// The collision keywords (`CollisionOptions`' fields): the queries' less `options=`.
pub(crate) const COLLISION: &[&str] = fields(COLLIDE);

/// The task check's keywords inside a plan: its gravity and its own resolution (the
/// collision options are the plan's).
pub(crate) const PLAN_TASK: &[&str] = &["gravity", "task_resolution"];

/// The task check's keywords (`options=` and `TaskOptions`' fields).
pub(crate) const TASK: &[&str] = &[
    "options",
    "tool_axis",
    "gravity",
    "resolution",
    "self_collision",
    "check_base",
    "seeds",
    "method",
    "stiffness",
];

/// The keywords of the `PlanOptions` constructor: the planner's less `options=`.
pub(crate) const PLAN_FIELDS: &[&str] = fields(PLAN);

/// The keywords of the `TaskOptions` constructor: the task check's less `options=`.
pub(crate) const TASK_FIELDS: &[&str] = fields(TASK);

/// `group` less its first keyword, `options=`.
const fn fields(group: &'static [&'static str]) -> &'static [&'static str] {
    match group.split_first() {
        Some((_, rest)) => rest,
        None => group,
    }
}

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
        "i64" => "a whole number",
        "core::option::Option<alloc::vec::Vec<f64>>" => "a sequence of real numbers",
        "f64" | "core::option::Option<f64>" => "a real number",
        "bool" => "True or False",
        "[f64; 3]" | "core::option::Option<[f64; 3]>" => "three real numbers",
        "alloc::string::String" => "text",
        name if name.ends_with("PlanOptionsPy") => "a nutarm.PlanOptions",
        name if name.ends_with("CollisionOptionsPy") => "a nutarm.CollisionOptions",
        name if name.ends_with("TaskOptionsPy") => "a nutarm.TaskOptions",
        name if name.ends_with("IkOptionsPy") => "a nutarm.IkOptions",
        name if name.ends_with("GradientOptionsPy") => "a nutarm.GradientOptions",
        _ => "a value of its kind",
    }
}

/// The planner's options: `options=` or the core's default, with the keywords given.
pub(crate) fn plan(kw: &Keywords<'_, '_>) -> PyResult<PlanOptions> {
    plan_over(kw, kw.or("options", PlanOptionsPy::default())?.0)
}

/// `d` with the planner's keywords given.
pub(crate) fn plan_over(kw: &Keywords<'_, '_>, d: PlanOptions) -> PyResult<PlanOptions> {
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

/// The collision queries' options: `options=` or the core's default, with the
/// keywords given.
pub(crate) fn collision_query(kw: &Keywords<'_, '_>) -> PyResult<CollisionOptions> {
    collision(kw, kw.or("options", CollisionOptionsPy::default())?.0)
}

/// `d` with the collision keywords given.
pub(crate) fn collision(kw: &Keywords<'_, '_>, d: CollisionOptions) -> PyResult<CollisionOptions> {
    Ok(CollisionOptions {
        self_collision: kw.or("self_collision", d.self_collision)?,
        check_base: kw.or("check_base", d.check_base)?,
    })
}

/// The `gravity` keyword as a vector (a number is m/s² along −z), or `d`.
fn gravity(kw: &Keywords<'_, '_>, d: [f64; 3]) -> PyResult<[f64; 3]> {
    match kw.value("gravity")? {
        Some(g) => gravity_vector(Some(&g)),
        None => Ok(d),
    }
}

/// The task check inside a plan: `robot`'s defaults with the plan's collision options,
/// `gravity` and `task_resolution`.
pub(crate) fn plan_task(
    robot: &Robot,
    kw: &Keywords<'_, '_>,
    plan: &PlanOptions,
) -> PyResult<TaskOptions> {
    let d = TaskOptions::for_model(&robot.model);
    Ok(TaskOptions {
        gravity: gravity(kw, d.gravity)?,
        resolution: kw.or("task_resolution", d.resolution)?,
        collision: plan.collision,
        ..d
    })
}

/// The task check's options: `options=` or the core's default with the keywords
/// given, on `robot`'s tool axis unless one is given.
pub(crate) fn task(robot: &Robot, kw: &Keywords<'_, '_>) -> PyResult<TaskOptions> {
    let t = task_over(kw, kw.or("options", TaskOptionsPy::default())?)?;
    Ok(TaskOptions {
        tool_axis: t.tool_axis.unwrap_or_else(|| robot.model.tool_axis()),
        ..t.options
    })
}

/// The task check's `method` keyword: its names and `TaskOptions::closed_form`.
const METHODS: [(&str, bool); 2] = [("auto", true), ("numeric", false)];

/// The `method` name of `closed_form`.
pub(crate) fn method_name(closed_form: bool) -> &'static str {
    METHODS
        .iter()
        .find(|(_, c)| *c == closed_form)
        .map_or("auto", |m| m.0)
}

/// `d` with the task check's keywords given.
pub(crate) fn task_over(kw: &Keywords<'_, '_>, d: TaskOptionsPy) -> PyResult<TaskOptionsPy> {
    let closed_form = match kw.value("method")? {
        None => d.options.closed_form,
        Some(_) => {
            let name = kw.or("method", String::new())?;
            match METHODS.iter().find(|(n, _)| *n == name) {
                Some(&(_, closed_form)) => closed_form,
                None => {
                    return Err(to_py(Error::UnknownChoice {
                        name: "method".into(),
                        value: name,
                        choices: "\"auto\" (the closed form where the arm has one) or \"numeric\"",
                    }))
                }
            }
        }
    };
    let stiffness = match kw.value("stiffness")? {
        None => d.options.stiffness,
        Some(s) => stiffness_check(Some(&s))?,
    };
    let o = d.options;
    Ok(TaskOptionsPy {
        tool_axis: kw.or("tool_axis", d.tool_axis)?,
        options: TaskOptions {
            gravity: gravity(kw, o.gravity)?,
            resolution: kw.or("resolution", o.resolution)?,
            collision: collision(kw, o.collision)?,
            seeds: kw.or("seeds", o.seeds)?,
            closed_form,
            stiffness,
            ..o
        },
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

/// The defaults that the signatures of `check_task`, `check_tasks` and the collision
/// queries document, from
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
    check.set_item("method", method_name(t.closed_form))?;
    let many = check.copy()?;
    many.set_item("torque", n.torque)?;
    many.set_item("push", n.push)?;
    many.set_item("tolerance", n.tolerance)?;
    many.set_item("standoff", n.standoff)?;
    many.set_item("seat", n.seat)?;
    let d = PyDict::new(py);
    d.set_item("check_task", check)?;
    d.set_item("check_tasks", many)?;
    let c = CollisionOptions::default();
    for query in ["collides", "distance", "contacts"] {
        let q = PyDict::new(py);
        q.set_item("self_collision", c.self_collision)?;
        q.set_item("check_base", c.check_base)?;
        d.set_item(query, q)?;
    }
    Ok(d)
}
/// The `stiffness=` argument: None or False (off), True (the core's default play), or
/// a mapping with `play` (m) and/or `tilt` (rad), the rest the default.
pub(crate) fn stiffness_check(arg: Option<&Bound<'_, PyAny>>) -> PyResult<Option<StiffnessCheck>> {
    let Some(arg) = arg.filter(|a| !a.is_none()) else {
        return Ok(None);
    };
    if let Ok(on) = arg.extract::<bool>() {
        return Ok(on.then(StiffnessCheck::default));
    }
    let d = StiffnessCheck::default();
    let get = |key: &str, default: f64| -> PyResult<f64> {
        match arg.get_item(key) {
            Ok(v) => v.extract(),
            Err(e) if e.is_instance_of::<pyo3::exceptions::PyKeyError>(arg.py()) => Ok(default),
            Err(e) => Err(e),
        }
    };
    Ok(Some(StiffnessCheck {
        play: get("play", d.play)?,
        tilt: get("tilt", d.tilt)?,
    }))
}

// The keywords of the dynamics, IK, build, scene and placement methods, each group
// building a core option struct from its `Default` as the task's and the planner's do.
mod groups;
mod ik;
pub(crate) use groups::*;
pub(crate) use ik::*;
