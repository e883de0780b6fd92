//! Collision-free motion in joint space: RRT-Connect on the scene's collision queries,
//! then shortcutting. Deterministic for a seed (one generator, fixed iteration order)
//! unless the time budget cuts a search short.
//!
//! Every edge of a returned path is free continuously, not only at its checks: it is
//! walked by conservative advancement on the chain's motion bound, keeping a clearance
//! of `resolution` / 4 (see `bound` and `edge`), and stays within the joint limits. A revolute joint whose range spans more than a turn takes the short
//! way to the goal where the limits allow: the goal is moved by whole turns to the
//! equivalent value nearest the start (the same posture), so the last waypoint may
//! differ from `goal` by multiples of 2π on such joints.

mod bound;
mod edge;
mod rrt_connect;
mod shortcut;
mod task;

pub use bound::MotionBound;
pub use edge::EdgeChecker;
pub(crate) use task::tighten;
pub use task::{plan_task, task_seat, TaskPlan, TaskSeat, TaskSegment};

use crate::algo::rng::SplitMix64;
use crate::collision::CollisionOptions;
use crate::error::Error;
use crate::geometry::RobotGeometry;
use crate::model::{JointKind, Model};
use crate::scene::Scene;
use std::f64::consts::TAU;
use std::time::Instant;

/// The point a fraction `s` along the straight joint-space edge a → b, into `out`; at
/// s ≥ 1, b itself (not a + (b − a) rounded). The edge walk checks these points and the
/// tree places its nodes at them, so a node is exactly a configuration the walk checked.
pub(crate) fn lerp_into(a: &[f64], b: &[f64], s: f64, out: &mut [f64]) {
    if s >= 1.0 {
        out.copy_from_slice(b);
        return;
    }
    for (o, (x, y)) in out.iter_mut().zip(a.iter().zip(b)) {
        *o = x + s * (y - x);
    }
}

/// `lerp_into`, as a new configuration.
pub(crate) fn lerp(a: &[f64], b: &[f64], s: f64) -> Vec<f64> {
    let mut out = vec![0.0; a.len()];
    lerp_into(a, b, s, &mut out);
    out
}

/// How to plan.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct PlanOptions {
    pub seed: u64,
    /// The edge checks' length scale (m): edges keep `resolution` from contact, less
    /// only next to a start or goal that is itself closer (see `EdgeChecker`).
    pub resolution: f64,
    /// The longest tree edge, in metres of the motion bound. Long steps pay because a
    /// blocked step keeps its free part (under_shelf from home, 20 goals, one host:
    /// median 3.1 ms at 1 m, 2.5 ms at 1.5 m, 2.9 ms at 2 m).
    pub step: f64,
    pub max_iterations: usize,
    /// Seconds; the search gives up after this even with iterations left.
    pub max_time: f64,
    /// The most shortcut attempts on the found path (fewer when they keep failing).
    pub shortcut_rounds: usize,
    pub collision: CollisionOptions,
    /// Every other sample of each tree moves one joint of one of its nodes instead of
    /// all of them (on by default: the nut arm leaves the pocket under the shelf by
    /// single-joint moves; a 7-joint arm among shelves and cages, MotionBenchMaker's
    /// Panda problems, is better off without: `docs/motionbench.md`).
    pub single_joint_samples: bool,
    /// Dynamic-domain sampling (Yershova, Jaillet, Siméon & LaValle 2005) with this
    /// radius, m of the motion bound: once a step from a node is blocked, samples
    /// farther than the radius from it (as their nearest node) are drawn again, so
    /// the trees stop spending iterations on directions into walls. `None`: off (the
    /// default). VAMP's setting, in its radians, is a radius of 4 (floored at 1).
    pub dynamic_domain: Option<f64>,
    /// A blocked tree step keeps its free part as a new node (on by default: in the
    /// nut arm's narrow passages the trees creep along the walls). Off, as VAMP and
    /// OMPL's RRT: a step is added whole or not at all, and is probed at a few points
    /// before it is walked, so most blocked steps cost a few checks; nodes then never
    /// sit next to a wall, where every later walk would take tiny steps.
    pub keep_blocked_part: bool,
}

impl PlanOptions {
    /// Settings in the spirit of VAMP's RRT-Connect defaults (range 1 rad, dynamic
    /// domain on, full-space samples only, steps added whole or not at all) in nutarm's units: a step of 1 m of the
    /// motion bound and a domain radius of 2 m. What `benchmarks/bench_mbm.py` plans
    /// MotionBenchMaker's problems with.
    pub fn vamp_like() -> Self {
        PlanOptions {
            step: 1.0,
            single_joint_samples: false,
            dynamic_domain: Some(2.0),
            keep_blocked_part: false,
            ..PlanOptions::default()
        }
    }
}

