//! A mounted arm (`Model::with_base`) against the same arm at the origin with the
//! world moved the other way (the scene, the nuts and gravity carried into the base
//! frame), and base placement against the task check at its poses.

mod common;

use common::{config, nut_arm, DEG};
use nutarm_core::algo::{self, Frame};
use nutarm_core::build::NutArmParams;
use nutarm_core::build::{nut_arm_geometry, NutArmRadii};
use nutarm_core::geometry::{RobotGeometry, Shape};
use nutarm_core::lie::{Se3, Vec3};
use nutarm_core::place::{base_pose, place, PlaceOptions};
use nutarm_core::scene::{Nut, Obstacle, Scene};
use nutarm_core::task::{check_tasks, TaskOptions};
use nutarm_core::Model;
use proptest::prelude::*;

fn geometry(model: &Model) -> RobotGeometry {
    nut_arm_geometry(model, &NutArmParams::default(), &NutArmRadii::default()).unwrap()
}

fn rot_t(t: &Se3, v: Vec3) -> Vec3 {
    t.inverse().act_vector(v)
}

/// A wall, a pillar and a shelf around four nuts: two horizontal, one down, one tilted.
fn workshop() -> Scene {
    let cuboid = |name: &str, c: Vec3, size: Vec3| Obstacle {
        name: name.into(),
        shape: Shape::Box { size },
        pose: Se3::from_translation(c),
    };
    let mut nuts = vec![
        Nut::new("wall_a", [1.6, 0.2, 0.7], [-1.0, 0.0, 0.0]),
        Nut::new("wall_b", [1.6, -0.3, 0.9], [-1.0, 0.0, 0.0]),
        Nut::new("floor", [0.4, 1.2, 0.05], [0.0, 0.0, 1.0]),
        Nut::new("tilted", [-0.9, 0.5, 0.6], [0.6, 0.0, 0.8]),
    ];
    for n in &mut nuts {
        n.tolerance = 3.0 * DEG;
        n.torque = 20.0;
    }
    let obstacles = vec![
        cuboid("wall", [1.7, 0.0, 1.0], [0.2, 2.0, 2.0]),
        cuboid("pillar", [0.6, 0.6, 0.5], [0.2, 0.2, 1.0]),
        cuboid("shelf", [-1.2, 0.5, 0.3], [0.6, 0.6, 0.6]),
    ];
    Scene::new(obstacles, nuts).unwrap()
}

/// The scene seen from the base: every obstacle and nut carried by base_T_world.
fn seen_from(base: &Se3, scene: &Scene) -> Scene {
    let inv = base.inverse();
    let obstacles = scene
        .obstacles()
        .iter()
        .map(|o| Obstacle {
            pose: inv.compose(&o.pose),
            ..o.clone()
        })
        .collect();
    let nuts = scene
        .nuts()
        .iter()
        .map(|n| Nut {
            position: inv.act_point(n.position),
            axis: inv.act_vector(n.axis),
            ..n.clone()
        })
        .collect();
    Scene::new(obstacles, nuts).unwrap()
}

fn pose_strategy() -> impl Strategy<Value = Se3> {
    (
        -1.0..1.0f64,
        -1.0..1.0f64,
        -0.3..0.3f64,
        -0.4..0.4f64,
        -0.4..0.4f64,
        -3.1..3.1f64,
    )
        .prop_map(|(x, y, z, r, p, w)| Se3::from_rpy([x, y, z], [r, p, w]))
}

proptest! {
    #![proptest_config(config(64))]

    /// FK, the world Jacobian, gravity torques and inverse dynamics of the mounted arm
    /// equal the unmounted arm's carried by the base pose (gravity carried the other way).
    #[test]
    fn a_mounted_arm_is_the_arm_carried_by_its_base(base in pose_strategy(), q in common::nut_q()) {
        let home = nut_arm();
        let mounted = home.clone().with_base(&base).unwrap();
        let (a, b) = (algo::fk(&mounted, &q).unwrap(), base.compose(&algo::fk(&home, &q).unwrap()));
        prop_assert!(common::max_abs_diff(&a, &b) < 1e-12);
        let (mut jm, mut jh) = ([0.0; 24], [0.0; 24]);
        algo::jacobian(&mounted, &q, Frame::World, &mut jm).unwrap();
        algo::jacobian(&home, &q, Frame::World, &mut jh).unwrap();
        for c in 0..4 {
            for half in [0, 3] {
                let v = base.act_vector([jh[half * 4 + c], jh[(half + 1) * 4 + c], jh[(half + 2) * 4 + c]]);
                for r in 0..3 {
                    prop_assert!((jm[(half + r) * 4 + c] - v[r]).abs() < 1e-12);
                }
            }
        }
        let g = [0.0, 0.0, -9.81];
        let (mut tm, mut th) = ([0.0; 4], [0.0; 4]);
        algo::gravity_torques(&mounted, &q, g, &mut tm).unwrap();
        algo::gravity_torques(&home, &q, rot_t(&base, g), &mut th).unwrap();
        let (mut dm, mut dh) = ([0.0; 4], [0.0; 4]);
        let (qd, qdd) = ([0.3, -0.2, 0.1, 0.5], [0.1, 0.4, -0.3, 0.2]);
        algo::inverse_dynamics(&mounted, &q, &qd, &qdd, g, None, &mut dm).unwrap();
        algo::inverse_dynamics(&home, &q, &qd, &qdd, rot_t(&base, g), None, &mut dh).unwrap();
        for i in 0..4 {
            prop_assert!((tm[i] - th[i]).abs() < 1e-12, "gravity {tm:?} vs {th:?}");
            prop_assert!((dm[i] - dh[i]).abs() < 1e-10, "dynamics {dm:?} vs {dh:?}");
        }
    }
}

