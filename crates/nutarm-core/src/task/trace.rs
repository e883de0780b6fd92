//! The chosen posture's approach as postures: the task check's own line tracking
//! (`approach`), kept instead of only judged, for the motion planner's Cartesian
//! segments. The postures are exactly the ones the check found free, so a plan that
//! follows them passes the same test the task did. Where the chosen posture's approach
//! fails, the posture it stops at (in contact, for a hit) is kept for a picture.

use crate::error::Result;
use crate::geometry::RobotGeometry;
use crate::model::Model;
use crate::scene::{Nut, Scene};

use super::posture::Seat;
use super::{Context, TaskOptions, TaskResult};

/// The task's answer for a nut and, when it is feasible, the approach of its chosen
/// posture.
#[derive(Clone, Debug, PartialEq)]
pub struct TaskApproach {
    pub result: TaskResult,
    /// The seated posture first, then every checked posture out along the bolt to the
    /// standoff (the last); `None` when the nut is infeasible.
    pub postures: Option<Vec<Vec<f64>>>,
    /// When the chosen posture fails its approach: the posture the approach stops at
    /// (the one in contact for a hit, the last one followed otherwise).
    pub blocked: Option<Vec<f64>>,
}

/// Checks `nut` and, when feasible, follows its chosen posture's approach again,
/// recording the postures (seat first, standoff last).
pub fn approach_postures(
    model: &Model,
    geometry: &RobotGeometry,
    scene: &Scene,
    nut: &Nut,
    options: &TaskOptions,
) -> Result<TaskApproach> {
    let ctx = Context::new(model, geometry, scene, options)?;
    let result = ctx.check(nut)?;
    let followed = |c: &&super::Candidate| c.failures.iter().all(|f| f.code() != "approach");
    let Some(best) = result.best().filter(|c| c.feasible || !followed(c)) else {
        return Ok(TaskApproach {
            result,
            postures: None,
            blocked: None,
        });
    };
    let nut = nut.clone().checked()?;
    let dir = nut.axis.map(|c| -c);
    let Seat::Postures(postures) = ctx.solver.seat(model, nut.position, dir, ctx.tool_axis)? else {
        unreachable!("a candidate comes from seated postures")
    };
    // The seat solve is deterministic: the chosen candidate's posture is the one with
    // its label and q.
    let seat = postures
        .iter()
        .find(|p| p.label == best.label && p.q == best.q)
        .expect("the chosen candidate comes from these postures");
    let mut trace = vec![seat.q.clone()];
    let (failure, _, _) = ctx.approach(&nut, seat, Some(&mut trace))?;
    if !best.feasible {
        return Ok(TaskApproach {
            blocked: trace.pop(),
            result,
            postures: None,
        });
    }
    debug_assert!(failure.is_none(), "a feasible candidate's approach is free");
    Ok(TaskApproach {
        result,
        postures: Some(trace),
        blocked: None,
    })
}
