//! Batches: one row of `q` per configuration, spread over cores with rayon.

use rayon::prelude::*;

use super::fk::fk_unchecked;
use super::jacobian::{jacobian_unchecked, Frame};
use super::statics::{gravity_torques_unchecked, joint_torques_unchecked};
use crate::error::{check_finite, Error, Result};
use crate::lie::Vec3;
use crate::model::Model;

/// Below this many rows a batch runs on the calling thread: splitting costs more.
const PARALLEL_ROWS: usize = 256;
/// Rows per rayon task, so that each task does a few microseconds of work.
const ROWS_PER_TASK: usize = 128;

/// Checks a flat batch of configurations: a whole number of rows, all finite.
/// Errors name the row and the joint, e.g. "q[17, 2] = nan".
pub fn check_rows(model: &Model, qs: &[f64]) -> Result<usize> {
    let n = model.dof().max(1);
    if qs.len() % n != 0 || (model.dof() == 0 && !qs.is_empty()) {
        return Err(Error::Shape {
            what: "q".into(),
            got: qs.len(),
            expected_what: format!(
                "not a whole number of rows of {} (the arm's joints)",
                model.dof()
            ),
        });
    }
    if let Some(k) = qs.iter().position(|v| !v.is_finite()) {
        return Err(Error::NonFinite {
            what: format!("q[{}, {}]", k / n, k % n),
            value: qs[k],
        });
    }
    Ok(qs.len() / n)
}

/// Runs `f(row, q_row, out_row)` for every row, `out` holding `out_stride` values a row.
/// The rows must already have passed `check_rows`.
fn for_each_row<F>(dof: usize, qs: &[f64], out: &mut [f64], out_stride: usize, f: F)
where
    F: Fn(usize, &[f64], &mut [f64]) + Sync,
{
    if dof == 0 {
        return;
    }
    let rows = qs.len() / dof;
    debug_assert_eq!(out.len(), rows * out_stride);
    if rows < PARALLEL_ROWS {
        let rows = qs.chunks_exact(dof).zip(out.chunks_exact_mut(out_stride));
        rows.enumerate().for_each(|(r, (q, o))| f(r, q, o));
        return;
    }
    qs.par_chunks(dof * ROWS_PER_TASK)
        .zip(out.par_chunks_mut(out_stride * ROWS_PER_TASK))
        .enumerate()
        .for_each(|(task, (qc, oc))| {
            let rows = qc.chunks_exact(dof).zip(oc.chunks_exact_mut(out_stride));
            rows.enumerate()
                .for_each(|(r, (q, o))| f(task * ROWS_PER_TASK + r, q, o));
        });
}

/// Checks the batch and the output's size: `per_row` output values for each row.
fn prepare(model: &Model, qs: &[f64], out: &[f64], per_row: usize) -> Result<()> {
    let rows = check_rows(model, qs)?;
    if out.len() != rows * per_row {
        return Err(Error::Shape {
            what: "the output".into(),
            got: out.len(),
            expected_what: format!("{rows} rows need {}", rows * per_row),
        });
    }
    Ok(())
}

/// Tool poses, 16 values (row-major 4×4) per row of `qs`.
pub fn fk_batch(model: &Model, qs: &[f64], out: &mut [f64]) -> Result<()> {
    prepare(model, qs, out, 16)?;
    for_each_row(model.dof(), qs, out, 16, |_, q, o| {
        fk_unchecked(model, q).write_matrix(o)
    });
    Ok(())
}

/// Every link frame and the tool, 16·(dof + 1) values per row.
pub fn fk_frames_batch(model: &Model, qs: &[f64], out: &mut [f64]) -> Result<()> {
    let per_row = 16 * (model.dof() + 1);
    prepare(model, qs, out, per_row)?;
    for_each_row(model.dof(), qs, out, per_row, |_, q, o| {
        let mut k = 0;
        let tool = super::fk::walk(model, q, |_, t, _| {
            t.write_matrix(&mut o[k..k + 16]);
            k += 16;
        });
        tool.write_matrix(&mut o[k..k + 16]);
    });
    Ok(())
}

/// Jacobians in `frame`, 6·dof values (row-major 6 × dof) per row.
pub fn jacobian_batch(model: &Model, qs: &[f64], frame: Frame, out: &mut [f64]) -> Result<()> {
    let per_row = 6 * model.dof();
    prepare(model, qs, out, per_row)?;
    for_each_row(model.dof(), qs, out, per_row, |_, q, o| {
        jacobian_unchecked(model, q, frame, o)
    });
    Ok(())
}

/// τ = Jᵀ F per row; `wrenches` holds one wrench (6 values) per row, or a single
/// wrench for every row.
pub fn joint_torques_batch(
    model: &Model,
    qs: &[f64],
    wrenches: &[f64],
    frame: Frame,
    out: &mut [f64],
) -> Result<()> {
    let n = model.dof();
    prepare(model, qs, out, n)?;
    let rows = qs.len() / n.max(1);
    let per_row = match wrenches.len() {
        6 => false,
        len if len == 6 * rows => true,
        len => {
            return Err(Error::Shape {
                what: "wrench".into(),
                got: len,
                expected_what: format!("give 6 (one wrench) or 6 per configuration ({})", 6 * rows),
            })
        }
    };
    check_finite("wrench", wrenches)?;
    for_each_row(n, qs, out, n, |row, q, o| {
        let w = if per_row {
            &wrenches[6 * row..6 * row + 6]
        } else {
            &wrenches[..6]
        };
        let w: [f64; 6] = std::array::from_fn(|k| w[k]);
        joint_torques_unchecked(model, q, w, frame, o);
    });
    Ok(())
}

/// Gravity-holding efforts, dof values per row.
pub fn gravity_torques_batch(model: &Model, qs: &[f64], g: Vec3, out: &mut [f64]) -> Result<()> {
    prepare(model, qs, out, model.dof())?;
    check_finite("g", &g)?;
    for_each_row(model.dof(), qs, out, model.dof(), |_, q, o| {
        gravity_torques_unchecked(model, q, g, o)
    });
    Ok(())
}
