//! `deepest_contact` against the full listing it shortens: at seeded random postures of
//! the nut arm among the benchmark's 20 obstacles and the under-shelf scene, self-collision
//! on, the contact it returns is the first of `contacts(.., margin = 0)` that the filter
//! takes: the same shape, the same other, the same distance, bit for bit.

use super::{contacts, deepest_contact, CollisionOptions, Contact};
use crate::algo::rng::SplitMix64;
use crate::build::{nut_arm, NutArmParams};
use crate::geometry::{nut_arm_geometry, NutArmRadii};
use crate::scene::parse_scene;

const SCENES: [&str; 2] = [
    include_str!("../../../../../scenes/bench20.toml"),
    include_str!("../../../../../scenes/under_shelf.toml"),
];

fn key(c: &Contact) -> String {
    format!("{} {:?} {:e}", c.shape, c.other, c.distance)
}

#[test]
fn deepest_contact_is_the_first_listed_contact() {
    let params = NutArmParams::default();
    let model = nut_arm(&params).unwrap();
    let geometry = nut_arm_geometry(&model, &params, &NutArmRadii::default()).unwrap();
    let options = CollisionOptions::default();
    let filters: [fn(&Contact) -> bool; 2] = [|_| true, |c| c.shape % 2 == 1];
    let mut rng = SplitMix64::new(7);
    let (mut touching, mut several) = (0, 0);
    for text in SCENES {
        let scene = parse_scene(text, &()).unwrap();
        for _ in 0..1500 {
            let q: Vec<f64> = model
                .joints()
                .iter()
                .map(|j| {
                    let [lo, hi] = j.sampling_range();
                    rng.uniform(lo, hi)
                })
                .collect();
            let listed = contacts(&model, &geometry, &scene, &q, options, 0.0).unwrap();
            touching += usize::from(!listed.is_empty());
            several += usize::from(listed.len() > 1);
            for accept in filters {
                let want = listed.iter().find(|c| accept(c)).map(key);
                let got = deepest_contact(&model, &geometry, &scene, &q, options, accept);
                assert_eq!(got.as_ref().map(key), want, "q = {q:?}");
            }
        }
    }
    // The postures exercise the pruning: many touch, and many touch in several pairs.
    assert!(
        touching > 300 && several > 100,
        "{touching} touching, {several} several"
    );
}
