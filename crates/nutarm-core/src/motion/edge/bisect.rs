//! The sphere path's certificates along an edge: one point's (`certify_at`), and a
//! whole edge's by bisection (`certified`, see the parent module).

use super::{EdgeChecker, Scratch};
use crate::collision::SphereWorld;
use crate::motion::bound::MotionBound;
use crate::motion::lerp_into;

impl EdgeChecker<'_> {
    /// On the sphere path, at `s.q` on the edge a → b: (least clearance, exact where
    /// at most `floor`; the step either way), `SphereWorld::certify` (`whole` as
    /// there: +∞, or max(t, 1 − t) at fraction t to drop what is safe on all of the
    /// edge).
    pub(super) fn certify_at(
        &self,
        sw: &SphereWorld,
        a: &[f64],
        b: &[f64],
        floor: f64,
        whole: f64,
        s: &mut Scratch,
    ) -> (f64, f64) {
        let m = self.model;
        crate::algo::fk::link_frames(m, &s.q, &mut s.frames);
        MotionBound::axes_into(m, &s.frames, |i| b[i] - a[i], &mut s.axes);
        let (frames, axes) = (&s.frames, &s.axes);
        let sums = |c, link, reach, out: &mut [(f64, f64)]| {
            MotionBound::chain_into(m, frames, axes, c, link, reach, out)
        };
        sw.certify(frames, floor, m.dof(), sums, whole, &mut s.centres)
    }

    /// The sphere path's `clear`: every point of a → b within the step of a checked
    /// point that kept its clearance above the floor; the ends first (a blocked tree
    /// step is most often blocked at its end), then the midpoints of what is left,
    /// coarse to fine.
    pub(super) fn certified(&self, a: &[f64], b: &[f64]) -> bool {
        let floor = self.floor(a, b).unwrap_or(self.resolution);
        let s = &mut *self.walking.borrow_mut();
        s.q.resize(a.len(), 0.0);
        s.centres.new_edge();
        let check = |t: f64, s: &mut Scratch| {
            lerp_into(a, b, t, &mut s.q);
            let (d, step) = self.certificate(a, b, floor, t.max(1.0 - t), s)?;
            (d > floor).then_some(step)
        };
        let Some(hb) = check(1.0, s) else {
            return false;
        };
        let Some(ha) = check(0.0, s) else {
            return false;
        };
        let mut queue = std::mem::take(&mut s.queue);
        queue.clear();
        if ha < 1.0 - hb {
            queue.push((ha, 1.0 - hb));
        }
        let mut next = 0;
        let mut free = true;
        while let Some(&(lo, hi)) = queue.get(next) {
            next += 1;
            let mid = 0.5 * (lo + hi);
            let Some(h) = check(mid, s) else {
                free = false;
                break;
            };
            if mid - h > lo {
                queue.push((lo, mid - h));
            }
            if mid + h < hi {
                queue.push((mid + h, hi));
            }
        }
        s.queue = queue;
        free
    }
}
