//! Bad input gives a typed error naming the problem, never a panic or a NaN.

#![allow(clippy::needless_range_loop)] // index loops compare arrays entry by entry

mod common;

use common::*;
use nutarm_core::algo::batch::{self, Rows};
use nutarm_core::algo::{self, Frame};
use nutarm_core::build::{self, DhConvention, JointOptions, NutArmParams};
use nutarm_core::lie::Se3;
use nutarm_core::{Error, Joint, JointKind, Model};

#[test]
fn wrong_length_and_non_finite_q() {
    let model = nut_arm();
    let e = algo::fk(&model, &[0.0; 3]).unwrap_err();
    assert_eq!(e.to_string(), "q has 3 values, the arm has 4 joints");
    let e = algo::fk(&model, &[0.0, f64::NAN, 0.0, 0.0]).unwrap_err();
    assert!(matches!(e, Error::NonFinite { .. }));
    assert!(e.to_string().starts_with("q[1] = NaN"), "{e}");
    let e = Rows::new(&model, &[0.0, 0.0, 0.0, 0.0, 0.0, f64::INFINITY, 0.0, 0.0]).unwrap_err();
    assert!(e.to_string().starts_with("q[1, 1] = inf"), "{e}");
    let e = Rows::new(&model, &[0.0; 6]).unwrap_err();
    assert!(matches!(e, Error::Shape { .. }), "{e}");
    // A long batch is checked in parallel: the error still names the first bad row.
    let mut qs = vec![0.0; 4 * 100_000];
    qs[4 * 70_001 + 3] = f64::NAN;
    qs[4 * 90_000] = f64::NAN;
    let e = Rows::new(&model, &qs).unwrap_err();
    assert!(e.to_string().starts_with("q[70001, 3] = NaN"), "{e}");
    // The output must fit the batch.
    let rows = Rows::new(&model, &[0.0; 8]).unwrap();
    let e = batch::fk_batch(&model, &rows, &mut [0.0; 31]).unwrap_err();
    assert!(e.to_string().contains("2 rows of 16 need 32"), "{e}");
    assert!(matches!(
        e,
        Error::Shape {
            got: 31,
            expected: 32,
            ..
        }
    ));
}

/// One pass counts the configurations outside the limits and finds the first, in a
/// short batch and in a long, parallel one.
#[test]
fn rows_count_limit_violations() {
    let model = nut_arm();
    for n in [10, 100_000] {
        let mut qs = vec![0.0; 4 * n];
        for row in [3, 7, n - 1] {
            qs[4 * row + 2] = 1.5; // the slider past its 1 m
        }
        let rows = Rows::new(&model, &qs).unwrap();
        assert_eq!(rows.outside_limits(), (3, Some(3)));
        assert_eq!(rows.len(), n);
    }
}

#[test]
fn limits_are_reported_by_joint() {
    let model = nut_arm();
    assert!(
        model
            .limit_violation(&[0.0, 90.0 * DEG, 1.0, -179.0 * DEG])
            .is_none(),
        "limits are inclusive"
    );
    let e = model.limit_violation(&[0.0, 0.0, 1.5, 0.0]).unwrap();
    assert_eq!(
        e.to_string(),
        "q[2] = 1.5 is outside the limits [0, 1] of joint 'boom_extension'"
    );
}

#[test]
fn bad_screws_and_home() {
    let opts = JointOptions::default();
    let e = build::from_poe(&[[0.0; 6]], &Se3::IDENTITY, &opts).unwrap_err();
    assert_eq!(e.to_string(), "screws[0] has zero length (ω = 0 and v = 0)");
    let e = build::from_poe(&[[0.0, 0.0, 2.0, 0.0, 0.0, 0.0]], &Se3::IDENTITY, &opts).unwrap_err();
    assert!(e.to_string().contains("‖ω‖ = 2"), "{e}");
    let e = build::from_poe(&[[0.0, 0.0, 0.0, 0.0, 3.0, 0.0]], &Se3::IDENTITY, &opts).unwrap_err();
    assert!(e.to_string().contains("‖v‖ = 3"), "{e}");
    let sheared = Se3 {
        rot: [[1.0, 0.1, 0.0], [0.0, 1.0, 0.0], [0.0, 0.0, 1.0]],
        trans: [0.0; 3],
    };
    let e = build::from_poe(&[[0.0, 0.0, 1.0, 0.0, 0.0, 0.0]], &sheared, &opts).unwrap_err();
    assert!(
        e.to_string()
            .starts_with("the home pose M is not a rigid transform"),
        "{e}"
    );
    let mirror = Se3 {
        rot: [[-1.0, 0.0, 0.0], [0.0, 1.0, 0.0], [0.0, 0.0, 1.0]],
        trans: [0.0; 3],
    };
    let e = build::from_poe(&[[0.0, 0.0, 1.0, 0.0, 0.0, 0.0]], &mirror, &opts).unwrap_err();
    assert!(e.to_string().contains("det = -1"), "{e}");
    let e = build::from_poe(
        &[[0.0, 0.0, 1.0, 0.0, f64::NAN, 0.0]],
        &Se3::IDENTITY,
        &opts,
    )
    .unwrap_err();
    assert!(e.to_string().starts_with("screws[0][4] = NaN"), "{e}");
}

