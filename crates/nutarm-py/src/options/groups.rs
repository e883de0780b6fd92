//! The keyword groups of the dynamics, build, scene and placement methods (the IK's
//! are in `ik.rs`): each builds its core option struct from the core's `Default`
//! through `Keywords`, and `groups_defaults` reports those defaults for the stubs test.

use pyo3::conversion::FromPyObjectOwned;
use pyo3::prelude::*;
use pyo3::types::{PyDict, PyTuple};

use nutarm_core::advice::AdviceOptions;
use nutarm_core::build::{DhOptions, NutArmParams};
use nutarm_core::model::TubeSection;
use nutarm_core::place::PlaceOptions;
use nutarm_core::scene::Nut;
use nutarm_core::task::TaskOptions;

use nutarm_core::algo::capability::CapabilityOptions;
use nutarm_core::algo::dynamics::wrenches::WrenchFrame;
use nutarm_core::algo::Frame;
use nutarm_core::Error;

use super::Keywords;
use crate::build::joint_options;
use crate::convert::read_pose;
use crate::dynamics::LimitLists;
use crate::errors::to_py;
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

/// The value of a keyword the method requires (it has no default).
fn required<'py, T: FromPyObjectOwned<'py>>(
    kw: &Keywords<'_, 'py>,
    name: &'static str,
) -> PyResult<T> {
    match kw.or::<Option<T>>(name, None)? {
        Some(v) => Ok(v),
        None => Err(to_py(Error::WrongType {
            what: format!("{}() keyword '{name}'", kw.method),
            expected: "given (it has no default)",
            got: "nothing".into(),
        })),
    }
}

/// A beam's tube section (`TubeSection`): the outer diameter and the moduli are
/// required, the inner diameter is a solid rod's unless given.
pub(crate) const TUBE: &[&str] = &[
    "outer_diameter",
    "inner_diameter",
    "youngs_modulus",
    "shear_modulus",
];

pub(crate) fn tube(kw: &Keywords<'_, '_>) -> PyResult<TubeSection> {
    let d = TubeSection::solid(
        required(kw, "outer_diameter")?,
        required(kw, "youngs_modulus")?,
        required(kw, "shear_modulus")?,
    );
    Ok(TubeSection {
        inner_diameter: kw.or("inner_diameter", d.inner_diameter)?,
        ..d
    })
}

/// A tube's moduli (`with_tubes`'), steel's unless given.
pub(crate) const MODULI: &[&str] = &["youngs_modulus", "shear_modulus"];

/// `d` with the moduli given.
pub(crate) fn moduli(kw: &Keywords<'_, '_>, d: TubeSection) -> PyResult<TubeSection> {
    Ok(TubeSection {
        youngs_modulus: kw.or("youngs_modulus", d.youngs_modulus)?,
        shear_modulus: kw.or("shear_modulus", d.shear_modulus)?,
        ..d
    })
}

/// A nut's fields after its name, position and axis, in the order `add_nut` takes
/// them by position (`Nut`'s).
pub(crate) const NUT: &[&str] = &["torque", "push", "tolerance", "standoff", "seat"];

/// `add_nut`'s keyword-only field.
pub(crate) const NUT_BREAKAWAY: &[&str] = &["breakaway"];

/// `d` (a nut at its position and axis) with the fields given, each `Nut`'s default
/// unless given.
pub(crate) fn nut(kw: &Keywords<'_, '_>, d: Nut) -> PyResult<Nut> {
    let n = super::shared_nut(kw, &d.name, d.position, d.axis)?;
    Ok(Nut {
        breakaway: kw.or("breakaway", n.breakaway)?,
        ..n
    })
}

