//! Inputs checked against the chain: one finite value per joint, and each within its
//! joint's limits (with the slack `LIMIT_SLACK`), or clamped into them.

use super::{Model, LIMIT_SLACK};
use crate::error::{check_finite, Counted, Error, Result};

impl Model {
    /// Checks that `q` has one finite value per joint.
    pub fn check_q(&self, q: &[f64]) -> Result<()> {
        self.check_values("q", q)
    }

    /// Checks that `values`, named `what` in errors (e.g. "q0"), has one finite value
    /// per joint.
    pub fn check_values(&self, what: &str, values: &[f64]) -> Result<()> {
        self.check_len(what, values.len())?;
        check_finite(what, values)
    }

    /// Checks that an input named `what` has `got` values, one per joint.
    pub fn check_len(&self, what: &str, got: usize) -> Result<()> {
        crate::error::check_count(what, got, self.dof(), Counted::JOINTS)
    }

    /// Whether every value of `q` is within its joint's limits (see `limit_violation`).
    pub fn within_limits(&self, q: &[f64]) -> bool {
        self.first_outside_limits(q).is_none()
    }

    /// The first joint value outside its limits, as an error to raise or warn with.
    /// A value within 1e-9 (rad or m) of a limit counts as inside.
    pub fn limit_violation(&self, q: &[f64]) -> Option<Error> {
        let index = self.first_outside_limits(q)?;
        let j = &self.joints[index];
        let [lower, upper] = j.limits;
        Some(Error::OutOfLimits {
            index,
            joint: j.name.clone(),
            value: q[index],
            lower,
            upper,
        })
    }

    /// The joints whose value in `q` is outside their limits, in joint order (the rule of
    /// `within_limits`: the command line names each one).
    pub fn outside_limits(&self, q: &[f64]) -> Vec<usize> {
        (0..self.joints.len().min(q.len()))
            .filter(|&i| self.is_outside(i, q[i]))
            .collect()
    }

    fn first_outside_limits(&self, q: &[f64]) -> Option<usize> {
        (0..self.joints.len().min(q.len())).find(|&i| self.is_outside(i, q[i]))
    }

    /// Limits are compared with a slack of 1e-9 (rad or m) so that a limit converted
    /// from degrees and back still counts as inside.
    fn is_outside(&self, joint: usize, value: f64) -> bool {
        let [lower, upper] = self.joints[joint].limits;
        value < lower - LIMIT_SLACK || value > upper + LIMIT_SLACK
    }

    /// Each joint value of `q` clamped into that joint's limits, in place.
    pub fn clamp_to_limits(&self, q: &mut [f64]) {
        for (v, j) in q.iter_mut().zip(self.joints()) {
            *v = v.clamp(j.limits[0], j.limits[1]);
        }
    }
}
