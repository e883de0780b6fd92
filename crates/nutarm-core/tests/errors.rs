//! Bad input gives a typed error naming the problem, never a panic or a NaN.

#![allow(clippy::needless_range_loop)] // index loops compare arrays entry by entry

mod common;

use common::*;
use nutarm_core::algo::{self, batch, Frame};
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
    let mut out = vec![0.0; 32];
    let e = batch::fk_batch(
        &model,
        &[0.0, 0.0, 0.0, 0.0, 0.0, f64::INFINITY, 0.0, 0.0],
        &mut out,
    )
    .unwrap_err();
    assert!(e.to_string().starts_with("q[1, 1] = inf"), "{e}");
    let e = batch::fk_batch(&model, &[0.0; 6], &mut out).unwrap_err();
    assert!(matches!(e, Error::Shape { .. }), "{e}");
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
        .contains("unknown frame 'spatial'"));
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