/// `options` with `args`, the arguments after a method's `before` named ones given by
/// position, under the names they take in order (`names`); each given once.
pub(crate) fn by_position<'py>(
    method: &'static str,
    before: usize,
    names: &[&'static str],
    args: &Bound<'py, PyTuple>,
    options: Option<&Bound<'py, PyDict>>,
) -> PyResult<Option<Bound<'py, PyDict>>> {
    if args.is_empty() {
        return Ok(options.cloned());
    }
    if args.len() > names.len() {
        return Err(to_py(Error::WrongType {
            what: format!("{method}()'s positional arguments"),
            expected: "at most the named ones and the fields after them",
            got: format!("{} arguments", before + args.len()),
        }));
    }
    let all = match options {
        Some(d) => d.copy()?,
        None => PyDict::new(args.py()),
    };
    for (name, value) in names.iter().zip(args.iter()) {
        if all.contains(*name)? {
            return Err(to_py(Error::WrongType {
                what: format!("{method}() argument '{name}'"),
                expected: "given once, by position or by keyword",
                got: "both".into(),
            }));
        }
        all.set_item(*name, value)?;
    }
    Ok(Some(all))
}

/// A capability map's grid, bolt directions and tolerance (`CapabilityOptions`).
pub(crate) const CAPABILITY: &[&str] = &["resolution", "directions", "tolerance"];

pub(crate) fn capability(kw: &Keywords<'_, '_>) -> PyResult<CapabilityOptions> {
    let d = CapabilityOptions::default();
    Ok(CapabilityOptions {
        resolution: kw.or("resolution", d.resolution)?,
        directions: kw.or("directions", d.directions)?,
        tolerance: kw.or("tolerance", d.tolerance)?,
    })
}

/// Base placement's grid (`PlaceOptions`), with `robot`'s task options.
pub(crate) const PLACE: &[&str] = &["region", "z", "resolution", "yaws"];

pub(crate) fn place(robot: &Robot, kw: &Keywords<'_, '_>) -> PyResult<PlaceOptions> {
    let d = PlaceOptions::default();
    Ok(PlaceOptions {
        region: kw.or("region", d.region)?,
        z: kw.or("z", d.z)?,
        resolution: kw.or("resolution", d.resolution)?,
        yaws: kw.or("yaws", d.yaws)?,
        task: TaskOptions::for_model(&robot.model),
    })
}

/// The advice's base search (`AdviceOptions`) and the task's stiffness check.
pub(crate) const ADVICE: &[&str] = &["base_radius", "base_resolution", "base_yaws", "stiffness"];

pub(crate) fn advice(robot: &Robot, kw: &Keywords<'_, '_>) -> PyResult<AdviceOptions> {
    let d = AdviceOptions::default();
    let task = TaskOptions {
        stiffness: crate::options::stiffness_check(kw.value("stiffness")?.as_ref())?,
        ..TaskOptions::for_model(&robot.model)
    };
    Ok(AdviceOptions {
        base_radius: kw.or("base_radius", d.base_radius)?,
        base_resolution: kw.or("base_resolution", d.base_resolution)?,
        base_yaws: kw.or("base_yaws", d.base_yaws)?,
        task,
        ..d
    })
}

/// Effort, velocity and acceleration limits, one per joint (`nut_arm`'s).
pub(crate) const MOTION_LIMITS: &[&str] = &["efforts", "velocities", "accelerations"];

pub(crate) fn motion_limits(kw: &Keywords<'_, '_>) -> PyResult<LimitLists> {
    Ok(LimitLists {
        efforts: kw.or("efforts", None)?,
        velocities: kw.or("velocities", None)?,
        accelerations: kw.or("accelerations", None)?,
    })
}

/// `nut_arm`'s position limits, slider travel and wrist.
pub(crate) const NUT_ARM: &[&str] = &["limits", "travel", "wrist"];

/// A DH table's offsets, angle unit, tool and bodies (`from_dh`).
pub(crate) const DH: &[&str] = &["offsets", "degrees", "tool", "masses"];

