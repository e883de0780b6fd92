//! How far the tool gives under a wrench: the joints' and the links' compliance.
//!
//! The tool applies F to its environment (the statics convention), so the structure
//! carries the reaction −F and the tool's small displacement is δ = −C F, with
//!
//!   C = J K⁻¹ Jᵀ + Σ_beams C_beam
//!
//! (machining-robot practice: the joints' springs K and each link's own compliance in
//! series; small deflections of a serial chain add). A beam is a straight tube from
//! its root to its tip carrying the load at its tip as a cantilever (Euler–Bernoulli
//! bending, Saint-Venant torsion, axial stretch):
//!
//!   θ = m∥ L/(GJ) + m⊥ L/(EI) + L²/(2EI) (x̂ × f),
//!   δ = f∥ L/(EA) + f⊥ L³/(3EI) + L²/(2EI) (m × x̂),
//!
//! for the load (m, f) about its tip and x̂ the unit direction from root to tip; the
//! part of the chain beyond the tip moves rigidly with it. Gravity's own sag is not
//! included: the deflection is the load's.

use super::batch::{run_rows, Rows};
use super::dynamics::batch::{check_wrench, PerRow};
use super::fk::walk;
use super::jacobian::{space_columns, to_frame, Frame};
use super::out::Out;
use super::scratch::with_scratch;
use crate::error::{check_count, check_finite, Counted, Result};
use crate::lie::{cross, dot, norm, Se3, Twist, Vec3};
use crate::model::{Beam, BeamEnd, Model};

/// The tool's small displacement twist (δθ, δp) under the wrench F = (m, f) that it
/// applies to its environment, both in `frame` as for the Jacobian of that name
/// (`world`: rotation and the tool origin's displacement in base axes). Rigid joints
/// (stiffness ∞) and links without a beam do not give.
///
/// ```
/// use nutarm_core::algo::{compliance::deflection, Frame};
/// use nutarm_core::build::{nut_arm, NutArmParams};
/// let arm = nut_arm(&NutArmParams::default())?.with_joint_stiffness(vec![1e4; 4])?;
/// let d = deflection(&arm, &[0.0; 4], [0.0, 0.0, 0.0, 0.0, 0.0, 10.0], Frame::World)?;
/// assert!(d[5] < 0.0); // pushing up on the work, the tool sinks
/// # Ok::<(), nutarm_core::Error>(())
/// ```
pub fn deflection(model: &Model, q: &[f64], wrench: [f64; 6], frame: Frame) -> Result<[f64; 6]> {
    model.check_q(q)?;
    check_finite("wrench", &wrench)?;
    Ok(deflection_unchecked(model, q, wrench, frame))
}

/// The 6 × 6 compliance C in `frame` (row-major), δ = −C F: the deflection per unit
/// of each wrench component.
pub fn compliance(model: &Model, q: &[f64], frame: Frame, out: &mut [f64]) -> Result<()> {
    model.check_q(q)?;
    check_count(
        "the output",
        out.len(),
        36,
        Counted::Has {
            whole: "a compliance",
            parts: "values (6 × 6)",
        },
    )?;
    for c in 0..6 {
        let mut unit = [0.0; 6];
        unit[c] = -1.0;
        let d = deflection_unchecked(model, q, unit, frame);
        (0..6).for_each(|r| out[6 * r + c] = d[r]);
    }
    Ok(())
}

/// `deflection` per row: `wrench` (6 values per row, or one for every row) in `frame`,
/// 6 values per row.
pub fn deflection_batch<'o>(
    model: &Model,
    rows: &Rows<'_>,
    wrench: &PerRow<'_>,
    frame: Frame,
    out: impl Into<Out<'o>>,
) -> Result<()> {
    check_wrench(wrench)?;
    run_rows(model, rows, out, 6, |r, q, o| {
        let w = std::array::from_fn(|k| wrench.row(r)[k]);
        o.copy_from_slice(&deflection_unchecked(model, q, w, frame));
    })
}

