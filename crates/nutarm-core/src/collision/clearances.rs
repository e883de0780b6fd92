//! Lower bounds on each robot shape's clearance to the scene and each self pair's, for
//! the planner's edge walk (`motion::edge`), which advances pair by pair and carries
//! bounds from one step to the next.

use super::{scene_shapes, CollisionOptions};
use crate::geometry::adapter::Placed;
use crate::geometry::RobotGeometry;
use crate::lie::Se3;
use crate::model::Model;
use crate::scene::Scene;

/// Which clearances a call recomputes: the robot shapes' to the scene and the self
/// pairs', by index; an empty list means all (and sizes the outputs).
#[derive(Clone, Copy, Debug, Default)]
pub(crate) struct Refresh<'a> {
    pub shapes: &'a [bool],
    pub pairs: &'a [bool],
}

impl Refresh<'_> {
    pub(crate) const ALL: Refresh<'static> = Refresh {
        shapes: &[],
        pairs: &[],
    };
}

/// Lower bounds on the clearances at `q`, for the edge walk's per-pair advancement:
/// `to_scene[i]`, robot shape i's to the scene (+∞ where it is not tested), and
/// `to_self[p]`, self pair p's (`geometry.self_pairs()`, empty without self-collision).
/// Each pair gets its cheap bound (`Placed::clearance_bound`), and its exact distance
/// where that bound is at most `near`, so a value at most `near` is the distance.
/// Entries that `refresh` leaves out keep their values. `frames` is left holding the
/// link frames at `q` (the edge walk's motion bound reuses them).
#[allow(clippy::too_many_arguments)]
pub(crate) fn clearances_unchecked(
    model: &Model,
    geometry: &RobotGeometry,
    scene: &Scene,
    q: &[f64],
    options: CollisionOptions,
    near: f64,
    refresh: Refresh<'_>,
    frames: &mut Vec<Se3>,
    to_scene: &mut Vec<f64>,
    to_self: &mut Vec<f64>,
) {
    // Only the shapes asked about are placed: most steps of a walk ask one or two.
    crate::algo::fk::link_frames(model, q, frames);
    // `beat`: a pair whose value cannot go below it is not refined (see
    // `Placed::clearance_bound`); a shape's clearance is the least of its pairs.
    let pair = |a: &Placed<'_>, b: &Placed<'_>, beat: f64| {
        let bound = a.clearance_bound(b, beat.max(near));
        if bound > near {
            bound
        } else {
            a.distance(b)
        }
    };
    if refresh.shapes.is_empty() {
        to_scene.clear();
        to_scene.resize(geometry.shapes().len(), f64::INFINITY);
    }
    for i in scene_shapes(geometry, options) {
        if !refresh.shapes.get(i).copied().unwrap_or(true) {
            continue;
        }
        let shape = &geometry.place(i, frames);
        let mut best = f64::INFINITY;
        for &k in scene.unbounded() {
            best = best.min(pair(shape, &scene.placed(k), best));
        }
        scene
            .broadphase()
            .within(&shape.bounds(), &mut best, |k, best| {
                *best = best.min(pair(shape, &scene.placed(k), *best));
            });
        to_scene[i] = best;
    }
    if !options.self_collision {
        to_self.clear();
        return;
    }
    let pairs = geometry.self_pairs();
    if refresh.pairs.is_empty() {
        to_self.clear();
        to_self.resize(pairs.len(), f64::INFINITY);
    }
    for (p, &[i, j]) in pairs.iter().enumerate() {
        if refresh.pairs.get(p).copied().unwrap_or(true) {
            let (a, b) = (geometry.place(i, frames), geometry.place(j, frames));
            to_self[p] = pair(&a, &b, f64::INFINITY);
        }
    }
}