/// A built chain's joint names and position limits (`JointOptions`).
pub(crate) const JOINTS: &[&str] = &["names", "limits"];

/// How `from_dh` reads its table (`DhOptions`), from the core's defaults.
pub(crate) fn dh(kw: &Keywords<'_, '_>) -> PyResult<DhOptions> {
    let d = DhOptions::default();
    let tool = kw.value("tool")?;
    let limits = kw.value("limits")?;
    Ok(DhOptions {
        offsets: kw.or("offsets", d.offsets)?,
        degrees: kw.or("degrees", d.degrees)?,
        tool: tool.map_or(Ok(d.tool), |t| read_pose(&t, "tool"))?,
        joints: joint_options(kw.or("names", None)?, limits.as_ref())?,
    })
}

/// The defaults of the methods whose options these groups and the IK's build, by
/// method and keyword, from the core (the stubs test checks `_core.pyi` against them).
pub(crate) fn groups_defaults<'py>(py: Python<'py>) -> PyResult<Bound<'py, PyDict>> {
    let dynamics = PyDict::new(py);
    dynamics.set_item("frame", Frame::default().name())?;
    dynamics.set_item("limits", LimitPolicy::default().name())?;
    let d = super::ik::ik_defaults(py)?;
    d.set_item("inverse_dynamics", dynamics.copy()?)?;
    d.set_item("bearing_loads", dynamics.copy()?)?;
    dynamics.set_item("wrench_frame", WrenchFrame::default().name())?;
    d.set_item("joint_wrenches", dynamics)?;
    let a = AdviceOptions::default();
    let advise = PyDict::new(py);
    advise.set_item("base_radius", a.base_radius)?;
    advise.set_item("base_resolution", a.base_resolution)?;
    advise.set_item("base_yaws", a.base_yaws)?;
    d.set_item("advise", advise)?;
    let c = CapabilityOptions::default();
    let capability = PyDict::new(py);
    capability.set_item("resolution", c.resolution)?;
    capability.set_item("directions", c.directions)?;
    capability.set_item("tolerance", c.tolerance)?;
    d.set_item("capability_map", capability)?;
    let beam = PyDict::new(py);
    beam.set_item(
        "inner_diameter",
        TubeSection::solid(1.0, 1.0, 1.0).inner_diameter,
    )?;
    d.set_item("with_beam", beam)?;
    let steel = TubeSection::steel(1.0, 0.0);
    let tubes = PyDict::new(py);
    tubes.set_item("youngs_modulus", steel.youngs_modulus)?;
    tubes.set_item("shear_modulus", steel.shear_modulus)?;
    d.set_item("with_tubes", tubes)?;
    let n = Nut::new("", [0.0; 3], [1.0, 0.0, 0.0]);
    let nut = PyDict::new(py);
    for (name, value) in NUT
        .iter()
        .zip([n.torque, n.push, n.tolerance, n.standoff, n.seat])
    {
        nut.set_item(*name, value)?;
    }
    nut.set_item("breakaway", n.breakaway)?;
    d.set_item("Scene.add_nut", nut)?;
    let arm = NutArmParams::default();
    let nut_arm = PyDict::new(py);
    nut_arm.set_item("lengths", PyTuple::new(py, arm.lengths)?)?;
    nut_arm.set_item("masses", PyTuple::new(py, arm.masses)?)?;
    d.set_item("_core.nut_arm", nut_arm)?;
    let from_dh = PyDict::new(py);
    from_dh.set_item("degrees", DhOptions::default().degrees)?;
    d.set_item("Robot.from_dh", from_dh)?;
    // The Python wrapper `nutarm.place` repeats these in its signature for help().
    let p = PlaceOptions::default();
    let place = PyDict::new(py);
    place.set_item("z", p.z)?;
    place.set_item("resolution", p.resolution)?;
    place.set_item("yaws", p.yaws)?;
    d.set_item("nutarm.place", place)?;
    Ok(d)
}
