//! The inversion that prunes (base pose, nut) pairs before the task check, and the
//! yaw symmetry that lets one yaw stand for all.

use std::f64::consts::TAU;

use crate::algo::capability::best_cosine;
use crate::algo::ik::rrpr::RrprGeometry;
use crate::geometry::{RobotGeometry, Shape};
use crate::lie::{dot, Se3};
use crate::model::{JointKind, Model};
use crate::scene::Nut;
use crate::task::TaskOptions;

/// Slack on the cosine so that rounding never prunes a pair the check accepts.
const COSINE_SLACK: f64 = 1e-9;

/// The capability test of the nut arm's family, asked of a nut seen from a base pose;
/// for other chains, nothing is pruned.
pub(super) struct Inversion {
    closed_form: Option<RrprGeometry>,
}

impl Inversion {
    /// The closed form where the task check uses it (the same condition as its solver).
    pub(super) fn new(home: &Model, options: &TaskOptions) -> Inversion {
        let a = options.tool_axis;
        let along_x = (a[0] - 1.0).abs() < 1e-12 && a[1] == 0.0 && a[2] == 0.0;
        let closed_form = (options.closed_form && along_x)
            .then(|| RrprGeometry::from_model(home).ok())
            .flatten();
        Inversion { closed_form }
    }

    /// Whether the closed form decides postures (then a yaw turns no verdict).
    pub(super) fn closed_form(&self) -> bool {
        self.closed_form.is_some()
    }

    /// Whether the task check could find `nut` feasible with the base at the pose
    /// whose inverse is `base_t_world`: false only when the nut is out of reach or no
    /// pitch the limits allow brings the tool axis within the nut's tolerance, the
    /// capability map's test (`capability::best_cosine`) on the exact pitch arcs.
    pub(super) fn keeps(&self, base_t_world: &Se3, nut: &Nut) -> bool {
        let Some(g) = &self.closed_form else {
            return true;
        };
        let p = base_t_world.act_point(nut.position);
        if p[0].hypot(p[1]) <= 1e-9 {
            return true; // on the base axis the yaw is free: leave it to the check
        }
        let d = base_t_world.act_vector(nut.axis.map(|c| -c));
        let Ok(family) = g.family(p, None) else {
            return true;
        };
        if family.reason.is_some() && family.branches.iter().all(|b| b.pitch_intervals.is_empty()) {
            return false;
        }
        let yaw = family.branches[0].yaw;
        let e_r = [yaw.cos(), yaw.sin(), 0.0];
        let arcs: Vec<[f64; 2]> = family
            .branches
            .iter()
            .flat_map(|b| b.pitch_intervals.iter().copied())
            .collect();
        let limit = (nut.tolerance + 1e-9).min(std::f64::consts::PI).cos();
        best_cosine(&arcs, dot(d, e_r), d[2]) >= limit - COSINE_SLACK
    }
}

/// Whether every base yaw gives the same verdicts: the first joint turns a full circle
/// about the base's z axis through its origin (so a yawed base and the joint turned
/// back place every moving link alike), and the base link's shapes, where they meet
/// anything, are round about that axis.
pub fn yaw_symmetric(home: &Model, geometry: &RobotGeometry, options: &TaskOptions) -> bool {
    let Some(first) = home.joints().first() else {
        return false;
    };
    let about_z = first.kind == JointKind::Revolute
        && first.placement.trans[0] == 0.0
        && first.placement.trans[1] == 0.0
        && first.placement.act_vector(first.axis) == [0.0, 0.0, 1.0];
    let [lo, hi] = first.limits;
    if !(about_z && hi - lo >= TAU - 1e-9) {
        return false;
    }
    let base_meets = options.collision.check_base || options.collision.self_collision;
    !base_meets
        || geometry
            .shapes()
            .iter()
            .filter(|s| s.link == 0)
            .all(|s| round_about_z(&s.shape, &s.placement))
}

/// Whether `shape` at `pose` is unchanged by any turn about the z axis.
fn round_about_z(shape: &Shape, pose: &Se3) -> bool {
    let centred = pose.trans[0] == 0.0 && pose.trans[1] == 0.0;
    let on_axis = |p: [f64; 3]| {
        let w = pose.act_point(p);
        w[0] == 0.0 && w[1] == 0.0
    };
    match shape {
        Shape::Sphere { .. } => centred,
        Shape::Cylinder { .. } => centred && pose.act_vector([0.0, 0.0, 1.0]) == [0.0, 0.0, 1.0],
        Shape::Capsule { a, b, .. } => on_axis(*a) && on_axis(*b),
        _ => false,
    }
}
