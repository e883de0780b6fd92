//! Statics by virtual work: τ = Jᵀ F.
//!
//! F is the wrench (m, f) that the tool applies to its environment, so τ are the
//! joint efforts (N·m for revolute and helical joints, N for prismatic) that the
//! motors supply to hold it.

use super::fk::walk;
use super::jacobian::{space_columns, to_frame, Frame};
use super::scratch::with_scratch;
use crate::error::{check_finite, Result};
use crate::lie::{dot, Se3, Twist, Vec3, Wrench};
use crate::model::Model;

/// τ = J(q)ᵀ F for a wrench F = (m, f) expressed in `frame`, into `out` (dof values).
pub fn joint_torques(
    model: &Model,
    q: &[f64],
    wrench: [f64; 6],
    frame: Frame,
    out: &mut [f64],
) -> Result<()> {
    model.check_q(q)?;
    model.check_len("the output", out.len())?;
    check_finite("wrench", &wrench)?;
    joint_torques_unchecked(model, q, wrench, frame, out);
    Ok(())
}

pub(crate) fn joint_torques_unchecked(
    model: &Model,
    q: &[f64],
    wrench: [f64; 6],
    frame: Frame,
    out: &mut [f64],
) {
    let w = Wrench::from_array(wrench);
    with_scratch(model.dof(), Twist::default(), |cols| {
        let tool = space_columns(model, q, cols);
        let tool_inv = tool.inverse();
        for (tau, col) in out.iter_mut().zip(cols.iter()) {
            *tau = to_frame(*col, frame, &tool, &tool_inv).power(w);
        }
    });
}

/// The joint efforts that hold the point masses still against gravity `g` (m/s², a
/// vector, e.g. (0, 0, −9.81)): τ = Σ_k J_kᵀ (−m_k g), which is ∂V/∂q for the
/// potential V = −Σ m_k g · p_k.
///
/// Each mass's wrench is summed into its link, the sums run from the tip back, and
/// joint i feels everything outboard of it: τ_i = S_i · Σ_{k > i} W_k.
///
/// ```
/// use nutarm_core::build::{nut_arm, NutArmParams};
/// let arm = nut_arm(&NutArmParams::default())?;
/// let mut tau = [0.0; 4];
/// nutarm_core::algo::gravity_torques(&arm, &[0.0; 4], [0.0, 0.0, -9.81], &mut tau)?;
/// assert_eq!(tau[0], 0.0); // gravity pulls along the yaw axis
/// # Ok::<(), nutarm_core::Error>(())
/// ```
pub fn gravity_torques(model: &Model, q: &[f64], g: Vec3, out: &mut [f64]) -> Result<()> {
    model.check_q(q)?;
    model.check_len("the output", out.len())?;
    check_finite("g", &g)?;
    gravity_torques_unchecked(model, q, g, out);
    Ok(())
}

pub(crate) fn gravity_torques_unchecked(model: &Model, q: &[f64], g: Vec3, out: &mut [f64]) {
    let n = model.dof();
    with_scratch(n, Twist::default(), |cols| {
        with_scratch(n, Se3::IDENTITY, |link_frames| {
            with_scratch(n, Wrench::default(), |outboard| {
                walk(model, q, |i, t, joint| {
                    cols[i] = t.act_twist(joint.unit_twist());
                    link_frames[i] = *t;
                });
                // outboard[i] gathers the wrenches of masses on link i + 1, then beyond.
                for m in model.masses().iter().filter(|m| m.link > 0) {
                    let p = link_frames[m.link - 1].act_point(m.com);
                    let hold = [-m.mass * g[0], -m.mass * g[1], -m.mass * g[2]];
                    outboard[m.link - 1] = outboard[m.link - 1] + Wrench::of_force_at(p, hold);
                }
                for i in (0..n.saturating_sub(1)).rev() {
                    outboard[i] = outboard[i] + outboard[i + 1];
                }
                for ((tau, col), w) in out.iter_mut().zip(cols.iter()).zip(outboard.iter()) {
                    *tau = col.power(*w);
                }
            })
        })
    });
}

/// The potential energy V = −Σ m g · p of the point masses at `q` (J); its gradient
/// is `gravity_torques`.
///
/// ```
/// use nutarm_core::build::{nut_arm, NutArmParams};
/// let arm = nut_arm(&NutArmParams::default())?;
/// let v = nutarm_core::algo::potential_energy(&arm, &[0.0; 4], [0.0, 0.0, -9.81])?;
/// assert!((v - 0.2 * 9.81 * 0.5).abs() < 1e-12); // 0.2 kg, all at height L0
/// # Ok::<(), nutarm_core::Error>(())
/// ```
pub fn potential_energy(model: &Model, q: &[f64], g: Vec3) -> Result<f64> {
    model.check_q(q)?;
    check_finite("g", &g)?;
    Ok(potential_energy_unchecked(model, q, g))
}

pub(crate) fn potential_energy_unchecked(model: &Model, q: &[f64], g: Vec3) -> f64 {
    let mut v = 0.0;
    for_each_mass_position(model, q, |k, p| v -= model.masses()[k].mass * dot(g, p));
    v
}

/// Calls `f(k, p)` with the base-frame position p of every point mass k at q.
pub(crate) fn for_each_mass_position(model: &Model, q: &[f64], mut f: impl FnMut(usize, Vec3)) {
    with_scratch(model.dof(), Se3::IDENTITY, |links| {
        walk(model, q, |i, t, _| links[i] = *t);
        for (k, m) in model.masses().iter().enumerate() {
            let p = if m.link == 0 {
                model.base().act_point(m.com)
            } else {
                links[m.link - 1].act_point(m.com)
            };
            f(k, p);
        }
    })
}