impl Default for PlanOptions {
    fn default() -> Self {
        PlanOptions {
            seed: 0,
            resolution: 0.002,
            step: 1.5,
            max_iterations: 20_000,
            max_time: 10.0,
            shortcut_rounds: 100,
            collision: CollisionOptions::default(),
            single_joint_samples: true,
            dynamic_domain: None,
            keep_blocked_part: true,
        }
    }
}

/// Why no plan was made.
#[derive(Clone, Debug, PartialEq, thiserror::Error)]
pub enum PlanFailure {
    /// The deepest contact, named as the task check names it (a `Failure::Collision`).
    #[error("the start is in collision: {0}")]
    StartInCollision(crate::task::Failure),
    #[error("the goal is in collision: {0}")]
    GoalInCollision(crate::task::Failure),
    #[error("the {which}'s q[{index}] = {value} is outside the limits [{lower}, {upper}] of joint '{joint}'")]
    OutsideLimits {
        which: &'static str,
        index: usize,
        joint: String,
        value: f64,
        lower: f64,
        upper: f64,
    },
    #[error("nut '{nut}' cannot be tightened here: {}", .failures.iter().map(|f| f.to_string()).collect::<Vec<_>>().join("; "))]
    Task {
        nut: String,
        failures: Vec<crate::task::Failure>,
    },
    #[error("no path found in {iterations} iterations ({nodes} tree nodes, {seconds:.3} s): the goal may be enclosed by obstacles")]
    Exhausted {
        iterations: usize,
        nodes: usize,
        seconds: f64,
    },
}

/// What planning ends in when it makes no plan: an input the core refuses (its
/// `Error`, the bottom layer's), or a plan that cannot be made (`PlanFailure`, which
/// the planner owns: it names task failures, a layer above `Error`).
#[derive(Clone, Debug, PartialEq, thiserror::Error)]
pub enum PlanError {
    #[error(transparent)]
    Input(#[from] Error),
    #[error("no motion plan: {0}")]
    Failed(PlanFailure),
}

impl From<PlanFailure> for PlanError {
    fn from(f: PlanFailure) -> PlanError {
        PlanError::Failed(f)
    }
}

/// A planner's result.
pub type PlanResult<T> = std::result::Result<T, PlanError>;

impl PlanFailure {
    /// A short code for the failure: start_collision, goal_collision, limits, task,
    /// exhausted.
    pub fn code(&self) -> &'static str {
        match self {
            PlanFailure::StartInCollision(_) => "start_collision",
            PlanFailure::GoalInCollision(_) => "goal_collision",
            PlanFailure::OutsideLimits { .. } => "limits",
            PlanFailure::Task { .. } => "task",
            PlanFailure::Exhausted { .. } => "exhausted",
        }
    }
}

/// The deepest contact at q (one the edge checker found), as the task check words a
/// collision: the robot's part, what it meets (an obstacle or its own part), the depth.
fn touching(
    model: &Model,
    geometry: &RobotGeometry,
    scene: &Scene,
    q: &[f64],
    options: CollisionOptions,
) -> crate::task::Failure {
    let found = crate::collision::deepest_contact(model, geometry, scene, q, options, |_| true);
    let (part, other, depth) = match found {
        Some(c) => {
            let other = match c.other {
                crate::collision::Other::Obstacle(k) => {
                    format!("'{}'", scene.obstacles()[k].name)
                }
                crate::collision::Other::Shape(k) => {
                    format!("its own {}", geometry.shapes()[k].name)
                }
            };
            let part = geometry.shapes()[c.shape].name.clone();
            (part, other, (-c.distance).max(0.0))
        }
        // The checker's sphere bounds may call a graze the exact query does not.
        None => ("the arm".into(), "the scene".into(), 0.0),
    };
    crate::task::Failure::Collision { part, other, depth }
}

/// A found path and what finding it took.
#[derive(Clone, Debug, PartialEq)]
pub struct Planned {
    /// Waypoints, start first; straight joint-space edges between them.
    pub path: Vec<Vec<f64>>,
    pub iterations: usize,
    pub nodes: usize,
    /// The motion bound's weights (m per rad or m per m), as used for the edges.
    pub bound: Vec<f64>,
    /// Seconds spent finding the path (from the checks of the ends to the trees'
    /// meeting) and shortening it, by the core's clock (benchmarks compare these with
    /// other planners' own timers).
    pub search_seconds: f64,
    pub shortcut_seconds: f64,
}

fn outside(model: &Model, which: &'static str, q: &[f64]) -> Option<PlanFailure> {
    match model.limit_violation(q)? {
        Error::OutOfLimits {
            index,
            joint,
            value,
            lower,
            upper,
        } => Some(PlanFailure::OutsideLimits {
            which,
            index,
            joint,
            value,
            lower,
            upper,
        }),
        _ => None,
    }
}

