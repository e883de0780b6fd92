//! Shared by the IK test binaries: the nut arm and its closed-form geometry, distances,
//! the front-plane pitch, seeded proptest settings and configurations within limits.
#![allow(dead_code)] // each test binary uses a different subset

use nutarm_core::algo::ik::rrpr::RrprGeometry;
use nutarm_core::build::{nut_arm, NutArmParams};
use nutarm_core::lie::{log_so3, norm, Se3};
use nutarm_core::Model;
use proptest::prelude::*;
use proptest::test_runner::RngSeed;

pub const TOL: f64 = 1e-9;

pub fn arm() -> (Model, RrprGeometry) {
    let model = nut_arm(&NutArmParams::default()).unwrap();
    let g = RrprGeometry::from_model(&model).unwrap();
    (model, g)
}

pub fn dist(a: [f64; 3], b: [f64; 3]) -> f64 {
    norm([a[0] - b[0], a[1] - b[1], a[2] - b[2]])
}

pub fn rot_angle(a: &Se3, b: &Se3) -> f64 {
    let r: [[f64; 3]; 3] = std::array::from_fn(|i| {
        std::array::from_fn(|j| (0..3).map(|k| a.rot[k][i] * b.rot[k][j]).sum())
    });
    norm(log_so3(&r))
}

/// The tool axis' elevation seen in the vertical plane through the tool point (the
/// closed form's front-plane pitch φ), from the pose alone.
pub fn front_pitch(t: &Se3) -> f64 {
    let yaw = t.trans[1].atan2(t.trans[0]);
    let x = [t.rot[0][0], t.rot[1][0], t.rot[2][0]];
    x[2].atan2(x[0] * yaw.cos() + x[1] * yaw.sin())
}

/// `cases` cases from a fixed seed, so that every run tests the same targets.
pub fn seeded(cases: u32) -> ProptestConfig {
    ProptestConfig {
        cases,
        rng_seed: RngSeed::Fixed(20_251_215),
        failure_persistence: None,
        ..ProptestConfig::default()
    }
}

pub fn q_in_limits() -> impl Strategy<Value = [f64; 4]> {
    let l = nutarm_core::build::nut_arm::limits();
    (
        l[0][0]..=l[0][1],
        l[1][0]..=l[1][1],
        l[2][0]..=l[2][1],
        l[3][0]..=l[3][1],
    )
        .prop_map(|(a, b, c, d)| [a, b, c, d])
}

pub fn within(model: &Model, q: &[f64]) -> bool {
    model.limit_violation(q).is_none()
}
