//! nutarm-core: kinematics and statics of serial robot arms.
//!
//! Pure Rust, no Python and no file I/O. One chain representation (`model::Model`)
//! is built from PoE screws, DH tables or URDF text (`build`), and every algorithm
//! in `algo` reads it. Conventions: docs/conventions.md.
//!
//! Conventions (Lynch & Park, *Modern Robotics*): twist = (ω, v), wrench = (m, f);
//! SI units, radians for angles, metres for prismatic joints.

pub mod advice;
pub mod algo;
pub mod build;
pub mod error;
pub mod geometry;
pub mod job;
pub mod lie;
pub mod model;
pub mod motion;
pub mod place;
pub mod scene;
pub mod task;
pub mod text;
mod toml_text;

pub use error::{Error, Result};
pub use model::{Body, Inertia, Joint, JointKind, LinkFrame, Model, MotionLimits, PointMass};
