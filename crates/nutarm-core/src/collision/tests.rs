//! `deepest_contact` against the full listing it shortens: at seeded random postures of
//! the nut arm among the benchmark's 20 obstacles and the under-shelf scene, self-collision
//! on, the contact it returns is the first of `contacts(.., margin = 0)` that the filter
//! takes: the same shape, the same other, the same distance, bit for bit; and
//! `touching_in` (no depths) finds one exactly when it does. And the edge
//! walk's cheap clearance bound against the exact distance (parry's GJK, refined). And
//! the pair walk against every pair asked by brute force.

use super::{
    clearance_bounds, collides_unchecked, contacts, deepest_contact, distance_unchecked,
    touching_in, ClearancesOut, CollisionOptions, Contact, Other, Posed, Refresh, World,
};
use crate::algo::rng::{random_configuration, SplitMix64};
use crate::build::{nut_arm, NutArmParams};
use crate::build::{nut_arm_geometry, NutArmRadii};
use crate::geometry::adapter::Placed;
use crate::scene::parse_scene;

const SCENES: [&str; 2] = [
    include_str!("../../../../scenes/bench20.toml"),
    include_str!("../../../../scenes/under_shelf.toml"),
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
            let mut q = vec![0.0; model.dof()];
            random_configuration(&model, &mut rng, &mut q);
            let listed = contacts(&model, &geometry, &scene, &q, options, 0.0).unwrap();
            touching += usize::from(!listed.is_empty());
            several += usize::from(listed.len() > 1);
            for accept in filters {
                let want = listed.iter().find(|c| accept(c)).map(key);
                let got = deepest_contact(&model, &geometry, &scene, &q, options, accept);
                assert_eq!(got.as_ref().map(key), want, "q = {q:?}");
            }
            let world = World {
                model: &model,
                geometry: &geometry,
                scene: &scene,
                options,
            };
            let found = deepest_contact(&model, &geometry, &scene, &q, options, |_| true);
            let any = touching_in(&world, &q, &mut Posed::default());
            assert_eq!(any, found.is_some(), "q = {q:?}");
        }
    }
    // The postures exercise the pruning: many touch, and many touch in several pairs.
    assert!(
        touching > 300 && several > 100,
        "{touching} touching, {several} several"
    );
}

/// The least of the edge walk's per-pair clearances (none asked exactly).
fn least_clearance(
    model: &crate::model::Model,
    geometry: &crate::geometry::RobotGeometry,
    scene: &crate::scene::Scene,
    q: &[f64],
    options: CollisionOptions,
) -> f64 {
    let (mut to_scene, mut to_self) = (Vec::new(), Vec::new());
    let near = f64::NEG_INFINITY;
    let world = World {
        model,
        geometry,
        scene,
        options,
    };
    let out = ClearancesOut {
        to_scene: &mut to_scene,
        to_self: &mut to_self,
    };
    clearance_bounds(&world, q, near, Refresh::ALL, &mut Vec::new(), out);
    to_scene
        .iter()
        .chain(&to_self)
        .fold(f64::INFINITY, |m, &x| m.min(x))
}

#[test]
fn the_clearance_bound_never_exceeds_the_distance_and_is_mostly_tight() {
    let params = NutArmParams::default();
    let model = nut_arm(&params).unwrap();
    let geometry = nut_arm_geometry(&model, &params, &NutArmRadii::default()).unwrap();
    let options = CollisionOptions::default();
    let mut rng = SplitMix64::new(11);
    let (mut apart, mut tight, mut within_half) = (0, 0, 0);
    for text in SCENES {
        let scene = parse_scene(text, &()).unwrap();
        for _ in 0..1500 {
            let mut q = vec![0.0; model.dof()];
            random_configuration(&model, &mut rng, &mut q);
            let exact = distance_unchecked(&model, &geometry, &scene, &q, options);
            let bound = least_clearance(&model, &geometry, &scene, &q, options);
            // GJK's refined distance is good to ~1e-12 m here.
            assert!(bound <= exact + 1e-9, "q = {q:?}: {bound} > {exact}");
            if exact > 0.0 {
                apart += 1;
                tight += usize::from(bound >= exact - 1e-9);
                within_half += usize::from(bound >= exact / 2.0);
            }
        }
    }
    // Seen on these seeds: 952 of 1535 exact, 1466 within half; it must stay useful.
    assert!(apart > 500, "{apart} apart");
    assert!(2 * tight > apart, "{tight} of {apart} exact");
    assert!(
        10 * within_half > 9 * apart,
        "{within_half} of {apart} within half"
    );
}

