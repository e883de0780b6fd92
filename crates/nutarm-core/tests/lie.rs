//! SO(3) and SE(3) maps against independent computations: the matrix exponential by
//! its power series, exp∘log round trips including θ = π exactly and θ ≈ 1e-9, the
//! adjoint matrix against the twist action, and drift under long compositions.

#![allow(clippy::needless_range_loop)] // index loops compare arrays entry by entry

mod common;

use common::config;
use nutarm_core::lie::{adjoint, exp_so3, log_so3, norm, orthonormality_error, Se3, Twist};
use proptest::prelude::*;
use std::f64::consts::PI;

/// exp of the 4×4 matrix [ξ] by its power series Σ Aᵏ/k!, with scaling and squaring.
fn series_exp(xi: Twist) -> [[f64; 4]; 4] {
    let [wx, wy, wz] = xi.w;
    let [vx, vy, vz] = xi.v;
    let a = [
        [0.0, -wz, wy, vx],
        [wz, 0.0, -wx, vy],
        [-wy, wx, 0.0, vz],
        [0.0, 0.0, 0.0, 0.0],
    ];
    let mul = |x: &[[f64; 4]; 4], y: &[[f64; 4]; 4]| {
        let mut z = [[0.0; 4]; 4];
        for i in 0..4 {
            for j in 0..4 {
                z[i][j] = (0..4).map(|k| x[i][k] * y[k][j]).sum();
            }
        }
        z
    };
    let s = 8;
    let scale = 0.5f64.powi(s);
    let a: [[f64; 4]; 4] = std::array::from_fn(|i| std::array::from_fn(|j| a[i][j] * scale));
    let mut sum = [[0.0; 4]; 4];
    let mut term = [[0.0; 4]; 4];
    for i in 0..4 {
        sum[i][i] = 1.0;
        term[i][i] = 1.0;
    }
    for k in 1..25 {
        term = mul(&term, &a);
        term = std::array::from_fn(|i| std::array::from_fn(|j| term[i][j] / k as f64));
        sum = std::array::from_fn(|i| std::array::from_fn(|j| sum[i][j] + term[i][j]));
    }
    for _ in 0..s {
        sum = mul(&sum, &sum);
    }
    sum
}

fn max_diff(a: &[[f64; 4]; 4], b: &[[f64; 4]; 4]) -> f64 {
    a.iter()
        .flatten()
        .zip(b.iter().flatten())
        .map(|(x, y)| (x - y).abs())
        .fold(0.0, f64::max)
}

fn twist() -> impl Strategy<Value = Twist> {
    (
        prop::array::uniform3(-3.0..3.0f64),
        prop::array::uniform3(-2.0..2.0f64),
    )
        .prop_map(|(w, v)| Twist { w, v })
}

/// Twists with ‖ω‖ < 1.8·√3 ≈ 3.118 < π, where log is single-valued.
fn short_twist() -> impl Strategy<Value = Twist> {
    (
        prop::array::uniform3(-1.8..1.8f64),
        prop::array::uniform3(-2.0..2.0f64),
    )
        .prop_map(|(w, v)| Twist { w, v })
}

fn pose() -> impl Strategy<Value = Se3> {
    (
        prop::array::uniform3(-2.0..2.0f64),
        prop::array::uniform3(-PI..PI),
    )
        .prop_map(|(p, rpy)| Se3::from_rpy(p, rpy))
}

