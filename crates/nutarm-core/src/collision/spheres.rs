//! A collision path for robots made of spheres (MotionBenchMaker's spherized Panda,
//! VAMP's models): every sphere's exact signed distance to every primitive obstacle
//! (boxes, cylinders, spheres, capsules, half-spaces) in closed form, and every self
//! pair's. Exact distances are the best lower bounds the edge walk can have, so its
//! conservative advancement takes the longest steps the motion bound allows.
//!
//! Each link's spheres sit inside one bounding ball (built once): a ball's distance to
//! an obstacle, or to another link's ball, is a lower bound for every sphere (or
//! sphere pair) inside, so the spheres inside are visited only where that bound could
//! matter (`certify`: it could shorten the step or reach the floor; `collides`: it is
//! not above 0). On the Panda that leaves most of the 690 self pairs and most
//! sphere–obstacle pairs to a handful of ball tests per configuration. Below each
//! link ball, cells of at most 4 neighbouring spheres (`cells`) are the second level.
//!
//! Used when every robot shape is a sphere and every obstacle a primitive; any other
//! robot or scene goes through parry (`clearance_bounds`).

use super::CollisionOptions;
use crate::geometry::{RobotGeometry, Shape};
use crate::lie::{Se3, Vec3};
use crate::scene::Scene;
use cells::{Block, Cell};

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
    /// Per sphere: link, centre in the link's frame, radius.
    link: Vec<usize>,
    local: Vec<Vec3>,
    radius: Vec<f64>,
    obstacles: Vec<(Se3, Primitive)>,
    /// Per link that carries spheres: its bounding ball and its cells.
    balls: Vec<Ball>,
    cells: Vec<Cell>,
    /// Self pairs grouped by their links' balls (empty without self-collision).
    groups: Vec<Group>,
}

/// A ball around all of one link's spheres (the link's frame).
#[derive(Clone, Debug)]
struct Ball {
    link: usize,
    local: Vec3,
    radius: f64,
    /// The farthest sphere centre from the ball's (what the centres' motion adds to
    /// the ball centre's).
    reach: f64,
    /// Its cells that hold spheres tested against the scene (none: the ball is not
    /// tested against the scene).
    cells: Vec<usize>,
}

/// The self pairs between two links, by pairs of their cells: per sphere of the
/// farther link (higher on the chain, whose motion relative to the nearer link is
/// what changes the pairs' distances), the nearer link's spheres it is paired with.
#[derive(Clone, Debug)]
struct Group {
    /// The balls of the nearer and the farther link.
    near: usize,
    far: usize,
    blocks: Vec<Block>,
}

/// Per sphere of a farther link, its partners on the nearer one.
type Rows = Vec<(usize, Vec<usize>)>;

/// The bounding ball of spheres (centres, radii): centred at their centres' mean,
/// reaching the farthest sphere's far side.
fn bounding_ball(centres: &[Vec3], radii: &[f64]) -> (Vec3, f64) {
    let n = centres.len() as f64;
    let mut c = [0.0; 3];
    for p in centres {
        for (ci, pi) in c.iter_mut().zip(p) {
            *ci += pi / n;
        }
    }
    let r = centres
        .iter()
        .zip(radii)
        .map(|(p, r)| dist(*p, c) + r)
        .fold(0.0, f64::max);
    (c, r)
}

