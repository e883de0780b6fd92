//! Inverse dynamics by the recursive Newton–Euler algorithm, in link frames:
//! velocities and accelerations outward, wrenches inward (Featherstone, *Rigid Body
//! Dynamics Algorithms*, §5.3; Lynch & Park §8.3). Gravity enters as an upward
//! acceleration −g of the base, so that every link's wrench includes its weight.

use super::spatial::{
    cross_force, cross_motion, joint_to_child, joint_to_parent, twist_add, twist_scale, wrench_add,
};
use crate::algo::scratch::with_scratch;
use crate::lie::{Twist, Vec3, Wrench};
use crate::model::{JointTransform, Model};

/// What the outward pass leaves per link for the inward one.
#[derive(Clone, Copy)]
struct Link {
    /// parent_T_child.
    x: JointTransform,
    /// The wrench the link's parent applies to it, in the link's frame.
    f: Wrench,
}

/// τ = M(q) q̈ + C(q, q̇) q̇ + g(q) into `out` (dof values): the efforts (N·m, N for
/// prismatic joints) that give the motion (q, q̇, q̈) under gravity `g` (m/s², e.g.
/// (0, 0, −9.81)). Inputs are trusted (checked by the caller).
pub(crate) fn rnea_unchecked(
    model: &Model,
    q: &[f64],
    qd: &[f64],
    qdd: &[f64],
    g: Vec3,
    out: &mut [f64],
) {
    let n = model.dof();
    let blank = Link {
        x: JointTransform::Shift([0.0; 3]),
        f: Wrench::default(),
    };
    with_scratch(n, blank, |links| {
        let mut v = Twist::default();
        let mut a = Twist {
            w: [0.0; 3],
            v: [-g[0], -g[1], -g[2]],
        };
        let parts = model
            .joints()
            .iter()
            .zip(model.steps())
            .zip(model.link_inertias());
        for (i, ((joint, step), inertia)) in parts.enumerate() {
            let x = step.transform(q[i]);
            let s = joint.unit_twist();
            let sqd = twist_scale(qd[i], &s);
            v = twist_add(&joint_to_child(&x, &v), &sqd);
            a = twist_add(
                &twist_add(&joint_to_child(&x, &a), &twist_scale(qdd[i], &s)),
                &cross_motion(&v, &sqd),
            );
            let f = wrench_add(
                &inertia.momentum(&a),
                &cross_force(&v, &inertia.momentum(&v)),
            );
            links[i] = Link { x, f };
        }
        for i in (0..n).rev() {
            out[i] = model.joints()[i].unit_twist().power(links[i].f);
            if i > 0 {
                let up = joint_to_parent(&links[i].x, &links[i].f);
                links[i - 1].f = wrench_add(&links[i - 1].f, &up);
            }
        }
    });
}
