//! The covers against the shapes they cover: on seeded random point clouds (their
//! hulls), boxes, cylinders and capsules, every vertex and every sampled point of the
//! shape lies in some sphere, the union's support function is at least the shape's in
//! every sampled direction, and each sphere's distance to a seeded obstacle (parry's)
//! is never above the shape's (parry's GJK), to 1e-9 m, nor is the walk's cheap bound
//! (`clearance_bound`, which takes the covers) against primitives and other hulls;
//! the walk's near-contact distance for hulls is at most parry's, within 0.1 % + 1 µm
//! of it (0 where touching); a slab of a long box has the closed-form ball; a hull
//! touching a box gets a bound ≤ 0.

use super::{cover, MAX_SPHERES};
use crate::algo::rng::SplitMix64;
use crate::geometry::adapter::Collider;
use crate::geometry::Shape;
use crate::lie::{dot, exp_so3, norm, vec_sub, Se3, Vec3};
use proptest::prelude::*;

/// Points on segments and triangles between vertices, and the vertices: points of
/// the hull, many near its surface.
fn hull_points(rng: &mut SplitMix64, vertices: &[Vec3], n: usize) -> Vec<Vec3> {
    let mut out = vertices.to_vec();
    let pick = |rng: &mut SplitMix64| {
        vertices[(rng.uniform(0.0, 1.0) * vertices.len() as f64) as usize % vertices.len()]
    };
    for _ in 0..n {
        let (p, q, r) = (pick(rng), pick(rng), pick(rng));
        let (u, v) = (rng.uniform(0.0, 1.0), rng.uniform(0.0, 1.0));
        let (u, v) = if u + v > 1.0 {
            (1.0 - u, 1.0 - v)
        } else {
            (u, v)
        };
        out.push(std::array::from_fn(|k| {
            p[k] + u * (q[k] - p[k]) + v * (r[k] - p[k])
        }));
    }
    out
}

fn inside(spheres: &[(Vec3, f64)], p: Vec3) -> bool {
    spheres.iter().any(|&(c, r)| norm(vec_sub(p, c)) <= r)
}

fn unit(rng: &mut SplitMix64) -> Vec3 {
    loop {
        let v = [
            rng.uniform(-1.0, 1.0),
            rng.uniform(-1.0, 1.0),
            rng.uniform(-1.0, 1.0),
        ];
        let n = norm(v);
        if n > 0.1 && n <= 1.0 {
            return v.map(|x| x / n);
        }
    }
}

fn pose(rng: &mut SplitMix64, reach: f64) -> Se3 {
    let w = [
        rng.uniform(-3.0, 3.0),
        rng.uniform(-3.0, 3.0),
        rng.uniform(-3.0, 3.0),
    ];
    let t = [
        rng.uniform(-reach, reach),
        rng.uniform(-reach, reach),
        rng.uniform(-reach, reach),
    ];
    Se3 {
        rot: exp_so3(w),
        trans: t,
    }
}

/// A seeded cloud: an anisotropic blob, turned (a link-like hull).
fn cloud(rng: &mut SplitMix64) -> Vec<Vec3> {
    let n = 4 + (rng.uniform(0.0, 1.0) * 200.0) as usize;
    let scale = [
        rng.uniform(0.02, 0.4),
        rng.uniform(0.02, 0.15),
        rng.uniform(0.02, 0.15),
    ];
    let turn = pose(rng, 0.1);
    (0..n)
        .map(|_| {
            let p = [
                rng.uniform(-1.0, 1.0),
                rng.uniform(-1.0, 1.0),
                rng.uniform(-1.0, 1.0),
            ];
            turn.act_point(std::array::from_fn(|k| p[k] * scale[k]))
        })
        .collect()
}