/// The goal moved by whole turns toward the start on revolute joints wider than a turn.
fn short_way(model: &Model, start: &[f64], goal: &[f64]) -> Vec<f64> {
    let mut out = goal.to_vec();
    for (i, j) in model.joints().iter().enumerate() {
        let [lo, hi] = j.limits;
        if j.kind != JointKind::Revolute || hi - lo <= TAU {
            continue;
        }
        let turns = ((start[i] - goal[i]) / TAU).round();
        // The nearest equivalent inside the limits: try the rounded turn, then its neighbours.
        let best = [turns, turns - 1.0, turns + 1.0]
            .into_iter()
            .map(|k| goal[i] + k * TAU)
            .filter(|&g| g >= lo && g <= hi)
            .min_by(|a, b| (a - start[i]).abs().total_cmp(&(b - start[i]).abs()));
        if let Some(g) = best {
            out[i] = g;
        }
    }
    out
}

/// A collision-free path from `start` to `goal`; `Err(PlanError::Failed)` says why not.
pub fn plan(
    model: &Model,
    geometry: &RobotGeometry,
    scene: &Scene,
    start: &[f64],
    goal: &[f64],
    options: &PlanOptions,
) -> PlanResult<Planned> {
    plan_to(model, geometry, scene, start, goal, options, true)
}

/// `plan`, the goal moved by whole turns toward the start only when `short_turns`
/// (a task's standoff must be reached as it is: its approach continues from there).
pub(crate) fn plan_to(
    model: &Model,
    geometry: &RobotGeometry,
    scene: &Scene,
    start: &[f64],
    goal: &[f64],
    options: &PlanOptions,
    short_turns: bool,
) -> PlanResult<Planned> {
    model.check_q(start)?;
    model.check_len("goal", goal.len())?;
    crate::error::check_finite("goal", goal)?;
    crate::error::check_finite("max_time", &[options.max_time])?;
    if options.step.is_nan() || options.step <= 0.0 {
        return Err(Error::InvalidValue {
            name: "step".into(),
            value: options.step,
            expected: "a positive length in metres".into(),
        }
        .into());
    }
    if let Some(r) = options.dynamic_domain.filter(|r| r.is_nan() || *r <= 0.0) {
        return Err(Error::InvalidValue {
            name: "dynamic_domain".into(),
            value: r,
            expected: "a positive radius in metres".into(),
        }
        .into());
    }
    let clock = Instant::now();
    let mut check = EdgeChecker::new(
        model,
        geometry,
        scene,
        options.collision,
        options.resolution,
    )?;
    let fail = |f: PlanFailure| Err(PlanError::Failed(f));
    if let Some(f) = outside(model, "start", start) {
        return fail(f);
    }
    if let Some(f) = outside(model, "goal", goal) {
        return fail(f);
    }
    let touching = |q: &[f64]| touching(model, geometry, scene, q, options.collision);
    if check.collides(start) {
        return fail(PlanFailure::StartInCollision(touching(start)));
    }
    if check.collides(goal) {
        return fail(PlanFailure::GoalInCollision(touching(goal)));
    }
    let goal = if short_turns {
        short_way(model, start, goal)
    } else {
        goal.to_vec()
    };
    check.note_end(start);
    check.note_end(&goal);
    let mut rng = SplitMix64::new(options.seed);
    let (path, iterations, nodes) = if check.edge_free(start, &goal) {
        (vec![start.to_vec(), goal], 0, 2)
    } else {
        let search = rrt_connect::rrt_connect(
            &check,
            start,
            &goal,
            rrt_connect::Sampling {
                step: options.step,
                single_joint: options.single_joint_samples,
                dynamic_domain: options.dynamic_domain,
                keep_blocked: options.keep_blocked_part,
            },
            options.max_iterations,
            &mut rng,
            || clock.elapsed().as_secs_f64() > options.max_time,
        );
        match search.path {
            Some(p) => (p, search.iterations, search.nodes),
            None => {
                return fail(PlanFailure::Exhausted {
                    iterations: search.iterations,
                    nodes: search.nodes,
                    seconds: clock.elapsed().as_secs_f64(),
                })
            }
        }
    };
    let search_seconds = clock.elapsed().as_secs_f64();
    let path = shortcut::shortcut(&check, path, options.shortcut_rounds, &mut rng);
    Ok(Planned {
        path,
        iterations,
        nodes,
        bound: check.bound.weights().to_vec(),
        search_seconds,
        shortcut_seconds: clock.elapsed().as_secs_f64() - search_seconds,
    })
}
