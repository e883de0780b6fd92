//! Independent references shared by the property tests: the nut arm's closed form,
//! its DH table, the literal Lynch & Park product, and finite differences.
#![allow(dead_code)] // each test binary uses a different subset

use nutarm_core::build::{self, DhConvention, DhJoint, DhRow, JointOptions, NutArmParams};
use nutarm_core::lie::{Se3, Twist};
use nutarm_core::{algo, Model};
use proptest::prelude::*;

pub const L: [f64; 3] = [0.5, 1.1, 0.5];
pub const DEG: f64 = std::f64::consts::PI / 180.0;
/// Gravity, m/s², down −z.
pub const G: [f64; 3] = [0.0, 0.0, -9.81];

pub fn nut_arm() -> Model {
    build::nut_arm(&NutArmParams::default()).unwrap()
}

/// Seeded proptest config with `cases` cases.
pub fn config(cases: u32) -> ProptestConfig {
    ProptestConfig {
        cases,
        failure_persistence: None,
        rng_seed: proptest::test_runner::RngSeed::Fixed(20261215),
        ..ProptestConfig::default()
    }
}

/// q uniformly within the nut arm's limits.
pub fn nut_q() -> impl Strategy<Value = [f64; 4]> {
    (
        -180.0 * DEG..=180.0 * DEG,
        -89.0 * DEG..=90.0 * DEG,
        0.0..=1.0f64,
        -179.0 * DEG..=179.0 * DEG,
    )
        .prop_map(|(a, b, c, d)| [a, b, c, d])
}

/// Unit direction (cos a cos b, sin a cos b, sin b).
fn u(a: f64, b: f64) -> [f64; 3] {
    [a.cos() * b.cos(), a.sin() * b.cos(), b.sin()]
}

/// The tool position by trigonometry: shoulder + (L1 + q2) along the boom + L3 along
/// the forearm, whose pitch is q1 + q3.
pub fn closed_form_position(l: [f64; 3], q: [f64; 4]) -> [f64; 3] {
    let (b, f) = (u(q[0], q[1]), u(q[0], q[1] + q[3]));
    let r = l[1] + q[2];
    [
        r * b[0] + l[2] * f[0],
        r * b[1] + l[2] * f[1],
        l[0] + r * b[2] + l[2] * f[2],
    ]
}

/// The tool rotation by inspection: yaw about z, then pitch q1 + q3 about −y.
pub fn closed_form_rotation(q: [f64; 4]) -> [[f64; 3]; 3] {
    let (sy, cy) = q[0].sin_cos();
    let (sp, cp) = (q[1] + q[3]).sin_cos();
    // Rz(q0) · R_{−y}(φ), R_{−y}(φ) = [[cφ, 0, −sφ], [0, 1, 0], [sφ, 0, cφ]]
    [
        [cy * cp, -sy, -cy * sp],
        [sy * cp, cy, -sy * sp],
        [sp, 0.0, cp],
    ]
}

/// The seed's Fig. 4 table (Craig convention) with θ1's +90° offset restored.
pub fn nut_arm_dh(l: [f64; 3]) -> Model {
    let row = |alpha: f64, a: f64, d: f64, theta: f64| DhRow {
        a,
        alpha: alpha * DEG,
        d,
        theta: theta * DEG,
    };
    let rows = [
        row(0.0, 0.0, l[0], 0.0),
        row(90.0, 0.0, 0.0, 90.0),
        row(90.0, 0.0, l[1], 0.0),
        row(-90.0, 0.0, 0.0, -90.0),
        row(-90.0, l[2], 0.0, 0.0),
    ];
    let types = [
        DhJoint::Revolute,
        DhJoint::Revolute,
        DhJoint::Prismatic,
        DhJoint::Revolute,
        DhJoint::Fixed,
    ];
    build::from_dh(
        &rows,
        DhConvention::Modified,
        &types,
        &Se3::IDENTITY,
        &JointOptions::default(),
    )
    .unwrap()
}

