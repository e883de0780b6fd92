//! The TOML scene file, text in (the bindings read files):
//!
//! ```toml
//! units = { length = "m", angle = "deg" }   # m | cm | mm; deg | rad (defaults m, deg)
//! [base]                  # optional: where the arm is mounted, world_T_base
//! position = [0.2, -0.4, 0]
//! rpy = [0, 0, 90]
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
//! (N·m; negative loosens), breakaway (a factor ≥ 1 on it), push (N), tolerance (an
//! angle), standoff and seat (lengths). `[base]` takes position and rpy. A `[[job]]`
//! names nuts of the file, a pattern and passes (see `job.rs`).
//!
//! Every error is a `Parse` error with the line and the key: unknown keys (with the
//! nearest known one), duplicate names, sizes that are not positive, NaN, a zero normal
//! or axis, an rpy of the wrong length, a mesh that cannot be read or has no triangles.

use toml::de::{DeTable, DeValue};
use toml::Spanned;

use super::Scene;
use crate::error::Result;
use crate::geometry::mesh::MeshSource;
use crate::toml_text::{Entry, TomlText};

mod entry;
mod job;
pub mod schema;
mod tables;

type Value<'i> = Spanned<DeValue<'i>>;

const TOP_KEYS: &[&str] = &["units", "base", "obstacle", "nut", "job"];
const BASE_KEYS: &[&str] = &["position", "rpy"];
const UNIT_KEYS: &[&str] = &["length", "angle"];
const NUT_KEYS: &[&str] = &[
    "name",
    "position",
    "axis",
    "torque",
    "breakaway",
    "push",
    "tolerance",
    "standoff",
    "seat",
];
/// What every obstacle takes; `obstacle_keys` gives the rest, by type.
const OBSTACLE_KEYS: &[&str] = &["name", "type"];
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
    let r = Reader {
        toml: TomlText::new(text),
    };
    let root = r.parse()?;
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
    let jobs = read_named(&r, root, "job", |t| r.job(t, &nuts), |j| &j.name)?;
    let scene = Scene::new(obstacles, nuts)?.with_jobs(jobs)?;
    match root.get("base") {
        None => Ok(scene),
        Some(v) => scene.with_base(Some(r.base(v, &units)?)),
    }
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
    toml: TomlText<'t>,
}

impl<'t> std::ops::Deref for Reader<'t> {
    type Target = TomlText<'t>;
    fn deref(&self) -> &TomlText<'t> {
        &self.toml
    }
}

impl<'t> Reader<'t> {
    /// The table `[[table]] "name"` being read.
    fn entry<'a, 'i>(&'a self, t: &'a DeTable<'i>, table: &str, name: &str) -> Entry<'a, 't, 'i> {
        Entry {
            toml: &self.toml,
            t,
            label: format!("[[{table}]] \"{name}\""),
            line: self.table_line(t),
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

    /// `[base]`: position and rpy (the file's units) of world_T_base.
    fn base(&self, v: &Value<'_>, units: &Units) -> Result<crate::lie::Se3> {
        let Some(t) = v.get_ref().as_table() else {
            return Err(self.fail(
                self.line(v.span().start),
                "base",
                "base must be a table: [base] position = [x, y, z], rpy = [r, p, y]",
            ));
        };
        self.known_keys(t, BASE_KEYS, "[base]")?;
        let e = Entry {
            toml: &self.toml,
            t,
            label: "[base]".into(),
            line: self.line(v.span().start),
        };
        e.pose(units)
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
}
