//! The algorithms, as free functions over `&Model`.

pub mod batch;
pub mod fk;
pub mod ik;
pub mod jacobian;
pub mod out;
pub mod rng;
mod scratch;
pub mod statics;

pub use fk::{fk, fk_frames};
pub use jacobian::{jacobian, Frame};
pub use statics::{gravity_torques, joint_torques, potential_energy};
