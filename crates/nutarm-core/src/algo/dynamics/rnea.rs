//! Inverse dynamics by the recursive Newton–Euler algorithm, in link frames:
//! velocities and accelerations outward, wrenches inward (Featherstone, *Rigid Body
//! Dynamics Algorithms*, §5.3; Lynch & Park §8.3). Gravity enters as an upward
//! acceleration −g of the base, so that every link's wrench includes its weight.

use super::spatial::{cross_force, joint_to_child, joint_to_parent, wrench_add};
use crate::algo::scratch::with_scratch;
use crate::lie::{Twist, Vec3, Wrench};
use crate::model::{JointTransform, Model};

/// What the outward pass leaves per link for the inward one.
#[derive(Clone, Copy)]
struct Link {
    /// parent_T_child.
    x: JointTransform,
    /// The link's own wrench, I a + v ×* I v, in its frame: what its parent must apply
    /// to it, before its children's share.
    f: Wrench,
}

/// Fills the scratch before the passes write it. A constant, so the fill is stores of
/// zeros rather than copies of a value built on the stack, whose unaligned reloads
/// stalled every call.
const BLANK: Link = Link {
    x: JointTransform::Shift([0.0; 3]),
    f: Wrench {
        m: [0.0; 3],
        f: [0.0; 3],
    },
};

/// τ = M(q) q̈ + C(q, q̇) q̇ + g(q) (+ Jᵀ F for the tool's wrench `tip`), M with the
/// armature on its diagonal, into `out`
/// (dof values): the efforts (N·m, N for prismatic joints) that give the motion
/// (q, q̇, q̈) under gravity `g` (m/s², e.g. (0, 0, −9.81)). Inputs are trusted
/// (checked by the caller).
pub(crate) fn rnea_unchecked(
    model: &Model,
    q: &[f64],
    qd: &[f64],
    qdd: &[f64],
    g: Vec3,
    tip: Wrench,
    out: &mut [f64],
) {
    let (steps, armature) = (model.steps(), model.armature());
    // The rotor's own inertia loads its motor only, not the links: it adds to the
    // effort, not to the wrench the joint carries.
    rnea_passes(model, q, qd, qdd, g, tip, |i, f| {
        out[i] = steps[i].unit_twist().power(f) + armature[i] * qdd[i];
    });
}

/// Both passes of the RNEA, calling `joint(i, f)` inward from the tip with f the
/// wrench that joint i's parent transmits to its child, in the child's frame (the
/// joint's). `tip` is the wrench, in the last link's frame, that the tool applies to
/// its environment: the last link's parent must supply it on top of the chain's own.
#[inline(always)]
pub(crate) fn rnea_passes(
    model: &Model,
    q: &[f64],
    qd: &[f64],
    qdd: &[f64],
    g: Vec3,
    tip: Wrench,
    mut joint: impl FnMut(usize, &Wrench),
) {
    let steps = model.steps();
    with_scratch(model.dof(), BLANK, |links| {
        // Every joint's transform first: `sin_cos` is a call into libm, and a call
        // clobbers every vector register, so inside the outward pass it spilled and
        // reloaded the carried twists around each revolute joint.
        for ((link, step), &qi) in links.iter_mut().zip(steps).zip(q) {
            link.x = step.transform(qi);
        }
        let mut v = Twist::default();
        let mut a = Twist {
            w: [0.0; 3],
            v: model.in_base(g).map(|c| -c),
        };
        let parts = steps.iter().zip(model.link_inertias());
        for (i, (step, inertia)) in parts.enumerate() {
            let x = &links[i].x;
            (v, a) = step.unit_twist().motion(
                &joint_to_child(x, &v),
                &joint_to_child(x, &a),
                qd[i],
                qdd[i],
            );
            let f = wrench_add(
                &inertia.momentum(&a),
                &cross_force(&v, &inertia.momentum(&v)),
            );
            links[i].f = f;
        }
        // The wrench the child passes up is carried in registers, not added into the
        // parent's record: the record's halves, stored and reloaded straight after,
        // stalled the loads.
        let mut up = tip;
        for i in (0..links.len()).rev() {
            let f = wrench_add(&links[i].f, &up);
            joint(i, &f);
            if i > 0 {
                up = joint_to_parent(&links[i].x, &f);
            }
        }
    });
}
