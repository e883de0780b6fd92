//! The task check's verdict alone, for design sweeps: per nut, whether the arm can
//! tighten it and, when it can, the efforts of the posture `check_task` would choose.
//!
//! The same checks as `check_task` give the same answer for less work: a candidate is
//! dropped at its first failed check (the cheap ones first: alignment, limits, efforts,
//! stiffness when it is on),
//! and contact with the scene or itself is asked as a yes/no intersection test, never
//! as a penetration depth (EPA), which only the reasons and an infeasible candidate's
//! clearance print. (`check_task` reports a contact that the intersection test finds
//! and GJK/EPA confirms with a signed distance ≤ 0; the two can differ only on a
//! grazing contact, within their rounding.) Among feasible candidates the ranking
//! (`ranking`) reduces to the largest margin ratio, then the largest clearance, then
//! posture order; the seat's clearance is computed only to break a tie of margin ratios.

use rayon::prelude::*;

use crate::collision::{collides, CollisionOptions};
use crate::error::Result;
use crate::geometry::RobotGeometry;
use crate::model::Model;
use crate::scene::{Nut, Scene};

use super::posture::{Posture, Seat};
use super::{wrench, Context, TaskOptions};

/// A feasible candidate: what ranks it, and its efforts.
pub(crate) struct Feasible {
    pub(crate) efforts: Vec<f64>,
    pub(crate) margin_ratio: f64,
    /// The smallest clearance along the approach (the seat's is added on a tie).
    pub(crate) approach_clearance: f64,
    q: Vec<f64>,
}

impl Context<'_> {
    /// Whether any contact at `q` is one that `hit` would report.
    fn touches(&self, q: &[f64], nut: &Nut) -> Result<bool> {
        let scene_only = CollisionOptions {
            self_collision: false,
            ..self.options.collision
        };
        if collides(self.model, &self.clear_geometry, self.scene, q, scene_only)?
            || self.tip_contact(q, nut)?.is_some()
        {
            return Ok(true);
        }
        let own = CollisionOptions {
            self_collision: true,
            check_base: false,
        };
        Ok(self.options.collision.self_collision
            && collides(self.model, self.geometry, &self.nothing, q, own)?)
    }

    /// The candidate `p` when it passes every check of `evaluate`, else `None`.
    fn feasible(&self, nut: &Nut, p: &Posture) -> Result<Option<Feasible>> {
        if p.misalignment > nut.tolerance + 1e-9 || p.limits.is_some() {
            return Ok(None);
        }
        let e = wrench::efforts(self.model, &p.q, nut, self.options.gravity);
        if wrench::effort_failure(self.model, &e.efforts).is_some()
            || !self.stiff_enough(nut, p)
            || self.touches(&p.q, nut)?
        {
            return Ok(None);
        }
        let (fail, approach_clearance, _) = self.approach(nut, p, None)?;
        if fail.is_some() {
            return Ok(None);
        }
        Ok(Some(Feasible {
            margin_ratio: wrench::margin_ratio(self.model, &e.margins),
            efforts: e.efforts,
            approach_clearance,
            q: p.q.clone(),
        }))
    }

    /// The best candidate when it is feasible.
    pub(crate) fn verdict(&self, nut: &Nut) -> Result<Option<Feasible>> {
        let nut = nut.clone().checked()?;
        let dir = nut.axis.map(|c| -c);
        let postures = match self
            .solver
            .seat(self.model, nut.position, dir, self.tool_axis)?
        {
            Seat::Unreachable(_) => return Ok(None),
            Seat::Postures(p) => p,
        };
        let mut feasible = Vec::new();
        for p in &postures {
            feasible.extend(self.feasible(&nut, p)?);
        }
        // Those of the largest margin ratio, in posture order (the ranking's sort is stable).
        let Some(top) = feasible
            .iter()
            .map(|f| f.margin_ratio)
            .max_by(f64::total_cmp)
        else {
            return Ok(None);
        };
        feasible.retain(|f| f.margin_ratio.total_cmp(&top).is_eq());
        if feasible.len() == 1 {
            return Ok(feasible.pop());
        }
        let mut best: Option<(f64, Feasible)> = None;
        for f in feasible {
            let clearance = self.clearance(&f.q)?.min(f.approach_clearance);
            if best
                .as_ref()
                .map_or(true, |(c, _)| clearance.total_cmp(c).is_gt())
            {
                best = Some((clearance, f));
            }
        }
        Ok(best.map(|(_, f)| f))
    }
}

/// Per nut, the efforts of the posture `check_tasks` chooses when it is feasible, and
/// `None` when it is not: the same verdicts and efforts, spread over cores.
pub fn feasibility_batch(
    model: &Model,
    geometry: &RobotGeometry,
    scene: &Scene,
    nuts: &[Nut],
    options: &TaskOptions,
) -> Result<Vec<Option<Vec<f64>>>> {
    let ctx = Context::new(model, geometry, scene, options)?;
    nuts.par_iter()
        .map(|n| Ok(ctx.verdict(n)?.map(|f| f.efforts)))
        .collect()
}
