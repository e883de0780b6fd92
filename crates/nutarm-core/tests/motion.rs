//! The joint-space planner: the motion bound against measured point motion, plans in
//! the shipped scenes re-checked at ten times the resolution, determinism for a seed,
//! and each honest failure (start or goal in collision, goal outside the limits, a goal
//! enclosed by a closed surface); a nut task as a motion.

mod common;
mod motion_support;

use common::{nut_arm, DEG};
use nutarm_core::algo::fk_frames;
use nutarm_core::build::NutArmParams;
use nutarm_core::build::{nut_arm_geometry, NutArmRadii};
use nutarm_core::collision::{collides, distance, CollisionOptions};
use nutarm_core::geometry::{LinkShape, RobotGeometry, Shape};
use nutarm_core::lie::{norm, Se3, Vec3};
use nutarm_core::motion::{plan, EdgeChecker, MotionBound, PlanError, PlanFailure, PlanOptions};
use nutarm_core::scene::{Obstacle, Scene};
use nutarm_core::Model;

use motion_support::*;

fn dist(a: Vec3, b: Vec3) -> f64 {
    norm([a[0] - b[0], a[1] - b[1], a[2] - b[2]])
}

/// Points of the robot to follow: every link origin, the tool point and each shape's
/// centre and far corners (a box's or hull's vertices), in the base frame.
fn tracked_points(m: &Model, g: &RobotGeometry, q: &[f64]) -> Vec<Vec3> {
    let mut frames = vec![Se3::IDENTITY; m.dof() + 1];
    fk_frames(m, q, &mut frames).unwrap();
    let link = |k: usize| if k == 0 { Se3::IDENTITY } else { frames[k - 1] };
    let mut out: Vec<Vec3> = frames.iter().map(|f| f.trans).collect();
    for s in g.shapes() {
        let at = link(s.link).compose(&s.placement);
        out.push(at.trans);
        let local: Vec<Vec3> = match &s.shape {
            Shape::Capsule { a, b, .. } => vec![*a, *b],
            Shape::Cylinder { radius, length } => {
                vec![[*radius, 0.0, length / 2.0], [0.0, -*radius, -length / 2.0]]
            }
            Shape::ConvexHull { points } => points.clone(),
            _ => vec![],
        };
        out.extend(local.into_iter().map(|p| at.act_point(p)));
    }
    out
}

#[test]
fn the_bound_covers_the_measured_motion_of_robot_points() {
    let (m, g) = arm();
    let bound = MotionBound::new(&m, &g).unwrap();
    // The yaw weight is at least the arm's full reach (L1 + 1 m slider + L3 = 2.6 m).
    assert!(bound.weights()[0] >= 2.6, "{:?}", bound.weights());
    assert_eq!(bound.weights()[2], 1.0);
    let mut rng = Samples(7);
    let mut tightest: f64 = 0.0;
    for _ in 0..200 {
        let (a, b) = (rng.q(&m), rng.q(&m));
        let n = 400;
        let mut prev = tracked_points(&m, &g, &a);
        let mut travelled = vec![0.0; prev.len()];
        for k in 1..=n {
            let now = tracked_points(&m, &g, &lerp(&a, &b, k as f64 / n as f64));
            for (t, (p, c)) in travelled.iter_mut().zip(prev.iter().zip(&now)) {
                *t += dist(*p, *c);
            }
            prev = now;
        }
        let sweep = bound.sweep(&a, &b);
        let worst = travelled.iter().cloned().fold(0.0, f64::max);
        assert!(worst <= sweep * (1.0 + 1e-9), "{worst} > bound {sweep}");
        tightest = tightest.max(worst / sweep);
    }
    // Not vacuous: some point moves more than a third of the bound.
    assert!(
        tightest > 0.33,
        "the bound is loose: at most {tightest} of it is used"
    );
}

