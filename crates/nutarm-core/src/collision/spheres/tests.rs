//! The closed forms against parry (the general path): a robot of spheres on the nut
//! arm's links among seeded boxes, cylinders, spheres, capsules and a floor, at seeded
//! postures; every sphere's clearance to the scene and every self pair's is parry's
//! signed distance for that pair to 1e-9 m (apart and overlapping), and the least of
//! them is `distance_unchecked`'s.

use super::SphereWorld;
use crate::algo::rng::{random_configuration, SplitMix64};
use crate::build::{nut_arm, NutArmParams};
use crate::collision::{distance_unchecked, CollisionOptions};
use crate::geometry::{LinkShape, RobotGeometry, Shape};
use crate::lie::{exp_so3, Se3};
use crate::scene::{Obstacle, Scene};

fn pose(rng: &mut SplitMix64, reach: f64) -> Se3 {
    let w = [
        rng.uniform(-3.0, 3.0),
        rng.uniform(-3.0, 3.0),
        rng.uniform(-3.0, 3.0),
    ];
    let t = [
        rng.uniform(-reach, reach),
        rng.uniform(-reach, reach),
        rng.uniform(0.0, reach),
    ];
    Se3 {
        rot: exp_so3(w),
        trans: t,
    }
}

pub(crate) fn world(rng: &mut SplitMix64) -> (crate::Model, RobotGeometry, Scene) {
    let model = nut_arm(&NutArmParams::default()).unwrap();
    // Half the spheres on the last link: more than a cell holds, so it splits into
    // cells (`cells`).
    let shapes = (0..12)
        .map(|k| LinkShape {
            name: format!("s{k}"),
            link: if k < 6 {
                model.dof()
            } else {
                1 + k % model.dof()
            },
            placement: Se3::from_translation([
                rng.uniform(-0.3, 0.6),
                rng.uniform(-0.2, 0.2),
                rng.uniform(-0.2, 0.2),
            ]),
            shape: Shape::Sphere {
                radius: rng.uniform(0.03, 0.15),
            },
        })
        .collect();
    let names = (0..=model.dof()).map(|i| format!("link{i}")).collect();
    let geometry = RobotGeometry::new(&model, names, shapes).unwrap();
    let mut obstacles = vec![Obstacle {
        name: "floor".into(),
        shape: Shape::HalfSpace {
            normal: [0.0, 0.0, 1.0],
        },
        pose: Se3::from_translation([0.0, 0.0, -0.4]),
    }];
    for k in 0..8 {
        let shape = match k % 4 {
            0 => Shape::Box {
                size: [
                    rng.uniform(0.05, 0.6),
                    rng.uniform(0.05, 0.6),
                    rng.uniform(0.05, 0.6),
                ],
            },
            1 => Shape::Cylinder {
                radius: rng.uniform(0.03, 0.3),
                length: rng.uniform(0.1, 0.8),
            },
            2 => Shape::Sphere {
                radius: rng.uniform(0.05, 0.3),
            },
            _ => Shape::Capsule {
                a: [rng.uniform(-0.3, 0.3), 0.0, 0.0],
                b: [0.0, rng.uniform(-0.3, 0.3), rng.uniform(-0.3, 0.3)],
                radius: rng.uniform(0.02, 0.2),
            },
        };
        obstacles.push(Obstacle {
            name: format!("o{k}"),
            shape,
            pose: pose(rng, 1.5),
        });
    }
    (model, geometry, Scene::new(obstacles, vec![]).unwrap())
}

