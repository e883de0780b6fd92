//! Validity of configurations and of straight joint-space edges between them.
//!
//! An edge a → b is checked at n + 1 configurations a + (k/n)(b − a), with n chosen so
//! that the motion bound (`MotionBound::sweep`) of one step is at most `resolution`:
//! between two checked configurations no point of the robot moves further than that.
//! The checks run coarse to fine (the end, then the midpoint, the quarters, …) so that
//! an edge through an obstacle fails after a few queries. Joint limits hold along every
//! edge because the joint box is convex and both ends are checked inside it.

use super::bound::MotionBound;
use crate::algo::collision::{collides_unchecked, CollisionOptions};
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
    /// `resolution`: the largest motion (m) of any robot point between two checks.
    pub fn new(
        model: &'a Model,
        geometry: &'a RobotGeometry,
        scene: &'a Scene,
        options: CollisionOptions,
        resolution: f64,
    ) -> crate::Result<Self> {
        crate::error::check_finite("resolution", &[resolution])?;
        if resolution <= 0.0 {
            return Err(crate::Error::InvalidArgument(format!(
                "resolution = {resolution}: give a positive length in metres"
            )));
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

    /// Within the limits and free of collision.
    pub fn valid(&self, q: &[f64]) -> bool {
        self.model.within_limits(q) && !self.collides(q)
    }

    /// The number of steps that keeps every point's motion per step within resolution.
    pub fn steps(&self, a: &[f64], b: &[f64]) -> usize {
        let n = (self.bound.sweep(a, b) / self.resolution).ceil();
        (n as usize).max(1)
    }

    /// Whether every configuration checked on a → b is free; `a` is assumed checked.
    pub fn edge_free(&self, a: &[f64], b: &[f64]) -> bool {
        if !self.valid(b) {
            return false;
        }
        let n = self.steps(a, b);
        let mut q = vec![0.0; a.len()];
        let mut stride = n.next_power_of_two() / 2;
        while stride >= 1 {
            // The odd multiples of stride below n: each k in 1..n once over all strides.
            let mut k = stride;
            while k < n {
                let s = k as f64 / n as f64;
                for (qi, (x, y)) in q.iter_mut().zip(a.iter().zip(b)) {
                    *qi = x + s * (y - x);
                }
                if self.collides(&q) {
                    return false;
                }
                k += 2 * stride;
            }
            stride /= 2;
        }
        true
    }
}
