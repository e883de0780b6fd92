//! How far any point of the robot can move when the joints move from a to b along the
//! straight line in joint space: the bound that sets the edge checker's step count.
//!
//! A point p of the robot moves at ṗ = Σᵢ (ωᵢ × (p − oᵢ) + vᵢ) q̇ᵢ, where oᵢ is a point of
//! joint i's axis. So |Δp| ≤ Σᵢ wᵢ |Δqᵢ| along the segment, with
//! - revolute i: wᵢ = the largest |p − oᵢ| over every point p of the geometry moved by
//!   joint i and every q within the limits (bounded below by the chain: the hops from
//!   joint to joint, at the prismatic joints' furthest extension, plus each shape's
//!   radius about its link origin: the triangle inequality);
//! - prismatic i: wᵢ = 1 (every point beyond it moves by Δd);
//! - helical i: the revolute weight plus |pitch|.
//!
//! The bound is conservative (a point never moves further than it says) and cheap.

use crate::error::{Error, ModelError, Result};
use crate::geometry::{RobotGeometry, Shape};
use crate::lie::{dot, norm, vec_sub, Se3, Vec3};
use crate::model::{JointKind, Model};

/// What `MotionBound::rates` writes: per shape, `rates`; per shape and joint, `chain`;
/// `axes` is its scratch (kept, so that a walk's steps do not allocate).
#[derive(Clone, Debug, Default)]
pub(crate) struct Rates {
    pub rates: Vec<(f64, f64)>,
    pub chain: Vec<(f64, f64)>,
    axes: Vec<(Vec3, f64)>,
}

/// Per-joint weights wᵢ (m per rad or m per m) of the motion bound.
#[derive(Clone, Debug, PartialEq)]
pub struct MotionBound {
    weights: Vec<f64>,
    /// Each robot shape's radius about its own frame's origin (for `step_from`).
    radii: Vec<f64>,
}

/// The largest distance from the shape's link origin to any point of the shape.
fn shape_radius(shape: &Shape, placement: &Se3) -> f64 {
    let centre = norm(placement.trans);
    let far = |points: &mut dyn Iterator<Item = &[f64; 3]>| {
        points
            .map(|p| norm(placement.act_point(*p)))
            .fold(0.0, f64::max)
    };
    match shape {
        Shape::Box { size } => centre + norm(*size) / 2.0,
        Shape::Sphere { radius } => centre + radius,
        Shape::Cylinder { radius, length } => centre + radius.hypot(length / 2.0),
        Shape::Capsule { a, b, radius } => far(&mut [a, b].into_iter()) + radius,
        Shape::ConvexHull { points } => far(&mut points.iter()),
        Shape::Mesh { vertices, .. } => far(&mut vertices.iter()),
        // Robot geometry refuses half-spaces (they are unbounded).
        Shape::HalfSpace { .. } => f64::INFINITY,
    }
}

impl MotionBound {
    /// The bound for `model` carrying `geometry`; fails where a weight is infinite (a
    /// prismatic joint without limits before some shape).
    pub fn new(model: &Model, geometry: &RobotGeometry) -> Result<MotionBound> {
        geometry.check_model(model)?;
        let joints = model.joints();
        let n = joints.len();
        // hop[j]: the largest distance from joint j's axis origin (link j + 1's origin,
        // for revolute j) to joint j + 1's: its placement, plus the travel of joint
        // j + 1 when that joint slides its own frame.
        let travel = |j: usize| {
            let [lo, hi] = joints[j].limits;
            let reach = lo.abs().max(hi.abs());
            match joints[j].kind {
                JointKind::Revolute => 0.0,
                JointKind::Prismatic => reach,
                JointKind::Helical { pitch } => pitch.abs() * reach,
            }
        };
        let hop: Vec<f64> = (0..n)
            .map(|j| {
                if j + 1 < n {
                    norm(joints[j + 1].placement.trans) + travel(j + 1)
                } else {
                    0.0
                }
            })
            .collect();
        // radius[k]: the largest shape radius on geometry link k (link k is moved by
        // joint k − 1).
        let mut radius = vec![f64::NEG_INFINITY; n + 1];
        for s in geometry.shapes() {
            radius[s.link] = radius[s.link].max(shape_radius(&s.shape, &s.placement));
        }
        let mut weights = Vec::with_capacity(n);
        for (i, joint) in joints.iter().enumerate() {
            // Links i + 1 ..= n move with joint i; the hop sum from link i + 1 to link k.
            let mut far: f64 = 0.0;
            let mut hops = 0.0;
            for k in i + 1..=n {
                far = far.max(hops + radius[k]);
                hops += hop[k - 1];
            }
            let w = match joint.kind {
                JointKind::Revolute => far,
                JointKind::Prismatic => 1.0,
                JointKind::Helical { pitch } => far + pitch.abs(),
            };
            if !w.is_finite() {
                return Err(Error::Model(ModelError::UnboundedMotion {
                    index: i,
                    joint: joint.name.clone(),
                    bound: w,
                }));
            }
            weights.push(w);
        }
        let radii = geometry
            .shapes()
            .iter()
            .map(|s| shape_radius(&s.shape, &Se3::IDENTITY))
            .collect();
        Ok(MotionBound { weights, radii })
    }

