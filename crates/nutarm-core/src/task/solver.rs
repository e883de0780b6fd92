//! Which solver seats the tool for one model, and the dispatch to it: the one module of
//! the task that chooses how inverse kinematics is done.
//!
//! - The nut arm's family: its closed form (`closed_form`).
//! - The nut arm with a wrist: exact in closed form where the limits allow, else the
//!   nearest in-plane posture refined (`wrist_seat`).
//! - Any other chain: numeric IK from several seeds (`numeric`).
//!
//! The closed forms work in the base frame; targets are carried into it and the tool
//! axis back out, so the approach runs in the world frame.

use crate::algo::ik::rrpr::{RrprGeometry, WristGeometry};
use crate::error::Result;
use crate::lie::{Se3, Vec3};
use crate::model::Model;

use super::posture::{Follow, Posture, Seat};
use super::{closed_form, numeric, wrist_seat};

/// How the task finds postures for one model.
#[derive(Clone, Debug)]
pub(super) enum Solver {
    /// The closed form in the base frame, and world_T_base to carry targets into it.
    ClosedForm(RrprGeometry, Se3),
    /// The wrist arm's closed form, and world_T_base.
    Wrist(WristGeometry, Se3),
    Numeric {
        seeds: usize,
        seed: u64,
    },
}

impl Solver {
    /// The closed form for the nut arm's family (with or without its wrist) with its
    /// tool axis (+x of the tool frame), numeric IK otherwise.
    pub(super) fn for_model(model: &Model, tool_axis: Vec3, seeds: usize, seed: u64) -> Solver {
        let along_x = (tool_axis[0] - 1.0).abs() < 1e-12 && tool_axis[1] == 0.0;
        match RrprGeometry::from_model(&model.unmounted()) {
            Ok(g) if along_x && tool_axis[2] == 0.0 => Solver::ClosedForm(g, *model.base()),
            _ => match WristGeometry::from_model(&model.unmounted()) {
                Ok(g) if along_x && tool_axis[2] == 0.0 => Solver::Wrist(g, *model.base()),
                _ => Solver::Numeric { seeds, seed },
            },
        }
    }

    pub(super) fn seat(
        &self,
        model: &Model,
        point: Vec3,
        dir: Vec3,
        tool_axis: Vec3,
    ) -> Result<Seat> {
        match self {
            Solver::ClosedForm(g, base) => {
                let inv = base.inverse();
                let seat = closed_form::seat(model, g, inv.act_point(point), inv.act_vector(dir))?;
                Ok(to_world(seat, base))
            }
            Solver::Wrist(g, base) => {
                let inv = base.inverse();
                let (p, d) = (inv.act_point(point), inv.act_vector(dir));
                Ok(to_world(wrist_seat::seat(model, g, p, d, tool_axis)?, base))
            }
            Solver::Numeric { seeds, seed } => {
                numeric::seat(model, point, dir, tool_axis, *seeds, *seed)
            }
        }
    }

    /// The posture with the tool point at `point` and the tool axis nearest the one at
    /// the seat that this point allows, next to `prev`.
    pub(super) fn follow(
        &self,
        model: &Model,
        seat: &Posture,
        point: Vec3,
        prev: &[f64],
        tool_axis: Vec3,
    ) -> Result<Follow> {
        match (self, seat.pitch) {
            (Solver::ClosedForm(g, base), Some((branch, phi))) => {
                closed_form::follow(g, branch, phi, base.inverse().act_point(point), prev)
            }
            (Solver::Wrist(g, base), _) if seat.wrist.is_some() => {
                let inv = base.inverse();
                let (p, d) = (inv.act_point(point), inv.act_vector(seat.tool_dir));
                match wrist_seat::follow(g, seat, p, d, prev)? {
                    Some(q) => Ok(Follow::At(q)),
                    None => numeric::follow(model, seat, point, prev, tool_axis),
                }
            }
            _ => numeric::follow(model, seat, point, prev, tool_axis),
        }
    }
}

/// A closed form's seat with its postures' tool axes carried from the base frame back
/// into the world frame, where the approach runs.
fn to_world(seat: Seat, base: &Se3) -> Seat {
    match seat {
        Seat::Postures(mut p) => {
            p.iter_mut()
                .for_each(|p| p.tool_dir = base.act_vector(p.tool_dir));
            Seat::Postures(p)
        }
        unreachable => unreachable,
    }
}
