//! Seats of any chain by numeric IK: the position + axis task from several seeds,
//! de-duplicated; where no seed aligns exactly, the position alone, each solution
//! refined by `refine::align` (position first, then the axis). Along the approach the
//! same refinement from the previous posture.

use crate::algo::ik::{self, IkOptions, Target};
use crate::error::Result;
use crate::lie::{norm, Vec3};
use crate::model::Model;

use super::posture::{place, placing_options, Follow, Posture, Seat};
use super::reasons::{AxisCause, Failure};
use super::refine::{align, angle, posture_gap, POSITION_TOLERANCE};

/// Postures closer than this (rad or m, joint-wise) are one.
const SAME_POSTURE: f64 = 1e-6;

/// `Solver::follow` for any chain: align from `prev`, else name the joint on its limit.
pub(super) fn follow(
    model: &Model,
    seat: &Posture,
    point: Vec3,
    prev: &[f64],
    tool_axis: Vec3,
) -> Result<Follow> {
    let place = |q: &[f64]| place(model, point, q).ok().flatten();
    if let Some(q) = align(model, prev, seat.tool_dir, tool_axis, &place) {
        return Ok(Follow::At(q));
    }
    // Where the position IK stopped short: a joint on its limit is to blame.
    let opts = placing_options();
    let r = ik::solve(model, &Target::Position(point), Some(prev), &opts)?;
    let at_limit = model.joints().iter().zip(&r.q).position(|(j, v)| {
        let [lo, hi] = j.limits;
        *v <= lo || *v >= hi
    });
    Ok(match at_limit {
        Some(joint) => Follow::Blocked { joint },
        None => Follow::Lost,
    })
}

/// The postures seating the tool at p along −d, best aligned first, or why there are none.
pub(super) fn seat(
    model: &Model,
    p: Vec3,
    d: Vec3,
    tool_axis: Vec3,
    seeds: usize,
    seed: u64,
) -> Result<Seat> {
    let opts = IkOptions {
        position_tolerance: POSITION_TOLERANCE,
        orientation_tolerance: 1e-10,
        restarts: seeds,
        seed,
        tool_axis,
        all_solutions: true,
        ..IkOptions::default()
    };
    let aligned = ik::solve(model, &Target::Axis { point: p, axis: d }, None, &opts)?;
    let mut found: Vec<(Vec<f64>, f64)> = Vec::new();
    let keep = |q: Vec<f64>, found: &mut Vec<(Vec<f64>, f64)>| {
        let tool = crate::algo::fk::fk_unchecked(model, &q);
        let gap = norm(crate::lie::vec_sub(tool.trans, p));
        if gap <= POSITION_TOLERANCE
            && model.within_limits(&q)
            && !found
                .iter()
                .any(|(k, _)| posture_gap(model, k, &q) < SAME_POSTURE)
        {
            found.push((q, angle(tool.act_vector(tool_axis), d)));
        }
    };
    aligned
        .solutions
        .into_iter()
        .for_each(|q| keep(q, &mut found));
    let mut closest = aligned.position_error;
    if found.is_empty() {
        // The position family may fall into arcs the limits keep apart, and the
        // refinement stays in the arc it starts in: start from more places.
        let wide = IkOptions {
            restarts: 4 * seeds,
            ..opts.clone()
        };
        let placed = ik::solve(model, &Target::Position(p), None, &wide)?;
        closest = closest.min(placed.position_error);
        let place = |q: &[f64]| place(model, p, q).ok().flatten();
        for q in placed.solutions {
            if let Some(q) = align(model, &q, d, tool_axis, &place) {
                keep(q, &mut found);
            }
        }
    }
    if found.is_empty() {
        return Ok(Seat::Unreachable(Failure::Unreached { gap: closest }));
    }
    found.sort_by(|a, b| a.1.total_cmp(&b.1));
    let postures = found
        .into_iter()
        .enumerate()
        .map(|(k, (q, misalignment))| {
            let tool = crate::algo::fk::fk_unchecked(model, &q);
            Posture {
                tool_dir: tool.act_vector(tool_axis),
                q,
                label: format!("ik {k}"),
                misalignment,
                axis_cause: AxisCause::Searched,
                limits: None,
                pitch: None,
                wrist: None,
            }
        })
        .collect();
    Ok(Seat::Postures(postures))
}
