//! Shapes as Python dicts and back: `type` and its sizes, plus `name` and `pose` (4×4)
//! for a placed shape. Scenes, the robot's collision geometry and pickling share them.

use pyo3::prelude::*;
use pyo3::types::PyDict;

use numpy::PyArray2;
use nutarm_core::geometry::{self, Shape};
use nutarm_core::lie::Se3;
use nutarm_core::Error;

use crate::errors::to_py;

fn shape_state<'py>(py: Python<'py>, shape: &Shape) -> PyResult<Bound<'py, PyDict>> {
    let d = PyDict::new(py);
    d.set_item("type", shape.kind())?;
    match shape {
        Shape::Box { size } => d.set_item("size", size)?,
        Shape::Sphere { radius } => d.set_item("radius", radius)?,
        Shape::Cylinder { radius, length } => {
            d.set_item("radius", radius)?;
            d.set_item("length", length)?;
        }
        Shape::Capsule { a, b, radius } => {
            d.set_item("a", a)?;
            d.set_item("b", b)?;
            d.set_item("radius", radius)?;
        }
        Shape::HalfSpace { normal } => d.set_item("normal", normal)?,
        Shape::ConvexHull { points } => d.set_item("points", points)?,
        Shape::Mesh {
            vertices,
            triangles,
        } => {
            d.set_item("vertices", vertices)?;
            d.set_item("triangles", triangles)?;
        }
    }
    Ok(d)
}

pub fn shape_from_state(d: &Bound<'_, PyDict>) -> PyResult<Shape> {
    let get = |k: &str| -> PyResult<Bound<'_, PyAny>> {
        d.get_item(k)?.ok_or_else(|| {
            to_py(Error::MissingKey {
                what: "a shape",
                key: k.into(),
            })
        })
    };
    let kind: String = get("type")?.extract()?;
    Ok(match kind.as_str() {
        "box" => Shape::Box {
            size: get("size")?.extract()?,
        },
        "sphere" => Shape::Sphere {
            radius: get("radius")?.extract()?,
        },
        "cylinder" => Shape::Cylinder {
            radius: get("radius")?.extract()?,
            length: get("length")?.extract()?,
        },
        "capsule" => Shape::Capsule {
            a: get("a")?.extract()?,
            b: get("b")?.extract()?,
            radius: get("radius")?.extract()?,
        },
        "plane" => Shape::HalfSpace {
            normal: get("normal")?.extract()?,
        },
        "convex" => Shape::ConvexHull {
            points: get("points")?.extract()?,
        },
        "mesh" => Shape::Mesh {
            vertices: get("vertices")?.extract()?,
            triangles: get("triangles")?.extract()?,
        },
        other => {
            return Err(to_py(Error::UnknownChoice {
                name: "type".into(),
                value: other.into(),
                choices: "box, sphere, cylinder, capsule, plane, convex or mesh",
            }))
        }
    })
}

/// A shape's description for Python: its parameters and its pose as a 4×4 list.
pub fn shape_dict<'py>(
    py: Python<'py>,
    name: &str,
    shape: &Shape,
    pose: &Se3,
) -> PyResult<Bound<'py, PyDict>> {
    let d = shape_state(py, shape)?;
    d.set_item("name", name)?;
    d.set_item("pose", pose.to_matrix())?;
    Ok(d)
}

/// The shape's surface as a mesh shape (`type` "mesh", `vertices` (n, 3) m in the
/// shape's frame, `triangles` (m, 3) wound outwards), tessellated by the collision
/// library from the solid it tests; None for a plane.
#[pyfunction]
pub fn surface<'py>(
    py: Python<'py>,
    shape: &Bound<'py, PyDict>,
) -> PyResult<Option<Bound<'py, PyDict>>> {
    let shape = shape_from_state(shape)?;
    let Some((vertices, triangles)) =
        geometry::surface(&shape).map_err(|p| to_py(p.of("the shape")))?
    else {
        return Ok(None);
    };
    let d = PyDict::new(py);
    d.set_item("type", "mesh")?;
    d.set_item(
        "vertices",
        PyArray2::from_vec2(py, &vertices.iter().map(|v| v.to_vec()).collect::<Vec<_>>())?,
    )?;
    d.set_item(
        "triangles",
        PyArray2::from_vec2(
            py,
            &triangles.iter().map(|t| t.to_vec()).collect::<Vec<_>>(),
        )?,
    )?;
    Ok(Some(d))
}
