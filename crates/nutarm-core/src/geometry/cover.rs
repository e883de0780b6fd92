//! Spheres whose union contains a shape (a "cover"), built once at load: a sphere's
//! distance to an obstacle, less nothing, is then a lower bound on the shape's
//! distance to it wherever the sphere is the cover's nearest, so a robot of convex
//! hulls can be asked as a robot of spheres (closed forms) and get the exact
//! distance only near contact.
//!
//! A convex hull is cut into `k` slabs across its principal axis; each slab's part of
//! the hull is a convex polytope whose vertices are the hull's vertices in the slab
//! and the points where the hull's edges cross the slab's two planes, so a ball that
//! holds those points holds the whole part (a ball is convex), and the slabs' balls
//! hold the hull. `k` is chosen so that a slab is about half as long as the hull is
//! wide, which keeps each ball within about 12 % of the hull's half width.

use super::adapter::hull_edges;
use super::shape::Shape;
use super::{LinkShape, RobotGeometry};
use crate::lie::{dot, norm, symmetric_eigen3, vec_sub, Se3, Vec3};
use crate::model::Model;

/// The most spheres per shape.
pub(crate) const MAX_SPHERES: usize = 8;

/// Added to every radius, for the rounding of the points it is computed from
/// (about 1e-16 m on a robot's scale).
const PAD: f64 = 1e-9;

/// Spheres (centre, radius) in the shape's frame whose union contains `shape`; `None`
/// for a half-space (unbounded).
pub(crate) fn cover(shape: &Shape) -> Option<Vec<(Vec3, f64)>> {
    Some(match shape {
        Shape::Sphere { radius } => vec![([0.0; 3], *radius)],
        Shape::Box { size } => {
            let h = size.map(|x| x / 2.0);
            let corners: Vec<Vec3> = (0..8)
                .map(|c| std::array::from_fn(|k| if c >> k & 1 == 1 { h[k] } else { -h[k] }))
                .collect();
            hull_cover(&corners)
        }
        // A slab of a cylinder of radius r, ℓ long, lies within √(r² + (ℓ/2)²) of its
        // centre; a piece of a capsule's segment ℓ long within r + ℓ/2 of its midpoint.
        Shape::Cylinder { radius, length } => {
            let k = slabs(*length, 2.0 * radius);
            let l = length / k as f64;
            (0..k)
                .map(|j| {
                    let z = -length / 2.0 + (j as f64 + 0.5) * l;
                    ([0.0, 0.0, z], radius.hypot(l / 2.0) + PAD)
                })
                .collect()
        }
        Shape::Capsule { a, b, radius } => {
            let ab = vec_sub(*b, *a);
            let k = slabs(norm(ab), 2.0 * radius);
            (0..k)
                .map(|j| {
                    let t = (j as f64 + 0.5) / k as f64;
                    let c = std::array::from_fn(|i| a[i] + t * ab[i]);
                    (c, radius + norm(ab) / k as f64 / 2.0 + PAD)
                })
                .collect()
        }
        Shape::ConvexHull { points } => hull_cover(points),
        // A mesh's surface lies in its vertices' hull.
        Shape::Mesh { vertices, .. } => hull_cover(vertices),
        Shape::HalfSpace { .. } => return None,
    })
}

/// How many slabs a shape `length` long and `width` wide is cut into: each about half
/// as long as the shape is wide.
fn slabs(length: f64, width: f64) -> usize {
    if width <= 0.0 {
        return MAX_SPHERES;
    }
    ((2.0 * length / width).ceil() as usize).clamp(1, MAX_SPHERES)
}

