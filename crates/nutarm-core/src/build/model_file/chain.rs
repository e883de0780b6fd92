//! The `[[joint]]` rows into a chain: PoE screws with the home pose, or a DH table with
//! its convention and tool, in SI units, built (and checked) by `from_poe`/`from_dh`.

use toml::de::DeTable;

use super::reader::{choice, Chain, Reader, Row, Units};
use crate::build::{dh, from_dh, from_poe, poe, DhJoint, DhRow, JointOptions};
use crate::error::Result;
use crate::lie::Se3;
use crate::toml_text::Entry;

pub(super) const POE_KEYS: &[&str] = &[
    "name",
    "type",
    "screw",
    "limits",
    "effort",
    "velocity",
    "acceleration",
    "armature",
    "stiffness",
];
pub(super) const DH_KEYS: &[&str] = &[
    "name",
    "type",
    "a",
    "alpha",
    "d",
    "theta",
    "limits",
    "effort",
    "velocity",
    "acceleration",
    "armature",
    "stiffness",
];
/// What a fixed DH row may hold: it moves nothing, so it has no limits.
pub(super) const FIXED_KEYS: &[&str] = &["name", "type", "a", "alpha", "d", "theta"];
/// What `[home]` and `[tool]` take.
pub(super) const POSE_KEYS: &[&str] = &["xyz", "rpy"];
const DH_TYPES: &[&str] = &["revolute", "prismatic", "fixed"];
const DH_COLUMNS: [&str; 4] = ["a", "alpha", "d", "theta"];

pub(super) fn poe(
    r: &Reader<'_>,
    root: &DeTable<'_>,
    header: &Entry<'_, '_, '_>,
    joints: &[Row<'_, '_>],
    units: &Units,
) -> Result<Chain> {
    let mut screws = Vec::with_capacity(joints.len());
    let mut options = JointOptions::default();
    for (i, &row) in joints.iter().enumerate() {
        let e = r.row("joint", i, row);
        r.toml.known_keys(e.t, POE_KEYS, &e.label)?;
        let mut s: [f64; 6] = e.required_numbers("screw")?;
        // v = −ω × r + h ω carries length; a slider's v is a direction.
        let slider = poe::is_slider([s[0], s[1], s[2]]);
        if !slider {
            s[3..].iter_mut().for_each(|c| *c *= units.length);
        }
        let unit = if slider { units.length } else { units.angle };
        name_and_limits(&e, screws.len(), unit, &mut options)?;
        screws.push(s);
    }
    let home = match r.table(root, "home")? {
        Some(h) => pose(r, &h, units)?,
        None => {
            return Err(r.toml.fail(
                1,
                "[home]",
                "a PoE model needs its home pose M: a [home] table",
            ))
        }
    };
    let moving: Vec<usize> = (0..joints.len()).collect();
    let model = from_poe(&screws, &home, &options)
        .map_err(|e| r.build_error(e, header, joints, &moving))?;
    // A stated type must agree with what the screw is.
    for (i, j) in model.joints().iter().enumerate() {
        let e = r.row("joint", i, joints[i]);
        if let Some(t) = e.text("type")? {
            if t != j.kind.name() {
                let written: [f64; 6] = e.required_numbers("screw")?;
                return Err(e.fail(
                    "type",
                    format!(
                        "type = \"{t}\", but the screw {written:?} is {} (ω = 0: prismatic; \
                         ω·v = 0: revolute; else helical)",
                        j.kind.name()
                    ),
                ));
            }
        }
    }
    Ok(Chain { model, moving })
}

pub(super) fn dh(
    r: &Reader<'_>,
    root: &DeTable<'_>,
    header: &Entry<'_, '_, '_>,
    joints: &[Row<'_, '_>],
    units: &Units,
    convention: &str,
) -> Result<Chain> {
    let convention: dh::DhConvention = convention.parse()?;
    let (mut rows, mut types, mut moving) = (Vec::new(), Vec::new(), Vec::new());
    let mut options = JointOptions::default();
    for (i, &row) in joints.iter().enumerate() {
        let e = r.row("joint", i, row);
        if e.get("type").is_none() {
            return Err(e.fail_table(format!("the key 'type' is required: one of {DH_TYPES:?}")));
        }
        let ty = choice(&e, "type", DH_TYPES, "joint type")?;
        let fixed = ty == "fixed";
        r.toml
            .known_keys(e.t, if fixed { FIXED_KEYS } else { DH_KEYS }, &e.label)?;
        if let Some(c) = DH_COLUMNS.iter().find(|c| e.get(c).is_none()) {
            return Err(e.fail_table(format!(
                "the DH column '{c}' is missing (a row has {})",
                DH_COLUMNS.join(", ")
            )));
        }
        let [a, alpha, d, theta] = DH_COLUMNS.map(|c| e.required_number(c));
        rows.push(DhRow {
            a: a? * units.length,
            alpha: alpha? * units.angle,
            d: d? * units.length,
            theta: theta? * units.angle,
        });
        let kind: DhJoint = ty.parse()?;
        let unit = match kind {
            DhJoint::Prismatic => units.length,
            _ => units.angle,
        };
        types.push(kind);
        if !fixed {
            name_and_limits(&e, moving.len(), unit, &mut options)?;
            moving.push(i);
        }
    }
    let tool = match r.table(root, "tool")? {
        Some(t) => pose(r, &t, units)?,
        None => Se3::IDENTITY,
    };
    let model = from_dh(&rows, convention, &types, &tool, &options)
        .map_err(|e| r.build_error(e, header, joints, &moving))?;
    Ok(Chain { model, moving })
}

/// Appends moving joint `k`'s name (default `joint{k}`) and limits (default none;
/// `unit` is the joint's angle or length unit; `-inf`/`inf` leave a side open).
fn name_and_limits(
    e: &Entry<'_, '_, '_>,
    k: usize,
    unit: f64,
    options: &mut JointOptions,
) -> Result<()> {
    let name = e
        .text("name")?
        .map_or_else(|| format!("joint{k}"), str::to_string);
    options.names.get_or_insert_with(Vec::new).push(name);
    let limits = match e.bounds::<2>("limits")? {
        Some([lo, hi]) => [lo * unit, hi * unit],
        None => [f64::NEG_INFINITY, f64::INFINITY],
    };
    options.limits.get_or_insert_with(Vec::new).push(limits);
    Ok(())
}

/// `xyz` (required) and `rpy` (default 0) of a `[home]` or `[tool]` table.
fn pose(r: &Reader<'_>, e: &Entry<'_, '_, '_>, units: &Units) -> Result<Se3> {
    r.toml.known_keys(e.t, POSE_KEYS, &e.label)?;
    let xyz = e.required_triple("xyz")?;
    let rpy = e.triple("rpy")?.unwrap_or([0.0; 3]);
    Ok(Se3::from_rpy(
        xyz.map(|c| c * units.length),
        rpy.map(|a| a * units.angle),
    ))
}
