//! Product of exponentials (Lynch & Park): T(q) = e^[S₀]q₀ ⋯ e^[Sₙ₋₁]qₙ₋₁ M with
//! space-frame screw axes S_i = (ω_i, v_i) and home pose M.
//!
//! A screw with ω = 0 (and ‖v‖ = 1) is prismatic; a unit ω with pitch h = ω·v = 0 is
//! revolute about the line through r = ω × v; a unit ω with h ≠ 0 is helical.
//! Each joint frame is placed at home with base axes and its origin on the joint's
//! line (a prismatic joint's at the previous joint's origin), so that the local
//! product X₀ e^(a₀q₀) X₁ ⋯ X_tool equals the PoE product exactly.

use super::JointOptions;
use crate::error::{check_finite, Error, ModelError, Result};
use crate::lie::{cross, dot, norm, vec_sub as sub, Se3, Vec3};
use crate::model::{check_pose, Joint, JointKind, Model};

/// A screw axis with ‖ω‖ within this of 1 (or of 0) counts as normalised.
const UNIT_TOLERANCE: f64 = 1e-9;
/// Pitches smaller than this (m/rad) are revolute joints.
const PITCH_TOLERANCE: f64 = 1e-12;

/// Builds a chain from space-frame screws (ω, v) and the home pose `home` = M.
pub fn from_poe(screws: &[[f64; 6]], home: &Se3, options: &JointOptions) -> Result<Model> {
    check_pose("the home pose M", home)?;
    let (names, limits) = options.resolve(screws.len())?;
    let mut joints = Vec::with_capacity(screws.len());
    let mut previous_origin: Vec3 = [0.0; 3];
    for (i, s) in screws.iter().enumerate() {
        check_finite(&format!("screws[{i}]"), s)?;
        let (w, v) = ([s[0], s[1], s[2]], [s[3], s[4], s[5]]);
        let (kind, axis, origin) = classify(i, w, v, previous_origin)?;
        joints.push(Joint {
            name: names[i].clone(),
            kind,
            placement: Se3::from_translation(sub(origin, previous_origin)),
            axis,
            limits: limits[i],
        });
        previous_origin = origin;
    }
    // Every joint frame has base axes, so the tool sits at M seen from the last origin.
    let tool = Se3 {
        rot: home.rot,
        trans: sub(home.trans, previous_origin),
    };
    super::chain(joints, tool, Vec::new())
}

/// Whether a screw's ω is zero: a slider, whose v is a direction (not a length).
pub(crate) fn is_slider(w: Vec3) -> bool {
    norm(w) < UNIT_TOLERANCE
}

/// The joint kind, unit axis and a point on the axis for screw `i`.
fn classify(i: usize, w: Vec3, v: Vec3, previous_origin: Vec3) -> Result<(JointKind, Vec3, Vec3)> {
    let nw = norm(w);
    if is_slider(w) {
        let nv = norm(v);
        if nv < UNIT_TOLERANCE {
            return Err(Error::Model(ModelError::ZeroScrew { index: i }));
        }
        if (nv - 1.0).abs() > UNIT_TOLERANCE {
            return Err(Error::Model(ModelError::PrismaticNotUnit {
                index: i,
                norm: nv,
            }));
        }
        return Ok((JointKind::Prismatic, v, previous_origin));
    }
    if (nw - 1.0).abs() > UNIT_TOLERANCE {
        return Err(Error::Model(ModelError::ScrewNotUnit {
            index: i,
            norm: nw,
        }));
    }
    let pitch = dot(w, v);
    // v = −ω × r + h ω, so ω × v = r − (ω·r) ω: the point of the axis nearest the origin.
    let origin = cross(w, v);
    let kind = if pitch.abs() < PITCH_TOLERANCE {
        JointKind::Revolute
    } else {
        JointKind::Helical { pitch }
    };
    Ok((kind, w, origin))
}
