//! Batches of IK solves, one target per row, spread over cores with rayon.

use rayon::prelude::*;

use super::closed_form::{RrprGeometry, Unreachable};
use super::numeric::{solve, IkOptions, IkResult, Target};
use crate::error::{Error, Result};
use crate::lie::Se3;
use crate::model::Model;

/// Rows per rayon task: a closed-form solve takes about a microsecond.
const ROWS_PER_TASK: usize = 256;

/// The outcome of one closed-form row, as a small code for arrays.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
#[repr(u8)]
pub enum RowStatus {
    Solved = 0,
    BeyondOuterReach = 1,
    InsideInnerReach = 2,
    Blocked = 3,
}

impl RowStatus {
    fn of(reason: Option<Unreachable>) -> RowStatus {
        match reason {
            None => RowStatus::Solved,
            Some(Unreachable::BeyondOuterReach { .. }) => RowStatus::BeyondOuterReach,
            Some(Unreachable::InsideInnerReach { .. }) => RowStatus::InsideInnerReach,
            Some(Unreachable::Blocked(_)) => RowStatus::Blocked,
        }
    }
}

fn check_len(what: &str, got: usize, rows: usize, per_row: usize) -> Result<()> {
    if got != rows * per_row {
        return Err(Error::Shape {
            what: what.into(),
            got,
            expected_what: format!("{rows} rows need {}", rows * per_row),
        });
    }
    Ok(())
}

/// Position-only closed form per row of `points` (3 values each): the family's pick
/// (middle of the widest pitch arc) into `q` (4 per row; NaN where unreachable) and
/// the row's status.
pub fn closed_form_positions(
    g: &RrprGeometry,
    points: &[f64],
    q: &mut [f64],
    status: &mut [RowStatus],
) -> Result<()> {
    let rows = points.len() / 3;
    check_len("points", points.len(), rows, 3)?;
    check_len("q", q.len(), rows, 4)?;
    check_len("status", status.len(), rows, 1)?;
    crate::error::check_finite("points", points)?;
    let run = |(pc, (qc, sc)): (&[f64], (&mut [f64], &mut [RowStatus]))| -> Result<()> {
        for ((p, qr), s) in pc
            .chunks_exact(3)
            .zip(qc.chunks_exact_mut(4))
            .zip(sc.iter_mut())
        {
            let f = g.family([p[0], p[1], p[2]], None)?;
            qr.copy_from_slice(&f.pick.map_or([f64::NAN; 4], |s| s.q));
            *s = RowStatus::of(f.reason);
        }
        Ok(())
    };
    points
        .par_chunks(3 * ROWS_PER_TASK)
        .zip(
            q.par_chunks_mut(4 * ROWS_PER_TASK)
                .zip(status.par_chunks_mut(ROWS_PER_TASK)),
        )
        .try_for_each(run)
}

/// One task's share of a pose batch: poses, q, orientation errors, statuses.
type PoseRows<'a> = (
    &'a [f64],
    (&'a mut [f64], (&'a mut [f64], &'a mut [RowStatus])),
);

/// Position + front-plane pitch per row (`pitches` one per row, or one for all): the
/// first branch within limits (front before back) into `q` (NaN where none is) and the
/// row's status.
pub fn closed_form_with_pitch(
    g: &RrprGeometry,
    points: &[f64],
    pitches: &[f64],
    q: &mut [f64],
    status: &mut [RowStatus],
) -> Result<()> {
    let rows = points.len() / 3;
    check_len("points", points.len(), rows, 3)?;
    if pitches.len() != 1 {
        check_len("pitch", pitches.len(), rows, 1)?;
    }
    check_len("q", q.len(), rows, 4)?;
    check_len("status", status.len(), rows, 1)?;
    crate::error::check_finite("points", points)?;
    crate::error::check_finite("pitch", pitches)?;
    let run = |(task, (pc, (qc, sc))): (usize, PitchRows<'_>)| -> Result<()> {
        let rows = pc
            .chunks_exact(3)
            .zip(qc.chunks_exact_mut(4))
            .zip(sc.iter_mut());
        for (k, ((p, qr), s)) in rows.enumerate() {
            let phi = if pitches.len() == 1 {
                pitches[0]
            } else {
                pitches[task * ROWS_PER_TASK + k]
            };
            let r = g.solve_with_pitch([p[0], p[1], p[2]], phi, None)?;
            let best = r.solutions.iter().find(|s| s.within_limits());
            qr.copy_from_slice(&best.map_or([f64::NAN; 4], |s| s.q));
            *s = RowStatus::of(r.reason);
        }
        Ok(())
    };
    points
        .par_chunks(3 * ROWS_PER_TASK)
        .zip(
            q.par_chunks_mut(4 * ROWS_PER_TASK)
                .zip(status.par_chunks_mut(ROWS_PER_TASK)),
        )
        .enumerate()
        .try_for_each(run)
}

/// One task's share of a pitch batch: points, q, statuses.
type PitchRows<'a> = (&'a [f64], (&'a mut [f64], &'a mut [RowStatus]));

/// Full-pose closed form per row of `poses` (16 values each, row-major 4×4): q (NaN
/// where unreachable), the orientation error (rad) and the status.
pub fn closed_form_poses(
    g: &RrprGeometry,
    poses: &[f64],
    q: &mut [f64],
    orientation_error: &mut [f64],
    status: &mut [RowStatus],
) -> Result<()> {
    let rows = poses.len() / 16;
    check_len("poses", poses.len(), rows, 16)?;
    check_len("q", q.len(), rows, 4)?;
    check_len("orientation_error", orientation_error.len(), rows, 1)?;
    check_len("status", status.len(), rows, 1)?;
    let run = |(pc, (qc, (ec, sc))): PoseRows<'_>| -> Result<()> {
        for (((m, qr), e), s) in pc
            .chunks_exact(16)
            .zip(qc.chunks_exact_mut(4))
            .zip(ec.iter_mut())
            .zip(sc.iter_mut())
        {
            let r = g.solve_pose(&Se3::from_matrix_slice(m), None)?;
            qr.copy_from_slice(&r.solution.map_or([f64::NAN; 4], |s| s.q));
            *e = r.orientation_error;
            *s = RowStatus::of(r.reason);
        }
        Ok(())
    };
    poses
        .par_chunks(16 * ROWS_PER_TASK)
        .zip(
            q.par_chunks_mut(4 * ROWS_PER_TASK).zip(
                orientation_error
                    .par_chunks_mut(ROWS_PER_TASK)
                    .zip(status.par_chunks_mut(ROWS_PER_TASK)),
            ),
        )
        .try_for_each(run)
}

/// Numeric IK for every target, in parallel; `q0` is one start for all rows or none.
pub fn solve_many(
    model: &Model,
    targets: &[Target],
    q0: Option<&[f64]>,
    opts: &IkOptions,
) -> Result<Vec<IkResult>> {
    targets
        .par_iter()
        .with_min_len(8)
        .map(|t| solve(model, t, q0, opts))
        .collect()
}
