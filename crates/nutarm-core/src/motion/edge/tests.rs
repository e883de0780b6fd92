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

/// The sphere path's walk (ball certificates, centre levers) against the general
/// path's (parry, full levers, carried bounds) on the same seeded sphere robots,
/// scenes and edges: the sphere walk proves free every edge the general one does, and
/// the verdicts agree on most (seen 218 of 240: the general path's cheap bounds,
/// below the exact distances, stop some walks at the floor early), and every part the
/// sphere walk calls free keeps a clearance on a grid of 0.5 mm of the motion bound,
/// by parry. The sphere path's yes-or-no answer (`clear`, by bisection) gives the
/// forward walk's verdict on nearly every edge (both certify the same floor at
/// different points), and every edge it calls free keeps a clearance on that grid;
/// a walk after it gives the same answer as before it.
#[test]
fn sphere_walks_agree_with_the_general_path_and_stay_free() {
    use crate::collision::{distance_unchecked, sphere_world};
    let mut rng = SplitMix64::new(21);
    let options = CollisionOptions::default();
    let (mut edges, mut agree, mut free, mut blocked) = (0, 0, 0, 0);
    let (mut only_general, mut bisected) = (0, 0);
    for _ in 0..6 {
        let (model, geometry, scene) = sphere_world(&mut rng);
        let fast = EdgeChecker::new(&model, &geometry, &scene, options, 0.002).unwrap();
        assert!(fast.spheres.is_some());
        let alone = EdgeChecker::new(&model, &geometry, &scene, options, 0.002).unwrap();
        let general = EdgeChecker::new(&model, &geometry, &scene, options, 0.002)
            .unwrap()
            .general()
            .unwrap();
        let clear = |q: &[f64]| distance_unchecked(&model, &geometry, &scene, q, options);
        let free_q = |rng: &mut SplitMix64| loop {
            let mut q = vec![0.0; model.dof()];
            random_configuration(&model, rng, &mut q);
            if clear(&q) > 0.002 {
                return q;
            }
        };
        for _ in 0..40 {
            let (a, far) = (free_q(&mut rng), free_q(&mut rng));
            let b = lerp(&a, &far, 0.3);
            let (s, _) = fast.walk(&a, &b, None);
            // The bisection drops, per edge, the tests it proved for all of it; the
            // walk after it (the last edge's, on the same buffers) asks everything
            // again, as a checker that never bisected.
            assert_eq!(s, alone.walk(&a, &b, None).0, "a walk after a bisection");
            let (g, _) = general.walk(&a, &b, None);
            edges += 1;
            agree += usize::from((s >= 1.0) == (g >= 1.0));
            only_general += usize::from(s < 1.0 && g >= 1.0);
            free += usize::from(s >= 1.0);
            blocked += usize::from(s < 1.0);
            let cleared = fast.clear(&a, &b, None).is_some();
            bisected += usize::from(cleared == (s >= 1.0));
            let s = if cleared { 1.0 } else { s };
            let n = (general.bound.sweep(&a, &b) * s / 5e-4).ceil() as usize;
            for k in 0..=n {
                let q = lerp(&a, &b, s * k as f64 / n.max(1) as f64);
                let d = clear(&q);
                assert!(d > 0.0, "the sphere walk passed {q:?} at clearance {d}");
            }
        }
    }
    assert!(free > 40 && blocked > 40, "{free} free, {blocked} blocked");
    assert_eq!(only_general, 0, "edges only the general path proves free");
    assert!(
        agree * 100 >= edges * 85,
        "{agree} of {edges} verdicts agree"
    );
    assert!(
        bisected * 100 >= edges * 95,
        "bisection: {bisected} of {edges} verdicts agree with the walk"
    );
}
