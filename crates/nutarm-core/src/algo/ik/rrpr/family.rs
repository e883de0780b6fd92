//! The position-only solution set of the nut arm's family: for each branch, the arcs
//! of tool pitch φ the joint limits allow, and the rule that picks one solution.
//!
//! Along the circle of pitches a branch's feasibility can only change where some joint
//! meets a limit. Those critical pitches have closed forms (below); the circle is cut
//! there, each piece is tested at its middle by the direct position + pitch solve, and
//! neighbouring allowed pieces are merged. The arc ends are therefore exact to rounding.

use std::f64::consts::{PI, TAU};

use super::geometry::{angle_in_limits, InPlane, RrprGeometry, KINDS, UNIT_SLACK};
use super::solution::{Branch, BranchFamily, Family, LimitHit, Solution, Unreachable};
use crate::algo::ik::common::{wrap, LIMIT_SLACK};
use crate::error::{check_finite, Result};
use crate::lie::Vec3;
use crate::model::JointKind;

impl RrprGeometry {
    /// The pitches (joint pitch ψ of `branch`'s plane) at which some joint meets a limit:
    /// the family's feasibility can change only there. Extra points are harmless.
    fn critical_pitches(&self, r: f64, h: f64, out: &mut Vec<f64>) {
        let l3 = self.l3;
        let dist = r.hypot(h);
        let psi_p = h.atan2(r);
        let mut push_cos = |base: f64, c: f64| {
            if c.abs() <= 1.0 + UNIT_SLACK {
                let a = c.clamp(-1.0, 1.0).acos();
                out.push(base + a);
                out.push(base - a);
            }
        };
        // Slider: |e|² = D² + L3² − 2 L3 D cos(ψ − ψ_P) equals (L1 + limit)².
        if l3 * dist > 0.0 {
            for b in self.limits[2]
                .iter()
                .map(|q2| self.l1 + q2)
                .filter(|b| b.is_finite())
            {
                push_cos(psi_p, (dist * dist + l3 * l3 - b * b) / (2.0 * l3 * dist));
            }
        }
        // Where the elbow crosses the shoulder (|e| = 0, q1 jumps by π); only a target
        // L3 from the shoulder has such a pitch.
        if (dist - l3).abs() <= UNIT_SLACK * (1.0 + dist) {
            out.push(psi_p);
        }
        // Shoulder: the elbow on the ray at angle α, L3 sin(ψ − α) = D sin(ψ_P − α).
        let [lo1, hi1] = self.limits[1];
        if l3 > 0.0 && hi1 - lo1 < TAU {
            for alpha in [lo1, hi1] {
                let s = dist * (psi_p - alpha).sin() / l3;
                if s.abs() <= 1.0 + UNIT_SLACK {
                    let a = s.clamp(-1.0, 1.0).asin();
                    out.push(alpha + a);
                    out.push(alpha + PI - a);
                }
            }
        }
        // Elbow: q3 = β. The triangle shoulder–elbow–tool gives the boom length
        // d = −L3 cos β ± √(D² − L3² sin² β), then q1 = ψ_P − atan2(L3 sin β, d + L3 cos β).
        let [lo3, hi3] = self.limits[3];
        if hi3 - lo3 < TAU {
            for beta in [lo3, hi3] {
                let (sb, cb) = beta.sin_cos();
                let disc = dist * dist - l3 * l3 * sb * sb;
                if disc < -UNIT_SLACK * (1.0 + dist * dist) {
                    continue;
                }
                let root = disc.max(0.0).sqrt();
                for d in [-l3 * cb + root, -l3 * cb - root] {
                    if d >= 0.0 {
                        let q1 = psi_p - (l3 * sb).atan2(d + l3 * cb);
                        out.push(q1 + beta);
                    }
                }
            }
        }
    }

    /// The closed arcs of front-plane pitch φ that `branch` allows for a target at
    /// radius `rho`, height `h` above the shoulder.
    fn pitch_arcs(&self, branch: Branch, yaw: f64, rho: f64, h: f64) -> Vec<[f64; 2]> {
        let [lo, hi] = self.limits[0];
        let q0 = angle_in_limits(
            if branch == Branch::Front {
                yaw
            } else {
                yaw + PI
            },
            [lo, hi],
            f64::NAN,
        );
        if q0 < lo - LIMIT_SLACK || q0 > hi + LIMIT_SLACK {
            // The yaw is the same at every pitch: its limits shut out the whole branch.
            return Vec::new();
        }
        let near = [f64::NAN; 4];
        let feasible = |phi: f64| {
            self.branch_solution(branch, InPlane { yaw, rho, h }, phi, &near)
                .within_limits()
        };
        let to_front = |psi: f64| match branch {
            Branch::Front => psi,
            Branch::Back => PI - psi,
        };
        let r = if branch == Branch::Front { rho } else { -rho };
        let mut crit = Vec::with_capacity(16);
        self.critical_pitches(r, h, &mut crit);
        let mut crit: Vec<f64> = crit.into_iter().map(|psi| wrap(to_front(psi))).collect();
        crit.sort_by(f64::total_cmp);
        crit.dedup_by(|a, b| (*a - *b).abs() < 1e-15);
        arcs_between(&crit, feasible)
    }

