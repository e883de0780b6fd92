//! The sphere path for robots of convex hulls and meshes: each robot shape's cover
//! (`geometry::cover`, spheres whose union contains it) made into a robot of spheres
//! on the same links, with the same self pairs by link, and that robot's closed-form
//! path (`SphereWorld`). Its clearances are lower bounds on the shapes' (each shape
//! lies inside its spheres), and its collision test says "free" only where the shapes
//! are free, so the edge checker asks it first and parry only where a cover comes
//! within the floor of contact (`motion::edge`).

use super::{CollisionOptions, SphereWorld};
use crate::geometry::cover::cover;
use crate::geometry::{LinkShape, RobotGeometry, Shape};
use crate::lie::Se3;
use crate::model::Model;
use crate::scene::Scene;

/// The covers of `geometry`'s shapes as a robot of spheres: per shape, its spheres on
/// its link (in order), and the same link pairs left out of self-collision; `None`
/// where a shape has no cover.
pub(crate) fn covering_geometry(model: &Model, geometry: &RobotGeometry) -> Option<RobotGeometry> {
    let mut spheres = Vec::new();
    for (i, s) in geometry.shapes().iter().enumerate() {
        // A hull's or mesh's cover was built with its collider.
        let built = geometry.collider(i).cover();
        let covered = if built.is_empty() {
            cover(&s.shape)?
        } else {
            built
        };
        for (k, (c, radius)) in covered.into_iter().enumerate() {
            spheres.push(LinkShape {
                name: format!("{} cover {k}", s.name),
                link: s.link,
                placement: Se3::from_translation(s.placement.act_point(c)),
                shape: Shape::Sphere { radius },
            });
        }
    }
    let names = geometry.link_names().to_vec();
    let covering = RobotGeometry::new(model, names, spheres).ok()?;
    Some(covering.with_verdicts(geometry.disabled_pairs().to_vec()))
}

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
