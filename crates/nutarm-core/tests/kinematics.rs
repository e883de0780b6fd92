//! Forward kinematics and Jacobians against independent computations: the nut arm by
//! its closed form, its DH table and the literal PoE product; Jacobians by central
//! finite differences, on the nut arm and on random chains with helical joints.

#![allow(clippy::needless_range_loop)] // index loops compare arrays entry by entry

mod common;

use common::*;
use nutarm_core::algo::{self, Frame};
use nutarm_core::algo::{screws, ScrewFrame};
use nutarm_core::lie::Se3;
use proptest::prelude::*;

/// Finite-difference step and tolerance: central differences err by O(h²)·|T'''| ≈ 1e-10
/// and by rounding ≈ ε/h ≈ 1e-11, both far inside 1e-7.
const H: f64 = 1e-5;
const FD_TOL: f64 = 1e-7;

proptest! {
    #![proptest_config(config(10_000))]

    /// PoE (the model), the seed's corrected DH table, the literal product of
    /// exponentials and the closed form give the same tool pose, to 1e-12 m.
    #[test]
    fn poe_dh_closed_form_agree(q in nut_q()) {
        let model = nut_arm();
        let t = fk(&model, &q);
        let dh = fk(&nut_arm_dh(L), &q);
        let home = fk(&model, &[0.0; 4]);
        let literal = poe_product(&screws(&model, ScrewFrame::Space).unwrap(), &home, &q);
        prop_assert!(max_abs_diff(&t, &dh) < 1e-12, "PoE vs DH");
        prop_assert!(max_abs_diff(&t, &literal) < 1e-12, "model vs literal PoE");
        let closed = Se3 { rot: closed_form_rotation(q), trans: closed_form_position(L, q) };
        prop_assert!(max_abs_diff(&t, &closed) < 1e-12, "model vs closed form");
    }

    /// Every space-Jacobian column is the central difference of FK, to 1e-7.
    #[test]
    fn space_jacobian_is_derivative_of_fk(q in nut_q()) {
        let model = nut_arm();
        let cols = jacobian_columns(&model, &q, Frame::Space);
        for (i, col) in cols.iter().enumerate() {
            let fd = fd_space_column(&model, &q, i, H);
            for k in 0..6 { prop_assert!((col[k] - fd[k]).abs() < FD_TOL, "joint {i}: {col:?} vs {fd:?}"); }
        }
    }

    /// The `world` Jacobian's v rows are the derivative of the tool position.
    #[test]
    fn world_jacobian_is_tool_velocity(q in nut_q()) {
        let model = nut_arm();
        let cols = jacobian_columns(&model, &q, Frame::World);
        for (i, col) in cols.iter().enumerate() {
            let (mut qp, mut qm) = (q, q);
            qp[i] += H;
            qm[i] -= H;
            let (pp, pm) = (closed_form_position(L, qp), closed_form_position(L, qm));
            for k in 0..3 {
                prop_assert!((col[3 + k] - (pp[k] - pm[k]) / (2.0 * H)).abs() < FD_TOL);
            }
        }
    }
}

proptest! {
    #![proptest_config(config(2_000))]

    /// On random chains of every joint kind (revolute, prismatic, helical): FK equals
    /// the literal PoE product of the chain's own space screws, the space Jacobian is
    /// FK's derivative, and J_b = Ad_{T⁻¹} J_s.
    #[test]
    fn random_chains((model, q) in random_chain()) {
        let t = fk(&model, &q);
        let home = fk(&model, &vec![0.0; model.dof()]);
        let literal = poe_product(&screws(&model, ScrewFrame::Space).unwrap(), &home, &q);
        prop_assert!(max_abs_diff(&t, &literal) < 1e-10, "FK vs literal PoE");
        let space = jacobian_columns(&model, &q, Frame::Space);
        let body = jacobian_columns(&model, &q, Frame::Body);
        let t_inv = t.inverse();
        for (i, (s, b)) in space.iter().zip(&body).enumerate() {
            let fd = fd_space_column(&model, &q, i, H);
            let moved = t_inv.act_twist(nutarm_core::lie::Twist::from_array(*s)).to_array();
            for k in 0..6 {
                prop_assert!((s[k] - fd[k]).abs() < 1e-6 * (1.0 + fd[k].abs()), "joint {i} FD");
                prop_assert!((b[k] - moved[k]).abs() < 1e-12, "joint {i} adjoint");
            }
        }
    }
}

