//! The joint-space mass matrix by the composite rigid body algorithm (Featherstone
//! §6.2), in base-frame spatial vectors: each link's inertia is carried to the base
//! once and merged with everything outboard of it (Î_j), and then
//!   M_ij = S_iᵀ Î_j S_j   for i ≤ j,
//! since the bodies that joints i and j both move are those outboard of j. Compared
//! with the link-frame recursion this needs n inertia transforms instead of n²/2
//! wrench transforms.

use crate::algo::fk::walk;
use crate::algo::scratch::with_scratch;
use crate::lie::Twist;
use crate::model::{Model, SpatialInertia};

#[derive(Clone, Copy)]
struct Link {
    /// Joint i's unit twist in the base frame.
    s: Twist,
    composite: SpatialInertia,
}

/// M(q), dof × dof row-major into `out`, the armature on its diagonal. Inputs are
/// trusted.
pub(crate) fn crba_unchecked(model: &Model, q: &[f64], out: &mut [f64]) {
    let n = model.dof();
    let init = Link {
        s: Twist::default(),
        composite: SpatialInertia::ZERO,
    };
    with_scratch(n, init, |links| {
        let inertias = model.link_inertias();
        walk(model, q, |i, t, joint| {
            links[i] = Link {
                s: t.act_twist(joint.unit_twist()),
                composite: inertias[i].transformed(t),
            };
        });
        for j in (0..n).rev() {
            if j + 1 < n {
                links[j].composite = links[j].composite.add(&links[j + 1].composite);
            }
            let f = links[j].composite.momentum(&links[j].s);
            for i in 0..=j {
                let m = links[i].s.power(f);
                out[i * n + j] = m;
                out[j * n + i] = m;
            }
            out[j * n + j] += model.armature()[j];
        }
    });
}
