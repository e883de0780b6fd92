//! Doors in: `Robot.from_poe`, `Robot.from_dh`, `nut_arm()`, and their bodies.

use pyo3::prelude::*;
use pyo3::types::{PyDict, PyString};

use nutarm_core::build::model_file::body_at_home;
use nutarm_core::build::{self, DhConvention, DhJoint, DhRow, JointOptions, NutArmParams};
use nutarm_core::error::Counted;
use nutarm_core::{Body, Error, Inertia, Model};

use crate::convert::{check_finite, leading_shape, read, read_pose};
use crate::description_types::{BodyPy, PointMassPy};
use crate::errors::{to_py, OrPy};
use crate::options::{self as opts, Keywords};
use crate::robot::Robot;

/// Reads rows of `n` numbers as a (k, n) array.
fn read_rows(
    obj: &Bound<'_, PyAny>,
    n: usize,
    what: &str,
    expected: &str,
) -> PyResult<Vec<Vec<f64>>> {
    let v = read(obj, what)?;
    let shape = v.shape();
    let lead = leading_shape(&shape, n, what, expected)?;
    if lead.len() != 1 {
        return Err(to_py(Error::ArrayShape {
            what: what.into(),
            got: shape,
            needs: format!(": give a list of rows, (k, {n})"),
        }));
    }
    check_finite(v.as_slice(), n, &lead, what)?;
    Ok(v.as_slice().chunks_exact(n).map(<[f64]>::to_vec).collect())
}

pub(crate) fn joint_options(
    names: Option<Vec<String>>,
    limits: Option<&Bound<'_, PyAny>>,
) -> PyResult<JointOptions> {
    let limits = match limits {
        None => None,
        Some(l) => {
            let v = read(l, "limits")?;
            let lead = leading_shape(&v.shape(), 2, "limits", "give [lower, upper] per joint")?;
            if lead.len() != 1 {
                return Err(to_py(Error::ArrayShape {
                    what: "limits".into(),
                    got: v.shape(),
                    needs: ": give (dof, 2)".into(),
                }));
            }
            if let Some(k) = v.as_slice().iter().position(|x| x.is_nan()) {
                return Err(to_py(Error::NonFinite {
                    what: format!("limits[{}, {}]", k / 2, k % 2),
                    value: f64::NAN,
                }));
            }
            Some(v.as_slice().chunks_exact(2).map(|r| [r[0], r[1]]).collect())
        }
    };
    Ok(JointOptions { names, limits })
}

/// A body as Python gives it: (link, kg, centre of mass) or (link, kg, centre of mass,
/// 3×3 rotational inertia about it in kg·m²), or a `PointMass` or `Body` as `masses`
/// and `inertias` report them, in the frame the caller names.
#[derive(FromPyObject)]
pub(crate) enum MassSpec {
    Body(usize, f64, [f64; 3], [[f64; 3]; 3]),
    Point(usize, f64, [f64; 3]),
    Reported(PointMassPy),
    Rigid(BodyPy),
}

impl MassSpec {
    fn link_and_inertia(self) -> (usize, Inertia) {
        match self {
            MassSpec::Body(link, mass, com, rotational) => (
                link,
                Inertia {
                    mass,
                    com,
                    rotational,
                },
            ),
            MassSpec::Point(link, mass, com) => (link, Inertia::point(mass, com)),
            MassSpec::Reported(PointMassPy(m)) => (m.link, Inertia::point(m.mass, m.com)),
            MassSpec::Rigid(BodyPy(b)) => (b.link, b.inertia),
        }
    }
}

/// Attaches bodies given in the base frame with the arm at home.
fn with_masses(model: Model, masses: Option<Vec<MassSpec>>) -> PyResult<Model> {
    let Some(masses) = masses else {
        return Ok(model);
    };
    let bodies: Vec<Body> = masses
        .into_iter()
        .map(|m| {
            let (link, home) = m.link_and_inertia();
            body_at_home(&model, link, &home).or_py()
        })
        .collect::<PyResult<_>>()?;
    model.with_bodies(bodies).or_py()
}

/// The same chain with other position limits, one [lower, upper] per joint; the joints
/// are validated again (lower ≤ upper) by `Model::new`.
fn with_position_limits(model: Model, rows: Vec<[f64; 2]>) -> PyResult<Model> {
    if rows.len() != model.dof() {
        return Err(to_py(Error::Shape {
            what: "limits".into(),
            got: rows.len(),
            expected: model.dof(),
            counted: Counted::JOINTS,
        }));
    }
    let joints = model
        .joints()
        .iter()
        .zip(rows)
        .map(|(j, l)| nutarm_core::Joint {
            limits: l,
            ..j.clone()
        })
        .collect();
    nutarm_core::build::chain(joints, *model.tool(), model.masses().to_vec()).or_py()
}

