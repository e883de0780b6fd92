//! Poses and Jacobians of any named link frame (`Model::frames`), not only the tool:
//! the link's pose from the FK walk times its fixed offset; the Jacobian's columns are
//! the space columns of the joints inboard of the link, zero for the joints outboard,
//! re-expressed in `space`, `body` (the link frame) or `world` (its origin, base axes)
//! as for the tool.

use super::batch::{run_rows, Rows};
use super::fk::walk;
use super::jacobian::{to_frame, Frame};
use super::out::Out;
use crate::error::Result;
use crate::lie::Se3;
use crate::model::{LinkFrame, Model};

/// base_T_frame at q (trusted).
fn pose(model: &Model, q: &[f64], frame: &LinkFrame) -> Se3 {
    if frame.link == 0 {
        return model.base().compose(&frame.offset);
    }
    let mut link = Se3::IDENTITY;
    walk(model, q, |i, t, _| {
        if i + 1 == frame.link {
            link = *t;
        }
    });
    link.compose(&frame.offset)
}

/// The poses of the link frame `name`, 16 values (row-major 4×4) per row.
pub fn link_pose_batch<'o>(
    model: &Model,
    rows: &Rows<'_>,
    name: &str,
    out: impl Into<Out<'o>>,
) -> Result<()> {
    let frame = model.frame(name)?;
    run_rows(model, rows, out, 16, |_, q, o| {
        pose(model, q, frame).write_matrix(o)
    })
}

/// The Jacobians of the link frame `name` in `jframe`, 6·dof values (6 × dof) per row.
pub fn link_jacobian_batch<'o>(
    model: &Model,
    rows: &Rows<'_>,
    name: &str,
    jframe: Frame,
    out: impl Into<Out<'o>>,
) -> Result<()> {
    let frame = model.frame(name)?;
    let n = model.dof();
    run_rows(model, rows, out, 6 * n, |_, q, o| {
        let target = pose(model, q, frame);
        let target_inv = target.inverse();
        o.fill(0.0);
        walk(model, q, |i, t, joint| {
            if i < frame.link {
                let col = to_frame(
                    t.act_twist(joint.unit_twist()),
                    jframe,
                    &target,
                    &target_inv,
                );
                for (r, v) in col.to_array().iter().enumerate() {
                    o[r * n + i] = *v;
                }
            }
        });
    })
}
