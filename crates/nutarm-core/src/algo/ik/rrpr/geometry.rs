//! Closed-form inverse kinematics of the nut arm's family: base yaw q0 about +z, then
//! in the vertical plane at that yaw a shoulder pitch q1, a slide q2 along the boom and
//! an elbow pitch q3, for any lengths L0, L1, L3 and any limits.
//!
//! Forward kinematics (docs/conventions.md), with u(a, b) = (cos a cos b, sin a cos b, sin b):
//!   p = (0, 0, L0) + (L1 + q2) u(q0, q1) + L3 u(q0, q1 + q3),
//!   R = Rz(q0) R₋y(q1 + q3): the tool x axis is u(q0, q1 + q3), its y axis is
//!   (−sin q0, cos q0, 0), horizontal.
//!
//! Inversion for a position p and a tool pitch ψ = q1 + q3:
//! 1. Every point of the arm lies in the vertical plane at yaw q0, so p does too:
//!    q0 = atan2(py, px) with the target at radius r = ρ = √(px² + py²) in front of the
//!    base, or q0 + π with the target at r = −ρ, the boom reaching over the back.
//! 2. In that plane (radial r, height h = pz − L0 above the shoulder) the elbow is
//!    e = (r, h) − L3 (cos ψ, sin ψ), i.e. e = p − L3 u(q0, ψ).
//! 3. e − shoulder = (L1 + q2)(cos q1, sin q1), so q1 = atan2(e_h, e_r) and
//!    q2 = |e| − L1 (the boom is never reversed: L1 + q2 ≥ 0 is required of the limits).
//! 4. q3 = ψ − q1.
//!
//! Both branches give the same tool axis when the back one uses the mirrored joint pitch
//! π − ψ (u(q0 + π, π − ψ) = u(q0, ψ)); they differ by a half turn of the tool about
//! that axis. Callers give the pitch φ as the *front* branch's q1 + q3, i.e. the tool
//! axis' elevation, measured in the vertical plane through the target.

use std::f64::consts::{PI, TAU};

use super::solution::{Branch, LimitHit, PitchSolutions, Solution, Unreachable};
use crate::algo::ik::common::{robust_hypot, robust_norm, wrap, LIMIT_SLACK};
use crate::error::{check_finite, Error, ModelError, Result};
use crate::lie::{log_so3, rot_t_mul, Se3, Vec3};
use crate::model::{JointKind, Model};

/// The family's joints in order, as the built-in arm names them.
pub const JOINT_NAMES: [&str; 4] = [
    "base_yaw",
    "shoulder_pitch",
    "boom_extension",
    "elbow_pitch",
];

/// Fails unless the lengths (L0, L1, L3) are finite and not negative; the nut arm's
/// builder checks its lengths here too.
pub(crate) fn check_lengths(lengths: &[f64; 3]) -> Result<()> {
    check_finite("lengths", lengths)?;
    if let Some(i) = lengths.iter().position(|l| *l < 0.0) {
        return Err(Error::Model(ModelError::NegativeLength {
            index: i,
            value: lengths[i],
        }));
    }
    Ok(())
}

/// Below this radius (relative to the target's size) the target is on the base axis
/// and the yaw is free.
const ON_AXIS: f64 = 1e-12;

/// Cosines and sines a rounding error beyond ±1 are taken as ±1; beyond this they are
/// out of range.
pub(super) const UNIT_SLACK: f64 = 1e-12;

/// The joint types of the structure, in chain order: yaw, pitch, slide, pitch.
pub const KINDS: [JointKind; 4] = [
    JointKind::Revolute,
    JointKind::Revolute,
    JointKind::Prismatic,
    JointKind::Revolute,
];

/// The arm's lengths (m) and joint limits ([lower, upper], rad or m).
#[derive(Clone, Debug, PartialEq)]
pub struct RrprGeometry {
    /// Base to shoulder, along +z.
    pub l0: f64,
    /// Shoulder to elbow along the boom with the slider at 0.
    pub l1: f64,
    /// Elbow to tool point.
    pub l3: f64,
    pub limits: [[f64; 2]; 4],
}

/// u(a, b) = (cos a cos b, sin a cos b, sin b), from (sin a, cos a) and b.
fn unit((sa, ca): (f64, f64), b: f64) -> Vec3 {
    let (sb, cb) = b.sin_cos();
    [ca * cb, sa * cb, sb]
}

