//! The file as a whole: its tables, its units, and the errors of the builders pointed
//! back at the lines that caused them.

use toml::de::{DeTable, DeValue};

use super::{beams, bodies, chain, ModelFile};
use crate::error::{Error, ModelError, Result};
use crate::toml_text::{Entry, TomlText};

const TOP_POE: &[&str] = &["model", "units", "home", "joint", "mass", "radii", "beam"];
pub(super) const TOP_ALL: &[&str] = &[
    "model", "units", "home", "tool", "joint", "mass", "radii", "beam",
];
const TOP_DH: &[&str] = &["model", "units", "tool", "joint", "mass", "radii", "beam"];
pub(super) const MODEL_POE: &[&str] = &["name", "kind", "tool_axis"];
pub(super) const MODEL_DH: &[&str] = &["name", "kind", "convention", "tool_axis"];
pub(super) const UNIT_KEYS: &[&str] = &["length", "angle", "mass"];

/// Metres, radians and kilograms per unit of the file.
pub(super) struct Units {
    pub(super) length: f64,
    pub(super) angle: f64,
    pub(super) mass: f64,
}

/// A `[[joint]]` table and its line.
pub(super) type Row<'a, 'i> = (&'a DeTable<'i>, usize);

pub(super) struct Reader<'t> {
    pub(super) toml: TomlText<'t>,
}

pub(super) fn read(text: &str) -> Result<ModelFile> {
    let r = Reader {
        toml: TomlText::new(text),
    };
    let root = r.toml.parse()?;
    let root = root.get_ref();
    // Typos first ("[modle]"), then what each kind takes.
    r.toml.known_keys(root, TOP_ALL, "the file")?;
    let header = r
        .table(root, "model")?
        .ok_or_else(|| r.toml.fail(1, "[model]", "a [model] table is required"))?;
    let poe = choice(&header, "kind", &["poe", "dh"], "model kind")? == "poe";
    r.toml
        .known_keys(root, if poe { TOP_POE } else { TOP_DH }, "the file")?;
    r.toml
        .known_keys(header.t, if poe { MODEL_POE } else { MODEL_DH }, "[model]")?;
    let units = r.units(root)?;
    let joints = r.toml.tables(root, "joint")?;
    if joints.is_empty() {
        return Err(r
            .toml
            .fail(1, "[[joint]]", "the model has no [[joint]] tables"));
    }
    let chain = if poe {
        chain::poe(&r, root, &header, &joints, &units)?
    } else {
        let convention = choice(
            &header,
            "convention",
            &["standard", "modified"],
            "DH convention",
        )?;
        chain::dh(&r, root, &header, &joints, &units, convention)?
    };
    let fail = |e| r.build_error(e, &header, &joints, &chain.moving);
    let mut model = bodies::with_bodies(&r, root, chain.model, &units)?;
    model = bodies::with_motion_limits(&joints, &chain.moving, model, &units, &r).map_err(fail)?;
    model = bodies::with_drives(&joints, &chain.moving, model, &units, &r).map_err(fail)?;
    model = beams::with_beams(&r, root, model, &units)?;
    if let Some(axis) = header.triple("tool_axis")? {
        model = model.with_tool_axis(axis).map_err(fail)?;
    }
    let geometry = bodies::radii(&r, root, &model, &units)?;
    Ok(ModelFile {
        model,
        name: header.text("name")?.map(str::to_string),
        geometry,
    })
}

/// The moving joints' chain and, for each moving joint, its `[[joint]]` row.
pub(super) struct Chain {
    pub(super) model: crate::Model,
    pub(super) moving: Vec<usize>,
}

/// A string among `choices`, required; `what` names it ("DH convention").
pub(super) fn choice<'a>(
    e: &Entry<'a, '_, '_>,
    key: &str,
    choices: &[&str],
    what: &str,
) -> Result<&'a str> {
    let list = format!("{choices:?}");
    let Some(v) = e.get(key) else {
        return Err(e.fail_table(format!("{what} is required: give {key} = one of {list}")));
    };
    match v.as_str() {
        Some(s) if choices.contains(&s) => Ok(s),
        Some(s) => Err(e.fail(key, format!("unknown {what} '{s}': give one of {list}"))),
        None => Err(e.fail(
            key,
            format!("unknown {what}: {key} must be a string, one of {list}"),
        )),
    }
}

