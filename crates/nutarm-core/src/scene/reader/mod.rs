//! The TOML scene file, text in (the bindings read files):
//!
//! ```toml
//! units = { length = "m", angle = "deg" }   # m | cm | mm; deg | rad (defaults m, deg)
//! [[obstacle]]
//! name = "shelf"
//! type = "box"            # plane | box | sphere | cylinder | capsule | mesh
//! size = [0.6, 1.2, 0.04] # full extents
//! position = [1.2, 0, 0.9]
//! rpy = [0, 0, 0]         # roll, pitch, yaw: R = Rz(yaw) Ry(pitch) Rx(roll)
//! [[nut]]
//! name = "n1"
//! position = [1.2, 0.3, 0.62]
//! axis = [0, 0, 1]
//! ```
//! plane: point, normal · box: size · sphere: radius · cylinder: radius, length (axis
//! = the pose's z) · capsule: a, b, radius · mesh: file, scale (a number or three).
//! Every type but the plane takes position and rpy (default zero). A nut takes torque
//! (N·m), push (N), tolerance (an angle), standoff and seat (lengths).
//!
//! Every error is a `Parse` error with the line and the key: unknown keys (with the
//! nearest known one), duplicate names, sizes that are not positive, NaN, a zero normal
//! or axis, an rpy of the wrong length, a mesh that cannot be read or has no triangles.

use toml::de::{DeTable, DeValue};
use toml::Spanned;

use super::Scene;
use crate::error::{Error, Result};
use crate::geometry::mesh::MeshSource;

mod entry;
mod tables;

type Value<'i> = Spanned<DeValue<'i>>;

const TOP_KEYS: &[&str] = &["units", "obstacle", "nut"];
const UNIT_KEYS: &[&str] = &["length", "angle"];
const NUT_KEYS: &[&str] = &[
    "name",
    "position",
    "axis",
    "torque",
    "push",
    "tolerance",
    "standoff",
    "seat",
];
const TYPES: &[&str] = &["plane", "box", "sphere", "cylinder", "capsule", "mesh"];

/// The keys each obstacle type takes, besides name and type.
fn obstacle_keys(kind: &str) -> &'static [&'static str] {
    match kind {
        "plane" => &["point", "normal"],
        "box" => &["size", "position", "rpy"],
        "sphere" => &["radius", "position", "rpy"],
        "cylinder" => &["radius", "length", "position", "rpy"],
        "capsule" => &["a", "b", "radius", "position", "rpy"],
        _ => &["file", "scale", "position", "rpy"],
    }
}

/// Reads a scene file's text; `meshes` supplies the bytes of the mesh files it names.
pub fn parse_scene(text: &str, meshes: &dyn MeshSource) -> Result<Scene> {
    let r = Reader { text };
    let root = DeTable::parse(text).map_err(|e| {
        let line = e.span().map_or(1, |s| r.line(s.start));
        let message = e.message().trim().to_string();
        r.fail(line, "the TOML", message)
    })?;
    let root = root.get_ref();
    r.known_keys(root, TOP_KEYS, "the file")?;
    let units = match root.get("units") {
        None => Units {
            length: 1.0,
            angle: std::f64::consts::PI / 180.0,
        },
        Some(v) => r.units(v)?,
    };
    let obstacles = read_named(
        &r,
        root,
        "obstacle",
        |t| r.obstacle(t, &units, meshes),
        |o| &o.name,
    )?;
    let nuts = read_named(&r, root, "nut", |t| r.nut(t, &units), |n| &n.name)?;
    Scene::new(obstacles, nuts)
}

/// The tables of `[[key]]`, each read by `read`; a name used twice is an error on the
/// second one's line, naming the first's.
fn read_named<T>(
    r: &Reader<'_>,
    root: &DeTable<'_>,
    key: &'static str,
    read: impl Fn(&DeTable<'_>) -> Result<T>,
    name: impl Fn(&T) -> &str,
) -> Result<Vec<T>> {
    let mut out: Vec<(T, usize)> = Vec::new();
    for (table, line) in r.tables(root, key)? {
        let item = read(table)?;
        if let Some((_, first)) = out.iter().find(|(o, _)| name(o) == name(&item)) {
            let n = name(&item);
            let message = format!(
                "name = \"{n}\" is taken by the {key} on line {first}: names must be unique"
            );
            return Err(r.fail(
                r.key_line(table, "name"),
                &r.element("name", key, n),
                message,
            ));
        }
        out.push((item, line));
    }
    Ok(out.into_iter().map(|(item, _)| item).collect())
}

struct Units {
    /// Metres per unit of length.
    length: f64,
    /// Radians per unit of angle.
    angle: f64,
}

struct Reader<'t> {
    text: &'t str,
}

/// The Levenshtein distance, for "did you mean" on unknown keys.
fn edit_distance(a: &str, b: &str) -> usize {
    let b: Vec<char> = b.chars().collect();
    let mut row: Vec<usize> = (0..=b.len()).collect();
    for (i, ca) in a.chars().enumerate() {
        let mut prev = row[0];
        row[0] = i + 1;
        for (j, &cb) in b.iter().enumerate() {
            let here = row[j + 1];
            row[j + 1] = (prev + usize::from(ca != cb)).min(row[j] + 1).min(here + 1);
            prev = here;
        }
    }
    row[b.len()]
}

