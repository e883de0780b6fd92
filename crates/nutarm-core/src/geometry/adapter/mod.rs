//! The one door to parry3d-f64: every other module speaks `Shape` and `Se3`, so a new
//! parry minor (its API moves) touches this module only.
//!
//! Conventions kept here: parry's cylinder runs along y, ours along z (a fixed quarter
//! turn about x); a half-space has no bounds, so the broad phase keeps half-spaces
//! apart and tests them every time (one support point each).

use std::borrow::Cow;
use std::cell::OnceCell;

use parry3d_f64::bounding_volume::Aabb;
use parry3d_f64::math::{Mat3, Pose, Rot3, Vector};
use parry3d_f64::query::{self, ClosestPoints};
use parry3d_f64::shape::SharedShape;

mod bounds;
mod broadphase;
mod capsules;
mod hull;
mod surface;

pub(crate) use broadphase::{Bounds, Broadphase};
use capsules::{hulls, Capsule};
pub(crate) use hull::hull_edges;
pub use surface::{Triangles, SEGMENTS};

use super::shape::{Shape, ShapeProblem};
use crate::lie::{Se3, Vec3};

/// A shape compiled for queries.
#[derive(Clone)]
pub(crate) struct Collider {
    shape: SharedShape,
    /// Capsules (in parry's frame of the shape) around and inside it: cheap bounds
    /// that settle most pairs before GJK is asked.
    outer: Capsule,
    inner: Option<Capsule>,
    /// From the owner's frame to parry's frame of the shape (cylinders only).
    local: Option<Pose>,
    half_space: bool,
    /// A half-space's outward normal in the owner's frame.
    normal: Option<Vec3>,
    /// Convex shapes get their closest points refined (see `Placed::separation`).
    convex: bool,
    /// (half length, radius) of a cylinder, whose box has a closed form.
    cylinder: Option<(f64, f64)>,
    /// A box's half extents, for its support function (`Placed::clearance_bound`).
    cuboid: Option<Vec3>,
    /// A convex hull's box in its own frame: its placed box is that box's (parry's
    /// own visits every vertex, and the edge walk asks for it at every step).
    hull_box: Option<Aabb>,
    /// A hull's or mesh's cover (`geometry::cover`), in its frame: a bound tighter
    /// than the capsule's (`Placed::clearance_bound`); empty for other shapes.
    cover: Vec<(Vector, f64)>,
}

impl std::fmt::Debug for Collider {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        write!(f, "Collider({:?})", self.shape.shape_type())
    }
}

fn vector(v: Vec3) -> Vector {
    Vector::new(v[0], v[1], v[2])
}

fn vec3(v: Vector) -> Vec3 {
    [v.x, v.y, v.z]
}

/// Our rigid transform as parry's pose (rotation as a unit quaternion).
pub(crate) fn pose(t: &Se3) -> Pose {
    // `from_cols_array_2d` reads columns; `rot` is row-major.
    let m = Mat3::from_cols_array_2d(&t.rot).transpose();
    Pose::from_parts(vector(t.trans), Rot3::from_mat3(&m).normalize())
}

impl Collider {
    /// Compiles a validated shape; a convex hull of flat or coincident points, or a
    /// mesh parry refuses, is a problem with the shape's points.
    pub(crate) fn new(shape: &Shape) -> Result<Collider, ShapeProblem> {
        let mut local = None;
        let compiled = match shape {
            Shape::Box { size } => SharedShape::cuboid(size[0] / 2.0, size[1] / 2.0, size[2] / 2.0),
            Shape::Sphere { radius } => SharedShape::ball(*radius),
            Shape::Cylinder { radius, length } => {
                local = Some(Pose::from_rotation(Rot3::from_rotation_x(
                    std::f64::consts::FRAC_PI_2,
                )));
                SharedShape::cylinder(length / 2.0, *radius)
            }
            Shape::Capsule { a, b, radius } => {
                SharedShape::capsule(vector(*a), vector(*b), *radius)
            }
            Shape::HalfSpace { normal } => SharedShape::halfspace(vector(*normal).normalize()),
            Shape::ConvexHull { points } => {
                let points: Vec<Vector> = points.iter().map(|p| vector(*p)).collect();
                SharedShape::convex_hull(&points).ok_or_else(|| ShapeProblem {
                    key: "points",
                    message: "the points span no volume, so they have no convex hull".into(),
                })?
            }
            Shape::Mesh {
                vertices,
                triangles,
            } => {
                let vertices = vertices.iter().map(|p| vector(*p)).collect();
                SharedShape::trimesh(vertices, triangles.clone()).map_err(|e| ShapeProblem {
                    key: "file",
                    message: format!("the mesh cannot be used: {e}"),
                })?
            }
        };
        let (outer, inner) = hulls(shape, &compiled);
        let hull_box = match shape {
            Shape::ConvexHull { .. } => Some(compiled.compute_local_aabb()),
            _ => None,
        };
        let cover = match shape {
            Shape::ConvexHull { .. } | Shape::Mesh { .. } => super::cover::cover(shape)
                .unwrap_or_default()
                .into_iter()
                .map(|(c, r)| (vector(c), r))
                .collect(),
            _ => Vec::new(),
        };
        Ok(Collider {
            shape: compiled,
            outer,
            inner,
            local,
            half_space: matches!(shape, Shape::HalfSpace { .. }),
            normal: match shape {
                Shape::HalfSpace { normal } => Some(*normal),
                _ => None,
            },
            convex: !matches!(shape, Shape::Mesh { .. }),
            cylinder: match shape {
                Shape::Cylinder { radius, length } => Some((length / 2.0, *radius)),
                _ => None,
            },
            cuboid: match shape {
                Shape::Box { size } => Some(size.map(|x| x / 2.0)),
                _ => None,
            },
            hull_box,
            cover,
        })
    }

