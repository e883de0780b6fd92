//! A shape's surface as triangles, by parry's own tessellation of the solid it tests
//! (a convex hull's faces are parry's hull, not a second hull), so that a drawing shows
//! what collision uses. Curved surfaces are inscribed polyhedra of `SEGMENTS` sides
//! around; a half-space has no finite surface.

use parry3d_f64::math::Vector;

use super::{vec3, Collider};
use crate::lie::Vec3;

/// Facets around a sphere, cylinder or capsule (meridians; half as many parallels).
pub const SEGMENTS: u32 = 24;

/// Vertices (owner's frame) and outward-wound triangles.
pub type Triangles = (Vec<Vec3>, Vec<[u32; 3]>);

impl Collider {
    /// The surface, in the owner's frame; `None` for a half-space.
    pub(crate) fn surface(&self) -> Option<Triangles> {
        let s = &self.shape;
        let (vertices, triangles): (Vec<Vector>, Vec<[u32; 3]>) = if let Some(b) = s.as_cuboid() {
            b.to_trimesh()
        } else if let Some(b) = s.as_ball() {
            b.to_trimesh(SEGMENTS, SEGMENTS / 2)
        } else if let Some(c) = s.as_cylinder() {
            c.to_trimesh(SEGMENTS)
        } else if let Some(c) = s.as_capsule() {
            c.to_trimesh(SEGMENTS, SEGMENTS / 2)
        } else if let Some(h) = s.as_convex_polyhedron() {
            h.to_trimesh()
        } else if let Some(m) = s.as_trimesh() {
            (m.vertices().to_vec(), m.indices().to_vec())
        } else {
            return None;
        };
        // parry's frame of the shape back to the owner's (a cylinder's quarter turn).
        let local = |p: Vector| self.local.map_or(p, |l| l * p);
        Some((
            vertices.into_iter().map(|p| vec3(local(p))).collect(),
            triangles,
        ))
    }
}
