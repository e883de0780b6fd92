//! Numeric inverse kinematics for any chain: damped least squares (Levenberg–Marquardt)
//! with the joint limits kept inside the iteration, and seeded random restarts.
//!
//! Each step solves (JᵀJ + μI) Δq = Jᵀr (or Δq = Jᵀ(JJᵀ + μI)⁻¹ r when the task has
//! fewer rows than the arm has joints: the same step, on the smaller matrix), with r the
//! task residual and J its Jacobian in base axes, and moves to the projection of q + Δq
//! onto the limits. A step that does not lower ½‖r‖² is refused and μ grows; an
//! accepted one shrinks μ, so the method is Gauss–Newton near a solution.
//!
//! Limits: a prismatic or helical value is clamped, never wrapped; a revolute value
//! that leaves its range is first shifted by a whole turn (the same physical angle) if
//! that lands inside, else clamped. A joint resting on a limit that the step would push
//! further is left out of that step, so the others can still move.

mod starts;
mod step;

use std::fmt;

use rayon::prelude::*;

use super::common::{check_target_pose, unit_vector};
use crate::algo::rng::{random_configuration, SplitMix64};
use crate::error::{check_finite, Error, Result};
use crate::lie::{Se3, Vec3};
use crate::model::Model;
use starts::default_start;
use step::{attempt, canonical, same_solution, Attempt, Workspace};

/// What the tool must reach.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum Target {
    /// A full pose base_T_tool.
    Pose(Se3),
    /// A tool position; the orientation is free.
    Position(Vec3),
    /// A tool position and the direction of the tool axis (5-D: the roll about the axis
    /// is free), e.g. the nut's axis.
    Axis { point: Vec3, axis: Vec3 },
}

impl Target {
    fn check(&self) -> Result<Target> {
        match *self {
            Target::Pose(t) => {
                check_target_pose(&t)?;
                Ok(*self)
            }
            Target::Position(p) => {
                check_finite("target", &p)?;
                Ok(*self)
            }
            Target::Axis { point, axis } => {
                check_finite("target", &point)?;
                Ok(Target::Axis {
                    point,
                    axis: unit_vector("axis", axis)?,
                })
            }
        }
    }

    fn rows(&self) -> usize {
        match self {
            Target::Pose(_) | Target::Axis { .. } => 6,
            Target::Position(_) => 3,
        }
    }

    /// The degrees of freedom the task fixes: 6 (pose), 5 (axis: the roll is free), 3.
    pub fn dimension(&self) -> usize {
        match self {
            Target::Pose(_) => 6,
            Target::Axis { .. } => 5,
            Target::Position(_) => 3,
        }
    }

    /// "pose", "position" or "axis".
    pub fn name(&self) -> &'static str {
        match self {
            Target::Pose(_) => "pose",
            Target::Position(_) => "position",
            Target::Axis { .. } => "axis",
        }
    }
}

/// Settings of the numeric solver.
#[derive(Clone, Debug, PartialEq)]
pub struct IkOptions {
    /// Converged means the tool is within this distance of the target (m)...
    pub position_tolerance: f64,
    /// ...and its orientation (pose) or axis (axis task) within this angle (rad).
    pub orientation_tolerance: f64,
    /// Levenberg–Marquardt trials per attempt (accepted and refused steps both count).
    pub max_iterations: usize,
    /// Random restarts after the first attempt.
    pub restarts: usize,
    /// Seed of the restarts' random starting points.
    pub seed: u64,
    /// The tool axis of the axis task, in the tool frame.
    pub tool_axis: Vec3,
    /// Spend every restart and collect all distinct solutions, instead of stopping at
    /// the first.
    pub all_solutions: bool,
}

/// Many short attempts beat a few long ones: an attempt that has not converged in 30
/// trials is usually sliding into a local minimum under the limits, and a fresh start
/// is cheaper than waiting it out (on the Panda, 30 × 61 halves the median time and the
/// p95 of 100 × 21, with every one of 1,000 random reachable poses still solved).
impl Default for IkOptions {
    fn default() -> Self {
        IkOptions {
            position_tolerance: 1e-9,
            orientation_tolerance: 1e-9,
            max_iterations: 30,
            restarts: 60,
            seed: 0,
            tool_axis: [1.0, 0.0, 0.0],
            all_solutions: false,
        }
    }
}

