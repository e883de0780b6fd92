//! The job as one motion: from the start, for each tightening in turn, the free
//! transfer to the nut's standoff and the nut task's approach, dwell and retract
//! (`motion::task`'s pieces), then free to the park posture.
//!
//! Each nut's seat is found once however many passes tighten it, and each transfer
//! (from where to which seat) is planned once: passes repeat them. `transfer` is the
//! one free planner of a job, so the transfer matrix that orders a pass (`transfers`)
//! holds exactly the paths the job then takes.

use std::collections::HashMap;

use crate::geometry::RobotGeometry;
use crate::model::Model;
use crate::motion::{plan_to, task_seat, tighten, PlanOptions, PlanResult, Planned, TaskSeat};
use crate::scene::{Nut, Scene};
use crate::task::{TaskOptions, TaskResult};

/// One tightening of a job: which nut (an index into the job's nuts), in which pass,
/// at which fraction of the nut's torque and push.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Tightening {
    pub nut: usize,
    pub pass: usize,
    pub fraction: f64,
}

/// A named part of a job's path, waypoints `start..=stop`: "free", "approach", "dwell"
/// or "retract" of tightening `step` (the free motion to its nut), or the last "free"
/// motion to the park posture (`step` None).
#[derive(Clone, Debug, PartialEq)]
pub struct JobSegment {
    pub name: &'static str,
    pub start: usize,
    pub stop: usize,
    pub step: Option<usize>,
}

/// A job's path and segments, the dwell's wrench of each tightening, and each nut's
/// task answer.
#[derive(Clone, Debug, PartialEq)]
pub struct JobPlan {
    pub path: Vec<Vec<f64>>,
    pub segments: Vec<JobSegment>,
    /// Per tightening: its fraction of the nut's wrench (m, f), world frame at the
    /// tool point: the socket's torque and push scaled together.
    pub wrenches: Vec<[f64; 6]>,
    pub tasks: Vec<TaskResult>,
    pub iterations: usize,
    pub nodes: usize,
    pub bound: Vec<f64>,
}

/// The free motion of a job from `from` to `to` (a seat's standoff, reached as it is,
/// or the park posture).
pub fn transfer(
    model: &Model,
    geometry: &RobotGeometry,
    scene: &Scene,
    from: &[f64],
    to: &[f64],
    options: &PlanOptions,
) -> PlanResult<Planned> {
    plan_to(model, geometry, scene, from, to, options, false)
}

/// A path: waypoints, start first.
pub type Path = Vec<Vec<f64>>;

/// What a job is planned in: the arm, its collision geometry, the scene, the job's nuts
/// (a step's `nut` indexes them), and how to plan and to check each nut.
#[derive(Clone, Copy, Debug)]
pub struct JobWorld<'a> {
    pub model: &'a Model,
    pub geometry: &'a RobotGeometry,
    pub scene: &'a Scene,
    pub nuts: &'a [Nut],
    pub options: &'a PlanOptions,
    pub task: &'a TaskOptions,
}

impl JobWorld<'_> {
    /// Checks that `start` and `park` are postures of the arm.
    fn check_ends(&self, start: &[f64], park: &[f64]) -> PlanResult<()> {
        self.model.check_q(start)?;
        Ok(self.model.check_q(park)?)
    }

    /// Every nut's seat; the first infeasible nut's task failure otherwise.
    fn seats(&self) -> PlanResult<Vec<TaskSeat>> {
        let (m, g, s) = (self.model, self.geometry, self.scene);
        self.nuts
            .iter()
            .map(|n| task_seat(m, g, s, n, self.options, self.task))
            .collect()
    }

    /// The free path from `from` to `to`.
    fn transfer(&self, from: &[f64], to: &[f64]) -> PlanResult<Planned> {
        transfer(
            self.model,
            self.geometry,
            self.scene,
            from,
            to,
            self.options,
        )
    }
}

/// The free paths of a job between its ends and its seats: `out[i][j]` from place i
/// (0: `start`, 1 + k: nut k's standoff) to place j (k: nut k's standoff, n: `park`);
/// None from a seat to itself.
pub fn transfers(
    world: &JobWorld<'_>,
    start: &[f64],
    park: &[f64],
) -> PlanResult<Vec<Vec<Option<Path>>>> {
    world.check_ends(start, park)?;
    let seats = world.seats()?;
    let n = seats.len();
    let from = |i: usize| {
        if i == 0 {
            start
        } else {
            seats[i - 1].standoff()
        }
    };
    let to = |j: usize| if j == n { park } else { seats[j].standoff() };
    (0..=n)
        .map(|i| {
            (0..=n)
                .map(|j| {
                    if i >= 1 && j == i - 1 {
                        return Ok(None);
                    }
                    Ok(Some(world.transfer(from(i), to(j))?.path))
                })
                .collect()
        })
        .collect()
}

/// The job's motion: `steps` in order from `start`, then to `park`. Fails with the
/// first infeasible nut's task failure, or a transfer's planning failure.
pub fn plan_job(
    world: &JobWorld<'_>,
    steps: &[Tightening],
    start: &[f64],
    park: &[f64],
) -> PlanResult<JobPlan> {
    world.check_ends(start, park)?;
    let nuts = world.nuts;
    for (i, s) in steps.iter().enumerate() {
        crate::error::check_finite(&format!("step {i}'s fraction"), &[s.fraction])?;
        if s.nut >= nuts.len() {
            return Err(crate::error::Error::InvalidValue {
                name: format!("step {i}'s nut"),
                value: s.nut as f64,
                expected: format!("an index below the job's {} nuts", nuts.len()),
            }
            .into());
        }
    }
    let seats = world.seats()?;
    // (from seat, to seat): None is the start as a from, the park as a to.
    let mut planned: HashMap<(Option<usize>, Option<usize>), Path> = HashMap::new();
    let (mut iterations, mut nodes, mut bound) = (0, 0, Vec::new());
    let mut go = |a: Option<usize>, b: Option<usize>| -> PlanResult<Path> {
        if let Some(p) = planned.get(&(a, b)) {
            return Ok(p.clone());
        }
        let from = a.map_or(start, |k| seats[k].standoff());
        let to = b.map_or(park, |k| seats[k].standoff());
        let p = world.transfer(from, to)?;
        iterations += p.iterations;
        nodes += p.nodes;
        bound = p.bound;
        planned.insert((a, b), p.path.clone());
        Ok(p.path)
    };
    let mut path = vec![start.to_vec()];
    let mut segments = Vec::with_capacity(4 * steps.len() + 1);
    let mut at = None;
    let mut free = |path: &mut Vec<Vec<f64>>, to: Option<usize>, step| -> PlanResult<JobSegment> {
        let first = path.len() - 1;
        path.extend(go(at, to)?.into_iter().skip(1));
        at = to;
        Ok(JobSegment {
            name: "free",
            start: first,
            stop: path.len() - 1,
            step,
        })
    };
    for (i, s) in steps.iter().enumerate() {
        segments.push(free(&mut path, Some(s.nut), Some(i))?);
        for t in tighten(&mut path, &seats[s.nut].line) {
            segments.push(JobSegment {
                name: t.name,
                start: t.start,
                stop: t.stop,
                step: Some(i),
            });
        }
    }
    segments.push(free(&mut path, None, None)?);
    let wrenches = steps
        .iter()
        .map(|s| seats[s.nut].wrench.map(|w| s.fraction * w))
        .collect();
    Ok(JobPlan {
        path,
        segments,
        wrenches,
        tasks: seats.into_iter().map(|s| s.task).collect(),
        iterations,
        nodes,
        bound,
    })
}
