//! Lower bounds on each robot shape's clearance to the scene and each self pair's, for
//! the planner's edge walk (`motion::edge`), which advances pair by pair and carries
//! bounds from one step to the next.

use std::ops::ControlFlow;

use super::walk::{walk, OnFrames, Reach, Side, Tested, Visitor, World};
use crate::geometry::adapter::Placed;
use crate::lie::Se3;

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

/// The clearances a call fills: `to_scene[i]`, robot shape i's to the scene (+∞
/// where it is not tested), and `to_self[p]`, self pair p's
/// (`geometry.self_pairs()`, empty without self-collision).
#[derive(Debug)]
pub(crate) struct ClearancesOut<'a> {
    pub to_scene: &'a mut Vec<f64>,
    pub to_self: &'a mut Vec<f64>,
}

/// Lower bounds on the clearances at `q`, for the edge walk's per-pair advancement.
/// Each pair gets its cheap bound (`Placed::clearance_bound`), and its exact distance
/// where that bound is at most `near`, so a value at most `near` is the distance
/// (for hulls: to rounding where apart, and 0 where touching, `Placed::walk_distance`).
/// Entries that `refresh` leaves out keep their values. `frames` is left holding the
/// link frames at `q` (the edge walk's motion bound reuses them). Only the shapes
/// asked about are placed: most steps of a walk ask one or two.
pub(crate) fn clearance_bounds(
    world: &World<'_>,
    q: &[f64],
    near: f64,
    refresh: Refresh<'_>,
    frames: &mut Vec<Se3>,
    out: ClearancesOut<'_>,
) {
    crate::algo::fk::link_frames(world.model, q, frames);
    let (geometry, options) = (world.geometry, world.options);
    if refresh.shapes.is_empty() {
        out.to_scene.clear();
        out.to_scene.resize(geometry.shapes().len(), f64::INFINITY);
    }
    if !options.self_collision {
        out.to_self.clear();
    } else if refresh.pairs.is_empty() {
        out.to_self.clear();
        out.to_self
            .resize(geometry.self_pairs().len(), f64::INFINITY);
    }
    let mut bounds = Bounds {
        near,
        refresh,
        best: f64::INFINITY,
        out,
    };
    let shapes = OnFrames { geometry, frames };
    let _ = walk(geometry, world.scene, options, &shapes, &mut bounds);
}

/// The clearances of the shapes and pairs `refresh` asks for: a shape's is the least
/// of its scene pairs (`best` while they are walked), a self pair's its own.
struct Bounds<'a> {
    near: f64,
    refresh: Refresh<'a>,
    best: f64,
    out: ClearancesOut<'a>,
}

impl Bounds<'_> {
    /// A pair's value: its cheap bound, or its distance where that bound is at most
    /// `near` (for hulls a bound exact to rounding where apart, 0 where touching:
    /// `Placed::walk_distance`). A pair whose value cannot go below `beat` is not
    /// refined (see `Placed::clearance_bound`).
    fn pair(&self, a: &Placed<'_>, b: &Placed<'_>, beat: f64) -> f64 {
        let bound = a.clearance_bound(b, beat.max(self.near));
        if bound > self.near {
            bound
        } else {
            a.walk_distance(b)
        }
    }
}

impl Visitor for Bounds<'_> {
    fn reach(&self, side: Side) -> Reach {
        match side {
            Side::Scene => Reach::Below(self.best),
            Side::Own => Reach::Every,
        }
    }

    fn begin_shape(&mut self, i: usize) -> bool {
        self.best = f64::INFINITY;
        self.refresh.shapes.get(i).copied().unwrap_or(true)
    }

    fn end_shape(&mut self, i: usize) {
        self.out.to_scene[i] = self.best;
    }

    fn takes_pair(&mut self, p: usize) -> bool {
        self.refresh.pairs.get(p).copied().unwrap_or(true)
    }

    fn visit(&mut self, pair: Tested, a: &Placed<'_>, b: &Placed<'_>) -> ControlFlow<()> {
        match pair {
            Tested::Obstacle { .. } => self.best = self.best.min(self.pair(a, b, self.best)),
            Tested::Own { pair: p, .. } => self.out.to_self[p] = self.pair(a, b, f64::INFINITY),
        }
        ControlFlow::Continue(())
    }
}
