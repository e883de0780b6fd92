//! How a joint carries a link frame, decided once when the model is built so that the
//! FK loop does not inspect placements and axes again on every call.
//!
//! Most placements are pure translations (every PoE joint's, and the PoE tool's) and
//! most axes are ±x, ±y or ±z of the joint frame (PoE, DH and nearly every URDF
//! joint); then parent · placement · exp([S] q) touches only what moves.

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
}

impl Step {
    pub(crate) fn of(joint: &Joint) -> Step {
        Step {
            placement: Offset::of(&joint.placement),
            axis: Axis::of(joint.axis),
            unit: joint.axis,
            kind: joint.kind,
        }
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
