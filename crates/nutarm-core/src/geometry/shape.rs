//! Collision shapes as plain data, in the frame they are placed by (a link's frame or
//! an obstacle's pose). Sizes are checked here once, so the adapter never sees a
//! degenerate shape.

use crate::error::{Error, ModelError, Result};
use crate::lie::{norm, Vec3};

/// A solid. Each shape is centred on its frame unless said otherwise.
#[derive(Clone, Debug, PartialEq)]
pub enum Shape {
    /// A box of full extents `size` along x, y, z.
    Box {
        size: Vec3,
    },
    Sphere {
        radius: f64,
    },
    /// A flat-ended cylinder along z, `length` long, centred on the origin.
    Cylinder {
        radius: f64,
        length: f64,
    },
    /// The points within `radius` of the segment a–b.
    Capsule {
        a: Vec3,
        b: Vec3,
        radius: f64,
    },
    /// Everything on the far side of the plane through the origin with unit `normal`
    /// (the normal points out of the solid, into free space).
    HalfSpace {
        normal: Vec3,
    },
    /// The convex hull of these points.
    ConvexHull {
        points: Vec<Vec3>,
    },
    /// A triangle soup (its surface: a body inside a closed mesh does not touch it).
    Mesh {
        vertices: Vec<Vec3>,
        triangles: Vec<[u32; 3]>,
    },
}

/// What went wrong with a shape: which field, and why. The callers turn it into a
/// `Model` error or a `Parse` error with the line of the key.
#[derive(Clone, Debug, PartialEq)]
pub struct ShapeProblem {
    pub key: &'static str,
    pub message: String,
}

impl ShapeProblem {
    /// The problem as a `Model` error naming the shape's owner `who`.
    pub fn of(self, who: &str) -> Error {
        Error::Model(ModelError::BadShape {
            who: who.into(),
            key: self.key,
            message: self.message,
        })
    }
}

fn positive(key: &'static str, value: f64) -> std::result::Result<(), ShapeProblem> {
    if value.is_finite() && value > 0.0 {
        Ok(())
    } else {
        Err(ShapeProblem {
            key,
            message: format!("{key} = {value}: it must be a positive finite length"),
        })
    }
}

fn finite(key: &'static str, values: &[f64]) -> std::result::Result<(), ShapeProblem> {
    match values.iter().find(|v| !v.is_finite()) {
        None => Ok(()),
        Some(v) => Err(ShapeProblem {
            key,
            message: format!("{key} has {v}: values must be finite"),
        }),
    }
}

impl Shape {
    /// The shape's kind as the scene files spell it.
    pub fn kind(&self) -> &'static str {
        match self {
            Shape::Box { .. } => "box",
            Shape::Sphere { .. } => "sphere",
            Shape::Cylinder { .. } => "cylinder",
            Shape::Capsule { .. } => "capsule",
            Shape::HalfSpace { .. } => "plane",
            Shape::ConvexHull { .. } => "convex",
            Shape::Mesh { .. } => "mesh",
        }
    }

    /// Checks the sizes and normalises a half-space's normal.
    pub fn validated(mut self) -> std::result::Result<Shape, ShapeProblem> {
        match &mut self {
            Shape::Box { size } => {
                for s in size.iter() {
                    positive("size", *s)?;
                }
            }
            Shape::Sphere { radius } => positive("radius", *radius)?,
            Shape::Cylinder { radius, length } => {
                positive("radius", *radius)?;
                positive("length", *length)?;
            }
            Shape::Capsule { a, b, radius } => {
                finite("a", a)?;
                finite("b", b)?;
                positive("radius", *radius)?;
            }
            Shape::HalfSpace { normal } => {
                finite("normal", normal)?;
                let n = norm(*normal);
                if n < 1e-12 {
                    return Err(ShapeProblem {
                        key: "normal",
                        message: format!("normal = {normal:?}: a plane's normal must not be zero"),
                    });
                }
                *normal = normal.map(|c| c / n);
            }
            Shape::ConvexHull { points } => {
                if points.len() < 4 {
                    return Err(ShapeProblem {
                        key: "points",
                        message: format!(
                            "a convex hull needs at least 4 points, it has {}",
                            points.len()
                        ),
                    });
                }
                finite("points", points.as_flattened())?;
            }
            Shape::Mesh {
                vertices,
                triangles,
            } => {
                if triangles.is_empty() {
                    return Err(ShapeProblem {
                        key: "file",
                        message: "the mesh has no triangles".into(),
                    });
                }
                finite("vertices", vertices.as_flattened())?;
                let n = vertices.len() as u32;
                if let Some(t) = triangles.iter().find(|t| t.iter().any(|&i| i >= n)) {
                    return Err(ShapeProblem {
                        key: "file",
                        message: format!("a triangle {t:?} refers past the mesh's {n} vertices"),
                    });
                }
            }
        }
        Ok(self)
    }

    /// As `validated`, with the problem as a `Model` error naming `who`.
    pub fn checked(self, who: &str) -> Result<Shape> {
        self.validated().map_err(|p| p.of(who))
    }
}