#[test]
fn a_cylinder_over_a_box_gets_the_vertical_gap() {
    // The nut arm at home under the shelf, the scene alone (self pairs off): the
    // forearm's axis is 0.5 m high (radius 0.03 m), the nut body's top 0.33 m.
    let params = NutArmParams::default();
    let model = nut_arm(&params).unwrap();
    let geometry = nut_arm_geometry(&model, &params, &NutArmRadii::default()).unwrap();
    let scene = parse_scene(SCENES[1], &()).unwrap();
    let scene_only = CollisionOptions {
        self_collision: false,
        check_base: false,
    };
    let q = [0.0; 4];
    let bound = least_clearance(&model, &geometry, &scene, &q, scene_only);
    // forearm (r 0.03, from x 1.1 to 1.54) over nut_body (top 0.33, x 1.585..1.615):
    // the forearm's end face is the closest: √(0.045² + 0.14²) = 0.147 m (a corner
    // pair, which projections bound by the vertical gap 0.14 m), the plate 0.16 m.
    assert!((bound - 0.14).abs() < 1e-12, "{bound}");
    let exact = distance_unchecked(&model, &geometry, &scene, &q, scene_only);
    assert!((exact - 0.045f64.hypot(0.14)).abs() < 1e-9, "{exact}");
}

/// Every pair the rules test, placed, by brute force: each robot shape off the base
/// link (all with `check_base`) against every obstacle, then the enabled self pairs.
fn brute_pairs<'a>(
    geometry: &'a crate::geometry::RobotGeometry,
    scene: &'a crate::scene::Scene,
    frames: &[crate::lie::Se3],
    options: CollisionOptions,
) -> Vec<(usize, Other, Placed<'a>, Placed<'a>)> {
    let mut pairs = Vec::new();
    for (i, s) in geometry.shapes().iter().enumerate() {
        if s.link == 0 && !options.check_base {
            continue;
        }
        for k in 0..scene.obstacles().len() {
            let a = geometry.place(i, frames);
            pairs.push((i, Other::Obstacle(k), a, scene.placed(k)));
        }
    }
    if options.self_collision {
        for &[i, j] in geometry.self_pairs() {
            let (a, b) = (geometry.place(i, frames), geometry.place(j, frames));
            pairs.push((i, Other::Shape(j), a, b));
        }
    }
    pairs
}

#[test]
fn the_walk_answers_as_every_pair_asked_without_the_broad_phase() {
    // `collides`, `distance` and `contacts` against the same numbers over every
    // tested pair, no box, tree or capsule pruning: equal to the bit (the pruning only
    // skips pairs that cannot change the answer), at seeded postures in two scenes,
    // with self-collision on and off and the base shapes in and out.
    let params = NutArmParams::default();
    let model = nut_arm(&params).unwrap();
    let geometry = nut_arm_geometry(&model, &params, &NutArmRadii::default()).unwrap();
    let mut rng = SplitMix64::new(23);
    let margin = 0.05;
    let (mut hits, mut listed) = (0, 0);
    for text in SCENES {
        let scene = parse_scene(text, &()).unwrap();
        for (self_collision, check_base) in [(true, false), (false, false), (true, true)] {
            let options = CollisionOptions {
                self_collision,
                check_base,
            };
            for _ in 0..300 {
                let mut q = vec![0.0; model.dof()];
                random_configuration(&model, &mut rng, &mut q);
                let mut frames = Vec::new();
                crate::algo::fk::link_frames(&model, &q, &mut frames);
                let pairs = brute_pairs(&geometry, &scene, &frames, options);
                let hit = pairs.iter().any(|(_, _, a, b)| a.intersects(b));
                let least = pairs
                    .iter()
                    .fold(f64::INFINITY, |m, (_, _, a, b)| m.min(a.distance(b)));
                let mut want: Vec<String> = pairs
                    .iter()
                    .filter_map(|(i, other, a, b)| {
                        let w = a.witness(b);
                        (w.distance <= margin).then(|| {
                            format!("{i} {other:?} {:e} {:?} {:?}", w.distance, w.on_a, w.on_b)
                        })
                    })
                    .collect();
                let got = contacts(&model, &geometry, &scene, &q, options, margin).unwrap();
                let mut got: Vec<String> = got
                    .iter()
                    .map(|c| {
                        let (s, o, d) = (c.shape, c.other, c.distance);
                        format!("{s} {o:?} {d:e} {:?} {:?}", c.on_shape, c.on_other)
                    })
                    .collect();
                want.sort();
                got.sort();
                assert_eq!(got, want, "contacts at q = {q:?}");
                let d = distance_unchecked(&model, &geometry, &scene, &q, options);
                assert_eq!(d.to_bits(), least.to_bits(), "distance at q = {q:?}");
                let c = collides_unchecked(&model, &geometry, &scene, &q, options);
                assert_eq!(c, hit, "collides at q = {q:?}");
                hits += usize::from(hit);
                listed += want.len();
            }
        }
    }
    // The postures are not all free, nor all far from everything.
    assert!(
        hits > 300 && listed > 1000,
        "{hits} colliding, {listed} listed"
    );
}
