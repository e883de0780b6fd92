//! The one walk over the pairs a query tests, so that the rules live in one place:
//! each robot shape meets the scene's obstacles unless it is on the base link (then
//! only with `check_base`), half-spaces every time and bounded obstacles through the
//! broad phase; with `self_collision`, the shapes meet each other in the geometry's
//! enabled self pairs. A query (`collides`, `distance`, the contacts, the edge walk's
//! clearances) is a `Visitor`: it says how near two boxes must come for their pair to
//! be offered, does what it does with each pair, and may stop the walk.
//!
//! The shapes come placed from a `Shapes`: `Posed`, the scratch a caller keeps
//! (Pinocchio's `GeometryData`: link frames, placements and boxes made when first
//! asked and kept for the rest of the query), or `OnFrames`, placed afresh on each ask.

use std::cell::OnceCell;
use std::ops::ControlFlow;

use super::{CollisionOptions, Other};
use crate::geometry::adapter::{Bounds, Derived, Placed};
use crate::geometry::RobotGeometry;
use crate::lie::Se3;
use crate::model::Model;
use crate::scene::Scene;

/// What a query is about: a robot at its geometry, a scene and which pairs are tested.
#[derive(Clone, Copy, Debug)]
pub(crate) struct World<'a> {
    pub model: &'a Model,
    pub geometry: &'a RobotGeometry,
    pub scene: &'a Scene,
    pub options: CollisionOptions,
}

/// Which pairs a visitor is offered, by their boxes.
#[derive(Clone, Copy, Debug)]
pub(crate) enum Reach {
    /// Those whose boxes come within this distance (≥ 0): the broad phase grows the
    /// shape's box by it, a self pair's boxes are at most that far apart.
    Within(f64),
    /// Those whose boxes overlap or are less than this far apart (a running best,
    /// asked again as the visits lower it).
    Below(f64),
    /// Every pair, no box asked.
    Every,
}

/// A tested pair: robot shape `shape` against obstacle `obstacle`, or self pair
/// `pair` (its index in `RobotGeometry::self_pairs`) of shapes `shapes`.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub(crate) enum Tested {
    Obstacle { shape: usize, obstacle: usize },
    Own { pair: usize, shapes: [usize; 2] },
}

impl Tested {
    /// The robot shape of the pair (the first of a self pair).
    pub(crate) fn shape(self) -> usize {
        match self {
            Tested::Obstacle { shape, .. } => shape,
            Tested::Own { shapes, .. } => shapes[0],
        }
    }

    /// What the robot shape meets.
    pub(crate) fn other(self) -> Other {
        match self {
            Tested::Obstacle { obstacle, .. } => Other::Obstacle(obstacle),
            Tested::Own { shapes, .. } => Other::Shape(shapes[1]),
        }
    }
}

/// Which side of the walk a pair is on.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub(crate) enum Side {
    Scene,
    Own,
}

/// A query over the walk.
pub(crate) trait Visitor {
    /// Which pairs of `side` are offered, asked before each box test.
    fn reach(&self, side: Side) -> Reach;
    /// Whether robot shape `i`'s scene pairs are walked (all, unless told otherwise).
    fn begin_shape(&mut self, _i: usize) -> bool {
        true
    }
    /// After robot shape `i`'s scene pairs.
    fn end_shape(&mut self, _i: usize) {}
    /// Whether self pair `p` is walked.
    fn takes_pair(&mut self, _p: usize) -> bool {
        true
    }
    /// One pair offered: `a` the robot shape, `b` what it meets, both placed.
    fn visit(&mut self, pair: Tested, a: &Placed<'_>, b: &Placed<'_>) -> ControlFlow<()>;
}

