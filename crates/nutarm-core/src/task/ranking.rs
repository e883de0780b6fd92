//! The order of candidates: feasible first; then postures within the joint limits (one
//! the arm cannot take says least about the place); then fewer failed checks (so that
//! the reasons reported are those of the posture nearest to working); then the largest
//! worst-joint effort margin ratio min_j (limit_j − |τ_j|) / limit_j (the motor with
//! the least headroom decides); then the largest clearance. The spec's rule is the
//! same without the limits and the failure count, which only order infeasible candidates.

use std::cmp::Ordering;

use super::Candidate;

pub(super) fn compare(a: &Candidate, b: &Candidate) -> Ordering {
    let within = |c: &Candidate| !c.failures.iter().any(|f| f.code() == "limits");
    b.feasible
        .cmp(&a.feasible)
        .then(within(b).cmp(&within(a)))
        .then(a.failures.len().cmp(&b.failures.len()))
        .then(compare_feasible(
            (a.margin_ratio, a.clearance),
            (b.margin_ratio, b.clearance),
        ))
}

/// The order of two feasible candidates by their (margin ratio, clearance): `compare`
/// once its other keys are equal, as they are between feasible candidates (no failure,
/// so within the limits). The verdict (`verdict`) ranks by it alone.
pub(super) fn compare_feasible(a: (f64, f64), b: (f64, f64)) -> Ordering {
    b.0.total_cmp(&a.0).then(b.1.total_cmp(&a.1))
}
