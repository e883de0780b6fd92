//! The broad phase: axis-aligned bounds in the base frame and a tree over them, so
//! that far shapes are ruled out by one box test per subtree.

use std::ops::ControlFlow;

use parry3d_f64::bounding_volume::{Aabb, BoundingVolume};
use parry3d_f64::math::Vector;
use parry3d_f64::partitioning::{Bvh, BvhBuildStrategy, TraversalAction};

/// An axis-aligned box in the base frame (infinite for half-spaces).
#[derive(Clone, Copy, Debug)]
pub(crate) struct Bounds(pub(super) Aabb);

impl Bounds {
    pub(crate) fn overlaps(&self, other: &Bounds) -> bool {
        self.0.intersects(&other.0)
    }

    /// The distance between the boxes: a lower bound on the distance of what they hold.
    pub(crate) fn gap(&self, other: &Bounds) -> f64 {
        gap(&self.0, &other.0)
    }

    /// The box grown by `margin` on every side.
    pub(crate) fn grown(&self, margin: f64) -> Bounds {
        Bounds(self.0.loosened(margin))
    }
}

fn gap(a: &Aabb, b: &Aabb) -> f64 {
    let d = (a.mins - b.maxs).max(b.mins - a.maxs).max(Vector::ZERO);
    d.length()
}

/// An AABB tree over bounded shapes, so that far obstacles cost one box test per
/// subtree rather than one each.
#[derive(Clone)]
pub(crate) struct Broadphase {
    bvh: Bvh,
    /// The index of each leaf's shape in the caller's list.
    ids: Vec<usize>,
}

impl std::fmt::Debug for Broadphase {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        write!(f, "Broadphase({} leaves)", self.ids.len())
    }
}

impl Broadphase {
    /// A tree over `(id, bounds)`.
    pub(crate) fn new(leaves: &[(usize, Bounds)]) -> Broadphase {
        let boxes: Vec<Aabb> = leaves.iter().map(|(_, b)| b.0).collect();
        Broadphase {
            bvh: Bvh::from_leaves(BvhBuildStrategy::default(), &boxes),
            ids: leaves.iter().map(|(id, _)| *id).collect(),
        }
    }

    /// Calls `visit(id)` for each leaf whose box overlaps `query`, until it returns false.
    pub(crate) fn overlapping(&self, query: &Bounds, mut visit: impl FnMut(usize) -> bool) {
        for leaf in self.bvh.intersect_aabb(&query.0) {
            if !visit(self.ids[leaf as usize]) {
                return;
            }
        }
    }

    /// Calls `visit(state, id)` for each leaf whose box may hold something closer to
    /// `query` than `best(state)` (which the visits lower), until one breaks: subtrees
    /// whose box is farther are skipped. Once the best is ≤ 0, only overlapping boxes
    /// are visited, as a deeper penetration may still lie in them.
    pub(crate) fn within<S>(
        &self,
        query: &Bounds,
        state: &mut S,
        best: impl Fn(&S) -> f64,
        mut visit: impl FnMut(&mut S, usize) -> ControlFlow<()>,
    ) -> ControlFlow<()> {
        let mut flow = ControlFlow::Continue(());
        self.bvh.traverse(|node| {
            let g = gap(&node.aabb(), &query.0);
            if g > 0.0 && g >= best(state) {
                return TraversalAction::Prune;
            }
            if let Some(leaf) = node.leaf_data() {
                flow = visit(state, self.ids[leaf as usize]);
                if flow.is_break() {
                    return TraversalAction::EarlyExit;
                }
            }
            TraversalAction::Continue
        });
        flow
    }
}
