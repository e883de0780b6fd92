//! URDF `<visual>` elements, for drawing only: each one's carrying model link (see
//! `carriers`), its placement in that link's frame, its geometry and its material's
//! colour. Mesh files are named, not read: drawing formats (COLLADA above all) are the
//! front end's to load, and nothing the core computes depends on them.

use std::collections::HashMap;

use roxmltree::Node;

use super::carriers::{document, elements, Carriers};
use super::collision::primitive;
use super::parse::{child, Context};
use super::UrdfChain;
use crate::error::Result;
use crate::geometry::Shape;
use crate::lie::Se3;
use crate::model::Model;

/// What a visual draws.
#[derive(Clone, Debug, PartialEq)]
pub enum VisualGeometry {
    /// A box, sphere or cylinder (along z).
    Shape(Shape),
    /// A mesh file as the URDF names it (`package://…`, relative or `file://`), and
    /// the scale to draw it at.
    Mesh { filename: String, scale: [f64; 3] },
}

#[derive(Clone, Debug, PartialEq)]
pub struct Visual {
    /// The `<visual name>`, else "{urdf link}/{k}".
    pub name: String,
    /// The URDF link it belongs to.
    pub urdf_link: String,
    /// The model link that carries it: 0 the base, k + 1 moved by joint k.
    pub link: usize,
    /// That link's URDF name.
    pub link_name: String,
    /// Its frame in that link's frame (the URDF link's place there, then `<origin>`).
    pub placement: Se3,
    pub geometry: VisualGeometry,
    /// The material's `<color rgba>` (given inline or by the name of a material
    /// defined under `<robot>`), each in [0, 1].
    pub rgba: Option<[f64; 4]>,
}

/// The `<visual>` elements of the links that ride on `model`'s chain (read from `text`
/// with `chain`), in file order; links not below the base are left out.
pub fn urdf_visuals(text: &str, chain: &UrdfChain, model: &Model) -> Result<Vec<Visual>> {
    let doc = document(text)?;
    let at = Context::of(text);
    let robot = doc.root_element();
    let carriers = Carriers::new(robot, &at, chain, model)?;
    let link_names = carriers.link_names(model);
    let mut named: HashMap<&str, [f64; 4]> = HashMap::new();
    for m in elements(robot, "material") {
        if let (Some(name), Some(rgba)) = (m.attribute("name"), color(&at, m)?) {
            named.insert(name, rgba);
        }
    }
    let mut visuals = Vec::new();
    for link in elements(robot, "link") {
        let name = link.attribute("name").unwrap_or("");
        let Some((index, frame)) = carriers.of(name) else {
            continue;
        };
        for (k, v) in elements(link, "visual").enumerate() {
            let rgba = match child(v, "material") {
                Some(m) => match color(&at, m)? {
                    Some(c) => Some(c),
                    None => m.attribute("name").and_then(|n| named.get(n).copied()),
                },
                None => None,
            };
            visuals.push(Visual {
                name: v
                    .attribute("name")
                    .map_or(format!("{name}/{k}"), str::to_string),
                urdf_link: name.to_string(),
                link: index,
                link_name: link_names[index].clone(),
                placement: frame.compose(&at.origin(v)?),
                geometry: geometry(&at, v)?,
                rgba,
            });
        }
    }
    Ok(visuals)
}

fn geometry(at: &Context, v: Node) -> Result<VisualGeometry> {
    let Some(g) = child(v, "geometry") else {
        return Err(at.fail(v, "a <visual> needs a <geometry>"));
    };
    let Some(kind) = g.children().find(Node::is_element) else {
        return Err(at.fail(g, "a <geometry> needs a box, cylinder, sphere or mesh"));
    };
    if kind.tag_name().name() != "mesh" {
        return primitive(at, kind).map(VisualGeometry::Shape);
    }
    let filename = kind
        .attribute("filename")
        .ok_or_else(|| at.fail(kind, "a <mesh> needs a filename"))?
        .to_string();
    let scale = at.optional::<3>(kind, "scale")?.unwrap_or([1.0; 3]);
    Ok(VisualGeometry::Mesh { filename, scale })
}

/// A `<material>`'s `<color rgba>`, if it has one.
fn color(at: &Context, material: Node) -> Result<Option<[f64; 4]>> {
    let Some(c) = child(material, "color") else {
        return Ok(None);
    };
    let rgba = at.numbers::<4>(c, "rgba")?;
    if rgba.iter().any(|x| !(0.0..=1.0).contains(x)) {
        return Err(at.fail(c, format!("rgba = {rgba:?}: each value is in [0, 1]")));
    }
    Ok(Some(rgba))
}