#[test]
fn closed_forms_are_parrys_distances() {
    let mut rng = SplitMix64::new(11);
    let options = CollisionOptions::default();
    let (mut apart, mut overlapping) = (0, 0);
    for _ in 0..20 {
        let (model, geometry, scene) = world(&mut rng);
        let sw = SphereWorld::new(&geometry, &scene, options).expect("spheres and primitives");
        for _ in 0..50 {
            let mut q = vec![0.0; model.dof()];
            random_configuration(&model, &mut rng, &mut q);
            let mut frames = Vec::new();
            crate::algo::fk::link_frames(&model, &q, &mut frames);
            let (to_scene, to_self) = sw.clearances(&frames, geometry.self_pairs());
            // Each sphere against each obstacle, and each self pair, by parry.
            for (k, &got) in to_scene.iter().enumerate() {
                let shape = geometry.place(k, &frames);
                let want = (0..scene.obstacles().len())
                    .map(|o| shape.distance(&scene.placed(o)))
                    .fold(f64::INFINITY, f64::min);
                assert!(
                    (got - want).abs() < 1e-9,
                    "sphere {k}: {got} vs parry {want}"
                );
                if want > 0.0 {
                    apart += 1
                } else {
                    overlapping += 1
                }
            }
            for (&got, &[i, j]) in to_self.iter().zip(geometry.self_pairs()) {
                let want = geometry
                    .place(i, &frames)
                    .distance(&geometry.place(j, &frames));
                assert!(
                    (got - want).abs() < 1e-9,
                    "pair {i}-{j}: {got} vs parry {want}"
                );
            }
            let least = to_scene
                .iter()
                .chain(&to_self)
                .fold(f64::INFINITY, |m, &x| m.min(x));
            let want = distance_unchecked(&model, &geometry, &scene, &q, options);
            assert!((least - want).abs() < 1e-9, "{least} vs {want}");
        }
    }
    assert!(
        apart > 1000 && overlapping > 100,
        "{apart} apart, {overlapping} overlapping"
    );
}

#[test]
fn other_shapes_take_the_general_path() {
    let mut rng = SplitMix64::new(3);
    let (_, geometry, scene) = world(&mut rng);
    let options = CollisionOptions::default();
    let hull = Obstacle {
        name: "hull".into(),
        shape: Shape::ConvexHull {
            points: vec![[0.0; 3], [1.0, 0.0, 0.0], [0.0, 1.0, 0.0], [0.0, 0.0, 1.0]],
        },
        pose: Se3::IDENTITY,
    };
    let mut with_hull = scene.clone();
    with_hull.add_obstacle(hull).unwrap();
    assert!(SphereWorld::new(&geometry, &scene, options).is_some());
    assert!(SphereWorld::new(&geometry, &with_hull, options).is_none());
}