    /// Both branches' allowed pitch arcs.
    fn branch_families(&self, yaw: f64, rho: f64, h: f64) -> [BranchFamily; 2] {
        Branch::BOTH.map(|branch| BranchFamily {
            branch,
            yaw: if branch == Branch::Front {
                yaw
            } else {
                wrap(yaw + PI)
            },
            pitch_intervals: self.pitch_arcs(branch, yaw, rho, h),
        })
    }

    /// Position only → the one-parameter family over the tool pitch, per branch, and one
    /// solution picked by this rule: with `near`, keep near's side of the base and its
    /// tool pitch if the limits allow, else the nearest allowed pitch on that side (the
    /// other side if near's has none); without `near`, the middle of the widest allowed
    /// arc (front first on a tie), which keeps the most pitch margin on both sides.
    ///
    /// ```
    /// use nutarm_core::algo::ik::rrpr::RrprGeometry;
    /// use nutarm_core::build::{nut_arm, NutArmParams};
    /// let g = RrprGeometry::from_model(&nut_arm(&NutArmParams::default())?)?;
    /// let f = g.family([1.2, 0.3, 1.0], None)?;
    /// let q = f.pick.expect("reachable").q;
    /// let p = g.fk(&q).trans;
    /// assert!((p[0] - 1.2).abs() < 1e-12 && (p[1] - 0.3).abs() < 1e-12);
    /// assert!(g.family([3.0, 0.0, 0.5], None)?.reason.unwrap().to_string().starts_with("beyond the outer reach"));
    /// # Ok::<(), nutarm_core::Error>(())
    /// ```
    pub fn family(&self, p: Vec3, near: Option<&[f64; 4]>) -> Result<Family> {
        check_finite("target", &p)?;
        if let Some(n) = near {
            check_finite("q_near", n)?;
        }
        let (yaw, yaw_free, rho) = self.yaw_of(p, near.map(|n| n[0]));
        let h = p[2] - self.l0;
        let branches = self.branch_families(yaw, rho, h);
        let choice = match near {
            Some(n) => pick_near(&branches, n),
            None => pick_widest(&branches),
        };
        let near_q = near.copied().unwrap_or([f64::NAN; 4]);
        let pick = choice.map(|(k, phi)| {
            self.branch_solution(Branch::BOTH[k], InPlane { yaw, rho, h }, phi, &near_q)
        });
        let reason = match pick {
            Some(_) => None,
            None => Some(self.family_reason(rho, h, yaw)),
        };
        Ok(Family {
            branches,
            yaw_free,
            pick,
            reason,
        })
    }

    /// One solution per branch that has any, for showing the family: the pick on its
    /// own branch, each other branch at the middle of its widest pitch arc.
    pub fn branch_representatives(
        &self,
        p: Vec3,
        family: &Family,
        near: Option<&[f64; 4]>,
    ) -> Result<Vec<Solution>> {
        let mut shown = Vec::with_capacity(2);
        for (k, f) in family.branches.iter().enumerate() {
            let widest = f
                .pitch_intervals
                .iter()
                .max_by(|a, b| (a[1] - a[0]).total_cmp(&(b[1] - b[0])));
            match (family.pick, widest) {
                (Some(s), _) if s.branch == f.branch => shown.push(s),
                (_, Some(&[from, to])) => {
                    let s = self.solve_with_pitch(p, 0.5 * (from + to), near)?;
                    shown.push(s.solutions[k]);
                }
                _ => {}
            }
        }
        Ok(shown)
    }

    /// Why a position has no solution: out of reach, or the joint whose limits alone
    /// stand in the way (found by relaxing one joint at a time).
    fn family_reason(&self, rho: f64, h: f64, yaw: f64) -> Unreachable {
        if let Some(r) = self.reach_reason(rho.hypot(h)) {
            return r;
        }
        let near = [f64::NAN; 4];
        let relaxed = |joints: &[usize]| {
            let mut g = self.clone();
            for &j in joints {
                g.limits[j] = [f64::NEG_INFINITY, f64::INFINITY];
            }
            g
        };
        for joint in [0, 1, 3, 2] {
            let g = relaxed(&[joint]);
            if let Some((k, phi)) = pick_widest(&g.branch_families(yaw, rho, h)) {
                let s = g.branch_solution(Branch::BOTH[k], InPlane { yaw, rho, h }, phi, &near);
                let [lower, upper] = self.limits[joint];
                let value = if KINDS[joint] == JointKind::Revolute {
                    angle_in_limits(s.q[joint], [lower, upper], f64::NAN)
                } else {
                    s.q[joint]
                };
                return Unreachable::Blocked(LimitHit {
                    joint,
                    value,
                    lower,
                    upper,
                });
            }
        }
        // No single joint is to blame: report the first one violated with every
        // revolute joint free.
        let g = relaxed(&[0, 1, 3]);
        let hit = pick_widest(&g.branch_families(yaw, rho, h)).and_then(|(k, phi)| {
            self.branch_solution(Branch::BOTH[k], InPlane { yaw, rho, h }, phi, &near)
                .blocked
        });
        match hit {
            Some(hit) => Unreachable::Blocked(hit),
            // Only the slider is left: the target is at the edge of reach, within the
            // reach test's slack; name the nearer edge.
            None => {
                let ((inner, outer), distance) = (self.reach(), rho.hypot(h));
                if (distance - outer).abs() <= (distance - inner).abs() {
                    Unreachable::BeyondOuterReach {
                        distance,
                        reach: outer,
                    }
                } else {
                    Unreachable::InsideInnerReach {
                        distance,
                        reach: inner,
                    }
                }
            }
        }
    }
}

