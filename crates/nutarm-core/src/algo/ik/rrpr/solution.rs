//! What the nut arm's closed form returns: solutions per branch with their limit
//! status, the position-only family over the tool pitch, and why a target is out of
//! reach, each outcome with its text (`Display`) in one vocabulary.

use std::fmt;

/// Which side of the base the boom points to.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Branch {
    /// The boom leans towards the target: q0 = atan2(py, px).
    Front,
    /// The base turned half a turn away from the target: q0 + π and the mirrored
    /// pitch. The boom leans back over the base (|q1| > 90°) or the elbow folds the
    /// tool back to the target, where the limits allow.
    Back,
}

impl Branch {
    pub const BOTH: [Branch; 2] = [Branch::Front, Branch::Back];

    /// "front" or "back".
    pub fn name(self) -> &'static str {
        match self {
            Branch::Front => "front",
            Branch::Back => "back",
        }
    }
}

impl fmt::Display for Branch {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.write_str(self.name())
    }
}

/// A joint value outside its limits.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct LimitHit {
    pub joint: usize,
    pub value: f64,
    pub lower: f64,
    pub upper: f64,
}

/// One closed-form solution and whether the limits allow it.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Solution {
    pub q: [f64; 4],
    pub branch: Branch,
    /// The first joint (in chain order) outside its limits; `None` if q is within limits.
    pub blocked: Option<LimitHit>,
}

impl Solution {
    pub fn within_limits(&self) -> bool {
        self.blocked.is_none()
    }
}

/// Why no solution within the limits exists, with the numbers that show it.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum Unreachable {
    /// The target (or, for a given pitch, the elbow) is farther from the shoulder than
    /// the arm reaches with the slider at its upper limit.
    BeyondOuterReach { distance: f64, reach: f64 },
    /// Closer to the shoulder than the arm folds with the slider at its lower limit.
    InsideInnerReach { distance: f64, reach: f64 },
    /// Within reach, but every solution needs this joint beyond its limits.
    Blocked(LimitHit),
}

impl Unreachable {
    /// A sentence naming the numbers, and the joint by its name in `names` (by its
    /// index where `names` has none).
    pub fn describe(&self, names: &[&str]) -> String {
        match *self {
            Unreachable::BeyondOuterReach { distance, reach } => format!(
                "beyond the outer reach: {distance:.9} m from the shoulder, the arm reaches {reach:.9} m"
            ),
            Unreachable::InsideInnerReach { distance, reach } => format!(
                "inside the inner reach: {distance:.9} m from the shoulder, the arm folds no closer \
                 than {reach:.9} m (slider at its lower limit)"
            ),
            Unreachable::Blocked(hit) => {
                let name = match names.get(hit.joint) {
                    Some(n) => format!("'{n}'"),
                    None => hit.joint.to_string(),
                };
                format!(
                    "blocked by the limits of joint {name}: it would need {:.9}, its limits are [{:.9}, {:.9}]",
                    hit.value, hit.lower, hit.upper
                )
            }
        }
    }
}

/// The sentence of `describe`, joints named by index.
impl fmt::Display for Unreachable {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.write_str(&self.describe(&[]))
    }
}

/// The result of a position-plus-pitch solve: both branches, each flagged.
#[derive(Clone, Debug, PartialEq)]
pub struct PitchSolutions {
    pub solutions: [Solution; 2],
    /// True when the target is on the base axis: q0 was taken from the hint (or 0).
    pub yaw_free: bool,
    /// Set when neither branch is within limits.
    pub reason: Option<Unreachable>,
}

/// One branch of the position-only family: the tool pitches (front-plane φ) it allows.
#[derive(Clone, Debug, PartialEq)]
pub struct BranchFamily {
    pub branch: Branch,
    pub yaw: f64,
    /// Closed arcs [from, to] of φ, from ∈ [−π, π), to ∈ [from, from + 2π], in increasing
    /// order of `from`; a single point has from = to. The whole circle is [−π, π].
    pub pitch_intervals: Vec<[f64; 2]>,
}

/// The position-only solution set: a one-parameter family over the tool pitch.
#[derive(Clone, Debug, PartialEq)]
pub struct Family {
    pub branches: [BranchFamily; 2],
    pub yaw_free: bool,
    /// The solution picked by the rule of `RrprGeometry::family`; `None` if unreachable.
    pub pick: Option<Solution>,
    pub reason: Option<Unreachable>,
}

/// A full-pose solve: the solution that reaches the position exactly with the
/// orientation nearest to the target's, and how far off that orientation is.
#[derive(Clone, Debug, PartialEq)]
pub struct PoseSolution {
    pub solution: Option<Solution>,
    /// Angle (rad) between the reached and the target orientation; 0 when unreachable.
    pub orientation_error: f64,
    pub yaw_free: bool,
    pub reason: Option<Unreachable>,
}
