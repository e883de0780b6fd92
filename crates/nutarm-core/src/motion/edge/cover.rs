//! A configuration's certificate on the closed-form paths: a robot of spheres
//! (`certify_at`), or a robot of hulls through the spheres that contain its shapes
//! (the cover, `collision::covering_world`), with parry's exact distances only where
//! the cover comes within the floor of contact.

use super::clearances::least;
use super::{EdgeChecker, Scratch, HULL_EXACT};
use crate::collision::{clearance_bounds, ClearancesOut, Refresh, World};

impl EdgeChecker<'_> {
    /// At `s.q` on the edge a → b: (least clearance, exact where at most `floor`; the
    /// step either way from `s.q` over which the robot stays free), on the sphere or
    /// the cover path; `None` on the general path (parry only).
    ///
    /// On the cover path, a cover's clearances bound the shapes' from below, and no
    /// cover sphere can reach contact over its step, so neither can the shapes inside.
    /// Where some cover clearance is at most the floor, the shapes' own bounds are
    /// taken (exact within `HULL_EXACT` floors, `clearance_bounds`), and the step is
    /// the longer of the cover's and the shapes' (`general_step`, full levers): each
    /// alone keeps the robot free.
    pub(super) fn certificate(
        &self,
        a: &[f64],
        b: &[f64],
        floor: f64,
        s: &mut Scratch,
    ) -> Option<(f64, f64)> {
        if let Some(sw) = &self.spheres {
            return Some(self.certify_at(sw, a, b, floor, s));
        }
        let cover = self.cover.as_ref()?;
        let (d, step) = self.certify_at(cover, a, b, floor, s);
        if d > floor {
            return Some((d, step));
        }
        let world = World {
            model: self.model,
            geometry: self.geometry,
            scene: self.scene,
            options: self.options,
        };
        let out = ClearancesOut {
            to_scene: &mut s.to_scene,
            to_self: &mut s.to_self,
        };
        let exact = HULL_EXACT * floor;
        clearance_bounds(&world, &s.q, exact, Refresh::ALL, &mut s.frames, out);
        let d = least(&s.to_scene, &s.to_self);
        if d <= floor {
            return Some((d, 0.0));
        }
        Some((d, step.max(self.general_step(a, b, s))))
    }
}

#[cfg(test)]
mod tests;
