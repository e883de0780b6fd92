//! The `[[obstacle]]` and `[[nut]]` tables: each type's keys read into a shape at a
//! pose, or a nut, in SI units.
use toml::de::{DeTable, DeValue};
use toml::Spanned;

use super::{obstacle_keys, Reader, Units, NUT_KEYS, OBSTACLE_KEYS, TYPES};
use crate::error::Result;
use crate::geometry::mesh::{parse_mesh, MeshFormat, MeshSource};
use crate::geometry::Shape;
use crate::lie::Se3;
use crate::scene::{Nut, Obstacle};
use crate::toml_text::Entry;

impl Reader<'_> {
    pub(super) fn obstacle(
        &self,
        t: &DeTable<'_>,
        units: &Units,
        meshes: &dyn MeshSource,
    ) -> Result<Obstacle> {
        let name = self.name(t, "obstacle")?;
        let e = self.entry(t, "obstacle", &name);
        let kind = match t.get("type") {
            None => return Err(e.missing("type")),
            Some(v) => v.get_ref().as_str().unwrap_or("").to_string(),
        };
        if !TYPES.contains(&kind.as_str()) {
            return Err(e.fail(
                "type",
                format!("type = \"{kind}\": give one of {}", TYPES.join(", ")),
            ));
        }
        let mut known = OBSTACLE_KEYS.to_vec();
        known.extend_from_slice(obstacle_keys(&kind));
        self.known_keys(t, &known, &format!("[[obstacle]] \"{name}\""))?;
        let len = units.length;
        let (shape, pose) = match kind.as_str() {
            "plane" => {
                let point = e.triple("point")?.unwrap_or([0.0; 3]).map(|c| c * len);
                let normal = e.required_triple("normal")?;
                (Shape::HalfSpace { normal }, Se3::from_translation(point))
            }
            "box" => {
                let size = e.required_triple("size")?;
                if let Some(s) = size.iter().find(|s| **s <= 0.0) {
                    return Err(e.fail(
                        "size",
                        format!("size = {size:?} has {s}: every extent must be positive"),
                    ));
                }
                (
                    Shape::Box {
                        size: size.map(|c| c * len),
                    },
                    e.pose(units)?,
                )
            }
            "sphere" => (
                Shape::Sphere {
                    radius: e.size("radius", units)?,
                },
                e.pose(units)?,
            ),
            "cylinder" => {
                let shape = Shape::Cylinder {
                    radius: e.size("radius", units)?,
                    length: e.size("length", units)?,
                };
                (shape, e.pose(units)?)
            }
            "capsule" => {
                let a = e.required_triple("a")?.map(|c| c * len);
                let b = e.required_triple("b")?.map(|c| c * len);
                (
                    Shape::Capsule {
                        a,
                        b,
                        radius: e.size("radius", units)?,
                    },
                    e.pose(units)?,
                )
            }
            _ => (self.mesh(&e, units, meshes)?, e.pose(units)?),
        };
        let shape = shape.validated().map_err(|p| e.fail(p.key, p.message))?;
        Ok(Obstacle { name, shape, pose })
    }

    fn mesh(&self, e: &Entry<'_, '_, '_>, units: &Units, meshes: &dyn MeshSource) -> Result<Shape> {
        let file = match e.t.get("file") {
            None => return Err(e.missing("file")),
            Some(v) => v
                .get_ref()
                .as_str()
                .map(str::to_string)
                .ok_or_else(|| e.fail("file", "file must be a string"))?,
        };
        let format = MeshFormat::of(&file).ok_or_else(|| {
            e.fail(
                "file",
                format!("file = \"{file}\": give an .stl or .obj file"),
            )
        })?;
        let scale = match e.t.get("scale").map(Spanned::get_ref) {
            None => [1.0; 3],
            Some(DeValue::Array(_)) => e.triple("scale")?.unwrap_or([1.0; 3]),
            Some(v) => [e.number_of("scale", v)?; 3],
        };
        if let Some(s) = scale.iter().find(|s| **s <= 0.0) {
            return Err(e.fail("scale", format!("scale has {s}: a scale must be positive")));
        }
        let bytes = meshes.bytes(&file).map_err(|m| e.fail("file", m))?;
        parse_mesh(&bytes, format, scale.map(|s| s * units.length))
            .map_err(|m| e.fail("file", format!("file = \"{file}\": {m}")))
    }

    pub(super) fn nut(&self, t: &DeTable<'_>, units: &Units) -> Result<Nut> {
        let name = self.name(t, "nut")?;
        self.known_keys(t, NUT_KEYS, &format!("[[nut]] \"{name}\""))?;
        let e = self.entry(t, "nut", &name);
        let position = e.required_triple("position")?.map(|c| c * units.length);
        let axis = e.required_triple("axis")?;
        let mut nut = Nut::new(&name, position, axis);
        nut.torque = e.number("torque")?.unwrap_or(nut.torque);
        nut.breakaway = e.number("breakaway")?.unwrap_or(nut.breakaway);
        nut.push = e.number("push")?.unwrap_or(nut.push);
        nut.tolerance = e
            .number("tolerance")?
            .map_or(nut.tolerance, |a| a * units.angle);
        nut.standoff = e
            .number("standoff")?
            .map_or(nut.standoff, |l| l * units.length);
        nut.seat = e.number("seat")?.map_or(nut.seat, |l| l * units.length);
        nut.validated()
            .map_err(|(key, message)| e.fail(key, message))
    }
}
