//! Collision and distance between a robot (its `RobotGeometry` at q) and a `Scene`,
//! and between the robot's own links: free functions over `&Model`, one q or a batch.
//!
//! Signed distance: the gap between two shapes when apart, minus the penetration depth
//! when they overlap; `distance` is the minimum over every tested pair. Shapes on the
//! base link (where the arm is mounted) meet the scene only with `check_base`. Every
//! query is a visitor of one walk over the tested pairs (`walk`).

use std::ops::ControlFlow;

use crate::algo::batch::{run_rows, Rows};
use crate::algo::out::Out;
use crate::error::Result;
use crate::geometry::adapter::{Placed, Witness};
use crate::geometry::RobotGeometry;
use crate::lie::{Se3, Vec3};
use crate::model::Model;
use crate::scene::Scene;

mod clearances;
mod cover;
mod deepest;
mod spheres;
mod walk;
pub(crate) use clearances::{clearance_bounds, ClearancesOut, Refresh};
pub(crate) use cover::covering_world;
pub(crate) use deepest::{deepest_contact, deepest_contact_in, touching_in, Deepest, Seek};
#[cfg(test)]
pub(crate) use spheres::tests::world as sphere_world;
pub(crate) use spheres::{Centres, SphereWorld};
use walk::{walk, Reach, Side, Tested, Visitor};
pub(crate) use walk::{Posed, World};

/// Which pairs a query tests.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct CollisionOptions {
    /// Test the robot's links against each other (the enabled pairs).
    pub self_collision: bool,
    /// Test the shapes on the base link against the scene too.
    pub check_base: bool,
}

impl Default for CollisionOptions {
    fn default() -> Self {
        CollisionOptions {
            self_collision: true,
            check_base: false,
        }
    }
}

/// What a robot shape met: an obstacle of the scene or another robot shape.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Other {
    Obstacle(usize),
    Shape(usize),
}

/// A pair within the margin: robot shape `shape`, what it met, the signed distance,
/// and the witness points in the base frame (on the shape, on the other).
#[derive(Clone, Debug, PartialEq)]
pub struct Contact {
    pub shape: usize,
    pub other: Other,
    pub distance: f64,
    pub on_shape: Vec3,
    pub on_other: Vec3,
}

fn check(model: &Model, geometry: &RobotGeometry, q: &[f64]) -> Result<()> {
    geometry.check_model(model)?;
    model.check_q(q)
}

/// Each robot shape's pose at `q` in the base frame (its link's frame times its
/// placement), as every query here places it: a drawing places the shapes the same way.
pub fn shape_poses(model: &Model, geometry: &RobotGeometry, q: &[f64]) -> Result<Vec<Se3>> {
    geometry.check_model(model)?;
    model.check_q(q)?;
    let mut frames = Vec::with_capacity(model.dof() + 1);
    crate::algo::fk::link_frames(model, q, &mut frames);
    let place = |s: &crate::geometry::LinkShape| frames[s.link].compose(&s.placement);
    Ok(geometry.shapes().iter().map(place).collect())
}

/// Whether any tested pair touches or overlaps at `q`.
pub fn collides(
    model: &Model,
    geometry: &RobotGeometry,
    scene: &Scene,
    q: &[f64],
    options: CollisionOptions,
) -> Result<bool> {
    check(model, geometry, q)?;
    Ok(collides_unchecked(model, geometry, scene, q, options))
}

/// `collides` without the input checks, for callers that checked q once (the planner).
pub(crate) fn collides_unchecked(
    model: &Model,
    geometry: &RobotGeometry,
    scene: &Scene,
    q: &[f64],
    options: CollisionOptions,
) -> bool {
    let world = World {
        model,
        geometry,
        scene,
        options,
    };
    collides_in(&world, q, &mut Posed::default())
}

/// `collides` with the caller's scratch.
pub(crate) fn collides_in(world: &World<'_>, q: &[f64], posed: &mut Posed) -> bool {
    any_pair_in(world, q, posed, |a, b| a.intersects(b))
}

/// Whether some tested pair at `q` passes `touches`: the one walk behind the yes/no
/// queries (`collides_in`, `touching_in`), stopping at the first such pair.
pub(crate) fn any_pair_in(
    world: &World<'_>,
    q: &[f64],
    posed: &mut Posed,
    touches: impl Fn(&Placed<'_>, &Placed<'_>) -> bool,
) -> bool {
    struct First<F>(F);
    impl<F: Fn(&Placed<'_>, &Placed<'_>) -> bool> Visitor for First<F> {
        fn reach(&self, _: Side) -> Reach {
            Reach::Within(0.0)
        }
        fn visit(&mut self, _: Tested, a: &Placed<'_>, b: &Placed<'_>) -> ControlFlow<()> {
            if (self.0)(a, b) {
                ControlFlow::Break(())
            } else {
                ControlFlow::Continue(())
            }
        }
    }
    posed.at(world.model, world.geometry, q);
    let shapes = posed.of(world.geometry);
    walk(
        world.geometry,
        world.scene,
        world.options,
        &shapes,
        &mut First(touches),
    )
    .is_break()
}

