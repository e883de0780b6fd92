//! The model file's keys as documented (`nutarm help model`), and the keys the reader
//! accepts, table by table, taken from its own lists; a test holds them equal.

use super::beams::BEAM_KEYS;
use super::bodies::{MASS_KEYS, RADII_KEYS};
use super::chain::{DH_KEYS, FIXED_KEYS, POE_KEYS, POSE_KEYS};
use super::reader::{MODEL_DH, MODEL_POE, TOP_ALL, UNIT_KEYS};
use crate::text::{key, FileKey};

const L: &str = "length unit";
const A: &str = "angle unit";
const J: &str = "angle unit (slider: length unit)";
const JOINT_POE: &str = "[[joint]] (kind = \"poe\")";
const JOINT_DH: &str = "[[joint]] (kind = \"dh\")";
const JOINT_FIXED: &str = "[[joint]] (kind = \"dh\", type = \"fixed\")";

/// Every key of a model file, in the file's `[units]` unless a unit is named.
#[rustfmt::skip]
pub const MODEL_KEYS: &[FileKey] = &[
    key("the file", "model", "table", "", "required", "what the file describes"),
    key("the file", "units", "table", "", "required", "the units of every number below"),
    key("the file", "home", "table", "", "required for PoE", "the tool's pose at q = 0 (PoE only)"),
    key("the file", "tool", "table", "", "identity", "the tool frame after the last DH row (DH only)"),
    key("the file", "joint", "array of tables", "", "required", "the joints (DH: the rows), base first"),
    key("the file", "mass", "array of tables", "", "none", "the bodies, one [[mass]] each"),
    key("the file", "radii", "table", "", "the built-in arm's", "the nut arm's collision parts (a chain of its shape only)"),
    key("the file", "beam", "array of tables", "", "none: rigid links", "the links' tubes, one [[beam]] each (deflection)"),
    key("[model]", "name", "string", "", "none", "the arm's name"),
    key("[model]", "kind", "string", "", "required", "\"poe\" (screws and a home pose) or \"dh\" (a DH table)"),
    key("[model]", "convention", "string", "", "required for DH", "\"standard\" or \"modified\" (Craig); never guessed"),
    key("[model]", "tool_axis", "[x, y, z]", "unitless", "+x for the nut arm's shape, else +z", "the tool's pointing direction in the tool frame (normalised on read)"),
    key("[units]", "length", "string", "", "required", "\"m\", \"cm\" or \"mm\""),
    key("[units]", "angle", "string", "", "required", "\"deg\" or \"rad\""),
    key("[units]", "mass", "string", "", "required", "\"kg\" or \"g\""),
    key("[home] / [tool]", "xyz", "[x, y, z]", L, "required", "the frame's origin"),
    key("[home] / [tool]", "rpy", "[roll, pitch, yaw]", A, "[0, 0, 0]", "R = Rz(yaw) Ry(pitch) Rx(roll), as in URDF"),
    key(JOINT_POE, "name", "string", "", "joint0, joint1, ...", "counting moving joints"),
    key(JOINT_POE, "type", "string", "", "from the screw", "revolute or prismatic; must agree with the screw"),
    key(JOINT_POE, "screw", "[ωx, ωy, ωz, vx, vy, vz]", "ω unitless, v length unit", "required", "S = (ω, v) in the space frame at home; a slider's v (ω = 0) is a unit direction"),
    key(JOINT_POE, "limits", "[lower, upper]", J, "unlimited", "-inf or inf leave a side open"),
    key(JOINT_POE, "effort", "number", "N·m (slider: N)", "unlimited", "absent or inf: unlimited"),
    key(JOINT_POE, "velocity", "number", "angle (length) unit per s", "unlimited", ""),
    key(JOINT_POE, "acceleration", "number", "angle (length) unit per s²", "unlimited", ""),
    key(JOINT_POE, "armature", "number", "kg·m² (slider: kg)", "0", "reflected rotor inertia J_rotor·N², added to M's diagonal"),
    key(JOINT_POE, "stiffness", "number", "N·m/rad (slider: N/m)", "inf: rigid", "the drive's torsional (axial) stiffness"),
    key(JOINT_DH, "name", "string", "", "joint0, joint1, ...", "counting moving joints"),
    key(JOINT_DH, "type", "string", "", "required", "revolute, prismatic or fixed"),
    key(JOINT_DH, "a", "number", L, "required", "the row's a; a row's variable holds the joint's value at q = 0"),
    key(JOINT_DH, "alpha", "number", A, "required", "the row's α"),
    key(JOINT_DH, "d", "number", L, "required", "the row's d (a slider's offset)"),
    key(JOINT_DH, "theta", "number", A, "required", "the row's θ (a revolute joint's offset)"),
    key(JOINT_DH, "limits", "[lower, upper]", J, "unlimited", "-inf or inf leave a side open"),
    key(JOINT_DH, "effort", "number", "N·m (slider: N)", "unlimited", "absent or inf: unlimited"),
    key(JOINT_DH, "velocity", "number", "angle (length) unit per s", "unlimited", ""),
    key(JOINT_DH, "acceleration", "number", "angle (length) unit per s²", "unlimited", ""),
    key(JOINT_DH, "armature", "number", "kg·m² (slider: kg)", "0", "reflected rotor inertia J_rotor·N², added to M's diagonal"),
    key(JOINT_DH, "stiffness", "number", "N·m/rad (slider: N/m)", "inf: rigid", "the drive's torsional (axial) stiffness"),
    key(JOINT_FIXED, "name", "string", "", "none", "a fixed row moves nothing: no limits"),
    key(JOINT_FIXED, "type", "string", "", "required", "\"fixed\""),
    key(JOINT_FIXED, "a", "number", L, "required", ""),
    key(JOINT_FIXED, "alpha", "number", A, "required", ""),
    key(JOINT_FIXED, "d", "number", L, "required", ""),
    key(JOINT_FIXED, "theta", "number", A, "required", ""),
    key("[[mass]]", "link", "integer", "", "required", "0 is the base, i + 1 the link joint i moves"),
    key("[[mass]]", "mass", "number", "mass unit", "required", ""),
    key("[[mass]]", "at", "[x, y, z]", L, "required", "the centre of mass in the base frame with the arm at home"),
    key("[[mass]]", "inertia", "[ixx, ixy, ixz, iyy, iyz, izz]", "mass unit × length unit²", "a point mass", "about the centre of mass"),
    key("[[mass]]", "rpy", "[roll, pitch, yaw]", A, "[0, 0, 0]", "the axes of inertia in the base frame at home"),
    key("[radii]", "column", "number", L, "0.08 m", "the column on the base"),
    key("[radii]", "sleeve", "number", L, "0.05 m", "the boom sleeve"),
    key("[radii]", "slider", "number", L, "0.035 m", "the slider tube"),
    key("[radii]", "forearm", "number", L, "0.03 m", "the forearm"),
    key("[radii]", "socket", "number", L, "0.02 m", "the socket"),
    key("[radii]", "socket_length", "number", L, "0.06 m", "the socket's length, ending at the tool point"),
    key("[[beam]]", "name", "string", "", "required", "the beam's name"),
    key("[[beam]]", "root_link", "integer", "", "required", "the link the beam's root is fixed to (0: base)"),
    key("[[beam]]", "root", "array of 3 numbers", "length unit", "required", "the root's position at home, base frame"),
    key("[[beam]]", "tip_link", "integer", "", "required", "the link the tip rides on"),
    key("[[beam]]", "tip", "array of 3 numbers", "length unit", "required", "the tip's position at home, base frame"),
    key("[[beam]]", "outer_diameter", "number", "length unit", "required", "the tube's outer diameter"),
    key("[[beam]]", "inner_diameter", "number", "length unit", "0: solid", "the tube's inner diameter"),
    key("[[beam]]", "youngs_modulus", "number", "Pa", "required", "E of the material"),
    key("[[beam]]", "shear_modulus", "number", "Pa", "required", "G of the material"),
];

