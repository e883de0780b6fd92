//! The bounds an edge walk leaves where it stops, which the tree carries into the next
//! walk from that node: per pair, never above the exact distance there (parry's, from
//! `contacts`); and walks that start from carried bounds stay free when re-checked on a
//! fine grid.

use super::{Clearances, EdgeChecker};
use crate::algo::rng::{random_configuration, SplitMix64};
use crate::build::{nut_arm, NutArmParams};
use crate::build::{nut_arm_geometry, NutArmRadii};
use crate::collision::{collides, contacts, CollisionOptions, Other};
use crate::motion::lerp;
use crate::scene::parse_scene;

const SCENES: [&str; 2] = [
    include_str!("../../../../../scenes/under_shelf.toml"),
    include_str!("../../../../../scenes/bench20.toml"),
];

#[test]
fn carried_bounds_are_lower_bounds_and_walks_from_them_stay_free() {
    let params = NutArmParams::default();
    let model = nut_arm(&params).unwrap();
    let geometry = nut_arm_geometry(&model, &params, &NutArmRadii::default()).unwrap();
    let options = CollisionOptions::default();
    let pairs = geometry.self_pairs();
    let mut rng = SplitMix64::new(3);
    let (mut carried, mut partial) = (0, 0);
    for text in SCENES {
        let scene = parse_scene(text, &()).unwrap();
        let check = EdgeChecker::new(&model, &geometry, &scene, options, 0.002).unwrap();
        let free = |rng: &mut SplitMix64| loop {
            let mut q = vec![0.0; model.dof()];
            random_configuration(&model, rng, &mut q);
            if !collides(&model, &geometry, &scene, &q, options).unwrap() {
                return q;
            }
        };
        let mut from = free(&mut rng);
        let mut known: Option<Clearances> = None;
        for _ in 0..150 {
            // Edges as the tree takes them: part of the way to a free sample.
            let far = free(&mut rng);
            let to = lerp(&from, &far, 0.4);
            let (s, bounds) = check.walk(&from, &to, known.as_ref());
            carried += usize::from(known.is_some());
            partial += usize::from(s < 1.0);
            // The walk's free part re-checked every 0.2 mm of the motion bound.
            let n = (check.bound.sweep(&from, &to) * s / 2e-4).ceil() as usize;
            for k in 0..=n {
                let q = lerp(&from, &to, s * k as f64 / n.max(1) as f64);
                assert!(!collides(&model, &geometry, &scene, &q, options).unwrap());
            }
            if s == 0.0 {
                from = free(&mut rng);
                known = None;
                continue;
            }
            let stop = lerp(&from, &to, s);
            let exact = contacts(&model, &geometry, &scene, &stop, options, 1e3).unwrap();
            let least = |keep: &dyn Fn(usize, &Other) -> bool| {
                exact
                    .iter()
                    .filter(|c| keep(c.shape, &c.other))
                    .fold(f64::INFINITY, |m, c| m.min(c.distance))
            };
            for (i, &b) in bounds.to_scene.iter().enumerate() {
                let d = least(&|k, o| k == i && matches!(o, Other::Obstacle(_)));
                assert!(b <= d + 1e-9, "shape {i} at {stop:?}: bound {b} > {d}");
            }
            for (p, (&b, &[i, j])) in bounds.to_self.iter().zip(pairs).enumerate() {
                let d = least(&|k, o| {
                    (k == i && *o == Other::Shape(j)) || (k == j && *o == Other::Shape(i))
                });
                assert!(b <= d + 1e-9, "pair {p} at {stop:?}: bound {b} > {d}");
            }
            from = stop;
            known = Some(bounds);
        }
    }
    // Most walks start from carried bounds, and some stop short at an obstacle.
    assert!(
        carried > 200 && partial > 10,
        "{carried} carried, {partial} partial"
    );
}
