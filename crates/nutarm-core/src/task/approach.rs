//! Contact at the seat and along the approach.
//!
//! The approach is the straight line from `position + standoff·axis` to `position`,
//! the tool axis kept as at the seat, followed by IK from the seat outward, so the
//! whole line belongs to the seated posture's branch. Between two consecutive checked
//! postures q_a, q_b the robot is taken to move joint-linearly, and no point of its
//! geometry then moves more than
//!
//!   B = Σ_revolute |Δq_j| (r_j + ε) + Σ_prismatic |Δq_j|,
//!
//! where r_j is the farthest any shape outboard of joint j reaches from the joint's
//! origin at q_a (shape centre distance + the shape's bounding radius) and ε the
//! resolution: a point at distance r from the axis moves r |Δq_j| along its arc, and
//! r grows by at most the motion of the joints after j, which the step keeps below ε.
//! Steps are cut until B ≤ max(ε, d_a), d_a the distance from the scene to the robot
//! at q_a (conservative advancement, Schwarzer, Saha & Latombe 2005): where B ≤ d_a no
//! robot point can reach an obstacle between the two postures, elsewhere (near the
//! nut, where d_a → 0) every robot point moves at most ε (default 1 mm) between checks.
//! Self-collision is tested at every checked posture.
//!
//! Seat allowance: a contact with an obstacle is allowed when its point on the robot
//! lies within `seat` (+1 µm) of the tool point along the tool axis and it is no deeper
//! than `seat` (+1 µm): the flat socket end resting on the nut, or the last `seat`
//! metres of the socket over it.

use crate::collision::{distance_in, Deepest, Seek};
use crate::error::Result;
use crate::geometry::Shape;
use crate::lie::{norm, Se3, Vec3};
use crate::model::JointKind;
use crate::scene::Nut;

use super::posture::{Follow, Posture};
use super::reasons::{ApproachBlock, Failure};
use super::seat::{SeatHit, SeatPart};
use super::Context;

/// The radius of a sphere about the shape's frame origin that holds the shape.
pub(super) fn bounding_radius(shape: &Shape) -> f64 {
    let farthest = |points: &[Vec3]| points.iter().map(|p| norm(*p)).fold(0.0, f64::max);
    match shape {
        Shape::Box { size } => 0.5 * norm(*size),
        Shape::Sphere { radius } => *radius,
        Shape::Cylinder { radius, length } => radius.hypot(0.5 * length),
        Shape::Capsule { a, b, radius } => norm(*a).max(norm(*b)) + radius,
        Shape::ConvexHull { points } => farthest(points),
        Shape::Mesh { vertices, .. } => farthest(vertices),
        Shape::HalfSpace { .. } => f64::INFINITY,
    }
}