/// Splits the circle at the sorted points `crit` ⊂ [−π, π) and returns the closed arcs
/// on which `feasible` holds, merged where they touch. An isolated feasible point (a
/// target at the edge of reach) is kept as a zero-length arc.
fn arcs_between(crit: &[f64], feasible: impl Fn(f64) -> bool) -> Vec<[f64; 2]> {
    if crit.is_empty() {
        return if feasible(0.0) {
            vec![[-PI, PI]]
        } else {
            Vec::new()
        };
    }
    let n = crit.len();
    // Arc k runs from crit[k] to crit[k + 1] (the last one wraps round to crit[0] + 2π).
    let ends = |k: usize| {
        (
            crit[k],
            if k + 1 < n {
                crit[k + 1]
            } else {
                crit[0] + TAU
            },
        )
    };
    let open: Vec<bool> = (0..n)
        .map(|k| {
            let (a, b) = ends(k);
            feasible(0.5 * (a + b))
        })
        .collect();
    if open.iter().all(|&f| f) {
        return vec![[-PI, PI]];
    }
    let mut arcs: Vec<[f64; 2]> = Vec::new();
    // Walk once round from just after an infeasible arc, so that every run of feasible
    // arcs ends inside the walk; angles are unwrapped along the way.
    let start = open.iter().position(|&f| !f).unwrap_or(0);
    let mut run: Option<[f64; 2]> = None;
    for step in 1..=n {
        let k = (start + step) % n;
        let turn = if start + step >= n { TAU } else { 0.0 };
        let (a, b) = ends(k);
        let (a, b) = (a + turn, b + turn);
        if open[k] {
            run = Some(match run {
                Some([from, _]) => [from, b],
                None => [a, b],
            });
        } else if let Some(arc) = run.take() {
            arcs.push(arc);
        } else if feasible(a) {
            // Both arcs next to this point are infeasible, the point itself is not.
            arcs.push([a, a]);
        }
    }
    for arc in &mut arcs {
        let from = wrap(arc[0]);
        *arc = [from, from + (arc[1] - arc[0])];
    }
    arcs.sort_by(|x, y| x[0].total_cmp(&y[0]));
    arcs
}

/// The point of the arcs nearest `phi` on the circle.
pub(super) fn nearest_in_arcs(arcs: &[[f64; 2]], phi: f64) -> f64 {
    let mut best = (f64::INFINITY, phi);
    for &[from, to] in arcs {
        let t = from + (phi - from).rem_euclid(TAU);
        if t <= to {
            return phi;
        }
        for end in [from, to] {
            let d = wrap(phi - end).abs();
            if d < best.0 {
                best = (d, end);
            }
        }
    }
    wrap(best.1)
}

/// The middle of the widest arc over both branches: (branch index, φ).
fn pick_widest(branches: &[BranchFamily; 2]) -> Option<(usize, f64)> {
    let mut best: Option<(f64, usize, f64)> = None;
    for (k, b) in branches.iter().enumerate() {
        for &[from, to] in &b.pitch_intervals {
            let width = to - from;
            if best.map_or(true, |(w, _, _)| width > w) {
                best = Some((width, k, wrap(0.5 * (from + to))));
            }
        }
    }
    best.map(|(_, k, phi)| (k, phi))
}

/// near's side of the base (the branch whose yaw is nearer near's q0) and near's tool
/// pitch, moved to the nearest allowed pitch if need be.
fn pick_near(branches: &[BranchFamily; 2], near: &[f64; 4]) -> Option<(usize, f64)> {
    let side = |k: usize| wrap(near[0] - branches[k].yaw).abs();
    let first = if side(0) <= side(1) { 0 } else { 1 };
    let k = [first, 1 - first]
        .into_iter()
        .find(|&k| !branches[k].pitch_intervals.is_empty())?;
    let joint_pitch = near[1] + near[3];
    // near's tool axis elevation, as a front-plane pitch of the side it is on.
    let phi = if first == 0 {
        joint_pitch
    } else {
        PI - joint_pitch
    };
    Some((k, nearest_in_arcs(&branches[k].pitch_intervals, wrap(phi))))
}
