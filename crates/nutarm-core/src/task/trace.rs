//! The chosen posture's approach as postures: the task check's own line tracking
//! (`approach`), kept instead of only judged, for the motion planner's Cartesian
//! segments. The postures are exactly the ones the check found free, so a plan that
//! follows them passes the same test the task did. Where the chosen posture's approach
//! fails, the posture it stops at (in contact, for a hit) is kept for a picture.

use crate::error::Result;
use crate::geometry::RobotGeometry;
use crate::model::Model;
use crate::scene::{Nut, Scene};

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

/// Checks `nut`, recording the approach of each posture as the check follows it, and
/// keeps the chosen one's (seat first, standoff last).
pub fn approach_postures(
    model: &Model,
    geometry: &RobotGeometry,
    scene: &Scene,
    nut: &Nut,
    options: &TaskOptions,
) -> Result<TaskApproach> {
    let ctx = Context::new(model, geometry, scene, options)?;
    let (result, traces) = ctx.check_recording(nut, true)?;
    let stopped = |c: &super::Candidate| c.failures.iter().any(|f| f.code() == "approach");
    // The best candidate's (first in rank) when it is feasible or stopped on its approach.
    let kept = result.best().is_some_and(|c| c.feasible || stopped(c));
    let trace = traces.into_iter().next().flatten().filter(|_| kept);
    Ok(match trace {
        Some(trace) if result.feasible() => TaskApproach {
            result,
            postures: Some(trace),
            blocked: None,
        },
        Some(mut trace) => TaskApproach {
            blocked: trace.pop(),
            result,
            postures: None,
        },
        None => TaskApproach {
            result,
            postures: None,
            blocked: None,
        },
    })
}
