//! Statics against physical identities: gravity torques are the gradient of the
//! potential energy, τ = Jᵀ F satisfies virtual work in every frame, and one physical
//! wrench gives the same torques whichever frame expresses it.

#![allow(clippy::needless_range_loop)] // index loops compare arrays entry by entry

mod common;

use common::*;
use nutarm_core::algo::{self, Frame};
use nutarm_core::lie::{cross, Wrench};
use nutarm_core::Model;
use proptest::prelude::*;

const G: [f64; 3] = [0.0, 0.0, -9.81];

fn gravity(model: &Model, q: &[f64], g: [f64; 3]) -> Vec<f64> {
    let mut tau = vec![0.0; model.dof()];
    algo::gravity_torques(model, q, g, &mut tau).unwrap();
    tau
}

fn torques(model: &Model, q: &[f64], w: [f64; 6], frame: Frame) -> Vec<f64> {
    let mut tau = vec![0.0; model.dof()];
    algo::joint_torques(model, q, w, frame, &mut tau).unwrap();
    tau
}

/// ∂V/∂qᵢ by central differences of the potential energy.
fn potential_gradient(model: &Model, q: &[f64], g: [f64; 3]) -> Vec<f64> {
    let h = 1e-6;
    (0..q.len())
        .map(|i| {
            let (mut qp, mut qm) = (q.to_vec(), q.to_vec());
            qp[i] += h;
            qm[i] -= h;
            let v = |q: &[f64]| algo::potential_energy(model, q, g).unwrap();
            (v(&qp) - v(&qm)) / (2.0 * h)
        })
        .collect()
}

fn wrench() -> impl Strategy<Value = [f64; 6]> {
    prop::array::uniform6(-10.0..10.0f64)
}

proptest! {
    #![proptest_config(config(10_000))]

    /// τ_gravity = ∂V/∂q with V = −Σ m g·p, to 1e-7 (N·m or N).
    #[test]
    fn gravity_is_potential_gradient(q in nut_q()) {
        let model = nut_arm();
        let (tau, grad) = (gravity(&model, &q, G), potential_gradient(&model, &q, G));
        for i in 0..4 { prop_assert!((tau[i] - grad[i]).abs() < 1e-7, "{tau:?} vs {grad:?}"); }
    }

    /// Virtual work: τ·q̇ = F·(J q̇), the power the motors deliver equals the power
    /// the tool delivers, in each frame.
    #[test]
    fn virtual_work(q in nut_q(), w in wrench(), qdot in prop::array::uniform4(-1.0..1.0f64)) {
        let model = nut_arm();
        for frame in [Frame::Space, Frame::Body, Frame::World] {
            let tau = torques(&model, &q, w, frame);
            let cols = jacobian_columns(&model, &q, frame);
            let twist: Vec<f64> = (0..6).map(|k| (0..4).map(|i| cols[i][k] * qdot[i]).sum()).collect();
            let motor: f64 = tau.iter().zip(&qdot).map(|(t, v)| t * v).sum();
            let tool: f64 = twist.iter().zip(&w).map(|(t, f)| t * f).sum();
            prop_assert!((motor - tool).abs() < 1e-10 * (1.0 + tool.abs()));
        }
    }

    /// A force f with moment m_w about the tool origin, written three ways:
    /// world (m_w, f); space (m_w + p × f, f); body (Rᵀ m_w, Rᵀ f). Same torques.
    #[test]
    fn one_wrench_in_three_frames(q in nut_q(), w in wrench()) {
        let model = nut_arm();
        let t = fk(&model, &q);
        let (m_w, f) = ([w[0], w[1], w[2]], [w[3], w[4], w[5]]);
        let m_s = { let pf = cross(t.trans, f); [m_w[0] + pf[0], m_w[1] + pf[1], m_w[2] + pf[2]] };
        let t_inv_rot = nutarm_core::lie::Se3::from_rotation(t.inverse().rot);
        let body = Wrench { m: t_inv_rot.act_vector(m_w), f: t_inv_rot.act_vector(f) };
        let world = torques(&model, &q, w, Frame::World);
        let space = torques(&model, &q, [m_s[0], m_s[1], m_s[2], f[0], f[1], f[2]], Frame::Space);
        let body = torques(&model, &q, [body.m[0], body.m[1], body.m[2], body.f[0], body.f[1], body.f[2]], Frame::Body);
        for i in 0..4 {
            prop_assert!((world[i] - space[i]).abs() < 1e-10 && (world[i] - body[i]).abs() < 1e-10);
        }
    }
}

proptest! {
    #![proptest_config(config(2_000))]

    /// On random chains with masses on every link, gravity along a random direction.
    #[test]
    fn random_chain_gravity((model, q) in random_chain(), g in prop::array::uniform3(-10.0..10.0f64)) {
        let (tau, grad) = (gravity(&model, &q, g), potential_gradient(&model, &q, g));
        for i in 0..q.len() { prop_assert!((tau[i] - grad[i]).abs() < 1e-6 * (1.0 + grad[i].abs())); }
    }
}

/// The seed's statics case q = (0, 45°, 1, −45°), by hand. With c = cos 45°, the
/// elbow is (2.1c, 0, 0.5 + 2.1c) and the tool 0.5 further along +x.
/// - base yaw: every force is vertical and meets the z axis' plane: τ0 = 0;
/// - shoulder (about −y through (0,0,0.5), positive raises): the weights' moment arms
///   are their x: τ1 = g (0.10·2.1c + 0.05·(2.1c + 0.5));
/// - slider: holds the weights' component along the boom: τ2 = g (0.10 + 0.05) sin 45°;
/// - elbow: the tool mass 0.5 m out horizontally: τ3 = g · 0.05 · 0.5.
///
/// The shoulder mass sits on both rotation axes and contributes nothing.
#[test]
fn seed_statics_by_hand() {
    let model = nut_arm();
    let q = [0.0, 45.0 * DEG, 1.0, -45.0 * DEG];
    let (g, c) = (9.81, 45f64.to_radians().cos());
    let expect = [
        0.0,
        g * (0.10 * 2.1 * c + 0.05 * (2.1 * c + 0.5)),
        g * 0.15 * c,
        g * 0.05 * 0.5,
    ];
    let tau = gravity(&model, &q, G);
    for i in 0..4 {
        assert!((tau[i] - expect[i]).abs() < 1e-14, "{tau:?} vs {expect:?}");
    }
    // Pressing the nut: the tool pushes 10 N down (−z) at its tip, world frame.
    // Shoulder: −10 N at x = 2.1c + 0.5 lowers the boom: τ1 = −10 (2.1c + 0.5);
    // slider: −10 sin 45°; elbow: −10 · 0.5.
    let tau = torques(&model, &q, [0.0, 0.0, 0.0, 0.0, 0.0, -10.0], Frame::World);
    let expect = [0.0, -10.0 * (2.1 * c + 0.5), -10.0 * c, -5.0];
    for i in 0..4 {
        assert!((tau[i] - expect[i]).abs() < 1e-13, "{tau:?} vs {expect:?}");
    }
}
