//! The scene file's keys as documented (`nutarm help scene`), and the keys the reader
//! accepts, table by table, taken from its own lists; a test holds them equal.

use super::job::JOB_KEYS;
use super::{obstacle_keys, BASE_KEYS, NUT_KEYS, OBSTACLE_KEYS, TOP_KEYS, TYPES, UNIT_KEYS};
use crate::text::{key, FileKey};

const L: &str = "length unit";
const A: &str = "angle unit";
const XYZ: &str = "[x, y, z]";

/// Every key of a scene file. Positions are in the world frame.
#[rustfmt::skip]
pub const SCENE_KEYS: &[FileKey] = &[
    key("the file", "units", "table", "", "{ length = \"m\", angle = \"deg\" }", "the units of every length and angle below"),
    key("the file", "base", "table", "", "none: the arm at the origin", "where the command line and viewer mount the arm (world_T_base)"),
    key("the file", "obstacle", "array of tables", "", "none", "the obstacles, one [[obstacle]] each"),
    key("the file", "nut", "array of tables", "", "none", "the nuts to tighten, one [[nut]] each"),
    key("the file", "job", "array of tables", "", "none", "jobs over the file's nuts (pattern, passes), one [[job]] each"),
    key("[units]", "length", "string", "", "\"m\"", "\"m\", \"cm\" or \"mm\""),
    key("[units]", "angle", "string", "", "\"deg\"", "\"deg\" or \"rad\""),
    key("[[obstacle]]", "name", "string", "", "required", "unique among the obstacles"),
    key("[[obstacle]]", "type", "string", "", "required", "plane, box, sphere, cylinder, capsule or mesh: the keys below"),
    key("type = \"plane\"", "point", XYZ, L, "[0, 0, 0]", "a point of the plane"),
    key("type = \"plane\"", "normal", XYZ, "unitless", "required", "points out of the solid side (normalised on read)"),
    key("type = \"box\"", "size", XYZ, L, "required", "full extents along the box's axes, each > 0"),
    key("type = \"box\"", "position", XYZ, L, "[0, 0, 0]", "the centre"),
    key("type = \"box\"", "rpy", "[roll, pitch, yaw]", A, "[0, 0, 0]", "R = Rz(yaw) Ry(pitch) Rx(roll), as in URDF"),
    key("type = \"sphere\"", "radius", "number", L, "required", "> 0"),
    key("type = \"sphere\"", "position", XYZ, L, "[0, 0, 0]", "the centre"),
    key("type = \"sphere\"", "rpy", "[roll, pitch, yaw]", A, "[0, 0, 0]", "as for a box"),
    key("type = \"cylinder\"", "radius", "number", L, "required", "> 0"),
    key("type = \"cylinder\"", "length", "number", L, "required", "> 0, along the pose's z axis, centred on position"),
    key("type = \"cylinder\"", "position", XYZ, L, "[0, 0, 0]", "the centre"),
    key("type = \"cylinder\"", "rpy", "[roll, pitch, yaw]", A, "[0, 0, 0]", "as for a box"),
    key("type = \"capsule\"", "a", XYZ, L, "required", "one end of the axis segment, in the pose's frame"),
    key("type = \"capsule\"", "b", XYZ, L, "required", "the other end"),
    key("type = \"capsule\"", "radius", "number", L, "required", "> 0"),
    key("type = \"capsule\"", "position", XYZ, L, "[0, 0, 0]", "the frame of a and b"),
    key("type = \"capsule\"", "rpy", "[roll, pitch, yaw]", A, "[0, 0, 0]", "as for a box"),
    key("type = \"mesh\"", "file", "string", "", "required", "an .stl or .obj file, relative to the scene file; its vertices in length units"),
    key("type = \"mesh\"", "scale", "number or [x, y, z]", "unitless", "1", "multiplies the vertices, each > 0"),
    key("type = \"mesh\"", "position", XYZ, L, "[0, 0, 0]", "the mesh frame's origin"),
    key("type = \"mesh\"", "rpy", "[roll, pitch, yaw]", A, "[0, 0, 0]", "as for a box"),
    key("[[nut]]", "name", "string", "", "required", "unique among the nuts"),
    key("[[nut]]", "position", XYZ, L, "required", "where the socket seats: the tool point"),
    key("[[nut]]", "axis", XYZ, "unitless", "required", "the bolt's axis, out of the surface toward the tool (normalised on read)"),
    key("[[nut]]", "torque", "number", "N·m", "0", "the tightening moment the socket applies about −axis (negative loosens)"),
    key("[[nut]]", "breakaway", "number", "", "1", "a factor ≥ 1 on the torque: a seized nut's once-only breakaway"),
    key("[[nut]]", "push", "number", "N", "0", "the force the socket applies along −axis"),
    key("[[nut]]", "tolerance", "number", A, "0", "the largest misalignment of the tool axis accepted, at most 90°"),
    key("[[nut]]", "standoff", "number", L, "0.05 m", "the straight approach along the bolt that must be free"),
    key("[[nut]]", "seat", "number", L, "0", "how much of the socket's end may touch the nut"),
    key("[base]", "position", "array of 3 numbers", L, "[0, 0, 0]", "the base's origin in the world"),
    key("[base]", "rpy", "array of 3 numbers", A, "[0, 0, 0]", "the base's orientation, R = Rz(y) Ry(p) Rx(r)"),
    key("[[job]]", "name", "string", "", "required", "the job's name"),
    key("[[job]]", "nuts", "array of strings", "", "every nut, in the file's order", "the nuts of the joint, each once"),
    key("[[job]]", "pattern", "string", "", "\"star\"", "star (PCC-1 legacy cross), given or optimize"),
    key("[[job]]", "passes", "array of numbers", "% of each nut's torque", "[30, 60, 100]", "the passes of rising torque"),
    key("[[job]]", "check_pass", "boolean", "", "false", "a pass at 100 % round the circle after the pattern"),
];

