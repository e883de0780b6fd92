//! Robot and scene descriptions that cannot be built, one variant per problem.
//! `who` fields name the part as a reader finds it ("joint 2 ('elbow')", "masses[1]",
//! "obstacle 'wall'"); the numbers at fault are fields of their own.

use thiserror::Error;

#[derive(Debug, Error, Clone, PartialEq)]
#[non_exhaustive]
pub enum ModelError {
    /// A moving joint whose axis has no length.
    #[error("joint {index} ('{joint}') axis has zero length")]
    ZeroAxis { index: usize, joint: String },

    /// Joint limits with the lower above the upper (or NaN).
    #[error("joint {index} ('{joint}') limits [{lower}, {upper}]: the lower limit must not exceed the upper")]
    BadLimits {
        index: usize,
        joint: String,
        lower: f64,
        upper: f64,
    },

    /// A placement, home pose or tool transform whose rotation block is not a rotation.
    #[error(
        "{what} is not a rigid transform: its rotation block has |RᵀR − I| = {defect:.3e} and det = {det:.6} \
         (a rotation needs RᵀR = I within {tolerance:e} and det = +1)"
    )]
    NotRigid {
        what: String,
        defect: f64,
        det: f64,
        tolerance: f64,
    },

    /// Two joints of one chain with one name.
    #[error("joints {first} and {second} are both named '{name}': joint names must be unique")]
    DuplicateJoint {
        first: usize,
        second: usize,
        name: String,
    },

    /// Two obstacles (or nuts) of one scene with one name.
    #[error("two {kind}s are named '{name}': names must be unique")]
    DuplicateName { kind: &'static str, name: String },

    /// A mass that is negative or not finite.
    #[error("{who} = {mass} kg: a mass must be finite and not negative")]
    BadMass { who: String, mass: f64 },

    /// A rotational inertia whose matrix is not symmetric.
    #[error("{who} rotational inertia is not symmetric (|I − Iᵀ| = {asymmetry:.3e} kg·m²)")]
    AsymmetricInertia { who: String, asymmetry: f64 },

    /// Principal moments that no body has (negative, or one above the sum of the others).
    #[error(
        "{who} rotational inertia has diagonal {diagonal:?} kg·m²: a body's moments are \
         not negative and none exceeds the sum of the other two"
    )]
    ImpossibleInertia { who: String, diagonal: [f64; 3] },

    /// A mass, frame or shape on a link the chain does not have.
    #[error("{who} is on link {link}, but the arm has links 0..={links} (0 is the base)")]
    NoSuchLink {
        who: String,
        link: usize,
        links: usize,
    },

    /// A length of the nut arm (L0, L1, L3) below zero.
    #[error("lengths[{index}] = {value}: the arm's lengths (L0, L1, L3) must not be negative")]
    NegativeLength { index: usize, value: f64 },

    /// A screw axis with ω = 0 and v = 0.
    #[error("screws[{index}] has zero length (ω = 0 and v = 0)")]
    ZeroScrew { index: usize },

    /// A screw axis whose ω is not a unit vector (nor zero).
    #[error("screws[{index}] has ‖ω‖ = {norm}: a screw axis needs ‖ω‖ = 1 (revolute or helical) or ω = 0 (prismatic)")]
    ScrewNotUnit { index: usize, norm: f64 },

    /// A prismatic screw axis (ω = 0) whose v is not a unit vector.
    #[error("screws[{index}] is prismatic (ω = 0) with ‖v‖ = {norm}: a screw axis needs ‖v‖ = 1 when ω = 0")]
    PrismaticNotUnit { index: usize, norm: f64 },

    /// A joint kind a robot's description does not know.
    #[error("joint '{joint}' has kind '{kind}': give revolute, prismatic or helical")]
    UnknownJointKind { joint: String, kind: String },

    /// A helical joint, which URDF cannot express.
    #[error("joint '{joint}' is helical, and URDF has no helical joint type: such a robot cannot be written as URDF")]
    HelicalInUrdf { joint: String },

    /// A URDF text that is not well-formed XML.
    #[error("malformed XML: {message}")]
    MalformedXml { message: String },

    /// A shape whose numbers cannot make a body (`key` names the field at fault).
    #[error("{who}: {message}")]
    BadShape {
        who: String,
        key: &'static str,
        message: String,
    },

    /// A robot link shaped as a half-space, which no moving body is.
    #[error("{who} is a half-space: a robot's links must be bounded")]
    UnboundedLink { who: String },

    /// A mesh file that cannot be read.
    #[error("'{source_file}': {message}")]
    BadMesh {
        source_file: String,
        message: String,
    },

    /// A nut whose fields cannot make a task.
    #[error("nut '{name}': {message}")]
    BadNut { name: String, message: String },

    /// A radius of the nut arm's collision geometry that is not a positive length.
    #[error("radii['{part}'] = {radius}: it must be a positive finite length in metres")]
    BadRadius { part: &'static str, radius: f64 },

    /// A slider that would not fit inside its sleeve.
    #[error("radii['slider'] = {slider} is not below radii['sleeve'] = {sleeve}: the slider runs inside the sleeve")]
    SliderOutsideSleeve { slider: f64, sleeve: f64 },

    /// The nut arm's geometry or closed form on a chain without the nut arm's shape.
    #[error(
        "not a nut-arm-shaped chain, which the nut arm's closed form and the seed's gradient \
         descent need (base yaw about +z, then pitch, slide along the boom, pitch, in a \
         vertical plane; tool along the boom at home): {why}"
    )]
    NotNutArm { why: String },

    /// A slider whose lower limit lets the boom length L1 + q2 go negative.
    #[error(
        "the slider's lower limit {lower} lets the boom length L1 + q2 go negative (L1 = {l1}); \
         the closed form needs L1 + q2 ≥ 0"
    )]
    BoomTooShort { lower: f64, l1: f64 },

    /// A capability map on an arm whose base yaw turns less than a full circle.
    #[error(
        "the base yaw's limits [{lower}, {upper}] turn less than a full circle: the map is \
         reduced by the yaw symmetry, which this arm does not have"
    )]
    YawNotFullCircle { lower: f64, upper: f64 },

    /// Geometry that moves without bound because a prismatic joint before it has none.
    #[error("joint {index} ('{joint}'): the motion bound of the geometry it moves is {bound}: a prismatic joint before it needs finite limits")]
    UnboundedMotion {
        index: usize,
        joint: String,
        bound: f64,
    },

    /// A per-joint property (armature, stiffness) outside its range.
    #[error("joint {index} ('{joint}') {what} = {value} {unit}: it must be {rule}")]
    BadJointProperty {
        what: &'static str,
        index: usize,
        joint: String,
        value: f64,
        unit: &'static str,
        rule: &'static str,
    },

    /// A link beam whose section or ends no beam has.
    #[error("beam '{name}': {why}")]
    BadBeam { name: String, why: String },
}
