//! nutarm's TOML model file: an arm by a DH table (its convention stated) or by PoE
//! screws, with its units stated.
//!
//! ```toml
//! [model]
//! name = "nut_arm"
//! kind = "poe"                # "poe" or "dh"
//! # convention = "modified"   # DH only, required there: "standard" or "modified" (Craig)
//! tool_axis = [1, 0, 0]       # optional: the tool's pointing direction in the tool frame
//!
//! [units]                     # all three required
//! length = "cm"               # m, cm or mm
//! angle = "deg"               # deg or rad
//! mass = "g"                  # kg or g
//!
//! [home]                      # PoE: the home pose M (DH: an optional [tool] after the
//! xyz = [160, 0, 50]          # last row, same keys)
//! rpy = [0, 0, 0]             # R = Rz(yaw) Ry(pitch) Rx(roll), as in URDF
//!
//! [[joint]]                   # one per joint (DH: one per row), base first
//! name = "base_yaw"
//! screw = [0, 0, 1, 0, 0, 0]  # PoE: S = (ω, v) in the space frame, v in length units
//! limits = [-180, 180]        # angle units (length units for sliders); inf for none
//! effort = 20                 # optional: N·m (N for sliders)
//! velocity = 90               # optional: angle (length) units per second
//! acceleration = 360          # optional: per second squared
//! armature = 0.2              # optional: reflected rotor inertia J_rotor·N², mass
//!                             # units × length units² (mass units for a slider)
//! stiffness = 500             # optional: N·m per angle unit (N per length unit for a
//!                             # slider); absent or inf: rigid
//!
//! [[mass]]                    # a body: link 0 = base, i + 1 moved by joint i
//! link = 1
//! mass = 50
//! at = [0, 0, 50]             # its centre of mass in the base frame at home
//! inertia = [1, 0, 0, 1, 0, 1]  # optional: ixx, ixy, ixz, iyy, iyz, izz about the
//!                             # centre of mass, mass units × length units²
//! rpy = [0, 0, 0]             # optional: the inertia's axes in the base frame at home
//!
//! [[beam]]                    # optional: a link's tube, for deflection (see `beams`)
//! root_link = 4               # its ends: links and points in the base frame at home
//! root = [110, 0, 50]
//! tip_link = 4
//! tip = [160, 0, 50]
//! outer_diameter = 6          # length units; inner_diameter optional (default 0)
//! youngs_modulus = 210e9      # Pa
//! shear_modulus = 81e9        # Pa
//!
//! [radii]                     # optional, the nut arm's family only: its collision parts
//! column = 8                  # in length units; any of column, sleeve, slider,
//!                             # forearm, socket, socket_length (the rest default)
//! ```
//!
//! A PoE joint's kind follows from its screw (ω = 0: prismatic; ‖ω‖ = 1 with ω·v = 0:
//! revolute; else helical); an optional `type` must agree with it. A DH row gives
//! `type` ("revolute", "prismatic" or "fixed") and all four columns `a`, `alpha`, `d`,
//! `theta`; a row's variable holds the joint's value at q = 0.
//!
//! Every number is checked by the builders (`from_poe`, `from_dh`, `Model`); every error
//! is a `Parse` error naming the line and the key, and an unknown key is an error that
//! suggests the nearest known one.

mod beams;
mod bodies;
mod chain;
mod reader;
pub mod schema;
mod write;

pub use bodies::{bodies_at_home, body_at_home};
pub use write::{nut_arm_radii, to_toml};

use crate::error::Result;
use crate::geometry::RobotGeometry;
use crate::model::Model;

/// What a model file describes.
#[derive(Debug)]
pub struct ModelFile {
    pub model: Model,
    /// `name` of the `[model]` table.
    pub name: Option<String>,
    /// The nut arm's collision geometry, when the file has a `[radii]` table.
    pub geometry: Option<RobotGeometry>,
}

/// Reads a model file's text.
///
/// ```
/// let text = r#"
/// [model]
/// kind = "poe"
/// [units]
/// length = "m"
/// angle = "deg"
/// mass = "kg"
/// [home]
/// xyz = [1, 0, 0]
/// [[joint]]
/// screw = [0, 0, 1, 0, 0, 0]
/// limits = [-90, 90]
/// "#;
/// let file = nutarm_core::build::model_file::from_toml(text)?;
/// assert_eq!(file.model.dof(), 1);
/// assert_eq!(file.model.tool_axis(), [0.0, 0.0, 1.0]);
/// let typo = text.replace("limits", "limit");
/// let e = nutarm_core::build::model_file::from_toml(&typo).unwrap_err();
/// assert!(e.to_string().contains("did you mean 'limits'?"), "{e}");
/// # Ok::<(), nutarm_core::Error>(())
/// ```
pub fn from_toml(text: &str) -> Result<ModelFile> {
    reader::read(text)
}
