//! The nut task: can this arm tighten this nut, here, and how?
//!
//! For a nut (a point on a bolt axis, the axis pointing out of the surface toward the
//! tool, a torque, a push, a tolerance, an approach length) and a scene, every posture
//! that seats the socket is a candidate (`solver`), checked for: reach, alignment of
//! the tool axis with −axis within the tolerance, joint limits, collision at the seat,
//! a collision-free approach along the bolt (`approach`), and the joint efforts that
//! hold the tightening wrench and gravity (`wrench`), all in one evaluation
//! (`evaluate`) that the full check, the recorded approach (`trace`) and the sweeps'
//! verdict alone (`verdict`) share. Candidates are ranked (`ranking`); the best one
//! answers, with its failures as reasons (`reasons`).

mod approach;
mod closed_form;
mod context;
mod evaluate;
mod numeric;
mod posture;
mod ranking;
mod reasons;
mod refine;
mod seat;
mod solver;
mod stiffness;
mod trace;
mod verdict;
mod wrench;
mod wrist_seat;

pub use reasons::{ApproachBlock, AxisCause, Failure};
pub use refine::posture_gap;
pub use seat::{SeatHit, SeatPart, SeatProbe};
pub use stiffness::{stiffening, Deflection, StiffnessCheck};
pub use trace::{approach_postures, TaskApproach};
pub use verdict::feasibility_batch;
pub use wrench::nut_wrench;

use rayon::prelude::*;

use crate::collision::CollisionOptions;
use crate::error::Result;
use crate::geometry::RobotGeometry;
use crate::lie::Vec3;
use crate::model::Model;
use crate::scene::{Nut, Scene};

pub(crate) use context::Context;

/// Settings of the task check.
#[derive(Clone, Debug, PartialEq)]
pub struct TaskOptions {
    /// The direction, in the tool frame, along which the socket points into the work.
    /// The nut arm's is +x of its tool frame (the default); URDF arms usually +z.
    pub tool_axis: Vec3,
    /// Gravity, m/s².
    pub gravity: Vec3,
    /// The most any robot point moves between two checked postures of the approach, m.
    pub resolution: f64,
    pub collision: CollisionOptions,
    /// Random restarts of numeric IK per nut (chains without a closed form).
    pub seeds: usize,
    pub seed: u64,
    /// Use the nut arm family's closed form where the model has that shape.
    pub closed_form: bool,
    /// Require the tool's deflection under the nut's wrench within the socket's play
    /// (a `stiffness` failure; see `stiffness`). `None`, the default: not checked.
    pub stiffness: Option<StiffnessCheck>,
}

impl Default for TaskOptions {
    fn default() -> Self {
        TaskOptions {
            tool_axis: [1.0, 0.0, 0.0],
            gravity: [0.0, 0.0, -9.81],
            resolution: 1e-3,
            collision: CollisionOptions::default(),
            seeds: 8,
            seed: 0,
            closed_form: true,
            stiffness: None,
        }
    }
}

impl TaskOptions {
    /// The defaults with `model`'s tool axis (see `Model::tool_axis`).
    pub fn for_model(model: &Model) -> TaskOptions {
        TaskOptions {
            tool_axis: model.tool_axis(),
            ..TaskOptions::default()
        }
    }
}

/// One posture considered, and what the checks found.
#[derive(Clone, Debug, PartialEq)]
pub struct Candidate {
    /// "front" / "back" (closed form) or "ik k" (numeric).
    pub label: String,
    pub q: Vec<f64>,
    pub feasible: bool,
    /// The failed checks, in the order reach, axis, limits, collision, approach, effort,
    /// stiffness.
    pub failures: Vec<Failure>,
    /// Angle between the tool axis and −axis at the seat, rad.
    pub misalignment: f64,
    /// Smallest distance from the scene to the robot less its tip shapes (those that
    /// hold the tool point, which seat on the nut), over the seat and the approach, m.
    pub clearance: f64,
    /// τ = J_worldᵀ F + gravity_torques(q) per joint (N·m, N).
    pub efforts: Vec<f64>,
    /// Effort limit − |τ| per joint.
    pub margins: Vec<f64>,
    /// min_j margin_j / limit_j (1 when no joint has an effort limit).
    pub margin_ratio: f64,
    /// The joint of that smallest ratio (`None` when no joint has an effort limit).
    pub worst_joint: Option<usize>,
    /// The part of the wrench F outside the range of J_world, (m, f).
    pub unheld_wrench: [f64; 6],
    /// Approach postures checked for collision.
    pub approach_checks: usize,
    /// The tool's deflection under the nut's wrench, when the stiffness check is on.
    pub deflection: Option<Deflection>,
}

/// The answer for one nut: its candidates in rank order (see `ranking`), or why there
/// are none.
#[derive(Clone, Debug, PartialEq)]
pub struct TaskResult {
    pub nut: String,
    pub candidates: Vec<Candidate>,
    /// Set when no posture reaches the nut (then `candidates` is empty).
    pub unreachable: Option<Failure>,
}

impl TaskResult {
    /// The chosen posture: the first candidate.
    pub fn best(&self) -> Option<&Candidate> {
        self.candidates.first()
    }

    pub fn feasible(&self) -> bool {
        self.best().is_some_and(|c| c.feasible)
    }

    /// The failures of the best candidate (or the reach failure).
    pub fn failures(&self) -> Vec<Failure> {
        match (&self.unreachable, self.best()) {
            (Some(f), _) => vec![f.clone()],
            (None, Some(c)) => c.failures.clone(),
            (None, None) => Vec::new(),
        }
    }
}

/// Checks one nut: every seated posture, ranked.
pub fn check_task(
    model: &Model,
    geometry: &RobotGeometry,
    scene: &Scene,
    nut: &Nut,
    options: &TaskOptions,
) -> Result<TaskResult> {
    Context::new(model, geometry, scene, options)?.check(nut)
}

/// Checks many nuts, spread over cores.
pub fn check_tasks(
    model: &Model,
    geometry: &RobotGeometry,
    scene: &Scene,
    nuts: &[Nut],
    options: &TaskOptions,
) -> Result<Vec<TaskResult>> {
    let ctx = Context::new(model, geometry, scene, options)?;
    nuts.par_iter().map(|n| ctx.check(n)).collect()
}

/// `SeatProbe`'s verdict at one `q`, as a `Failure::Collision` (a viewer colours by it,
/// so that a seated socket is not drawn as a collision the check would not report).
pub fn seat_collision(
    model: &Model,
    geometry: &RobotGeometry,
    scene: &Scene,
    nut: &Nut,
    q: &[f64],
    options: &TaskOptions,
) -> Result<Option<Failure>> {
    let mut probe = SeatProbe::new(model, geometry, scene, nut, options)?;
    let hit = probe.hit(model, geometry, scene, q)?;
    Ok(hit.map(|h| probe.failure(model, geometry, scene, &h)))
}
