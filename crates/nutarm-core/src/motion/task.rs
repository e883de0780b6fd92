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

/// A nut's seat as the task check leaves it: the approach line's postures (seat
/// first, standoff last), the socket's wrench and the task's answer.
#[derive(Clone, Debug, PartialEq)]
pub struct TaskSeat {
    pub line: Vec<Vec<f64>>,
    /// What the socket applies during the dwell (`task::nut_wrench`).
    pub wrench: [f64; 6],
    pub task: TaskResult,
}

impl TaskSeat {
    /// The posture the approach starts from.
    pub fn standoff(&self) -> &[f64] {
        self.line.last().expect("the line holds the seat")
    }
}

/// The seat of `nut`: `Err(PlanError::Failed(PlanFailure::Task))` with the task's failures
/// when the nut is infeasible. The task check uses the planner's collision options, so
/// both judge the same geometry.
pub fn task_seat(
    model: &Model,
    geometry: &RobotGeometry,
    scene: &Scene,
    nut: &Nut,
    options: &PlanOptions,
    task: &TaskOptions,
) -> PlanResult<TaskSeat> {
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
    Ok(TaskSeat {
        line,
        wrench: nut_wrench(&nut.clone().checked()?),
        task: found.result,
    })
}

/// Appends to `path`, which ends at the seat's standoff, the approach into the seat,
/// the dwell (the seat again) and the retract back out; their segments.
pub(crate) fn tighten(path: &mut Vec<Vec<f64>>, line: &[Vec<f64>]) -> [TaskSegment; 3] {
    let f = path.len() - 1;
    let k = line.len() - 1;
    // Approach: standoff (already the path's last) to seat.
    path.extend(line.iter().rev().skip(1).cloned());
    // Dwell: the seat again; retract: back out to the standoff.
    path.extend(line.iter().cloned());
    let segment = |name, start, stop| TaskSegment { name, start, stop };
    [
        segment("approach", f, f + k),
        segment("dwell", f + k, f + k + 1),
        segment("retract", f + k + 1, f + 2 * k + 1),
    ]
}

/// The motion that tightens `nut` from `start`. `Err(PlanError::Failed(PlanFailure::Task))`
/// with the task's failures when the nut is infeasible; the free motion's failures
/// otherwise (e.g. the standoff enclosed).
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
    let seat = task_seat(model, geometry, scene, nut, options, task)?;
    let free = plan_to(
        model,
        geometry,
        scene,
        start,
        seat.standoff(),
        options,
        false,
    )?;
    let mut path = free.path;
    let mut segments = vec![TaskSegment {
        name: "free",
        start: 0,
        stop: path.len() - 1,
    }];
    segments.extend(tighten(&mut path, &seat.line));
    Ok(TaskPlan {
        path,
        segments,
        iterations: free.iterations,
        nodes: free.nodes,
        bound: free.bound,
        wrench: seat.wrench,
        task: seat.task,
    })
}
