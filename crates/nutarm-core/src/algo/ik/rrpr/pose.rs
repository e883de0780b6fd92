//! The nut arm's closed form for a full pose: the exact solution when the arm reaches
//! the pose, else the position with the nearest reachable orientation.

use std::f64::consts::PI;

use super::family::nearest_in_arcs;
use super::geometry::{direction_sin_cos, InPlane, Pitch, RrprGeometry};
use super::solution::{Branch, PoseSolution, Solution};
use crate::algo::ik::common::{check_target_pose, robust_norm};
use crate::error::Result;
use crate::lie::{log_so3, norm, rot_t_mul, Mat3, Se3};

impl RrprGeometry {
    /// Full pose → the solution that reaches the position with the orientation nearest
    /// the target's. The reachable orientations are Rz(q0) R₋y(ψ); with q0 fixed by the
    /// position, tr(R₋y(ψ)ᵀ R0) with R0 = Rz(q0)ᵀ R* is c (R0₀₀ + R0₂₂) + s (R0₂₀ − R0₀₂) + R0₁₁,
    /// a sinusoid in ψ peaking at ψ* = atan2(R0₂₀ − R0₀₂, R0₀₀ + R0₂₂) and falling with
    /// the distance from it, so the best allowed pitch is ψ* or the nearest arc end.
    /// On the base axis q0 is free too and is read from the tool's y axis.
    ///
    /// ```
    /// use nutarm_core::algo::ik::rrpr::RrprGeometry;
    /// use nutarm_core::build::{nut_arm, NutArmParams};
    /// let g = RrprGeometry::from_model(&nut_arm(&NutArmParams::default())?)?;
    /// let q = [0.4, 0.3, 0.5, -0.2];
    /// let r = g.solve_pose(&g.fk(&q), None)?;
    /// let got = r.solution.expect("reachable").q;
    /// assert!(got.iter().zip(&q).all(|(a, b)| (a - b).abs() < 1e-9));
    /// # Ok::<(), nutarm_core::Error>(())
    /// ```
    pub fn solve_pose(&self, target: &Se3, near: Option<&[f64; 4]>) -> Result<PoseSolution> {
        check_target_pose(target)?;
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
            let s = self.branch_solution(bf.branch, InPlane { yaw, rho, h }, phi, &near_q);
            let err = norm(log_so3(&rot_t_mul(&self.fk(&s.q).rot, r)));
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
        if ys * ys + yc * yc < 0.25 {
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
        let (sin, cos) = direction_sin_cos(ps, pc);
        let at = InPlane {
            yaw,
            rho: radius,
            h,
        };
        let pitch = Pitch { phi: psi, sin, cos };
        let mut s = self.branch_solution_trig(Branch::Front, at, pitch, &near_q);
        let (_, yaw_free, _) = self.yaw_of(p, Some(yaw));
        if radius < 0.0 && !yaw_free {
            s.branch = Branch::Back;
        }
        let reached = self.fk(&s.q);
        let dp = norm(crate::lie::vec_sub(reached.trans, p));
        let dr = norm(log_so3(&rot_t_mul(&reached.rot, r)));
        let size = 1.0 + robust_norm(p);
        (s.within_limits() && dp <= 1e-9 * size && dr <= 1e-9).then_some(PoseSolution {
            solution: Some(s),
            orientation_error: dr,
            yaw_free,
            reason: None,
        })
    }
}

/// Rz(yaw)ᵀ R.
fn rz_t_mul(yaw: f64, r: &Mat3) -> Mat3 {
    rz_t_mul_trig(yaw.sin_cos(), r)
}

/// Rz(yaw)ᵀ R from (sin yaw, cos yaw).
fn rz_t_mul_trig((s, c): (f64, f64), r: &Mat3) -> Mat3 {
    let rz = [[c, -s, 0.0], [s, c, 0.0], [0.0, 0.0, 1.0]];
    rot_t_mul(&rz, r)
}
