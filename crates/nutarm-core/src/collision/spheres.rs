//! A collision path for robots made of spheres (MotionBenchMaker's spherized Panda,
//! VAMP's models): every sphere's exact signed distance to every primitive obstacle
//! (boxes, cylinders, spheres, capsules, half-spaces) in closed form, and every self
//! pair's, in structure-of-arrays loops over the spheres that the compiler
//! vectorises. Exact distances are the best lower bounds the edge walk can have, so
//! its conservative advancement takes the longest steps the motion bound allows.
//!
//! Used when every robot shape is a sphere and every obstacle a primitive; any other
//! robot or scene goes through parry (`clearances_unchecked`).

use super::CollisionOptions;
use crate::geometry::{RobotGeometry, Shape};
use crate::lie::{Se3, Vec3};
use crate::scene::Scene;

/// An obstacle in the closed forms' terms: its inverse pose (world → obstacle) and
/// its shape.
#[derive(Clone, Debug)]
enum Primitive {
    /// Half extents.
    Box([f64; 3]),
    /// Radius, half length (along z).
    Cylinder(f64, f64),
    Sphere(f64),
    /// Segment a–b (obstacle frame), radius.
    Capsule(Vec3, Vec3, f64),
    /// Outward normal (obstacle frame).
    HalfSpace(Vec3),
}

/// The robot's spheres and the scene's primitives.
#[derive(Clone, Debug)]
pub(crate) struct SphereWorld {
    /// Per sphere: link, centre in the link's frame, radius, tested against the scene.
    link: Vec<usize>,
    local: Vec<Vec3>,
    radius: Vec<f64>,
    to_scene: Vec<bool>,
    obstacles: Vec<(Se3, Primitive)>,
    /// Self pairs (indices into the spheres), empty without self-collision.
    pairs: Vec<[usize; 2]>,
}

/// The spheres' centres in the base frame (structure of arrays: x, y, z), scratch.
pub(crate) type Centres = [Vec<f64>; 3];

impl SphereWorld {
    /// The sphere path for this robot and scene, or `None` when some robot shape is
    /// not a sphere or some obstacle not a primitive.
    pub(crate) fn new(
        geometry: &RobotGeometry,
        scene: &Scene,
        options: CollisionOptions,
    ) -> Option<SphereWorld> {
        let shapes = geometry.shapes();
        let mut radius = Vec::with_capacity(shapes.len());
        for s in shapes {
            match s.shape {
                Shape::Sphere { radius: r } => radius.push(r),
                _ => return None,
            }
        }
        let mut obstacles = Vec::with_capacity(scene.obstacles().len());
        for o in scene.obstacles() {
            let p = match &o.shape {
                Shape::Box { size } => Primitive::Box(size.map(|x| x / 2.0)),
                Shape::Cylinder { radius, length } => Primitive::Cylinder(*radius, length / 2.0),
                Shape::Sphere { radius } => Primitive::Sphere(*radius),
                Shape::Capsule { a, b, radius } => Primitive::Capsule(*a, *b, *radius),
                Shape::HalfSpace { normal } => Primitive::HalfSpace(*normal),
                Shape::ConvexHull { .. } | Shape::Mesh { .. } => return None,
            };
            obstacles.push((o.pose.inverse(), p));
        }
        Some(SphereWorld {
            link: shapes.iter().map(|s| s.link).collect(),
            local: shapes.iter().map(|s| s.placement.trans).collect(),
            radius,
            to_scene: shapes
                .iter()
                .map(|s| options.check_base || s.link != 0)
                .collect(),
            obstacles,
            pairs: if options.self_collision {
                geometry.self_pairs().to_vec()
            } else {
                Vec::new()
            },
        })
    }

    /// Places the spheres on the link frames `frames` (`RobotGeometry::link_frames`).
    fn place(&self, frames: &[Se3], centres: &mut Centres) {
        for c in centres.iter_mut() {
            c.resize(self.link.len(), 0.0);
        }
        for k in 0..self.link.len() {
            let p = frames[self.link[k]].act_point(self.local[k]);
            for (c, x) in centres.iter_mut().zip(p) {
                c[k] = x;
            }
        }
    }

