//! Capability maps (Zacharias, Borst and Hirzinger, "Capturing robot workspace structure:
//! representing robot capabilities", IROS 2007): at each point of a grid, the fraction
//! of bolt directions, sampled uniformly on the sphere, that the socket can take there.
//!
//! For the nut arm's family the closed form answers every (point, direction) pair
//! without search. The tool point and the tool axis stay in the vertical plane through
//! the base axis; `RrprGeometry::family` gives, for a point of that plane, the arcs of
//! tool pitch φ (the tool axis u = (cos φ e_r, sin φ)) that the joint limits allow on
//! either branch. A direction `axis` is capable when some allowed φ brings u within
//! `tolerance` of −axis: with t = −axis, cos∠(t, u) = t·e_r cos φ + t_z sin φ, largest
//! at φ* = atan2(t_z, t·e_r) or, outside the arcs, at the nearest arc end.
//!
//! Reduced by the base's yaw symmetry: a yaw joint that turns a full circle makes the
//! map the same in every vertical half-plane, so the grid is (r, z) with r ≥ 0, and a
//! query turns its point and direction onto the half-plane at yaw 0 first.

use std::f64::consts::{PI, TAU};

use rayon::prelude::*;

use crate::algo::ik::rrpr::RrprGeometry;
use crate::error::{check_count, check_finite, Counted, Error, ModelError, Result};
use crate::lie::Vec3;
use crate::model::Model;

/// Settings of a capability map.
#[derive(Clone, Debug, PartialEq)]
pub struct CapabilityOptions {
    /// Grid spacing in r and z, m.
    pub resolution: f64,
    /// Bolt directions sampled on the sphere.
    pub directions: usize,
    /// Largest angle between the tool axis and −axis that counts, rad.
    pub tolerance: f64,
}

impl Default for CapabilityOptions {
    fn default() -> Self {
        CapabilityOptions {
            resolution: 0.02,
            directions: 500,
            tolerance: 0.0,
        }
    }
}

/// The map over the half-plane at yaw 0: cell centres `r` (≥ 0) and `z`, the sampled
/// bolt directions, each cell's capable directions and its index.
#[derive(Clone, Debug, PartialEq)]
pub struct CapabilityMap {
    pub r: Vec<f64>,
    pub z: Vec<f64>,
    /// Unit bolt directions (pointing out of the surface toward the tool).
    pub directions: Vec<Vec3>,
    /// Row-major (z, r, direction): whether the socket can take that direction there.
    pub capable: Vec<bool>,
    /// Row-major (z, r): the fraction of directions capable (the reachability index).
    pub index: Vec<f64>,
    pub options: CapabilityOptions,
}

/// Below this many directions the index says little; above this many a map of a few
/// thousand cells already holds ~10⁹ flags.
const DIRECTIONS: [usize; 2] = [1, 100_000];

/// A yaw range this close to 2π counts as a full turn.
const FULL_TURN_SLACK: f64 = 1e-9;

/// Fibonacci points on the unit sphere: equal-area bands in z, golden-angle steps in
/// azimuth; uniform to O(1/n) in every cap.
pub fn sphere_directions(n: usize) -> Vec<Vec3> {
    let golden = PI * (3.0 - 5f64.sqrt());
    (0..n)
        .map(|i| {
            let z = 1.0 - (2.0 * i as f64 + 1.0) / n as f64;
            let s = (1.0 - z * z).max(0.0).sqrt();
            let a = golden * i as f64;
            [s * a.cos(), s * a.sin(), z]
        })
        .collect()
}

fn check_options(o: &CapabilityOptions) -> Result<()> {
    check_finite("resolution", &[o.resolution])?;
    check_finite("tolerance", &[o.tolerance])?;
    if o.resolution <= 0.0 {
        return Err(Error::InvalidValue {
            name: "resolution".into(),
            value: o.resolution,
            expected: "a positive grid spacing in metres".into(),
        });
    }
    if !(0.0..=PI).contains(&o.tolerance) {
        return Err(Error::InvalidValue {
            name: "tolerance".into(),
            value: o.tolerance,
            expected: "an angle in [0, π] rad".into(),
        });
    }
    if !(DIRECTIONS[0]..=DIRECTIONS[1]).contains(&o.directions) {
        return Err(Error::InvalidValue {
            name: "directions".into(),
            value: o.directions as f64,
            expected: format!("{} to {} directions", DIRECTIONS[0], DIRECTIONS[1]),
        });
    }
    Ok(())
}

/// The largest cos∠(t, u(φ)) over the closed arcs, t = (t_r, t_z) in the plane's axes
/// (the out-of-plane part only scales it); −∞ without arcs.
pub(crate) fn best_cosine(arcs: &[[f64; 2]], t_r: f64, t_z: f64) -> f64 {
    let star = t_z.atan2(t_r);
    let mut best = f64::NEG_INFINITY;
    for &[from, to] in arcs {
        let phi = if from + (star - from).rem_euclid(TAU) <= to {
            star
        } else {
            let gap = |a: f64| ((star - a + PI).rem_euclid(TAU) - PI).abs();
            if gap(from) <= gap(to) {
                from
            } else {
                to
            }
        };
        best = best.max(t_r * phi.cos() + t_z * phi.sin());
    }
    best
}

