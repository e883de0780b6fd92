//! What every IK solver shares: the slack of the limit tests, angle wrapping, and the
//! checks of targets (a pose's rotation block, a direction's length).

use std::f64::consts::{PI, TAU};

use crate::error::{check_finite, Error, Result};
use crate::lie::{norm, Se3, Vec3};

pub use crate::model::LIMIT_SLACK;

/// How far a target's rotation block may be from orthonormal: looser than a model's
/// placements (1e-9), because targets often come from rounded files.
pub const TARGET_ROTATION_TOLERANCE: f64 = 1e-6;

/// An angle in [−π, π).
///
/// ```
/// use nutarm_core::algo::ik::common::wrap;
/// assert_eq!(wrap(std::f64::consts::PI), -std::f64::consts::PI);
/// assert!((wrap(7.0) - (7.0 - std::f64::consts::TAU)).abs() < 1e-15);
/// ```
pub fn wrap(a: f64) -> f64 {
    if (-PI..PI).contains(&a) {
        return a; // most angles, e.g. from atan2: skip the division
    }
    let w = (a + PI).rem_euclid(TAU) - PI;
    if w >= PI {
        -PI
    } else {
        w
    }
}

/// Fails unless a target pose is finite and its rotation block is a rotation (within
/// `TARGET_ROTATION_TOLERANCE`).
pub fn check_target_pose(t: &Se3) -> Result<()> {
    check_finite("target", &t.trans)?;
    check_finite("target rotation", t.rot.as_flattened())?;
    if let Some((err, det)) = crate::lie::rotation_defect(&t.rot, TARGET_ROTATION_TOLERANCE) {
        return Err(Error::NotRotation {
            what: "the target pose's rotation block".into(),
            defect: err,
            det,
        });
    }
    Ok(())
}

/// `v` scaled to length 1; an error naming `what` if it is not finite or has no length.
pub fn unit_vector(what: &str, v: Vec3) -> Result<Vec3> {
    check_finite(what, &v)?;
    let n = norm(v);
    if n < 1e-12 {
        return Err(Error::ZeroDirection {
            name: what.into(),
            value: v,
            direction: "a direction",
        });
    }
    Ok([v[0] / n, v[1] / n, v[2] / n])
}

/// |v| without squaring the entries, so that it neither overflows (beyond ~1e154) nor
/// underflows (below ~1e-154): targets of any finite size get their true distance.
///
/// ```
/// use nutarm_core::algo::ik::common::robust_norm;
/// assert!((robust_norm([3e200, 4e200, 0.0]) / 5e200 - 1.0).abs() < 1e-15);
/// assert!((robust_norm([3e-200, 0.0, 4e-200]) / 5e-200 - 1.0).abs() < 1e-15);
/// assert!(nutarm_core::lie::norm([3e200, 4e200, 0.0]).is_infinite()); // x² overflows
/// ```
pub fn robust_norm(v: Vec3) -> f64 {
    robust_sqrt_of_squares(v[0] * v[0] + v[1] * v[1] + v[2] * v[2], || {
        v[0].hypot(v[1]).hypot(v[2])
    })
}

/// √(x² + y²) as `robust_norm` computes it: `hypot` only where the squares would
/// overflow or underflow, so that the closed form's inner loop does not pay for it.
///
/// ```
/// use nutarm_core::algo::ik::common::robust_hypot;
/// assert_eq!(robust_hypot(3.0, 4.0), 5.0);
/// assert!((robust_hypot(3e-200, 4e-200) / 5e-200 - 1.0).abs() < 1e-15);
/// ```
pub fn robust_hypot(x: f64, y: f64) -> f64 {
    robust_sqrt_of_squares(x * x + y * y, || x.hypot(y))
}

/// The square root of a sum of squares where it neither overflows nor loses digits
/// to underflow (most targets: hypot costs ~10 ns a call), `fallback` outside.
#[inline(always)]
fn robust_sqrt_of_squares(squares: f64, fallback: impl FnOnce() -> f64) -> f64 {
    if (1e-290..1e290).contains(&squares) {
        squares.sqrt()
    } else {
        fallback()
    }
}
