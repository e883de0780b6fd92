//! The task check's verdict alone, for design sweeps and placement: per nut, whether the
//! arm can tighten it and, when it can, the efforts of the posture `check_task` would
//! choose. Each posture goes through `check_task`'s own evaluation (`evaluate`, in
//! `Mode::Verdict`, which stops at the first failed check), so the two cannot disagree
//! on which postures are feasible; the choice among them is the ranking's
//! (`ranking::compare_feasible`: the largest margin ratio, then the largest clearance,
//! then posture order, as the full check's stable sort), the seat's clearance measured
//! only to break a tie of margin ratios.

use rayon::prelude::*;

use crate::collision::Deepest;
use crate::error::Result;
use crate::geometry::RobotGeometry;
use crate::model::Model;
use crate::scene::{Nut, Scene};

use super::evaluate::Mode;
use super::posture::Seat;
use super::{ranking, Context, TaskOptions};

/// The chosen candidate when it is feasible: its efforts, and what ranks it.
pub(crate) struct Feasible {
    pub(crate) efforts: Vec<f64>,
    pub(crate) margin_ratio: f64,
    /// The smallest clearance along the approach (without the seat's).
    pub(crate) approach_clearance: f64,
}

impl Context<'_> {
    /// The best candidate when it is feasible; `scratch` is the collision queries',
    /// kept from nut to nut by a caller that asks many.
    pub(crate) fn verdict(&self, nut: &Nut, scratch: &mut Deepest) -> Result<Option<Feasible>> {
        let (nut, seat) = self.seat(nut)?;
        let Seat::Postures(postures) = seat else {
            return Ok(None);
        };
        let mut feasible = Vec::new();
        for p in &postures {
            if let Some(e) = self.evaluate(&nut, p, Mode::Verdict, scratch)? {
                feasible.push((p, e));
            }
        }
        // Those of the largest margin ratio, in posture order; the clearance decides
        // among them.
        let Some(top) = feasible
            .iter()
            .map(|(_, e)| e.margin_ratio)
            .max_by(f64::total_cmp)
        else {
            return Ok(None);
        };
        feasible.retain(|(_, e)| e.margin_ratio.total_cmp(&top).is_eq());
        let best = if feasible.len() == 1 {
            feasible.pop().map(|(_, e)| e)
        } else {
            let keyed = feasible.into_iter().map(|(p, e)| {
                let clearance = e.clearance(self, p, scratch);
                ((e.margin_ratio, clearance), e)
            });
            // `min_by` keeps the first of equals, as the stable sort does.
            keyed
                .min_by(|a, b| ranking::compare_feasible(a.0, b.0))
                .map(|(_, e)| e)
        };
        Ok(best.map(|e| Feasible {
            margin_ratio: e.margin_ratio,
            // A feasible candidate's approach was followed, so it has its clearance.
            approach_clearance: e.approach_clearance.unwrap_or(f64::INFINITY),
            efforts: e.efforts.efforts,
        }))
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
        .map_init(Deepest::default, |scratch, n| {
            Ok(ctx.verdict(n, scratch)?.map(|f| f.efforts))
        })
        .collect()
}
