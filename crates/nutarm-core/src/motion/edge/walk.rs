//! The forward edge walk by conservative advancement (see the parent module): from `a`
//! toward `b`, each step as long as the clearances and the motion bound allow, to the
//! last fraction that kept its clearance.

use super::clearances::{least, Stale};
use super::{Clearances, EdgeChecker, Scratch};
use crate::collision::{clearance_bounds, ClearancesOut, World};
use crate::motion::bound::MotionBound;
use crate::motion::lerp_into;

impl EdgeChecker<'_> {
    /// `free_until`, also giving the clearance bounds at the fraction it returns; with
    /// `at_a`, the bounds a walk left at `a`, the walk starts from them instead of
    /// asking every pair at `a` again (a tree grows each step from a node that a walk
    /// ended at, and that first full query was a large part of a short walk).
    pub(crate) fn walk(
        &self,
        a: &[f64],
        b: &[f64],
        at_a: Option<&Clearances>,
    ) -> (f64, Clearances) {
        let buffers = &mut *self.walking.borrow_mut();
        buffers.q.resize(a.len(), 0.0);
        let pairs = self.geometry.self_pairs();
        // The sphere path takes every clearance again at every step, so it neither
        // starts from carried bounds nor hands any back.
        let closed = self.spheres.is_some() || self.cover.is_some();
        let carried = at_a.filter(|_| !closed);
        let mut stale = match carried {
            Some(c) => {
                buffers.to_scene.clone_from(&c.to_scene);
                buffers.to_self.clone_from(&c.to_self);
                Stale::taken(&buffers.to_scene, &buffers.to_self)
            }
            None => {
                // Empty: the first query takes every bound (`Stale::due`).
                buffers.to_scene.clear();
                buffers.to_self.clear();
                Stale::new(self.geometry.shapes().len(), pairs.len())
            }
        };
        // The bounds at the last fraction that kept its clearance.
        let mut kept = Clearances::default();
        // s: the fraction of the edge walked; pairs at most `exact` apart get their
        // exact distance (none until an end near contact lowers the floor).
        let (mut s, mut last) = (0.0, 0.0);
        let (mut floor, mut lowered) = (self.resolution, false);
        let mut exact = self.exact_below(floor);
        loop {
            lerp_into(a, b, s, &mut buffers.q);
            // The sphere and cover paths' step comes with their clearances
            // (`certificate`).
            let (d, sphere_step) = match self.certificate(a, b, floor, f64::INFINITY, buffers) {
                Some((d, step)) => (d, Some(step)),
                None => {
                    let Scratch {
                        q,
                        frames,
                        to_scene,
                        to_self,
                        ..
                    } = &mut *buffers;
                    let refresh = stale.due(floor, to_scene, to_self);
                    let world = World {
                        model: self.model,
                        geometry: self.geometry,
                        scene: self.scene,
                        options: self.options,
                    };
                    let out = ClearancesOut { to_scene, to_self };
                    clearance_bounds(&world, q, exact, refresh, frames, out);
                    stale.refreshed(to_scene, to_self);
                    (least(to_scene, to_self), None)
                }
            };
            if d <= floor && !lowered {
                lowered = true;
                if let Some(f) = self.floor(a, b) {
                    floor = f;
                    exact = floor.max(self.exact_below(floor));
                    stale = Stale::new(buffers.to_scene.len(), buffers.to_self.len());
                    continue; // this configuration again, with exact distances
                }
            }
            if d <= floor {
                return (last, kept);
            }
            last = s;
            if !closed {
                kept.to_scene.clone_from(&buffers.to_scene);
                kept.to_self.clone_from(&buffers.to_self);
            }
            // b itself is checked too, so that it keeps the clearance of the rest.
            if s >= 1.0 {
                return (1.0, kept);
            }
            let advance = match sphere_step {
                Some(step) => step,
                None => self.general_step(a, b, buffers),
            }
            .min(1.0 - s);
            if !closed {
                stale.moved(advance, &buffers.rates.rates, pairs);
            }
            s = (s + advance).min(1.0);
        }
    }

    /// The general path's step from `s.q` on a → b: the longest fraction over which
    /// no shape moves more than its clearance bound (`s.to_scene`, `s.to_self`).
    pub(super) fn general_step(&self, a: &[f64], b: &[f64], s: &mut Scratch) -> f64 {
        let delta = |i: usize| b[i] - a[i];
        let (m, g) = (self.model, self.geometry);
        self.bound.rates(m, g, &s.frames, delta, &mut s.rates);
        let (chain, rates) = (&s.rates.chain, &s.rates.rates);
        // The fraction s over which a shape with rate (A, R) moves at most m:
        // s A / (1 − s R) ≤ m.
        let within = |m: f64, a: f64, r: f64| {
            if m.is_finite() {
                m / (a + m * r)
            } else {
                f64::INFINITY
            }
        };
        let mut advance = f64::INFINITY;
        for (&m, &(ra, rr)) in s.to_scene.iter().zip(rates.iter()) {
            advance = advance.min(within(m, ra, rr));
        }
        // A self pair's distance changes only by the joints between its links:
        // the farther shape's motion relative to the nearer one's link.
        let shapes = g.shapes();
        for (&m, &[i, j]) in s.to_self.iter().zip(g.self_pairs()) {
            let (li, lj) = (shapes[i].link, shapes[j].link);
            let (k, lk, base) = if li <= lj { (j, lj, li) } else { (i, li, lj) };
            let (a, r) = MotionBound::relative(chain, self.model.dof(), k, lk, base);
            advance = advance.min(within(m, a, r));
        }
        advance
    }
}
