//! URDF in and out. The reader is checked against the nut arm's closed form and
//! against hand-computed placements; the writer by reading back what it wrote.
//! Tolerances: 1e-12 for positions of a round trip (exact decimal round trip, so
//! only the rpy extraction rounds), 1e-12 for closed forms.

use nutarm_core::algo::{fk, gravity_torques, jacobian, Frame};
use nutarm_core::build::{
    from_poe, from_urdf, nut_arm, to_urdf, JointOptions, NutArmParams, UrdfChain,
};
use nutarm_core::error::ModelError;
use nutarm_core::lie::Se3;
use nutarm_core::{Error, Model};
use proptest::prelude::*;

const G: [f64; 3] = [0.0, 0.0, -9.81];

fn read(text: &str) -> Result<Model, Error> {
    from_urdf(text, &UrdfChain::default())
}

fn parse_error(text: &str) -> (usize, String, String) {
    match read(text) {
        Err(Error::Parse {
            line,
            element,
            message,
        }) => (line, element, message),
        other => panic!("expected a parse error, got {other:?}"),
    }
}

fn max_diff(a: &[f64], b: &[f64]) -> f64 {
    a.iter()
        .zip(b)
        .map(|(x, y)| (x - y).abs())
        .fold(0.0, f64::max)
}

fn pose(t: &Se3) -> Vec<f64> {
    t.to_matrix().iter().flatten().copied().collect()
}

/// FK, all three Jacobians and gravity torques agree within `tol` at `q`.
fn assert_same_arm(a: &Model, b: &Model, q: &[f64], tol: f64) {
    assert_eq!(a.dof(), b.dof());
    let d = max_diff(&pose(&fk(a, q).unwrap()), &pose(&fk(b, q).unwrap()));
    assert!(d < tol, "fk differs by {d} at {q:?}");
    for frame in [Frame::Space, Frame::Body, Frame::World] {
        let (mut ja, mut jb) = (vec![0.0; 6 * a.dof()], vec![0.0; 6 * a.dof()]);
        jacobian(a, q, frame, &mut ja).unwrap();
        jacobian(b, q, frame, &mut jb).unwrap();
        assert!(
            max_diff(&ja, &jb) < tol,
            "{frame:?} Jacobian differs at {q:?}"
        );
    }
    let (mut ga, mut gb) = (vec![0.0; a.dof()], vec![0.0; a.dof()]);
    gravity_torques(a, q, G, &mut ga).unwrap();
    gravity_torques(b, q, G, &mut gb).unwrap();
    assert!(
        max_diff(&ga, &gb) < tol,
        "gravity torques differ at {q:?}: {ga:?} vs {gb:?}"
    );
}

/// The nut arm written by hand as URDF, with the tool on a fixed link carrying its
/// mass, XML declaration with encoding, and the clutter of real files.
const HAND_NUT_ARM: &str = r#"<?xml version="1.0" encoding="UTF-8"?>
<robot name="nut_arm">
  <material name="grey"><color rgba="0.5 0.5 0.5 1"/></material>
  <link name="base"><visual><geometry><mesh filename="package://nut_arm/base.stl"/></geometry></visual></link>
  <joint name="base_yaw" type="revolute">
    <parent link="base"/><child link="turret"/>
    <axis xyz="0 0 2"/>
    <limit lower="-3.141592653589793" upper="3.141592653589793" effort="1" velocity="1"/>
  </joint>
  <link name="turret"/>
  <joint name="shoulder_pitch" type="revolute">
    <parent link="turret"/><child link="boom"/>
    <origin xyz="0 0 0.5"/>
    <axis xyz="0 -1 0"/>
    <limit lower="-1.5533430342749532" upper="1.5707963267948966" effort="1" velocity="1"/>
  </joint>
  <link name="boom"><inertial><mass value="0.05"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial>
    <collision><geometry><box size="1 1 1"/></geometry></collision></link>
  <joint name="boom_extension" type="prismatic">
    <parent link="boom"/><child link="slider"/>
    <limit lower="0" upper="1" effort="1" velocity="1"/>
  </joint>
  <link name="slider"/>
  <joint name="elbow_mount" type="fixed">
    <parent link="slider"/><child link="elbow_block"/>
    <origin xyz="1.1 0 0" rpy="0 0 0"/>
    <axis xyz="0 0 0"/>
  </joint>
  <link name="elbow_block"><inertial><origin xyz="0 0 0"/><mass value="0.1"/></inertial></link>
  <joint name="elbow_pitch" type="revolute">
    <parent link="elbow_block"/><child link="forearm"/>
    <axis xyz="0 -1 0"/>
    <limit lower="-3.12413936106985" upper="3.12413936106985" effort="1" velocity="1"/>
  </joint>
  <link name="forearm"/>
  <joint name="tool_mount" type="fixed">
    <parent link="forearm"/><child link="tool"/>
    <origin xyz="0.5 0 0"/>
  </joint>
  <link name="tool"><inertial><origin xyz="0 0 0"/><mass value="0.05"/></inertial></link>
  <transmission name="t1"><type>SimpleTransmission</type><joint name="base_yaw"><hardwareInterface>x</hardwareInterface></joint></transmission>
  <gazebo reference="boom"><material>Gazebo/Grey</material></gazebo>