/// Why an attempt ended.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Stop {
    /// FK of q meets both tolerances.
    Converged,
    /// The attempt used its `max_iterations`.
    IterationLimit,
    /// No step lowers the error any more: a least-squares minimum above the
    /// tolerances (unreachable target, or a local minimum under the limits).
    Stalled,
}

impl Stop {
    /// "converged", "iteration limit" or "stalled".
    pub fn name(self) -> &'static str {
        match self {
            Stop::Converged => "converged",
            Stop::IterationLimit => "iteration limit",
            Stop::Stalled => "stalled",
        }
    }
}

impl fmt::Display for Stop {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.write_str(self.name())
    }
}

/// A solve's outcome; `converged` is true only if FK of `q` meets the tolerances.
#[derive(Clone, Debug, PartialEq)]
pub struct IkResult {
    pub q: Vec<f64>,
    pub converged: bool,
    /// ‖p(q) − p*‖ in m.
    pub position_error: f64,
    /// Angle in rad between the reached and the target orientation (pose) or tool axis
    /// (axis task); 0 for the position task.
    pub orientation_error: f64,
    /// Trials over all attempts.
    pub iterations: usize,
    /// Restarts used (attempts − 1).
    pub restarts: usize,
    /// Why the attempt that gave `q` ended.
    pub stop: Stop,
    /// Every distinct converged solution found (the first is `q`).
    pub solutions: Vec<Vec<f64>>,
    /// The task that was solved: "pose", "position" or "axis".
    pub task: &'static str,
    /// How many degrees of freedom the arm keeps free at a solution (dof − the task's
    /// dimension, at least 0): above 0 the solutions form a continuous family.
    pub free_dof: usize,
    /// The tolerances the result was judged by (m, rad).
    pub tolerances: (f64, f64),
}

impl IkResult {
    /// What `solutions` are: a few distinct ones, or samples of a continuous family.
    pub fn solutions_summary(&self) -> String {
        let n = self.solutions.len();
        let attempts = self.restarts + 1;
        let plural =
            |k: usize, one: &str, many: &str| format!("{k} {}", if k == 1 { one } else { many });
        if self.free_dof == 0 {
            return format!(
                "{} found over {}",
                plural(n, "distinct solution", "distinct solutions"),
                plural(attempts, "start", "starts")
            );
        }
        format!(
            "the solutions form a continuous family ({} free: the {} task fixes fewer degrees \
             of freedom than the arm has); {} sampled, one per start that converged to a \
             new point, over {} (a deterministic first one, then seeded random ones within \
             the limits)",
            plural(self.free_dof, "degree of freedom", "degrees of freedom"),
            self.task,
            plural(n, "solution", "solutions"),
            plural(attempts, "start", "starts")
        )
    }
}

/// Why the solver stopped, with the errors against the tolerances; a position task
/// has no orientation error to speak of.
impl fmt::Display for IkResult {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        let (tp, to) = self.tolerances;
        let attempts = format!("{} iterations, {} restarts", self.iterations, self.restarts);
        let angle = self.task != "position";
        let (pe, oe) = (self.position_error, self.orientation_error);
        if self.stop == Stop::Converged {
            write!(f, "converged: position error {pe:.3e} m ≤ {tp:.1e} m")?;
            if angle {
                write!(f, ", orientation error {oe:.3e} rad ≤ {to:.1e} rad")?;
            }
            return write!(f, " ({attempts})");
        }
        write!(
            f,
            "not converged ({}): best position error {pe:.3e} m",
            self.stop
        )?;
        if angle {
            write!(
                f,
                ", orientation error {oe:.3e} rad, tolerances {tp:.1e} m and {to:.1e} rad"
            )?;
        } else {
            write!(f, ", tolerance {tp:.1e} m")?;
        }
        write!(
            f,
            " ({attempts}); the target may be out of reach or blocked by joint limits"
        )
    }
}

