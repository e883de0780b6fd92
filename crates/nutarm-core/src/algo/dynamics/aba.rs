//! Forward dynamics by the articulated body algorithm (Featherstone §7.3): velocities
//! outward, articulated inertias and bias forces inward, accelerations outward. O(n),
//! and no mass matrix is formed or factored.

use super::spatial::{
    congruence6, cross_force, cross_motion, dot6, mat_add6, mat_vec6, to_child, twist_add,
    twist_scale, twist_vec, wrench_add, wrench_vec, Mat6, Vec6,
};
use crate::algo::scratch::with_scratch;
use crate::lie::{adjoint, Se3, Twist, Vec3, Wrench};
use crate::model::Model;

#[derive(Clone, Copy)]
struct Link {
    x: Se3,
    /// Velocity-product acceleration v ×ₘ S q̇.
    c: Twist,
    /// Articulated inertia and bias force, in the link's frame.
    ia: Mat6,
    pa: Vec6,
    /// U = I^A S, D = Sᵀ U, u = τ − Sᵀ p^A.
    u_vec: Vec6,
    d: f64,
    u: f64,
}

const EMPTY: Link = Link {
    x: Se3::IDENTITY,
    c: Twist {
        w: [0.0; 3],
        v: [0.0; 3],
    },
    ia: [[0.0; 6]; 6],
    pa: [0.0; 6],
    u_vec: [0.0; 6],
    d: 0.0,
    u: 0.0,
};

/// q̈ = M(q)⁻¹ (τ − C(q, q̇) q̇ − g(q)) into `out`. Inputs are trusted. A chain whose
/// mass matrix is singular (a joint that moves no mass) gives non-finite values, which
/// the callers report.
pub(crate) fn aba_unchecked(
    model: &Model,
    q: &[f64],
    qd: &[f64],
    tau: &[f64],
    g: Vec3,
    out: &mut [f64],
) {
    let n = model.dof();
    with_scratch(n, EMPTY, |links| {
        let joints = model.joints();
        let mut v = Twist::default();
        let parts = joints.iter().zip(model.steps()).zip(model.link_inertias());
        for (i, ((joint, step), inertia)) in parts.enumerate() {
            let x = step.move_link(&Se3::IDENTITY, q[i]);
            let sqd = twist_scale(qd[i], &joint.unit_twist());
            v = twist_add(&to_child(&x, &v), &sqd);
            let bias = cross_force(&v, &inertia.momentum(&v));
            links[i] = Link {
                x,
                c: cross_motion(&v, &sqd),
                ia: inertia.matrix(),
                pa: wrench_vec(&bias),
                ..EMPTY
            };
        }
        for i in (0..n).rev() {
            let s = twist_vec(&joints[i].unit_twist());
            let link = &mut links[i];
            link.u_vec = mat_vec6(&link.ia, &s);
            // The rotor turns with the joint alone: its inertia adds to D (Featherstone
            // §7.3 with a rotor; Pinocchio adds `armature` the same way).
            link.d = dot6(&s, &link.u_vec) + model.armature()[i];
            link.u = tau[i] - dot6(&s, &link.pa);
            if i == 0 {
                continue;
            }
            // The articulated body as its parent feels it through the joint.
            let (uv, d, u) = (link.u_vec, link.d, link.u);
            let mut ia = link.ia;
            for (r, row) in ia.iter_mut().enumerate() {
                for (c, e) in row.iter_mut().enumerate() {
                    *e -= uv[r] * uv[c] / d;
                }
            }
            let ia_c = mat_vec6(&ia, &twist_vec(&link.c));
            let pa: Vec6 = std::array::from_fn(|k| link.pa[k] + ia_c[k] + uv[k] * u / d);
            let to_child_matrix = adjoint(&link.x.inverse());
            let up_ia = congruence6(&to_child_matrix, &ia);
            let up_pa = link.x.act_wrench(Wrench::from_array(pa));
            let parent = &mut links[i - 1];
            parent.ia = mat_add6(&parent.ia, &up_ia);
            parent.pa = wrench_vec(&wrench_add(&Wrench::from_array(parent.pa), &up_pa));
        }
        let mut a = Twist {
            w: [0.0; 3],
            v: model.in_base(g).map(|c| -c),
        };
        for (i, link) in links.iter().enumerate() {
            let s = joints[i].unit_twist();
            let a_in = twist_add(&to_child(&link.x, &a), &link.c);
            out[i] = (link.u - dot6(&link.u_vec, &twist_vec(&a_in))) / link.d;
            a = twist_add(&a_in, &twist_scale(out[i], &s));
        }
    });
}