</robot>
"#;

fn sample_q(model: &Model, u: &[f64]) -> Vec<f64> {
    model
        .joints()
        .iter()
        .zip(u)
        .map(|(j, &t)| {
            let [lo, hi] = j.limits;
            let (lo, hi) = (lo.max(-4.0), hi.min(4.0));
            lo + t * (hi - lo)
        })
        .collect()
}

#[test]
fn hand_written_nut_arm_matches_the_closed_form_and_masses() {
    let urdf = read(HAND_NUT_ARM).unwrap();
    let arm = nut_arm(&NutArmParams::default()).unwrap();
    let names: Vec<&str> = urdf.joints().iter().map(|j| j.name.as_str()).collect();
    assert_eq!(
        names,
        [
            "base_yaw",
            "shoulder_pitch",
            "boom_extension",
            "elbow_pitch"
        ]
    );
    let (l0, l1, l3) = (0.5, 1.1, 0.5);
    for k in 0..50 {
        let u: Vec<f64> = (0..4)
            .map(|i| ((k * 7 + i * 3) % 11) as f64 / 10.0)
            .collect();
        let q = sample_q(&urdf, &u);
        // Closed form of docs/conventions.md: p = (0,0,L0) + (L1+q2) u(q0,q1) + L3 u(q0,q1+q3).
        let dir = |a: f64, b: f64| [a.cos() * b.cos(), a.sin() * b.cos(), b.sin()];
        let (u1, u2) = (dir(q[0], q[1]), dir(q[0], q[1] + q[3]));
        let p: Vec<f64> = (0..3)
            .map(|i| [0.0, 0.0, l0][i] + (l1 + q[2]) * u1[i] + l3 * u2[i])
            .collect();
        let t = fk(&urdf, &q).unwrap();
        assert!(max_diff(&t.trans, &p) < 1e-12, "tool position at {q:?}");
        assert_same_arm(&urdf, &arm, &q, 1e-12);
    }
}

#[test]
fn a_mass_on_a_fixed_tool_link_counts_in_gravity_torques() {
    let without = HAND_NUT_ARM.replace("<link name=\"tool\"><inertial><origin xyz=\"0 0 0\"/><mass value=\"0.05\"/></inertial></link>", "<link name=\"tool\"/>");
    let (a, b) = (read(HAND_NUT_ARM).unwrap(), read(&without).unwrap());
    let q = [0.0, 0.0, 0.0, 0.0];
    let (mut ga, mut gb) = ([0.0; 4], [0.0; 4]);
    gravity_torques(&a, &q, G, &mut ga).unwrap();
    gravity_torques(&b, &q, G, &mut gb).unwrap();
    // The tool mass 0.05 kg sits L1 + L3 = 1.6 m out from the shoulder axis: 0.05·9.81·1.6
    // N·m more at the shoulder (which pitches about −y, so raising needs positive τ).
    assert!(
        (ga[1] - gb[1] - 0.05 * 9.81 * 1.6).abs() < 1e-12,
        "{ga:?} vs {gb:?}"
    );
}

#[test]
fn writer_round_trips_the_nut_arm() {
    let arm = nut_arm(&NutArmParams::default()).unwrap();
    let text = to_urdf(&arm, "nut_arm").unwrap();
    let back = read(&text).unwrap();
    assert_eq!(
        back.joints().iter().map(|j| j.limits).collect::<Vec<_>>(),
        arm.joints().iter().map(|j| j.limits).collect::<Vec<_>>()
    );
    for k in 0..50 {
        let u: Vec<f64> = (0..4)
            .map(|i| ((k * 5 + i * 7) % 13) as f64 / 12.0)
            .collect();
        assert_same_arm(&arm, &back, &sample_q(&arm, &u), 1e-12);
    }
}