/// Numeric IK from `q0` (default: `default_start`), then from seeded random
/// starts until a solution is found (or, with `all_solutions`, until the restarts run
/// out). The answer is always within the limits; it is `converged` only if its FK meets
/// both tolerances.
///
/// ```
/// use nutarm_core::build::{nut_arm, NutArmParams};
/// let arm = nut_arm(&NutArmParams::default())?;
/// use nutarm_core::algo::ik::{solve, IkOptions, Target};
/// let goal = nutarm_core::algo::fk(&arm, &[0.3, 0.2, 0.4, -0.5])?;
/// let r = solve(&arm, &Target::Pose(goal), None, &IkOptions::default())?;
/// assert!(r.converged && r.position_error <= 1e-9);
/// assert!(r.to_string().starts_with("converged"));
/// # Ok::<(), nutarm_core::Error>(())
/// ```
pub fn solve(
    model: &Model,
    target: &Target,
    q0: Option<&[f64]>,
    opts: &IkOptions,
) -> Result<IkResult> {
    let target = target.check()?;
    let opts = IkOptions {
        tool_axis: crate::model::unit_tool_axis(opts.tool_axis)?,
        ..opts.clone()
    };
    for (what, v) in [
        ("position_tolerance", opts.position_tolerance),
        ("orientation_tolerance", opts.orientation_tolerance),
    ] {
        if !(v.is_finite() && v > 0.0) {
            return Err(Error::InvalidValue {
                name: what.into(),
                value: v,
                expected: "a positive number".into(),
            });
        }
    }
    let n = model.dof();
    let mut start = vec![0.0; n];
    match q0 {
        Some(q0) => {
            model.check_q(q0)?;
            start.copy_from_slice(q0);
        }
        None => default_start(model, &mut start),
    }
    let mut ws = Workspace::new(n);
    let mut rng = SplitMix64::new(opts.seed);
    let mut solutions: Vec<Vec<f64>> = Vec::new();
    let mut best: Option<Attempt> = None;
    let mut iterations = 0;
    let mut restarts = 0;
    for k in 0..=opts.restarts {
        if k > 0 {
            random_configuration(model, &mut rng, &mut start);
            restarts = k;
        }
        let a = canonical(
            model,
            &target,
            &opts,
            attempt(model, &target, &opts, &start, &mut ws),
        );
        iterations += a.iterations;
        if a.stop == Stop::Converged && !solutions.iter().any(|s| same_solution(model, s, &a.q)) {
            solutions.push(a.q.clone());
        }
        let better = match &best {
            None => true,
            Some(b) => {
                (b.stop != Stop::Converged)
                    && (a.stop == Stop::Converged
                        || a.errors.0 + a.errors.1 < b.errors.0 + b.errors.1)
            }
        };
        if better {
            best = Some(a);
        }
        if !solutions.is_empty() && !opts.all_solutions {
            break;
        }
    }
    let best = best.ok_or_else(|| Error::InvalidValue {
        name: "attempts".into(),
        value: 0.0,
        expected: "at least one attempt".into(),
    })?;
    Ok(IkResult {
        converged: best.stop == Stop::Converged,
        q: best.q,
        position_error: best.errors.0,
        orientation_error: best.errors.1,
        iterations,
        restarts,
        stop: best.stop,
        solutions,
        task: target.name(),
        free_dof: n.saturating_sub(target.dimension()),
        tolerances: (opts.position_tolerance, opts.orientation_tolerance),
    })
}

/// Numeric IK for every target, in parallel; `q0` is one start for all rows or none.
/// Rows cost microseconds to milliseconds each, so they are spread over rayon in
/// small groups (not the row runner's long tasks, tuned for nanosecond rows).
pub fn solve_many(
    model: &Model,
    targets: &[Target],
    q0: Option<&[f64]>,
    opts: &IkOptions,
) -> Result<Vec<IkResult>> {
    targets
        .par_iter()
        .with_min_len(8)
        .map(|t| solve(model, t, q0, opts))
        .collect()
}