#[test]
fn plans_in_the_shipped_scenes_pass_a_check_at_ten_times_the_resolution() {
    let (m, g) = arm();
    let count: usize = std::env::var("NUTARM_PLANS")
        .map(|v| v.parse().unwrap())
        .unwrap_or(3);
    let options = PlanOptions::default();
    for name in ["under_shelf", "flange", "engine_bay", "bench20"] {
        let scene = shipped(name);
        let mut rng = Samples(11);
        let home = vec![0.0; 4];
        let home_free = !collides(&m, &g, &scene, &home, options.collision).unwrap();
        let mut made = 0;
        for seed in 0..count as u64 {
            let start = if seed % 2 == 0 && home_free {
                home.clone()
            } else {
                rng.free(&m, &g, &scene)
            };
            let goal = rng.free(&m, &g, &scene);
            let options = PlanOptions { seed, ..options };
            match plan(&m, &g, &scene, &start, &goal, &options) {
                Ok(p) => {
                    assert_eq!(p.path[0], start);
                    assert_eq!(p.path.last().unwrap(), &goal);
                    recheck(&m, &g, &scene, &p.path, options.resolution / 10.0);
                    // Every waypoint but the ends keeps the checks' clearance: the walk
                    // counts a configuration within `resolution` as blocked.
                    for q in &p.path[1..p.path.len() - 1] {
                        let d = distance(&m, &g, &scene, q, options.collision).unwrap();
                        assert!(
                            d > options.resolution,
                            "{name}: a waypoint {d} m from contact"
                        );
                    }
                    made += 1;
                }
                Err(PlanError::Failed(PlanFailure::Exhausted { .. })) => {}
                Err(e) => panic!("{name}: {e}"),
            }
        }
        assert!(made * 10 >= count * 8, "{name}: {made} of {count} planned");
    }
}

/// `edge_free` probes a few points of an edge before walking it; the probes may only
/// hurry the answer, never change it: over 400 seeded edges per shipped scene (free
/// ends, so most edges cross an obstacle), it equals the walk's own verdict, and both
/// kinds of answer occur.
#[test]
fn probing_an_edge_gives_the_walks_verdict() {
    let (m, g) = arm();
    for name in ["under_shelf", "flange", "engine_bay", "bench20"] {
        let scene = shipped(name);
        let check = EdgeChecker::new(&m, &g, &scene, CollisionOptions::default(), 0.002).unwrap();
        let mut rng = Samples(23);
        let (mut free, mut blocked) = (0, 0);
        for _ in 0..400 {
            let (a, b) = (rng.free(&m, &g, &scene), rng.free(&m, &g, &scene));
            let walked = check.free_until(&a, &b) >= 1.0;
            assert_eq!(check.edge_free(&a, &b), walked, "{name}: {a:?} -> {b:?}");
            if walked {
                free += 1;
            } else {
                blocked += 1;
            }
        }
        assert!(
            free > 0 && blocked > 0,
            "{name}: {free} free, {blocked} blocked"
        );
    }
}

#[test]
fn a_seed_gives_one_plan() {
    let (m, g) = arm();
    let scene = shipped("bench20");
    let mut rng = Samples(5);
    let (start, goal) = (rng.free(&m, &g, &scene), rng.free(&m, &g, &scene));
    let run = |seed| {
        let o = PlanOptions {
            seed,
            ..PlanOptions::default()
        };
        plan(&m, &g, &scene, &start, &goal, &o).unwrap().path
    };
    assert_eq!(run(3), run(3));
    assert_eq!(run(4), run(4));
}

#[test]
fn start_or_goal_in_collision_or_outside_the_limits_fail_with_their_reason() {
    let (m, g) = arm();
    let scene = shipped("under_shelf");
    let o = PlanOptions::default();
    let free = [0.0; 4];
    // Boom pitched down hard: the tool goes through the floor.
    let buried = [0.0, -80.0 * DEG, 1.0, 0.0];
    assert!(collides(&m, &g, &scene, &buried, o.collision).unwrap());
    let failure = |s: &[f64], q: &[f64]| match plan(&m, &g, &scene, s, q, &o) {
        Err(PlanError::Failed(f)) => f,
        other => panic!("expected a failure, got {other:?}"),
    };
    // The parts and depth are named, as the task check names them (issue 29, item 7):
    // the boom pitched 80° down puts the tool into the floor.
    for (f, which) in [
        (failure(&buried, &free), "start"),
        (failure(&free, &buried), "goal"),
    ] {
        let text = f.to_string();
        assert!(
            text.starts_with(&format!("the {which} is in collision: ")),
            "{text}"
        );
        assert!(text.contains("hits 'floor'"), "{text}");
        let hit = match f {
            PlanFailure::StartInCollision(h) | PlanFailure::GoalInCollision(h) => h,
            other => panic!("{other:?}"),
        };
        let nutarm_core::task::Failure::Collision { depth, .. } = hit else {
            panic!("{hit:?}")
        };
        // The tool, 2.6 m out on a boom pitched 80° down from 0.5 m up, is 2 m below
        // the floor: a deep contact, not a graze.
        assert!(depth > 0.01, "{depth}");
    }
    assert_eq!(failure(&buried, &free).code(), "start_collision");
    assert_eq!(failure(&free, &buried).code(), "goal_collision");
    match failure(&free, &[0.0, 0.0, 1.5, 0.0]) {
        PlanFailure::OutsideLimits {
            which: "goal",
            index: 2,
            ..
        } => {}
        f => panic!("{f:?}"),
    }
}

