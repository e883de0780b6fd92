//! The task check's collision verdict at one posture with the socket on a nut (see
//! `approach` for the seat allowance), and `SeatProbe`, which keeps what the verdict
//! needs between calls: a viewer asks it at every frame of a drag, so nothing is
//! rebuilt per call (the tip split, the nut's checks, the tool axis) and, with the
//! scratch kept too, the core allocates nothing per call where no pair penetrates
//! (parry's EPA sizes its own buffers for a penetration).

use crate::collision::{collides_in, deepest_contact_in, touching_in};
use crate::collision::{CollisionOptions, Contact, Deepest, Other, Seek, World};
use crate::error::Result;
use crate::geometry::{LinkShape, RobotGeometry};
use crate::lie::{dot, Vec3};
use crate::model::Model;
use crate::scene::{Nut, Scene};

use super::reasons::Failure;
use super::{Context, TaskOptions};

/// Slack on the seat allowance, m.
const SEAT_SLACK: f64 = 1e-6;

/// The robot's parts as the verdict asks them: the body (less the tip shapes), the tip
/// shapes (which may rest on the nut) and the whole robot (against itself).
pub(super) struct Parts<'a> {
    pub model: &'a Model,
    pub geometry: &'a RobotGeometry,
    pub body: &'a RobotGeometry,
    pub tip: &'a RobotGeometry,
    pub scene: &'a Scene,
    /// An empty scene, for self-collision alone.
    pub nothing: &'a Scene,
    pub tool_axis: Vec3,
    pub collision: CollisionOptions,
}

/// Which part a contact is on (its `Contact::shape` indexes that part's geometry).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum SeatPart {
    /// The robot less its tip shapes, against the scene.
    Body,
    /// A tip shape against the scene, beyond the seat allowance.
    Tip,
    /// The robot against itself.
    Own,
}

/// A contact the seat allowance does not excuse.
#[derive(Clone, Debug, PartialEq)]
pub struct SeatHit {
    pub part: SeatPart,
    pub contact: Contact,
}

impl Parts<'_> {
    fn geometry_of(&self, part: SeatPart) -> &RobotGeometry {
        match part {
            SeatPart::Body => self.body,
            SeatPart::Tip => self.tip,
            SeatPart::Own => self.geometry,
        }
    }

    fn scene_only(&self) -> CollisionOptions {
        CollisionOptions {
            self_collision: false,
            ..self.collision
        }
    }

    /// The first contact (the body against the scene, then the tip, then the robot
    /// against itself) that the seat allowance does not excuse: the task check's one
    /// contact predicate. A part touches when the yes/no query finds an overlap and
    /// GJK/EPA puts a pair at a signed distance ≤ 0 that the allowance does not excuse;
    /// `seek` says whether the deepest such contact is sought (to name it, with its
    /// depth) or any one, which exists exactly when the deepest does. `q` is checked by
    /// the caller.
    pub(super) fn hit(
        &self,
        q: &[f64],
        nut: &Nut,
        seek: Seek,
        scratch: &mut Deepest,
    ) -> Option<SeatHit> {
        self.first_part(q, scratch, |part, world, scratch| {
            let contact = match part {
                SeatPart::Tip => self.tip_contact(world, q, nut, seek, scratch),
                SeatPart::Body | SeatPart::Own => {
                    deepest_contact_in(world, q, scratch, seek, |_| true)
                }
            };
            contact.map(|contact| SeatHit { part, contact })
        })
    }

    /// Whether `hit` finds a contact, asked without the depths where they would only
    /// be thrown away (a verdict): the body's and the robot's own contacts count
    /// whatever their depth (`touching_in`); a tip contact's depth decides.
    pub(super) fn touches(&self, q: &[f64], nut: &Nut, scratch: &mut Deepest) -> bool {
        let found = self.first_part(q, scratch, |part, world, scratch| match part {
            SeatPart::Tip => self
                .tip_contact(world, q, nut, Seek::Any, scratch)
                .map(|_| ()),
            SeatPart::Body | SeatPart::Own => {
                touching_in(world, q, &mut scratch.posed).then_some(())
            }
        });
        found.is_some()
    }

    /// What `found` finds for the first part, in the order body, tip, own (with
    /// self-collision), that the yes/no query finds overlapping.
    fn first_part<T>(
        &self,
        q: &[f64],
        scratch: &mut Deepest,
        mut found: impl FnMut(SeatPart, &World<'_>, &mut Deepest) -> Option<T>,
    ) -> Option<T> {
        let own = self.collision.self_collision.then_some(SeatPart::Own);
        for part in [SeatPart::Body, SeatPart::Tip].into_iter().chain(own) {
            let world = self.world(part);
            if collides_in(&world, q, &mut scratch.posed) {
                if let Some(t) = found(part, &world, scratch) {
                    return Some(t);
                }
            }
        }
        None
    }

    /// The query a part is asked in (the body's is also the clearance's).
    pub(super) fn world(&self, part: SeatPart) -> World<'_> {
        let (scene, options) = match part {
            SeatPart::Own => (
                self.nothing,
                CollisionOptions {
                    self_collision: true,
                    check_base: false,
                },
            ),
            SeatPart::Body | SeatPart::Tip => (self.scene, self.scene_only()),
        };
        World {
            model: self.model,
            geometry: self.geometry_of(part),
            scene,
            options,
        }
    }

    /// A contact of the tip shapes (`tip`, their query) with the scene at `q` that the
    /// seat allowance does not excuse (each contact's depth and point decide, so each
    /// is measured).
    fn tip_contact(
        &self,
        tip: &World<'_>,
        q: &[f64],
        nut: &Nut,
        seek: Seek,
        scratch: &mut Deepest,
    ) -> Option<Contact> {
        let tool = crate::algo::fk::fk_unchecked(self.model, q);
        let axis = tool.act_vector(self.tool_axis);
        let reach = nut.seat + SEAT_SLACK;
        deepest_contact_in(tip, q, scratch, seek, |c| {
            let behind_tip = dot(crate::lie::vec_sub(tool.trans, c.on_shape), axis);
            behind_tip > reach || -c.distance > reach
        })
    }

    /// (robot shape name, what it hit, depth ≥ 0) of a hit.
    pub(super) fn named(&self, hit: &SeatHit) -> (String, String, f64) {
        let g = self.geometry_of(hit.part);
        let c = &hit.contact;
        let other = match c.other {
            Other::Obstacle(k) => format!("'{}'", self.scene.obstacles()[k].name),
            Other::Shape(k) => format!("its own {}", g.shapes()[k].name),
        };
        (
            g.shapes()[c.shape].name.clone(),
            other,
            (-c.distance).max(0.0),
        )
    }
}

