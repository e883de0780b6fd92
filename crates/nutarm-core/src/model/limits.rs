//! How hard and how fast a joint may be driven, beyond where it may go.

use crate::error::{Error, Result};

/// Bounds on a joint's effort (N·m, or N for a prismatic joint), velocity (rad/s or m/s)
/// and acceleration (rad/s² or m/s²), each on the magnitude; `inf` where unlimited.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct MotionLimits {
    pub effort: f64,
    pub velocity: f64,
    pub acceleration: f64,
}

impl Default for MotionLimits {
    fn default() -> Self {
        MotionLimits::UNLIMITED
    }
}

impl MotionLimits {
    pub const UNLIMITED: MotionLimits = MotionLimits {
        effort: f64::INFINITY,
        velocity: f64::INFINITY,
        acceleration: f64::INFINITY,
    };

    /// Each bound must be positive (a bound of 0 would forbid motion): `inf` or a
    /// positive number.
    pub(crate) fn validate(&self, index: usize, joint: &str) -> Result<()> {
        let named = [
            ("effort", self.effort),
            ("velocity", self.velocity),
            ("acceleration", self.acceleration),
        ];
        match named.iter().find(|(_, v)| v.is_nan() || *v <= 0.0) {
            None => Ok(()),
            Some(&(kind, value)) => Err(Error::MotionLimit {
                index,
                joint: joint.to_string(),
                kind,
                value,
            }),
        }
    }
}
