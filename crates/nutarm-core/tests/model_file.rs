//! The TOML model-file reader and writer in Rust. References: the built-in arm's
//! builder (`nut_arm`), which shares no code with the reader's units and tables, and
//! the shipped files' own comments for the lines at fault. Exact where the numbers are
//! (the nut arm's file in cm and g gives the built-in arm bit for bit); 1e-12 for the
//! DH table, whose frames differ.

use nutarm_core::algo::fk;
use nutarm_core::build::NutArmRadii;
use nutarm_core::build::{from_toml, nut_arm, to_toml, NutArmParams};
use nutarm_core::{Error, MotionLimits};
use proptest::prelude::*;

const NUT_ARM: &str = include_str!("../../../models/nut_arm.toml");
const DH: &str = include_str!("../../../models/seed_dh_corrected.toml");

fn parse_error(text: &str) -> (usize, String, String) {
    match from_toml(text) {
        Err(Error::Parse {
            line,
            element,
            message,
        }) => (line, element, message),
        other => panic!("expected a parse error, got {other:?}"),
    }
}

fn line_of(text: &str, fragment: &str) -> usize {
    1 + text
        .lines()
        .position(|l| l.contains(fragment))
        .expect("the fragment is in the text")
}

#[test]
fn the_shipped_nut_arm_file_is_the_built_in_arm() {
    let file = from_toml(NUT_ARM).unwrap();
    assert_eq!(file.model, nut_arm(&NutArmParams::default()).unwrap());
    assert_eq!(file.name.as_deref(), Some("nut_arm"));
    assert_eq!(file.geometry.map(|g| g.shapes().len()), Some(5));
}

#[test]
fn the_dh_table_is_the_nut_arm_too() {
    let dh = from_toml(DH).unwrap().model;
    let arm = nut_arm(&NutArmParams::default()).unwrap();
    for q in [[0.0; 4], [0.3, -0.4, 0.7, 1.1], [-2.0, 1.2, 0.1, -2.5]] {
        let (a, b) = (fk(&dh, &q).unwrap(), fk(&arm, &q).unwrap());
        for k in 0..3 {
            assert!((a.trans[k] - b.trans[k]).abs() < 1e-12);
            assert!((0..3).all(|c| (a.rot[k][c] - b.rot[k][c]).abs() < 1e-12));
        }
    }
    assert_eq!(dh.tool_axis(), [1.0, 0.0, 0.0]);
}

#[test]
fn unknown_keys_name_their_line_and_the_nearest_key() {
    let text = NUT_ARM.replace("limits = [0, 100]", "limit = [0, 100]");
    let (line, element, message) = parse_error(&text);
    assert_eq!(line, line_of(&text, "limit = [0, 100]"));
    assert_eq!(element, "limit in [[joint]] 2");
    assert!(message.starts_with("unknown key 'limit' (did you mean 'limits'?)"));

    let text = DH.replace("theta = 90", "theta = 0\noffset = 90");
    let (line, element, message) = parse_error(&text);
    assert_eq!(
        (line, element.as_str()),
        (line_of(&text, "offset = 90"), "offset in [[joint]] 1")
    );
    assert!(!message.contains("did you mean"), "{message}");
}

#[test]
fn builder_errors_point_at_the_row_that_caused_them() {
    let text = NUT_ARM.replace("[0, -1, 0, 50, 0, 0]", "[0, -2, 0, 50, 0, 0]");
    let (line, element, message) = parse_error(&text);
    assert_eq!(
        (line, element.as_str()),
        (line_of(&text, "[0, -2, 0"), "screw in [[joint]] 1")
    );
    assert!(message.starts_with("‖ω‖ = 2, not 1"), "{message}");

    let text = DH.replace("limits = [0, 1]", "limits = [1, 0]");
    let (line, element, _) = parse_error(&text);
    assert_eq!(
        (line, element.as_str()),
        (line_of(&text, "[1, 0]"), "limits in [[joint]] 2")
    );

    // The fixed fifth row does not count: the fourth moving joint is row 3.
    let text = DH.replace("name = \"elbow_pitch\"", "name = \"base_yaw\"");
    let (line, element, _) = parse_error(&text);
    assert_eq!(element, "name in [[joint]] 3");
    assert_eq!(
        line,
        text.lines()
            .collect::<Vec<_>>()
            .iter()
            .rposition(|l| l.contains("\"base_yaw\""))
            .unwrap()
            + 1
    );
}

#[test]
fn the_writer_keeps_limits_radii_and_tool_axis() {
    let limits = [20.0, 10.0, 50.0, 5.0].map(|effort| MotionLimits {
        effort,
        velocity: 2.0,
        ..MotionLimits::UNLIMITED
    });
    let arm = nut_arm(&NutArmParams::default())
        .unwrap()
        .with_motion_limits(limits.to_vec())
        .unwrap()
        .with_tool_axis([0.0, 0.6, 0.8])
        .unwrap();
    let radii = NutArmRadii {
        socket: 0.015,
        ..NutArmRadii::default()
    };
    let back = from_toml(&to_toml(&arm, Some(&radii), "arm").unwrap()).unwrap();
    assert_eq!(back.model, arm);
    let socket = back
        .geometry
        .unwrap()
        .shapes()
        .last()
        .unwrap()
        .shape
        .clone();
    assert!(
        format!("{socket:?}").contains("radius: 0.015"),
        "{socket:?}"
    );
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(64))]
    /// Lengths and masses in any unit: the file reads back to the arm the builder
    /// makes from the same numbers in SI units.
    #[test]
    fn nut_arms_of_any_size_read_back_equal(
        l in prop::array::uniform3(0.05f64..3.0),
        m in prop::array::uniform3(0.0f64..5.0),
    ) {
        let arm = nut_arm(&NutArmParams { lengths: l, masses: m }).unwrap();
        let back = from_toml(&to_toml(&arm, None, "arm").unwrap()).unwrap().model;
        for q in [[0.0; 4], [0.3, -0.4, 0.7, 1.1]] {
            let (a, b) = (fk(&arm, &q).unwrap(), fk(&back, &q).unwrap());
            prop_assert!((0..3).all(|k| (a.trans[k] - b.trans[k]).abs() < 1e-12));
        }
        prop_assert_eq!(back.joints().iter().map(|j| j.limits).collect::<Vec<_>>(),
                        arm.joints().iter().map(|j| j.limits).collect::<Vec<_>>());
        for (a, b) in arm.masses().iter().zip(back.masses()) {
            prop_assert_eq!(a.mass, b.mass);
            prop_assert!((0..3).all(|k| (a.com[k] - b.com[k]).abs() < 1e-12));
        }
    }
}
