//! One joint: what kind of motion, about which axis, where, and within which limits.

use crate::error::{check_finite, Error, ModelError, Result};
use crate::lie::{norm, Se3, Twist, Vec3};

/// The motion a joint allows along its axis.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum JointKind {
    /// Rotation about the axis; q in radians.
    Revolute,
    /// Translation along the axis; q in metres.
    Prismatic,
    /// Rotation about the axis with `pitch` metres of travel along it per radian
    /// (a nut on its thread); q in radians.
    Helical { pitch: f64 },
}

impl JointKind {
    /// "revolute", "prismatic" or "helical", as URDF and the Python face name them.
    pub fn name(self) -> &'static str {
        match self {
            JointKind::Revolute => "revolute",
            JointKind::Prismatic => "prismatic",
            JointKind::Helical { .. } => "helical",
        }
    }
}

#[derive(Clone, Debug, PartialEq)]
pub struct Joint {
    pub name: String,
    pub kind: JointKind,
    /// Pose of this joint's frame in the previous link's frame at q = 0.
    pub placement: Se3,
    /// Unit axis in this joint's frame, through its origin.
    pub axis: Vec3,
    /// [lower, upper] in rad or m; infinite for a joint without limits.
    pub limits: [f64; 2],
}

impl Joint {
    /// The range sampled for random configurations: the limits where they are finite;
    /// an open side 2π (revolute) or 2 (prismatic and helical) beyond the finite one;
    /// [−π, π] or [−1, 1] with no limit at all. IK restarts, `nutarm check` and the
    /// report's sweeps all draw from it.
    ///
    /// ```
    /// # use nutarm_core::{Joint, JointKind, lie::Se3};
    /// let j = |kind, limits| Joint { name: "j".into(), kind, placement: Se3::IDENTITY, axis: [0.0, 0.0, 1.0], limits };
    /// let inf = f64::INFINITY;
    /// assert_eq!(j(JointKind::Revolute, [-inf, inf]).sampling_range(), [-std::f64::consts::PI, std::f64::consts::PI]);
    /// assert_eq!(j(JointKind::Prismatic, [0.5, inf]).sampling_range(), [0.5, 2.5]);
    /// ```
    pub fn sampling_range(&self) -> [f64; 2] {
        let [lo, hi] = self.limits;
        let span = if self.kind == JointKind::Revolute {
            std::f64::consts::PI
        } else {
            1.0
        };
        match (lo.is_finite(), hi.is_finite()) {
            (true, true) => [lo, hi],
            (true, false) => [lo, lo + 2.0 * span],
            (false, true) => [hi - 2.0 * span, hi],
            (false, false) => [-span, span],
        }
    }

    /// The joint's unit twist in its own frame: q̇ times this is the twist of the
    /// next link relative to the previous one, expressed in the joint frame.
    #[inline]
    pub fn unit_twist(&self) -> Twist {
        let a = self.axis;
        match self.kind {
            JointKind::Revolute => Twist { w: a, v: [0.0; 3] },
            JointKind::Prismatic => Twist { w: [0.0; 3], v: a },
            JointKind::Helical { pitch } => Twist {
                w: a,
                v: [pitch * a[0], pitch * a[1], pitch * a[2]],
            },
        }
    }

    /// The motion exp([S] q) of the joint frame, about or along the axis.
    #[inline]
    pub fn motion(&self, q: f64) -> Se3 {
        let a = self.axis;
        match self.kind {
            JointKind::Revolute => Se3::rotation_about(a, q),
            JointKind::Prismatic => Se3::from_translation([q * a[0], q * a[1], q * a[2]]),
            JointKind::Helical { pitch } => {
                let mut t = Se3::rotation_about(a, q);
                t.trans = [pitch * q * a[0], pitch * q * a[1], pitch * q * a[2]];
                t
            }
        }
    }

    /// The pose of the link this joint moves, from the pose of its parent link:
    /// `parent · placement · exp([S] q)`, without building either factor as a matrix.
    /// (`motion` is the same exponential, spelt out; `Model` keeps the `Step`.)
    pub fn move_link(&self, parent: &Se3, q: f64) -> Se3 {
        super::step::Step::of(self).move_link(parent, q)
    }

    /// Normalises the axis and checks every number; `index` names the joint in errors.
    pub(crate) fn validate(&mut self, index: usize) -> Result<()> {
        let who = format!("joint {index} ('{}')", self.name);
        check_finite(&format!("{who} axis"), &self.axis)?;
        let n = norm(self.axis);
        if n < 1e-12 {
            return Err(Error::Model(ModelError::ZeroAxis {
                index,
                joint: self.name.clone(),
            }));
        }
        self.axis = [self.axis[0] / n, self.axis[1] / n, self.axis[2] / n];
        super::check_pose(&format!("{who} placement"), &self.placement)?;
        if let JointKind::Helical { pitch } = self.kind {
            check_finite(&format!("{who} pitch"), &[pitch])?;
        }
        let [lo, hi] = self.limits;
        if lo.is_nan() || hi.is_nan() || lo > hi {
            return Err(Error::Model(ModelError::BadLimits {
                index,
                joint: self.name.clone(),
                lower: lo,
                upper: hi,
            }));
        }
        Ok(())
    }
}
