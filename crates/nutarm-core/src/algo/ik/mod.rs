//! Inverse kinematics: the nut arm family's closed form (every branch, exact), a
//! numeric solver for any chain (Levenberg–Marquardt within the joint limits), the seed
//! report's gradient descent for comparison, and batches of each.

pub mod batch;
pub mod closed_form;
pub mod gradient;
pub mod numeric;
mod pitch_family;

pub use closed_form::{
    Branch, BranchFamily, Family, LimitHit, PitchSolutions, PoseSolution, RrprGeometry, Solution,
    Unreachable, LIMIT_SLACK,
};
pub use gradient::{gradient_descent, GradientOptions, GradientResult, GradientStop};
pub use numeric::{solve, IkOptions, IkResult, Stop, Target};