#[test]
fn bad_joints() {
    let joint = |name: &str, axis, limits| Joint {
        name: name.into(),
        kind: JointKind::Revolute,
        placement: Se3::IDENTITY,
        axis,
        limits,
    };
    let e = Model::new(
        vec![joint("elbow", [0.0; 3], [-1.0, 1.0])],
        Se3::IDENTITY,
        vec![],
    )
    .unwrap_err();
    assert_eq!(e.to_string(), "joint 0 ('elbow') axis has zero length");
    let e = Model::new(
        vec![joint("elbow", [0.0, 0.0, 1.0], [1.0, -1.0])],
        Se3::IDENTITY,
        vec![],
    )
    .unwrap_err();
    assert!(
        e.to_string()
            .contains("lower limit must not exceed the upper"),
        "{e}"
    );
    let e = Model::new(
        vec![
            joint("a", [0.0, 0.0, 1.0], [-1.0, 1.0]),
            joint("a", [1.0, 0.0, 0.0], [-1.0, 1.0]),
        ],
        Se3::IDENTITY,
        vec![],
    )
    .unwrap_err();
    assert!(e.to_string().contains("both named 'a'"), "{e}");
}

#[test]
fn bad_options() {
    assert!(matches!(
        "craig".parse::<DhConvention>(),
        Err(Error::UnknownConvention(_))
    ));
    assert!("spatial"
        .parse::<Frame>()
        .unwrap_err()
        .to_string()
        .contains("frame='spatial'"));
    let e = build::nut_arm(&NutArmParams {
        lengths: [0.5, -1.0, 0.5],
        ..Default::default()
    })
    .unwrap_err();
    assert!(e.to_string().starts_with("lengths[1] = -1"), "{e}");
    let e = build::nut_arm(&NutArmParams {
        masses: [0.05, f64::NAN, 0.05],
        ..Default::default()
    })
    .unwrap_err();
    assert!(e.to_string().contains("masses[1]"), "{e}");
}

/// The fields say what the message says: each number the message shows is a field.
#[test]
fn fields_carry_the_values_the_message_names() {
    use nutarm_core::error::Field;
    let model = build::nut_arm(&NutArmParams::default()).unwrap();
    let e = Rows::new(&model, &[0.0; 6]).unwrap_err();
    assert_eq!(
        e.fields(),
        [
            ("what", Field::Text("q")),
            ("got", Field::Int(6)),
            ("expected", Field::Int(4))
        ]
    );
    assert_eq!(e.to_string(), "q has 6 values, 1 rows of 4 need 4");
    let screws = [[0.0, 0.0, 1.0, 0.0, 0.0, 0.0]; 2];
    let options = JointOptions {
        names: Some(vec!["yaw".into(), "roll".into()]),
        limits: Some(vec![[-1.0, 1.0], [1.0, -1.0]]),
    };
    let e = build::from_poe(&screws, &Se3::IDENTITY, &options).unwrap_err();
    let f = e.fields();
    assert!(f.contains(&("index", Field::Int(1))), "{f:?}");
    assert!(f.contains(&("joint", Field::Text("roll"))), "{f:?}");
    assert!(f.contains(&("lower", Field::Float(1.0))), "{f:?}");
    assert!(f.contains(&("upper", Field::Float(-1.0))), "{f:?}");
    assert!(
        e.to_string().contains("joint 1 ('roll') limits [1, -1]"),
        "{e}"
    );
}
