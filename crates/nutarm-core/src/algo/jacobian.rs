//! Geometric Jacobians in three named frames, rows (ω, v):
//! - `space`: the spatial twist of the tool, in base axes about the base origin;
//! - `body`: the tool's twist in the tool frame (J_b = Ad_{T⁻¹} J_s);
//! - `world`: ω and the velocity ṗ of the tool origin, in base axes
//!   (Pinocchio's LOCAL_WORLD_ALIGNED).

use std::str::FromStr;

use super::fk::walk;
use super::scratch::with_scratch;
use crate::error::{check_count, Counted, Error, Result};
use crate::lie::{cross, Se3, Twist};
use crate::model::Model;

/// The frame a Jacobian (or a wrench given as for one) is expressed in; the space
/// (base) frame by default.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Default)]
pub enum Frame {
    #[default]
    Space,
    Body,
    World,
}

impl Frame {
    /// The frame's name, as `from_str` reads it.
    pub fn name(self) -> &'static str {
        match self {
            Frame::Space => "space",
            Frame::Body => "body",
            Frame::World => "world",
        }
    }
}

impl FromStr for Frame {
    type Err = Error;
    fn from_str(s: &str) -> Result<Frame> {
        match s {
            "space" => Ok(Frame::Space),
            "body" => Ok(Frame::Body),
            "world" => Ok(Frame::World),
            other => Err(Error::UnknownChoice {
                name: "frame".into(),
                value: other.into(),
                choices: "\"space\" (base frame), \"body\" (tool frame) \
                          or \"world\" (tool origin, base axes)",
            }),
        }
    }
}

/// Column i of the space Jacobian is joint i's unit twist carried to the base:
/// Ad_{base_T_joint_i} S_i. Writes them into `cols` and returns the tool pose.
///
/// The axis is invariant under the joint's own motion, so the link frame just after
/// the motion carries the twist as well as the joint frame before it.
#[inline]
pub(crate) fn space_columns(model: &Model, q: &[f64], cols: &mut [Twist]) -> Se3 {
    walk(model, q, |i, t, joint| {
        cols[i] = t.act_twist(joint.unit_twist())
    })
}

/// Re-expresses a space-frame column in `frame`, given the tool pose.
#[inline]
pub(crate) fn to_frame(col: Twist, frame: Frame, tool: &Se3, tool_inv: &Se3) -> Twist {
    match frame {
        Frame::Space => col,
        Frame::Body => tool_inv.act_twist(col),
        // ṗ = v + ω × p for the point p = tool origin.
        Frame::World => Twist {
            w: col.w,
            v: crate::lie::vec_add(col.v, cross(col.w, tool.trans)),
        },
    }
}

/// The 6 × dof Jacobian at `q` in `frame`, row-major into `out` (6·dof values).
///
/// ```
/// use nutarm_core::build::{nut_arm, NutArmParams};
/// let arm = nut_arm(&NutArmParams::default())?;
/// let mut j = [0.0; 24];
/// nutarm_core::algo::jacobian(&arm, &[0.0; 4], nutarm_core::algo::Frame::Space, &mut j)?;
/// assert_eq!(j[2 * 4], 1.0); // ω_z of the base yaw's column
/// # Ok::<(), nutarm_core::Error>(())
/// ```
pub fn jacobian(model: &Model, q: &[f64], frame: Frame, out: &mut [f64]) -> Result<()> {
    model.check_q(q)?;
    check_count(
        "the output",
        out.len(),
        6 * model.dof(),
        Counted::PerJoint { per_joint: 6 },
    )?;
    jacobian_unchecked(model, q, frame, out);
    Ok(())
}

pub(crate) fn jacobian_unchecked(model: &Model, q: &[f64], frame: Frame, out: &mut [f64]) {
    let n = model.dof();
    with_scratch(n, Twist::default(), |cols| {
        let tool = space_columns(model, q, cols);
        let tool_inv = tool.inverse();
        for (c, col) in cols.iter().enumerate() {
            let a = to_frame(*col, frame, &tool, &tool_inv).to_array();
            for (r, v) in a.iter().enumerate() {
                out[r * n + c] = *v;
            }
        }
    });
}
