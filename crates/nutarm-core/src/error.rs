//! The one error type of the core. Every message names the offending value and,
//! where one exists, the joint, so that callers can show it as is.

use thiserror::Error;

#[derive(Debug, Error, Clone, PartialEq)]
#[non_exhaustive]
pub enum Error {
    /// An input has the wrong number of values, e.g. "q has 3 values, the arm has 4 joints".
    #[error("{what} has {got} values, {expected_what}")]
    Shape {
        what: String,
        got: usize,
        expected_what: String,
    },

    /// A NaN or infinity where a finite number is needed, e.g. "q[1] = nan".
    #[error("{what} = {value}: values must be finite")]
    NonFinite { what: String, value: f64 },

    /// A joint value outside that joint's limits.
    #[error("q[{index}] = {value} is outside the limits [{lower}, {upper}] of joint '{joint}'")]
    OutOfLimits {
        index: usize,
        joint: String,
        value: f64,
        lower: f64,
        upper: f64,
    },

    /// A model that cannot be built: zero axis, non-rotation, bad limits, bad table, …
    #[error("{0}")]
    Model(String),

    /// An option outside its set of choices, e.g. an unknown Jacobian frame.
    #[error("{0}")]
    InvalidArgument(String),

    /// A model file (URDF text) that cannot be read, with the line and the element at fault,
    /// e.g. "line 12, <axis> in <joint name=\"elbow\">: the axis has zero length".
    #[error("line {line}, {element}: {message}")]
    Parse {
        line: usize,
        element: String,
        message: String,
    },

    /// An effort, velocity or acceleration limit that is not a positive number or inf.
    #[error("joint {index} ('{joint}'): {kind} limit = {value}: give a positive number, or inf for no limit")]
    MotionLimit {
        index: usize,
        joint: String,
        kind: &'static str,
        value: f64,
    },

    /// Forward dynamics where the mass matrix is singular: a joint that moves no mass.
    #[error("forward dynamics{}: joint {index} ('{joint}') moves no mass or inertia here, so the mass matrix is singular and its acceleration is undetermined", row.map(|r| format!(" of row {r}")).unwrap_or_default())]
    SingularMassMatrix {
        row: Option<usize>,
        index: usize,
        joint: String,
    },

    /// A link name the model does not have.
    #[error("the arm has no link '{name}'; its links are: {known}")]
    UnknownLink { name: String, known: String },

    /// A motion plan that cannot be made, and why (see `motion::PlanFailure`).
    #[error("no motion plan: {0}")]
    Plan(crate::motion::PlanFailure),

    /// A tool axis of zero length: it must give the tool's direction in the tool frame.
    #[error("tool_axis = {axis:?} has zero length: give the direction, in the tool frame, along which the tool points into the work")]
    ZeroToolAxis { axis: [f64; 3] },

    /// A PoE screw axis that is not normalised (see `ScrewFault`).
    #[error("screws[{index}] {fault}")]
    Screw { index: usize, fault: ScrewFault },

    /// A joint whose lower position limit exceeds its upper one (or is NaN).
    #[error("joint {index} ('{joint}') limits [{lower}, {upper}]: the lower limit must not exceed the upper")]
    LimitOrder {
        index: usize,
        joint: String,
        lower: f64,
        upper: f64,
    },

    /// Two joints with one name.
    #[error("joints {first} and {second} are both named '{name}': joint names must be unique")]
    DuplicateJointName {
        first: usize,
        second: usize,
        name: String,
    },

    /// A DH joint's value at q = 0 given twice: in its row and in the offsets.
    #[error("DH row {row} gives {column} = {value} and offsets[{index}] = {offset}: give a joint's offset once, in its row or in offsets")]
    DhOffsetTwice {
        row: usize,
        column: &'static str,
        value: f64,
        index: usize,
        offset: f64,
    },

    /// A Denavit–Hartenberg convention other than `standard` or `modified`.
    #[error("unknown DH convention '{0}': give \"standard\" (Denavit–Hartenberg) or \"modified\" (Craig)")]
    UnknownConvention(String),
}

/// How a screw axis (ω, v) fails to be normalised.
#[derive(Debug, Error, Clone, Copy, PartialEq)]
pub enum ScrewFault {
    /// ω = 0 and v = 0.
    #[error("has zero length (ω = 0 and v = 0)")]
    Zero,
    /// ω = 0 (a slider) with ‖v‖ ≠ 1.
    #[error("is prismatic (ω = 0) with ‖v‖ = {0}: a screw axis needs ‖v‖ = 1 when ω = 0")]
    SliderNorm(f64),
    /// ‖ω‖ neither 0 nor 1.
    #[error(
        "has ‖ω‖ = {0}: a screw axis needs ‖ω‖ = 1 (revolute or helical) or ω = 0 (prismatic)"
    )]
    RotationNorm(f64),
}

pub type Result<T> = std::result::Result<T, Error>;

/// Fails with `NonFinite` naming `what[i]` for the first non-finite entry.
pub(crate) fn check_finite(what: &str, values: &[f64]) -> Result<()> {
    match values.iter().position(|v| !v.is_finite()) {
        None => Ok(()),
        Some(i) => Err(Error::NonFinite {
            what: format!("{what}[{i}]"),
            value: values[i],
        }),
    }
}

/// Fails with `Shape` unless an output buffer holds exactly `expected` values
/// (`of` says what they are, for the message).
pub(crate) fn check_output(got: usize, expected: usize, of: &str) -> Result<()> {
    if got != expected {
        return Err(Error::Shape {
            what: "the output".into(),
            got,
            expected_what: format!("{of} need {expected}"),
        });
    }
    Ok(())
}

/// "q[2, 5, 1]": the name of entry `col` of row `row` of a batch whose rows are laid
/// out over the leading axes `lead` (row-major; `lead` = [] names a single row "q[1]").
///
/// ```
/// use nutarm_core::error::entry_name;
/// assert_eq!(entry_name("q", &[3, 10], 17, 2), "q[1, 7, 2]");
/// assert_eq!(entry_name("q", &[], 0, 1), "q[1]");
/// ```
pub fn entry_name(what: &str, lead: &[usize], row: usize, col: usize) -> String {
    let mut idx = Vec::with_capacity(lead.len() + 1);
    let mut r = row;
    for d in lead.iter().rev() {
        idx.push(r % d.max(&1));
        r /= d.max(&1);
    }
    idx.reverse();
    idx.push(col);
    let idx: Vec<String> = idx.iter().map(|i| i.to_string()).collect();
    format!("{what}[{}]", idx.join(", "))
}
