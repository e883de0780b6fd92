//! URDF `<collision>` elements → the robot's collision geometry: box, cylinder (along
//! z, as in URDF), sphere, and meshes (STL, OBJ), whose files the caller's `MeshSource`
//! reads (the bindings resolve `package://` and relative names). A link's mesh becomes
//! its convex hull: link meshes are convex enough for clearance checks, and convex
//! pairs get exact signed distances (a triangle soup has no inside).
//!
//! Each URDF link's shapes are placed in the frame of the model link that carries it
//! (see `carriers`). Self-collision pairs are then disabled by sampling, and by the
//! `<disable_collisions>` pairs of an SRDF text when one is given.

use roxmltree::{Document, Node};

use super::carriers::{document, elements, Carriers};
use super::parse::{child, Context};
use super::UrdfChain;
use crate::error::{Error, Result};
use crate::geometry::mesh::{parse_mesh, MeshFormat, MeshSource};
use crate::geometry::{LinkShape, RobotGeometry, Shape};
use crate::model::Model;

/// The collision geometry of `model` (read from `text` with `chain`); `None` when the
/// links carry no `<collision>` elements.
pub fn urdf_geometry(
    text: &str,
    chain: &UrdfChain,
    model: &Model,
    meshes: &dyn MeshSource,
    srdf: Option<&str>,
) -> Result<Option<RobotGeometry>> {
    let doc = document(text)?;
    let at = Context::of(text);
    let robot = doc.root_element();
    let carriers = Carriers::new(robot, &at, chain, model)?;
    let carrier = |link: &str| carriers.of(link);
    let names = carriers.link_names(model);
    let mut shapes = Vec::new();
    for link in elements(robot, "link") {
        let name = link.attribute("name").unwrap_or("");
        let Some((index, frame)) = carrier(name) else {
            continue;
        };
        for (k, c) in elements(link, "collision").enumerate() {
            let Some(shape) = read_geometry(&at, c, meshes)? else {
                continue;
            };
            let label = c
                .attribute("name")
                .map_or(format!("{name}/{k}"), str::to_string);
            shapes.push(LinkShape {
                name: label,
                link: index,
                placement: frame.compose(&at.origin(c)?),
                shape,
            });
        }
    }
    if shapes.is_empty() {
        return Ok(None);
    }
    let mut geometry = RobotGeometry::new(model, names, shapes)?;
    if let Some(srdf) = srdf {
        let pairs = srdf_disabled(srdf)?;
        let mapped: Vec<(String, String)> = pairs
            .iter()
            .filter_map(|(a, b)| {
                let (a, b) = (carrier(a)?.0, carrier(b)?.0);
                let n = geometry.link_names();
                Some((n[a].clone(), n[b].clone()))
            })
            .collect();
        geometry = geometry.with_disabled(&mapped)?;
    }
    Ok(Some(geometry.disable_by_sampling(
        model,
        crate::build::SAMPLES,
        11,
    )))
}

/// The `<geometry>` of a `<collision>`, `None` for kinds not read (none are skipped
/// silently: an unknown kind is an error naming the line).
fn read_geometry(at: &Context, c: Node, meshes: &dyn MeshSource) -> Result<Option<Shape>> {
    let Some(g) = child(c, "geometry") else {
        return Err(at.fail(c, "a <collision> needs a <geometry>"));
    };
    let Some(kind) = g.children().find(Node::is_element) else {
        return Err(at.fail(g, "a <geometry> needs a box, cylinder, sphere or mesh"));
    };
    let shape = match kind.tag_name().name() {
        "mesh" => {
            let file = kind
                .attribute("filename")
                .ok_or_else(|| at.fail(kind, "a <mesh> needs a filename"))?;
            let format = MeshFormat::of(file).ok_or_else(|| {
                at.fail(
                    kind,
                    format!("filename = \"{file}\": nutarm reads .stl and .obj meshes"),
                )
            })?;
            let scale = at.optional::<3>(kind, "scale")?.unwrap_or([1.0; 3]);
            let bytes = meshes.bytes(file).map_err(|m| at.fail(kind, m))?;
            let mesh = parse_mesh(&bytes, format, scale)
                .map_err(|m| at.fail(kind, format!("filename = \"{file}\": {m}")))?;
            let Shape::Mesh { vertices, .. } = mesh else {
                return Ok(None);
            };
            Shape::ConvexHull { points: vertices }
        }
        _ => return primitive(at, kind).map(Some),
    };
    shape
        .validated()
        .map(Some)
        .map_err(|p| at.fail(kind, p.message))
}

/// A `<box>`, `<sphere>` or `<cylinder>` (along z, as in URDF), checked; any other
/// element is an error naming its line.
pub(super) fn primitive(at: &Context, kind: Node) -> Result<Shape> {
    let shape = match kind.tag_name().name() {
        "box" => Shape::Box {
            size: at.numbers::<3>(kind, "size")?,
        },
        "sphere" => Shape::Sphere {
            radius: at.numbers::<1>(kind, "radius")?[0],
        },
        "cylinder" => Shape::Cylinder {
            radius: at.numbers::<1>(kind, "radius")?[0],
            length: at.numbers::<1>(kind, "length")?[0],
        },
        other => return Err(at.fail(kind, format!("<{other}> is not a geometry nutarm reads"))),
    };
    shape.validated().map_err(|p| at.fail(kind, p.message))
}

/// The `<disable_collisions link1 link2>` pairs of an SRDF text.
pub fn srdf_disabled(text: &str) -> Result<Vec<(String, String)>> {
    let doc = Document::parse(text).map_err(|e| Error::Parse {
        line: e.pos().row as usize,
        element: "the SRDF".into(),
        message: format!("malformed XML: {e}"),
    })?;
    Ok(doc
        .descendants()
        .filter(|n| n.is_element() && n.tag_name().name() == "disable_collisions")
        .filter_map(|n| {
            Some((
                n.attribute("link1")?.to_string(),
                n.attribute("link2")?.to_string(),
            ))
        })
        .collect())
}