/// T = e^[S₀]q₀ ⋯ e^[Sₙ]qₙ M, literally, from the space screws (Lynch & Park eq. 4.14).
pub fn poe_product(screws: &[[f64; 6]], home: &Se3, q: &[f64]) -> Se3 {
    let mut t = Se3::IDENTITY;
    for (s, &qi) in screws.iter().zip(q) {
        let xi = Twist::from_array(std::array::from_fn(|k| s[k] * qi));
        t = t.compose(&Se3::exp(xi));
    }
    t.compose(home)
}

pub fn max_abs_diff(a: &Se3, b: &Se3) -> f64 {
    let (ma, mb) = (a.to_matrix(), b.to_matrix());
    ma.iter()
        .flatten()
        .zip(mb.iter().flatten())
        .map(|(x, y)| (x - y).abs())
        .fold(0.0, f64::max)
}

pub fn fk(model: &Model, q: &[f64]) -> Se3 {
    algo::fk(model, q).unwrap()
}

/// Column i of the space Jacobian by central differences: log(T(q + h eᵢ) T(q − h eᵢ)⁻¹) / 2h.
pub fn fd_space_column(model: &Model, q: &[f64], i: usize, h: f64) -> [f64; 6] {
    let (mut qp, mut qm) = (q.to_vec(), q.to_vec());
    qp[i] += h;
    qm[i] -= h;
    let d = fk(model, &qp)
        .compose(&fk(model, &qm).inverse())
        .log()
        .to_array();
    std::array::from_fn(|k| d[k] / (2.0 * h))
}

/// The 6×n Jacobian as columns.
pub fn jacobian_columns(model: &Model, q: &[f64], frame: algo::Frame) -> Vec<[f64; 6]> {
    let n = model.dof();
    let mut j = vec![0.0; 6 * n];
    algo::jacobian(model, q, frame, &mut j).unwrap();
    (0..n)
        .map(|c| std::array::from_fn(|r| j[r * n + c]))
        .collect()
}

/// Random chains: 1–7 joints of any kind with random placements, axes and masses.
pub fn random_chain() -> impl Strategy<Value = (Model, Vec<f64>)> {
    let joint = (
        0..3usize,
        prop::array::uniform3(-1.0..1.0f64),
        prop::array::uniform3(-3.2..3.2f64),
        prop::array::uniform3(-1.0..1.0f64),
        -0.2..0.2f64,
        -3.0..3.0f64,
        0.0..2.0f64,
    );
    prop::collection::vec(joint, 1..=7).prop_filter_map("axis too short", |spec| {
        use nutarm_core::{Joint, JointKind, PointMass};
        let mut joints = Vec::new();
        let mut masses = Vec::new();
        let mut q = Vec::new();
        for (i, (kind, xyz, rpy, axis, pitch, qi, mass)) in spec.into_iter().enumerate() {
            if axis.iter().map(|a| a * a).sum::<f64>() < 0.01 {
                return None;
            }
            let kind = match kind {
                0 => JointKind::Revolute,
                1 => JointKind::Prismatic,
                _ => JointKind::Helical { pitch },
            };
            joints.push(Joint {
                name: format!("j{i}"),
                kind,
                placement: Se3::from_rpy(xyz, rpy),
                axis,
                limits: [f64::NEG_INFINITY, f64::INFINITY],
            });
            masses.push(PointMass {
                link: i + 1,
                mass,
                com: [xyz[2], xyz[0], xyz[1]],
            });
            q.push(qi);
        }
        let tool = Se3::from_rpy([0.1, 0.2, 0.3], [0.3, -0.2, 0.1]);
        let model = Model::new(joints, tool, masses).ok()?;
        Some((model, q))
    })
}

/// Inverse dynamics (RNEA) without a tool wrench.
pub fn rnea(m: &Model, q: &[f64], qd: &[f64], qdd: &[f64], g: [f64; 3]) -> Vec<f64> {
    let mut out = vec![0.0; m.dof()];
    algo::inverse_dynamics(m, q, qd, qdd, g, None, &mut out).unwrap();
    out
}
