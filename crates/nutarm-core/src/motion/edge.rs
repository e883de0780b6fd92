//! Validity of configurations and of straight joint-space edges between them.
//!
//! An edge a → b is walked from a by conservative advancement (Schwarzer, Saha &
//! Latombe 2005): at each checked configuration the signed distance d to the scene and
//! between the links is measured; no robot point can move more than the motion bound
//! of the next step, taken at that configuration (`MotionBound::step_from`), and two
//! points approach each other by at most twice that, so a step whose bound is d / 2
//! cannot reach contact. The edge is
//! therefore free continuously, not only at its checks: a path that passes it passes
//! a check at any finer resolution. Configurations closer than a quarter of
//! `resolution` to contact count as blocked, which keeps the steps at least
//! `resolution` / 8 long where the edge grazes an obstacle (a grid of checks would
//! instead miss penetrations shallower than its spacing); on an edge whose free end is
//! itself closer than that, the floor is half that end's clearance. Joint limits hold along
//! every edge because the joint box is convex and both ends are checked inside it.

use super::bound::MotionBound;
use crate::algo::collision::{
    clearance_bound_unchecked, collides_unchecked, distance_unchecked, CollisionOptions,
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
        let distance =
            |q: &[f64]| distance_unchecked(self.model, self.geometry, self.scene, q, self.options);
        // Most steps are decided by a cheap lower bound on the distance (a smaller d
        // only shortens the step); the exact distance is asked only where the bound
        // does not clear the floor. Returns (d, whether d is the exact distance).
        let clearance = |q: &[f64], floor: f64| {
            let bound =
                clearance_bound_unchecked(self.model, self.geometry, self.scene, q, self.options);
            if bound > floor {
                (bound, false)
            } else {
                (distance(q), true)
            }
        };
        // s: the fraction of the edge walked.
        let (mut s, mut last) = (0.0, 0.0);
        let (mut floor, mut lowered, mut at_a) = (self.resolution / 4.0, false, f64::NAN);
        loop {
            for (qi, (x, y)) in q.iter_mut().zip(a.iter().zip(b)) {
                *qi = x + s * (y - x);
            }
            let (d, exact) = clearance(&q, floor);
            if s == 0.0 {
                at_a = if exact { d } else { f64::NAN };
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
            // Up to d / 2 of point motion from here no contact can occur.
            let delta = |i: usize| b[i] - a[i];
            let advance =
                self.bound
                    .step_from(self.model, self.geometry, &q, delta, d / 2.0, &mut frames);
            if s + advance >= 1.0 {
                return 1.0;
            }
            s += advance;
        }
    }
}
