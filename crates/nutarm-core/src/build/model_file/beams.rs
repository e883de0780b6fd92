//! The `[[beam]]` tables: a link's own elasticity as a straight tube, its ends given in
//! the base frame at home (length units) on the links that carry them, kept in their
//! links' frames; diameters in length units, moduli in Pa.
//!
//! ```toml
//! [[beam]]
//! name = "forearm"
//! root_link = 4
//! root = [110, 0, 50]      # the elbow at home
//! tip_link = 4
//! tip = [160, 0, 50]       # the tool point
//! outer_diameter = 6       # length units
//! inner_diameter = 5       # optional, default 0 (a solid rod)
//! youngs_modulus = 210e9   # Pa
//! shear_modulus = 81e9     # Pa
//! ```

use toml::de::DeTable;

use super::bodies::links_at_home;
use super::reader::{Reader, Units};
use crate::error::Result;
use crate::lie::{Se3, Vec3};
use crate::model::{Beam, BeamEnd, Model, TubeSection};
use crate::toml_text::Entry;

pub(super) const BEAM_KEYS: &[&str] = &[
    "name",
    "root_link",
    "root",
    "tip_link",
    "tip",
    "outer_diameter",
    "inner_diameter",
    "youngs_modulus",
    "shear_modulus",
];

/// The chain with the beams of the `[[beam]]` tables (none: the links are rigid).
pub(super) fn with_beams(
    r: &Reader<'_>,
    root: &DeTable<'_>,
    model: Model,
    units: &Units,
) -> Result<Model> {
    let rows = r.toml.tables(root, "beam")?;
    if rows.is_empty() {
        return Ok(model);
    }
    let frames = links_at_home(&model)?;
    let mut beams = Vec::with_capacity(rows.len());
    for (k, row) in rows.into_iter().enumerate() {
        let e = r.row("beam", k, row);
        r.toml.known_keys(e.t, BEAM_KEYS, &e.label)?;
        let end = |link_key: &str, at_key: &str| -> Result<BeamEnd> {
            let link = link_of(&e, link_key, model.dof())?;
            let home = e.required_triple(at_key)?.map(|c| c * units.length);
            Ok(BeamEnd {
                link,
                point: frames[link].inverse().act_point(home),
            })
        };
        let section = TubeSection {
            outer_diameter: e.required_number("outer_diameter")? * units.length,
            inner_diameter: e.number("inner_diameter")?.unwrap_or(0.0) * units.length,
            youngs_modulus: e.required_number("youngs_modulus")?,
            shear_modulus: e.required_number("shear_modulus")?,
        };
        let beam = Beam {
            name: e
                .text("name")?
                .map_or_else(|| format!("beam{k}"), str::to_string),
            root: end("root_link", "root")?,
            tip: end("tip_link", "tip")?,
            section,
        };
        beam.validate(model.dof())
            .map_err(|err| e.fail_table(err.to_string()))?;
        beams.push(beam);
    }
    model.with_beams(beams)
}

/// A whole link number in 0..=dof.
fn link_of(e: &Entry<'_, '_, '_>, key: &str, dof: usize) -> Result<usize> {
    let Some(v) = e.get(key) else {
        return Err(e.missing(key));
    };
    crate::toml_text::number(v)
        .filter(|n| matches!(v, toml::de::DeValue::Integer(_)) && *n >= 0.0 && *n <= dof as f64)
        .map(|n| n as usize)
        .ok_or_else(|| e.fail(key, format!("{key} must be a whole number in 0..={dof}")))
}

/// A beam with its root and tip in the base frame at home.
pub(super) type AtHome<'a> = (&'a Beam, Vec3, Vec3);

/// Each beam's ends in the base frame at home, for the writer.
pub(super) fn beams_at_home(model: &Model) -> Result<Vec<AtHome<'_>>> {
    let frames: Vec<Se3> = links_at_home(model)?;
    let at = |e: &BeamEnd| frames[e.link].act_point(e.point);
    Ok(model
        .beams()
        .iter()
        .map(|b| (b, at(&b.root), at(&b.tip)))
        .collect())
}