pub(crate) fn deflection_unchecked(
    model: &Model,
    q: &[f64],
    wrench: [f64; 6],
    frame: Frame,
) -> [f64; 6] {
    let n = model.dof();
    with_scratch(n, Twist::default(), |cols| {
        with_scratch(n + 1, Se3::IDENTITY, |links| {
            walk(model, q, |i, t, _| links[i + 1] = *t);
            let tool = space_columns(model, q, cols);
            let load = world_load(&tool, wrench, frame);
            let (mut out, tool_inv) = (Twist::default(), tool.inverse());
            // The joints: each gives τ_i / k_i along its own twist.
            for (col, k) in cols.iter().zip(model.joint_stiffness()) {
                let col = to_frame(*col, Frame::World, &tool, &tool_inv);
                let turn = col.power(load) / k;
                out.w = add(out.w, scale(turn, col.w));
                out.v = add(out.v, scale(turn, col.v));
            }
            for beam in model.beams() {
                let d = beam_deflection(beam, links, &tool, &load);
                out.w = add(out.w, d.w);
                out.v = add(out.v, d.v);
            }
            from_world(&tool, out, frame).to_array()
        })
    })
}

/// The structure's load −F at the tool origin in base axes, from F given in `frame`.
fn world_load(tool: &Se3, wrench: [f64; 6], frame: Frame) -> crate::lie::Wrench {
    let w = crate::lie::Wrench::from_array(wrench.map(|c| -c));
    match frame {
        Frame::World => w,
        // About the base origin → about the tool origin: m − p × f.
        Frame::Space => crate::lie::Wrench {
            m: sub(w.m, cross(tool.trans, w.f)),
            f: w.f,
        },
        Frame::Body => crate::lie::Wrench {
            m: tool.act_vector(w.m),
            f: tool.act_vector(w.f),
        },
    }
}

/// A world-frame displacement twist (tool origin, base axes) in `frame`.
fn from_world(tool: &Se3, d: Twist, frame: Frame) -> Twist {
    match frame {
        Frame::World => d,
        // The space twist's v is the motion of the point at the base origin.
        Frame::Space => Twist {
            w: d.w,
            v: add(d.v, cross(tool.trans, d.w)),
        },
        Frame::Body => {
            let inv = tool.inverse();
            Twist {
                w: inv.act_vector(d.w),
                v: inv.act_vector(d.v),
            }
        }
    }
}

/// The tool's displacement (world frame) from one beam bent by the load at its tip.
fn beam_deflection(beam: &Beam, links: &[Se3], tool: &Se3, load: &crate::lie::Wrench) -> Twist {
    let at = |e: &BeamEnd| links[e.link].act_point(e.point);
    let (root, tip) = (at(&beam.root), at(&beam.tip));
    let axis = sub(tip, root);
    let length = norm(axis);
    if length < 1e-12 {
        return Twist::default(); // a slider drawn in: no exposed length
    }
    let x = scale(1.0 / length, axis);
    let s = &beam.section;
    let (ei, ea, gj) = (
        s.youngs_modulus * s.second_moment(),
        s.youngs_modulus * s.area(),
        s.shear_modulus * s.torsion_constant(),
    );
    let lever = sub(tool.trans, tip);
    let m = add(load.m, cross(lever, load.f)); // the load's moment about the tip
    let f = load.f;
    let (m_axial, f_axial) = (scale(dot(m, x), x), scale(dot(f, x), x));
    let (m_bend, f_bend) = (sub(m, m_axial), sub(f, f_axial));
    let l = length;
    let couple = l * l / (2.0 * ei);
    let theta = add(
        add(scale(l / gj, m_axial), scale(l / ei, m_bend)),
        scale(couple, cross(x, f)),
    );
    let delta = add(
        add(
            scale(l / ea, f_axial),
            scale(l.powi(3) / (3.0 * ei), f_bend),
        ),
        scale(couple, cross(m, x)),
    );
    // Everything beyond the tip turns with it: the tool origin moves θ × lever more.
    Twist {
        w: theta,
        v: add(delta, cross(theta, lever)),
    }
}

fn add(a: Vec3, b: Vec3) -> Vec3 {
    crate::lie::vec_add(a, b)
}

fn sub(a: Vec3, b: Vec3) -> Vec3 {
    crate::lie::vec_sub(a, b)
}