impl Reader<'_> {
    fn line(&self, offset: usize) -> usize {
        1 + self.text.as_bytes()[..offset.min(self.text.len())]
            .iter()
            .filter(|&&b| b == b'\n')
            .count()
    }

    fn fail(&self, line: usize, element: &str, message: impl Into<String>) -> Error {
        Error::Parse {
            line,
            element: element.to_string(),
            message: message.into(),
        }
    }

    /// "radius in [[obstacle]] \"pipe\"": the key first, as errors name it.
    fn element(&self, key: &str, table: &str, name: &str) -> String {
        if name.is_empty() {
            format!("{key} in [[{table}]]")
        } else {
            format!("{key} in [[{table}]] \"{name}\"")
        }
    }

    fn key_line(&self, table: &DeTable<'_>, key: &str) -> usize {
        table
            .get_key_value(key)
            .map_or(1, |(k, _)| self.line(k.span().start))
    }

    /// Fails on the first key of `table` not in `known`, suggesting the nearest.
    fn known_keys(&self, table: &DeTable<'_>, known: &[&str], element: &str) -> Result<()> {
        for key in table.keys() {
            let k = key.get_ref().as_ref();
            if known.contains(&k) {
                continue;
            }
            let nearest = known.iter().min_by_key(|c| edit_distance(k, c));
            let hint = match nearest {
                Some(c) if edit_distance(k, c) <= 2 => format!(" (did you mean '{c}'?)"),
                _ => String::new(),
            };
            let message = format!(
                "unknown key '{k}'{hint}; the known keys here are {}",
                known.join(", ")
            );
            return Err(self.fail(
                self.line(key.span().start),
                &format!("{k} in {element}"),
                message,
            ));
        }
        Ok(())
    }

    /// The tables of the array `[[key]]`, each with its line.
    fn tables<'a, 'i>(
        &self,
        root: &'a DeTable<'i>,
        key: &str,
    ) -> Result<Vec<(&'a DeTable<'i>, usize)>> {
        let Some(v) = root.get(key) else {
            return Ok(Vec::new());
        };
        let Some(items) = v.get_ref().as_array() else {
            let line = self.line(v.span().start);
            return Err(self.fail(
                line,
                key,
                format!("{key} must be an array of tables: write [[{key}]]"),
            ));
        };
        items
            .iter()
            .map(|item| match item.get_ref().as_table() {
                Some(t) => Ok((t, self.line(item.span().start))),
                None => Err(self.fail(
                    self.line(item.span().start),
                    key,
                    format!("each {key} must be a table"),
                )),
            })
            .collect()
    }

    fn units(&self, v: &Value<'_>) -> Result<Units> {
        let line = self.line(v.span().start);
        let Some(t) = v.get_ref().as_table() else {
            return Err(self.fail(
                line,
                "units",
                "units must be a table: units = { length = \"m\", angle = \"deg\" }",
            ));
        };
        self.known_keys(t, UNIT_KEYS, "units")?;
        let word = |key: &str, default: &'static str| -> Result<String> {
            match t.get(key) {
                None => Ok(default.to_string()),
                Some(v) => v.get_ref().as_str().map(str::to_string).ok_or_else(|| {
                    self.fail(
                        self.line(v.span().start),
                        &format!("{key} in units"),
                        format!("{key} must be a string"),
                    )
                }),
            }
        };
        let length = match word("length", "m")?.as_str() {
            "m" => 1.0,
            "cm" => 0.01,
            "mm" => 0.001,
            other => {
                return Err(self.fail(
                    self.key_line(t, "length"),
                    "length in units",
                    format!("length = \"{other}\": give \"m\", \"cm\" or \"mm\""),
                ))
            }
        };
        let angle = match word("angle", "deg")?.as_str() {
            "deg" => std::f64::consts::PI / 180.0,
            "rad" => 1.0,
            other => {
                return Err(self.fail(
                    self.key_line(t, "angle"),
                    "angle in units",
                    format!("angle = \"{other}\": give \"deg\" or \"rad\""),
                ))
            }
        };
        Ok(Units { length, angle })
    }

    fn name(&self, t: &DeTable<'_>, table: &str) -> Result<String> {
        match t.get("name") {
            None => Err(self.fail(
                self.table_line(t),
                &format!("[[{table}]]"),
                "a name is required",
            )),
            Some(v) => match v.get_ref().as_str() {
                Some(s) if !s.trim().is_empty() => Ok(s.to_string()),
                _ => Err(self.fail(
                    self.line(v.span().start),
                    &self.element("name", table, ""),
                    "name must be a non-empty string",
                )),
            },
        }
    }

    /// The line of a table: that of its first key.
    fn table_line(&self, t: &DeTable<'_>) -> usize {
        t.keys()
            .map(|k| self.line(k.span().start))
            .min()
            .unwrap_or(1)
    }
}
