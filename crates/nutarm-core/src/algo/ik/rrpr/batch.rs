//! Batches of closed-form solves, one target per row, through the crate's row runner
//! (`algo::batch`): checked once up front, spread over cores.

use std::fmt;

use super::geometry::RrprGeometry;
use super::solution::Unreachable;
use crate::algo::out::{as_uninit, try_for_each_row};
use crate::error::{check_count, check_finite, Counted, Result};
use crate::lie::Se3;

/// The outcome of one row, as a small code for arrays; its text is that of
/// `Unreachable`'s kinds.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
#[repr(u8)]
pub enum RowStatus {
    #[default]
    Solved = 0,
    BeyondOuterReach = 1,
    InsideInnerReach = 2,
    Blocked = 3,
}

impl RowStatus {
    /// The status of a solve that ended with `reason` (`None`: solved).
    pub fn of(reason: Option<Unreachable>) -> RowStatus {
        match reason {
            None => RowStatus::Solved,
            Some(Unreachable::BeyondOuterReach { .. }) => RowStatus::BeyondOuterReach,
            Some(Unreachable::InsideInnerReach { .. }) => RowStatus::InsideInnerReach,
            Some(Unreachable::Blocked(_)) => RowStatus::Blocked,
        }
    }
}

/// "solved", "beyond outer reach", "inside inner reach" or "blocked by a joint limit".
impl fmt::Display for RowStatus {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.write_str(match self {
            RowStatus::Solved => "solved",
            RowStatus::BeyondOuterReach => "beyond outer reach",
            RowStatus::InsideInnerReach => "inside inner reach",
            RowStatus::Blocked => "blocked by a joint limit",
        })
    }
}

/// One row's answer: q (NaN where unreachable), the orientation error (rad; pose
/// batches, else 0) and the status.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct RowSolution {
    pub q: [f64; 4],
    pub orientation_error: f64,
    pub status: RowStatus,
}

impl Default for RowSolution {
    fn default() -> Self {
        RowSolution {
            q: [f64::NAN; 4],
            orientation_error: 0.0,
            status: RowStatus::Solved,
        }
    }
}

impl RowSolution {
    fn new(q: Option<[f64; 4]>, orientation_error: f64, reason: Option<Unreachable>) -> Self {
        RowSolution {
            q: q.unwrap_or([f64::NAN; 4]),
            orientation_error,
            status: RowStatus::of(reason),
        }
    }
}

fn check_len(what: &str, got: usize, rows: usize, per_row: usize) -> Result<()> {
    check_count(what, got, rows * per_row, Counted::Rows { rows, per_row })
}

/// Position-only closed form per row of `points` (3 values each): the family's pick
/// (middle of the widest pitch arc), one `RowSolution` per row into `out`.
///
/// ```
/// use nutarm_core::algo::ik::rrpr::{batch, RrprGeometry};
/// use nutarm_core::build::{nut_arm, NutArmParams};
/// let g = RrprGeometry::from_model(&nut_arm(&NutArmParams::default())?)?;
/// let mut out = [batch::RowSolution::default(); 2];
/// batch::closed_form_positions(&g, &[1.2, 0.3, 1.0, 9.0, 0.0, 0.0], &mut out)?;
/// assert_eq!(out[0].status, batch::RowStatus::Solved);
/// assert_eq!(out[1].status.to_string(), "beyond outer reach");
/// # Ok::<(), nutarm_core::Error>(())
/// ```
pub fn closed_form_positions(
    g: &RrprGeometry,
    points: &[f64],
    out: &mut [RowSolution],
) -> Result<()> {
    let rows = points.len() / 3;
    check_len("points", points.len(), rows, 3)?;
    check_len("the output", out.len(), rows, 1)?;
    check_finite("points", points)?;
    try_for_each_row(
        points,
        3,
        as_uninit(out),
        1,
        RowSolution::default(),
        |_, p, o| {
            let f = g.family([p[0], p[1], p[2]], None)?;
            o[0] = RowSolution::new(f.pick.map(|s| s.q), 0.0, f.reason);
            Ok(())
        },
    )
}

/// Position + front-plane pitch per row (`pitches` one per row, or one for all): the
/// first branch within limits (front before back).
pub fn closed_form_with_pitch(
    g: &RrprGeometry,
    points: &[f64],
    pitches: &[f64],
    out: &mut [RowSolution],
) -> Result<()> {
    let rows = points.len() / 3;
    check_len("points", points.len(), rows, 3)?;
    if pitches.len() != 1 {
        check_len("pitch", pitches.len(), rows, 1)?;
    }
    check_len("the output", out.len(), rows, 1)?;
    check_finite("points", points)?;
    check_finite("pitch", pitches)?;
    try_for_each_row(
        points,
        3,
        as_uninit(out),
        1,
        RowSolution::default(),
        |row, p, o| {
            let phi = pitches[if pitches.len() == 1 { 0 } else { row }];
            let r = g.solve_with_pitch([p[0], p[1], p[2]], phi, None)?;
            let best = r.solutions.iter().find(|s| s.within_limits());
            o[0] = RowSolution::new(best.map(|s| s.q), 0.0, r.reason);
            Ok(())
        },
    )
}

/// Full-pose closed form per row of `poses` (16 values each, row-major 4×4); an error
/// is that of the first row whose pose is not a rigid transform.
pub fn closed_form_poses(g: &RrprGeometry, poses: &[f64], out: &mut [RowSolution]) -> Result<()> {
    let rows = poses.len() / 16;
    check_len("poses", poses.len(), rows, 16)?;
    check_len("the output", out.len(), rows, 1)?;
    try_for_each_row(
        poses,
        16,
        as_uninit(out),
        1,
        RowSolution::default(),
        |_, m, o| {
            let r = g.solve_pose(&Se3::from_matrix_slice(m), None)?;
            o[0] = RowSolution::new(r.solution.map(|s| s.q), r.orientation_error, r.reason);
            Ok(())
        },
    )
}