/// Reads DH rows: a (k, 4) array of (a, alpha, d, theta) or a list of dicts with those keys.
fn read_dh_rows(rows: &Bound<'_, PyAny>) -> PyResult<Vec<DhRow>> {
    let dicts: Option<Vec<Bound<'_, PyDict>>> = rows.extract().ok();
    let raw: Vec<Vec<f64>> = match dicts {
        Some(ds) if !ds.is_empty() => ds
            .iter()
            .enumerate()
            .map(|(i, d)| {
                ["a", "alpha", "d", "theta"]
                    .iter()
                    .map(|k| {
                        d.get_item(k)?
                            .ok_or_else(|| to_py(Error::MissingColumn { row: i, column: k }))?
                            .extract::<f64>()
                    })
                    .collect::<PyResult<Vec<f64>>>()
            })
            .collect::<PyResult<_>>()?,
        _ => read_rows(
            rows,
            4,
            "rows",
            "a DH row has 4 values (a, alpha, d, theta)",
        )?,
    };
    Ok(raw
        .into_iter()
        .map(|r| DhRow {
            a: r[0],
            alpha: r[1],
            d: r[2],
            theta: r[3],
        })
        .collect())
}

fn read_joint_types(obj: &Bound<'_, PyAny>) -> PyResult<Vec<DhJoint>> {
    let letters: Vec<String> = if let Ok(s) = obj.cast::<PyString>() {
        s.to_str()?.chars().map(String::from).collect()
    } else {
        obj.extract()?
    };
    letters.iter().map(|t| t.parse().or_py()).collect()
}

#[pymethods]
impl Robot {
    /// A chain from product-of-exponentials data (Lynch & Park): space-frame screw
    /// axes `screws` (dof, 6) as (ω, v) and the home pose `home` (4, 4) = M.
    ///
    /// ω = 0 with ‖v‖ = 1 is a prismatic joint; ‖ω‖ = 1 with ω·v = 0 revolute; ‖ω‖ = 1
    /// with pitch h = ω·v ≠ 0 helical. `limits` is (dof, 2) in rad or m (default ±∞);
    /// `masses` lists (link, kg, (x, y, z)) with the position in the base frame at home,
    /// optionally with a fourth entry: the 3×3 rotational inertia (kg·m²) about that
    /// centre of mass, in the base frame's axes at home.
    #[staticmethod]
    #[pyo3(signature = (screws, home, *, limits = None, names = None, masses = None))]
    fn from_poe(
        screws: &Bound<'_, PyAny>,
        home: &Bound<'_, PyAny>,
        limits: Option<&Bound<'_, PyAny>>,
        names: Option<Vec<String>>,
        masses: Option<Vec<MassSpec>>,
    ) -> PyResult<Robot> {
        let rows = read_rows(screws, 6, "screws", "a screw has 6 values (ω, v)")?;
        let screws: Vec<[f64; 6]> = rows.iter().map(|r| std::array::from_fn(|k| r[k])).collect();
        let home = read_pose(home, "home")?;
        let model = build::from_poe(&screws, &home, &joint_options(names, limits)?).or_py()?;
        Ok(Robot::wrap(with_masses(model, masses)?).named_source("from_poe(...)"))
    }

    /// A chain from a Denavit–Hartenberg table. `convention` is required: "standard"
    /// (Rz(θ) Tz(d) Tx(a) Rx(α)) or "modified" (Craig: Rx(α) Tx(a) Rz(θ) Tz(d), the row
    /// holding α_{i−1} and a_{i−1}). `rows` is (k, 4) of (a, alpha, d, theta) or dicts
    /// with those keys; `joint_types` a string like "RRPRF" (F: fixed row, e.g. a tool).
    ///
    /// A row's variable (θ for R, d for P) is the joint's value at q = 0; `offsets`
    /// (one per moving joint) may give those instead, with the row's variable left 0.
    /// `degrees=True` reads alpha, theta and offsets of revolute joints in degrees.
    #[staticmethod]
    #[pyo3(signature = (rows, *, convention, joint_types, **options))]
    fn from_dh(
        rows: &Bound<'_, PyAny>,
        convention: &str,
        joint_types: &Bound<'_, PyAny>,
        options: Option<&Bound<'_, PyDict>>,
    ) -> PyResult<Robot> {
        let kw = Keywords::new("from_dh", options, &[opts::DH, opts::JOINTS])?;
        let source = format!("from_dh(convention='{convention}', ...)");
        let convention: DhConvention = convention.parse().or_py()?;
        let (types, rows) = (read_joint_types(joint_types)?, read_dh_rows(rows)?);
        let (options, masses) = (opts::dh(&kw)?, kw.or("masses", None)?);
        let model = build::from_dh_table(rows, convention, &types, &options).or_py()?;
        Ok(Robot::wrap(with_masses(model, masses)?).named_source(source))
    }

