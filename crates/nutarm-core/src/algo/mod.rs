//! The algorithms, as free functions over `&Model`.

pub mod batch;
pub mod capability;
pub mod compliance;
pub mod dynamics;
pub mod fk;
pub mod ik;
pub mod jacobian;
pub mod links;
pub mod measures;
pub mod out;
pub mod rng;
mod scratch;
pub mod screws;
pub mod statics;

pub use dynamics::{
    coriolis_matrix, forward_dynamics, inverse_dynamics, mass_matrix, nonlinear_effects, ToolWrench,
};
pub use fk::{fk, fk_frames};
pub use jacobian::{jacobian, Frame};
pub use measures::{inverse_condition_number, manipulability, Rows6};
pub use screws::{screws, ScrewFrame};
pub use statics::{gravity_torques, joint_torques, potential_energy};
