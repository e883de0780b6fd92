//! The joint-space mass matrix by the composite rigid body algorithm (Featherstone
//! §6.2): each link's inertia merged with everything outboard of it, then column i
//! is the momentum of that composite moving along joint i, read by the joints inboard.

use crate::algo::scratch::with_scratch;
use crate::lie::Se3;
use crate::model::{Model, SpatialInertia};

#[derive(Clone, Copy)]
struct Link {
    x: Se3,
    composite: SpatialInertia,
}

/// M(q), dof × dof row-major into `out`. Inputs are trusted.
pub(crate) fn crba_unchecked(model: &Model, q: &[f64], out: &mut [f64]) {
    let n = model.dof();
    let init = Link {
        x: Se3::IDENTITY,
        composite: SpatialInertia::ZERO,
    };
    with_scratch(n, init, |links| {
        let parts = model.steps().iter().zip(model.link_inertias());
        for (i, (step, inertia)) in parts.enumerate() {
            links[i] = Link {
                x: step.move_link(&Se3::IDENTITY, q[i]),
                composite: *inertia,
            };
        }
        let joints = model.joints();
        for i in (0..n).rev() {
            let mut f = links[i].composite.momentum(&joints[i].unit_twist());
            out[i * n + i] = joints[i].unit_twist().power(f);
            for j in (0..i).rev() {
                f = links[j + 1].x.act_wrench(f);
                let m = joints[j].unit_twist().power(f);
                out[i * n + j] = m;
                out[j * n + i] = m;
            }
            if i > 0 {
                let up = links[i].composite.transformed(&links[i].x);
                links[i - 1].composite = links[i - 1].composite.add(&up);
            }
        }
    });
}