/// The task check of the mounted arm in the scene equals the unmounted arm's in the
/// scene seen from the base, with gravity seen from there too: the same postures,
/// verdicts and efforts.
#[test]
fn the_task_check_of_a_mounted_arm_is_the_check_seen_from_its_base() {
    let home = nut_arm();
    let geo = geometry(&home);
    let scene = workshop();
    for (k, base) in [
        base_pose(0.3, -0.2, 0.0, 0.7),
        base_pose(-0.5, 0.4, 0.1, -2.0),
        Se3::from_rpy([0.2, 0.1, 0.0], [0.1, -0.05, 1.0]),
    ]
    .iter()
    .enumerate()
    {
        let mounted = home.clone().with_base(base).unwrap();
        let here = check_tasks(
            &mounted,
            &geo,
            &scene,
            scene.nuts(),
            &TaskOptions::default(),
        )
        .unwrap();
        let seen = seen_from(base, &scene);
        let opts = TaskOptions {
            gravity: rot_t(base, [0.0, 0.0, -9.81]),
            ..TaskOptions::default()
        };
        let there = check_tasks(&home, &geo, &seen, seen.nuts(), &opts).unwrap();
        for (a, b) in here.iter().zip(&there) {
            assert_eq!(a.feasible(), b.feasible(), "pose {k}, nut {}", a.nut);
            assert_eq!(
                a.failures().len(),
                b.failures().len(),
                "pose {k}, nut {}",
                a.nut
            );
            if let (Some(ca), Some(cb)) = (a.best(), b.best()) {
                for (x, y) in ca.q.iter().zip(&cb.q) {
                    assert!(
                        (x - y).abs() < 1e-9,
                        "pose {k}, nut {}: {:?} vs {:?}",
                        a.nut,
                        ca.q,
                        cb.q
                    );
                }
                for (x, y) in ca.efforts.iter().zip(&cb.efforts) {
                    assert!((x - y).abs() < 1e-9, "pose {k}, nut {}", a.nut);
                }
            }
        }
    }
}

/// At the best pose and at seeded poses over the whole grid (every yaw), placement's
/// verdicts equal `check_tasks` with the arm mounted there; the origin fails some nuts
/// and the best pose does better.
#[test]
fn placement_agrees_with_the_task_check_at_its_poses() {
    let home = nut_arm();
    let geo = geometry(&home);
    let scene = workshop();
    let options = PlaceOptions {
        region: [-0.6, 0.6, -0.6, 0.6],
        resolution: 0.1,
        yaws: 4,
        ..PlaceOptions::default()
    };
    let p = place(&home, &geo, &scene, scene.nuts(), &options).unwrap();
    assert!(p.yaw_symmetric);
    assert!(p.task_checks < p.brute_force);
    let check = |base: &Se3| -> Vec<bool> {
        let m = home.clone().with_base(base).unwrap();
        check_tasks(&m, &geo, &scene, scene.nuts(), &TaskOptions::default())
            .unwrap()
            .iter()
            .map(|r| r.feasible())
            .collect()
    };
    assert_eq!(p.best_feasible(), check(&p.best).as_slice());
    let origin = check(&Se3::IDENTITY).iter().filter(|&&f| f).count();
    assert!(
        p.best_score().count > origin,
        "best {:?}, origin {origin}",
        p.best_score()
    );
    let (nx, ny) = (p.x.len(), p.y.len());
    let mut seed = 7u64;
    for _ in 0..40 {
        seed = seed
            .wrapping_mul(6364136223846793005)
            .wrapping_add(1442695040888963407);
        let at = (seed >> 33) as usize % (p.yaws.len() * ny * nx);
        let (k, j, i) = (at / (ny * nx), (at / nx) % ny, at % nx);
        let base = base_pose(p.x[i], p.y[j], options.z, p.yaws[k]);
        let got = &p.feasible[at * p.nuts..(at + 1) * p.nuts];
        assert_eq!(
            got,
            check(&base).as_slice(),
            "pose ({}, {}, {})",
            p.x[i],
            p.y[j],
            p.yaws[k]
        );
    }
}

#[test]
fn a_region_of_no_size_is_refused() {
    let home = nut_arm();
    let geo = geometry(&home);
    let scene = workshop();
    for region in [[0.0, 0.0, 0.0, 1.0], [0.0, 1.0, 0.5, -0.5]] {
        let o = PlaceOptions {
            region,
            ..PlaceOptions::default()
        };
        let e = place(&home, &geo, &scene, scene.nuts(), &o)
            .unwrap_err()
            .to_string();
        assert!(e.contains("region of positive size"), "{e}");
    }
    let e = home
        .clone()
        .with_base(&Se3::from_translation([f64::NAN, 0.0, 0.0]))
        .unwrap_err()
        .to_string();
    assert!(e.contains("base pose"), "{e}");
}
