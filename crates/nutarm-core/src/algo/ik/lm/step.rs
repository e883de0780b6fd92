//! One Levenberg–Marquardt attempt from one start: linearise the task, take the damped
//! step on the joints that may move, project onto the limits, accept or damp harder.

use std::f64::consts::{PI, TAU};

use super::{IkOptions, Stop, Target};
use crate::algo::ik::common::LIMIT_SLACK;
use crate::algo::jacobian::space_columns;
use crate::lie::{cross, dot, log_so3, norm, rot_t_mul, solve_spd, Se3, Twist, Vec3};
use crate::model::{JointKind, Model};

/// The task's errors at a tool pose: (position error m, orientation error rad).
pub(super) fn task_errors(target: &Target, tool_axis: Vec3, tool: &Se3) -> (f64, f64) {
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

/// Buffers of one solve, sized for the chain.
pub(super) struct Workspace {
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
    pub(super) fn new(n: usize) -> Workspace {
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

/// One attempt's outcome.
pub(super) struct Attempt {
    pub(super) q: Vec<f64>,
    pub(super) errors: (f64, f64),
    pub(super) iterations: usize,
    pub(super) stop: Stop,
}

/// Below this the damping is treated as 0 (pure Gauss–Newton) ...
const MU_MIN: f64 = 1e-14;
/// ... and above this no step helps any more.
const MU_MAX: f64 = 1e10;

pub(super) fn attempt(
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
pub(super) fn canonical(model: &Model, target: &Target, opts: &IkOptions, a: Attempt) -> Attempt {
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

pub(super) fn same_solution(model: &Model, a: &[f64], b: &[f64]) -> bool {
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