/// A closed cube surface (a mesh) of half-size h about c.
fn cage(c: Vec3, h: f64) -> Obstacle {
    let mut vertices = Vec::new();
    for i in 0..8 {
        let s = |bit: usize| if i >> bit & 1 == 1 { h } else { -h };
        vertices.push([c[0] + s(0), c[1] + s(1), c[2] + s(2)]);
    }
    let faces = [
        [0, 1, 3, 2],
        [4, 6, 7, 5],
        [0, 4, 5, 1],
        [2, 3, 7, 6],
        [0, 2, 6, 4],
        [1, 5, 7, 3],
    ];
    let triangles = faces
        .iter()
        .flat_map(|f| [[f[0], f[1], f[2]], [f[0], f[2], f[3]]])
        .collect();
    Obstacle {
        name: "cage".into(),
        shape: Shape::Mesh {
            vertices,
            triangles,
        },
        pose: Se3::IDENTITY,
    }
}

#[test]
fn a_goal_enclosed_by_a_closed_surface_exhausts_the_search() {
    // Only a small ball at the tool point collides; at the goal it sits inside a closed
    // cube surface, which no continuous motion from outside can enter.
    let m = nut_arm();
    let names = (0..=4).map(|i| format!("link{i}")).collect();
    let tip = LinkShape {
        name: "tip".into(),
        link: 4,
        placement: *m.tool(),
        shape: Shape::Sphere { radius: 0.02 },
    };
    let g = RobotGeometry::new(&m, names, vec![tip]).unwrap();
    let goal = [0.0, 0.0, 0.2, 0.0];
    let mut frames = vec![Se3::IDENTITY; 5];
    fk_frames(&m, &goal, &mut frames).unwrap();
    let scene = Scene::new(vec![cage(frames[4].trans, 0.1)], vec![]).unwrap();
    let o = PlanOptions {
        max_iterations: 300,
        ..PlanOptions::default()
    };
    let start = [90.0 * DEG, 0.0, 0.2, 0.0];
    match plan(&m, &g, &scene, &start, &goal, &o) {
        Err(PlanError::Failed(PlanFailure::Exhausted { iterations, .. })) => {
            assert_eq!(iterations, 300)
        }
        other => panic!("expected exhaustion, got {other:?}"),
    }
}

#[test]
fn a_joint_wider_than_a_turn_takes_the_short_way_where_its_limits_allow() {
    // The nut arm with its yaw unlimited over ±2 turns, in an empty scene.
    let base = nut_arm();
    let mut joints = base.joints().to_vec();
    joints[0].limits = [-4.0 * std::f64::consts::PI, 4.0 * std::f64::consts::PI];
    let m = Model::new(joints, *base.tool(), base.masses().to_vec()).unwrap();
    let g = nut_arm_geometry(&m, &NutArmParams::default(), &NutArmRadii::default()).unwrap();
    let scene = Scene::new(vec![], vec![]).unwrap();
    let o = PlanOptions::default();
    let start = [170.0 * DEG, 0.0, 0.0, 0.0];
    let goal = [-170.0 * DEG, 0.0, 0.0, 0.0];
    let p = plan(&m, &g, &scene, &start, &goal, &o).unwrap();
    let end = p.path.last().unwrap();
    assert!((end[0] - 190.0 * DEG).abs() < 1e-12, "{end:?}");
    // Near the upper limit the short way (+0.2 rad) would leave the range: the nearest
    // equivalent inside it is one turn down.
    let start = [4.0 * std::f64::consts::PI - 0.1, 0.0, 0.0, 0.0];
    let goal = [0.1, 0.0, 0.0, 0.0];
    let p = plan(&m, &g, &scene, &start, &goal, &o).unwrap();
    let end = p.path.last().unwrap()[0];
    assert!((end - (0.1 + std::f64::consts::TAU)).abs() < 1e-12, "{end}");
}
