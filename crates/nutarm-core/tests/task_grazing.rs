//! The verdicts (`feasibility_batch`) against the full check (`check_tasks`) where they
//! are most likely to part: obstacles placed on purpose at exactly the robot's surface,
//! at the seat or at a posture along the approach, so that the yes/no intersection
//! test and GJK/EPA's signed distance are asked about a contact within their rounding.
//!
//! Each case takes a seeded random nut, the approach the check follows to it, one of
//! its postures, and an obstacle moved onto the robot there by the distance the
//! collision query measures: a plane tangent to the robot's lowest point along a
//! random normal, or a sphere moved along the witness line onto the nearest shape;
//! then nudged by a few ulps either way. The same verdict and efforts are required of
//! both for every such scene, and the cases are shown to be grazing ones: at some the
//! intersection test and the signed distance disagree about the contact. (When the
//! verdict had its own checks, asking contact as a yes/no intersection, this failed: a
//! sphere on the forearm at the seat that the intersection test called touching and
//! GJK/EPA did not.)

mod common;
mod task_support;

use common::nut_arm;
use nutarm_core::algo::rng::SplitMix64;
use nutarm_core::collision::{collides, contacts, distance, CollisionOptions};
use nutarm_core::geometry::Shape;
use nutarm_core::lie::{norm, Se3, Vec3};
use nutarm_core::scene::{Nut, Obstacle, Scene};
use nutarm_core::task::{approach_postures, check_tasks, feasibility_batch, TaskOptions};
use task_support::{floor, geometry, obstacle};

/// A seeded generator of uniform numbers in [0, 1) (SplitMix64).
struct Rng(SplitMix64);

impl Rng {
    fn next(&mut self) -> f64 {
        self.0.next_f64()
    }

    fn range(&mut self, lo: f64, hi: f64) -> f64 {
        self.0.uniform(lo, hi)
    }

    /// A uniform unit vector.
    fn direction(&mut self) -> Vec3 {
        let (u, v) = (
            self.range(-1.0, 1.0),
            self.range(0.0, std::f64::consts::TAU),
        );
        let s = (1.0 - u * u).sqrt();
        [s * v.cos(), s * v.sin(), u]
    }

    /// A nut within reach, facing roughly away from the base so that many are feasible.
    fn nut(&mut self) -> Nut {
        let (r, yaw, z) = (
            self.range(0.6, 2.0),
            self.range(-3.1, 3.1),
            self.range(0.1, 1.5),
        );
        let mut n = Nut::new("n", [r * yaw.cos(), r * yaw.sin(), z], self.direction());
        n.tolerance = self.range(0.2, 1.5);
        n.torque = self.range(0.0, 30.0);
        n
    }
}

const SCENE_ONLY: CollisionOptions = CollisionOptions {
    self_collision: false,
    check_base: false,
};

fn add(v: Vec3, s: f64, d: Vec3) -> Vec3 {
    std::array::from_fn(|i| v[i] + s * d[i])
}

/// The least distance from `scene` to the robot over `path`, and where it is.
fn nearest(model: &nutarm_core::Model, path: &[Vec<f64>], scene: &Scene) -> (f64, usize) {
    let g = geometry(model);
    path.iter()
        .map(|q| distance(model, &g, scene, q, SCENE_ONLY).unwrap())
        .enumerate()
        .fold(
            (f64::INFINITY, 0),
            |best, (k, d)| if d < best.0 { (d, k) } else { best },
        )
}

/// The plane with outward normal `n` tangent to the robot over `path` (at its lowest
/// point along n over every posture), moved `nudge` m further in; and the posture it
/// touches.
fn tangent_plane(
    model: &nutarm_core::Model,
    path: &[Vec<f64>],
    n: Vec3,
    nudge: f64,
) -> (Obstacle, usize) {
    let plane = |at: Vec3| {
        let shape = Shape::HalfSpace { normal: n };
        obstacle("graze", shape, Se3::from_translation(at))
    };
    // 10 m below the robot along n, then up by the gap the query measures.
    let far = add([0.0; 3], -10.0, n);
    let probe = Scene::new(vec![plane(far)], vec![]).unwrap();
    let (gap, k) = nearest(model, path, &probe);
    (plane(add(far, gap + nudge, n)), k)
}

