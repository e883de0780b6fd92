//! Collision and distance queries: hand-made cases with closed-form answers, the nut
//! arm's geometry (slider in the sleeve, the flat socket on a nut), and properties
//! (1-Lipschitz in an obstacle's motion; moving an obstacle away never lowers d).

mod common;

use common::{config, nut_arm, nut_q, DEG};
use nutarm_core::build::{nut_arm_geometry, NutArmParams, NutArmRadii};
use nutarm_core::collision::{collides, contacts, distance, CollisionOptions, Other};
use nutarm_core::geometry::{LinkShape, PairVerdict, RobotGeometry, Shape};
use nutarm_core::lie::Se3;
use nutarm_core::scene::{Obstacle, Scene};
use nutarm_core::Model;
use proptest::prelude::*;

const BASE: CollisionOptions = CollisionOptions {
    self_collision: false,
    check_base: true,
};

/// A robot without joints carrying one shape on its base at `pose`.
fn fixed_robot(shape: Shape, pose: Se3) -> (Model, RobotGeometry) {
    let model = Model::new(vec![], Se3::IDENTITY, vec![]).unwrap();
    let link = LinkShape {
        name: "probe".into(),
        link: 0,
        placement: pose,
        shape,
    };
    let geometry = RobotGeometry::new(&model, vec!["base".into()], vec![link]).unwrap();
    (model, geometry)
}

fn scene(obstacles: Vec<(&str, Shape, Se3)>) -> Scene {
    let obstacles = obstacles
        .into_iter()
        .map(|(name, shape, pose)| Obstacle {
            name: name.into(),
            shape,
            pose,
        })
        .collect();
    Scene::new(obstacles, vec![]).unwrap()
}

fn floor() -> (&'static str, Shape, Se3) {
    (
        "floor",
        Shape::HalfSpace {
            normal: [0.0, 0.0, 1.0],
        },
        Se3::IDENTITY,
    )
}

#[test]
fn sphere_above_and_into_a_plane() {
    let s = scene(vec![floor()]);
    for (height, expected) in [(0.3, 0.2), (0.1, 0.0), (0.05, -0.05), (-0.2, -0.3)] {
        let (m, g) = fixed_robot(
            Shape::Sphere { radius: 0.1 },
            Se3::from_translation([0.4, -2.0, height]),
        );
        let d = distance(&m, &g, &s, &[], BASE).unwrap();
        assert!(
            (d - expected).abs() < 1e-12,
            "height {height}: d = {d}, expected {expected}"
        );
        assert_eq!(collides(&m, &g, &s, &[], BASE).unwrap(), expected <= 0.0);
    }
}

#[test]
fn capsule_beside_a_box_edge() {
    // A unit box at the origin; its edge along x at y = z = 0.5. A capsule parallel to
    // that edge, offset by a along (0, 1, 1)/√2 from it: d = a − r (closed form).
    let cube = ("cube", Shape::Box { size: [1.0; 3] }, Se3::IDENTITY);
    let s = scene(vec![cube]);
    for a in [0.3, 0.1, 0.05] {
        let o = 0.5 + a / 2f64.sqrt();
        let capsule = Shape::Capsule {
            a: [-0.3, o, o],
            b: [0.3, o, o],
            radius: 0.08,
        };
        let (m, g) = fixed_robot(capsule, Se3::IDENTITY);
        let d = distance(&m, &g, &s, &[], BASE).unwrap();
        assert!((d - (a - 0.08)).abs() < 1e-9, "a = {a}: d = {d}");
        let c = &contacts(&m, &g, &s, &[], BASE, 1.0).unwrap()[0];
        if d > 0.0 {
            // The witness on the box is on its edge.
            assert!((c.on_other[1] - 0.5).abs() < 1e-9 && (c.on_other[2] - 0.5).abs() < 1e-9);
        }
    }
}

#[test]
fn base_shapes_meet_the_scene_only_when_asked() {
    let (m, g) = fixed_robot(Shape::Sphere { radius: 0.1 }, Se3::IDENTITY);
    let s = scene(vec![floor()]);
    assert!(collides(&m, &g, &s, &[], BASE).unwrap());
    let default = CollisionOptions::default();
    assert!(!collides(&m, &g, &s, &[], default).unwrap());
    assert_eq!(distance(&m, &g, &s, &[], default).unwrap(), f64::INFINITY);
}

fn arm() -> (Model, RobotGeometry) {
    let model = nut_arm();
    let g = nut_arm_geometry(&model, &NutArmParams::default(), &NutArmRadii::default()).unwrap();
    (model, g)
}

#[test]
fn slider_inside_the_sleeve_never_self_collides() {
    let (m, g) = arm();
    let verdict = |a: usize, b: usize| {
        g.disabled_pairs()
            .iter()
            .find(|d| d.links == [a, b])
            .map(|d| d.verdict)
    };
    assert_eq!(verdict(2, 3), Some(PairVerdict::Adjacent));
    // The column meets the sleeve at the shoulder in every configuration.
    assert_eq!(verdict(0, 2), Some(PairVerdict::Always));
    // The forearm starts 1.1 m from the shoulder and is 0.5 m long: it cannot reach
    // the column. Against the sleeve it stays tested.
    assert_eq!(verdict(0, 4), Some(PairVerdict::Never));
    assert_eq!(verdict(2, 4), None);
    let empty = Scene::default();
    for q2 in [0.0, 0.3, 1.0] {
        let q = [0.3, 0.2, q2, 0.4];
        assert!(!collides(&m, &g, &empty, &q, CollisionOptions::default()).unwrap());
        assert!(distance(&m, &g, &empty, &q, CollisionOptions::default()).unwrap() > 0.0);
    }
    // Folding the forearm back onto the retracted boom is a self-collision.
    assert!(collides(
        &m,
        &g,
        &empty,
        &[0.0, 0.0, 0.0, 179.0 * DEG],
        CollisionOptions::default()
    )
    .unwrap());
}