/// A seeded shape with its sample points (hull points, or the primitive's).
fn shape(rng: &mut SplitMix64) -> (Shape, Vec<Vec3>) {
    match (rng.uniform(0.0, 1.0) * 4.0) as usize {
        0 => {
            let size = [
                rng.uniform(0.02, 1.0),
                rng.uniform(0.02, 0.3),
                rng.uniform(0.02, 0.3),
            ];
            let corners: Vec<Vec3> = (0..8)
                .map(|c| {
                    std::array::from_fn(|k| if c >> k & 1 == 1 { size[k] } else { -size[k] } / 2.0)
                })
                .collect();
            let points = hull_points(rng, &corners, 400);
            (Shape::Box { size }, points)
        }
        1 => {
            let (radius, length) = (rng.uniform(0.02, 0.2), rng.uniform(0.02, 1.0));
            let points = (0..400)
                .map(|_| {
                    // On the rim and the side, where the balls are tightest.
                    let a = rng.uniform(0.0, std::f64::consts::TAU);
                    let z = rng.uniform(-length / 2.0, length / 2.0);
                    [radius * a.cos(), radius * a.sin(), z]
                })
                .collect();
            (Shape::Cylinder { radius, length }, points)
        }
        2 => {
            let (a, b) = (pose(rng, 0.3).trans, pose(rng, 0.3).trans);
            let radius = rng.uniform(0.01, 0.2);
            let points = (0..400)
                .map(|_| {
                    let t = rng.uniform(0.0, 1.0);
                    let u = unit(rng);
                    std::array::from_fn(|k| a[k] + t * (b[k] - a[k]) + radius * u[k])
                })
                .collect();
            (Shape::Capsule { a, b, radius }, points)
        }
        _ => {
            let points = cloud(rng);
            let samples = hull_points(rng, &points, 400);
            (Shape::ConvexHull { points }, samples)
        }
    }
}

proptest! {
    // Seeded, as the project's properties are: a run is repeatable.
    #![proptest_config(ProptestConfig {
        cases: 500,
        rng_seed: proptest::test_runner::RngSeed::Fixed(28),
        failure_persistence: None,
        ..ProptestConfig::default()
    })]

    #[test]
    fn covers_contain_their_shapes(seed in any::<u64>()) {
        let mut rng = SplitMix64::new(seed);
        let (shape, points) = shape(&mut rng);
        let spheres = cover(&shape).unwrap();
        prop_assert!(!spheres.is_empty() && spheres.len() <= MAX_SPHERES);
        for &p in &points {
            prop_assert!(inside(&spheres, p), "{p:?} outside the cover of {shape:?}");
        }
        // The support function: the shape's (its samples' and parry's) at most the union's.
        let collider = Collider::new(&shape).unwrap();
        let at = collider.at(&Se3::IDENTITY);
        for _ in 0..200 {
            let n = unit(&mut rng);
            let union = spheres.iter().map(|&(c, r)| dot(n, c) + r).fold(f64::NEG_INFINITY, f64::max);
            let own = points.iter().map(|&p| dot(n, p)).fold(f64::NEG_INFINITY, f64::max);
            prop_assert!(own <= union + 1e-12);
            // A far point along n: its distance to the shape is at least its distance
            // to the union.
            let far = n.map(|x| 10.0 * x);
            let probe = Collider::new(&Shape::Sphere { radius: 1e-6 }).unwrap();
            let d_shape = at.distance(&probe.at(&Se3::from_translation(far)));
            let d_union = spheres.iter().map(|&(c, r)| norm(vec_sub(far, c)) - r - 1e-6).fold(f64::INFINITY, f64::min);
            prop_assert!(d_union <= d_shape + 1e-9, "{d_union} > {d_shape}");
        }
    }

    #[test]
    fn cover_distances_bound_parrys_from_below(seed in any::<u64>()) {
        let mut rng = SplitMix64::new(seed);
        let (shape, _) = shape(&mut rng);
        let spheres = cover(&shape).unwrap();
        let collider = Collider::new(&shape).unwrap();
        let obstacle = match (rng.uniform(0.0, 1.0) * 3.0) as usize {
            0 => Shape::Box { size: [rng.uniform(0.02, 0.8), rng.uniform(0.02, 0.8), rng.uniform(0.02, 0.8)] },
            1 => Shape::Cylinder { radius: rng.uniform(0.02, 0.3), length: rng.uniform(0.02, 0.8) },
            _ => Shape::Sphere { radius: rng.uniform(0.02, 0.3) },
        };
        let obstacle = Collider::new(&obstacle).unwrap();
        for _ in 0..20 {
            let (at, other) = (pose(&mut rng, 0.2), pose(&mut rng, 0.6));
            let o = obstacle.at(&other);
            let exact = collider.at(&at).distance(&o);
            let bound = spheres
                .iter()
                .map(|&(c, r)| {
                    let ball = Collider::new(&Shape::Sphere { radius: r }).unwrap();
                    ball.at(&Se3::from_translation(at.act_point(c))).distance(&o)
                })
                .fold(f64::INFINITY, f64::min);
            if exact > 0.0 {
                prop_assert!(bound <= exact + 1e-9, "bound {bound} > parry's {exact}");
            } else {
                prop_assert!(bound <= 1e-9, "bound {bound} on overlapping shapes");
            }
            // The walk's cheap bound, which takes the hulls' covers, both ways round
            // and against another hull.
            let mine = collider.at(&at);
            let cheap = mine.clearance_bound(&o, f64::INFINITY);
            prop_assert!(cheap <= exact.max(0.0) + 1e-9, "cheap bound {cheap} > {exact}");
            prop_assert!(o.clearance_bound(&mine, f64::INFINITY) <= exact.max(0.0) + 1e-9);
            let h = Collider::new(&Shape::ConvexHull { points: cloud(&mut rng) }).unwrap();
            let h = h.at(&pose(&mut rng, 0.5));
            let between = mine.distance(&h);
            let cheap = mine.clearance_bound(&h, f64::INFINITY);
            prop_assert!(cheap <= between.max(0.0) + 1e-9, "hulls: {cheap} > {between}");
            // The walk's near-contact value: never above the distance (parry's,
            // refined), and below it by at most 0.1 % + 1 µm (GJK stops early on curved
            // shapes, so its direction is slightly off; seen 1.2e-4 of 6 cm): a bound
            // that must be useful at the walk's millimetres, not exact. 0 where
            // touching; both ways round.
            for (w, d) in [
                (mine.walk_distance(&o), exact),
                (o.walk_distance(&mine), exact),
                (mine.walk_distance(&h), between),
                (h.walk_distance(&mine), between),
            ] {
                if d > 0.0 {
                    prop_assert!(w <= d + 1e-12 && w >= d - 1e-3 * d - 1e-6, "walk distance {w}, parry's {d}");
                } else {
                    prop_assert!(w <= 0.0, "walk distance {w} where parry's is {d}");
                }
            }
        }
    }
}

