//! Seats of the nut arm with a wrist: per branch, the exact closed form
//! (`WristGeometry::seat`: tool point on the nut, socket along −axis) where the limits
//! allow it; where they do not, the nearest in-plane posture (the wrist at 0: the
//! four-joint closed form with L3 + the wrist's length) refined by `refine::align`,
//! which turns the wrist and the other joints toward −axis with the tool point kept on
//! the nut. Exact seats are followed along the approach by the same closed form.

use crate::algo::ik::rrpr::{Branch, WristGeometry};
use crate::error::Result;
use crate::lie::Vec3;
use crate::model::Model;

use super::closed_form;
use super::posture::{limits_failure, place, Posture, Seat};
use super::reasons::AxisCause;
use super::refine::{align, angle};

/// The postures at the seat (front, then back), or why there are none.
pub(super) fn seat(
    model: &Model,
    g: &WristGeometry,
    p: Vec3,
    d: Vec3,
    tool_axis: Vec3,
) -> Result<Seat> {
    let exact = g.seat(p, d, None)?;
    let mut postures = Vec::with_capacity(2);
    let mut in_plane = None;
    for sol in exact {
        if sol.blocked.is_none() {
            postures.push(posture(model, g, sol.q.to_vec(), sol.branch, d, tool_axis));
            continue;
        }
        // Computed once, and only when a branch needs it.
        let fallback = match &in_plane {
            Some(s) => s,
            None => in_plane.insert(closed_form::seat(model, &g.in_plane(), p, d)?),
        };
        let Seat::Postures(near) = fallback else {
            continue;
        };
        let Some(start) = near.iter().find(|s| s.label == sol.branch.name()) else {
            continue;
        };
        let mut q = start.q.clone();
        q.push(0.0);
        if start.limits.is_none() {
            let place = |q: &[f64]| place(model, p, q).ok().flatten();
            if let Some(r) = align(model, &q, d, tool_axis, &place) {
                if model.within_limits(&r) {
                    q = r;
                }
            }
        }
        let mut refined = posture(model, g, q, sol.branch, d, tool_axis);
        // Not the closed form's seat: the approach follows it numerically.
        refined.wrist = None;
        postures.push(refined);
    }
    match (postures.is_empty(), in_plane) {
        (true, Some(Seat::Unreachable(f))) => Ok(Seat::Unreachable(f)),
        _ => Ok(Seat::Postures(postures)),
    }
}

/// The exact seat of the seat's branch at tool point p and socket direction d next to
/// `prev`, if the limits allow it there.
pub(super) fn follow(
    g: &WristGeometry,
    seat: &Posture,
    p: Vec3,
    d: Vec3,
    prev: &[f64],
) -> Result<Option<Vec<f64>>> {
    let near: [f64; 5] = std::array::from_fn(|i| prev[i]);
    let k = match seat.wrist {
        Some(Branch::Back) => 1,
        _ => 0,
    };
    let sol = g.seat(p, d, Some(&near))?[k];
    Ok(sol.blocked.is_none().then(|| sol.q.to_vec()))
}

/// A posture at q, its misalignment measured by the chain's FK. With a wrist the plane
/// no longer bounds the alignment: what is left of it is the limits'.
fn posture(
    model: &Model,
    g: &WristGeometry,
    q: Vec<f64>,
    branch: Branch,
    d: Vec3,
    tool_axis: Vec3,
) -> Posture {
    let tool_dir = crate::algo::fk::fk_unchecked(model, &q).act_vector(tool_axis);
    let q5: [f64; 5] = std::array::from_fn(|i| q[i]);
    Posture {
        label: branch.name().to_string(),
        tool_dir,
        misalignment: angle(tool_dir, d),
        axis_cause: AxisCause::Limits,
        limits: g
            .limit_hit(&q5)
            .map(|h| limits_failure(model, h.joint, h.value)),
        pitch: None,
        wrist: Some(branch),
        q,
    }
}
