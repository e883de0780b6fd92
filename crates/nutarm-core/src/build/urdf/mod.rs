//! URDF, the ROS exchange format, in and out: text only (the bindings read files).
//!
//! Read: revolute, continuous (limits ±∞), prismatic and fixed joints on the chain;
//! floating and planar joints elsewhere in the tree (frozen at 0); `<origin xyz rpy>`
//! with R = Rz(yaw) Ry(pitch) Rx(roll); axes normalised (zero rejected on moving joints);
//! `<limit>` required on revolute and prismatic joints, its effort and velocity read
//! where given (∞ otherwise); each link's `<inertial>` (mass, centre of mass, rotational
//! inertia in the axes of its `<origin rpy>`) becomes a body of the link it rides on.
//! Transmissions and gazebo tags are skipped; `<collision>` elements are read by
//! `urdf_geometry` (see `collision`), `<visual>` elements and their materials by
//! `urdf_visuals` (see `visual`).
//! The chain runs from a base link (default: the root) to a tip link (default: the
//! one leaf); its tool frame is the tip link's frame.
//!
//! Refused, with the line and element at fault: malformed XML, any DTD (entity bombs,
//! external entities), text over `MAX_TEXT_BYTES` or `MAX_NODES`, non-finite or
//! ill-counted numbers, trees that are not trees (two parents, cycles, several roots),
//! duplicate names; and on the chain only, mimic, floating and planar joints (a
//! `<mimic>` on a fixed joint is ignored). Parsing is linear in the text's length.

mod carriers;
mod chain;
mod collision;
mod parse;
mod tree;
mod visual;
mod write;

pub use collision::{srdf_disabled, urdf_geometry};
pub use visual::{urdf_visuals, Visual, VisualGeometry};
pub use write::to_urdf;

use crate::error::Result;
use crate::model::Model;

/// The largest URDF text read: 10 MiB (real arm files are a few hundred kB).
pub use crate::text::MAX_TEXT_BYTES;
/// The most XML nodes (elements, attributes' text, comments) a URDF text may have.
pub const MAX_NODES: u32 = 1_000_000;

/// Which serial chain of the URDF tree to read: link names, `None` for the defaults
/// (the root link, and the single leaf link below the base).
#[derive(Clone, Debug, Default)]
pub struct UrdfChain {
    pub base: Option<String>,
    pub tip: Option<String>,
}

/// Reads the chain `chain` of the URDF `text`.
pub fn from_urdf(text: &str, chain: &UrdfChain) -> Result<Model> {
    let description = parse::parse(text)?;
    chain::build(&description, chain)
}