    /// How fast each robot shape can move along the edge a → b from `q` (a point of
    /// it, its link frames `frames`): `rates[k] = (A, R)` such that no point of shape k
    /// moves more than s A / (1 − s R) over the fraction s of δ = b − a from `q`; the
    /// bound taken at `q`, per shape, instead of over the whole joint box, so steps are
    /// longer where the arm is folded, the slider retracted, or the pair near contact
    /// sits low on the chain.
    ///
    /// A revolute joint i moves a point p of shape k at |ωᵢ × (p − oᵢ)| ≤ Lᵢₖ + Bₖ per
    /// unit of Δqᵢ along the step, where Lᵢₖ is the farthest shape k reaches from the
    /// joint's axis at `q` (the centre's distance to the axis line + the shape's radius)
    /// and Bₖ the step's bound for shape k (only the joints after i, which move shape k
    /// by at most Bₖ, change p's distance to the axis). So Bₖ ≤ s Σ_rev |δᵢ| (Lᵢₖ +
    /// Bₖ) + s Σ_pris |δᵢ| over the joints before shape k's link, i.e. Bₖ ≤ s A / (1 −
    /// s R) with A = Σ_rev |δᵢ| Lᵢₖ + Σ_pris |δᵢ| and R = Σ_rev |δᵢ|.
    ///
    /// `chain` receives the same sums over the first m joints only, per shape and m =
    /// 0 ..= dof (shape k's at k (dof + 1) + m): shape k's motion relative to link m's
    /// frame is bounded by the sums over joints m .. link(k) (`relative`), the same
    /// argument in that frame, which is what a self pair's distance depends on.
    pub(crate) fn rates(
        &self,
        model: &Model,
        geometry: &RobotGeometry,
        frames: &[Se3],
        delta: impl Fn(usize) -> f64,
        out: &mut Rates,
    ) {
        let Rates { rates, chain, axes } = out;
        let n = model.dof();
        rates.clear();
        chain.clear();
        Self::axes_into(model, frames, delta, axes);
        for (shape, rad) in geometry.shapes().iter().zip(&self.radii) {
            let centre = frames[shape.link].act_point(shape.placement.trans);
            let at = chain.len();
            chain.resize(at + n + 1, (0.0, 0.0));
            Self::chain_into(
                model,
                frames,
                axes,
                centre,
                shape.link,
                *rad,
                &mut chain[at..],
            );
            rates.push(chain[at + n]);
        }
    }

    /// Each joint's axis in the base frame (through frames[i + 1]'s origin) and |δᵢ|
    /// along the step, into `axes`: what `chain_into` reads.
    pub(crate) fn axes_into(
        model: &Model,
        frames: &[Se3],
        delta: impl Fn(usize) -> f64,
        axes: &mut Vec<(Vec3, f64)>,
    ) {
        axes.clear();
        axes.extend(
            model
                .joints()
                .iter()
                .enumerate()
                .map(|(i, j)| (frames[i + 1].act_vector(j.axis), delta(i).abs())),
        );
    }

    /// `rates`' sums (A, R) for the points within `rad` of `centre` (base frame) on
    /// link `link`, over the first m joints for m = 0 ..= dof, into `out` (dof + 1
    /// long): `chain`'s row for one shape (see `rates`).
    pub(crate) fn chain_into(
        model: &Model,
        frames: &[Se3],
        axes: &[(Vec3, f64)],
        centre: Vec3,
        link: usize,
        rad: f64,
        out: &mut [(f64, f64)],
    ) {
        let (mut a, mut r) = (0.0, 0.0);
        out[0] = (0.0, 0.0);
        for (i, joint) in model.joints().iter().enumerate() {
            let (axis, d) = axes[i];
            if i < link && d != 0.0 {
                let lever = || {
                    let v = vec_sub(centre, frames[i + 1].trans);
                    let along = dot(v, axis);
                    (dot(v, v) - along * along).max(0.0).sqrt() + rad
                };
                match joint.kind {
                    JointKind::Prismatic => a += d,
                    JointKind::Revolute => {
                        a += d * lever();
                        r += d;
                    }
                    JointKind::Helical { pitch } => {
                        a += d * (lever() + pitch.abs());
                        r += d;
                    }
                }
            }
            out[i + 1] = (a, r);
        }
    }

    /// The (A, R) of shape `k` (on link `link_k`) relative to link `m` ≤ `link_k`,
    /// from `rates`' `chain`.
    pub(crate) fn relative(
        chain: &[(f64, f64)],
        dof: usize,
        k: usize,
        link_k: usize,
        m: usize,
    ) -> (f64, f64) {
        let row = &chain[k * (dof + 1)..(k + 1) * (dof + 1)];
        let (hi, lo) = (row[link_k], row[m.min(link_k)]);
        (hi.0 - lo.0, hi.1 - lo.1)
    }

    /// The bound on the motion of each shape's centre (its placement's origin) only,
    /// for clearances measured from the centres (the sphere path's: a sphere's
    /// clearance is its centre's distance less its radius, so it shrinks by at most
    /// the centre's motion). Each sphere's levers lose its radius. The sweep's
    /// weights are unchanged.
    pub(crate) fn centred(mut self) -> MotionBound {
        self.radii.iter_mut().for_each(|r| *r = 0.0);
        self
    }

    /// wᵢ per joint: metres of point motion per radian (or metre) of joint motion.
    pub fn weights(&self) -> &[f64] {
        &self.weights
    }

    /// The bound Σᵢ wᵢ |bᵢ − aᵢ| on how far any robot point moves from a to b.
    pub fn sweep(&self, a: &[f64], b: &[f64]) -> f64 {
        self.weights
            .iter()
            .zip(a.iter().zip(b))
            .map(|(w, (x, y))| w * (y - x).abs())
            .sum()
    }
}

#[cfg(test)]
mod tests;