/// (sin, cos) of the angle of the direction (x, y) ≠ 0, i.e. of atan2(y, x), without trig.
pub(super) fn direction_sin_cos(y: f64, x: f64) -> (f64, f64) {
    let n = robust_hypot(x, y);
    (y / n, x / n)
}

/// The representative a + 2πk of an angle inside [lo, hi] (with slack) nearest `near`
/// (the middle of the limits if `near` is NaN), or, if none is inside, the one nearest
/// the middle of the limits. A range of 2π or more takes every angle.
pub(super) fn angle_in_limits(a: f64, [lo, hi]: [f64; 2], near: f64) -> f64 {
    let base = wrap(a);
    if base >= lo - LIMIT_SLACK && base <= hi + LIMIT_SLACK && hi - lo < TAU - 2.0 * LIMIT_SLACK {
        return base; // inside a range shorter than a turn: the only representative
    }
    let bounded = lo.is_finite() && hi.is_finite();
    let mid = if bounded { 0.5 * (lo + hi) } else { base };
    let target = if near.is_finite() { near } else { mid };
    let turns = |to: f64| ((to - base) / TAU).round();
    let k_lo = ((lo - LIMIT_SLACK - base) / TAU).ceil();
    let k_hi = ((hi + LIMIT_SLACK - base) / TAU).floor();
    if k_lo <= k_hi {
        base + TAU * turns(target).clamp(k_lo, k_hi)
    } else {
        base + TAU * turns(mid)
    }
}

/// A target point as the arm's plane sees it: the base yaw that faces it, its radius
/// from the base axis and its height above the shoulder.
#[derive(Clone, Copy, Debug)]
pub(super) struct InPlane {
    pub yaw: f64,
    pub rho: f64,
    pub h: f64,
}

/// A front-plane tool pitch φ with its sine and cosine, computed once.
#[derive(Clone, Copy, Debug)]
pub(super) struct Pitch {
    pub phi: f64,
    pub sin: f64,
    pub cos: f64,
}

impl Pitch {
    pub(super) fn new(phi: f64) -> Pitch {
        let (sin, cos) = phi.sin_cos();
        Pitch { phi, sin, cos }
    }
}

impl RrprGeometry {
    /// Checks the lengths and limits. The slider's lower limit must keep L1 + q2 ≥ 0.
    pub fn new(lengths: [f64; 3], limits: [[f64; 2]; 4]) -> Result<RrprGeometry> {
        check_lengths(&lengths)?;
        for (i, [lo, hi]) in limits.iter().enumerate() {
            if lo.is_nan() || hi.is_nan() || lo > hi {
                return Err(Error::Model(ModelError::BadLimits {
                    index: i,
                    joint: JOINT_NAMES[i].into(),
                    lower: *lo,
                    upper: *hi,
                }));
            }
        }
        let [l0, l1, l3] = lengths;
        if l1 + limits[2][0] < 0.0 {
            return Err(Error::Model(ModelError::BoomTooShort {
                lower: limits[2][0],
                l1,
            }));
        }
        Ok(RrprGeometry { l0, l1, l3, limits })
    }

