//! A nut task as one motion: free motion from the start to the standoff posture, the
//! straight approach along the bolt into the seat, a dwell while tightening, and the
//! retract back out along the bolt.
//!
//! The Cartesian segments are the task check's own approach postures (tracked by IK,
//! every posture within the limits and checked free, the seated socket excused within
//! `seat` of its tip): the planner does not re-derive them, so a plan exists exactly
//! when the task check calls the nut feasible and a free path reaches its standoff.

use super::{plan_to, PlanFailure, PlanOptions, PlanResult};
use crate::geometry::RobotGeometry;
use crate::model::Model;
use crate::scene::{Nut, Scene};
use crate::task::{approach_postures, nut_wrench, TaskOptions, TaskResult};

/// A named part of a task plan: waypoints `start..=stop` of its path.
#[derive(Clone, Debug, PartialEq)]
pub struct TaskSegment {
    /// "free", "approach", "dwell" or "retract".
    pub name: &'static str,
    pub start: usize,
    pub stop: usize,
}

/// The path of a nut task, its segments and the task's answer.
#[derive(Clone, Debug, PartialEq)]
pub struct TaskPlan {
    /// Waypoints, start first. Free-motion waypoints are joined by straight joint-space
    /// edges; approach and retract waypoints are postures on the bolt's line; the dwell
    /// is the seated posture twice.
    pub path: Vec<Vec<f64>>,
    pub segments: Vec<TaskSegment>,
    pub iterations: usize,
    pub nodes: usize,
    /// The motion bound's weights (see `Planned::bound`).
    pub bound: Vec<f64>,
    /// What the socket applies during the dwell: (m, f) in the world frame at the tool
    /// point (`task::nut_wrench`).
    pub wrench: [f64; 6],
    pub task: TaskResult,
}

/// The motion that tightens `nut` from `start`. `Err(PlanError::Failed(PlanFailure::Task))`
/// with the task's failures when the nut is infeasible; the free motion's failures
/// otherwise (e.g. the standoff enclosed). The task check uses the planner's collision
/// options, so both judge the same geometry.
pub fn plan_task(
    model: &Model,
    geometry: &RobotGeometry,
    scene: &Scene,
    nut: &Nut,
    start: &[f64],
    options: &PlanOptions,
    task: &TaskOptions,
) -> PlanResult<TaskPlan> {
    model.check_q(start)?;
    let task = TaskOptions {
        collision: options.collision,
        ..task.clone()
    };
    let found = approach_postures(model, geometry, scene, nut, &task)?;
    let Some(line) = found.postures else {
        return Err(PlanFailure::Task {
            nut: found.result.nut.clone(),
            failures: found.result.failures(),
        }
        .into());
    };
    // line: seat first, standoff last.
    let standoff = line.last().expect("the line holds the seat");
    let free = plan_to(model, geometry, scene, start, standoff, options, false)?;
    let mut path = free.path;
    let f = path.len() - 1;
    let k = line.len() - 1;
    // Approach: standoff (already the free path's last) to seat.
    path.extend(line.iter().rev().skip(1).cloned());
    // Dwell: the seat again; retract: back out to the standoff.
    path.extend(line.iter().cloned());
    let segments = vec![
        TaskSegment {
            name: "free",
            start: 0,
            stop: f,
        },
        TaskSegment {
            name: "approach",
            start: f,
            stop: f + k,
        },
        TaskSegment {
            name: "dwell",
            start: f + k,
            stop: f + k + 1,
        },
        TaskSegment {
            name: "retract",
            start: f + k + 1,
            stop: f + 2 * k + 1,
        },
    ];
    Ok(TaskPlan {
        path,
        segments,
        iterations: free.iterations,
        nodes: free.nodes,
        bound: free.bound,
        wrench: nut_wrench(&nut.clone().checked()?),
        task: found.result,
    })
}
