//! Collision geometry: shapes as data (`Shape`), the shapes a robot carries on its
//! links (`RobotGeometry`, paired with a `Model` as Pinocchio pairs a GeometryModel
//! with its Model), and mesh files read from bytes. Geometry is placed on link frames
//! it is given (it computes no kinematics), so the builders that need FK (the nut
//! arm's parts, the sampled self-collision pairs) live in `build`. Every query goes
//! through `adapter`, the one module that knows parry3d-f64.

pub(crate) mod adapter;
pub(crate) mod cover;
pub mod mesh;
pub mod robot;
pub mod shape;

pub use adapter::{Triangles, SEGMENTS};
pub use robot::{DisabledPair, LinkShape, PairVerdict, RobotGeometry};
pub use shape::{Shape, ShapeProblem};

/// A shape's surface as parry tessellates the solid collision tests: vertices in the
/// shape's frame and outward-wound triangles; `None` for a half-space.
pub fn surface(shape: &Shape) -> Result<Option<Triangles>, ShapeProblem> {
    Ok(adapter::Collider::new(&shape.clone().validated()?)?.surface())
}
