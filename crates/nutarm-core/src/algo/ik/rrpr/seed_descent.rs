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
//! be evaluated on the same run. It is no general IK method: it lives with the nut arm's
//! closed form, which it is compared against, and the report's seed forensics call it.

use std::fmt;

use super::geometry::RrprGeometry;
use super::solution::{LimitHit, Unreachable};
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

impl GradientStop {
    /// The rule's name: "step" or "error".
    pub fn name(self) -> &'static str {
        match self {
            GradientStop::Step => "step",
            GradientStop::Error => "error",
        }
    }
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
    /// `converged` means the 3-D tool position is within this distance (m) of the
    /// target, within the limits, whatever the stopping rule said.
    pub position_tolerance: f64,
}

impl Default for GradientOptions {
    fn default() -> Self {
        GradientOptions {
            rate: 1e-3,
            threshold: 1e-4,
            stop: GradientStop::Step,
            max_iterations: 1_000_000,
            record_q: false,
            position_tolerance: 1e-9,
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
    /// The position is within the tolerance and q within the limits.
    pub converged: bool,
    /// The options of the run, for its account (`describe`).
    pub options: GradientOptions,
}

/// How a descent ended.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum GradientEnd {
    /// The stopping rule was met.
    Threshold,
    /// The budget of iterations ran out.
    IterationLimit,
    /// The next iterate would not have been finite.
    Diverged,
}

impl GradientEnd {
    /// "threshold", "iteration limit" or "diverged".
    pub fn name(self) -> &'static str {
        match self {
            GradientEnd::Threshold => "threshold",
            GradientEnd::IterationLimit => "iteration limit",
            GradientEnd::Diverged => "diverged",
        }
    }
}

impl fmt::Display for GradientEnd {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.write_str(self.name())
    }
}

impl GradientResult {
    /// How the descent ended.
    pub fn end(&self) -> GradientEnd {
        if self.diverged {
            GradientEnd::Diverged
        } else if self.threshold_met {
            GradientEnd::Threshold
        } else {
            GradientEnd::IterationLimit
        }
    }

    /// The run in a sentence: why it stopped, its error against the tolerance, and the
    /// joint whose limits it broke; `names` name the joints.
    pub fn describe(&self, names: &[&str]) -> String {
        let (o, k) = (&self.options, self.iterations);
        let rule = match o.stop {
            GradientStop::Step => "‖θ_{k+1} − θ_k‖",
            GradientStop::Error => "‖x − X‖",
        };
        let mut text = match self.end() {
            GradientEnd::Diverged => format!(
                "diverged after {k} iterations: rate {} is too large",
                o.rate
            ),
            GradientEnd::Threshold => {
                format!(
                    "stopped after {k} iterations: {rule} < {} (the seed's rule)",
                    o.threshold
                )
            }
            GradientEnd::IterationLimit => format!("stopped at the budget of {k} iterations"),
        };
        let within = self.position_error <= o.position_tolerance;
        text += &format!(
            "; position error {:.3e} m {} the tolerance {:.1e} m",
            self.position_error,
            if within { "within" } else { "above" },
            o.position_tolerance
        );
        if let Some(hit) = self.blocked {
            text += &format!("; {}", Unreachable::Blocked(hit).describe(names));
        }
        text
    }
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
///
/// ```
/// use nutarm_core::algo::ik::rrpr::{seed_descent, RrprGeometry};
/// use nutarm_core::build::{nut_arm, NutArmParams};
/// let seed_arm = nut_arm(&NutArmParams { lengths: [5.0, 11.0, 5.0], ..Default::default() })?;
/// let g = RrprGeometry::from_model(&seed_arm)?;
/// let r = seed_descent::gradient_descent(&g, [16.0, 0.0, 6.0], &Default::default())?;
/// assert_eq!(r.end().to_string(), "threshold");
/// assert!(!r.converged); // its rule bounds the step, not the error
/// # Ok::<(), nutarm_core::Error>(())
/// ```
pub fn gradient_descent(
    g: &RrprGeometry,
    target: Vec3,
    opts: &GradientOptions,
) -> Result<GradientResult> {
    check_finite("target", &target)?;
    if !(opts.rate.is_finite() && opts.rate > 0.0) {
        return Err(Error::InvalidValue {
            name: "rate".into(),
            value: opts.rate,
            expected: "a positive number".into(),
        });
    }
    if !(opts.position_tolerance.is_finite() && opts.position_tolerance > 0.0) {
        return Err(Error::InvalidValue {
            name: "position_tolerance".into(),
            value: opts.position_tolerance,
            expected: "a positive number".into(),
        });
    }
    if !(opts.threshold.is_finite() && opts.threshold >= 0.0) {
        return Err(Error::InvalidValue {
            name: "threshold".into(),
            value: opts.threshold,
            expected: "a number ≥ 0 (0 runs the whole budget)".into(),
        });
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
        converged: position_error <= opts.position_tolerance && blocked.is_none(),
        options: *opts,
    })
}
