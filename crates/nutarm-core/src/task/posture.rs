//! A seated posture and what a solver answers at the seat and along the approach: the
//! types the task's solvers share (`closed_form`, `numeric`, `wrist_seat`, dispatched by
//! `solver`), and the two helpers they all use (placing the tool point by position IK,
//! naming a joint on its limit).

use crate::algo::ik::rrpr::Branch;
use crate::algo::ik::{self, IkOptions, Target};
use crate::error::Result;
use crate::lie::Vec3;
use crate::model::{JointKind, Model};

use super::reasons::{AxisCause, Failure};
use super::refine::POSITION_TOLERANCE;

/// A seated posture before the checks.
#[derive(Clone, Debug)]
pub(super) struct Posture {
    pub q: Vec<f64>,
    /// "front" / "back" for the closed form, "ik k" for the numeric search.
    pub label: String,
    /// The tool axis at the seat, base frame: the approach keeps it.
    pub tool_dir: Vec3,
    pub misalignment: f64,
    /// Why the misalignment is what it is, were it over the tolerance.
    pub axis_cause: AxisCause,
    /// Set when q is outside the joint limits.
    pub limits: Option<Failure>,
    /// Closed form: the branch and the front-plane pitch kept along the approach.
    pub(super) pitch: Option<(Branch, f64)>,
    /// The wrist arm's exact closed form: its branch, followed along the approach.
    pub(super) wrist: Option<Branch>,
}

/// The postures at the seat, or why there are none.
pub(super) enum Seat {
    Postures(Vec<Posture>),
    Unreachable(Failure),
}

/// One step along the approach.
pub(super) enum Follow {
    At(Vec<f64>),
    Blocked { joint: usize },
    Lost,
}

/// Numeric IK of the position alone from one start: quick, local, exact.
pub(super) fn placing_options() -> IkOptions {
    IkOptions {
        position_tolerance: POSITION_TOLERANCE,
        restarts: 0,
        ..IkOptions::default()
    }
}

/// The posture next to `q` with the tool point at `point`, if position IK finds one.
pub(super) fn place(model: &Model, point: Vec3, q: &[f64]) -> Result<Option<Vec<f64>>> {
    let r = ik::solve(model, &Target::Position(point), Some(q), &placing_options())?;
    Ok(r.converged.then_some(r.q))
}

pub(super) fn limits_failure(model: &Model, joint: usize, value: f64) -> Failure {
    let j = &model.joints()[joint];
    Failure::Limits {
        joint: j.name.clone(),
        value,
        lower: j.limits[0],
        upper: j.limits[1],
        prismatic: j.kind == JointKind::Prismatic,
    }
}