/// The keys the reader accepts, table by table, from the lists it checks files against.
pub fn model_reader_keys() -> Vec<(String, Vec<&'static str>)> {
    // [model] of a DH file takes every key a PoE file's does, and its convention.
    debug_assert!(MODEL_POE.iter().all(|k| MODEL_DH.contains(k)));
    [
        ("the file", TOP_ALL),
        ("[model]", MODEL_DH),
        ("[units]", UNIT_KEYS),
        ("[home] / [tool]", POSE_KEYS),
        (JOINT_POE, POE_KEYS),
        (JOINT_DH, DH_KEYS),
        (JOINT_FIXED, FIXED_KEYS),
        ("[[mass]]", MASS_KEYS),
        ("[radii]", &RADII_KEYS),
        ("[[beam]]", BEAM_KEYS),
    ]
    .into_iter()
    .map(|(t, k)| (t.to_string(), k.to_vec()))
    .collect()
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::build::NutArmRadii;

    #[test]
    fn the_documented_keys_are_the_accepted_keys() {
        for (table, keys) in model_reader_keys() {
            let mut documented: Vec<_> = MODEL_KEYS
                .iter()
                .filter(|k| k.table == table)
                .map(|k| k.key)
                .collect();
            let mut accepted = keys.clone();
            documented.sort_unstable();
            accepted.sort_unstable();
            assert_eq!(documented, accepted, "{table}");
        }
        let tables: std::collections::BTreeSet<_> = MODEL_KEYS.iter().map(|k| k.table).collect();
        assert_eq!(tables.len(), model_reader_keys().len());
    }

    #[test]
    fn the_documented_radii_are_the_defaults() {
        let r = NutArmRadii::default();
        let values = [
            r.column,
            r.sleeve,
            r.slider,
            r.forearm,
            r.socket,
            r.socket_length,
        ];
        for (name, value) in RADII_KEYS.iter().zip(values) {
            let doc = MODEL_KEYS
                .iter()
                .find(|k| k.table == "[radii]" && k.key == *name)
                .unwrap();
            assert_eq!(doc.default, format!("{value} m"), "{name}");
        }
    }
}
