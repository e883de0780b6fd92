//! Base placement: for base poses over a floor region and yaws, which nuts the arm
//! can tighten (the full task check), and the best pose.
//!
//! After Vahrenkamp, Asfour and Dillmann ("Robot placement based on reachability
//! inversion", ICRA 2013): instead of asking the task check at every (pose, nut), the
//! capability test is inverted first, per nut, over the base positions (`prune`), and
//! only the pairs it leaves are decided by the task check. For the nut arm's family
//! the inversion is exact (the capability map's own test, on the closed form's pitch
//! arcs, with no sampling), so pruning never drops a pair the task check would accept.
//!
//! A pose is ranked by the number of feasible nuts, then the worst margin ratio over
//! them (the smallest of their `margin_ratio`s, larger first), then the smallest
//! clearance along their approaches (larger first), then grid order (yaw, y, x).

mod prune;

use std::f64::consts::TAU;

use rayon::prelude::*;

use crate::error::{check_finite, Error, Result};
use crate::geometry::RobotGeometry;
use crate::lie::Se3;
use crate::model::Model;
use crate::scene::{Nut, Scene};
use crate::task::{Context, TaskOptions};

pub use prune::yaw_symmetric;

/// Where and how finely to search.
#[derive(Clone, Debug, PartialEq)]
pub struct PlaceOptions {
    /// The floor region [x0, x1, y0, y1] of base positions, m (world frame).
    pub region: [f64; 4],
    /// The height of the base origin, m.
    pub z: f64,
    /// Grid spacing in x and y, m.
    pub resolution: f64,
    /// Base yaws, evenly over the full turn from 0.
    pub yaws: usize,
    pub task: TaskOptions,
}

impl Default for PlaceOptions {
    fn default() -> Self {
        PlaceOptions {
            region: [-0.5, 0.5, -0.5, 0.5],
            z: 0.0,
            resolution: 0.02,
            yaws: 36,
            task: TaskOptions::default(),
        }
    }
}

/// More base poses than this is a mistake of units, not a search.
const MAX_POSES: usize = 20_000_000;

/// How one base pose scores.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct PoseScore {
    /// Feasible nuts.
    pub count: usize,
    /// The smallest margin ratio over the feasible nuts (−∞ with none).
    pub worst_margin_ratio: f64,
    /// The smallest approach clearance over the feasible nuts, m (−∞ with none).
    pub clearance: f64,
}

impl PoseScore {
    const NONE: PoseScore = PoseScore {
        count: 0,
        worst_margin_ratio: f64::NEG_INFINITY,
        clearance: f64::NEG_INFINITY,
    };

    /// Whether `self` ranks above `other` (a tie is not better: grid order decides).
    fn better(&self, other: &PoseScore) -> bool {
        self.count
            .cmp(&other.count)
            .then(self.worst_margin_ratio.total_cmp(&other.worst_margin_ratio))
            .then(self.clearance.total_cmp(&other.clearance))
            .is_gt()
    }
}

/// The answer: the grid, every pose's verdicts, the best pose.
#[derive(Clone, Debug, PartialEq)]
pub struct Placement {
    /// Grid positions, m.
    pub x: Vec<f64>,
    pub y: Vec<f64>,
    /// Base yaws, rad.
    pub yaws: Vec<f64>,
    /// Row-major (yaw, y, x, nut): whether the task check finds the nut feasible with
    /// the base there.
    pub feasible: Vec<bool>,
    /// Row-major (yaw, y, x): each pose's score.
    pub scores: Vec<PoseScore>,
    pub nuts: usize,
    /// world_T_base of the best pose.
    pub best: Se3,
    /// Its grid index (yaw, y, x).
    pub best_index: [usize; 3],
    /// The per-(pose, nut) task checks run.
    pub task_checks: usize,
    /// The pairs the inversion left for the task check, before the yaw symmetry.
    pub candidates: usize,
    /// Poses × nuts: the task checks of a brute-force search.
    pub brute_force: usize,
    /// Whether the yaws were decided once (a full-turn yaw joint about the base z
    /// axis and a base that looks the same at every yaw make every yaw alike).
    pub yaw_symmetric: bool,
}

impl Placement {
    pub fn best_score(&self) -> PoseScore {
        let [k, j, i] = self.best_index;
        self.scores[(k * self.y.len() + j) * self.x.len() + i]
    }

    /// The nuts' verdicts at the best pose, in their order.
    pub fn best_feasible(&self) -> &[bool] {
        let [k, j, i] = self.best_index;
        let at = ((k * self.y.len() + j) * self.x.len() + i) * self.nuts;
        &self.feasible[at..at + self.nuts]
    }
}

/// world_T_base at (x, y, z) turned `yaw` about +z.
pub fn base_pose(x: f64, y: f64, z: f64, yaw: f64) -> Se3 {
    Se3::from_rpy([x, y, z], [0.0, 0.0, yaw])
}

/// Points from `a` to `b` every `step`, `a` and (within rounding) `b` included.
fn grid(a: f64, b: f64, step: f64) -> Vec<f64> {
    let n = ((b - a) / step + 1e-9).floor() as usize + 1;
    (0..n).map(|i| a + i as f64 * step).collect()
}