/// The seat verdict for one robot, scene and nut, asked at many postures (a viewer's
/// drag), as Pinocchio keeps `Data` apart from `Model`: made once, then `hit` per
/// posture with the same model, geometry and scene it was made for.
#[derive(Debug)]
pub struct SeatProbe {
    body: RobotGeometry,
    tip: RobotGeometry,
    nut: Nut,
    tool_axis: Vec3,
    collision: CollisionOptions,
    nothing: Scene,
    scratch: Deepest,
}

impl SeatProbe {
    /// The probe for `nut` (checked here, once) under `options`.
    pub fn new(
        model: &Model,
        geometry: &RobotGeometry,
        scene: &Scene,
        nut: &Nut,
        options: &TaskOptions,
    ) -> Result<SeatProbe> {
        let nut = nut.clone().checked()?;
        let ctx = Context::new(model, geometry, scene, options)?;
        Ok(SeatProbe {
            body: ctx.clear_geometry,
            tip: ctx.tip_geometry,
            nut,
            tool_axis: ctx.tool_axis,
            collision: options.collision,
            nothing: Scene::default(),
            scratch: Deepest::default(),
        })
    }

    /// The contact at `q` that the task check calls a collision, `None` when the robot
    /// touches nothing or only where the socket seats; `model`, `geometry` and `scene`
    /// are those the probe was made for.
    pub fn hit(
        &mut self,
        model: &Model,
        geometry: &RobotGeometry,
        scene: &Scene,
        q: &[f64],
    ) -> Result<Option<SeatHit>> {
        geometry.check_model(model)?;
        model.check_q(q)?;
        // Taken out and put back (no allocation), so the parts can borrow the probe.
        let mut scratch = std::mem::take(&mut self.scratch);
        let hit = self
            .parts(model, geometry, scene)
            .hit(q, &self.nut, Seek::Deepest, &mut scratch);
        self.scratch = scratch;
        Ok(hit)
    }

    /// A hit as the task check's failure (the part, what it hit, the depth).
    pub fn failure(
        &self,
        model: &Model,
        geometry: &RobotGeometry,
        scene: &Scene,
        hit: &SeatHit,
    ) -> Failure {
        let (part, other, depth) = self.parts(model, geometry, scene).named(hit);
        Failure::Collision { part, other, depth }
    }

    /// The robot shape a hit is on (its link indexes `geometry.link_names()`).
    pub fn shape<'s>(&'s self, geometry: &'s RobotGeometry, hit: &SeatHit) -> &'s LinkShape {
        let part = match hit.part {
            SeatPart::Body => &self.body,
            SeatPart::Tip => &self.tip,
            SeatPart::Own => geometry,
        };
        &part.shapes()[hit.contact.shape]
    }

    fn parts<'a>(
        &'a self,
        model: &'a Model,
        geometry: &'a RobotGeometry,
        scene: &'a Scene,
    ) -> Parts<'a> {
        Parts {
            model,
            geometry,
            body: &self.body,
            tip: &self.tip,
            scene,
            nothing: &self.nothing,
            tool_axis: self.tool_axis,
            collision: self.collision,
        }
    }
}

impl Context<'_> {
    /// The verdict's parts for this context's robot and scene.
    pub(super) fn parts(&self) -> Parts<'_> {
        Parts {
            model: self.model,
            geometry: self.geometry,
            body: &self.clear_geometry,
            tip: &self.tip_geometry,
            scene: self.scene,
            nothing: &self.nothing,
            tool_axis: self.tool_axis,
            collision: self.options.collision,
        }
    }
}
