//! The cover path against the general path (parry only) on seeded robots of convex
//! hulls (point clouds on the nut arm's links) among seeded primitives: the same
//! collision verdict at every sampled posture; every part of an edge the cover path
//! calls free (its walk, its bisection) keeps a clearance on a grid of 0.5 mm of the
//! motion bound, by parry; and it frees most edges the general path frees.

use super::super::EdgeChecker;
use crate::algo::rng::{random_configuration, SplitMix64};
use crate::collision::{collides_unchecked, distance_unchecked, sphere_world, CollisionOptions};
use crate::geometry::{LinkShape, RobotGeometry, Shape};
use crate::lie::Se3;
use crate::motion::lerp;

/// The sphere world's arm and scene, its spheres replaced by seeded hulls.
fn hull_world(rng: &mut SplitMix64) -> (crate::Model, RobotGeometry, crate::scene::Scene) {
    let (model, _, scene) = sphere_world(rng);
    let shapes = (0..8)
        .map(|k| {
            let (len, wide) = (rng.uniform(0.05, 0.3), rng.uniform(0.02, 0.08));
            let points = (0..40)
                .map(|_| {
                    [
                        rng.uniform(-len, len),
                        rng.uniform(-wide, wide),
                        rng.uniform(-wide, wide),
                    ]
                })
                .collect();
            LinkShape {
                name: format!("h{k}"),
                link: 1 + k % model.dof(),
                placement: Se3::from_rpy(
                    [rng.uniform(-0.2, 0.5), 0.0, rng.uniform(-0.1, 0.1)],
                    [rng.uniform(-1.0, 1.0), rng.uniform(-1.0, 1.0), 0.0],
                ),
                shape: Shape::ConvexHull { points },
            }
        })
        .collect();
    let names = (0..=model.dof()).map(|i| format!("link{i}")).collect();
    let geometry = RobotGeometry::new(&model, names, shapes).unwrap();
    (model, geometry, scene)
}

#[test]
fn cover_walks_stay_free_and_agree_with_parry() {
    let mut rng = SplitMix64::new(5);
    let options = CollisionOptions::default();
    let (mut edges, mut free, mut blocked, mut general_free, mut both) = (0, 0, 0, 0, 0);
    let mut postures = 0;
    for _ in 0..4 {
        let (model, geometry, scene) = hull_world(&mut rng);
        let fast = EdgeChecker::new(&model, &geometry, &scene, options, 0.002).unwrap();
        assert!(fast.cover.is_some() && fast.spheres.is_none());
        let general = EdgeChecker::new(&model, &geometry, &scene, options, 0.002)
            .unwrap()
            .general()
            .unwrap();
        let clear = |q: &[f64]| distance_unchecked(&model, &geometry, &scene, q, options);
        for _ in 0..200 {
            let mut q = vec![0.0; model.dof()];
            random_configuration(&model, &mut rng, &mut q);
            let want = collides_unchecked(&model, &geometry, &scene, &q, options);
            assert_eq!(fast.collides(&q), want, "at {q:?}");
            postures += usize::from(want);
        }
        let free_q = |rng: &mut SplitMix64| loop {
            let mut q = vec![0.0; model.dof()];
            random_configuration(&model, rng, &mut q);
            if clear(&q) > 0.002 {
                return q;
            }
        };
        for _ in 0..30 {
            let (a, far) = (free_q(&mut rng), free_q(&mut rng));
            let b = lerp(&a, &far, 0.3);
            let (s, _) = fast.walk(&a, &b, None);
            let g = general.walk(&a, &b, None).0 >= 1.0;
            let cleared = fast.clear(&a, &b, None).is_some();
            edges += 1;
            free += usize::from(s >= 1.0);
            blocked += usize::from(s < 1.0);
            general_free += usize::from(g);
            both += usize::from(g && s >= 1.0);
            for s in [s, if cleared { 1.0 } else { 0.0 }] {
                let n = (general.bound.sweep(&a, &b) * s / 5e-4).ceil() as usize;
                for k in 0..=n {
                    let q = lerp(&a, &b, s * k as f64 / n.max(1) as f64);
                    let d = clear(&q);
                    assert!(d > 0.0, "the cover path passed {q:?} at clearance {d}");
                }
            }
        }
    }
    assert!(postures > 50, "{postures} colliding postures");
    assert!(
        free > 20 && blocked > 20,
        "{free} free, {blocked} blocked of {edges}"
    );
    assert!(
        both * 100 >= general_free * 90,
        "the cover path frees {both} of the general path's {general_free}"
    );
}
