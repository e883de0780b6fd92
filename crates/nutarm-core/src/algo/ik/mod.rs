//! Inverse kinematics.
//!
//! - `lm`: damped least squares (Levenberg–Marquardt) for any chain, joint limits kept
//!   inside the iteration, seeded restarts; batches over cores.
//! - `rrpr`: the nut arm family's closed form (every branch, exact), and the seed
//!   report's gradient descent on that arm (`rrpr::seed_descent`), for comparison.
//! - `common`: what both share (the limit slack, angle wrapping, target checks).

pub mod common;
pub mod lm;
pub mod rrpr;

pub use lm::{solve, solve_many, IkOptions, IkResult, Stop, Target};