proptest! {
    #![proptest_config(config(10_000))]

    /// exp([ξ]) equals the power series of the matrix exponential to 1e-12.
    #[test]
    fn exp_matches_power_series(xi in twist()) {
        prop_assert!(max_diff(&Se3::exp(xi).to_matrix(), &series_exp(xi)) < 1e-12);
    }

    /// exp(log T) = T for any pose, to 1e-12.
    #[test]
    fn exp_log_round_trip(t in pose()) {
        let back = Se3::exp(t.log());
        prop_assert!(max_diff(&back.to_matrix(), &t.to_matrix()) < 1e-12);
    }

    /// log(exp ξ) = ξ while ‖ω‖ < π (where log is single-valued), to 1e-9.
    #[test]
    fn log_exp_round_trip(xi in short_twist()) {
        let back = Se3::exp(xi).log().to_array();
        let xi = xi.to_array();
        for k in 0..6 { prop_assert!((back[k] - xi[k]).abs() < 1e-9, "{back:?} vs {xi:?}"); }
    }

    /// The 6×6 adjoint matrix acts on twists as `act_twist` does, and the wrench
    /// action is its dual: (Ad⁻ᵀ F)·(Ad V) = F·V (power is frame-independent).
    #[test]
    fn adjoint_matrix_and_duality(t in pose(), xi in twist(), f in twist()) {
        let ad = adjoint(&t);
        let x = xi.to_array();
        let by_matrix: Vec<f64> = (0..6).map(|i| (0..6).map(|j| ad[i][j] * x[j]).sum()).collect();
        let by_action = t.act_twist(xi).to_array();
        for k in 0..6 { prop_assert!((by_matrix[k] - by_action[k]).abs() < 1e-12); }
        let w = nutarm_core::lie::Wrench { m: f.w, f: f.v };
        let moved = t.act_wrench(w);
        prop_assert!((t.act_twist(xi).power(moved) - xi.power(w)).abs() < 1e-10);
    }
}

/// Rotations by exactly π about axes along, between and off the coordinate axes.
#[test]
fn exp_log_at_exactly_pi() {
    let s = 0.5f64.sqrt();
    let axes = [
        [1.0, 0.0, 0.0],
        [0.0, 1.0, 0.0],
        [0.0, 0.0, 1.0],
        [s, s, 0.0],
        [0.0, -s, s],
        [0.6, 0.0, -0.8],
    ];
    for axis in axes {
        let t = Se3 {
            trans: [0.3, -0.2, 0.7],
            ..Se3::rotation_about(axis, PI)
        };
        let xi = t.log();
        assert!(
            (norm(xi.w) - PI).abs() < 1e-12,
            "θ = {} for axis {axis:?}",
            norm(xi.w)
        );
        let back = Se3::exp(xi);
        assert!(
            max_diff(&back.to_matrix(), &t.to_matrix()) < 1e-12,
            "axis {axis:?}"
        );
    }
}

/// Angles near zero, where the closed forms lose digits: log recovers θ ω̂ to full
/// relative precision and exp(log R) = R.
#[test]
fn exp_log_near_zero() {
    for &theta in &[1e-9, 3e-9, 1e-7, 1e-5, 9.9e-5, 1.01e-4, 1e-3] {
        let axis = [0.48, -0.6, 0.64];
        let w = [axis[0] * theta, axis[1] * theta, axis[2] * theta];
        let r = exp_so3(w);
        let back = log_so3(&r);
        for k in 0..3 {
            assert!(
                (back[k] - w[k]).abs() <= 1e-15 * theta.max(1e-9) * 10.0 + 1e-22,
                "θ = {theta}: {back:?} vs {w:?}"
            );
        }
        let t = Se3 {
            rot: r,
            trans: [1.0, 2.0, 3.0],
        };
        assert!(
            max_diff(&Se3::exp(t.log()).to_matrix(), &t.to_matrix()) < 1e-14,
            "θ = {theta}"
        );
    }
}

/// 10⁴ compositions of random rotations stay orthonormal to 1e-12 without renormalising.
#[test]
fn frames_stay_orthonormal_after_many_compositions() {
    let mut t = Se3::IDENTITY;
    let mut state: u64 = 12345;
    let mut next = || {
        state = state
            .wrapping_mul(6364136223846793005)
            .wrapping_add(1442695040888963407);
        (state >> 11) as f64 / (1u64 << 53) as f64 * 2.0 - 1.0
    };
    for _ in 0..10_000 {
        let step = Se3::from_rpy(
            [next(), next(), next()],
            [PI * next(), PI * next(), PI * next()],
        );
        t = t.compose(&step);
    }
    let err = orthonormality_error(&t.rot);
    assert!(err < 1e-12, "|RᵀR − I| = {err:e} after 10⁴ compositions");
}
