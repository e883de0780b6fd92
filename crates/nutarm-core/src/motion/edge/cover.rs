//! A configuration's certificate on the closed-form paths: a robot of spheres
//! (`certify_at`), or a robot of hulls through the spheres that contain its shapes
//! (the cover, `collision::covering_world`), with parry's exact distances only where
//! the cover comes within the floor of contact.
//!
//! The cover is asked in two parts, against the scene and against itself, so that
//! where one part comes near (most often the scene), only that part's pairs are
//! taken exactly.

use super::clearances::least;
use super::{EdgeChecker, Scratch, HULL_EXACT};
use crate::collision::{
    clearance_bounds, covering_world, ClearancesOut, CollisionOptions, Refresh, SphereWorld, World,
};
use crate::geometry::RobotGeometry;
use crate::model::Model;
use crate::scene::Scene;

/// The cover's sphere paths: its spheres against the scene, and its self pairs (with
/// self-collision); and which of the robot's bounds each part stands for.
#[derive(Debug)]
pub(super) struct Covers {
    scene: SphereWorld,
    own: Option<SphereWorld>,
    /// `Refresh` lists asking none of the shapes' or none of the pairs' bounds.
    no_shapes: Vec<bool>,
    no_pairs: Vec<bool>,
}

/// Which part of a certificate.
#[derive(Clone, Copy, PartialEq, Eq)]
enum Part {
    Scene,
    Own,
}

impl Covers {
    /// The covers of `geometry` among `scene`, where every shape has one and every
    /// obstacle is a primitive.
    pub(super) fn new(
        model: &Model,
        geometry: &RobotGeometry,
        scene: &Scene,
        options: CollisionOptions,
    ) -> Option<Covers> {
        let alone = CollisionOptions {
            self_collision: false,
            ..options
        };
        let nothing = Scene::new(Vec::new(), Vec::new()).ok()?;
        let own = match options.self_collision {
            true => Some(covering_world(model, geometry, &nothing, options)?),
            false => None,
        };
        Some(Covers {
            scene: covering_world(model, geometry, scene, alone)?,
            own,
            no_shapes: vec![false; geometry.shapes().len()],
            no_pairs: vec![false; geometry.self_pairs().len()],
        })
    }

    /// Whether the covers are free at the link frames `frames` (then so is the robot).
    pub(super) fn free(
        &self,
        frames: &[crate::lie::Se3],
        c: &mut crate::collision::Centres,
    ) -> bool {
        !self.scene.collides(frames, c) && !self.own.as_ref().is_some_and(|w| w.collides(frames, c))
    }
}

impl EdgeChecker<'_> {
    /// At `s.q` on the edge a → b: (least clearance, exact where at most `floor`; the
    /// step either way from `s.q` over which the robot stays free), on the sphere or
    /// the cover path; `None` on the general path (parry only).
    ///
    /// On the cover path, each part's cover clearances bound the robot's from below,
    /// and no cover sphere can reach contact over its step, so neither can the shapes
    /// inside. Where a part's least cover clearance is at most the floor, that part's
    /// own bounds are taken (exact within `HULL_EXACT` floors, `clearance_bounds`), and
    /// its step is the longer of the cover's and the shapes' (`general_step`, full
    /// levers): each alone keeps that part free. The robot's step is the shorter of
    /// the two parts'.
    ///
    /// `whole` as for `certify_at`, on the sphere path only: the tests it drops along
    /// an edge are one sphere world's, and the cover path asks two in turn with one
    /// scratch, so there every test is asked at every point (`whole` = +∞).
    pub(super) fn certificate(
        &self,
        a: &[f64],
        b: &[f64],
        floor: f64,
        whole: f64,
        s: &mut Scratch,
    ) -> Option<(f64, f64)> {
        if let Some(sw) = &self.spheres {
            return Some(self.certify_at(sw, a, b, floor, whole, s));
        }
        let covers = self.cover.as_ref()?;
        let lone = f64::INFINITY;
        let (d, step) = self.certify_at(&covers.scene, a, b, floor, lone, s);
        let (d, step) = if d > floor {
            (d, step)
        } else {
            self.exact_part(covers, Part::Scene, (a, b), floor, step, s)
        };
        if d <= floor {
            return Some((d, step));
        }
        let Some(own) = &covers.own else {
            return Some((d, step));
        };
        let (e, t) = self.certify_at(own, a, b, floor, lone, s);
        let (e, t) = if e > floor {
            (e, t)
        } else {
            self.exact_part(covers, Part::Own, (a, b), floor, t, s)
        };
        Some((d.min(e), step.min(t)))
    }

    /// One part's bounds from the shapes themselves, where its cover came within the
    /// floor: (least, step), the step the longer of `cover_step` and the shapes'
    /// along the edge `(a, b)`.
    fn exact_part(
        &self,
        covers: &Covers,
        part: Part,
        (a, b): (&[f64], &[f64]),
        floor: f64,
        cover_step: f64,
        s: &mut Scratch,
    ) -> (f64, f64) {
        let world = World {
            model: self.model,
            geometry: self.geometry,
            scene: self.scene,
            options: self.options,
        };
        // The other part's bounds are left out (+∞): its own certificate holds it.
        let refresh = match part {
            Part::Scene => {
                s.to_self.clear();
                s.to_self.resize(covers.no_pairs.len(), f64::INFINITY);
                Refresh {
                    shapes: &[],
                    pairs: &covers.no_pairs,
                }
            }
            Part::Own => {
                s.to_scene.clear();
                s.to_scene.resize(covers.no_shapes.len(), f64::INFINITY);
                Refresh {
                    shapes: &covers.no_shapes,
                    pairs: &[],
                }
            }
        };
        let out = ClearancesOut {
            to_scene: &mut s.to_scene,
            to_self: &mut s.to_self,
        };
        let exact = HULL_EXACT * floor;
        clearance_bounds(&world, &s.q, exact, refresh, &mut s.frames, out);
        let d = least(&s.to_scene, &s.to_self);
        if d <= floor {
            return (d, 0.0);
        }
        (d, cover_step.max(self.general_step(a, b, s)))
    }
}

#[cfg(test)]
mod tests;
