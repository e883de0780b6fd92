//! Closed-form inverse kinematics of the nut arm's family: base yaw q0 about +z, then
//! in the vertical plane at that yaw a shoulder pitch q1, a slide q2 along the boom and
//! an elbow pitch q3, for any lengths L0, L1, L3 and any limits.
//!
//! Forward kinematics (DESIGN.md), with u(a, b) = (cos a cos b, sin a cos b, sin b):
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

use crate::error::{check_finite, Error, Result};
use crate::lie::{log_so3, norm, Mat3, Se3, Vec3};
use crate::model::{JointKind, Model};

use super::pitch_family::nearest_in_arcs;

/// Joint values within this much (rad or m) of a limit count as inside, as in
/// `Model::limit_violation`.
pub const LIMIT_SLACK: f64 = 1e-9;

/// Below this radius (relative to the target's size) the target is on the base axis
/// and the yaw is free.
const ON_AXIS: f64 = 1e-12;

/// Cosines and sines a rounding error beyond ±1 are taken as ±1; beyond this they are
/// out of range.
pub(super) const UNIT_SLACK: f64 = 1e-12;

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

/// Which side of the base the boom points to.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Branch {
    /// The boom leans towards the target: q0 = atan2(py, px).
    Front,
    /// The base turned half a turn away from the target: q0 + π and the mirrored
    /// pitch. The boom leans back over the base (|q1| > 90°) or the elbow folds the
    /// tool back to the target, where the limits allow.
    Back,
}

impl Branch {
    pub const BOTH: [Branch; 2] = [Branch::Front, Branch::Back];

    pub fn name(self) -> &'static str {
        match self {
            Branch::Front => "front",
            Branch::Back => "back",
        }
    }
}

/// A joint value outside its limits.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct LimitHit {
    pub joint: usize,
    pub value: f64,
    pub lower: f64,
    pub upper: f64,
}

/// One closed-form solution and whether the limits allow it.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Solution {
    pub q: [f64; 4],
    pub branch: Branch,
    /// The first joint (in chain order) outside its limits; `None` if q is within limits.
    pub blocked: Option<LimitHit>,
}

impl Solution {
    pub fn within_limits(&self) -> bool {
        self.blocked.is_none()
    }
}

/// Why no solution within the limits exists, with the numbers that show it.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum Unreachable {
    /// The target (or, for a given pitch, the elbow) is farther from the shoulder than
    /// the arm reaches with the slider at its upper limit.
    BeyondOuterReach { distance: f64, reach: f64 },
    /// Closer to the shoulder than the arm folds with the slider at its lower limit.
    InsideInnerReach { distance: f64, reach: f64 },
    /// Within reach, but every solution needs this joint beyond its limits.
    Blocked(LimitHit),
}

impl Unreachable {
    /// A sentence naming the numbers; `names` are the joints' names.
    pub fn describe(&self, names: &[&str]) -> String {
        match *self {
            Unreachable::BeyondOuterReach { distance, reach } => format!(
                "beyond the outer reach: {distance:.9} m from the shoulder, the arm reaches {reach:.9} m"
            ),
            Unreachable::InsideInnerReach { distance, reach } => format!(
                "inside the inner reach: {distance:.9} m from the shoulder, the arm folds no closer \
                 than {reach:.9} m (slider at its lower limit)"
            ),
            Unreachable::Blocked(hit) => {
                let name = names.get(hit.joint).copied().unwrap_or("?");
                format!(
                    "blocked by the limits of joint '{name}': it would need {:.9}, its limits are [{:.9}, {:.9}]",
                    hit.value, hit.lower, hit.upper
                )
            }
        }
    }
}

/// The result of a position-plus-pitch solve: both branches, each flagged.
#[derive(Clone, Debug, PartialEq)]
pub struct PitchSolutions {
    pub solutions: [Solution; 2],
    /// True when the target is on the base axis: q0 was taken from the hint (or 0).
    pub yaw_free: bool,
    /// Set when neither branch is within limits.
    pub reason: Option<Unreachable>,
}

