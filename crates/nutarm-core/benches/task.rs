//! Timings of the nut task in the core: one `check_task` for the nut arm in the
//! 20-obstacle benchmark scene (approach included), `check_tasks` on 100,000 random nuts
//! there (rayon), and one `check_task` for the Panda by numeric IK, with a capsule per
//! link (the core reads no URDF collision geometry yet) and self-collision off. The
//! Panda's URDF is read from $NUTARM_PANDA_URDF (example-robot-data's panda.urdf), its
//! chain to panda_hand_tcp; the row is skipped without it.
//! `cargo bench -p nutarm-core --bench task` prints medians of several repeats.

mod common;

use common::{median_seconds, REPEATS};
use std::hint::black_box;
use std::time::{Duration, Instant};

use nutarm_core::algo::fk_frames;
use nutarm_core::algo::rng::SplitMix64;
use nutarm_core::build::{nut_arm, urdf, NutArmParams};
use nutarm_core::build::{nut_arm_geometry, NutArmRadii};
use nutarm_core::collision::CollisionOptions;
use nutarm_core::geometry::{LinkShape, RobotGeometry, Shape};
use nutarm_core::lie::Se3;
use nutarm_core::scene::{parse_scene, Nut, Scene};
use nutarm_core::task::{check_task, check_tasks, TaskOptions};
use nutarm_core::Model;

const MIN_REPEAT: Duration = Duration::from_millis(200);

/// Median time of one call of `f` (s), printed in µs.
fn time(name: &str, f: impl FnMut()) -> f64 {
    let median = median_seconds(MIN_REPEAT, f);
    println!("{name:52} {:>12.1} µs  (median of {REPEATS})", median * 1e6);
    median
}

/// A seeded generator of uniform numbers in [0, 1) (SplitMix64).
struct Rng(SplitMix64);

impl Rng {
    fn next(&mut self) -> f64 {
        self.0.next_f64()
    }

    /// A nut within 0.4–2.4 m of the base axis, 0–1.6 m up, along a uniform axis.
    fn nut(&mut self, k: usize) -> Nut {
        let (r, a, z) = (
            0.4 + 2.0 * self.next(),
            std::f64::consts::TAU * self.next(),
            1.6 * self.next(),
        );
        let (u, v) = (2.0 * self.next() - 1.0, std::f64::consts::TAU * self.next());
        let s = (1.0 - u * u).sqrt();
        let mut n = Nut::new(
            &k.to_string(),
            [r * a.cos(), r * a.sin(), z],
            [s * v.cos(), s * v.sin(), u],
        );
        n.tolerance = 15f64.to_radians();
        n
    }
}

/// A capsule on each moving link from its origin to the next joint's (or the tool's).
fn capsules(model: &Model, radius: f64) -> RobotGeometry {
    let n = model.dof();
    let mut frames = vec![Se3::IDENTITY; n + 1];
    fk_frames(model, &vec![0.0; n], &mut frames).unwrap();
    let shapes = (0..n)
        .map(|k| {
            let b = frames[k].inverse().act_point(frames[k + 1].trans);
            LinkShape {
                name: format!("link{}", k + 1),
                link: k + 1,
                placement: Se3::IDENTITY,
                shape: Shape::Capsule {
                    a: [0.0; 3],
                    b,
                    radius,
                },
            }
        })
        .collect();
    let names = (0..=n).map(|k| format!("link{k}")).collect();
    RobotGeometry::new(model, names, shapes).unwrap()
}

fn main() {
    let model = nut_arm(&NutArmParams::default()).unwrap();
    let geometry =
        nut_arm_geometry(&model, &NutArmParams::default(), &NutArmRadii::default()).unwrap();
    let path = concat!(env!("CARGO_MANIFEST_DIR"), "/../../scenes/bench20.toml");
    let scene = parse_scene(&std::fs::read_to_string(path).unwrap(), &()).unwrap();
    let opts = TaskOptions::default();
    let mut rng = Rng(SplitMix64::new(20261215));
    let nut = (0..)
        .map(|k| rng.nut(k))
        .find(|n| {
            check_task(&model, &geometry, &scene, n, &opts)
                .unwrap()
                .feasible()
        })
        .unwrap();
    time("check_task, nut arm, 20 obstacles", || {
        black_box(check_task(&model, &geometry, &scene, &nut, &opts).unwrap());
    });
    let nuts: Vec<Nut> = (0..100_000).map(|k| rng.nut(k)).collect();
    let start = Instant::now();
    let results = check_tasks(&model, &geometry, &scene, &nuts, &opts).unwrap();
    let seconds = start.elapsed().as_secs_f64();
    let feasible = results.iter().filter(|r| r.feasible()).count();
    println!(
        "check_tasks, 100,000 random nuts: {seconds:.3} s, {:.0} nuts/s ({feasible} feasible)",
        1e5 / seconds
    );
    let Ok(panda) = std::env::var("NUTARM_PANDA_URDF") else {
        println!("Panda: set NUTARM_PANDA_URDF to example-robot-data's panda.urdf");
        return;
    };
    let chain = urdf::UrdfChain {
        base: None,
        tip: Some("panda_hand_tcp".into()),
    };
    let model = urdf::from_urdf(&std::fs::read_to_string(panda).unwrap(), &chain).unwrap();
    let geometry = capsules(&model, 0.04);
    let floor = Scene::new(vec![], vec![]).unwrap();
    let opts = TaskOptions {
        tool_axis: [0.0, 0.0, 1.0],
        collision: CollisionOptions {
            self_collision: false,
            check_base: false,
        },
        ..TaskOptions::default()
    };
    let nut = Nut::new("panda", [0.5, 0.1, 0.3], [0.0, 0.0, 1.0]);
    let r = check_task(&model, &geometry, &floor, &nut, &opts).unwrap();
    println!(
        "Panda nut: feasible {} ({} candidates)",
        r.feasible(),
        r.candidates.len()
    );
    time("check_task, Panda (numeric IK, approach included)", || {
        black_box(check_task(&model, &geometry, &floor, &nut, &opts).unwrap());
    });
}
