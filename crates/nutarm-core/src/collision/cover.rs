//! The sphere path for robots of convex hulls and meshes: each robot shape's cover
//! (`geometry::cover`, spheres whose union contains it) made into a robot of spheres
//! on the same links, with the same self pairs by link (`RobotGeometry::covering`),
//! and that robot's closed-form path (`SphereWorld`). Its clearances are lower bounds on the shapes' (each shape
//! lies inside its spheres), and its collision test says "free" only where the shapes
//! are free, so the edge checker asks it first and parry only where a cover comes
//! within the floor of contact (`motion::edge`).

use super::{CollisionOptions, SphereWorld};
use crate::geometry::RobotGeometry;
use crate::model::Model;
use crate::scene::Scene;

/// The sphere path over the covers of `geometry` among `scene`, where every shape has
/// a cover and every obstacle is a primitive (`SphereWorld::new`).
pub(crate) fn covering_world(
    model: &Model,
    geometry: &RobotGeometry,
    scene: &Scene,
    options: CollisionOptions,
) -> Option<SphereWorld> {
    SphereWorld::new(geometry.covering(model)?, scene, options)
}
