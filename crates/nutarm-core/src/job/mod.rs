//! A job: every nut of a joint, in a pattern and in passes of rising torque, as one
//! motion. `pattern` fits the bolt circle and gives PCC-1's legacy cross order; `order`
//! finds the fastest order from a matrix of transfer times; `chain` plans the whole
//! motion from the nut task's pieces (`motion::task`).

mod chain;
mod order;
pub mod pattern;

pub use crate::scene::{JobSpec, Pattern};
pub use chain::{plan_job, transfer, transfers, JobPlan, JobSegment, JobWorld, Tightening};
pub use order::fastest_order;
pub use pattern::{fit_bolt_circle, legacy_cross, star_order, BoltCircle};
