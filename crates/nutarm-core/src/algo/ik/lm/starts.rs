//! Where the first attempt starts (later ones start at `rng::random_configuration`).

use crate::model::Model;

/// The first attempt's start without a q0: each joint at 0 where its limits allow,
/// else at the middle of its limits (a joint clamped to its stop starts where its
/// steps are cut; the Panda's elbow stop near 0 is also almost the stretched,
/// singular arm), or at its one finite limit if the range is open on the other side.
pub(super) fn default_start(model: &Model, out: &mut [f64]) {
    for (o, j) in out.iter_mut().zip(model.joints()) {
        let [lo, hi] = j.limits;
        *o = if (lo..=hi).contains(&0.0) {
            0.0
        } else if lo.is_finite() && hi.is_finite() {
            0.5 * (lo + hi)
        } else {
            0.0_f64.clamp(lo, hi)
        };
    }
}