/// A 1 × 0.1 × 0.1 box: 8 slabs 0.125 long (the most), each ball the slab's half
/// diagonal about its centre.
#[test]
fn a_long_box_gets_its_slabs_balls() {
    let spheres = cover(&Shape::Box {
        size: [1.0, 0.1, 0.1],
    })
    .unwrap();
    assert_eq!(spheres.len(), 8);
    let want = (0.05f64 * 0.05 + 0.05 * 0.05 + 0.0625 * 0.0625).sqrt();
    let mut xs: Vec<f64> = spheres.iter().map(|s| s.0[0].abs()).collect();
    xs.sort_by(f64::total_cmp);
    for (k, &(c, r)) in spheres.iter().enumerate() {
        assert!(
            (r - want).abs() < 2e-9,
            "sphere {k}: radius {r}, want {want}"
        );
        assert!(
            c[1].abs() < 1e-9 && c[2].abs() < 1e-9,
            "sphere {k} at {c:?}"
        );
    }
    for (x, want) in xs.iter().zip([
        0.0625, 0.0625, 0.1875, 0.1875, 0.3125, 0.3125, 0.4375, 0.4375,
    ]) {
        assert!(
            (x - want).abs() < 1e-9,
            "a centre at |x| = {x}, want {want}"
        );
    }
}

/// A cube's hull resting on a box (distance 0), and 1 mm above it: the cover's
/// bound is at most the distance.
#[test]
fn a_touching_hull_gets_a_bound_at_most_zero() {
    let corners: Vec<Vec3> = (0..8)
        .map(|c| std::array::from_fn(|k| if c >> k & 1 == 1 { 0.05 } else { -0.05 }))
        .collect();
    let spheres = cover(&Shape::ConvexHull { points: corners }).unwrap();
    // The table's top at z = 0; the cube's bottom face at z = gap.
    for gap in [0.0, 1e-3] {
        let centre = [0.0, 0.0, 0.05 + gap];
        let bound = spheres
            .iter()
            .map(|&(c, r)| c[2] + centre[2] - r)
            .fold(f64::INFINITY, f64::min);
        assert!(bound <= gap + 1e-12, "gap {gap}: bound {bound}");
    }
}