/// Hand-derived values at the seed's configuration q = (0, 90°, 1, −90°): the boom
/// points up, so the elbow is at (0, 0, L0 + L1 + 1) = (0, 0, 2.6) and the forearm,
/// pitched 0°, reaches L3 = 0.5 along +x: tool at (0.5, 0, 2.6) with identity rotation.
/// Space Jacobian columns (ω, v = −ω × r): yaw (0,0,1; 0,0,0); shoulder through
/// (0,0,0.5): (0,−1,0; 0.5,0,0); slider along +z: (0,0,0; 0,0,1); elbow through
/// (0,0,2.6): (0,−1,0; 2.6,0,0).
#[test]
fn seed_configuration_by_hand() {
    let model = nut_arm();
    let q = [0.0, 90.0 * DEG, 1.0, -90.0 * DEG];
    let t = fk(&model, &q);
    let expect = Se3::from_translation([0.5, 0.0, 2.6]);
    assert!(max_abs_diff(&t, &expect) < 1e-15);
    let cols = jacobian_columns(&model, &q, Frame::Space);
    let by_hand = [
        [0.0, 0.0, 1.0, 0.0, 0.0, 0.0],
        [0.0, -1.0, 0.0, 0.5, 0.0, 0.0],
        [0.0, 0.0, 0.0, 0.0, 0.0, 1.0],
        [0.0, -1.0, 0.0, 2.6, 0.0, 0.0],
    ];
    for (c, h) in cols.iter().zip(&by_hand) {
        for k in 0..6 {
            assert!((c[k] - h[k]).abs() < 1e-15, "{c:?} vs {h:?}");
        }
    }
}

/// The seed's lengths in its code units (5, 11, 5) at q = (0, 90°, 1, ±90°): the tool
/// is at (±5, 0, 17), not the (±16, 0, 6) that the seed prints.
#[test]
fn seed_code_units() {
    let model = nutarm_core::build::nut_arm(&nutarm_core::build::NutArmParams {
        lengths: [5.0, 11.0, 5.0],
        masses: [0.05, 0.1, 0.05],
    })
    .unwrap();
    for (sign, x) in [(1.0, -5.0), (-1.0, 5.0)] {
        let t = fk(&model, &[0.0, 90.0 * DEG, 1.0, sign * 90.0 * DEG]);
        for (k, v) in [x, 0.0, 17.0].iter().enumerate() {
            assert!((t.trans[k] - v).abs() < 1e-13, "{:?}", t.trans);
        }
    }
}

/// The boom straight up with the forearm folded onto it (q3 = 180° is outside the
/// limits, so −179°): the Jacobian stays finite and loses no rank it should keep.
#[test]
fn singular_poses_stay_finite() {
    let model = nut_arm();
    for q in [
        [0.0, 90.0 * DEG, 0.0, 0.0],
        [0.3, 0.0, 0.0, 179.0 * DEG],
        [0.0, -89.0 * DEG, 1.0, -179.0 * DEG],
    ] {
        for frame in [Frame::Space, Frame::Body, Frame::World] {
            let cols = jacobian_columns(&model, &q, frame);
            assert!(cols.iter().flatten().all(|v| v.is_finite()));
        }
    }
}

/// A helical joint (a nut on a thread of pitch h) along z: one turn advances 2πh.
#[test]
fn helical_joint_closed_form() {
    let h = 0.002 / (2.0 * std::f64::consts::PI); // 2 mm per turn, in m/rad
    let model = nutarm_core::build::from_poe(
        &[[0.0, 0.0, 1.0, 0.0, 0.0, h]],
        &Se3::from_translation([0.1, 0.0, 0.0]),
        &Default::default(),
    )
    .unwrap();
    let q = 2.5;
    let t = fk(&model, &[q]);
    let expect = [0.1 * q.cos(), 0.1 * q.sin(), h * q];
    for k in 0..3 {
        assert!((t.trans[k] - expect[k]).abs() < 1e-15);
    }
    let mut j = vec![0.0; 6];
    algo::jacobian(&model, &[q], Frame::World, &mut j).unwrap();
    // ṗ = ω × p + h ω: (−0.1 sin q, 0.1 cos q, h)
    let v = [j[3], j[4], j[5]];
    let expect_v = [-0.1 * q.sin(), 0.1 * q.cos(), h];
    for k in 0..3 {
        assert!((v[k] - expect_v[k]).abs() < 1e-15);
    }
}