/// The cover of the convex hull of `points` (see the module); one ball around all the
/// points where they span no volume.
fn hull_cover(points: &[Vec3]) -> Vec<(Vec3, f64)> {
    let Some((vertices, edges)) = hull_edges(points) else {
        return vec![enclosing(points)];
    };
    let n = vertices.len() as f64;
    let mean: Vec3 = std::array::from_fn(|k| vertices.iter().map(|v| v[k]).sum::<f64>() / n);
    let mut cov = [[0.0; 3]; 3];
    for v in &vertices {
        let d = vec_sub(*v, mean);
        for (r, row) in cov.iter_mut().enumerate() {
            for (c, x) in row.iter_mut().enumerate() {
                *x += d[r] * d[c];
            }
        }
    }
    let (values, vectors) = symmetric_eigen3(cov);
    let top = (0..3)
        .max_by(|&i, &j| values[i].total_cmp(&values[j]))
        .unwrap_or(0);
    let axis: Vec3 = std::array::from_fn(|r| vectors[r][top]);
    let t: Vec<f64> = vertices.iter().map(|&v| dot(axis, v)).collect();
    let (lo, hi) = t
        .iter()
        .fold((f64::INFINITY, f64::NEG_INFINITY), |(a, b), &x| {
            (a.min(x), b.max(x))
        });
    let width = 2.0
        * vertices
            .iter()
            .zip(&t)
            .map(|(&v, &tv)| {
                let d = vec_sub(v, mean);
                let along = tv - dot(axis, mean);
                (dot(d, d) - along * along).max(0.0).sqrt()
            })
            .fold(0.0, f64::max);
    let k = slabs(hi - lo, width);
    let plane = |j: usize| {
        if j == k {
            hi
        } else {
            lo + (hi - lo) * j as f64 / k as f64
        }
    };
    // The points where the edges cross the plane t = c (strictly: an end on the
    // plane is a vertex of both slabs).
    let crossings = |c: f64, out: &mut Vec<Vec3>| {
        for &[i, j] in &edges {
            let (ti, tj) = (t[i as usize], t[j as usize]);
            if (ti - c) * (tj - c) < 0.0 {
                let s = (c - ti) / (tj - ti);
                let (p, q) = (vertices[i as usize], vertices[j as usize]);
                out.push(std::array::from_fn(|r| p[r] + s * (q[r] - p[r])));
            }
        }
    };
    (0..k)
        .map(|j| {
            let (c0, c1) = (plane(j), plane(j + 1));
            let mut part: Vec<Vec3> = vertices
                .iter()
                .zip(&t)
                .filter(|&(_, &tv)| tv >= c0 && tv <= c1)
                .map(|(&v, _)| v)
                .collect();
            crossings(c0, &mut part);
            crossings(c1, &mut part);
            enclosing(&part)
        })
        .collect()
}

/// A ball around `points` (nonempty), near the smallest: from their box's centre,
/// Bădoiu and Clarkson's steps toward the farthest point, keeping the best.
fn enclosing(points: &[Vec3]) -> (Vec3, f64) {
    const STEPS: usize = 100;
    let reach = |c: Vec3| {
        points
            .iter()
            .map(|&p| norm(vec_sub(p, c)))
            .fold(0.0, f64::max)
    };
    let farthest = |c: Vec3| {
        points
            .iter()
            .copied()
            .max_by(|&p, &q| norm(vec_sub(p, c)).total_cmp(&norm(vec_sub(q, c))))
            .unwrap_or(c)
    };
    let lo: Vec3 =
        std::array::from_fn(|k| points.iter().map(|p| p[k]).fold(f64::INFINITY, f64::min));
    let hi: Vec3 = std::array::from_fn(|k| {
        points
            .iter()
            .map(|p| p[k])
            .fold(f64::NEG_INFINITY, f64::max)
    });
    let mut c: Vec3 = std::array::from_fn(|k| 0.5 * (lo[k] + hi[k]));
    let mut best = (c, reach(c));
    for i in 1..=STEPS {
        let p = farthest(c);
        let w = 1.0 / (i as f64 + 1.0);
        c = std::array::from_fn(|k| c[k] + w * (p[k] - c[k]));
        let r = reach(c);
        if r < best.1 {
            best = (c, r);
        }
    }
    (best.0, best.1 * (1.0 + 1e-12) + PAD)
}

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

#[cfg(test)]
mod tests;