    /// A hull's or mesh's cover (owner's frame), empty for other shapes.
    pub(crate) fn cover(&self) -> Vec<(Vec3, f64)> {
        self.cover.iter().map(|&(c, r)| (vec3(c), r)).collect()
    }

    /// The collider at the owner's pose `at` (base frame).
    pub(crate) fn at(&self, at: &Se3) -> Placed<'_> {
        Placed {
            c: self,
            at: *at,
            d: Cow::Owned(Derived::default()),
        }
    }

    /// The collider at `at` with what is derived from it kept by the caller (a
    /// query's scratch, `d` made for this `at`), so that it serves the next pairs too.
    pub(crate) fn placed<'a>(&'a self, at: &Se3, d: &'a Derived) -> Placed<'a> {
        Placed {
            c: self,
            at: *at,
            d: Cow::Borrowed(d),
        }
    }

    /// parry's pose of the shape when its owner is at `at`.
    fn parry_pose(&self, at: &Se3) -> Pose {
        let mut p = pose(at);
        if let Some(local) = &self.local {
            p *= *local;
        }
        p
    }
}

/// A collider kept at one pose (an obstacle), its parry pose and capsule made once
/// (plain values, not cells, so that a scene is shared across threads).
#[derive(Clone, Debug)]
pub(crate) struct Anchored {
    collider: Collider,
    at: Se3,
    pose: Pose,
    outer: Capsule,
}

impl Anchored {
    pub(crate) fn new(collider: Collider, at: &Se3) -> Anchored {
        let pose = collider.parry_pose(at);
        let outer = collider.outer.moved(at);
        Anchored {
            collider,
            at: *at,
            pose,
            outer,
        }
    }

    pub(crate) fn placed(&self) -> Placed<'_> {
        let d = Derived {
            pose: OnceCell::from(self.pose),
            outer: OnceCell::from(self.outer),
        };
        Placed {
            c: &self.collider,
            at: self.at,
            d: Cow::Owned(d),
        }
    }

    pub(crate) fn is_half_space(&self) -> bool {
        self.collider.half_space
    }
}

/// What queries derive from a collider's placement, each made when first needed and
/// then kept: parry's pose (a quaternion; the bounds and capsules work from the pose
/// `at` itself) and the outer capsule (a robot shape meets every nearby obstacle at
/// the same pose).
#[derive(Clone, Debug, Default)]
pub(crate) struct Derived {
    pose: OnceCell<Pose>,
    outer: OnceCell<Capsule>,
}

/// The most alternating projections in a refinement (each a closed form).
const REFINE_STEPS: usize = 64;

/// A collider at a pose `at` in the base frame, with what is derived from it (its own
/// or kept by the caller).
#[derive(Clone, Debug)]
pub(crate) struct Placed<'a> {
    c: &'a Collider,
    at: Se3,
    d: Cow<'a, Derived>,
}

/// The signed distance between two placed shapes and their witness points (base
/// frame): negative is the penetration depth, the points then the deepest ones.
#[derive(Clone, Copy, Debug, PartialEq)]
pub(crate) struct Witness {
    pub distance: f64,
    pub on_a: Vec3,
    pub on_b: Vec3,
}

