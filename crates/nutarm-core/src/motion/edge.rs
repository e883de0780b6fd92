//! Validity of configurations and of straight joint-space edges between them.
//!
//! An edge a → b is walked from a by conservative advancement (Schwarzer, Saha &
//! Latombe 2005), pair by pair: at each checked configuration a lower bound on each
//! pair's distance is taken (closed forms and projections; the exact distance only
//! next to an end near contact, below); each robot shape's motion over the next step is bounded at that
//! configuration (`MotionBound::rates`), and the step is the longest over which no
//! shape moves more than its clearance to the scene, nor the two shapes of a self pair
//! more than theirs together, so it cannot reach contact. The edge is
//! therefore free continuously, not only at its checks: a path that passes it passes
//! a check at any finer resolution.
//!
//! A bound taken at one step stays a bound at the next, less how far its shapes can
//! have moved (the motion bound over the step), so the walk asks a pair again only
//! once its bound has lost half its margin or nears the floor (`Stale`): along an
//! edge past one obstacle, only the shapes near it are asked at every step. The bounds
//! where a walk stops are handed back (`walk`), and the tree keeps them with the node it
//! places there, so the next walk from that node starts with them too.
//!
//! Configurations whose bounds come within `resolution` of contact count as blocked,
//! so the paths keep that clearance, a blocked step leaves its tree node that far off
//! the obstacle, and the walk never needs an exact distance for primitives: their
//! cheap bounds decide (hulls and meshes, whose only cheap bound is a loose capsule,
//! get exact distances within a few floors of contact: `exact_below`).
//! A floor at the contact itself would leave nodes on the walls, and every later edge
//! from them crawled along the wall in sub-millimetre steps (most of the planner's
//! time went there). An edge whose free end is itself within `resolution` of contact
//! (a start or goal placed near an obstacle) must still leave or reach it: there the
//! floor drops to a quarter of `resolution` or half that end's clearance, whichever is
//! less, with exact distances below it. Joint limits hold along every edge because the
//! joint box is convex and both ends are checked inside it.
//!
//! A yes-or-no question about an edge (`clear`: the shortcutter's, and the tree's when
//! a blocked step is dropped whole) first probes a few of its points for collision,
//! which refutes most of the edges that cross an obstacle in a few checks instead of a
//! walk up to it. On the sphere path it is answered by bisection instead (`certified`):
//! each checked point's step holds both ways, so it certifies an interval around it,
//! and the intervals left are checked at their midpoints, coarse to fine. An edge
//! through an obstacle is refuted at the first point inside it, without probes.
//!
//! A robot of hulls or meshes among primitives takes the sphere path too, over the
//! spheres that contain its shapes (their covers, `cover`): the covers' clearances
//! bound the shapes' from below, and the shapes' own bounds (exact near contact) are
//! taken only where a cover comes within the floor.

mod bisect;
mod clearances;
mod cover;
mod walk;

use clearances::least;
pub(crate) use clearances::Clearances;

use super::bound::MotionBound;
use super::lerp_into;
use crate::collision::{
    clearance_bounds, collides_unchecked, distance_unchecked, ClearancesOut, CollisionOptions,
    Refresh, SphereWorld, World,
};
use crate::geometry::RobotGeometry;
use crate::lie::Se3;
use crate::model::Model;
use crate::scene::Scene;
use std::cell::RefCell;

/// The planner's view of the world: which configurations and edges are free.
#[derive(Debug)]
pub struct EdgeChecker<'a> {
    pub(crate) model: &'a Model,
    geometry: &'a RobotGeometry,
    scene: &'a Scene,
    options: CollisionOptions,
    pub(crate) bound: MotionBound,
    resolution: f64,
    /// The noted ends within `resolution` of contact, with their distances.
    close_ends: Vec<(Vec<f64>, f64)>,
    /// The closed-form path for a robot of spheres among primitives (exact
    /// clearances, no parry), when it applies.
    spheres: Option<SphereWorld>,
    /// Whether some robot shape is a convex hull or a mesh (see `exact_below`).
    hulls: bool,
    /// For hulls and meshes among primitives: the sphere path over spheres that
    /// contain the shapes, asked before parry (`cover`).
    cover: Option<cover::Covers>,
    scratch: RefCell<Scratch>,
    /// The walk's own buffers (a walk's probes use `scratch`).
    walking: RefCell<Scratch>,
}