impl Context<'_> {
    /// The contact at `q` that the seat allowance does not excuse (see `seat`).
    pub(super) fn hit(
        &self,
        q: &[f64],
        nut: &Nut,
        seek: Seek,
        scratch: &mut Deepest,
    ) -> Result<Option<SeatHit>> {
        self.model.check_q(q)?;
        Ok(self.parts().hit(q, nut, seek, scratch))
    }

    /// Whether `hit` would find a contact at `q` (see `Parts::touches`).
    pub(super) fn touches(&self, q: &[f64], nut: &Nut, scratch: &mut Deepest) -> Result<bool> {
        self.model.check_q(q)?;
        Ok(self.parts().touches(q, nut, scratch))
    }

    /// The distance from the scene to the robot less the shapes at its tip; `q` is one
    /// that `hit` checked.
    pub(super) fn clearance(&self, q: &[f64], scratch: &mut Deepest) -> f64 {
        distance_in(&self.parts().world(SeatPart::Body), q, &mut scratch.posed)
    }

    /// The bound B on any robot point's motion from `qa` to `qb` (see the module).
    fn motion_bound(&self, qa: &[f64], qb: &[f64], frames: &mut Vec<Se3>) -> f64 {
        crate::algo::fk::link_frames(self.model, qa, frames);
        let eps = self.options.resolution;
        let shapes = self.geometry.shapes();
        let mut bound = 0.0;
        for (j, joint) in self.model.joints().iter().enumerate() {
            let dq = (qb[j] - qa[j]).abs();
            if dq == 0.0 {
                continue;
            }
            let origin = frames[j + 1].trans;
            let lever = || {
                shapes
                    .iter()
                    .zip(&self.radii)
                    .filter(|(s, _)| s.link > j)
                    .map(|(s, r)| {
                        let c = frames[s.link].act_point(s.placement.trans);
                        norm(crate::lie::vec_sub(c, origin)) + r
                    })
                    .fold(0.0, f64::max)
            };
            bound += match joint.kind {
                JointKind::Prismatic => dq,
                JointKind::Revolute => dq * (lever() + eps),
                JointKind::Helical { pitch } => dq * (lever() + eps + pitch.abs()),
            };
        }
        bound
    }

    /// Follows the approach out from the seated `q`; the first failure (nearest the
    /// seat) and the smallest clearance met, and how many postures were checked. With
    /// `trace`, every checked posture is pushed onto it, seat outward (the motion
    /// planner's Cartesian segments). `seek` is the evaluation's (`evaluate`): a hit
    /// found by `Seek::Any` only stops a verdict, it is never reported.
    pub(super) fn approach(
        &self,
        nut: &Nut,
        seat: &Posture,
        seek: Seek,
        mut trace: Option<&mut Vec<Vec<f64>>>,
        scratch: &mut Deepest,
    ) -> Result<(Option<Failure>, f64, usize)> {
        let eps = self.options.resolution;
        let mut frames = Vec::with_capacity(self.model.dof() + 1);
        let (mut s, mut q) = (0.0, seat.q.clone());
        let mut clearance = f64::INFINITY;
        let mut checks = 0;
        let mut ds = eps;
        // At the seat the tip touches the nut: the first steps are ε.
        let mut room = eps;
        let parts = self.parts();
        let tip_world = parts.world(SeatPart::Tip);
        while s < nut.standoff {
            let step = ds.min(nut.standoff - s);
            let at = s + step;
            let point = std::array::from_fn(|i| nut.position[i] + at * nut.axis[i]);
            let follow = self
                .solver
                .follow(self.model, seat, point, &q, self.tool_axis)?;
            let fail = |block| Failure::Approach {
                before_seat: at,
                block,
            };
            let next = match follow {
                Follow::At(next) => next,
                Follow::Blocked { joint } if step <= eps * 1e-3 => {
                    let name = self.model.joints()[joint].name.clone();
                    return Ok((
                        Some(fail(ApproachBlock::Limits { joint: name })),
                        clearance,
                        checks,
                    ));
                }
                Follow::Lost if step <= eps * 1e-3 => {
                    return Ok((Some(fail(ApproachBlock::Lost)), clearance, checks))
                }
                Follow::Blocked { .. } | Follow::Lost => {
                    ds = step / 2.0;
                    continue;
                }
            };
            let bound = self.motion_bound(&q, &next, &mut frames);
            if bound > room && step > eps * 1e-6 {
                // B grows about linearly with the step: aim just under the room.
                ds = step * (0.9 * room / bound).min(0.5);
                continue;
            }
            checks += 1;
            if let Some(hit) = self.hit(&next, nut, seek, scratch)? {
                let (part, other, _) = parts.named(&hit);
                // A trace ends on the posture in contact, for a picture of the block.
                if let Some(t) = trace.as_deref_mut() {
                    t.push(next.clone());
                }
                return Ok((
                    Some(fail(ApproachBlock::Hit { part, other })),
                    clearance,
                    checks,
                ));
            }
            let body = self.clearance(&next, scratch);
            clearance = clearance.min(body);
            let tip = distance_in(&tip_world, &next, &mut scratch.posed);
            room = eps.max(body.min(tip));
            if let Some(t) = trace.as_deref_mut() {
                t.push(next.clone());
            }
            ds = step * (0.9 * room / bound.max(f64::MIN_POSITIVE)).min(4.0);
            s = at;
            q = next;
        }
        Ok((None, clearance, checks))
    }
}
