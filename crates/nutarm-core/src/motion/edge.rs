//! Validity of configurations and of straight joint-space edges between them.
//!
//! An edge a → b is walked from a by conservative advancement (Schwarzer, Saha &
//! Latombe 2005), pair by pair: at each checked configuration a lower bound on each
//! pair's distance is taken (closed forms and projections, the exact distance near
//! contact); each robot shape's motion over the next step is bounded at that
//! configuration (`MotionBound::rates`), and the step is the longest over which no
//! shape moves more than its clearance to the scene, nor the two shapes of a self pair
//! more than theirs together, so it cannot reach contact. The edge is
//! therefore free continuously, not only at its checks: a path that passes it passes
//! a check at any finer resolution. Configurations closer than a quarter of
//! `resolution` to contact count as blocked, which keeps the steps at least
//! `resolution` / 8 long where the edge grazes an obstacle (a grid of checks would
//! instead miss penetrations shallower than its spacing); on an edge whose free end is
//! itself closer than that, the floor is half that end's clearance. Joint limits hold along
//! every edge because the joint box is convex and both ends are checked inside it.

use super::bound::MotionBound;
use crate::algo::collision::{
    clearances_unchecked, collides_unchecked, distance_unchecked, CollisionOptions,
};
use crate::geometry::RobotGeometry;
use crate::model::Model;
use crate::scene::Scene;

/// The planner's view of the world: which configurations and edges are free.
#[derive(Debug)]
pub struct EdgeChecker<'a> {
    pub(crate) model: &'a Model,
    geometry: &'a RobotGeometry,
    scene: &'a Scene,
    options: CollisionOptions,
    pub(crate) bound: MotionBound,
    resolution: f64,
}

impl<'a> EdgeChecker<'a> {
    /// `resolution`: the checks' length scale (m): edges keep a clearance of
    /// `resolution` / 4 from contact (see the module).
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
        Ok(EdgeChecker {
            bound: MotionBound::new(model, geometry)?,
            model,
            geometry,
            scene,
            options,
            resolution,
        })
    }

    /// Whether `q` collides with the scene or the robot itself (limits not checked).
    pub fn collides(&self, q: &[f64]) -> bool {
        collides_unchecked(self.model, self.geometry, self.scene, q, self.options)
    }

    /// The checks' length scale, m.
    pub fn resolution(&self) -> f64 {
        self.resolution
    }

    /// Whether the whole edge a → b is free and `b` within the limits; `a` is assumed
    /// checked.
    pub fn edge_free(&self, a: &[f64], b: &[f64]) -> bool {
        self.model.within_limits(b) && self.free_until(a, b) >= 1.0
    }

    /// How far along a → b (the fraction of the edge) the motion is proven free: 1 when
    /// all of it is, else the last checked fraction that kept its clearance (0 when `a`
    /// itself has none). Limits are not checked.
    pub fn free_until(&self, a: &[f64], b: &[f64]) -> f64 {
        let mut q = vec![0.0; a.len()];
        let mut frames = Vec::with_capacity(a.len() + 1);
        let (mut to_scene, mut to_self, mut rates) = (Vec::new(), Vec::new(), Vec::new());
        let pairs = self.geometry.self_pairs();
        let distance =
            |q: &[f64]| distance_unchecked(self.model, self.geometry, self.scene, q, self.options);
        // s: the fraction of the edge walked.
        let (mut s, mut last) = (0.0, 0.0);
        let (mut floor, mut lowered, mut at_a) = (self.resolution / 4.0, false, f64::NAN);
        loop {
            for (qi, (x, y)) in q.iter_mut().zip(a.iter().zip(b)) {
                *qi = x + s * (y - x);
            }
            // Bounds above the floor stand for the distances (a smaller clearance only
            // shortens the step); at most the floor, the least is the distance.
            clearances_unchecked(
                self.model,
                self.geometry,
                self.scene,
                &q,
                self.options,
                floor,
                &mut to_scene,
                &mut to_self,
            );
            let d = to_scene
                .iter()
                .chain(&to_self)
                .fold(f64::INFINITY, |m, &x| m.min(x));
            if s == 0.0 && d <= floor {
                at_a = d;
            }
            if d <= floor && !lowered {
                // A free end closer to contact than the floor (a start or goal placed
                // near an obstacle) lowers it to half that end's clearance on this
                // edge, so the edge can leave or reach it; asked only here, as it
                // costs a query (two when a's distance was only bounded).
                lowered = true;
                let at_a = if at_a.is_nan() { distance(a) } else { at_a };
                let ends = at_a.min(distance(b));
                if ends > 0.0 {
                    floor = floor.min(ends / 2.0);
                }
            }
            if d <= floor {
                return last;
            }
            last = s;
            let delta = |i: usize| b[i] - a[i];
            self.bound.rates(
                self.model,
                self.geometry,
                &q,
                delta,
                &mut frames,
                &mut rates,
            );
            // The fraction s over which a shape with rate (A, R) moves at most m:
            // s A / (1 − s R) ≤ m.
            let within = |m: f64, a: f64, r: f64| {
                if m.is_finite() {
                    m / (a + m * r)
                } else {
                    f64::INFINITY
                }
            };
            let mut advance = f64::INFINITY;
            for (&m, &(ra, rr)) in to_scene.iter().zip(&rates) {
                advance = advance.min(within(m, ra, rr));
            }
            for (&m, &[i, j]) in to_self.iter().zip(pairs) {
                let ((ai, ri), (aj, rj)) = (rates[i], rates[j]);
                advance = advance.min(within(m, ai + aj, ri.max(rj)));
            }
            if s + advance >= 1.0 {
                return 1.0;
            }
            s += advance;
        }
    }
}