fn scale(s: f64, a: Vec3) -> Vec3 {
    [s * a[0], s * a[1], s * a[2]]
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::build::{nut_arm, NutArmParams};
    use crate::model::TubeSection;

    const STEEL: TubeSection = TubeSection {
        outer_diameter: 0.05,
        inner_diameter: 0.04,
        youngs_modulus: 210e9,
        shear_modulus: 81e9,
    };

    /// A rigid arm with one beam, the forearm at q = 0: straight along +x from the
    /// elbow to the tool, L = L3 = 0.5 m.
    fn forearm_only() -> Model {
        let arm = nut_arm(&NutArmParams::default()).unwrap();
        let beam = Beam {
            name: "forearm".into(),
            root: BeamEnd {
                link: 4,
                point: [0.0; 3],
            },
            tip: BeamEnd {
                link: 4,
                point: [0.5, 0.0, 0.0],
            },
            section: STEEL,
        };
        let frames = {
            let mut f = [Se3::IDENTITY; 5];
            crate::algo::fk_frames(&arm, &[0.0; 4], &mut f).unwrap();
            f
        };
        // The elbow's frame origin, to place the beam's root there whatever the frame.
        let elbow_inv = frames[3].inverse();
        let root = elbow_inv.act_point([1.1, 0.0, 0.5]);
        let tip = elbow_inv.act_point([1.6, 0.0, 0.5]);
        let beam = Beam {
            root: BeamEnd {
                point: root,
                ..beam.root
            },
            tip: BeamEnd {
                point: tip,
                ..beam.tip
            },
            ..beam
        };
        arm.with_beams(vec![beam]).unwrap()
    }

    /// δ = F L³ / 3EI, θ = F L² / 2EI for a tip force; θ = T L / GJ for a torque.
    #[test]
    fn single_beam_is_a_cantilever() {
        let arm = forearm_only();
        let (l, ei, gj): (f64, f64, f64) = (
            0.5,
            210e9 * STEEL.second_moment(),
            81e9 * STEEL.torsion_constant(),
        );
        // The tool pushes down on the work with 100 N: the work pushes it up.
        let d = deflection(
            &arm,
            &[0.0; 4],
            [0.0, 0.0, 0.0, 0.0, 0.0, -100.0],
            Frame::World,
        )
        .unwrap();
        let want = 100.0 * l.powi(3) / (3.0 * ei);
        assert!(
            (d[5] - want).abs() < 1e-12 * want.max(1.0) + 1e-15,
            "{d:?} vs {want}"
        );
        // Bending up about −y: θ_y = −F L² / 2EI.
        let slope = 100.0 * l * l / (2.0 * ei);
        assert!((d[1] + slope).abs() < 1e-15, "{d:?} vs {slope}");
        // A 20 N·m moment about the forearm's axis on the work: the tool turns back.
        let t = deflection(
            &arm,
            &[0.0; 4],
            [20.0, 0.0, 0.0, 0.0, 0.0, 0.0],
            Frame::World,
        )
        .unwrap();
        let twist = 20.0 * l / gj;
        assert!((t[0] + twist).abs() < 1e-15, "{t:?} vs {twist}");
        assert!(t[1..].iter().all(|c| c.abs() < 1e-15), "{t:?}");
    }

    /// The compliance is symmetric (a potential's Hessian inverse) in every frame.
    #[test]
    fn compliance_is_symmetric() {
        let arm = forearm_only()
            .with_joint_stiffness(vec![2e4, 3e4, 1e6, 5e3])
            .unwrap();
        let q = [0.3, 0.5, 0.4, -0.7];
        for frame in [Frame::Space, Frame::Body, Frame::World] {
            let mut c = [0.0; 36];
            compliance(&arm, &q, frame, &mut c).unwrap();
            let scale = c.iter().fold(0.0f64, |a, v| a.max(v.abs()));
            for r in 0..6 {
                for k in 0..6 {
                    let diff = (c[6 * r + k] - c[6 * k + r]).abs();
                    assert!(diff < 1e-12 * scale, "{frame:?} {r} {k}: {diff}");
                }
            }
        }
    }
}
