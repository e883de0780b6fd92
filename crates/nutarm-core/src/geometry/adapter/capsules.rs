//! Capsules around and inside each shape: cheap bounds on a pair's distance that
//! settle most pairs before parry's GJK is asked.

use parry3d_f64::math::Vector;
use parry3d_f64::shape::SharedShape;

use super::{vec3, vector};
use crate::geometry::shape::Shape;
use crate::lie::Se3;

/// The points within `r` of the segment a–b.
#[derive(Clone, Copy, Debug)]
pub(super) struct Capsule {
    pub(super) a: Vector,
    pub(super) b: Vector,
    pub(super) r: f64,
}

impl Capsule {
    pub(super) fn ball(c: Vector, r: f64) -> Capsule {
        Capsule { a: c, b: c, r }
    }

    pub(super) fn moved(&self, at: &Se3) -> Capsule {
        let m = |p: Vector| vector(at.act_point(vec3(p)));
        Capsule {
            a: m(self.a),
            b: m(self.b),
            r: self.r,
        }
    }

    /// The distance between the capsules (negative when they overlap).
    pub(super) fn gap(&self, other: &Capsule) -> f64 {
        segment_distance(self.a, self.b, other.a, other.b) - self.r - other.r
    }
}

/// The distance between segments p1–q1 and p2–q2 (Ericson, *Real-Time Collision
/// Detection*, 5.1.9), degenerate segments included.
fn segment_distance(p1: Vector, q1: Vector, p2: Vector, q2: Vector) -> f64 {
    let (d1, d2, r) = (q1 - p1, q2 - p2, p1 - p2);
    let (a, e, f) = (d1.dot(d1), d2.dot(d2), d2.dot(r));
    const EPS: f64 = 1e-18;
    let (s, t) = if a <= EPS && e <= EPS {
        (0.0, 0.0)
    } else if a <= EPS {
        (0.0, (f / e).clamp(0.0, 1.0))
    } else {
        let c = d1.dot(r);
        if e <= EPS {
            ((-c / a).clamp(0.0, 1.0), 0.0)
        } else {
            let b = d1.dot(d2);
            let denom = a * e - b * b;
            let mut s = if denom > EPS {
                ((b * f - c * e) / denom).clamp(0.0, 1.0)
            } else {
                0.0
            };
            let mut t = (b * s + f) / e;
            if t < 0.0 {
                t = 0.0;
                s = (-c / a).clamp(0.0, 1.0);
            } else if t > 1.0 {
                t = 1.0;
                s = ((b - c) / a).clamp(0.0, 1.0);
            }
            (s, t)
        }
    };
    ((p1 + d1 * s) - (p2 + d2 * t)).length()
}

/// A capsule around the shape and, where one is simple, a capsule inside it, in the
/// owner's frame (a cylinder along z).
pub(super) fn hulls(shape: &Shape, compiled: &SharedShape) -> (Capsule, Option<Capsule>) {
    let o = Vector::ZERO;
    match shape {
        Shape::Sphere { radius } => (Capsule::ball(o, *radius), Some(Capsule::ball(o, *radius))),
        Shape::Capsule { a, b, radius } => {
            let c = Capsule {
                a: vector(*a),
                b: vector(*b),
                r: *radius,
            };
            (c, Some(c))
        }
        Shape::Cylinder { radius, length } => {
            // Outside: the axis with the radius; inside: the axis shortened by the
            // radius at each end (its caps stay within).
            let h = length / 2.0;
            let y = Vector::new(0.0, 0.0, h);
            let outer = Capsule {
                a: -y,
                b: y,
                r: *radius,
            };
            let hi = (h - radius).max(0.0);
            let yi = Vector::new(0.0, 0.0, hi);
            let r = radius.min(h);
            (outer, Some(Capsule { a: -yi, b: yi, r }))
        }
        Shape::Box { size } => {
            let half = vector(*size) / 2.0;
            (
                Capsule::ball(o, half.length()),
                Some(Capsule::ball(o, half.min_element())),
            )
        }
        _ => {
            let aabb = compiled.compute_local_aabb();
            (
                Capsule::ball(aabb.center(), aabb.half_extents().length()),
                None,
            )
        }
    }
}