#[test]
fn writer_refuses_helical_joints_and_writes_continuous_and_unbounded_sliders() {
    let screws = [
        [0.0, 0.0, 1.0, 0.0, 0.0, 0.1],
        [0.0, 0.0, 0.0, 1.0, 0.0, 0.0],
    ];
    let helical = from_poe(&screws, &Se3::IDENTITY, &JointOptions::default()).unwrap();
    assert!(
        matches!(to_urdf(&helical, "h"), Err(Error::Model(ModelError::HelicalInUrdf { joint })) if joint == helical.joints()[0].name)
    );
    let screws = [
        [0.0, 0.0, 1.0, 0.0, 0.0, 0.0],
        [0.0, 0.0, 0.0, 1.0, 0.0, 0.0],
    ];
    let free = from_poe(&screws, &Se3::IDENTITY, &JointOptions::default()).unwrap();
    let text = to_urdf(&free, "free").unwrap();
    assert!(text.contains("type=\"continuous\"") && text.contains("type=\"prismatic\""));
    let back = read(&text).unwrap();
    assert_eq!(back.joints()[0].limits, [f64::NEG_INFINITY, f64::INFINITY]);
    assert_eq!(back.joints()[1].limits, [f64::MIN, f64::MAX]);
}

#[test]
fn rpy_of_gimbal_lock_and_half_turns_round_trip() {
    use std::f64::consts::{FRAC_PI_2, PI};
    for rpy in [
        [0.3, FRAC_PI_2, -0.2],
        [0.3, -FRAC_PI_2, 0.7],
        [PI, 0.0, 0.0],
        [0.0, 0.0, PI],
        [PI, 0.1, PI],
    ] {
        let t = Se3::from_rpy([0.1, 0.2, 0.3], rpy);
        let screws = [[0.0, 0.0, 1.0, 0.0, 0.0, 0.0]];
        let model = from_poe(&screws, &t, &JointOptions::default()).unwrap();
        let back = read(&to_urdf(&model, "r").unwrap()).unwrap();
        assert_same_arm(&model, &back, &[0.4], 1e-12);
    }
}

proptest! {
    #![proptest_config(ProptestConfig { cases: 200, rng_seed: proptest::test_runner::RngSeed::Fixed(4), ..ProptestConfig::default() })]

    /// Random chains of revolute and prismatic joints with random axes, placements and
    /// masses survive the writer and the reader.
    #[test]
    fn random_chains_round_trip(
        joints in proptest::collection::vec((any::<bool>(), prop::array::uniform3(-1.0..1.0f64), prop::array::uniform3(-3.2..3.2f64), prop::array::uniform3(-1.0..1.0f64)), 1..7),
        tool_rpy in prop::array::uniform3(-3.2..3.2f64),
        u in prop::array::uniform7(0.0..1.0f64),
    ) {
        prop_assume!(joints.iter().all(|(_, axis, _, _)| axis.iter().map(|a| a * a).sum::<f64>() > 1e-3));
        let mut model_joints = Vec::new();
        for (i, (prismatic, axis, rpy, xyz)) in joints.iter().enumerate() {
            model_joints.push(nutarm_core::Joint {
                name: format!("j{i}"),
                kind: if *prismatic { nutarm_core::JointKind::Prismatic } else { nutarm_core::JointKind::Revolute },
                placement: Se3::from_rpy(*xyz, *rpy),
                axis: *axis,
                limits: [-2.0, 2.0],
            });
        }
        let n = model_joints.len();
        let masses = (0..=n).map(|k| nutarm_core::PointMass { link: k, mass: 0.1 + k as f64, com: [0.1 * k as f64, -0.2, 0.3] }).collect();
        let model = Model::new(model_joints, Se3::from_rpy([0.3, 0.0, -0.1], tool_rpy), masses).unwrap();
        let back = read(&to_urdf(&model, "random").unwrap()).unwrap();
        assert_same_arm(&model, &back, &sample_q(&model, &u[..n]), 1e-9);
    }
}