/// The robot's shapes placed at one configuration.
pub(crate) trait Shapes {
    fn placed(&self, i: usize) -> Placed<'_>;
    /// The box of shape `i`, `placed` being `self.placed(i)`.
    fn bounds(&self, i: usize, placed: &Placed<'_>) -> Bounds;
}

/// The walk itself: every tested pair in a fixed order (shape by shape, half-spaces
/// then the broad phase's obstacles; then the self pairs), as far as `visitor` lets it.
pub(crate) fn walk(
    geometry: &RobotGeometry,
    scene: &Scene,
    options: CollisionOptions,
    shapes: &impl Shapes,
    visitor: &mut impl Visitor,
) -> ControlFlow<()> {
    let tested = geometry.shapes();
    for i in (0..tested.len()).filter(|&i| options.check_base || tested[i].link != 0) {
        if !visitor.begin_shape(i) {
            continue;
        }
        let a = shapes.placed(i);
        let against = |k| Tested::Obstacle {
            shape: i,
            obstacle: k,
        };
        for &k in scene.unbounded() {
            visitor.visit(against(k), &a, &scene.placed(k))?;
        }
        let broadphase = scene.broadphase();
        match visitor.reach(Side::Scene) {
            Reach::Within(margin) => {
                let b = shapes.bounds(i, &a);
                let reach = if margin > 0.0 { b.grown(margin) } else { b };
                let mut flow = ControlFlow::Continue(());
                broadphase.overlapping(&reach, |k| {
                    flow = visitor.visit(against(k), &a, &scene.placed(k));
                    flow.is_continue()
                });
                flow?;
            }
            Reach::Below(_) | Reach::Every => {
                let below = |v: &_| match Visitor::reach(v, Side::Scene) {
                    Reach::Below(best) => best,
                    _ => f64::INFINITY,
                };
                let b = shapes.bounds(i, &a);
                broadphase.within(&b, visitor, below, |v, k| {
                    v.visit(against(k), &a, &scene.placed(k))
                })?;
            }
        }
        visitor.end_shape(i);
    }
    if !options.self_collision {
        return ControlFlow::Continue(());
    }
    for (p, &[i, j]) in geometry.self_pairs().iter().enumerate() {
        if !visitor.takes_pair(p) {
            continue;
        }
        let (a, b) = (shapes.placed(i), shapes.placed(j));
        let gap = || shapes.bounds(i, &a).gap(&shapes.bounds(j, &b));
        let offered = match visitor.reach(Side::Own) {
            Reach::Every => true,
            Reach::Within(margin) => gap() <= margin,
            Reach::Below(best) => {
                let g = gap();
                g <= 0.0 || g < best
            }
        };
        if offered {
            let pair = Tested::Own {
                pair: p,
                shapes: [i, j],
            };
            visitor.visit(pair, &a, &b)?;
        }
    }
    ControlFlow::Continue(())
}

/// The scratch of the queries (Pinocchio's `GeometryData`): the link frames at the
/// last configuration, and each shape's pose, what is derived from it and its box
/// there, made when a query first asks for them. Kept by the caller, it allocates
/// nothing once sized.
#[derive(Debug, Default)]
pub(crate) struct Posed {
    frames: Vec<Se3>,
    shapes: Vec<Slot>,
}

/// One shape's pose, what is derived from it and its box, each made when first asked.
#[derive(Debug, Default)]
struct Slot {
    at: OnceCell<Se3>,
    derived: Derived,
    bounds: OnceCell<Bounds>,
}

impl Posed {
    /// The robot at `q`: its link frames, and nothing placed yet.
    pub(crate) fn at(&mut self, model: &Model, geometry: &RobotGeometry, q: &[f64]) {
        // Sized before the frames are pushed, so that a fresh scratch grows once (and
        // emptied first: `reserve` counts from the length, so the last posture's frames
        // would have it grow again).
        self.frames.clear();
        self.frames.reserve(model.dof() + 1);
        crate::algo::fk::link_frames(model, q, &mut self.frames);
        self.shapes.clear();
        self.shapes
            .resize_with(geometry.shapes().len(), Slot::default);
    }

    /// The shapes of `geometry`, which must be the geometry of the last `at`.
    pub(crate) fn of<'a>(&'a self, geometry: &'a RobotGeometry) -> Cached<'a> {
        Cached {
            geometry,
            posed: self,
        }
    }
}

/// `Posed`'s shapes: each placed once and kept.
pub(crate) struct Cached<'a> {
    geometry: &'a RobotGeometry,
    posed: &'a Posed,
}

impl Shapes for Cached<'_> {
    fn placed(&self, i: usize) -> Placed<'_> {
        let slot = &self.posed.shapes[i];
        let at = slot.at.get_or_init(|| {
            let s = &self.geometry.shapes()[i];
            self.posed.frames[s.link].compose(&s.placement)
        });
        self.geometry.collider(i).placed(at, &slot.derived)
    }

    fn bounds(&self, i: usize, placed: &Placed<'_>) -> Bounds {
        *self.posed.shapes[i].bounds.get_or_init(|| placed.bounds())
    }
}

/// The shapes on link frames, placed afresh on each ask (where most queries ask about
/// one or two shapes: the edge walk's).
pub(crate) struct OnFrames<'a> {
    pub geometry: &'a RobotGeometry,
    pub frames: &'a [Se3],
}

impl Shapes for OnFrames<'_> {
    fn placed(&self, i: usize) -> Placed<'_> {
        self.geometry.place(i, self.frames)
    }

    fn bounds(&self, _i: usize, placed: &Placed<'_>) -> Bounds {
        placed.bounds()
    }
}

/// The two shapes of a pair, placed.
pub(crate) fn placed_pair<'a>(
    scene: &'a Scene,
    shapes: &'a impl Shapes,
    pair: Tested,
) -> (Placed<'a>, Placed<'a>) {
    let other = match pair.other() {
        Other::Obstacle(k) => scene.placed(k),
        Other::Shape(j) => shapes.placed(j),
    };
    (shapes.placed(pair.shape()), other)
}