/// A sphere of `radius` moved from `from` along its witness line onto the robot at the
/// posture of `path` nearest to it, then `nudge` m further in; and that posture.
fn tangent_sphere(
    model: &nutarm_core::Model,
    path: &[Vec<f64>],
    from: Vec3,
    radius: f64,
    nudge: f64,
) -> Option<(Obstacle, usize)> {
    let g = geometry(model);
    let sphere = |at: Vec3| obstacle("graze", Shape::Sphere { radius }, Se3::from_translation(at));
    let probe = Scene::new(vec![sphere(from)], vec![]).unwrap();
    let (_, k) = nearest(model, path, &probe);
    let near = contacts(model, &g, &probe, &path[k], SCENE_ONLY, 10.0).unwrap();
    let c = near.first()?;
    let line: Vec3 = std::array::from_fn(|i| c.on_other[i] - c.on_shape[i]);
    let len = norm(line);
    (c.distance > 0.0 && len > 0.0).then(|| {
        let towards = line.map(|x| -x / len);
        (sphere(add(from, c.distance + nudge, towards)), k)
    })
}

#[test]
fn verdicts_equal_the_full_check_on_grazing_contacts() {
    let model = nut_arm();
    let g = geometry(&model);
    let opts = TaskOptions::default();
    let mut rng = Rng(SplitMix64::new(20261221));
    let (mut cases, mut feasible, mut infeasible, mut parted) = (0, 0, 0, 0);
    for _ in 0..3000 {
        let nut = rng.nut();
        let base = Scene::new(vec![floor()], vec![]).unwrap();
        let Some(path) = approach_postures(&model, &g, &base, &nut, &opts)
            .unwrap()
            .postures
        else {
            continue;
        };
        // The seat alone, or the whole approach.
        let path = if rng.next() < 0.3 {
            &path[..1]
        } else {
            &path[..]
        };
        let (n, from, radius) = (rng.direction(), rng.direction(), rng.range(0.02, 0.3));
        let from = add(q_centre(&model, &path[0]), 1.5, from);
        let plane = rng.next() < 0.5;
        for nudge in [-1e-12, -1e-15, 0.0, 1e-15, 1e-12] {
            let made = if plane {
                Some(tangent_plane(&model, path, n, nudge))
            } else {
                tangent_sphere(&model, path, from, radius, nudge)
            };
            let Some((graze, k)) = made else {
                continue;
            };
            let q = &path[k];
            let scene = Scene::new(vec![floor(), graze], vec![]).unwrap();
            let full = check_tasks(&model, &g, &scene, std::slice::from_ref(&nut), &opts).unwrap();
            let verdict =
                feasibility_batch(&model, &g, &scene, std::slice::from_ref(&nut), &opts).unwrap();
            let r = &full[0];
            let expected = r.feasible().then(|| r.best().unwrap().efforts.clone());
            assert_eq!(
                expected,
                verdict[0],
                "nut {nut:?}, posture {k}, nudge {nudge}: {:?}",
                r.failures()
            );
            cases += 1;
            if r.feasible() {
                feasible += 1;
            } else {
                infeasible += 1;
            }
            // The yes/no test against GJK/EPA's witness at the posture grazed.
            let touches = collides(&model, &g, &scene, q, SCENE_ONLY).unwrap();
            let met = !contacts(&model, &g, &scene, q, SCENE_ONLY, 0.0)
                .unwrap()
                .is_empty();
            if touches != met {
                parted += 1;
            }
        }
    }
    println!(
        "{cases} scenes: {feasible} feasible, {infeasible} not; {parted} where the tests part"
    );
    // Both verdicts occur, and the construction does reach the contacts in question.
    assert!(
        cases > 200 && feasible > 20 && infeasible > 20,
        "{cases} {feasible} {infeasible}"
    );
    assert!(
        parted > 0,
        "no grazing contact where the two tests disagree"
    );
}

/// Roughly the middle of the robot at `q`: the tool point's half way from the base.
fn q_centre(model: &nutarm_core::Model, q: &[f64]) -> Vec3 {
    let tip = nutarm_core::algo::fk(model, q).unwrap().trans;
    tip.map(|x| 0.5 * x)
}
