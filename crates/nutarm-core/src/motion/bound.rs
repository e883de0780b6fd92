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
use crate::lie::{norm, Se3};
use crate::model::{JointKind, Model};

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

    /// The largest fraction of the edge a → b that can be walked from `q` (a point of
    /// it) with no robot point moving more than `room`: the bound taken at `q` instead
    /// of over the whole joint box, so steps are longer where the arm is folded or the
    /// slider retracted.
    ///
    /// A revolute joint i moves a point p at |ωᵢ × (p − oᵢ)| ≤ Lᵢ + B per unit of Δqᵢ
    /// along the step, where Lᵢ is the farthest any shape outboard of it reaches from
    /// its axis origin at `q` (centre distance + radius) and B the step's whole bound
    /// (only the joints after i change |p − oᵢ|). So B ≤ Σ_rev |Δqᵢ| (Lᵢ + B) +
    /// Σ_pris |Δqᵢ|, i.e. B ≤ s A / (1 − s R) for the fraction s of δ = b − a, with
    /// A = Σ_rev |δᵢ| Lᵢ + Σ_pris |δᵢ| and R = Σ_rev |δᵢ|; B = room at
    /// s = room / (A + room R).
    pub(crate) fn step_from(
        &self,
        model: &Model,
        geometry: &RobotGeometry,
        q: &[f64],
        delta: impl Fn(usize) -> f64,
        room: f64,
        frames: &mut Vec<Se3>,
    ) -> f64 {
        RobotGeometry::link_frames(model, q, frames);
        let shapes = geometry.shapes();
        let (mut a, mut r) = (0.0, 0.0);
        for (i, joint) in model.joints().iter().enumerate() {
            let d = delta(i).abs();
            if d == 0.0 {
                continue;
            }
            let origin = frames[i + 1].trans;
            let lever = || {
                shapes
                    .iter()
                    .zip(&self.radii)
                    .filter(|(s, _)| s.link > i)
                    .map(|(s, rad)| {
                        let c = frames[s.link].act_point(s.placement.trans);
                        norm(crate::lie::vec_sub(c, origin)) + rad
                    })
                    .fold(0.0, f64::max)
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
        if a <= 0.0 {
            return f64::INFINITY;
        }
        room / (a + room * r)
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
