//! The one evaluation of a candidate posture, whatever it is asked for: the full
//! check's reasons (`check_task`), the same and the approach as followed (a plan), or
//! the verdict alone (`task_verdicts`, sweeps, placement). Every mode runs the same
//! checks in the same order with the same contact predicate (`seat`), so a verdict and
//! the full check cannot disagree; the verdict only skips work whose result cannot
//! change it: it stops at the first failed check, asks whether there is a contact
//! rather than for the deepest (there is one exactly when the deepest exists: at the
//! seat without the depths, `Parts::touches`; along the approach any one) and leaves
//! the seat's clearance, which only ranks, to a tie (`verdict`).
//!
//! The checks run cheapest first (alignment, limits, efforts, stiffness, contact at the
//! seat, the approach), so the verdict rarely walks an approach; the failures are
//! listed in the order the reasons give them (`Candidate::failures`), whatever order
//! found them.

use crate::collision::{Deepest, Seek};
use crate::error::Result;
use crate::scene::Nut;

use super::posture::Posture;
use super::stiffness::{self, Deflection};
use super::wrench::{self, Efforts};
use super::{Candidate, Context, Failure};

/// What the evaluation of a candidate must produce.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub(super) enum Mode {
    /// Whether it passes every check, and what ranks it when it does.
    Verdict,
    /// Every failed check with its numbers, and the clearance.
    Reasons,
    /// `Reasons`, and the approach kept as it was followed.
    Recording,
}

/// A candidate's approach postures as followed, seat first, when recorded.
pub(super) type Trace = Option<Vec<Vec<f64>>>;

/// What the checks found at one posture.
pub(super) struct Evaluated {
    /// In the reasons' order; empty for a verdict (which only sees a feasible one).
    pub failures: Vec<Failure>,
    pub efforts: Efforts,
    pub margin_ratio: f64,
    pub deflection: Option<Deflection>,
    /// The smallest clearance along the approach; `None` when it was not followed.
    pub approach_clearance: Option<f64>,
    pub approach_checks: usize,
    pub trace: Trace,
}

impl Context<'_> {
    /// The checks of `p` as `mode` needs them: `None` (a verdict only) when one fails.
    /// `scratch` is the collision queries', reused from posture to posture.
    pub(super) fn evaluate(
        &self,
        nut: &Nut,
        p: &Posture,
        mode: Mode,
        scratch: &mut Deepest,
    ) -> Result<Option<Evaluated>> {
        let verdict = mode == Mode::Verdict;
        let axis = (p.misalignment > nut.tolerance + 1e-9).then_some(Failure::Axis {
            misalignment: p.misalignment,
            tolerance: nut.tolerance,
            cause: p.axis_cause,
        });
        if verdict && (axis.is_some() || p.limits.is_some()) {
            return Ok(None);
        }
        let efforts = wrench::efforts(self.model, &p.q, nut, self.options.gravity);
        let effort = wrench::effort_failure(self.model, &efforts.efforts);
        let (deflection, stiff) = match self.options.stiffness {
            Some(check) => {
                let d = stiffness::deflection_at(self.model, &p.q, nut, self.tool_axis);
                let failure = stiffness::stiffness_failure(&d, nut, p.misalignment, &check);
                (Some(d), failure)
            }
            None => (None, None),
        };
        if verdict && (effort.is_some() || stiff.is_some()) {
            return Ok(None);
        }
        let seek = if verdict { Seek::Any } else { Seek::Deepest };
        let collision = if verdict {
            if self.touches(&p.q, nut, scratch)? {
                return Ok(None);
            }
            None
        } else {
            self.hit(&p.q, nut, seek, scratch)?.map(|h| {
                let (part, other, depth) = self.parts().named(&h);
                Failure::Collision { part, other, depth }
            })
        };
        // The approach is followed only from a seat that passes every seat check: one
        // outside the limits, off the axis or hitting something is out already, and
        // this keeps sweeps over many nuts fast.
        let (mut approach, mut approach_clearance, mut approach_checks) = (None, None, 0);
        let mut trace = None;
        if axis.is_none() && p.limits.is_none() && collision.is_none() {
            let mut followed = (mode == Mode::Recording).then(|| vec![p.q.clone()]);
            let (fail, c, checks) = self.approach(nut, p, seek, followed.as_mut(), scratch)?;
            if verdict && fail.is_some() {
                return Ok(None);
            }
            (approach, approach_clearance, approach_checks) = (fail, Some(c), checks);
            trace = followed;
        }
        let failures = [axis, p.limits.clone(), collision, approach, effort, stiff];
        Ok(Some(Evaluated {
            failures: failures.into_iter().flatten().collect(),
            margin_ratio: wrench::margin_ratio(self.model, &efforts.margins),
            efforts,
            deflection,
            approach_clearance,
            approach_checks,
            trace,
        }))
    }
}

impl Evaluated {
    /// The clearance of posture `p` (the one evaluated): the seat's, or the approach's
    /// where that is smaller. Measured when asked, since only the ranking reads it: a
    /// verdict asks only to break a tie.
    pub(super) fn clearance(&self, ctx: &Context<'_>, p: &Posture, scratch: &mut Deepest) -> f64 {
        let seat = ctx.clearance(&p.q, scratch);
        match self.approach_clearance {
            Some(c) => seat.min(c),
            None => seat,
        }
    }

    /// The candidate at `p` (the posture evaluated) as the reasons show it.
    pub(super) fn candidate(
        self,
        ctx: &Context<'_>,
        p: &Posture,
        scratch: &mut Deepest,
    ) -> (Candidate, Trace) {
        let clearance = self.clearance(ctx, p, scratch);
        let margins = self.efforts.margins;
        let candidate = Candidate {
            label: p.label.clone(),
            q: p.q.clone(),
            feasible: self.failures.is_empty(),
            failures: self.failures,
            misalignment: p.misalignment,
            clearance,
            margin_ratio: self.margin_ratio,
            worst_joint: wrench::worst_margin(ctx.model, &margins).map(|(j, _)| j),
            efforts: self.efforts.efforts,
            margins,
            unheld_wrench: self.efforts.unheld_wrench,
            approach_checks: self.approach_checks,
            deflection: self.deflection,
        };
        (candidate, self.trace)
    }
}