/// The capability map of a nut-arm-family model whose yaw turns a full circle.
pub fn capability_map(model: &Model, options: &CapabilityOptions) -> Result<CapabilityMap> {
    check_options(options)?;
    let g = RrprGeometry::from_model(model)?;
    let [lo, hi] = g.limits[0];
    if hi - lo < TAU - FULL_TURN_SLACK {
        return Err(Error::Model(ModelError::YawNotFullCircle {
            lower: lo,
            upper: hi,
        }));
    }
    let reach = g.l1 + g.limits[2][1].max(0.0) + g.l3;
    let res = options.resolution;
    let cells = |span: f64| (span / res).ceil().max(1.0) as usize;
    let (nr, nz) = (cells(reach), cells(2.0 * reach));
    if nr.saturating_mul(nz).saturating_mul(options.directions) > 2_000_000_000 {
        return Err(Error::InvalidValue {
            name: "resolution".into(),
            value: res,
            expected: format!(
                "a coarser grid or fewer directions than {}: this makes {nr} × {nz} cells × {} flags",
                options.directions, options.directions
            ),
        });
    }
    let r: Vec<f64> = (0..nr).map(|i| (i as f64 + 0.5) * res).collect();
    let z: Vec<f64> = (0..nz)
        .map(|j| g.l0 - reach + (j as f64 + 0.5) * res)
        .collect();
    let directions = sphere_directions(options.directions);
    let cos_tol = options.tolerance.cos();
    let d = directions.len();
    let rows: Vec<Vec<bool>> = z
        .par_iter()
        .map(|&zc| {
            let mut row = vec![false; nr * d];
            for (i, &rc) in r.iter().enumerate() {
                let family = g.family([rc, 0.0, zc], None)?;
                let arcs: Vec<[f64; 2]> = family
                    .branches
                    .iter()
                    .flat_map(|b| b.pitch_intervals.iter().copied())
                    .collect();
                if arcs.is_empty() {
                    continue;
                }
                for (k, a) in directions.iter().enumerate() {
                    // The tool points along −axis; e_r = +x at yaw 0.
                    row[i * d + k] = best_cosine(&arcs, -a[0], -a[2]) >= cos_tol - 1e-12;
                }
            }
            Ok(row)
        })
        .collect::<Result<_>>()?;
    let capable: Vec<bool> = rows.into_iter().flatten().collect();
    let index = capable
        .chunks_exact(d)
        .map(|c| c.iter().filter(|&&x| x).count() as f64 / d as f64)
        .collect();
    Ok(CapabilityMap {
        r,
        z,
        directions,
        capable,
        index,
        options: options.clone(),
    })
}

impl CapabilityMap {
    /// The cell (z row, r column) holding the point turned onto yaw 0, and the turned
    /// direction; `None` outside the grid.
    fn turn(&self, p: Vec3, axis: Vec3) -> Option<(usize, usize, Vec3)> {
        let rho = p[0].hypot(p[1]);
        let (s, c) = if rho > 0.0 {
            (p[1] / rho, p[0] / rho)
        } else {
            (0.0, 1.0)
        };
        let a = [
            c * axis[0] + s * axis[1],
            -s * axis[0] + c * axis[1],
            axis[2],
        ];
        let res = self.options.resolution;
        let i = (rho / res).floor();
        let j = ((p[2] - (self.z[0] - 0.5 * res)) / res).floor();
        if i < 0.0 || j < 0.0 || i as usize >= self.r.len() || j as usize >= self.z.len() {
            return None;
        }
        Some((j as usize, i as usize, a))
    }

    /// Whether the socket can take `axis` (a bolt direction, normalised here) at `p`, by
    /// the map: the cell holding `p` and the sampled direction nearest `axis`. False
    /// outside the grid (beyond the reach).
    pub fn lookup(&self, p: Vec3, axis: Vec3) -> Result<bool> {
        check_finite("position", &p)?;
        let axis = crate::algo::ik::common::unit_vector("axis", axis)?;
        let Some((j, i, a)) = self.turn(p, axis) else {
            return Ok(false);
        };
        let k = self
            .directions
            .iter()
            .map(|d| d[0] * a[0] + d[1] * a[1] + d[2] * a[2])
            .enumerate()
            .fold(
                (0, f64::NEG_INFINITY),
                |b, (k, x)| if x > b.1 { (k, x) } else { b },
            )
            .0;
        let d = self.directions.len();
        Ok(self.capable[(j * self.r.len() + i) * d + k])
    }

    /// `lookup` over rows of points and axes, on all cores.
    pub fn lookup_batch(&self, points: &[Vec3], axes: &[Vec3]) -> Result<Vec<bool>> {
        check_count(
            "axes",
            axes.len(),
            points.len(),
            Counted::OnePer("position"),
        )?;
        points
            .par_iter()
            .zip(axes)
            .map(|(p, a)| self.lookup(*p, *a))
            .collect()
    }
}
