//! The contacts that decide the task check: the deepest one a filter takes
//! (`deepest_contact_in`, which the reasons name and measure), and whether there is one
//! at all, asked without the depths (`touching_in`, a verdict's question).

use std::ops::ControlFlow;

use super::walk::{placed_pair, walk, Reach, Side, Tested, Visitor};
use super::{any_pair_in, contact, CollisionOptions, Contact, Posed, World};
use crate::geometry::adapter::Placed;
use crate::geometry::RobotGeometry;
use crate::model::Model;
use crate::scene::Scene;

/// Capsule bounds above this settle a pair as apart (slack for GJK's rounding), m.
const APART: f64 = 1e-9;

/// Depths within this of the deepest found are still computed (EPA's tolerance), m.
const DEPTH_SLACK: f64 = 1e-6;

/// The first contact of `contacts(.., margin = 0)` that `accept` takes: the deepest,
/// the first listed among equals. The same answer for less work: a pair's penetration
/// depth (EPA, the costly query) is at most that of the capsules around its shapes, so
/// pairs are visited deepest bound first and the visit stops at the first bound below
/// the deepest contact found (less `DEPTH_SLACK`); pairs whose capsules are apart are
/// not touching and are skipped.
pub(crate) fn deepest_contact(
    model: &Model,
    geometry: &RobotGeometry,
    scene: &Scene,
    q: &[f64],
    options: CollisionOptions,
    accept: impl Fn(&Contact) -> bool,
) -> Option<Contact> {
    let world = World {
        model,
        geometry,
        scene,
        options,
    };
    deepest_contact_in(&world, q, &mut Deepest::default(), Seek::Deepest, accept)
}

/// Which accepted contact `deepest_contact_in` returns.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub(crate) enum Seek {
    /// The deepest, the first listed among equals.
    Deepest,
    /// The first accepted in the visiting order (deepest bound first), for a caller that
    /// asks only whether there is one: found exactly when `Deepest` finds one, since
    /// that visit too goes on over every pair until one is accepted, and stops sooner.
    Any,
}

/// The scratch of `deepest_contact_in`: the shapes at q, and the pairs that may touch
/// as (the most depth, order in `contacts`, pair).
#[derive(Debug, Default)]
pub(crate) struct Deepest {
    pub posed: Posed,
    candidates: Vec<(f64, usize, Tested)>,
}

/// `deepest_contact` with the caller's scratch.
pub(crate) fn deepest_contact_in(
    world: &World<'_>,
    q: &[f64],
    scratch: &mut Deepest,
    seek: Seek,
    accept: impl Fn(&Contact) -> bool,
) -> Option<Contact> {
    /// The pairs whose capsules are not apart, with their depth bound.
    struct MayTouch<'s>(&'s mut Vec<(f64, usize, Tested)>);
    impl Visitor for MayTouch<'_> {
        fn reach(&self, _: Side) -> Reach {
            Reach::Within(0.0)
        }
        fn visit(&mut self, pair: Tested, a: &Placed<'_>, b: &Placed<'_>) -> ControlFlow<()> {
            let bound = a.lower_bound(b);
            if bound <= APART {
                self.0.push((-bound, self.0.len(), pair));
            }
            ControlFlow::Continue(())
        }
    }
    let Deepest { posed, candidates } = scratch;
    posed.at(world.model, world.geometry, q);
    let shapes = posed.of(world.geometry);
    candidates.clear();
    let _ = walk(
        world.geometry,
        world.scene,
        world.options,
        &shapes,
        &mut MayTouch(candidates),
    );
    // The order in `contacts` is unique, so the unstable sort (which allocates
    // nothing) gives the one order.
    candidates.sort_unstable_by(|a, b| b.0.total_cmp(&a.0).then(a.1.cmp(&b.1)));
    let mut best: Option<(usize, Contact)> = None;
    for &(most, order, pair) in candidates.iter() {
        if best
            .as_ref()
            .is_some_and(|(_, b)| most < -b.distance - DEPTH_SLACK)
        {
            break;
        }
        let (a, b) = placed_pair(world.scene, &shapes, pair);
        let w = a.witness(&b);
        if w.distance > 0.0 {
            continue;
        }
        let c = contact(pair, &w);
        let better = match &best {
            None => true,
            Some((k, b)) => c.distance < b.distance || (c.distance == b.distance && order < *k),
        };
        if better && accept(&c) {
            best = Some((order, c));
            if seek == Seek::Any {
                break;
            }
        }
    }
    best.map(|(_, c)| c)
}

/// Whether `deepest_contact_in(world, q, .., |_| true)` finds a contact, asked without
/// the depths: a pair it visits (capsules not apart) whose witness is at a distance
/// ≤ 0, told by GJK alone (`Placed::touches`). The verdict's question, where a
/// penetration depth would only be thrown away.
pub(crate) fn touching_in(world: &World<'_>, q: &[f64], posed: &mut Posed) -> bool {
    // The pairs `deepest_contact_in` would count.
    any_pair_in(world, q, posed, |a, b| {
        a.lower_bound(b) <= APART && a.touches(b)
    })
}
