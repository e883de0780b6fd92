//! What dynamics writes to URDF: each link's `<inertial>` and each joint's
//! `<limit effort velocity>`. URDF has no infinity, and urdfdom requires both limits:
//! an unlimited one is written as the largest double, which the reader takes as ∞.
//! URDF has no acceleration limit; model files carry those.

use std::fmt::Write;

use super::{number, numbers};
use crate::model::{Inertia, Model};

/// `<link>` with one `<inertial>` for all the bodies on `link`, if any: their merged
/// mass at their common centre of mass, the rotational inertia in the link's axes.
pub(super) fn link_element(model: &Model, link: usize, name: &str) -> String {
    let Some(body) = model
        .link_inertia(link)
        .filter(|b| b.mass > 0.0 || b.rotational != Inertia::ZERO.rotational)
    else {
        return format!("  <link name=\"{name}\"/>");
    };
    let i = &body.rotational;
    let mut s = format!("  <link name=\"{name}\">\n    <inertial>\n");
    let _ = writeln!(
        s,
        "      <origin xyz=\"{}\" rpy=\"0 0 0\"/>",
        numbers(&body.com)
    );
    let _ = writeln!(s, "      <mass value=\"{}\"/>", number(body.mass));
    let _ = writeln!(
        s,
        "      <inertia ixx=\"{}\" ixy=\"{}\" ixz=\"{}\" iyy=\"{}\" iyz=\"{}\" izz=\"{}\"/>",
        number(i[0][0]),
        number(i[0][1]),
        number(i[0][2]),
        number(i[1][1]),
        number(i[1][2]),
        number(i[2][2])
    );
    s.push_str("    </inertial>\n  </link>");
    s
}

/// ` effort="…" velocity="…"` for joint `index`.
pub(super) fn effort_velocity(model: &Model, index: usize) -> String {
    let l = model.motion_limits()[index];
    format!(
        " effort=\"{}\" velocity=\"{}\"",
        number(l.effort.min(f64::MAX)),
        number(l.velocity.min(f64::MAX))
    )
}
