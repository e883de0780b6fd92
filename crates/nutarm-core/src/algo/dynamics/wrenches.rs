//! Joint reaction wrenches: what each joint carries, from the RNEA's inward pass.
//!
//! The wrench f_i = (m, f) is the one joint i's parent transmits to its child, in the
//! child's frame at the joint (Pinocchio's `data.f` after `rnea`). The joint's motor
//! supplies its component along the joint's unit twist, Sᵀ f (the effort of
//! `inverse_dynamics`, which adds the rotor's armature · q̈); the joint's bearing or
//! guide carries the rest. For a revolute
//! joint with unit axis a that is the axial force f·a, the radial force |f − (f·a) a|
//! and the tilting moment |m − (m·a) a|; a prismatic joint's guide carries every
//! moment, so its tilting moment is |m| and its axial force is the effort.

use std::str::FromStr;

use super::rnea::rnea_passes;
use super::{check, tip_wrench, ToolWrench};
use crate::algo::fk::walk;
use crate::error::{check_finite, Error, Result};
use crate::lie::{dot, norm, Se3, Vec3, Wrench};
use crate::model::{JointKind, Model};

/// The frame in which joint wrenches are expressed.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Default)]
pub enum WrenchFrame {
    /// The child link's frame at the joint (Pinocchio's LOCAL).
    #[default]
    Joint,
    /// Base axes, moments about the joint's origin (LOCAL_WORLD_ALIGNED).
    World,
}

impl WrenchFrame {
    /// The frame's name, as `from_str` reads it.
    pub fn name(self) -> &'static str {
        match self {
            WrenchFrame::Joint => "joint",
            WrenchFrame::World => "world",
        }
    }
}

impl FromStr for WrenchFrame {
    type Err = Error;
    fn from_str(s: &str) -> Result<WrenchFrame> {
        match s {
            "joint" => Ok(WrenchFrame::Joint),
            "world" => Ok(WrenchFrame::World),
            other => Err(Error::UnknownChoice {
                name: "frame".into(),
                value: other.into(),
                choices: "\"joint\" (the child link's frame at the joint) \
                          or \"world\" (base axes at the joint's origin)",
            }),
        }
    }
}

/// Values per joint of `bearing_loads`: effort, axial force, radial force, tilting
/// moment.
pub const BEARING_COLUMNS: usize = 4;

/// One configuration's motion (q, q̇, q̈), gravity `g` and, when given, the wrench the
/// tool applies: what the recursion's inward pass balances.
#[derive(Clone, Copy, Debug)]
pub struct Inputs<'a> {
    pub q: &'a [f64],
    pub qd: &'a [f64],
    pub qdd: &'a [f64],
    pub g: Vec3,
    pub tool: Option<ToolWrench>,
}

impl Inputs<'_> {
    /// Checks q, q̇, q̈, `g` and the wrench, and that `out` values hold `per_joint`
    /// values per joint.
    fn check(&self, model: &Model, out: usize, per_joint: usize) -> Result<()> {
        let rates = [("qd", self.qd), ("qdd", self.qdd)];
        check(model, self.q, &rates, self.g, out, per_joint)?;
        match &self.tool {
            Some(t) => check_finite("wrench", &t.wrench),
            None => Ok(()),
        }
    }

    /// The wrench the tool's environment puts on the tip (none without a tool wrench).
    fn tip(&self, model: &Model) -> Wrench {
        self.tool
            .map_or(Wrench::default(), |t| tip_wrench(model, self.q, &t))
    }
}

/// The wrench (m, f) each joint's parent transmits to its child under `x`'s motion,
/// gravity and tool wrench, 6 values per joint into `out`.
pub fn joint_wrenches(
    model: &Model,
    x: &Inputs<'_>,
    frame: WrenchFrame,
    out: &mut [f64],
) -> Result<()> {
    x.check(model, out.len(), 6)?;
    joint_wrenches_unchecked(model, x, frame, out);
    Ok(())
}

/// Per joint: the effort along the joint (the motor's share, `inverse_dynamics`), the
/// axial force, the radial force and the tilting moment its bearing carries, 4
/// values per joint into `out` (see the module's notes).
pub fn bearing_loads(model: &Model, x: &Inputs<'_>, out: &mut [f64]) -> Result<()> {
    x.check(model, out.len(), BEARING_COLUMNS)?;
    bearing_loads_unchecked(model, x, out);
    Ok(())
}