/// Buffers a configuration's query or a walk reuses (the checker serves one search
/// at a time), so that no check allocates.
#[derive(Debug, Default)]
struct Scratch {
    q: Vec<f64>,
    frames: Vec<Se3>,
    centres: crate::collision::Centres,
    to_scene: Vec<f64>,
    to_self: Vec<f64>,
    rates: super::bound::Rates,
    /// The sphere path's: joint axes for `MotionBound::chain_into`, and the intervals
    /// `certified` has still to check.
    axes: Vec<(crate::lie::Vec3, f64)>,
    queue: Vec<(f64, f64)>,
}

/// For a robot of hulls or meshes, pairs whose cheap bound is within this multiple of
/// the floor get their exact distance in the walk (`EdgeChecker::exact_below`).
const HULL_EXACT: f64 = 4.0;

impl<'a> EdgeChecker<'a> {
    /// `resolution`: the checks' length scale (m): edges keep a clearance of
    /// `resolution` from contact, less only near an end that is itself closer (see
    /// the module).
    pub fn new(
        model: &'a Model,
        geometry: &'a RobotGeometry,
        scene: &'a Scene,
        options: CollisionOptions,
        resolution: f64,
    ) -> crate::Result<Self> {
        crate::error::check_finite("resolution", &[resolution])?;
        if resolution <= 0.0 {
            return Err(crate::Error::InvalidValue {
                name: "resolution".into(),
                value: resolution,
                expected: "a positive length in metres".into(),
            });
        }
        let spheres = SphereWorld::new(geometry, scene, options);
        let hulls = geometry.shapes().iter().any(|s| {
            matches!(
                s.shape,
                crate::geometry::Shape::ConvexHull { .. } | crate::geometry::Shape::Mesh { .. }
            )
        });
        let bound = MotionBound::new(model, geometry)?;
        let cover = match spheres {
            None if hulls => cover::Covers::new(model, geometry, scene, options),
            _ => None,
        };
        Ok(EdgeChecker {
            // Sphere clearances are measured from the centres.
            bound: if spheres.is_some() {
                bound.centred()
            } else {
                bound
            },
            model,
            geometry,
            scene,
            options,
            resolution,
            close_ends: Vec::new(),
            spheres,
            hulls,
            cover,
            scratch: RefCell::default(),
            walking: RefCell::default(),
        })
    }

    /// The same checker on the general path (parry, the shapes' full levers), the
    /// reference the sphere path is tested against.
    #[cfg(test)]
    pub(crate) fn general(mut self) -> crate::Result<Self> {
        self.spheres = None;
        self.cover = None;
        self.bound = MotionBound::new(self.model, self.geometry)?;
        Ok(self)
    }

    /// Whether `q` collides with the scene or the robot itself (limits not checked).
    pub fn collides(&self, q: &[f64]) -> bool {
        match &self.spheres {
            Some(sw) => {
                let s = &mut *self.scratch.borrow_mut();
                crate::algo::fk::link_frames(self.model, q, &mut s.frames);
                sw.collides(&s.frames, &mut s.centres)
            }
            None => {
                // Free inside free covers; parry decides where a cover touches.
                if let Some(cover) = &self.cover {
                    let s = &mut *self.scratch.borrow_mut();
                    crate::algo::fk::link_frames(self.model, q, &mut s.frames);
                    if cover.free(&s.frames, &mut s.centres) {
                        return false;
                    }
                }
                collides_unchecked(self.model, self.geometry, self.scene, q, self.options)
            }
        }
    }

    /// The floor of an edge a → b: `resolution`, or less where an end is itself
    /// closer to contact (see the module).
    fn floor(&self, a: &[f64], b: &[f64]) -> Option<f64> {
        let ends = self
            .close_ends
            .iter()
            .filter(|(e, _)| e == a || e == b)
            .fold(f64::INFINITY, |m, &(_, d)| m.min(d));
        ends.is_finite()
            .then(|| (self.resolution / 4.0).min(ends / 2.0))
    }

