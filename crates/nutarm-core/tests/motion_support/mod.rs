//! Shared by the planner's test binaries: the shipped scenes, the nut arm with its
//! geometry, seeded configurations, and an independent re-check of a path on a fine grid.
#![allow(dead_code)] // each test binary uses a different subset

use nutarm_core::build::NutArmParams;
use nutarm_core::build::{nut_arm_geometry, NutArmRadii};
use nutarm_core::collision::{collides, CollisionOptions};
use nutarm_core::geometry::RobotGeometry;
use nutarm_core::motion::MotionBound;
use nutarm_core::scene::{parse_scene, MeshSource, Scene};
use nutarm_core::Model;

use super::common::nut_arm;

pub struct Folder(pub &'static str);

impl MeshSource for Folder {
    fn bytes(&self, file: &str) -> Result<Vec<u8>, String> {
        std::fs::read(format!("{}/{file}", self.0)).map_err(|e| e.to_string())
    }
}

pub const SCENES: &str = concat!(env!("CARGO_MANIFEST_DIR"), "/../../scenes");

pub fn shipped(name: &str) -> Scene {
    let text = std::fs::read_to_string(format!("{SCENES}/{name}.toml")).unwrap();
    parse_scene(&text, &Folder(SCENES)).unwrap()
}

pub fn arm() -> (Model, RobotGeometry) {
    let m = nut_arm();
    let g = nut_arm_geometry(&m, &NutArmParams::default(), &NutArmRadii::default()).unwrap();
    (m, g)
}

/// A seeded stream of uniform configurations within the limits (an LCG: independent of
/// the planner's generator).
pub struct Samples(pub u64);

impl Samples {
    pub fn q(&mut self, model: &Model) -> Vec<f64> {
        model
            .joints()
            .iter()
            .map(|j| {
                self.0 = self
                    .0
                    .wrapping_mul(6364136223846793005)
                    .wrapping_add(1442695040888963407);
                let u = (self.0 >> 11) as f64 / (1u64 << 53) as f64;
                j.limits[0] + u * (j.limits[1] - j.limits[0])
            })
            .collect()
    }

    pub fn free(&mut self, m: &Model, g: &RobotGeometry, s: &Scene) -> Vec<f64> {
        loop {
            let q = self.q(m);
            if !collides(m, g, s, &q, CollisionOptions::default()).unwrap() {
                return q;
            }
        }
    }
}

pub fn lerp(a: &[f64], b: &[f64], t: f64) -> Vec<f64> {
    a.iter().zip(b).map(|(x, y)| x + t * (y - x)).collect()
}

/// Every edge sampled on a fixed grid whose steps move no point more than `spacing`
/// (independent of the planner's conservative advancement), with `collides` and limits.
pub fn recheck(m: &Model, g: &RobotGeometry, s: &Scene, path: &[Vec<f64>], spacing: f64) -> usize {
    let bound = MotionBound::new(m, g).unwrap();
    let o = CollisionOptions::default();
    let mut checked = 0;
    for w in path.windows(2) {
        let n = ((bound.sweep(&w[0], &w[1]) / spacing).ceil() as usize).max(1);
        for k in 0..=n {
            let q = lerp(&w[0], &w[1], k as f64 / n as f64);
            assert!(m.within_limits(&q), "{q:?} outside the limits");
            assert!(!collides(m, g, s, &q, o).unwrap(), "{q:?} collides");
            checked += 1;
        }
    }
    checked
}
