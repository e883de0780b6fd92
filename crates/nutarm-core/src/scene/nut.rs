//! A nut to tighten, kept as data: the task module gives it meaning.

use crate::error::{check_finite, Error, ModelError, Result};
use crate::lie::{norm, Vec3};

#[derive(Clone, Debug, PartialEq)]
pub struct Nut {
    pub name: String,
    /// The point on the bolt axis where the socket's tip sits on the nut, m.
    pub position: Vec3,
    /// Unit vector along the bolt, out of the surface toward the tool.
    pub axis: Vec3,
    /// The torque the socket applies about −axis, N·m: positive tightens, negative
    /// loosens (see `breakaway`).
    pub torque: f64,
    /// The factor on `torque` the socket must be able to give once: a seized nut's
    /// breakaway (1: none). The efforts are those of `torque · breakaway`.
    pub breakaway: f64,
    /// The force pressing the socket onto the nut, N.
    pub push: f64,
    /// The largest angle between the tool axis and the bolt the socket accepts, rad.
    pub tolerance: f64,
    /// The length of the straight approach along the bolt before the seat, m.
    pub standoff: f64,
    /// The length at the socket's tip allowed to touch the nut, m.
    pub seat: f64,
}

impl Nut {
    /// A nut at `position` on a bolt along `axis`, with the defaults: no torque or
    /// push, no breakaway, exact alignment, a 5 cm approach, no seat length.
    pub fn new(name: &str, position: Vec3, axis: Vec3) -> Nut {
        Nut {
            name: name.to_string(),
            position,
            axis,
            torque: 0.0,
            breakaway: 1.0,
            push: 0.0,
            tolerance: 0.0,
            standoff: 0.05,
            seat: 0.0,
        }
    }

    /// Checks every number and normalises the axis; the error names the field.
    pub fn validated(mut self) -> std::result::Result<Nut, (&'static str, String)> {
        let finite =
            |key: &'static str, v: &[f64]| check_finite(key, v).map_err(|e| (key, e.to_string()));
        finite("position", &self.position)?;
        finite("axis", &self.axis)?;
        let n = norm(self.axis);
        if n < 1e-12 {
            return Err((
                "axis",
                format!("axis = {:?}: a bolt's axis must not be zero", self.axis),
            ));
        }
        self.axis = self.axis.map(|c| c / n);
        finite("torque", &[self.torque])?;
        finite("breakaway", &[self.breakaway])?;
        if self.breakaway < 1.0 {
            return Err((
                "breakaway",
                format!(
                    "breakaway = {}: the factor on the torque a seized nut needs is at least 1",
                    self.breakaway
                ),
            ));
        }
        let fields = [
            ("push", self.push),
            ("tolerance", self.tolerance),
            ("standoff", self.standoff),
            ("seat", self.seat),
        ];
        for (key, v) in fields {
            finite(key, &[v])?;
            if v < 0.0 {
                return Err((key, format!("{key} = {v}: it must not be negative")));
            }
        }
        if self.tolerance > std::f64::consts::FRAC_PI_2 {
            return Err((
                "tolerance",
                format!("tolerance = {} rad is over 90°", self.tolerance),
            ));
        }
        Ok(self)
    }

    /// As `validated`, the problem as a `Model` error naming the nut.
    pub fn checked(self) -> Result<Nut> {
        let name = self.name.clone();
        self.validated()
            .map_err(|(_, message)| Error::Model(ModelError::BadNut { name, message }))
    }
}
