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

use crate::error::{check_finite, Error, Result};
use crate::lie::{cross, dot, log_so3, norm, Se3, Twist, Vec3};
use crate::model::{JointKind, Model};

use super::super::jacobian::space_columns;
use super::closed_form::LIMIT_SLACK;

use std::f64::consts::{PI, TAU};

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
}

/// Fails unless a target pose is finite and its rotation block is a rotation (within
/// 1e-6, looser than a model's placements: targets often come from rounded files).
pub(crate) fn check_target_pose(t: &Se3) -> Result<()> {
    check_finite("target", &t.trans)?;
    check_finite("target rotation", &t.rot.concat())?;
    let err = crate::lie::orthonormality_error(&t.rot);
    if err > 1e-6 || crate::lie::se3_rotation_det(t) <= 0.0 {
        return Err(Error::InvalidArgument(format!(
            "the target pose's rotation block is not a rotation (|RᵀR − I| = {err:.3e}, det = {:.6})",
            crate::lie::se3_rotation_det(t)
        )));
    }
    Ok(())
}

fn unit_vector(what: &str, v: Vec3) -> Result<Vec3> {
    check_finite(what, &v)?;
    let n = norm(v);
    if n < 1e-12 {
        return Err(Error::InvalidArgument(format!(
            "{what} = {v:?} has zero length; give a direction"
        )));
    }
    Ok([v[0] / n, v[1] / n, v[2] / n])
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
    pub fn name(self) -> &'static str {
        match self {
            Stop::Converged => "converged",
            Stop::IterationLimit => "iteration limit",
            Stop::Stalled => "stalled",
        }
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
}

/// SplitMix64: a small, seeded, reproducible generator for the restarts.
#[derive(Debug)]
struct SplitMix(u64);

impl SplitMix {
    fn next_f64(&mut self) -> f64 {
        self.0 = self.0.wrapping_add(0x9E37_79B9_7F4A_7C15);
        let mut z = self.0;
        z = (z ^ (z >> 30)).wrapping_mul(0xBF58_476D_1CE4_E5B9);
        z = (z ^ (z >> 27)).wrapping_mul(0x94D0_49BB_1331_11EB);
        z ^= z >> 31;
        (z >> 11) as f64 / (1u64 << 53) as f64
    }
}

/// The task's errors at a tool pose: (position error m, orientation error rad).
fn task_errors(target: &Target, tool_axis: Vec3, tool: &Se3) -> (f64, f64) {
    let dp = |p: Vec3| norm(crate::lie::vec_sub(p, tool.trans));
    match target {
        Target::Pose(t) => (dp(t.trans), norm(log_so3(&rot_t_mul(&tool.rot, &t.rot)))),
        Target::Position(p) => (dp(*p), 0.0),
        Target::Axis { point, axis } => {
            let a = tool.act_vector(tool_axis);
            (dp(*point), norm(cross(a, *axis)).atan2(dot(a, *axis)))
        }
    }
}

fn rot_t_mul(a: &crate::lie::Mat3, b: &crate::lie::Mat3) -> crate::lie::Mat3 {
    std::array::from_fn(|i| std::array::from_fn(|j| (0..3).map(|k| a[k][i] * b[k][j]).sum()))
}

/// Buffers of one solve, sized for the chain.
struct Workspace {
    cols: Vec<Twist>,
    /// The task Jacobian, `rows` × n, row-major.
    jac: Vec<f64>,
    residual: [f64; 6],
    normal: Vec<f64>,
    rhs: Vec<f64>,
    step: Vec<f64>,
    q_try: Vec<f64>,
}

impl Workspace {
    fn new(n: usize) -> Workspace {
        let k = n.max(6);
        Workspace {
            cols: vec![Twist::default(); n],
            jac: vec![0.0; 6 * n],
            residual: [0.0; 6],
            normal: vec![0.0; k * k],
            rhs: vec![0.0; k],
            step: vec![0.0; n],
            q_try: vec![0.0; n],
        }
    }
}