/// The signed minimum distance over every tested pair at `q` (+∞ when none is tested).
pub fn distance(
    model: &Model,
    geometry: &RobotGeometry,
    scene: &Scene,
    q: &[f64],
    options: CollisionOptions,
) -> Result<f64> {
    check(model, geometry, q)?;
    Ok(distance_unchecked(model, geometry, scene, q, options))
}

/// `distance` without the input checks (the planner's conservative advancement).
pub(crate) fn distance_unchecked(
    model: &Model,
    geometry: &RobotGeometry,
    scene: &Scene,
    q: &[f64],
    options: CollisionOptions,
) -> f64 {
    let world = World {
        model,
        geometry,
        scene,
        options,
    };
    distance_in(&world, q, &mut Posed::default())
}

/// `distance` with the caller's scratch.
pub(crate) fn distance_in(world: &World<'_>, q: &[f64], posed: &mut Posed) -> f64 {
    /// The least distance so far: farther boxes are not offered.
    struct Nearest(f64);
    impl Visitor for Nearest {
        fn reach(&self, _: Side) -> Reach {
            Reach::Below(self.0)
        }
        fn visit(&mut self, _: Tested, a: &Placed<'_>, b: &Placed<'_>) -> ControlFlow<()> {
            self.0 = closer(a, b, self.0);
            ControlFlow::Continue(())
        }
    }
    posed.at(world.model, world.geometry, q);
    let shapes = posed.of(world.geometry);
    let mut nearest = Nearest(f64::INFINITY);
    let _ = walk(
        world.geometry,
        world.scene,
        world.options,
        &shapes,
        &mut nearest,
    );
    nearest.0
}

/// min(best, distance(a, b)), skipping the exact distance where the bounding
/// capsules already show it cannot be lower (never for half-spaces: no capsule).
fn closer(a: &Placed<'_>, b: &Placed<'_>, best: f64) -> f64 {
    let bound = a.lower_bound(b);
    if bound > 0.0 && bound >= best {
        return best;
    }
    best.min(a.distance(b))
}

/// Every tested pair whose signed distance is at most `margin` at `q`, closest first.
pub fn contacts(
    model: &Model,
    geometry: &RobotGeometry,
    scene: &Scene,
    q: &[f64],
    options: CollisionOptions,
    margin: f64,
) -> Result<Vec<Contact>> {
    /// The pairs within the margin.
    struct Near {
        margin: f64,
        found: Vec<Contact>,
    }
    impl Visitor for Near {
        fn reach(&self, _: Side) -> Reach {
            Reach::Within(self.margin.max(0.0))
        }
        fn visit(&mut self, pair: Tested, a: &Placed<'_>, b: &Placed<'_>) -> ControlFlow<()> {
            let w = a.witness(b);
            if w.distance <= self.margin {
                self.found.push(contact(pair, &w));
            }
            ControlFlow::Continue(())
        }
    }
    check(model, geometry, q)?;
    crate::error::check_finite("margin", &[margin])?;
    let mut posed = Posed::default();
    posed.at(model, geometry, q);
    let mut near = Near {
        margin,
        found: Vec::new(),
    };
    let _ = walk(geometry, scene, options, &posed.of(geometry), &mut near);
    near.found.sort_by(|a, b| a.distance.total_cmp(&b.distance));
    Ok(near.found)
}

fn contact(pair: Tested, w: &Witness) -> Contact {
    Contact {
        shape: pair.shape(),
        other: pair.other(),
        distance: w.distance,
        on_shape: w.on_a,
        on_other: w.on_b,
    }
}

/// `collides` per row: 1.0 where a pair touches, 0.0 where none does.
pub fn collides_batch<'o>(
    model: &Model,
    geometry: &RobotGeometry,
    scene: &Scene,
    rows: &Rows<'_>,
    options: CollisionOptions,
    out: impl Into<Out<'o>>,
) -> Result<()> {
    geometry.check_model(model)?;
    run_rows(model, rows, out, 1, |_, q, o| {
        o[0] = f64::from(u8::from(collides_unchecked(
            model, geometry, scene, q, options,
        )))
    })
}

/// `distance` per row.
pub fn distance_batch<'o>(
    model: &Model,
    geometry: &RobotGeometry,
    scene: &Scene,
    rows: &Rows<'_>,
    options: CollisionOptions,
    out: impl Into<Out<'o>>,
) -> Result<()> {
    geometry.check_model(model)?;
    run_rows(model, rows, out, 1, |_, q, o| {
        o[0] = distance_unchecked(model, geometry, scene, q, options)
    })
}

#[cfg(test)]
mod tests;