pub(crate) fn joint_wrenches_unchecked(
    model: &Model,
    x: &Inputs<'_>,
    frame: WrenchFrame,
    out: &mut [f64],
) {
    rnea_passes(model, x.q, x.qd, x.qdd, x.g, x.tip(model), |i, f| {
        out[6 * i..6 * i + 3].copy_from_slice(&f.m);
        out[6 * i + 3..6 * i + 6].copy_from_slice(&f.f);
    });
    if frame == WrenchFrame::World {
        walk(model, x.q, |i, base_t_link, _| {
            let turn = Se3::from_rotation(base_t_link.rot);
            let w = turn.act_wrench(Wrench::from_array(std::array::from_fn(|k| out[6 * i + k])));
            out[6 * i..6 * i + 3].copy_from_slice(&w.m);
            out[6 * i + 3..6 * i + 6].copy_from_slice(&w.f);
        });
    }
}

pub(crate) fn bearing_loads_unchecked(model: &Model, x: &Inputs<'_>, out: &mut [f64]) {
    let (steps, joints, armature) = (model.steps(), model.joints(), model.armature());
    rnea_passes(model, x.q, x.qd, x.qdd, x.g, x.tip(model), |i, f| {
        // The motor's effort also turns its own rotor (as `rnea_unchecked`).
        let effort = steps[i].unit_twist().power(f) + armature[i] * x.qdd[i];
        let a = joints[i].axis;
        let axial = dot(f.f, a);
        let radial = norm(off_axis(f.f, a, axial));
        let moment = match joints[i].kind {
            JointKind::Prismatic => norm(f.m),
            _ => norm(off_axis(f.m, a, dot(f.m, a))),
        };
        out[BEARING_COLUMNS * i..BEARING_COLUMNS * (i + 1)]
            .copy_from_slice(&[effort, axial, radial, moment]);
    });
}

/// v − (v·a) a, given `along` = v·a.
fn off_axis(v: Vec3, a: Vec3, along: f64) -> Vec3 {
    [
        v[0] - along * a[0],
        v[1] - along * a[1],
        v[2] - along * a[2],
    ]
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::build::{nut_arm, NutArmParams};

    /// A static arm holding nothing but its own weight: the base joint's wrench is the
    /// whole arm's weight through the base, and its moment the weight's about the
    /// joint's origin (a closed form, independent of the recursion).
    #[test]
    fn base_joint_carries_the_whole_weight() {
        let arm = nut_arm(&NutArmParams::default()).unwrap();
        let q = [0.3, 0.4, 0.2, -0.5];
        let g = [0.0, 0.0, -9.81];
        let mut out = [0.0; 24];
        let x = Inputs {
            q: &q,
            qd: &[0.0; 4],
            qdd: &[0.0; 4],
            g,
            tool: None,
        };
        joint_wrenches(&arm, &x, WrenchFrame::World, &mut out).unwrap();
        let total: f64 = arm.masses().iter().map(|m| m.mass).sum();
        let mut origin = [0.0; 3];
        walk(&arm, &q, |i, t, _| {
            if i == 0 {
                origin = t.trans;
            }
        });
        let mut moment = [0.0; 3];
        crate::algo::statics::for_each_mass_position(&arm, &q, |k, p| {
            let w = [0.0, 0.0, arm.masses()[k].mass * 9.81];
            let m = crate::lie::cross([p[0] - origin[0], p[1] - origin[1], p[2] - origin[2]], w);
            (0..3).for_each(|c| moment[c] += m[c]);
        });
        assert!((out[5] - total * 9.81).abs() < 1e-12, "{out:?}");
        assert!(out[3].abs() < 1e-12 && out[4].abs() < 1e-12);
        for c in 0..3 {
            assert!((out[c] - moment[c]).abs() < 1e-12, "{out:?} vs {moment:?}");
        }
    }

    #[test]
    fn unknown_frame_is_named() {
        let err = "local".parse::<WrenchFrame>().unwrap_err().to_string();
        assert!(
            err.contains("frame='local'") && err.contains("\"joint\""),
            "{err}"
        );
    }
}