    /// Reads the geometry of a chain that has the nut arm's structure, and proves it by
    /// comparing the chain's FK with the closed form's at test configurations.
    ///
    /// ```
    /// use nutarm_core::algo::ik::rrpr::RrprGeometry;
    /// use nutarm_core::build::{nut_arm, NutArmParams};
    /// let g = RrprGeometry::from_model(&nut_arm(&NutArmParams::default())?)?;
    /// assert_eq!((g.l0, g.l1, g.l3), (0.5, 1.1, 0.5));
    /// let (inner, outer) = g.reach();
    /// assert!((inner - 0.6).abs() < 1e-15 && (outer - 2.6).abs() < 1e-15);
    /// # Ok::<(), nutarm_core::Error>(())
    /// ```
    pub fn from_model(model: &Model) -> Result<RrprGeometry> {
        let not_rrpr = |why: String| Error::Model(ModelError::NotNutArm { why });
        if !model.base_is_world() {
            // The closed form answers in the base frame; a mounted arm's targets are in
            // the world's, and a silent mix would be wrong by the base pose.
            return Err(not_rrpr(
                "its base is mounted at a pose (with_base), and the closed form works in \
                 the base frame"
                    .into(),
            ));
        }
        let kinds: Vec<JointKind> = model.joints().iter().map(|j| j.kind).collect();
        if kinds != KINDS {
            let words: Vec<&str> = kinds.iter().map(|k| k.name()).collect();
            return Err(not_rrpr(format!(
                "its joints are {} ({}), not revolute, revolute, prismatic, revolute",
                kinds.len(),
                words.join(", ")
            )));
        }
        // The elbow axis (ω, v) = ((0, −1, 0), −ω × r) through r = (L1, 0, L0) has
        // v = (L0, 0, −L1); the tool sits at (L1 + L3, 0, L0) at home.
        let s = crate::algo::screws(model, crate::algo::ScrewFrame::Space)?;
        let home = crate::algo::fk(model, &[0.0; 4])?;
        let (l0, l1) = (s[3][3], -s[3][5]);
        let l3 = home.trans[0] - l1;
        let limits: [[f64; 2]; 4] = std::array::from_fn(|i| model.joints()[i].limits);
        let geometry =
            RrprGeometry::new([l0, l1, l3], limits).map_err(|e| not_rrpr(e.to_string()))?;
        let scale = 1.0 + l0.abs() + l1.abs() + l3.abs();
        for q in TEST_CONFIGURATIONS {
            let a = crate::algo::fk(model, &q)?;
            let b = geometry.fk(&q);
            let dp = crate::lie::norm(crate::lie::vec_sub(a.trans, b.trans));
            let dr = crate::lie::norm(log_so3(&rot_t_mul(&a.rot, &b.rot)));
            if dp > 1e-9 * scale || dr > 1e-9 {
                return Err(not_rrpr(format!(
                    "at q = {q:?} its tool pose differs from the closed form by {dp:.3e} m and {dr:.3e} rad"
                )));
            }
        }
        Ok(geometry)
    }

    /// The tool pose at q (the forward kinematics the inversion inverts).
    pub fn fk(&self, q: &[f64; 4]) -> Se3 {
        let [q0, q1, q2, q3] = *q;
        let (s0, c0) = q0.sin_cos();
        let boom = unit((s0, c0), q1);
        let x = unit((s0, c0), q1 + q3);
        let reach = self.l1 + q2;
        let trans = [
            reach * boom[0] + self.l3 * x[0],
            reach * boom[1] + self.l3 * x[1],
            self.l0 + reach * boom[2] + self.l3 * x[2],
        ];
        let y = [-s0, c0, 0.0];
        let z = crate::lie::cross(x, y);
        Se3 {
            rot: [[x[0], y[0], z[0]], [x[1], y[1], z[1]], [x[2], y[2], z[2]]],
            trans,
        }
    }

    /// The first joint of q outside its limits (with `LIMIT_SLACK`).
    pub fn limit_hit(&self, q: &[f64; 4]) -> Option<LimitHit> {
        (0..4).find_map(|joint| {
            let [lower, upper] = self.limits[joint];
            let value = q[joint];
            (value < lower - LIMIT_SLACK || value > upper + LIMIT_SLACK).then_some(LimitHit {
                joint,
                value,
                lower,
                upper,
            })
        })
    }

    /// The target's yaw, whether it is free (target on the base axis), and its radius.
    pub(super) fn yaw_of(&self, p: Vec3, yaw_hint: Option<f64>) -> (f64, bool, f64) {
        let rho = robust_hypot(p[0], p[1]);
        let size = 1.0 + robust_norm(p) + self.l0.abs();
        if rho <= ON_AXIS * size {
            (yaw_hint.unwrap_or(0.0), true, 0.0)
        } else {
            (p[1].atan2(p[0]), false, rho)
        }
    }

    /// Joint values for one branch at front-plane pitch φ, with revolute joints placed
    /// inside their limits where a 2π shift allows, nearest `near` otherwise.
    pub(super) fn branch_solution(
        &self,
        branch: Branch,
        at: InPlane,
        phi: f64,
        near: &[f64; 4],
    ) -> Solution {
        self.branch_solution_trig(branch, at, Pitch::new(phi), near)
    }

