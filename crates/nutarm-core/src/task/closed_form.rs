//! Seats of the nut arm's family in closed form: the tool point and tool axis stay in
//! the vertical plane through the base, so the tool axis nearest −axis is the projection
//! of −axis onto that plane, at front-plane pitch φ* = atan2(d_z, d·e_r), clipped to
//! each branch's allowed pitch arcs. Every branch is a candidate; a branch without arcs
//! is one too, at φ*, flagged with the joint that blocks it. Along the approach each
//! branch keeps its seat's pitch, or the nearest one its arcs allow.

use std::f64::consts::{PI, TAU};

use crate::algo::ik::rrpr::{Branch, LimitHit, RrprGeometry, Unreachable};
use crate::error::Result;
use crate::lie::{dot, norm, Vec3};
use crate::model::Model;

use super::posture::{limits_failure, Follow, Posture, Seat};
use super::reasons::{AxisCause, Failure};
use super::refine::angle;

/// The posture of `branch` at `point` (base frame) with front-plane pitch `phi`, next to
/// `prev`; where the limits forbid that pitch here, the nearest allowed one.
pub(super) fn follow(
    g: &RrprGeometry,
    branch: Branch,
    phi: f64,
    point: Vec3,
    prev: &[f64],
) -> Result<Follow> {
    let near: [f64; 4] = std::array::from_fn(|i| prev[i]);
    let k = branch_index(branch);
    let sol = g.solve_with_pitch(point, phi, Some(&near))?.solutions[k];
    let Some(hit) = sol.blocked else {
        return Ok(Follow::At(sol.q.to_vec()));
    };
    // The seat's pitch is out of bounds here: the nearest allowed one.
    let arcs = &g.family(point, Some(&near))?.branches[k].pitch_intervals;
    if arcs.is_empty() {
        return Ok(Follow::Blocked { joint: hit.joint });
    }
    let phi = nearest_on_arcs(arcs, phi);
    let sol = g.solve_with_pitch(point, phi, Some(&near))?.solutions[k];
    Ok(match sol.blocked {
        Some(hit) => Follow::Blocked { joint: hit.joint },
        None => Follow::At(sol.q.to_vec()),
    })
}

fn branch_index(b: Branch) -> usize {
    match b {
        Branch::Front => 0,
        Branch::Back => 1,
    }
}

fn hit_failure(model: &Model, hit: LimitHit) -> Failure {
    limits_failure(model, hit.joint, hit.value)
}

/// The point of the closed arcs [from, to] (angles, to ≥ from) nearest φ on the circle.
fn nearest_on_arcs(arcs: &[[f64; 2]], phi: f64) -> f64 {
    let circle = |a: f64| ((a + PI).rem_euclid(TAU) - PI).abs();
    let mut best = (f64::INFINITY, phi);
    for &[from, to] in arcs {
        if from + (phi - from).rem_euclid(TAU) <= to {
            return phi;
        }
        for end in [from, to] {
            let d = circle(phi - end);
            if d < best.0 {
                best = (d, end);
            }
        }
    }
    best.1
}

/// The postures at p (base frame) with the tool axis nearest −d, one per branch.
pub(super) fn seat(model: &Model, g: &RrprGeometry, p: Vec3, d: Vec3) -> Result<Seat> {
    // On the base axis the yaw is free: turn the plane onto the bolt.
    let on_axis = p[0].hypot(p[1]) <= 1e-12 * (1.0 + norm(p));
    let yaw_hint = if d[0].hypot(d[1]) > 1e-12 {
        d[1].atan2(d[0])
    } else {
        0.0
    };
    let near = [yaw_hint, 0.0, 0.0, 0.0];
    let family = g.family(p, on_axis.then_some(&near))?;
    match family.reason {
        Some(Unreachable::BeyondOuterReach { distance, reach }) => {
            return Ok(Seat::Unreachable(Failure::Reach {
                distance,
                reach,
                inner: false,
            }))
        }
        Some(Unreachable::InsideInnerReach { distance, reach }) => {
            return Ok(Seat::Unreachable(Failure::Reach {
                distance,
                reach,
                inner: true,
            }))
        }
        _ => {}
    }
    let yaw = family.branches[0].yaw;
    let e_r = [yaw.cos(), yaw.sin(), 0.0];
    let (along, up) = (dot(d, e_r), d[2]);
    // −axis perpendicular to the plane: every pitch is 90° off; keep the first arc's middle.
    let flat = along.hypot(up) <= 1e-12;
    let best = if flat { f64::NAN } else { up.atan2(along) };
    let plane_gap = if flat {
        PI / 2.0
    } else {
        angle(d, unit(e_r, best))
    };
    let hint = [yaw, f64::NAN, f64::NAN, f64::NAN];
    let mut postures = Vec::with_capacity(2);
    for b in &family.branches {
        let arcs = &b.pitch_intervals;
        let phi = match (arcs.first(), flat) {
            (Some(&[from, to]), true) => 0.5 * (from + to),
            (Some(_), false) => nearest_on_arcs(arcs, best),
            (None, _) if flat => 0.0,
            (None, _) => best,
        };
        let sol = g.solve_with_pitch(p, phi, Some(&hint))?.solutions[branch_index(b.branch)];
        let tool_dir = unit(e_r, phi);
        let misalignment = angle(tool_dir, d);
        let axis_cause = if misalignment > plane_gap + 1e-9 {
            AxisCause::Limits
        } else {
            AxisCause::VerticalPlane
        };
        postures.push(Posture {
            q: sol.q.to_vec(),
            label: b.branch.name().to_string(),
            tool_dir,
            misalignment,
            axis_cause,
            limits: sol.blocked.map(|h| hit_failure(model, h)),
            pitch: Some((b.branch, phi)),
            wrist: None,
        });
    }
    Ok(Seat::Postures(postures))
}

/// cos φ e_r + sin φ e_z.
fn unit(e_r: Vec3, phi: f64) -> Vec3 {
    let (s, c) = phi.sin_cos();
    [c * e_r[0], c * e_r[1], s]
}
