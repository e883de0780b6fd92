//! nutarm-core: kinematics, dynamics, statics, collision, the nut task and motion
//! planning of serial robot arms.
//!
//! Pure Rust, no Python and no file I/O. One chain representation (`model::Model`)
//! is built from PoE screws, DH tables, URDF text or a model file (`build`), and every
//! algorithm reads it; collision geometry rides on its links, scenes hold obstacles
//! and nuts, and the task check, the planner, placement, advice and jobs sit on top. Conventions:
//! docs/conventions.md.
//!
//! Conventions (Lynch & Park, *Modern Robotics*): twist = (ω, v), wrench = (m, f);
//! SI units, radians for angles, metres for prismatic joints.
//!
//! # Layers
//!
//! Bottom first. A module uses only the modules listed before it (tests aside), so
//! that each floor can be read, tested and changed without the ones above it;
//! `tests/test_layers.py` reads this list and the sources and holds them to it.
//!
//! 1. `error`: the one error enum, its fields and checks; leaf variants only.
//! 2. `text`: a file's bytes as bounded UTF-8 text.
//! 3. `toml_text`: what the TOML readers share (spans, lines, keys).
//! 4. `lie`: SO(3), SE(3), twists and wrenches, the small dense linear algebra.
//! 5. `model`: the immutable chain and its limits, bodies and frames.
//! 6. `geometry`: shapes on links, placed on link frames it is given; parry3d-f64
//!    behind `geometry::adapter`.
//! 7. `algo`: free functions over `&Model`: FK, Jacobians, screws, statics,
//!    dynamics, IK, measures, batches.
//! 8. `build`: the doors in and out (PoE, DH, URDF, model files, the nut arm and its
//!    collision geometry); it decides a chain's tool axis (`build::chain`).
//! 9. `scene`: obstacles and nuts, the TOML scene reader.
//! 10. `collision`: a robot at q against a scene and against itself.
//! 11. `task`: the nut task: postures, alignment, approach, efforts, verdicts.
//! 12. `motion`: the planner (RRT-Connect, shortcuts, edge checks, the task's
//!     motion); it owns its failures (`motion::PlanError`).
//! 13. `place`: base placement over a floor region: pruned by the capability map,
//!     decided by the task check.
//! 14. `advice`: per failed nut, the smallest change of each kind that removes the
//!     failure, each verified by checking the changed task again.
//! 15. `job`: every nut of a joint in its pattern and passes, as one motion.

pub mod advice;
pub mod algo;
pub mod build;
pub mod collision;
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