fn check_options(o: &PlaceOptions) -> Result<()> {
    check_finite("region", &o.region)?;
    check_finite("z", &[o.z])?;
    let [x0, x1, y0, y1] = o.region;
    for (name, lo, hi) in [("x", x0, x1), ("y", y0, y1)] {
        if hi <= lo {
            return Err(Error::InvalidValue {
                name: "region".into(),
                value: hi - lo,
                expected: format!(
                    "a region of positive size: its {name} range [{lo}, {hi}] is {} m wide",
                    hi - lo
                ),
            });
        }
    }
    if !(o.resolution.is_finite() && o.resolution > 0.0) {
        return Err(Error::InvalidValue {
            name: "resolution".into(),
            value: o.resolution,
            expected: "a positive grid spacing in metres".into(),
        });
    }
    let cells = ((x1 - x0) / o.resolution + 1.0) * ((y1 - y0) / o.resolution + 1.0);
    if o.yaws == 0 || cells * o.yaws as f64 > MAX_POSES as f64 {
        return Err(Error::InvalidValue {
            name: "yaws".into(),
            value: o.yaws as f64,
            expected: format!(
                "at least 1 yaw, and at most {MAX_POSES} poses ({cells:.0} positions here)"
            ),
        });
    }
    Ok(())
}

/// Every base pose of the region and yaws, scored by the task check on `nuts`.
pub fn place(
    model: &Model,
    geometry: &RobotGeometry,
    scene: &Scene,
    nuts: &[Nut],
    options: &PlaceOptions,
) -> Result<Placement> {
    check_options(options)?;
    let nuts: Vec<Nut> = nuts
        .iter()
        .map(|n| n.clone().checked())
        .collect::<Result<_>>()?;
    let home = model.unmounted();
    let ctx = Context::new(&home, geometry, scene, &options.task)?;
    let [x0, x1, y0, y1] = options.region;
    let (x, y) = (
        grid(x0, x1, options.resolution),
        grid(y0, y1, options.resolution),
    );
    let yaws: Vec<f64> = (0..options.yaws)
        .map(|k| k as f64 * TAU / options.yaws as f64)
        .collect();
    let (nx, ny, nn) = (x.len(), y.len(), nuts.len());
    let inversion = prune::Inversion::new(&home, &options.task);
    // Per position (y, x), per nut: whether the inversion leaves the pair. The nut
    // arm's test is the same at every yaw (the yaw joint turns the plane onto the nut).
    let keep: Vec<bool> = (0..ny * nx)
        .into_par_iter()
        .flat_map_iter(|c| {
            let pose = base_pose(x[c % nx], y[c / nx], options.z, 0.0);
            let inv = pose.inverse();
            let inversion = &inversion;
            nuts.iter().map(move |n| inversion.keeps(&inv, n))
        })
        .collect();
    let symmetric = inversion.closed_form() && yaw_symmetric(&home, geometry, &options.task);
    let decided = if symmetric { 1 } else { yaws.len() };
    let cells: Vec<(usize, usize)> = (0..decided)
        .flat_map(|k| (0..ny * nx).map(move |c| (k, c)))
        .filter(|&(_, c)| keep[c * nn..(c + 1) * nn].iter().any(|&b| b))
        .collect();
    let checked: Vec<(usize, Vec<bool>, PoseScore, usize)> = cells
        .par_iter()
        .map(|&(k, c)| {
            let pose = base_pose(x[c % nx], y[c / nx], options.z, yaws[k]);
            let mounted = home.clone().with_base(&pose)?;
            let here = ctx.remount(&mounted);
            let mut flags = vec![false; nn];
            let mut score = PoseScore::NONE;
            let mut runs = 0;
            let mut scratch = crate::collision::Deepest::default();
            for (m, nut) in nuts.iter().enumerate() {
                if !keep[c * nn + m] {
                    continue;
                }
                runs += 1;
                if let Some(f) = here.verdict(nut, &mut scratch)? {
                    flags[m] = true;
                    score = PoseScore {
                        count: score.count + 1,
                        worst_margin_ratio: if score.count == 0 {
                            f.margin_ratio
                        } else {
                            score.worst_margin_ratio.min(f.margin_ratio)
                        },
                        clearance: if score.count == 0 {
                            f.approach_clearance
                        } else {
                            score.clearance.min(f.approach_clearance)
                        },
                    };
                }
            }
            Ok((k * ny * nx + c, flags, score, runs))
        })
        .collect::<Result<_>>()?;
    let poses = yaws.len() * ny * nx;
    let mut feasible = vec![false; poses * nn];
    let mut scores = vec![PoseScore::NONE; poses];
    let mut task_checks = 0;
    for (at, flags, score, runs) in checked {
        task_checks += runs;
        // With the yaw symmetry, what yaw 0 found holds at every yaw.
        for k in 0..(yaws.len() / decided) {
            let p = at + k * ny * nx;
            feasible[p * nn..(p + 1) * nn].copy_from_slice(&flags);
            scores[p] = score;
        }
    }
    let mut best = 0;
    for (p, s) in scores.iter().enumerate() {
        if s.better(&scores[best]) {
            best = p;
        }
    }
    let best_index = [best / (ny * nx), (best / nx) % ny, best % nx];
    let [k, j, i] = best_index;
    Ok(Placement {
        best: base_pose(x[i], y[j], options.z, yaws[k]),
        best_index,
        task_checks,
        candidates: keep.iter().filter(|&&b| b).count() * yaws.len(),
        brute_force: poses * nn,
        yaw_symmetric: symmetric,
        x,
        y,
        yaws,
        feasible,
        scores,
        nuts: nn,
    })
}
