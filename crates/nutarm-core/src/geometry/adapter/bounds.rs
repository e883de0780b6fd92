//! Cheap lower bounds on the signed distance between two placed shapes, for the
//! planner's edge walk: closed forms of boxes' and cylinders' support functions, the
//! gaps of their projections on a few axes, and a cylinder's height above a plane.

use parry3d_f64::math::Vector;

use super::{vec3, vector, Placed};
use crate::geometry::cover::MAX_SPHERES;
use crate::lie::Vec3;

impl Placed<'_> {
    /// The half width of the shape along the unit vector `n` about its centre (the
    /// frame's origin), for boxes and cylinders (closed forms of their support
    /// functions); `None` for other shapes.
    fn extent(&self, n: Vec3) -> Option<f64> {
        let rot = &self.at.rot;
        let along = |k: usize| n[0] * rot[0][k] + n[1] * rot[1][k] + n[2] * rot[2][k];
        if let Some(h) = self.c.cuboid {
            return Some((0..3).map(|k| h[k] * along(k).abs()).sum());
        }
        let (h, r) = self.c.cylinder?;
        let un = along(2);
        Some(h * un.abs() + r * (1.0 - un * un).max(0.0).sqrt())
    }

    /// A cheap lower bound on the signed distance to `other`, at least the capsules'
    /// (`lower_bound`) and usually close to the distance, for the planner's edge walk:
    /// exact for a cylinder above a half-space, and for boxes and cylinders the
    /// largest gap between the shapes' projections on the boxes' axes, the cylinders'
    /// axes and the line between the centres (any axis's projection gap is at most
    /// the distance, and is the distance where a box face holds the closest point).
    /// Pairs with a half-space and no closed form get the exact distance.
    ///
    /// Where the capsules' bound is already at least `beat`, it is returned without
    /// the finer ones: the caller keeps the least of several pairs, and this one
    /// cannot be it (the finer bounds were most of an edge-walk step's cost).
    pub(crate) fn clearance_bound(&self, other: &Placed<'_>, beat: f64) -> f64 {
        if let Some(d) = self.cylinder_above(other) {
            return d;
        }
        if self.c.half_space || other.c.half_space {
            return self.distance(other);
        }
        let mut capsules = self.lower_bound(other);
        if capsules < beat {
            capsules = capsules.max(self.cover_gap(other));
        }
        let supported = |p: &Placed<'_>| p.c.cuboid.is_some() || p.c.cylinder.is_some();
        if capsules >= beat || !supported(self) || !supported(other) {
            return capsules;
        }
        let between = crate::lie::vec_sub(other.at.trans, self.at.trans);
        // The gap of the projections on the unit axis n (both shapes have closed forms).
        let gap = |n: Vec3| {
            let (ea, eb) = (self.extent(n), other.extent(n));
            crate::lie::dot(n, between).abs()
                - ea.unwrap_or(f64::INFINITY)
                - eb.unwrap_or(f64::INFINITY)
        };
        let column = |p: &Placed<'_>, k: usize| [p.at.rot[0][k], p.at.rot[1][k], p.at.rot[2][k]];
        // The boxes' axes first (a face usually holds the closest point), and no more
        // once the bound reaches `beat`. Along its own axis k a shape's half width is
        // its half extent there (a box) or half length (a cylinder's axis).
        let mut best = capsules;
        for (p, q) in [(other, self), (self, other)] {
            let axes = if p.c.cuboid.is_some() { 0..3 } else { 2..3 };
            for k in axes {
                let own = match (p.c.cuboid, p.c.cylinder) {
                    (Some(h), _) => h[k],
                    (None, Some((h, _))) => h,
                    (None, None) => f64::INFINITY,
                };
                let n = column(p, k);
                let other_half = q.extent(n).unwrap_or(f64::INFINITY);
                best = best.max(crate::lie::dot(n, between).abs() - own - other_half);
                if best >= beat {
                    return best;
                }
            }
        }
        let len = crate::lie::norm(between);
        if len > 1e-12 {
            best = best.max(gap(between.map(|x| x / len)));
        }
        best
    }

    /// A lower bound on the signed distance to `other` from the covers (−∞ where
    /// neither shape has one): the least over the cover's spheres of a sphere's
    /// distance to the other shape (its centre's, less the radius: a closed form for
    /// primitives), or to the other's spheres. Each shape lies inside its cover.
    fn cover_gap(&self, other: &Placed<'_>) -> f64 {
        let (mine, theirs) = (&self.c.cover, &other.c.cover);
        if mine.is_empty() {
            return if theirs.is_empty() {
                f64::NEG_INFINITY
            } else {
                other.cover_gap(self)
            };
        }
        let placed = |p: &Placed<'_>, c: Vector| vector(p.at.act_point(vec3(c)));
        let mut best = f64::INFINITY;
        if theirs.is_empty() {
            // A mesh is its surface; convex shapes are solid (0 inside).
            let (pose, solid) = (other.pose(), other.c.convex);
            for &(c, r) in mine {
                let d = other
                    .c
                    .shape
                    .distance_to_point(pose, placed(self, c), solid);
                best = best.min(d - r);
            }
            return best;
        }
        let mut far = [(Vector::ZERO, 0.0); MAX_SPHERES];
        for (slot, &(c, r)) in far.iter_mut().zip(theirs) {
            *slot = (placed(other, c), r);
        }
        for &(c, r) in mine {
            let c = placed(self, c);
            for &(d, s) in &far[..theirs.len().min(MAX_SPHERES)] {
                best = best.min((c - d).length() - r - s);
            }
        }
        best
    }

    /// The exact signed distance of a cylinder (self) to a half-space, where that is
    /// the pair: the cylinder's lowest point along the normal n is its centre less
    /// h |u·n| + r √(1 − (u·n)²), u its axis.
    pub(super) fn cylinder_above(&self, plane: &Placed<'_>) -> Option<f64> {
        let ((h, r), local) = (self.c.cylinder?, plane.c.normal?);
        let n = plane.at.act_vector(local);
        let u = [self.at.rot[0][2], self.at.rot[1][2], self.at.rot[2][2]];
        let un = crate::lie::dot(u, n);
        let height = crate::lie::dot(n, crate::lie::vec_sub(self.at.trans, plane.at.trans));
        Some(height - h * un.abs() - r * (1.0 - un * un).max(0.0).sqrt())
    }
}
