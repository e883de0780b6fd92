//! How a joint carries a link frame, decided once when the model is built so that the
//! FK loop does not inspect placements and axes again on every call.
//!
//! Most placements are pure translations (every PoE joint's, and the PoE tool's) and
//! most axes are ±x, ±y or ±z of the joint frame (PoE, DH and nearly every URDF
//! joint); then parent · placement · exp([S] q) touches only what moves.

use super::unit_twist::UnitTwist;
use super::{Joint, JointKind};
use crate::lie::{Se3, Vec3};

/// A fixed transform, sorted by what it moves.
#[derive(Clone, Copy, Debug, PartialEq)]
pub(crate) enum Offset {
    /// Only the origin moves.
    Translation(Vec3),
    General(Se3),
}

impl Offset {
    pub(crate) fn of(t: &Se3) -> Offset {
        if t.rot == Se3::IDENTITY.rot {
            Offset::Translation(t.trans)
        } else {
            Offset::General(*t)
        }
    }

    /// `frame · offset`.
    #[inline(always)]
    pub(crate) fn apply(&self, frame: &Se3) -> Se3 {
        match self {
            Offset::Translation(v) => frame.translated(*v),
            Offset::General(t) => frame.compose(t),
        }
    }
}

/// A unit axis: ±e_x, ±e_y, ±e_z (the sign kept) or any other direction.
#[derive(Clone, Copy, Debug, PartialEq)]
enum Axis {
    X(f64),
    Y(f64),
    Z(f64),
    General(Vec3),
}

impl Axis {
    fn of(a: Vec3) -> Axis {
        // Float patterns compare with ==, so −0.0 matches 0.0.
        match a {
            [x, 0.0, 0.0] if x.abs() == 1.0 => Axis::X(x),
            [0.0, y, 0.0] if y.abs() == 1.0 => Axis::Y(y),
            [0.0, 0.0, z] if z.abs() == 1.0 => Axis::Z(z),
            _ => Axis::General(a),
        }
    }

    /// `frame · Rot(axis, angle)`.
    #[inline(always)]
    fn turn(&self, frame: &Se3, angle: f64) -> Se3 {
        match *self {
            Axis::X(sign) => frame.rotated_about_coordinate::<0>(sign, angle),
            Axis::Y(sign) => frame.rotated_about_coordinate::<1>(sign, angle),
            Axis::Z(sign) => frame.rotated_about_coordinate::<2>(sign, angle),
            Axis::General(a) => frame.compose(&Se3::rotation_about(a, angle)),
        }
    }
}

/// One joint, ready for the FK loop.
#[derive(Clone, Copy, Debug, PartialEq)]
pub(crate) struct Step {
    placement: Offset,
    axis: Axis,
    unit: Vec3,
    kind: JointKind,
    twist: UnitTwist,
}

impl Step {
    pub(crate) fn of(joint: &Joint) -> Step {
        Step {
            placement: Offset::of(&joint.placement),
            axis: Axis::of(joint.axis),
            unit: joint.axis,
            kind: joint.kind,
            twist: UnitTwist::of(joint.unit_twist()),
        }
    }

    /// The joint's unit twist S in the child's frame, sorted for the dynamics.
    #[inline(always)]
    pub(crate) fn unit_twist(&self) -> &UnitTwist {
        &self.twist
    }

    /// `parent · placement · exp([S] q)`: the pose of the link the joint moves.
    #[inline(always)]
    pub(crate) fn move_link(&self, parent: &Se3, q: f64) -> Se3 {
        let frame = self.placement.apply(parent);
        let a = self.unit;
        match self.kind {
            JointKind::Revolute => self.axis.turn(&frame, q),
            JointKind::Prismatic => frame.translated([q * a[0], q * a[1], q * a[2]]),
            // The turn leaves the axis fixed, so the slide along it reads the same after.
            JointKind::Helical { pitch } => {
                let d = pitch * q;
                let turned = self.axis.turn(&frame, q);
                turned.translated([d * a[0], d * a[1], d * a[2]])
            }
        }
    }
}

/// parent_T_child of one joint at one q, for algorithms that carry twists and wrenches
/// across joints (the dynamics) rather than compose poses. When the placement is a
/// translation and the axis a coordinate axis (PoE chains, the nut arm) the transform
/// stays factored as "shift by p, then turn about e_k", and crossing it costs a third
/// of the products of a general rigid transform.
#[derive(Clone, Copy, Debug, PartialEq)]
pub(crate) enum JointTransform {
    /// No rotation: the child's origin is at `p` in the parent's axes.
    Shift(Vec3),
    /// Rotation Rot(e_k, θ) about the parent's coordinate axis `k` (0, 1, 2 for x, y,
    /// z; the axis's sign folded into `sin`), the child's origin at `p`.
    Turn {
        p: Vec3,
        k: u8,
        sin: f64,
        cos: f64,
    },
    General(Se3),
}

impl Step {
    /// parent_T_child = placement · exp([S] q), as `move_link` from the identity.
    #[inline(always)]
    pub(crate) fn transform(&self, q: f64) -> JointTransform {
        let Offset::Translation(p) = self.placement else {
            return JointTransform::General(self.move_link(&Se3::IDENTITY, q));
        };
        let a = self.unit;
        let (k, sign) = match (self.kind, self.axis) {
            (JointKind::Prismatic, _) => {
                return JointTransform::Shift([p[0] + q * a[0], p[1] + q * a[1], p[2] + q * a[2]])
            }
            (_, Axis::X(sign)) => (0, sign),
            (_, Axis::Y(sign)) => (1, sign),
            (_, Axis::Z(sign)) => (2, sign),
            (_, Axis::General(_)) => {
                return JointTransform::General(self.move_link(&Se3::IDENTITY, q))
            }
        };
        // A helical joint slides along its own axis, which the turn leaves fixed.
        let d = match self.kind {
            JointKind::Helical { pitch } => pitch * q,
            _ => 0.0,
        };
        let (s, c) = q.sin_cos();
        JointTransform::Turn {
            p: [p[0] + d * a[0], p[1] + d * a[1], p[2] + d * a[2]],
            k,
            sin: sign * s,
            cos: c,
        }
    }
}

/// Rot(e_k, θ) v from sin θ and cos θ. One arm per axis, each with its indices fixed,
/// keeps the vector in registers: writing `out[i]` at run-time indices sent it through
/// memory and stalled the loads that followed.
#[inline(always)]
pub(crate) fn turn(k: u8, sin: f64, cos: f64, v: Vec3) -> Vec3 {
    match k {
        0 => [v[0], cos * v[1] - sin * v[2], sin * v[1] + cos * v[2]],
        1 => [cos * v[0] + sin * v[2], v[1], cos * v[2] - sin * v[0]],
        _ => [cos * v[0] - sin * v[1], sin * v[0] + cos * v[1], v[2]],
    }
}
