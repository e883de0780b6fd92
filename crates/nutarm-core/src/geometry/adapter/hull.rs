//! What the hulls' path takes from parry besides the queries: a hull's edges (for its
//! cover, `geometry::cover`) and the edge walk's distance near contact.

use parry3d_f64::math::Vector;
use parry3d_f64::query::{self, ClosestPoints};

use super::{vec3, vector, Placed};
use crate::lie::Vec3;

/// The convex hull of `points`: its vertices and the edges of its triangles (index
/// pairs), `None` where the points span no volume (for the covers, `geometry::cover`).
pub(crate) fn hull_edges(points: &[Vec3]) -> Option<(Vec<Vec3>, Vec<[u32; 2]>)> {
    let points: Vec<Vector> = points.iter().map(|p| vector(*p)).collect();
    let (vertices, triangles) = parry3d_f64::transformation::try_convex_hull(&points).ok()?;
    if vertices.len() < 4 {
        return None;
    }
    let edges = triangles
        .iter()
        .flat_map(|&[a, b, c]| [[a, b], [b, c], [c, a]])
        .collect();
    Some((vertices.into_iter().map(vec3).collect(), edges))
}

impl Placed<'_> {
    /// For the edge walk near contact: the signed distance, or where either shape is
    /// a hull (both convex), a lower bound on it that is the distance to rounding
    /// where the shapes are apart, and 0 where they touch or overlap. GJK's closest
    /// points give a direction n, and the gap between the shapes' projections on n
    /// (their support points) is at most the distance along any n, and equal to it
    /// along the closest points' line. It saves the refinement (`separation`) and the
    /// penetration depth, most of a hull's exact query, which the walk never reads.
    pub(crate) fn walk_distance(&self, other: &Placed<'_>) -> f64 {
        let hulls = !self.c.cover.is_empty() || !other.c.cover.is_empty();
        let maps = (
            self.c.shape.as_support_map(),
            other.c.shape.as_support_map(),
        );
        let (true, Some(a), Some(b)) = (hulls, maps.0, maps.1) else {
            return self.distance(other);
        };
        let (pa, pb) = (self.pose(), other.pose());
        match query::closest_points(pa, &*self.c.shape, pb, &*other.c.shape, f64::MAX) {
            Ok(ClosestPoints::WithinMargin(p, q)) => {
                let len = (q - p).length();
                if len <= 0.0 || len.is_nan() {
                    return 0.0;
                }
                let n = (q - p) / len;
                let gap = n.dot(b.support_point(pb, -n)) - n.dot(a.support_point(pa, n));
                gap.min(len)
            }
            Ok(ClosestPoints::Intersecting) => 0.0,
            _ => self.distance(other),
        }
    }
}
