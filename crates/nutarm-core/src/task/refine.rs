//! Position first, then axis: for any chain, from a start `q`, put the tool point on
//! the nut exactly and turn the tool axis as close to a direction as the remaining
//! freedom allows.
//!
//! Each round takes a Gauss–Newton step for the axis within the null space of the
//! position task (task priority, Siciliano & Slotine 1991):
//!
//!   δ = N (J_a N)⁺ e_a,  N = I − J_p⁺ J_p,
//!
//! with e_a = d − t the gap from the tool axis t to the wanted direction d (|d − t|² =
//! 2 − 2 cos θ falls with the angle θ, so its minimiser is the best alignment), J_p the
//! rows of ṗ and J_a the columns ω_j × t, over the joints not held at a limit they are
//! pushed against. The step is clipped to the limits, the tool point put back on the
//! target by the caller's position IK (`place`), and halved until |d − t|² falls. It
//! stops when no step lowers it. Pseudo-inverses come from the eigen-decomposition of
//! the 3 × 3 Gram matrix, directions below 1e-12 of the largest dropped.

use crate::algo::jacobian::{jacobian_unchecked, Frame};
use crate::lie::{columns_mul, cross, norm, pinv_apply3, Vec3};
use crate::model::{JointKind, Model};

/// How close to the target point counts as on it, m.
pub(super) const POSITION_TOLERANCE: f64 = 1e-10;
const ROUNDS: usize = 200;
/// The largest joint step per round (rad or m): keeps Gauss–Newton local.
const MAX_STEP: f64 = 0.3;

/// |d − t|² at q.
fn gap(model: &Model, q: &[f64], dir: Vec3, tool_axis: Vec3) -> f64 {
    let t = crate::algo::fk::fk_unchecked(model, q).act_vector(tool_axis);
    let e = crate::lie::vec_sub(dir, t);
    crate::lie::dot(e, e)
}

/// Refines `q0` for the tool point on the target (`place` puts it there from a nearby
/// posture, or fails) and the tool axis (`tool_axis` in the tool frame) along the unit
/// `dir`. `None` when `place` fails at the start.
pub(super) fn align(
    model: &Model,
    q0: &[f64],
    dir: Vec3,
    tool_axis: Vec3,
    place: &dyn Fn(&[f64]) -> Option<Vec<f64>>,
) -> Option<Vec<f64>> {
    let mut q = place(q0)?;
    let mut cost = gap(model, &q, dir, tool_axis);
    for _ in 0..ROUNDS {
        let step = axis_step(model, &q, dir, tool_axis);
        let biggest = step.iter().fold(0.0_f64, |m, v| m.max(v.abs()));
        if biggest < 1e-14 {
            break;
        }
        let mut a = (MAX_STEP / biggest).min(1.0);
        let mut moved = false;
        while a * biggest > 1e-14 {
            let mut trial: Vec<f64> = q.iter().zip(&step).map(|(x, d)| x + a * d).collect();
            model.clamp_to_limits(&mut trial);
            if let Some(t) = place(&trial) {
                let c = gap(model, &t, dir, tool_axis);
                if c < cost {
                    (q, cost, moved) = (t, c, true);
                    break;
                }
            }
            a *= 0.5;
        }
        if !moved {
            break;
        }
    }
    Some(q)
}

/// δ = N (J_a N)⁺ e_a over the joints free to move that way.
fn axis_step(model: &Model, q: &[f64], dir: Vec3, tool_axis: Vec3) -> Vec<f64> {
    let n = model.dof();
    let tool = crate::algo::fk::fk_unchecked(model, q);
    let t = tool.act_vector(tool_axis);
    let e_a = crate::lie::vec_sub(dir, t);
    let mut jac = vec![0.0; 6 * n];
    jacobian_unchecked(model, q, Frame::World, &mut jac);
    let col = |k: usize, r: usize| jac[r * n + k];
    let mut free = vec![true; n];
    let mut step = vec![0.0; n];
    // Twice: a joint pushed against its limit is held and the step taken again.
    for _ in 0..2 {
        let jp: Vec<Vec3> = (0..n)
            .map(|k| match free[k] {
                true => [col(k, 3), col(k, 4), col(k, 5)],
                false => [0.0; 3],
            })
            .collect();
        let ja: Vec<Vec3> = (0..n)
            .map(|k| match free[k] {
                true => cross([col(k, 0), col(k, 1), col(k, 2)], t),
                false => [0.0; 3],
            })
            .collect();
        let null = |v: &[f64]| -> Vec<f64> {
            let back = pinv_apply3(&jp, columns_mul(&jp, v));
            v.iter().zip(&back).map(|(a, b)| a - b).collect()
        };
        let jan: Vec<Vec3> = (0..n)
            .map(|k| {
                let mut ek = vec![0.0; n];
                ek[k] = 1.0;
                columns_mul(&ja, &null(&ek))
            })
            .collect();
        step = null(&pinv_apply3(&jan, e_a));
        let mut held = false;
        for (k, j) in model.joints().iter().enumerate() {
            let [lo, hi] = j.limits;
            if free[k] && ((q[k] <= lo && step[k] < 0.0) || (q[k] >= hi && step[k] > 0.0)) {
                free[k] = false;
                held = true;
            }
        }
        if !held {
            break;
        }
    }
    step
}

/// The angle between two unit vectors, accurate near 0 and π.
pub(super) fn angle(a: Vec3, b: Vec3) -> f64 {
    norm(cross(a, b)).atan2(crate::lie::dot(a, b))
}

/// The joint-wise distance between two postures, revolute joints modulo a turn: the
/// largest |Δq_i| (max-norm, rad or m), so one number bounds every joint's move. The
/// caller checks that both have one value per joint.
pub fn posture_gap(model: &Model, a: &[f64], b: &[f64]) -> f64 {
    use std::f64::consts::{PI, TAU};
    model
        .joints()
        .iter()
        .zip(a.iter().zip(b))
        .map(|(j, (x, y))| {
            let d = x - y;
            match j.kind {
                JointKind::Prismatic => d.abs(),
                _ => ((d + PI).rem_euclid(TAU) - PI).abs(),
            }
        })
        .fold(0.0, f64::max)
}
