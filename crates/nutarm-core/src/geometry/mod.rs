//! Collision geometry: shapes as data (`Shape`), the shapes a robot carries on its
//! links (`RobotGeometry`, paired with a `Model` as Pinocchio pairs a GeometryModel
//! with its Model), the nut arm's default geometry, and mesh files read from bytes.
//! Every query goes through `adapter`, the one module that knows parry3d-f64.

pub(crate) mod adapter;
pub mod mesh;
pub mod nut_arm;
pub mod robot;
mod sampling;
pub use sampling::SAMPLES;
pub mod shape;

pub use nut_arm::{nut_arm_geometry, nut_arm_parts, NutArmRadii};
pub use robot::{DisabledPair, LinkShape, PairVerdict, RobotGeometry};
pub use shape::{Shape, ShapeProblem};