#[test]
fn the_flat_socket_seated_on_a_nut_touches_the_nut_not_the_plate() {
    let (m, g) = arm();
    // Tool pointing straight down (elbow −90°) with its point at (1.3, 0, 0).
    let q = [0.0, 0.0, 0.2, -90.0 * DEG];
    let tool = nutarm_core::algo::fk(&m, &q).unwrap();
    assert!((tool.trans[0] - 1.3).abs() < 1e-12 && tool.trans[2].abs() < 1e-12);
    // A 3 cm nut whose top is at the tool point, on a plate 2 cm below.
    let nut = (
        "nut",
        Shape::Box {
            size: [0.03, 0.03, 0.02],
        },
        Se3::from_translation([1.3, 0.0, -0.01]),
    );
    let plate = (
        "plate",
        Shape::Box {
            size: [0.5, 0.5, 0.02],
        },
        Se3::from_translation([1.3, 0.0, -0.03]),
    );
    let s = scene(vec![nut, plate]);
    let found = contacts(&m, &g, &s, &q, CollisionOptions::default(), 1e-3).unwrap();
    assert_eq!(found.len(), 1, "{found:?}");
    assert_eq!(g.shapes()[found[0].shape].name, "socket");
    assert_eq!(found[0].other, Other::Obstacle(0));
    assert!(found[0].distance.abs() < 1e-9);
    // The plate is the socket's 2 cm away.
    let far = contacts(&m, &g, &s, &q, CollisionOptions::default(), 0.1).unwrap();
    let plate = far.iter().find(|c| c.other == Other::Obstacle(1)).unwrap();
    assert!((plate.distance - 0.02).abs() < 1e-9, "{plate:?}");
}

#[test]
fn broad_phase_agrees_with_testing_every_obstacle() {
    // 60 spheres on a grid: the tree's answer equals the minimum over single scenes.
    let (m, g) = arm();
    let spheres: Vec<(String, Se3)> = (0..60)
        .map(|k| {
            let (i, j) = ((k % 10) as f64, (k / 10) as f64);
            (
                format!("s{k}"),
                Se3::from_translation([0.3 * i - 1.5, 0.4 * j - 1.0, 0.4 + 0.05 * i]),
            )
        })
        .collect();
    let all = scene(
        spheres
            .iter()
            .map(|(n, p)| (n.as_str(), Shape::Sphere { radius: 0.05 }, *p))
            .collect(),
    );
    let opts = CollisionOptions {
        self_collision: false,
        check_base: false,
    };
    for q in [
        [0.0, 0.0, 0.0, 0.0],
        [1.0, -0.3, 0.5, 0.7],
        [-2.0, 0.2, 0.9, -1.2],
    ] {
        let d = distance(&m, &g, &all, &q, opts).unwrap();
        let min = spheres
            .iter()
            .map(|(n, p)| {
                let one = scene(vec![(n.as_str(), Shape::Sphere { radius: 0.05 }, *p)]);
                distance(&m, &g, &one, &q, opts).unwrap()
            })
            .fold(f64::INFINITY, f64::min);
        assert!((d - min).abs() < 1e-12, "{d} vs {min}");
    }
}

fn sphere_at(p: [f64; 3]) -> Scene {
    scene(vec![(
        "ball",
        Shape::Sphere { radius: 0.07 },
        Se3::from_translation(p),
    )])
}

proptest! {
    #![proptest_config(config(200))]

    /// |d(obstacle moved by δ) − d| ≤ |δ|.
    #[test]
    fn distance_is_1_lipschitz_in_obstacle_motion(
        q in nut_q(),
        p in prop::array::uniform3(-1.5..1.5f64),
        dp in prop::array::uniform3(-0.05..0.05f64),
    ) {
        let (m, g) = arm();
        let opts = CollisionOptions { self_collision: false, check_base: true };
        let p = [p[0], p[1], p[2] + 0.5];
        let moved = [p[0] + dp[0], p[1] + dp[1], p[2] + dp[2]];
        let d0 = distance(&m, &g, &sphere_at(p), &q, opts).unwrap();
        let d1 = distance(&m, &g, &sphere_at(moved), &q, opts).unwrap();
        let step = (dp[0] * dp[0] + dp[1] * dp[1] + dp[2] * dp[2]).sqrt();
        prop_assert!((d1 - d0).abs() <= step + 1e-9, "d0 {d0} d1 {d1} step {step}");
    }

    /// Moving the obstacle along the separating direction (witness to witness) never
    /// lowers the distance.
    #[test]
    fn moving_an_obstacle_away_never_decreases_distance(q in nut_q(), p in prop::array::uniform3(-1.5..1.5f64), t in 0.0..0.5f64) {
        let (m, g) = arm();
        let opts = CollisionOptions { self_collision: false, check_base: true };
        let p = [p[0], p[1], p[2] + 0.5];
        let near = contacts(&m, &g, &sphere_at(p), &q, opts, f64::MAX).unwrap();
        let c = &near[0];
        prop_assume!(c.distance > 1e-6);
        let dir: Vec<f64> = (0..3).map(|k| (c.on_other[k] - c.on_shape[k]) / c.distance).collect();
        let moved = [p[0] + t * dir[0], p[1] + t * dir[1], p[2] + t * dir[2]];
        let d1 = distance(&m, &g, &sphere_at(moved), &q, opts).unwrap();
        prop_assert!(d1 >= c.distance - 1e-9, "{} then {d1}", c.distance);
    }
}