    /// Exact signed clearances at the link frames `frames` (the centres into `centres`): per sphere to the scene
    /// (+∞ where it is not tested or the scene is empty) and per self pair, into
    /// `to_scene` and `to_self` (resized).
    pub(crate) fn clearances(
        &self,
        frames: &[Se3],
        centres: &mut Centres,
        to_scene: &mut Vec<f64>,
        to_self: &mut Vec<f64>,
    ) {
        self.place(frames, centres);
        let n = self.link.len();
        to_scene.clear();
        to_scene.resize(n, f64::INFINITY);
        let [xs, ys, zs] = &*centres;
        let centres = [&xs[..], &ys[..], &zs[..]];
        for (inv, prim) in &self.obstacles {
            let out = &mut to_scene[..];
            match *prim {
                Primitive::Box(h) => nearest(out, centres, inv, |p| box_distance(p, h)),
                Primitive::Cylinder(rad, half) => {
                    nearest(out, centres, inv, |p| cylinder_distance(p, rad, half))
                }
                Primitive::Sphere(rad) => nearest(out, centres, inv, |p| {
                    (p[0] * p[0] + p[1] * p[1] + p[2] * p[2]).sqrt() - rad
                }),
                Primitive::Capsule(a, b, rad) => {
                    nearest(out, centres, inv, |p| segment_distance(p, a, b) - rad)
                }
                Primitive::HalfSpace(nrm) => nearest(out, centres, inv, |p| {
                    p[0] * nrm[0] + p[1] * nrm[1] + p[2] * nrm[2]
                }),
            }
        }
        for (k, d) in to_scene.iter_mut().enumerate() {
            *d = if self.to_scene[k] {
                *d - self.radius[k]
            } else {
                f64::INFINITY
            };
        }
        to_self.clear();
        to_self.extend(self.pairs.iter().map(|&[i, j]| {
            let (dx, dy, dz) = (xs[i] - xs[j], ys[i] - ys[j], zs[i] - zs[j]);
            (dx * dx + dy * dy + dz * dz).sqrt() - self.radius[i] - self.radius[j]
        }));
    }
}

/// out[k] = min(out[k], f(centre k in the obstacle's frame)): one obstacle against
/// every sphere, a loop over the arrays of centres (generic in `f`, so it is inlined
/// and vectorised).
#[inline]
fn nearest(out: &mut [f64], [xs, ys, zs]: [&[f64]; 3], inv: &Se3, f: impl Fn(Vec3) -> f64) {
    let (r, t) = (&inv.rot, inv.trans);
    for (k, o) in out.iter_mut().enumerate() {
        let (x, y, z) = (xs[k], ys[k], zs[k]);
        let p = [
            r[0][0] * x + r[0][1] * y + r[0][2] * z + t[0],
            r[1][0] * x + r[1][1] * y + r[1][2] * z + t[1],
            r[2][0] * x + r[2][1] * y + r[2][2] * z + t[2],
        ];
        *o = o.min(f(p));
    }
}

/// Signed distance from p to the box of half extents h centred at the origin.
fn box_distance(p: Vec3, h: [f64; 3]) -> f64 {
    let q = [p[0].abs() - h[0], p[1].abs() - h[1], p[2].abs() - h[2]];
    let out = [q[0].max(0.0), q[1].max(0.0), q[2].max(0.0)];
    let outside = (out[0] * out[0] + out[1] * out[1] + out[2] * out[2]).sqrt();
    outside + q[0].max(q[1]).max(q[2]).min(0.0)
}

/// Signed distance from p to the flat-ended cylinder along z (radius, half length).
fn cylinder_distance(p: Vec3, radius: f64, half: f64) -> f64 {
    let radial = (p[0] * p[0] + p[1] * p[1]).sqrt() - radius;
    let axial = p[2].abs() - half;
    let (a, b) = (radial.max(0.0), axial.max(0.0));
    (a * a + b * b).sqrt() + radial.max(axial).min(0.0)
}

/// Distance from p to the segment a–b.
fn segment_distance(p: Vec3, a: Vec3, b: Vec3) -> f64 {
    let ab = [b[0] - a[0], b[1] - a[1], b[2] - a[2]];
    let ap = [p[0] - a[0], p[1] - a[1], p[2] - a[2]];
    let len2 = ab[0] * ab[0] + ab[1] * ab[1] + ab[2] * ab[2];
    let t = if len2 > 0.0 {
        ((ap[0] * ab[0] + ap[1] * ab[1] + ap[2] * ab[2]) / len2).clamp(0.0, 1.0)
    } else {
        0.0
    };
    let d = [ap[0] - t * ab[0], ap[1] - t * ab[1], ap[2] - t * ab[2]];
    (d[0] * d[0] + d[1] * d[1] + d[2] * d[2]).sqrt()
}

#[cfg(test)]
mod tests;