/// The keys the reader accepts, table by table, from the lists it checks files against.
pub fn scene_reader_keys() -> Vec<(String, Vec<&'static str>)> {
    let mut out = vec![
        ("the file".to_string(), TOP_KEYS.to_vec()),
        ("[units]".to_string(), UNIT_KEYS.to_vec()),
        ("[[obstacle]]".to_string(), OBSTACLE_KEYS.to_vec()),
    ];
    for kind in TYPES {
        out.push((format!("type = \"{kind}\""), obstacle_keys(kind).to_vec()));
    }
    out.push(("[[nut]]".to_string(), NUT_KEYS.to_vec()));
    out.push(("[base]".to_string(), BASE_KEYS.to_vec()));
    out.push(("[[job]]".to_string(), JOB_KEYS.to_vec()));
    out
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::geometry::mesh::MeshSource;
    use crate::scene::parse_scene;

    struct NoMeshes;
    impl MeshSource for NoMeshes {
        fn bytes(&self, name: &str) -> Result<Vec<u8>, String> {
            Err(format!("no mesh {name} here"))
        }
    }

    #[test]
    fn the_documented_keys_are_the_accepted_keys() {
        for (table, keys) in scene_reader_keys() {
            let documented: Vec<_> = SCENE_KEYS
                .iter()
                .filter(|k| k.table == table)
                .map(|k| k.key)
                .collect();
            assert_eq!(documented, keys, "{table}");
        }
        let tables: std::collections::BTreeSet<_> = SCENE_KEYS.iter().map(|k| k.table).collect();
        assert_eq!(tables.len(), scene_reader_keys().len());
    }

    #[test]
    fn the_documented_nut_defaults_are_the_readers() {
        let scene = parse_scene(
            "[[nut]]\nname = \"n\"\nposition = [1, 0, 0]\naxis = [0, 0, 1]\n",
            &NoMeshes,
        )
        .unwrap();
        let nut = &scene.nuts()[0];
        let default = |k: &str| {
            SCENE_KEYS
                .iter()
                .find(|d| d.table == "[[nut]]" && d.key == k)
                .unwrap()
                .default
        };
        assert_eq!((nut.torque, default("torque")), (0.0, "0"));
        assert_eq!((nut.push, default("push")), (0.0, "0"));
        assert_eq!((nut.tolerance, default("tolerance")), (0.0, "0"));
        assert_eq!((nut.seat, default("seat")), (0.0, "0"));
        assert_eq!((nut.standoff, default("standoff")), (0.05, "0.05 m"));
    }
}