/// One branch of the position-only family: the tool pitches (front-plane φ) it allows.
#[derive(Clone, Debug, PartialEq)]
pub struct BranchFamily {
    pub branch: Branch,
    pub yaw: f64,
    /// Closed arcs [from, to] of φ, from ∈ [−π, π), to ∈ [from, from + 2π], in increasing
    /// order of `from`; a single point has from = to. The whole circle is [−π, π].
    pub pitch_intervals: Vec<[f64; 2]>,
}

/// The position-only solution set: a one-parameter family over the tool pitch.
#[derive(Clone, Debug, PartialEq)]
pub struct Family {
    pub branches: [BranchFamily; 2],
    pub yaw_free: bool,
    /// The solution picked by the rule of `Geometry::family`; `None` if unreachable.
    pub pick: Option<Solution>,
    pub reason: Option<Unreachable>,
}

/// A full-pose solve: the solution that reaches the position exactly with the
/// orientation nearest to the target's, and how far off that orientation is.
#[derive(Clone, Debug, PartialEq)]
pub struct PoseSolution {
    pub solution: Option<Solution>,
    /// Angle (rad) between the reached and the target orientation; 0 when unreachable.
    pub orientation_error: f64,
    pub yaw_free: bool,
    pub reason: Option<Unreachable>,
}

/// u(a, b) = (cos a cos b, sin a cos b, sin b), from (sin a, cos a) and b.
fn unit((sa, ca): (f64, f64), b: f64) -> Vec3 {
    let (sb, cb) = b.sin_cos();
    [ca * cb, sa * cb, sb]
}

/// (sin, cos) of the angle of the direction (x, y) ≠ 0, i.e. of atan2(y, x), without trig.
fn direction_sin_cos(y: f64, x: f64) -> (f64, f64) {
    let n = x.hypot(y);
    (y / n, x / n)
}

