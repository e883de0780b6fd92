//! Rigid-body dynamics of the chain, from the bodies on its links (`Model::bodies`):
//!
//!   τ = M(q) q̈ + C(q, q̇) q̇ + g(q) + J(q)ᵀ F
//!
//! with τ the joint efforts (N·m, N for prismatic joints), g(q) the efforts that hold
//! the arm against gravity (`statics::gravity_torques`) and F an optional wrench that
//! the tool applies to its environment (the statics convention). Gravity is a vector
//! in m/s², e.g. (0, 0, −9.81). Prismatic and helical joints enter through their unit
//! twists like revolute ones.
//!
//! - `inverse_dynamics`: recursive Newton–Euler (`rnea`);
//! - `mass_matrix`: composite rigid body algorithm (`crba`);
//! - `nonlinear_effects`: C(q, q̇) q̇ + g(q), Newton–Euler at q̈ = 0;
//! - `coriolis_matrix`: C(q, q̇) with Ṁ − 2C skew-symmetric (`coriolis`);
//! - `forward_dynamics`: articulated body algorithm (`aba`).

mod aba;
pub mod batch;
mod coriolis;
mod crba;
mod rnea;
mod spatial;
pub mod wrenches;

pub(crate) use aba::aba_unchecked;
pub(crate) use coriolis::coriolis_unchecked;
pub(crate) use crba::crba_unchecked;
pub(crate) use rnea::rnea_unchecked;

use super::fk::fk_unchecked;
use super::jacobian::Frame;
use crate::error::{check_count, check_finite, Counted, Error, Result};
use crate::lie::{Se3, Vec3, Wrench};
use crate::model::Model;

/// A wrench (m, f) that the tool applies to its environment, expressed in `frame` as
/// for the Jacobian of that name.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct ToolWrench {
    pub wrench: [f64; 6],
    pub frame: Frame,
}

/// Checks `q`, every other per-joint input (named by `what`) and `g`, and that the
/// output holds `per_joint` values per joint (1 for efforts, dof for a matrix).
fn check(
    model: &Model,
    q: &[f64],
    inputs: &[(&str, &[f64])],
    g: Vec3,
    out: usize,
    per_joint: usize,
) -> Result<()> {
    model.check_q(q)?;
    for (what, values) in inputs {
        model.check_len(what, values.len())?;
        check_finite(what, values)?;
    }
    check_finite("g", &g)?;
    let n = model.dof();
    check_count(
        "the output",
        out,
        n * per_joint,
        Counted::PerJoint { per_joint },
    )
}

/// τ = M q̈ + C q̇ + g(q) (+ Jᵀ F with a tool wrench) into `out` (dof values).
pub fn inverse_dynamics(
    model: &Model,
    q: &[f64],
    qd: &[f64],
    qdd: &[f64],
    g: Vec3,
    tool: Option<ToolWrench>,
    out: &mut [f64],
) -> Result<()> {
    check(model, q, &[("qd", qd), ("qdd", qdd)], g, out.len(), 1)?;
    if let Some(t) = &tool {
        check_finite("wrench", &t.wrench)?;
    }
    inverse_dynamics_unchecked(model, q, qd, qdd, g, tool.as_ref(), out);
    Ok(())
}

pub(crate) fn inverse_dynamics_unchecked(
    model: &Model,
    q: &[f64],
    qd: &[f64],
    qdd: &[f64],
    g: Vec3,
    tool: Option<&ToolWrench>,
    out: &mut [f64],
) {
    let tip = tool.map_or(Wrench::default(), |t| tip_wrench(model, q, t));
    rnea_unchecked(model, q, qd, qdd, g, tip, out);
}

/// The tool's wrench F in the last link's frame, where the RNEA's inward pass takes
/// it: carried inward with the links' own, it adds Jᵀ F to the efforts.
pub(crate) fn tip_wrench(model: &Model, q: &[f64], tool: &ToolWrench) -> Wrench {
    let w = Wrench::from_array(tool.wrench);
    let in_tool = match tool.frame {
        Frame::Body => w,
        Frame::Space => fk_unchecked(model, q).inverse().act_wrench(w),
        // Base axes at the tool's origin: only the rotation separates it from the tool's.
        Frame::World => {
            let r = fk_unchecked(model, q).rot;
            Se3::from_rotation(r).inverse().act_wrench(w)
        }
    };
    model.tool().act_wrench(in_tool)
}

/// The joint-space mass matrix M(q), dof × dof row-major into `out`.
pub fn mass_matrix(model: &Model, q: &[f64], out: &mut [f64]) -> Result<()> {
    check(model, q, &[], [0.0; 3], out.len(), model.dof())?;
    crba_unchecked(model, q, out);
    Ok(())
}

/// C(q, q̇) q̇ + g(q) into `out` (dof values).
pub fn nonlinear_effects(
    model: &Model,
    q: &[f64],
    qd: &[f64],
    g: Vec3,
    out: &mut [f64],
) -> Result<()> {
    check(model, q, &[("qd", qd)], g, out.len(), 1)?;
    nonlinear_effects_unchecked(model, q, qd, g, out);
    Ok(())
}

pub(crate) fn nonlinear_effects_unchecked(
    model: &Model,
    q: &[f64],
    qd: &[f64],
    g: Vec3,
    out: &mut [f64],
) {
    crate::algo::scratch::with_scratch(model.dof(), 0.0, |zero| {
        rnea_unchecked(model, q, qd, zero, g, Wrench::default(), out)
    });
}

/// The Coriolis matrix C(q, q̇), dof × dof row-major into `out`.
pub fn coriolis_matrix(model: &Model, q: &[f64], qd: &[f64], out: &mut [f64]) -> Result<()> {
    check(model, q, &[("qd", qd)], [0.0; 3], out.len(), model.dof())?;
    coriolis_unchecked(model, q, qd, out);
    Ok(())
}

/// q̈ = M⁻¹ (τ − C q̇ − g(q)) into `out` (dof values). Fails if a joint moves no mass
/// (the mass matrix is singular there).
pub fn forward_dynamics(
    model: &Model,
    q: &[f64],
    qd: &[f64],
    tau: &[f64],
    g: Vec3,
    out: &mut [f64],
) -> Result<()> {
    check(model, q, &[("qd", qd), ("tau", tau)], g, out.len(), 1)?;
    aba_unchecked(model, q, qd, tau, g, out);
    check_accelerations(model, out, None)
}

/// The error for a non-finite acceleration: the mass matrix is singular there.
pub(crate) fn check_accelerations(model: &Model, qdd: &[f64], row: Option<usize>) -> Result<()> {
    match qdd.iter().position(|v| !v.is_finite()) {
        None => Ok(()),
        Some(index) => Err(Error::SingularMassMatrix {
            row,
            index,
            joint: model.joints()[index].name.clone(),
        }),
    }
}