    /// `branch_solution` given the pitch's sine and cosine too, for callers that have
    /// them already (both branches of one pitch share them: sin(π − φ) = sin φ,
    /// cos(π − φ) = −cos φ).
    pub(super) fn branch_solution_trig(
        &self,
        branch: Branch,
        InPlane { yaw, rho, h }: InPlane,
        Pitch { phi, sin, cos }: Pitch,
        near: &[f64; 4],
    ) -> Solution {
        let (q0, r, psi, sp, cp) = match branch {
            Branch::Front => (yaw, rho, phi, sin, cos),
            Branch::Back => (yaw + PI, -rho, PI - phi, sin, -cos),
        };
        // Step 2: the elbow in the arm's plane; step 3: the boom's angle and length.
        let (er, eh) = (r - self.l3 * cp, h - self.l3 * sp);
        let q1 = eh.atan2(er);
        let q2 = robust_hypot(er, eh) - self.l1;
        let q0 = angle_in_limits(q0, self.limits[0], near[0]);
        let q1 = angle_in_limits(q1, self.limits[1], near[1]);
        let q3 = angle_in_limits(psi - q1, self.limits[3], near[3]);
        let q = [q0, q1, q2, q3];
        Solution {
            q,
            branch,
            blocked: self.limit_hit(&q),
        }
    }

    /// Position p and front-plane tool pitch φ → both branches, each flagged within or
    /// outside limits. `near` (optional) picks among 2π-equivalent joint values and
    /// gives the yaw when p is on the base axis.
    ///
    /// ```
    /// use nutarm_core::algo::ik::rrpr::{Branch, RrprGeometry};
    /// use nutarm_core::build::{nut_arm, NutArmParams};
    /// let g = RrprGeometry::from_model(&nut_arm(&NutArmParams::default())?)?;
    /// let r = g.solve_with_pitch([1.2, 0.3, 1.0], -1.0, None)?;
    /// assert_eq!(r.solutions.map(|s| s.branch), [Branch::Front, Branch::Back]);
    /// let q = r.solutions[0].q;
    /// assert!((g.fk(&q).trans[2] - 1.0).abs() < 1e-12);
    /// # Ok::<(), nutarm_core::Error>(())
    /// ```
    pub fn solve_with_pitch(
        &self,
        p: Vec3,
        phi: f64,
        near: Option<&[f64; 4]>,
    ) -> Result<PitchSolutions> {
        check_finite("target", &p)?;
        check_finite("pitch", &[phi])?;
        let near = near.copied().unwrap_or([f64::NAN; 4]);
        let (yaw, yaw_free, rho) = self.yaw_of(p, near[0].is_finite().then_some(near[0]));
        let h = p[2] - self.l0;
        let (at, pitch) = (InPlane { yaw, rho, h }, Pitch::new(phi));
        let solutions = Branch::BOTH.map(|b| self.branch_solution_trig(b, at, pitch, &near));
        // Neither branch within limits: out of reach, else the first blocked joint.
        let reason = match solutions.iter().any(Solution::within_limits) {
            true => None,
            false => self.reach_reason(rho.hypot(h)).or_else(|| {
                solutions
                    .iter()
                    .find_map(|s| s.blocked)
                    .map(Unreachable::Blocked)
            }),
        };
        Ok(PitchSolutions {
            solutions,
            yaw_free,
            reason,
        })
    }

    /// (inner, outer): the nearest and farthest the tool point gets from the shoulder
    /// over the slider's range, the elbow free: |d − L3| to d + L3 for boom lengths d
    /// in [L1 + lower, L1 + upper].
    pub fn reach(&self) -> (f64, f64) {
        let [lo, hi] = self.limits[2];
        let (shortest, longest) = (self.l1 + lo, self.l1 + hi);
        let inner = (shortest - self.l3).max(self.l3 - longest).max(0.0);
        (inner, longest + self.l3)
    }

    /// The reach reason for a target `distance` from the shoulder, if it is out of reach.
    pub(super) fn reach_reason(&self, distance: f64) -> Option<Unreachable> {
        let (inner, outer) = self.reach();
        let tol = LIMIT_SLACK;
        if distance > outer + tol {
            Some(Unreachable::BeyondOuterReach {
                distance,
                reach: outer,
            })
        } else if distance < inner - tol {
            Some(Unreachable::InsideInnerReach {
                distance,
                reach: inner,
            })
        } else {
            None
        }
    }
}

/// Configurations at which `from_model` compares the chain with the closed form:
/// spread over every joint's range, none special.
const TEST_CONFIGURATIONS: [[f64; 4]; 4] = [
    [0.3, -0.4, 0.25, 1.1],
    [-2.1, 0.9, 0.7, -0.6],
    [1.7, 0.2, 0.05, 2.8],
    [-0.8, 1.3, 0.95, -2.2],
];