/// An angle in [−π, π).
pub(super) fn wrap(a: f64) -> f64 {
    if (-PI..PI).contains(&a) {
        return a; // most angles, e.g. from atan2: skip the division
    }
    let w = (a + PI).rem_euclid(TAU) - PI;
    if w >= PI {
        -PI
    } else {
        w
    }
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

pub(super) fn is_revolute(joint: usize) -> bool {
    joint != 2
}

impl RrprGeometry {
    /// Checks the lengths and limits. The slider's lower limit must keep L1 + q2 ≥ 0.
    pub fn new(lengths: [f64; 3], limits: [[f64; 2]; 4]) -> Result<RrprGeometry> {
        check_finite("lengths", &lengths)?;
        if let Some(i) = lengths.iter().position(|l| *l < 0.0) {
            return Err(Error::Model(format!(
                "lengths[{i}] = {}: the arm's lengths (L0, L1, L3) must not be negative",
                lengths[i]
            )));
        }
        for (i, [lo, hi]) in limits.iter().enumerate() {
            if lo.is_nan() || hi.is_nan() || lo > hi {
                return Err(Error::Model(format!(
                    "limits of joint {i} are [{lo}, {hi}]: lower must not exceed upper"
                )));
            }
        }
        let [l0, l1, l3] = lengths;
        if l1 + limits[2][0] < 0.0 {
            return Err(Error::Model(format!(
                "the slider's lower limit {} lets the boom length L1 + q2 go negative (L1 = {l1}); \
                 the closed form needs L1 + q2 ≥ 0",
                limits[2][0]
            )));
        }
        Ok(RrprGeometry { l0, l1, l3, limits })
    }

    /// Reads the geometry of a chain that has the nut arm's structure, and proves it by
    /// comparing the chain's FK with the closed form's at test configurations.
    pub fn from_model(model: &Model) -> Result<RrprGeometry> {
        let not_rrpr = |why: String| {
            Error::Model(format!(
                "the closed form needs a nut-arm-shaped chain (base yaw about +z, then pitch, slide \
                 along the boom, pitch, in a vertical plane; tool along the boom at home): {why}"
            ))
        };
        let kinds: Vec<JointKind> = model.joints().iter().map(|j| j.kind).collect();
        if !matches!(
            kinds[..],
            [
                JointKind::Revolute,
                JointKind::Revolute,
                JointKind::Prismatic,
                JointKind::Revolute
            ]
        ) {
            return Err(not_rrpr(format!("its joints are {kinds:?}")));
        }
        // The elbow axis (ω, v) = ((0, −1, 0), −ω × r) through r = (L1, 0, L0) has
        // v = (L0, 0, −L1); the tool sits at (L1 + L3, 0, L0) at home.
        let s = crate::build::screws(model, crate::build::ScrewFrame::Space)?;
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
            let dp = norm(crate::lie::vec_sub(a.trans, b.trans));
            let dr = norm(log_so3(&mat_t_mul(&a.rot, &b.rot)));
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
        let rho = p[0].hypot(p[1]);
        let size = 1.0 + norm(p) + self.l0.abs();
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
        yaw: f64,
        rho: f64,
        h: f64,
        phi: f64,
        near: &[f64; 4],
    ) -> Solution {
        self.branch_solution_trig(branch, yaw, rho, h, phi, phi.sin_cos(), near)
    }

    /// `branch_solution` given (sin φ, cos φ) too, for callers that have them already
    /// (both branches of one pitch share them: sin(π − φ) = sin φ, cos(π − φ) = −cos φ).
    #[allow(clippy::too_many_arguments)]
    fn branch_solution_trig(
        &self,
        branch: Branch,
        yaw: f64,
        rho: f64,
        h: f64,
        phi: f64,
        (sin_phi, cos_phi): (f64, f64),
        near: &[f64; 4],
    ) -> Solution {
        let (q0, r, psi, sp, cp) = match branch {
            Branch::Front => (yaw, rho, phi, sin_phi, cos_phi),
            Branch::Back => (yaw + PI, -rho, PI - phi, sin_phi, -cos_phi),
        };
        // Step 2: the elbow in the arm's plane; step 3: the boom's angle and length.
        let (er, eh) = (r - self.l3 * cp, h - self.l3 * sp);
        let q1 = eh.atan2(er);
        let q2 = er.hypot(eh) - self.l1;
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
        let trig = phi.sin_cos();
        let solutions =
            Branch::BOTH.map(|b| self.branch_solution_trig(b, yaw, rho, h, phi, trig, &near));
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

    /// Full pose → the solution that reaches the position with the orientation nearest
    /// the target's. The reachable orientations are Rz(q0) R₋y(ψ); with q0 fixed by the
    /// position, tr(R₋y(ψ)ᵀ R0) with R0 = Rz(q0)ᵀ R* is c (R0₀₀ + R0₂₂) + s (R0₂₀ − R0₀₂) + R0₁₁,
    /// a sinusoid in ψ peaking at ψ* = atan2(R0₂₀ − R0₀₂, R0₀₀ + R0₂₂) and falling with
    /// the distance from it, so the best allowed pitch is ψ* or the nearest arc end.
    /// On the base axis q0 is free too and is read from the tool's y axis.
    pub fn solve_pose(&self, target: &Se3, near: Option<&[f64; 4]>) -> Result<PoseSolution> {
        super::numeric::check_target_pose(target)?;
        let r = &target.rot;
        let p = target.trans;
        if let Some(exact) = self.solve_reachable_pose(target, near) {
            return Ok(exact);
        }
        let on_axis = self.yaw_of(p, Some(0.0)).1;
        let mut hint = near.copied();
        if on_axis {
            // The tool's y axis is (−sin q0, cos q0, 0) on every reachable orientation.
            let (ys, yc) = (-r[0][1], r[1][1]);
            if ys.hypot(yc) > 1e-9 {
                let mut h = hint.unwrap_or([0.0; 4]);
                h[0] = ys.atan2(yc);
                hint = Some(h);
            }
        }
        let family = self.family(p, hint.as_ref())?;
        if family.pick.is_none() {
            return Ok(PoseSolution {
                solution: None,
                orientation_error: 0.0,
                yaw_free: family.yaw_free,
                reason: family.reason,
            });
        }
        let (yaw, _, rho) = self.yaw_of(p, hint.map(|n| n[0]));
        let h = p[2] - self.l0;
        let near_q = hint.unwrap_or([f64::NAN; 4]);
        let mut best: Option<(f64, Solution)> = None;
        for bf in family
            .branches
            .iter()
            .filter(|b| !b.pitch_intervals.is_empty())
        {
            let r0 = rz_t_mul(bf.yaw, r);
            let psi_star = (r0[2][0] - r0[0][2]).atan2(r0[0][0] + r0[2][2]);
            let phi_star = if bf.branch == Branch::Front {
                psi_star
            } else {
                PI - psi_star
            };
            let phi = nearest_in_arcs(&bf.pitch_intervals, phi_star);
            let s = self.branch_solution(bf.branch, yaw, rho, h, phi, &near_q);
            let err = norm(log_so3(&mat_t_mul(&self.fk(&s.q).rot, r)));
            if best.map_or(true, |(e, _)| err < e) {
                best = Some((err, s));
            }
        }
        let (orientation_error, solution) = match best {
            Some((e, s)) => (e, Some(s)),
            None => (0.0, None),
        };
        Ok(PoseSolution {
            solution,
            orientation_error,
            yaw_free: family.yaw_free,
            reason: None,
        })
    }

    /// The fast path of `solve_pose` for a pose the arm reaches exactly: a reachable
    /// orientation Rz(q0) R₋y(ψ) gives q0 from its horizontal y axis and ψ from its x
    /// axis, and the position then gives q1, q2, q3. `None` when the pose is not
    /// reached within 1e-9 m and 1e-9 rad inside the limits, which the general path then
    /// sorts out.
    fn solve_reachable_pose(&self, target: &Se3, near: Option<&[f64; 4]>) -> Option<PoseSolution> {
        let (r, p) = (&target.rot, target.trans);
        let (ys, yc) = (-r[0][1], r[1][1]);
        if ys.hypot(yc) < 0.5 {
            return None;
        }
        // The angles' sines and cosines come from the same directions as the angles,
        // not from trig on them; FK below checks the answer anyway.
        let yaw = ys.atan2(yc);
        let (sy, cy) = direction_sin_cos(ys, yc);
        let r0 = rz_t_mul_trig((sy, cy), r);
        let (ps, pc) = (r0[2][0] - r0[0][2], r0[0][0] + r0[2][2]);
        if ps == 0.0 && pc == 0.0 {
            return None; // the pitch is undefined: not a reachable orientation
        }
        let psi = ps.atan2(pc);
        // The target's signed radius in the plane at this yaw: negative is behind.
        let radius = p[0] * cy + p[1] * sy;
        let near_q = near.copied().unwrap_or([f64::NAN; 4]);
        let h = p[2] - self.l0;
        let trig = direction_sin_cos(ps, pc);
        let mut s = self.branch_solution_trig(Branch::Front, yaw, radius, h, psi, trig, &near_q);
        let (_, yaw_free, _) = self.yaw_of(p, Some(yaw));
        if radius < 0.0 && !yaw_free {
            s.branch = Branch::Back;
        }
        let reached = self.fk(&s.q);
        let dp = norm(crate::lie::vec_sub(reached.trans, p));
        let dr = norm(log_so3(&mat_t_mul(&reached.rot, r)));
        let size = 1.0 + norm(p);
        (s.within_limits() && dp <= 1e-9 * size && dr <= 1e-9).then_some(PoseSolution {
            solution: Some(s),
            orientation_error: dr,
            yaw_free,
            reason: None,
        })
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

/// AᵀB for rotations.
fn mat_t_mul(a: &Mat3, b: &Mat3) -> Mat3 {
    std::array::from_fn(|i| std::array::from_fn(|j| (0..3).map(|k| a[k][i] * b[k][j]).sum()))
}

/// Rz(yaw)ᵀ R.
fn rz_t_mul(yaw: f64, r: &Mat3) -> Mat3 {
    rz_t_mul_trig(yaw.sin_cos(), r)
}

/// Rz(yaw)ᵀ R from (sin yaw, cos yaw).
fn rz_t_mul_trig((s, c): (f64, f64), r: &Mat3) -> Mat3 {
    let rz = [[c, -s, 0.0], [s, c, 0.0], [0.0, 0.0, 1.0]];
    mat_t_mul(&rz, r)
}
