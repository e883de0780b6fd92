//! Any chain → URDF text that `from_urdf` (and urdfdom, hence Pinocchio) reads back
//! to the same kinematics and statics.
//!
//! Links are `link0` (the base) … `linkN`, then a fixed joint to a `tool` link that
//! carries the tool frame, so the default chain (root to the single leaf) is the arm.
//! The bodies on one link merge into one inertial at their centre of mass (see
//! `dynamics`), effort and velocity limits go into `<limit>`.
//! URDF has no helical joint and no infinite limit: a helical joint is an error, a
//! revolute joint without limits becomes continuous, and an unbounded side of any
//! other limit is written as ±f64::MAX.

mod dynamics;

use crate::error::{Error, ModelError, Result};
use crate::lie::{rpy_of, Se3};
use crate::model::{JointKind, Model};

/// The URDF text of `model`, with `<robot name="{name}">`.
pub fn to_urdf(model: &Model, name: &str) -> Result<String> {
    if let Some(j) = model
        .joints()
        .iter()
        .find(|j| matches!(j.kind, JointKind::Helical { .. }))
    {
        return Err(Error::Model(ModelError::HelicalInUrdf {
            joint: j.name.clone(),
        }));
    }
    let mut out = String::new();
    let mut line = |s: String| {
        out.push_str(&s);
        out.push('\n');
    };
    line("<?xml version=\"1.0\" encoding=\"utf-8\"?>".into());
    line("<!-- Written by nutarm (Robot.to_urdf). Tool frame: link \"tool\". -->".into());
    line(format!("<robot name=\"{}\">", escape(name)));
    let n = model.dof();
    for link in 0..=n {
        line(dynamics::link_element(model, link, &format!("link{link}")));
        if let Some(j) = model.joints().get(link) {
            let (kind, limit) = match (j.kind, j.limits) {
                (JointKind::Prismatic, [lo, hi]) => ("prismatic", Some([lo, hi])),
                (_, [lo, hi]) if lo == f64::NEG_INFINITY && hi == f64::INFINITY => {
                    ("continuous", None)
                }
                (_, limits) => ("revolute", Some(limits)),
            };
            line(format!(
                "  <joint name=\"{}\" type=\"{kind}\">",
                escape(&j.name)
            ));
            line(format!(
                "    <parent link=\"link{link}\"/>\n    <child link=\"link{}\"/>",
                link + 1
            ));
            line(format!("    {}", origin(&j.placement)));
            line(format!("    <axis xyz=\"{}\"/>", numbers(&j.axis)));
            let motion = dynamics::effort_velocity(model, link);
            match limit {
                Some([lo, hi]) => line(format!(
                    "    <limit lower=\"{}\" upper=\"{}\"{motion}/>",
                    number(lo.max(f64::MIN)),
                    number(hi.min(f64::MAX))
                )),
                None => line(format!("    <limit{motion}/>")),
            }
            let armature = model.armature()[link];
            if armature > 0.0 {
                line(format!("    <dynamics armature=\"{}\"/>", number(armature)));
            }
            line("  </joint>".into());
        }
    }
    let mut tool_joint = "tool_joint".to_string();
    while model.joints().iter().any(|j| j.name == tool_joint) {
        tool_joint.push('_');
    }
    line(format!("  <joint name=\"{tool_joint}\" type=\"fixed\">"));
    line(format!(
        "    <parent link=\"link{n}\"/>\n    <child link=\"tool\"/>"
    ));
    line(format!("    {}", origin(model.tool())));
    line("  </joint>".into());
    line("  <link name=\"tool\"/>".into());
    line("</robot>".into());
    Ok(out)
}

fn origin(t: &Se3) -> String {
    format!(
        "<origin xyz=\"{}\" rpy=\"{}\"/>",
        numbers(&t.trans),
        numbers(&rpy_of(&t.rot))
    )
}

fn numbers(v: &[f64]) -> String {
    v.iter().map(|&x| number(x)).collect::<Vec<_>>().join(" ")
}

/// The shortest text that reads back to exactly `x`, plain for everyday magnitudes.
fn number(x: f64) -> String {
    let x = if x == 0.0 { 0.0 } else { x };
    if x == 0.0 || (1e-5..1e15).contains(&x.abs()) {
        format!("{x}")
    } else {
        format!("{x:e}")
    }
}

fn escape(s: &str) -> String {
    s.replace('&', "&amp;")
        .replace('<', "&lt;")
        .replace('>', "&gt;")
        .replace('"', "&quot;")
}