/// `certify` (ball tests, refined only where they could matter) against every sphere
/// and pair taken one by one (`clearances`) with the general walk's step rule
/// (`MotionBound::rates`, centred, and `relative` for self pairs), on seeded sphere
/// robots, postures, edge directions and floors: the same step to 1e-12 (relative),
/// the exact least clearance wherever it is at most the floor and a bound above the
/// floor elsewhere; and `collides` says whether the least clearance is ≤ 0.
#[test]
fn certificates_are_the_one_by_one_step() {
    use crate::motion::MotionBound;
    let mut rng = SplitMix64::new(17);
    let options = CollisionOptions::default();
    let (mut below, mut above, mut hits) = (0, 0, 0);
    for _ in 0..20 {
        let (model, geometry, scene) = world(&mut rng);
        let sw = SphereWorld::new(&geometry, &scene, options).expect("spheres and primitives");
        let bound = MotionBound::new(&model, &geometry).unwrap().centred();
        let shapes = geometry.shapes();
        let mut centres = super::Centres::default();
        for _ in 0..50 {
            let (mut q, mut b) = (vec![0.0; model.dof()], vec![0.0; model.dof()]);
            random_configuration(&model, &mut rng, &mut q);
            random_configuration(&model, &mut rng, &mut b);
            let floor = rng.uniform(0.0, 0.1);
            let delta = |i: usize| b[i] - q[i];
            let mut frames = Vec::new();
            crate::algo::fk::link_frames(&model, &q, &mut frames);
            let (to_scene, to_self) = sw.clearances(&frames, geometry.self_pairs());
            let mut rates = Default::default();
            bound.rates(&model, &geometry, &frames, delta, &mut rates);
            let within = |m: f64, (a, r): (f64, f64)| {
                if m <= 0.0 {
                    0.0
                } else if m.is_finite() {
                    m / (a + m * r)
                } else {
                    f64::INFINITY
                }
            };
            let mut want = to_scene
                .iter()
                .zip(&rates.rates)
                .fold(f64::INFINITY, |s, (&m, &r)| s.min(within(m, r)));
            for (&m, &[i, j]) in to_self.iter().zip(geometry.self_pairs()) {
                let (li, lj) = (shapes[i].link, shapes[j].link);
                let (k, lk, base) = if li <= lj { (j, lj, li) } else { (i, li, lj) };
                let rel = MotionBound::relative(&rates.chain, model.dof(), k, lk, base);
                want = want.min(within(m, rel));
            }
            let exact = to_scene
                .iter()
                .chain(&to_self)
                .fold(f64::INFINITY, |m, &x| m.min(x));
            let mut axes = Vec::new();
            MotionBound::axes_into(&model, &frames, delta, &mut axes);
            let sums = |c, link, reach, out: &mut [(f64, f64)]| {
                MotionBound::chain_into(&model, &frames, &axes, c, link, reach, out)
            };
            let (least, step) = sw.certify(
                &frames,
                floor,
                model.dof(),
                sums,
                f64::INFINITY,
                &mut centres,
            );
            assert!(
                (step - want).abs() <= 1e-12 * want.abs().max(1e-300) || step == want,
                "step {step} vs one by one {want}"
            );
            if exact <= floor {
                assert!((least - exact).abs() < 1e-12, "least {least} vs {exact}");
                below += 1;
            } else {
                assert!(
                    least > floor && least <= exact + 1e-12,
                    "{least}: floor {floor}, exact {exact}"
                );
                above += 1;
            }
            let collides = sw.collides(&frames, &mut centres);
            assert_eq!(
                collides,
                exact <= 0.0,
                "collides at least clearance {exact}"
            );
            hits += usize::from(collides);
        }
    }
    assert!(
        below > 100 && above > 100 && hits > 50,
        "{below} below, {above} above, {hits} hits"
    );
}

/// The cells of seeded worlds: each link's spheres split into cells of at most 4
/// that cover them once, each sphere inside its cell's ball (centre distance plus
/// radius, by `dist` of the placements); and a self group's blocks hold every self
/// pair of its two links exactly once.
#[test]
fn cells_cover_their_spheres() {
    let mut rng = SplitMix64::new(5);
    let options = CollisionOptions::default();
    for _ in 0..10 {
        let (_, geometry, scene) = world(&mut rng);
        let sw = SphereWorld::new(&geometry, &scene, options).expect("spheres and primitives");
        let mut seen = vec![0; sw.link.len()];
        for ball in &sw.balls {
            for &x in &ball.cells {
                let cell = &sw.cells[x];
                assert_eq!(cell.link, ball.link);
                assert!(!cell.to_scene.is_empty() && cell.to_scene.len() <= 4);
                for &k in &cell.to_scene {
                    seen[k] += 1;
                    let outer = super::dist(sw.local[k], cell.local) + sw.radius[k];
                    assert!(outer <= cell.radius + 1e-12, "{outer} > {}", cell.radius);
                }
            }
        }
        assert!(seen.iter().all(|&n| n == 1), "{seen:?}");
        assert!(sw.cells.len() > sw.balls.len(), "the last link splits");
        let mut pairs: Vec<[usize; 2]> = sw
            .groups
            .iter()
            .flat_map(|g| &g.blocks)
            .flat_map(|b| {
                b.rows
                    .iter()
                    .flat_map(|(f, ns)| ns.iter().map(|&n| [n.min(*f), n.max(*f)]))
            })
            .collect();
        pairs.sort_unstable();
        let mut want: Vec<[usize; 2]> = geometry
            .self_pairs()
            .iter()
            .map(|&[i, j]| [i.min(j), i.max(j)])
            .collect();
        want.sort_unstable();
        assert_eq!(pairs, want);
    }
}