/// Fills the residual r = target − current and the task Jacobian at q; returns the tool
/// pose. Rows of the pose task: (ω, ṗ) with r = (log(R* Rᵀ), p* − p); of the axis task:
/// (ω × a, ṗ) with r = (a* − a, p* − p), a = R a_tool.
fn linearise(
    model: &Model,
    target: &Target,
    tool_axis: Vec3,
    q: &[f64],
    ws: &mut Workspace,
) -> Se3 {
    let n = model.dof();
    let tool = space_columns(model, q, &mut ws.cols);
    let p = tool.trans;
    let put = |jac: &mut [f64], row: usize, col: usize, v: Vec3| {
        for k in 0..3 {
            jac[(row + k) * n + col] = v[k];
        }
    };
    for (c, col) in ws.cols.iter().enumerate() {
        // The tool origin's velocity: v + ω × p.
        let pdot = crate::lie::vec_add(col.v, cross(col.w, p));
        match target {
            Target::Pose(_) => {
                put(&mut ws.jac, 0, c, col.w);
                put(&mut ws.jac, 3, c, pdot);
            }
            Target::Position(_) => put(&mut ws.jac, 0, c, pdot),
            Target::Axis { .. } => {
                put(&mut ws.jac, 0, c, cross(col.w, tool.act_vector(tool_axis)));
                put(&mut ws.jac, 3, c, pdot);
            }
        }
    }
    let (head, tail): (Vec3, Vec3) = match target {
        Target::Pose(t) => (
            log_so3(&rot_t_mul(&tool.rot, &t.rot)),
            crate::lie::vec_sub(t.trans, p),
        ),
        Target::Position(t) => (crate::lie::vec_sub(*t, p), [0.0; 3]),
        Target::Axis { point, axis } => (
            crate::lie::vec_sub(*axis, tool.act_vector(tool_axis)),
            crate::lie::vec_sub(*point, p),
        ),
    };
    // log(Rᵀ R*) is the rotation error in tool axes; the rows above are in base axes.
    let head = match target {
        Target::Pose(_) => tool.act_vector(head),
        _ => head,
    };
    ws.residual = [head[0], head[1], head[2], tail[0], tail[1], tail[2]];
    tool
}

fn half_square(r: &[f64]) -> f64 {
    0.5 * r.iter().map(|v| v * v).sum::<f64>()
}

/// Solves the k × k symmetric positive definite system a x = b in place (Cholesky);
/// false if a is not positive definite to working precision.
fn solve_spd(a: &mut [f64], b: &mut [f64], k: usize) -> bool {
    for j in 0..k {
        let mut d = a[j * k + j];
        for m in 0..j {
            d -= a[j * k + m] * a[j * k + m];
        }
        if d <= 0.0 || !d.is_finite() {
            return false;
        }
        let d = d.sqrt();
        a[j * k + j] = d;
        for i in j + 1..k {
            let mut s = a[i * k + j];
            for m in 0..j {
                s -= a[i * k + m] * a[j * k + m];
            }
            a[i * k + j] = s / d;
        }
    }
    for i in 0..k {
        let mut s = b[i];
        for m in 0..i {
            s -= a[i * k + m] * b[m];
        }
        b[i] = s / a[i * k + i];
    }
    for i in (0..k).rev() {
        let mut s = b[i];
        for m in i + 1..k {
            s -= a[m * k + i] * b[m];
        }
        b[i] = s / a[i * k + i];
    }
    true
}

/// The damped step for the columns in `free` (others stay put); false if the damped
/// system could not be solved.
fn damped_step(ws: &mut Workspace, rows: usize, n: usize, free: &[bool], mu: f64) -> bool {
    let (jac, r) = (&ws.jac, &ws.residual);
    let j = |row: usize, col: usize| if free[col] { jac[row * n + col] } else { 0.0 };
    ws.step.iter_mut().for_each(|s| *s = 0.0);
    if rows < n {
        // Δq = Jᵀ (JJᵀ + μI)⁻¹ r on the rows × rows matrix.
        let k = rows;
        for a in 0..k {
            for b in 0..k {
                let s: f64 = (0..n).map(|c| j(a, c) * j(b, c)).sum();
                ws.normal[a * k + b] = s + if a == b { mu } else { 0.0 };
            }
        }
        ws.rhs[..k].copy_from_slice(&r[..k]);
        if !solve_spd(&mut ws.normal, &mut ws.rhs, k) {
            return false;
        }
        for c in 0..n {
            ws.step[c] = (0..k).map(|a| j(a, c) * ws.rhs[a]).sum();
        }
    } else {
        // (JᵀJ + μI) Δq = Jᵀ r on the n × n matrix.
        let k = n;
        for a in 0..k {
            for b in 0..k {
                let s: f64 = (0..rows).map(|row| j(row, a) * j(row, b)).sum();
                ws.normal[a * k + b] = s + if a == b { mu } else { 0.0 };
            }
            ws.rhs[a] = (0..rows).map(|row| j(row, a) * r[row]).sum();
        }
        if !solve_spd(&mut ws.normal, &mut ws.rhs, k) {
            return false;
        }
        ws.step[..n].copy_from_slice(&ws.rhs[..n]);
    }
    true
}

