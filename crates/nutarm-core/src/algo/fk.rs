//! Forward kinematics: T(q) = X₀ exp(a₀ q₀) X₁ exp(a₁ q₁) ⋯ X_tool.
//!
//! With X_i the joint placements this is the product of exponentials of Lynch & Park
//! written in local frames; `build::poe` proves the two agree.

use crate::error::{check_count, Counted, Result};
use crate::lie::Se3;
use crate::model::{Joint, Model};

/// The tool pose base_T_tool at `q` (world_T_tool for a model mounted `with_base`).
///
/// ```
/// use nutarm_core::build::{nut_arm, NutArmParams};
/// let arm = nut_arm(&NutArmParams::default())?;
/// let t = nutarm_core::algo::fk(&arm, &[0.0; 4])?;
/// assert!((t.trans[0] - 1.6).abs() < 1e-15 && (t.trans[2] - 0.5).abs() < 1e-15);
/// # Ok::<(), nutarm_core::Error>(())
/// ```
pub fn fk(model: &Model, q: &[f64]) -> Result<Se3> {
    model.check_q(q)?;
    Ok(fk_unchecked(model, q))
}

/// Walks the chain at `q`, calling `visit(i, base_T_link, joint)` with the frame of
/// link i + 1 right after joint i moves it, and returns the tool pose. Every
/// algorithm that needs per-joint frames is a visitor of this one walk.
#[inline]
pub(crate) fn walk(model: &Model, q: &[f64], mut visit: impl FnMut(usize, &Se3, &Joint)) -> Se3 {
    let mut t = *model.base();
    let joints = model.joints().iter().zip(model.steps());
    for (i, ((joint, step), &qi)) in joints.zip(q).enumerate() {
        t = step.move_link(&t, qi);
        visit(i, &t, joint);
    }
    model.tool_offset().apply(&t)
}

/// The pose (world frame: the base frame unless mounted `with_base`) of every link
/// at `q`, link 0 (the base) first, into `frames`: what collision geometry is placed on.
pub(crate) fn link_frames(model: &Model, q: &[f64], frames: &mut Vec<Se3>) {
    frames.clear();
    frames.push(*model.base());
    walk(model, q, |_, t, _| frames.push(*t));
}

#[inline]
pub(crate) fn fk_unchecked(model: &Model, q: &[f64]) -> Se3 {
    walk(model, q, |_, _, _| {})
}

/// The frame of every moving link (base_T_link, links 1..=dof) and then the tool:
/// `dof + 1` poses, written into `out`.
///
/// ```
/// use nutarm_core::build::{nut_arm, NutArmParams};
/// let arm = nut_arm(&NutArmParams::default())?;
/// let mut frames = [nutarm_core::lie::Se3::IDENTITY; 5];
/// nutarm_core::algo::fk_frames(&arm, &[0.0; 4], &mut frames)?;
/// assert_eq!(frames[4], nutarm_core::algo::fk(&arm, &[0.0; 4])?);
/// # Ok::<(), nutarm_core::Error>(())
/// ```
pub fn fk_frames(model: &Model, q: &[f64], out: &mut [Se3]) -> Result<()> {
    model.check_q(q)?;
    let frames = Counted::OnePer("link of the arm and the tool");
    check_count("the output", out.len(), model.dof() + 1, frames)?;
    out[model.dof()] = walk(model, q, |i, t, _| out[i] = *t);
    Ok(())
}