    /// Below which cheap bound a walk with floor `floor` asks a pair's exact distance.
    /// A hull's or mesh's only cheap bound is its bounding capsule's, centimetres loose
    /// on a Panda link: taken as the clearance, it called a link blocked wherever its
    /// capsule came within the floor of a shelf (the meshes solved 1 of 70 MBM
    /// problems), so near the floor these pairs get GJK's distance. Primitives' closed
    /// bounds are close to exact: they keep the cheap bounds down to the floor.
    fn exact_below(&self, floor: f64) -> f64 {
        if self.hulls {
            HULL_EXACT * floor
        } else {
            f64::NEG_INFINITY
        }
    }

    /// The checks' length scale, m.
    pub fn resolution(&self) -> f64 {
        self.resolution
    }

    /// Whether the whole edge a → b is free and `b` within the limits; `a` is assumed
    /// checked.
    pub fn edge_free(&self, a: &[f64], b: &[f64]) -> bool {
        self.model.within_limits(b) && self.clear(a, b, None).is_some()
    }

    /// Whether the whole edge a → b is free (limits not checked; `a` assumed checked),
    /// with the bounds at `b` for the tree (`walk`; `at_a` as there).
    pub(crate) fn clear(
        &self,
        a: &[f64],
        b: &[f64],
        at_a: Option<&Clearances>,
    ) -> Option<Clearances> {
        if self.spheres.is_some() || self.cover.is_some() {
            return self.certified(a, b).then(Clearances::default);
        }
        if self.probe_hits(a, b) {
            return None;
        }
        let (reach, kept) = self.walk(a, b, at_a);
        (reach >= 1.0).then_some(kept)
    }

    /// Whether a few points of a → b, in bisection order (the midpoint first), collide:
    /// most edges the shortcutter asks about pass through an obstacle, and a probe
    /// finds it long before the walk from `a` gets there. A colliding point has no
    /// clearance, so the walk would refuse the edge too: the answer is the same, only
    /// sooner. Probes are spaced at most `PROBE_SPACING` of the motion bound apart,
    /// and at most `2^PROBE_LEVELS − 1` of them.
    pub(crate) fn probe_hits(&self, a: &[f64], b: &[f64]) -> bool {
        const PROBE_SPACING: f64 = 0.05;
        const PROBE_LEVELS: u32 = 5;
        let levels = (self.bound.sweep(a, b) / PROBE_SPACING)
            .log2()
            .ceil()
            .clamp(0.0, PROBE_LEVELS as f64) as u32;
        let mut q = vec![0.0; a.len()];
        (1..=levels).any(|level| {
            let parts = 1u32 << level;
            (1..parts).step_by(2).any(|k| {
                lerp_into(a, b, k as f64 / parts as f64, &mut q);
                self.collides(&q)
            })
        })
    }

    /// How far along a → b (the fraction of the edge) the motion is proven free: 1 when
    /// all of it is, else the last checked fraction that kept its clearance (0 when `a`
    /// itself has none). Limits are not checked.
    pub fn free_until(&self, a: &[f64], b: &[f64]) -> f64 {
        self.walk(a, b, None).0
    }

    /// Notes a start or goal: where the walk's bounds put it within `resolution` of
    /// contact, edges from or to it may come closer (see the module). The planner's
    /// own nodes are placed beyond `resolution`, so these are the only such ends,
    /// measured once here.
    pub(crate) fn note_end(&mut self, q: &[f64]) {
        if let Some(sw) = &self.spheres {
            let s = &mut *self.scratch.borrow_mut();
            s.q.clear();
            s.q.extend_from_slice(q);
            // No motion: only the clearance is asked.
            let (d, _) = self.certify_at(sw, q, q, self.resolution, f64::INFINITY, s);
            if d <= self.resolution && d > 0.0 {
                self.close_ends.push((q.to_vec(), d));
            }
            return;
        }
        let (mut to_scene, mut to_self) = (Vec::new(), Vec::new());
        let (m, g, s, o) = (self.model, self.geometry, self.scene, self.options);
        let world = World {
            model: m,
            geometry: g,
            scene: s,
            options: o,
        };
        let out = ClearancesOut {
            to_scene: &mut to_scene,
            to_self: &mut to_self,
        };
        clearance_bounds(
            &world,
            q,
            f64::NEG_INFINITY,
            Refresh::ALL,
            &mut Vec::new(),
            out,
        );
        if least(&to_scene, &to_self) > self.resolution {
            return;
        }
        let d = distance_unchecked(m, g, s, q, o);
        if d > 0.0 {
            self.close_ends.push((q.to_vec(), d));
        }
    }
}

#[cfg(test)]
mod tests;