/// q moved back inside joint i's limits: a revolute joint by whole turns if that lands
/// inside, every joint otherwise by clamping.
fn project(kind: JointKind, [lo, hi]: [f64; 2], v: f64) -> f64 {
    if v >= lo && v <= hi {
        return v;
    }
    if kind == JointKind::Revolute && lo.is_finite() {
        let w = v - TAU * ((v - lo) / TAU).floor();
        if w <= hi {
            return w;
        }
    }
    v.clamp(lo, hi)
}

/// The first attempt's start without a q0: each joint at 0 where its limits allow,
/// else at the middle of its limits (a joint clamped to its stop starts where its
/// steps are cut; the Panda's elbow stop near 0 is also almost the stretched,
/// singular arm), or at its one finite limit if the range is open on the other side.
fn default_start(model: &Model, out: &mut [f64]) {
    for (o, j) in out.iter_mut().zip(model.joints()) {
        let [lo, hi] = j.limits;
        *o = if (lo..=hi).contains(&0.0) {
            0.0
        } else if lo.is_finite() && hi.is_finite() {
            0.5 * (lo + hi)
        } else {
            0.0_f64.clamp(lo, hi)
        };
    }
}

/// A starting point inside the limits (unbounded revolute joints in [−π, π), unbounded
/// prismatic and helical ones within 1 of a finite limit or of 0).
fn random_start(model: &Model, rng: &mut SplitMix, out: &mut [f64]) {
    for (o, j) in out.iter_mut().zip(model.joints()) {
        let [lo, hi] = j.limits;
        let span = if j.kind == JointKind::Revolute {
            PI
        } else {
            1.0
        };
        let (a, b) = match (lo.is_finite(), hi.is_finite()) {
            (true, true) => (lo, hi),
            (true, false) => (lo, lo + 2.0 * span),
            (false, true) => (hi - 2.0 * span, hi),
            (false, false) => (-span, span),
        };
        *o = a + (b - a) * rng.next_f64();
    }
}

/// One attempt's outcome.
struct Attempt {
    q: Vec<f64>,
    errors: (f64, f64),
    iterations: usize,
    stop: Stop,
}

/// Below this the damping is treated as 0 (pure Gauss–Newton) ...
const MU_MIN: f64 = 1e-14;
/// ... and above this no step helps any more.
const MU_MAX: f64 = 1e10;

fn attempt(
    model: &Model,
    target: &Target,
    opts: &IkOptions,
    start: &[f64],
    ws: &mut Workspace,
) -> Attempt {
    let n = model.dof();
    let rows = target.rows();
    let mut q: Vec<f64> = start
        .iter()
        .zip(model.joints())
        .map(|(&v, j)| project(j.kind, j.limits, v))
        .collect();
    let converged =
        |e: (f64, f64)| e.0 <= opts.position_tolerance && e.1 <= opts.orientation_tolerance;
    let tool = linearise(model, target, opts.tool_axis, &q, ws);
    let mut errors = task_errors(target, opts.tool_axis, &tool);
    let mut cost = half_square(&ws.residual[..rows]);
    let mut mu: f64 = 1e-3;
    let mut free = vec![true; n];
    for iteration in 0..opts.max_iterations {
        if converged(errors) {
            return Attempt {
                q,
                errors,
                iterations: iteration,
                stop: Stop::Converged,
            };
        }
        // Leave out joints on a limit that the gradient Jᵀr pushes further out.
        for (c, (f, j)) in free.iter_mut().zip(model.joints()).enumerate() {
            let g: f64 = (0..rows)
                .map(|row| ws.jac[row * n + c] * ws.residual[row])
                .sum();
            let [lo, hi] = j.limits;
            *f = !((q[c] <= lo + LIMIT_SLACK && g < 0.0) || (q[c] >= hi - LIMIT_SLACK && g > 0.0));
        }
        if !damped_step(ws, rows, n, &free, mu.max(MU_MIN)) {
            mu = (mu * 10.0).max(1e-9);
            if mu > MU_MAX {
                return Attempt {
                    q,
                    errors,
                    iterations: iteration + 1,
                    stop: Stop::Stalled,
                };
            }
            continue;
        }
        for (c, j) in model.joints().iter().enumerate() {
            ws.q_try[c] = project(j.kind, j.limits, q[c] + ws.step[c]);
        }
        let q_try = std::mem::take(&mut ws.q_try);
        let tool_try = linearise(model, target, opts.tool_axis, &q_try, ws);
        let cost_try = half_square(&ws.residual[..rows]);
        if cost_try < cost {
            ws.q_try = std::mem::replace(&mut q, q_try);
            cost = cost_try;
            errors = task_errors(target, opts.tool_axis, &tool_try);
            mu /= 3.0;
        } else {
            // Refused: linearise at q again and damp harder.
            ws.q_try = q_try;
            linearise(model, target, opts.tool_axis, &q, ws);
            mu = mu.max(MU_MIN) * 4.0;
            if mu > MU_MAX {
                return Attempt {
                    q,
                    errors,
                    iterations: iteration + 1,
                    stop: Stop::Stalled,
                };
            }
        }
    }
    let stop = if converged(errors) {
        Stop::Converged
    } else {
        Stop::IterationLimit
    };
    Attempt {
        q,
        errors,
        iterations: opts.max_iterations,
        stop,
    }
}

