//! Dynamics against closed forms on one joint carrying a point mass: a pendulum in a
//! vertical plane, a slider, a helical joint; and the typed errors of degenerate inputs.

mod common;

use common::{nut_arm, rnea, G};
use nutarm_core::algo;
use nutarm_core::lie::Se3;
use nutarm_core::{Inertia, Joint, JointKind, Model, PointMass};

/// One joint about or along +z carrying a point mass at (r, 0, 0).
fn one_joint(kind: JointKind, r: f64, mass: f64) -> Model {
    let joint = Joint {
        name: "j".into(),
        kind,
        placement: Se3::IDENTITY,
        axis: [0.0, 0.0, 1.0],
        limits: [f64::NEG_INFINITY, f64::INFINITY],
    };
    let masses = vec![PointMass {
        link: 1,
        mass,
        com: [r, 0.0, 0.0],
    }];
    Model::new(vec![joint], Se3::IDENTITY, masses).unwrap()
}

#[test]
fn pendulum_in_a_vertical_plane_has_its_closed_form() {
    // Axis +z, gravity along −y: height y = r sin q, τ = m r² q̈ + m g r cos q.
    let (r, mass_, g) = (0.7, 1.3, 9.81);
    let m = one_joint(JointKind::Revolute, r, mass_);
    for (q, qd, qdd) in [
        (0.3, 1.0, -2.0),
        (-2.0, 0.0, 0.5),
        (std::f64::consts::PI, 3.0, 0.0),
    ] {
        let tau = rnea(&m, &[q], &[qd], &[qdd], [0.0, -g, 0.0])[0];
        let expected = mass_ * r * r * qdd + mass_ * g * r * q.cos();
        assert!((tau - expected).abs() < 1e-12, "{tau} vs {expected}");
    }
}

#[test]
fn slider_and_screw_have_their_closed_forms() {
    // A slider along z lifts its mass: τ = m (q̈ + g).
    let m = one_joint(JointKind::Prismatic, 0.4, 2.0);
    let tau = rnea(&m, &[0.3], &[5.0], &[1.5], G)[0];
    assert!((tau - 2.0 * (1.5 + 9.81)).abs() < 1e-12, "{tau}");
    // A screw of pitch p: the mass at radius r moves r q̇ around and p q̇ up, so
    // M = m (r² + p²) and the weight costs m g p; the Coriolis term is 0.
    let (p, r, mass_) = (0.05, 0.4, 2.0);
    let m = one_joint(JointKind::Helical { pitch: p }, r, mass_);
    let tau = rnea(&m, &[0.3], &[5.0], &[1.5], G)[0];
    let expected = mass_ * (r * r + p * p) * 1.5 + mass_ * 9.81 * p;
    assert!((tau - expected).abs() < 1e-12, "{tau} vs {expected}");
}

#[test]
fn a_joint_that_moves_no_mass_is_named_by_forward_dynamics() {
    let m = one_joint(JointKind::Revolute, 0.0, 1.0);
    let mut out = [0.0];
    let err = algo::forward_dynamics(&m, &[0.0], &[0.0], &[1.0], G, &mut out).unwrap_err();
    assert!(err.to_string().contains("joint 0 ('j')"), "{err}");
}

#[test]
fn bad_inputs_are_named() {
    let m = nut_arm();
    let mut out = [0.0; 4];
    let e = algo::inverse_dynamics(
        &m,
        &[0.0; 4],
        &[0.0, f64::NAN, 0.0, 0.0],
        &[0.0; 4],
        G,
        None,
        &mut out,
    );
    assert_eq!(
        e.unwrap_err().to_string(),
        "qd[1] = NaN: values must be finite"
    );
    let e = algo::inverse_dynamics(&m, &[0.0; 4], &[0.0; 3], &[0.0; 4], G, None, &mut out);
    assert_eq!(
        e.unwrap_err().to_string(),
        "qd has 3 values, the arm has 4 joints"
    );
    let e = algo::mass_matrix(&m, &[0.0; 4], &mut out);
    assert!(e.unwrap_err().to_string().contains("needs 16"));
}

#[test]
fn inertias_validate_and_combine() {
    let bad = Inertia {
        mass: 1.0,
        com: [0.0; 3],
        rotational: [[3.0, 0.0, 0.0], [0.0, 1.0, 0.0], [0.0, 0.0, 1.0]],
    };
    assert!(bad
        .validate("b")
        .unwrap_err()
        .to_string()
        .contains("none exceeds"));
    // Two point masses of 1 kg at ±x: one body of 2 kg at 0 with I_yy = I_zz = 2.
    let two = Inertia::point(1.0, [1.0, 0.0, 0.0]).combined(&Inertia::point(1.0, [-1.0, 0.0, 0.0]));
    assert_eq!(two.mass, 2.0);
    assert_eq!(two.com, [0.0; 3]);
    assert_eq!(
        two.rotational,
        [[0.0, 0.0, 0.0], [0.0, 2.0, 0.0], [0.0, 0.0, 2.0]]
    );
}
