//! The one internal chain representation that every algorithm reads.
//!
//! As in URDF and Pinocchio, joint `i` sits at a fixed `placement` in the frame of
//! link `i` (link 0 is the base) and moves link `i + 1` by a screw motion along a
//! unit `axis` through its own origin. A fixed `tool` transform closes the chain.
//! PoE screws, DH tables and URDF files are doors into this form (see `build`).

mod joint;
mod step;

pub use joint::{Joint, JointKind};
pub(crate) use step::{Offset, Step};

use crate::error::{check_finite, Error, Result};
use crate::lie::{Se3, Vec3};

/// A point mass fixed to a link: `link` 0 is the base, `link` i + 1 is moved by joint i.
#[derive(Clone, Debug, PartialEq)]
pub struct PointMass {
    pub link: usize,
    /// Mass in kg.
    pub mass: f64,
    /// Position in the link's frame, in metres.
    pub com: Vec3,
}

/// An immutable serial chain; cheap to share across threads.
#[derive(Clone, Debug, PartialEq)]
pub struct Model {
    joints: Vec<Joint>,
    tool: Se3,
    masses: Vec<PointMass>,
    /// `joints` and `tool` sorted for the FK loop (see `step`).
    steps: Vec<Step>,
    tool_offset: Offset,
}

/// Joint values within this much (rad or m) of a limit count as inside, so that a
/// limit converted from degrees and back still holds its own value. Every limit test
/// of the crate (FK's policy, the IK solvers) uses it.
pub const LIMIT_SLACK: f64 = 1e-9;

/// How far a matrix may be from orthonormal and still count as a rotation.
const ROTATION_TOLERANCE: f64 = 1e-9;

/// Fails unless `t` is a finite rigid transform whose rotation block is a rotation.
pub(crate) fn check_pose(what: &str, t: &Se3) -> Result<()> {
    let flat: Vec<f64> = t
        .rot
        .iter()
        .flatten()
        .chain(t.trans.iter())
        .copied()
        .collect();
    check_finite(what, &flat)?;
    if let Some((err, det)) = crate::lie::rotation_defect(&t.rot, ROTATION_TOLERANCE) {
        return Err(Error::Model(format!(
            "{what} is not a rigid transform: its rotation block has |RᵀR − I| = {err:.3e} and det = {det:.6} \
             (a rotation needs RᵀR = I within {ROTATION_TOLERANCE:e} and det = +1)"
        )));
    }
    Ok(())
}

impl Model {
    /// Validates and builds a chain. Axes are normalised; a zero axis is an error.
    pub fn new(mut joints: Vec<Joint>, tool: Se3, masses: Vec<PointMass>) -> Result<Model> {
        for (i, j) in joints.iter_mut().enumerate() {
            j.validate(i)?;
        }
        for (i, a) in joints.iter().enumerate() {
            if let Some(k) = joints[..i].iter().position(|b| b.name == a.name) {
                return Err(Error::Model(format!(
                    "joints {k} and {i} are both named '{}': joint names must be unique",
                    a.name
                )));
            }
        }
        check_pose("the tool transform", &tool)?;
        let model = Model {
            steps: joints.iter().map(Step::of).collect(),
            tool_offset: Offset::of(&tool),
            joints,
            tool,
            masses: Vec::new(),
        };
        model.with_point_masses(masses)
    }

    /// The same chain with these point masses (replacing any it had).
    pub fn with_point_masses(mut self, masses: Vec<PointMass>) -> Result<Model> {
        for (i, m) in masses.iter().enumerate() {
            check_finite(&format!("masses[{i}].com"), &m.com)?;
            if !(m.mass.is_finite() && m.mass >= 0.0) {
                return Err(Error::Model(format!(
                    "masses[{i}] = {} kg: a mass must be finite and not negative",
                    m.mass
                )));
            }
            if m.link > self.dof() {
                return Err(Error::Model(format!(
                    "masses[{i}] is on link {}, but the arm has links 0..={} (0 is the base)",
                    m.link,
                    self.dof()
                )));
            }
        }
        self.masses = masses;
        Ok(self)
    }

    pub fn dof(&self) -> usize {
        self.joints.len()
    }

    pub fn joints(&self) -> &[Joint] {
        &self.joints
    }

    /// The fixed transform from the last link's frame to the tool frame.
    pub fn tool(&self) -> &Se3 {
        &self.tool
    }

    /// The joints as the FK loop moves through them, one per joint.
    pub(crate) fn steps(&self) -> &[Step] {
        &self.steps
    }

    /// The tool transform as the FK loop applies it.
    pub(crate) fn tool_offset(&self) -> &Offset {
        &self.tool_offset
    }

    pub fn masses(&self) -> &[PointMass] {
        &self.masses
    }

    /// Checks that `q` has one finite value per joint.
    pub fn check_q(&self, q: &[f64]) -> Result<()> {
        self.check_values("q", q)
    }

    /// Checks that `values`, named `what` in errors (e.g. "q0"), has one finite value
    /// per joint.
    pub fn check_values(&self, what: &str, values: &[f64]) -> Result<()> {
        self.check_len(what, values.len())?;
        check_finite(what, values)
    }

    /// Checks that an input named `what` has `got` values, one per joint.
    pub fn check_len(&self, what: &str, got: usize) -> Result<()> {
        if got != self.dof() {
            return Err(Error::Shape {
                what: what.to_string(),
                got,
                expected_what: format!("the arm has {} joints", self.dof()),
            });
        }
        Ok(())
    }

    /// Whether every value of `q` is within its joint's limits (see `limit_violation`).
    pub fn within_limits(&self, q: &[f64]) -> bool {
        self.first_outside_limits(q).is_none()
    }

    /// The first joint value outside its limits, as an error to raise or warn with.
    /// A value within 1e-9 (rad or m) of a limit counts as inside.
    pub fn limit_violation(&self, q: &[f64]) -> Option<Error> {
        let index = self.first_outside_limits(q)?;
        let j = &self.joints[index];
        let [lower, upper] = j.limits;
        Some(Error::OutOfLimits {
            index,
            joint: j.name.clone(),
            value: q[index],
            lower,
            upper,
        })
    }

    /// Limits are compared with a slack of 1e-9 (rad or m) so that a limit converted
    /// from degrees and back still counts as inside.
    fn first_outside_limits(&self, q: &[f64]) -> Option<usize> {
        self.joints.iter().zip(q).position(|(j, &value)| {
            let [lower, upper] = j.limits;
            value < lower - LIMIT_SLACK || value > upper + LIMIT_SLACK
        })
    }
}