    /// The same chain with these bodies instead of its own: a list of (link, kg,
    /// (x, y, z)) or (link, kg, (x, y, z), 3×3 kg·m² about the centre), given in the base frame with the arm at home
    /// (`frame="home"`) or in the link's own frame (`frame="link"`, as `masses` reports).
    #[pyo3(signature = (masses, frame = "home"))]
    fn with_masses(&self, masses: Vec<MassSpec>, frame: &str) -> PyResult<Robot> {
        let model = (*self.model)
            .clone()
            .with_point_masses(Vec::new())
            .or_py()?;
        let model = match frame {
            "home" => with_masses(model, Some(masses))?,
            "link" => {
                let bodies = masses
                    .into_iter()
                    .map(|m| {
                        let (link, inertia) = m.link_and_inertia();
                        Body { link, inertia }
                    })
                    .collect();
                model.with_bodies(bodies).or_py()?
            }
            other => {
                return Err(to_py(Error::UnknownChoice {
                    name: "frame".into(),
                    value: other.into(),
                    choices: "\"home\" (base frame, arm at home) or \"link\" (the link's frame)",
                }))
            }
        };
        Ok(self.derived(model, "with_masses(...)"))
    }
}

/// The seed's 4-DOF RRPR nut-tightening arm: base yaw, shoulder pitch, boom
/// extension, elbow pitch. `lengths` = (L0, L1, L3) in m, `masses` = point masses
/// (kg) at the shoulder, the elbow and the tool point. `radii` (m) overrides any of the
/// collision geometry's column, sleeve, slider, forearm, socket and socket_length.
/// `efforts` (N·m, N for the slider), `velocities` and `accelerations` give one limit per
/// joint (`None`, or a `None` entry: unlimited). `limits` (4, 2) replaces the position
/// limits (rad, m for the slider); `travel` (m) alone sets the slider's to [0, travel].
/// `wrist`: `True` (0.15 m, ±90°) or a dict of `length` (m, wrist axis to the tool point)
/// and/or `limits` ([lower, upper], rad) adds a fifth joint after the elbow that turns the
/// socket out of the arm's plane; `limits` and the motion limits then have 5 rows.
#[pyfunction]
#[pyo3(signature = (lengths = tuple3(NutArmParams::default().lengths),
                    masses = tuple3(NutArmParams::default().masses), radii = None, **options))]
pub fn nut_arm(
    lengths: (f64, f64, f64),
    masses: (f64, f64, f64),
    radii: Option<std::collections::HashMap<String, f64>>,
    options: Option<&Bound<'_, PyDict>>,
) -> PyResult<Robot> {
    let kw = Keywords::new("nut_arm", options, &[opts::MOTION_LIMITS, opts::NUT_ARM])?;
    let params = NutArmParams {
        lengths: [lengths.0, lengths.1, lengths.2],
        masses: [masses.0, masses.1, masses.2],
    };
    let (limits, travel) = (kw.value("limits")?, kw.or::<Option<f64>>("travel", None)?);
    let wrist = read_wrist(kw.value("wrist")?.as_ref())?;
    let source = match &wrist {
        None => format!("nut_arm(lengths={lengths:?}, masses={masses:?})"),
        Some(w) => format!(
            "nut_arm(lengths={lengths:?}, masses={masses:?}, wrist={{'length': {:?}, 'limits': {:?}}})",
            w.length, w.limits
        ),
    };
    let mut model = match &wrist {
        None => build::nut_arm(&params),
        Some(w) => build::nut_arm_with_wrist(&params, w),
    }
    .or_py()?;
    if let Some(rows) = joint_options(None, limits.as_ref())?.limits {
        model = with_position_limits(model, rows)?;
    }
    if let Some(t) = travel {
        let mut rows: Vec<[f64; 2]> = model.joints().iter().map(|j| j.limits).collect();
        rows[2] = [0.0, crate::convert::travel(t)?];
        model = with_position_limits(model, rows)?;
    }
    let model = crate::dynamics::with_motion_limits(model, opts::motion_limits(&kw)?)?;
    Ok(
        crate::collision::with_nut_arm_geometry(model, &params, radii.unwrap_or_default())?
            .named_source(source),
    )
}

/// (a, b, c) of [a, b, c], as the signature's defaults read.
const fn tuple3([a, b, c]: [f64; 3]) -> (f64, f64, f64) {
    (a, b, c)
}

/// `nut_arm(wrist=...)`: `None`/`False` none, `True` the default, or a dict overriding
/// `length` and `limits`.
fn read_wrist(obj: Option<&Bound<'_, PyAny>>) -> PyResult<Option<build::Wrist>> {
    let Some(obj) = obj else { return Ok(None) };
    if let Ok(on) = obj.extract::<bool>() {
        return Ok(on.then(build::Wrist::default));
    }
    let dict = obj.cast::<PyDict>().map_err(|_| {
        to_py(Error::UnknownChoice {
            name: "wrist".into(),
            value: obj.to_string(),
            choices: "True, False, None or a dict of length (m) and limits ([lower, upper], rad)",
        })
    })?;
    let mut w = build::Wrist::default();
    for (key, value) in dict.iter() {
        match key.extract::<String>()?.as_str() {
            "length" => w.length = value.extract()?,
            "limits" => w.limits = value.extract()?,
            other => {
                return Err(to_py(Error::UnknownChoice {
                    name: "wrist key".into(),
                    value: other.into(),
                    choices: "length (m) or limits ([lower, upper], rad)",
                }))
            }
        }
    }
    Ok(Some(w))
}