#[test]
fn chains_pick_base_and_tip_and_list_the_leaves() {
    let two_leaves = r#"<robot name="y">
  <link name="a"/><link name="b"/><link name="c"/>
  <joint name="ab" type="continuous"><parent link="a"/><child link="b"/><axis xyz="0 0 1"/></joint>
  <joint name="ac" type="continuous"><parent link="a"/><child link="c"/><axis xyz="0 1 0"/></joint>
</robot>"#;
    let (_, _, msg) = parse_error(two_leaves);
    assert!(
        msg.contains("2 leaf links (b, c)") && msg.contains("tip="),
        "{msg}"
    );
    let chain = UrdfChain {
        base: None,
        tip: Some("c".into()),
    };
    let m = from_urdf(two_leaves, &chain).unwrap();
    assert_eq!(
        m.joints()
            .iter()
            .map(|j| j.name.as_str())
            .collect::<Vec<_>>(),
        ["ac"]
    );
    let chain = UrdfChain {
        base: Some("b".into()),
        tip: Some("c".into()),
    };
    assert!(
        matches!(from_urdf(two_leaves, &chain), Err(Error::Parse { message, .. }) if message.contains("not below"))
    );
}

#[test]
fn errors_name_the_line_and_element() {
    let text = "<robot name=\"r\">\n<link name=\"a\"/>\n<link name=\"b\"/>\n<joint name=\"j\" type=\"revolute\">\n  <parent link=\"a\"/><child link=\"b\"/>\n  <axis xyz=\"0 0 0\"/>\n  <limit lower=\"0\" upper=\"1\"/>\n</joint>\n</robot>";
    let (line, element, msg) = parse_error(text);
    assert_eq!(line, 6);
    assert_eq!(element, "<axis> in <joint name=\"j\">");
    assert!(msg.contains("zero length"));
    // The same zero axis on a fixed joint is fine.
    let fixed = text.replace("revolute", "fixed");
    assert_eq!(read(&fixed).unwrap().dof(), 0);
}

#[test]
fn dtds_are_refused_even_empty_ones() {
    let (line, _, msg) = parse_error(
        "<?xml version=\"1.0\"?>\n<!DOCTYPE robot>\n<robot name=\"r\"><link name=\"a\"/></robot>",
    );
    assert!(msg.contains("DTD"), "{msg} (line {line})");
}

#[test]
fn text_over_the_bound_is_refused_before_parsing() {
    let big = format!(
        "<robot name=\"r\"><link name=\"a\"/>{}</robot>",
        " ".repeat(nutarm_core::build::urdf::MAX_TEXT_BYTES)
    );
    let (_, _, msg) = parse_error(&big);
    assert!(msg.contains("over the bound"), "{msg}");
}

#[test]
fn element_count_is_bounded() {
    let n = nutarm_core::build::urdf::MAX_NODES as usize;
    let many = format!(
        "<robot name=\"r\"><link name=\"a\"/>{}</robot>",
        "<x/>".repeat(n)
    );
    assert!(many.len() < nutarm_core::build::urdf::MAX_TEXT_BYTES);
    let (_, _, msg) = parse_error(&many);
    assert!(msg.contains("more than 1000000 XML nodes"), "{msg}");
}

/// Found by the fuzzer: a turn about y alone was written as (π, π − p, π), and sin π =
/// 1.2e-16 leaked into the other axes (1e291 m of error behind a 1e308 m offset).
#[test]
fn a_turn_about_one_axis_is_written_as_one() {
    for pitch in [2.0, -2.0, 3.0] {
        let tool = Se3::from_rpy([0.0, 1e300, 0.0], [0.0, pitch, 0.0]);
        let model = from_poe(
            &[[0.0, 0.0, 1.0, 0.0, 0.0, 0.0]],
            &tool,
            &JointOptions::default(),
        )
        .unwrap();
        let back = read(&to_urdf(&model, "y").unwrap()).unwrap();
        let r = back.tool().rot;
        assert_eq!(
            [r[0][1], r[1][0], r[1][2], r[2][1]],
            [0.0; 4],
            "pitch {pitch}: {r:?}"
        );
        assert!((r[0][0] - pitch.cos()).abs() < 1e-15 && (r[0][2] - pitch.sin()).abs() < 1e-15);
    }
}

#[test]
fn fixed_offsets_that_overflow_when_folded_are_a_parse_error() {
    let text = r#"<robot name="r">
  <link name="a"/><link name="b"/><link name="c"/>
  <joint name="ab" type="fixed"><parent link="a"/><child link="b"/><origin xyz="1e308 0 0"/></joint>
  <joint name="bc" type="fixed"><parent link="b"/><child link="c"/><origin xyz="1e308 0 0"/></joint>
</robot>"#;
    let (line, element, msg) = parse_error(text);
    assert_eq!((line, element.as_str()), (1, "<robot>"));
    assert!(msg.contains("finite"), "{msg}");
}