impl Placed<'_> {
    fn pose(&self) -> &Pose {
        self.d.pose.get_or_init(|| self.c.parry_pose(&self.at))
    }

    pub(crate) fn bounds(&self) -> Bounds {
        if let Some(local) = &self.c.hull_box {
            return Bounds(local.transform_by(self.pose()));
        }
        let Some((h, r)) = self.c.cylinder else {
            return Bounds(self.c.shape.compute_aabb(self.pose()));
        };
        // A cylinder along u: h|u_k| + r √(1 − u_k²) on each side along axis k
        // (parry finds the box with six support points).
        let rot = &self.at.rot;
        let half = Vector::from_array(std::array::from_fn(|k| {
            let u = rot[k][2];
            h * u.abs() + r * (1.0 - u * u).max(0.0).sqrt()
        }));
        let c = vector(self.at.trans);
        Bounds(Aabb::new(c - half, c + half))
    }

    /// A lower bound on the distance to `other` (bounding capsules), −∞ for half-spaces.
    pub(crate) fn lower_bound(&self, other: &Placed<'_>) -> f64 {
        if self.c.half_space || other.c.half_space {
            return f64::NEG_INFINITY;
        }
        self.outer().gap(other.outer())
    }

    fn outer(&self) -> &Capsule {
        self.d.outer.get_or_init(|| self.c.outer.moved(&self.at))
    }

    /// Whether the shapes overlap or touch: settled by the capsules around and inside
    /// them where they can, by parry otherwise.
    pub(crate) fn intersects(&self, other: &Placed<'_>) -> bool {
        if let Some(d) = self.cylinder_above(other) {
            return d <= 0.0;
        }
        if !self.c.half_space && !other.c.half_space {
            if self.lower_bound(other) > 0.0 {
                return false;
            }
            if let (Some(a), Some(b)) = (self.c.inner, other.c.inner) {
                if a.moved(&self.at).gap(&b.moved(&other.at)) <= 0.0 {
                    return true;
                }
            }
        }
        query::intersection_test(self.pose(), &*self.c.shape, other.pose(), &*other.c.shape)
            .map(|hit| hit.intersecting)
            .unwrap_or_else(|_| self.distance(other) <= 0.0)
    }

    /// The signed distance: the gap when apart, minus the penetration depth when not.
    pub(crate) fn distance(&self, other: &Placed<'_>) -> f64 {
        if let Some(d) = self.cylinder_above(other) {
            return d;
        }
        self.witness(other).distance
    }

    /// The signed distance with its witness points.
    pub(crate) fn witness(&self, other: &Placed<'_>) -> Witness {
        self.separation(other)
            .or_else(|| self.penetration(other))
            .unwrap_or(Witness {
                distance: 0.0,
                on_a: self.at.trans,
                on_b: other.at.trans,
            })
    }

    /// Whether `witness(other).distance` is not positive, without the penetration
    /// depth (EPA) that the witness of an overlap costs: `witness` takes GJK's
    /// separation when there is one, and otherwise a distance ≤ 0.
    pub(crate) fn touches(&self, other: &Placed<'_>) -> bool {
        // Not `> 0` (a NaN distance counts, as in `deepest_contact_in`).
        let apart = |w: Witness| w.distance.partial_cmp(&0.0) == Some(std::cmp::Ordering::Greater);
        self.separation(other).map_or(true, |w| !apart(w))
    }

    /// The closest points of two shapes apart, `None` when they touch or overlap.
    ///
    /// parry 0.31's GJK stops early on curved pairs (a cylinder's rim against
    /// another's): its distance can be ~1e-5 of the distance too long. For convex
    /// shapes the points are then refined by alternating exact projections (each
    /// point onto the other shape), which converges to the closest pair of two
    /// disjoint convex sets and never lengthens the distance.
    fn separation(&self, other: &Placed<'_>) -> Option<Witness> {
        let (a, b) = (&*self.c.shape, &*other.c.shape);
        let (mut p, mut q) = match query::closest_points(self.pose(), a, other.pose(), b, f64::MAX)
        {
            Ok(ClosestPoints::WithinMargin(p, q)) => (p, q),
            _ => return None,
        };
        let mut d = (q - p).length();
        if d <= 0.0 {
            return None;
        }
        if self.c.convex && other.c.convex {
            for _ in 0..REFINE_STEPS {
                let p2 = a.project_point(self.pose(), q, true).point;
                let q2 = b.project_point(other.pose(), p2, true).point;
                let d2 = (q2 - p2).length();
                if d2.is_nan() || d2 >= d {
                    break;
                }
                let gain = d - d2;
                (p, q, d) = (p2, q2, d2);
                if gain <= 1e-15 * d.max(1.0) {
                    break;
                }
            }
        }
        Some(Witness {
            distance: d,
            on_a: vec3(p),
            on_b: vec3(q),
        })
    }

    fn penetration(&self, other: &Placed<'_>) -> Option<Witness> {
        // parry 0.31.1's contact(support map, half-space) uses the half-space's pose
        // in the other's frame where it needs the inverse; asked with the half-space
        // first it is right, so ask that way and swap the points back.
        if other.c.half_space {
            let w = other.penetration(self)?;
            return Some(Witness {
                distance: w.distance,
                on_a: w.on_b,
                on_b: w.on_a,
            });
        }
        let (a, b) = (&*self.c.shape, &*other.c.shape);
        let c = query::contact(self.pose(), a, other.pose(), b, 0.0).ok()??;
        Some(Witness {
            distance: c.dist.min(0.0),
            on_a: vec3(c.point1),
            on_b: vec3(c.point2),
        })
    }
}