fn dist(a: Vec3, b: Vec3) -> f64 {
    let d = [a[0] - b[0], a[1] - b[1], a[2] - b[2]];
    (d[0] * d[0] + d[1] * d[1] + d[2] * d[2]).sqrt()
}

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
        let link: Vec<usize> = shapes.iter().map(|s| s.link).collect();
        let local: Vec<Vec3> = shapes.iter().map(|s| s.placement.trans).collect();
        let to_scene: Vec<bool> = link.iter().map(|&l| options.check_base || l != 0).collect();
        let mut ball_of = vec![usize::MAX; shapes.len()];
        let mut cell_of = vec![usize::MAX; shapes.len()];
        let mut balls: Vec<Ball> = Vec::new();
        let mut cells: Vec<Cell> = Vec::new();
        for l in 0..=link.iter().copied().max().unwrap_or(0) {
            let on: Vec<usize> = (0..shapes.len()).filter(|&k| link[k] == l).collect();
            if on.is_empty() {
                continue;
            }
            let centres: Vec<Vec3> = on.iter().map(|&k| local[k]).collect();
            let radii: Vec<f64> = on.iter().map(|&k| radius[k]).collect();
            let (c, r) = bounding_ball(&centres, &radii);
            let reach = centres.iter().map(|&p| dist(p, c)).fold(0.0, f64::max);
            let mut mine = Vec::new();
            for members in cells::split(&on, &local) {
                for &k in &members {
                    cell_of[k] = cells.len();
                }
                let cell = cells::cell(l, &members, &local, &radius, &to_scene);
                if !cell.to_scene.is_empty() {
                    mine.push(cells.len());
                }
                cells.push(cell);
            }
            for &k in &on {
                ball_of[k] = balls.len();
            }
            balls.push(Ball {
                link: l,
                local: c,
                radius: r,
                reach,
                cells: mine,
            });
        }
        // (near ball, far ball, rows: far sphere and its near partners)
        let mut groups: Vec<(usize, usize, Rows)> = Vec::new();
        let pairs = geometry
            .self_pairs()
            .iter()
            .filter(|_| options.self_collision);
        for &[i, j] in pairs {
            let (n, f) = if link[i] <= link[j] { (i, j) } else { (j, i) };
            let (near, far) = (ball_of[n], ball_of[f]);
            let g = match groups.iter().position(|g| (g.0, g.1) == (near, far)) {
                Some(g) => g,
                None => {
                    groups.push((near, far, Vec::new()));
                    groups.len() - 1
                }
            };
            let rows = &mut groups[g].2;
            match rows.iter_mut().find(|r| r.0 == f) {
                Some(r) => r.1.push(n),
                None => rows.push((f, vec![n])),
            }
        }
        let groups = groups
            .into_iter()
            .map(|(near, far, rows)| Group {
                near,
                far,
                blocks: cells::blocks(&rows, &cell_of),
            })
            .collect();
        Some(SphereWorld {
            link,
            local,
            radius,
            obstacles,
            balls,
            cells,
            groups,
        })
    }

    /// Every sphere's exact clearance to the scene (+∞ where it is not tested or the
    /// scene is empty) and every self pair's at the link frames `frames`, one by one:
    /// the reference `certify` and `collides` are tested against (`pairs`: the
    /// geometry's self pairs).
    #[cfg(test)]
    pub(crate) fn clearances(&self, frames: &[Se3], pairs: &[[usize; 2]]) -> (Vec<f64>, Vec<f64>) {
        let centre = |k: usize| frames[self.link[k]].act_point(self.local[k]);
        let to_scene = (0..self.link.len())
            .map(
                |k| match self.cells.iter().any(|c| c.to_scene.contains(&k)) {
                    true => self
                        .obstacles
                        .iter()
                        .map(|(inv, prim)| prim.distance(inv.act_point(centre(k))) - self.radius[k])
                        .fold(f64::INFINITY, f64::min),
                    false => f64::INFINITY,
                },
            )
            .collect();
        let to_self = pairs
            .iter()
            .map(|&[i, j]| dist(centre(i), centre(j)) - self.radius[i] - self.radius[j])
            .collect();
        (to_scene, to_self)
    }
}

impl Primitive {
    /// Signed distance from p (obstacle frame) to the primitive (inlined: it is the
    /// inner loop of every certificate).
    #[inline(always)]
    fn distance(&self, p: Vec3) -> f64 {
        match *self {
            Primitive::Box(h) => box_distance(p, h),
            Primitive::Cylinder(rad, half) => cylinder_distance(p, rad, half),
            Primitive::Sphere(rad) => (p[0] * p[0] + p[1] * p[1] + p[2] * p[2]).sqrt() - rad,
            Primitive::Capsule(a, b, rad) => segment_distance(p, a, b) - rad,
            Primitive::HalfSpace(nrm) => p[0] * nrm[0] + p[1] * nrm[1] + p[2] * nrm[2],
        }
    }
}

/// Signed distance from p to the box of half extents h centred at the origin.
#[inline]
fn box_distance(p: Vec3, h: [f64; 3]) -> f64 {
    let q = [p[0].abs() - h[0], p[1].abs() - h[1], p[2].abs() - h[2]];
    let out = [q[0].max(0.0), q[1].max(0.0), q[2].max(0.0)];
    let outside = (out[0] * out[0] + out[1] * out[1] + out[2] * out[2]).sqrt();
    outside + q[0].max(q[1]).max(q[2]).min(0.0)
}

/// Signed distance from p to the flat-ended cylinder along z (radius, half length).
#[inline]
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

mod cells;
mod centres;
mod certify;
pub(crate) use centres::Centres;

#[cfg(test)]
pub(crate) mod tests;