/// The attempt with each revolute joint's value moved into [−π, π) where its limits
/// allow (unlimited joints drift by whole turns), and its errors checked again by FK:
/// a converged answer that the move would push past a tolerance is kept as it was.
fn canonical(model: &Model, target: &Target, opts: &IkOptions, a: Attempt) -> Attempt {
    let q: Vec<f64> = model
        .joints()
        .iter()
        .zip(&a.q)
        .map(|(j, &v)| {
            let w = (v + PI).rem_euclid(TAU) - PI;
            let inside = w >= j.limits[0] && w <= j.limits[1];
            if j.kind == JointKind::Revolute && inside {
                w
            } else {
                v
            }
        })
        .collect();
    if q == a.q {
        return a;
    }
    let errors = task_errors(
        target,
        opts.tool_axis,
        &crate::algo::fk::fk_unchecked(model, &q),
    );
    let still = errors.0 <= opts.position_tolerance && errors.1 <= opts.orientation_tolerance;
    if a.stop == Stop::Converged && !still {
        return a;
    }
    Attempt { q, errors, ..a }
}

/// Two converged solutions are the same if every joint agrees within this (rad or m;
/// revolute joints modulo 2π).
const SAME_SOLUTION: f64 = 1e-6;

fn same_solution(model: &Model, a: &[f64], b: &[f64]) -> bool {
    model
        .joints()
        .iter()
        .zip(a.iter().zip(b))
        .all(|(j, (x, y))| {
            let d = x - y;
            let d = if j.kind == JointKind::Revolute {
                (d + PI).rem_euclid(TAU) - PI
            } else {
                d
            };
            d.abs() <= SAME_SOLUTION
        })
}

/// Numeric IK from `q0` (default: `default_start`), then from seeded random
/// starts until a solution is found (or, with `all_solutions`, until the restarts run
/// out). The answer is always within the limits; it is `converged` only if its FK meets
/// both tolerances.
pub fn solve(
    model: &Model,
    target: &Target,
    q0: Option<&[f64]>,
    opts: &IkOptions,
) -> Result<IkResult> {
    let target = target.check()?;
    let opts = IkOptions {
        tool_axis: unit_vector("tool_axis", opts.tool_axis)?,
        ..opts.clone()
    };
    for (what, v) in [
        ("position_tolerance", opts.position_tolerance),
        ("orientation_tolerance", opts.orientation_tolerance),
    ] {
        if !(v.is_finite() && v > 0.0) {
            return Err(Error::InvalidArgument(format!(
                "{what} = {v}: give a positive number"
            )));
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
    let mut rng = SplitMix(opts.seed);
    let mut solutions: Vec<Vec<f64>> = Vec::new();
    let mut best: Option<Attempt> = None;
    let mut iterations = 0;
    let mut restarts = 0;
    for k in 0..=opts.restarts {
        if k > 0 {
            random_start(model, &mut rng, &mut start);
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
    let best = best.ok_or_else(|| Error::InvalidArgument("no attempt was made".into()))?;
    Ok(IkResult {
        converged: best.stop == Stop::Converged,
        q: best.q,
        position_error: best.errors.0,
        orientation_error: best.errors.1,
        iterations,
        restarts,
        stop: best.stop,
        solutions,
    })
}
