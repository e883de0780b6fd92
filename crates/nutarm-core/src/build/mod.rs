//! Doors into the one chain representation: PoE screws, DH tables, URDF text, and
//! the built-in nut arm; and one door out, back to URDF text.

pub mod dh;
pub mod model_file;
pub mod nut_arm;
pub mod nut_arm_beams;
pub mod nut_arm_geometry;
pub mod nut_arm_wrist;
pub mod poe;
mod self_pairs;
pub mod urdf;

pub use dh::{apply_offsets, from_dh, from_dh_table, DhConvention, DhJoint, DhOptions, DhRow};
pub use model_file::{from_toml, to_toml, ModelFile};
pub use nut_arm::{nut_arm, point_mass_at_home, NutArmParams};
pub use nut_arm_geometry::{nut_arm_geometry, nut_arm_parts, NutArmRadii};
pub use nut_arm_wrist::{nut_arm_with_wrist, Wrist};
pub use poe::from_poe;
pub use self_pairs::SAMPLES;
pub use urdf::{from_urdf, to_urdf, UrdfChain};

use crate::error::{Counted, Error, Result};
use crate::lie::Se3;
use crate::model::{Joint, Model, PointMass};

/// A chain as `Model::new` builds it, with the tool axis of its family: +x of the tool
/// frame for the nut arm's (its socket points along the forearm; the closed form
/// recognises the family, with or without its wrist), +z for any other. Every door in builds through here: the
/// policy needs the kinematics, so it belongs to the builders, not to `Model`.
pub fn chain(joints: Vec<Joint>, tool: Se3, masses: Vec<PointMass>) -> Result<Model> {
    let model = Model::new(joints, tool, masses)?;
    use crate::algo::ik::rrpr::{RrprGeometry, WristGeometry};
    if RrprGeometry::from_model(&model).is_ok() || WristGeometry::from_model(&model).is_ok() {
        model.with_tool_axis([1.0, 0.0, 0.0])
    } else {
        Ok(model)
    }
}

/// Joint names and limits that every door takes; `None` means the defaults:
/// names `joint0`, `joint1`, … and no limits (±∞).
#[derive(Clone, Debug, Default)]
pub struct JointOptions {
    pub names: Option<Vec<String>>,
    pub limits: Option<Vec<[f64; 2]>>,
}

impl JointOptions {
    /// The name and limits of joint `i` of `dof`, after checking the lists' lengths.
    pub(crate) fn resolve(&self, dof: usize) -> Result<(Vec<String>, Vec<[f64; 2]>)> {
        let names = match &self.names {
            Some(n) if n.len() != dof => return Err(shape_error("names", n.len(), dof)),
            Some(n) => n.clone(),
            None => (0..dof).map(|i| format!("joint{i}")).collect(),
        };
        let limits = match &self.limits {
            Some(l) if l.len() != dof => return Err(shape_error("limits", l.len(), dof)),
            Some(l) => l.clone(),
            None => vec![[f64::NEG_INFINITY, f64::INFINITY]; dof],
        };
        Ok((names, limits))
    }
}

fn shape_error(what: &str, got: usize, dof: usize) -> Error {
    Error::Shape {
        what: what.into(),
        got,
        expected: dof,
        counted: Counted::JOINTS,
    }
}