impl<'t> Reader<'t> {
    /// The table `[name]`, if the file has it.
    pub(super) fn table<'a, 'i>(
        &'a self,
        root: &'a DeTable<'i>,
        name: &str,
    ) -> Result<Option<Entry<'a, 't, 'i>>> {
        let Some(v) = root.get(name) else {
            return Ok(None);
        };
        let line = self.toml.line(v.span().start);
        match v.get_ref() {
            DeValue::Table(t) => Ok(Some(Entry {
                toml: &self.toml,
                t,
                label: format!("[{name}]"),
                line,
            })),
            _ => Err(self
                .toml
                .fail(line, name, format!("{name} must be a [{name}] table"))),
        }
    }

    /// Row `i` of `[[name]]`.
    pub(super) fn row<'a, 'i>(
        &'a self,
        name: &str,
        i: usize,
        (t, line): Row<'a, 'i>,
    ) -> Entry<'a, 't, 'i> {
        Entry {
            toml: &self.toml,
            t,
            label: format!("[[{name}]] {i}"),
            line,
        }
    }

    fn units(&self, root: &DeTable<'_>) -> Result<Units> {
        let u = self
            .table(root, "units")?
            .ok_or_else(|| self.toml.fail(1, "[units]", "a [units] table is required"))?;
        self.toml.known_keys(u.t, UNIT_KEYS, "[units]")?;
        let scale = |key, table: &[(&str, f64)], what| -> Result<f64> {
            let names: Vec<&str> = table.iter().map(|(n, _)| *n).collect();
            let word = choice(&u, key, &names, what)?;
            Ok(table
                .iter()
                .find(|(n, _)| *n == word)
                .map_or(1.0, |(_, s)| *s))
        };
        Ok(Units {
            length: scale(
                "length",
                &[("cm", 0.01), ("m", 1.0), ("mm", 0.001)],
                "length unit",
            )?,
            angle: scale(
                "angle",
                &[("deg", std::f64::consts::PI / 180.0), ("rad", 1.0)],
                "angle unit",
            )?,
            mass: scale("mass", &[("g", 0.001), ("kg", 1.0)], "mass unit")?,
        })
    }

    /// A builder's error, pointed at the row or key that caused it; errors that name
    /// no row point at the `[model]` table.
    pub(super) fn build_error(
        &self,
        e: Error,
        model: &Entry<'_, '_, '_>,
        joints: &[Row<'_, '_>],
        moving: &[usize],
    ) -> Error {
        let row = |i: usize| self.row("joint", i, joints[i]);
        match e {
            Error::Parse { .. } => e,
            Error::Model(
                ModelError::ZeroScrew { index }
                | ModelError::PrismaticNotUnit { index, .. }
                | ModelError::ScrewNotUnit { index, .. },
            ) => {
                let (part, norm) = match e {
                    Error::Model(ModelError::ScrewNotUnit { norm, .. }) => ("ω", norm),
                    Error::Model(ModelError::PrismaticNotUnit { norm, .. }) => ("v (ω = 0)", norm),
                    _ => ("v (ω = 0)", 0.0),
                };
                row(index).fail(
                    "screw",
                    format!("‖{part}‖ = {norm}, not 1: a screw axis has ‖ω‖ = 1, or ω = 0 and ‖v‖ = 1 (a slider)"),
                )
            }
            Error::Model(ModelError::BadLimits {
                index,
                lower,
                upper,
                ..
            }) => row(moving[index]).fail(
                "limits",
                format!("lower exceeds upper ([{lower}, {upper}] in rad or m)"),
            ),
            Error::Model(ModelError::DuplicateJoint {
                first,
                second,
                name,
            }) => row(moving[second]).fail(
                "name",
                format!(
                    "the joint name '{name}' is used twice, first by [[joint]] {}",
                    moving[first]
                ),
            ),
            Error::MotionLimit { index, kind, .. } => {
                let message = e.to_string();
                row(moving[index]).fail(kind, message)
            }
            Error::Model(ModelError::BadJointProperty { what, index, .. }) => {
                let message = e.to_string();
                row(moving[index]).fail(what, message)
            }
            Error::ZeroToolAxis { .. } => model.fail("tool_axis", e.to_string()),
            other => model.fail_table(other.to_string()),
        }
    }
}
