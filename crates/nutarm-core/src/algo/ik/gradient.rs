//! The seed report's IK method, reproduced for comparison: plain gradient descent on
//! E(θ) = ½‖x(θ) − X‖² over the arm's planar position (radial r, height z), from θ = 0
//! with a fixed rate, then the yaw from atan2(y, x) (the seed prints tan⁻¹(x/y), a typo).
//!
//! x(θ) = ((L1 + θ2) cos θ1 + L3 cos(θ1 + θ3), L0 + (L1 + θ2) sin θ1 + L3 sin(θ1 + θ3)),
//! ∇E = Jᵀ (x − X) with J the 2 × 3 planar Jacobian (the seed's Eq. 3, whose printed
//! ∂z/∂θ1 has sin θ1 where cos θ1 belongs; the correct one is used here).
//! The seed stops when two iterates differ by less than its threshold (1e-4), which
//! bounds the gradient, not the error; `GradientStop::Error` stops on the error instead.
//! With `record_q` every iterate is kept, so that other readings of the seed's rule can
//! be evaluated on the same run.

use super::closed_form::{LimitHit, RrprGeometry};
use crate::error::{check_finite, Error, Result};
use crate::lie::Vec3;

/// The stopping rule.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum GradientStop {
    /// ‖θ_{k+1} − θ_k‖ < threshold: the seed's rule.
    Step,
    /// ‖x(θ_k) − X‖ < threshold.
    Error,
}

#[derive(Clone, Copy, Debug, PartialEq)]
pub struct GradientOptions {
    /// The learning rate α (the seed's 0.001).
    pub rate: f64,
    /// The stopping threshold (the seed's 1e-4); 0 never stops on the rule, so the
    /// descent runs its whole budget.
    pub threshold: f64,
    pub stop: GradientStop,
    /// A budget so that a slow or divergent descent ends.
    pub max_iterations: usize,
    /// Keep every iterate in `GradientResult::q_history`.
    pub record_q: bool,
}

impl Default for GradientOptions {
    fn default() -> Self {
        GradientOptions {
            rate: 1e-3,
            threshold: 1e-4,
            stop: GradientStop::Step,
            max_iterations: 1_000_000,
            record_q: false,
        }
    }
}

#[derive(Clone, Debug, PartialEq)]
pub struct GradientResult {
    pub q: [f64; 4],
    /// The stopping rule was met (not that the target was reached: see `position_error`).
    pub threshold_met: bool,
    /// The next iterate would not have been finite (a rate far too large); `q` is the
    /// last finite one.
    pub diverged: bool,
    pub iterations: usize,
    /// ‖x(θ_k) − X‖ for k = 0..=iterations.
    pub history: Vec<f64>,
    /// With `record_q`: the joint values q_k = (atan2(y, x), θ_k) for k = 0..=iterations
    /// (the last is `q`); empty otherwise.
    pub q_history: Vec<[f64; 4]>,
    /// ‖p(q) − p*‖ in 3-D by the forward kinematics, m.
    pub position_error: f64,
    /// The first joint outside its limits (the seed's method ignores them).
    pub blocked: Option<LimitHit>,
}

/// The planar position and Jacobian at θ = (θ1, θ2, θ3).
fn planar(g: &RrprGeometry, t: [f64; 3]) -> ([f64; 2], [[f64; 3]; 2]) {
    let (s1, c1) = t[0].sin_cos();
    let (s13, c13) = (t[0] + t[2]).sin_cos();
    let reach = g.l1 + t[1];
    let x = [reach * c1 + g.l3 * c13, g.l0 + reach * s1 + g.l3 * s13];
    let j = [
        [-reach * s1 - g.l3 * s13, c1, -g.l3 * s13],
        [reach * c1 + g.l3 * c13, s1, g.l3 * c13],
    ];
    (x, j)
}

/// The seed's gradient descent towards the tool position `target`.
pub fn gradient_descent(
    g: &RrprGeometry,
    target: Vec3,
    opts: &GradientOptions,
) -> Result<GradientResult> {
    check_finite("target", &target)?;
    if !(opts.rate.is_finite() && opts.rate > 0.0) {
        return Err(Error::InvalidArgument(format!(
            "rate = {}: give a positive number",
            opts.rate
        )));
    }
    if !(opts.threshold.is_finite() && opts.threshold >= 0.0) {
        return Err(Error::InvalidArgument(format!(
            "threshold = {}: give a number ≥ 0 (0 runs the whole budget)",
            opts.threshold
        )));
    }
    let goal = [target[0].hypot(target[1]), target[2]];
    let err = |x: [f64; 2]| (x[0] - goal[0]).hypot(x[1] - goal[1]);
    let yaw = target[1].atan2(target[0]);
    let joints = |t: [f64; 3]| [yaw, t[0], t[1], t[2]];
    let mut t = [0.0; 3];
    let (mut x, mut j) = planar(g, t);
    let mut history = vec![err(x)];
    let mut q_history = Vec::new();
    if opts.record_q {
        q_history.push(joints(t));
    }
    let (mut threshold_met, mut diverged) = (false, false);
    while history.len() <= opts.max_iterations {
        let e = [x[0] - goal[0], x[1] - goal[1]];
        let step: [f64; 3] = std::array::from_fn(|k| opts.rate * (j[0][k] * e[0] + j[1][k] * e[1]));
        let next: [f64; 3] = std::array::from_fn(|k| t[k] - step[k]);
        let (x_next, j_next) = planar(g, next);
        if !next.iter().chain(&x_next).all(|v| v.is_finite()) {
            // Keep the last finite iterate rather than return NaN.
            diverged = true;
            break;
        }
        (t, x, j) = (next, x_next, j_next);
        history.push(err(x));
        if opts.record_q {
            q_history.push(joints(t));
        }
        let measure = match opts.stop {
            GradientStop::Step => step.iter().map(|s| s * s).sum::<f64>().sqrt(),
            GradientStop::Error => err(x),
        };
        if measure < opts.threshold {
            threshold_met = true;
            break;
        }
    }
    let q = joints(t);
    let position_error = crate::lie::norm(crate::lie::vec_sub(g.fk(&q).trans, target));
    let blocked = g.limit_hit(&q);
    Ok(GradientResult {
        q,
        threshold_met,
        diverged,
        iterations: history.len() - 1,
        history,
        q_history,
        position_error,
        blocked,
    })
}
