//! Denavit–Hartenberg tables in either convention; the caller must say which.
//!
//! - standard (Denavit–Hartenberg): ⁱ⁻¹Tᵢ = Rz(θᵢ) Tz(dᵢ) Tx(aᵢ) Rx(αᵢ); joint i moves
//!   about or along z of frame i − 1, at the start of its row.
//! - modified (Craig): ⁱ⁻¹Tᵢ = Rx(αᵢ₋₁) Tx(aᵢ₋₁) Rz(θᵢ) Tz(dᵢ); joint i moves about or
//!   along z of frame i, at the end of its row.
//!
//! A row's joint variable (θ for a revolute joint, d for a prismatic one) holds that
//! joint's value at q = 0 (its offset): θᵢ = qᵢ + θ_row. Fixed rows move nothing and
//! fold into the neighbouring placement or the tool.

use std::str::FromStr;

use super::JointOptions;
use crate::error::{check_finite, Counted, Error, Result};
use crate::lie::Se3;
use crate::model::{check_pose, Joint, JointKind, Model};

#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum DhConvention {
    Standard,
    Modified,
}

impl FromStr for DhConvention {
    type Err = Error;
    fn from_str(s: &str) -> Result<DhConvention> {
        match s {
            "standard" => Ok(DhConvention::Standard),
            "modified" => Ok(DhConvention::Modified),
            other => Err(Error::UnknownConvention(other.to_string())),
        }
    }
}

/// What a row's joint does: rotate (θ varies), slide (d varies), or nothing.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum DhJoint {
    Revolute,
    Prismatic,
    Fixed,
}

impl DhJoint {
    /// Reads 'R', 'P' or 'F' (either case).
    pub fn from_letter(c: char) -> Result<DhJoint> {
        match c.to_ascii_uppercase() {
            'R' => Ok(DhJoint::Revolute),
            'P' => Ok(DhJoint::Prismatic),
            'F' => Ok(DhJoint::Fixed),
            other => Err(Error::UnknownChoice {
                name: "joint_types".into(),
                value: other.to_string(),
                choices: "R (revolute), P (prismatic) or F (fixed)",
            }),
        }
    }
}

impl FromStr for DhJoint {
    type Err = Error;
    /// "revolute", "prismatic", "fixed" or their letters R, P, F, in either case.
    fn from_str(s: &str) -> Result<DhJoint> {
        match s.to_ascii_lowercase().as_str() {
            "revolute" => Ok(DhJoint::Revolute),
            "prismatic" => Ok(DhJoint::Prismatic),
            "fixed" => Ok(DhJoint::Fixed),
            w if w.chars().count() == 1 => DhJoint::from_letter(w.chars().next().unwrap_or(' ')),
            other => Err(Error::UnknownChoice {
                name: "joint_types".into(),
                value: other.into(),
                choices: "R, P or F (or revolute, prismatic, fixed)",
            }),
        }
    }
}

/// Puts each moving joint's offset (its value at q = 0) into its row's variable: θ for
/// a revolute joint (`angle_unit` radians per unit of the offset), d for a prismatic
/// one. A row that already gives its variable a value takes no offset as well.
pub fn apply_offsets(
    rows: &mut [DhRow],
    types: &[DhJoint],
    offsets: &[f64],
    angle_unit: f64,
) -> Result<()> {
    let moving: Vec<usize> = (0..types.len().min(rows.len()))
        .filter(|&i| types[i] != DhJoint::Fixed)
        .collect();
    if offsets.len() != moving.len() {
        return Err(Error::Shape {
            what: "offsets".into(),
            got: offsets.len(),
            expected: moving.len(),
            counted: Counted::Has {
                whole: "the table",
                parts: "moving joints",
            },
        });
    }
    for (k, (&i, &offset)) in moving.iter().zip(offsets).enumerate() {
        let (slot, column, scale) = match types[i] {
            DhJoint::Revolute => (&mut rows[i].theta, "theta", angle_unit),
            _ => (&mut rows[i].d, "d", 1.0),
        };
        if *slot != 0.0 {
            return Err(Error::DhOffsetTwice {
                row: i,
                column,
                value: *slot,
                index: k,
                offset,
            });
        }
        *slot = offset * scale;
    }
    Ok(())
}

/// One row of the table, lengths in metres and angles in radians. In the modified
/// convention `a` and `alpha` are the row's a_{i−1} and α_{i−1}.
#[derive(Clone, Copy, Debug, PartialEq, Default)]
pub struct DhRow {
    pub a: f64,
    pub alpha: f64,
    pub d: f64,
    pub theta: f64,
}

impl DhRow {
    /// The row's whole transform with its variable at its offset value.
    pub fn transform(&self, convention: DhConvention) -> Se3 {
        let (x, z) = ([1.0, 0.0, 0.0], [0.0, 0.0, 1.0]);
        let rz = Se3::rotation_about(z, self.theta);
        let tz = Se3::from_translation([0.0, 0.0, self.d]);
        let tx = Se3::from_translation([self.a, 0.0, 0.0]);
        let rx = Se3::rotation_about(x, self.alpha);
        match convention {
            DhConvention::Standard => rz.compose(&tz).compose(&tx).compose(&rx),
            DhConvention::Modified => rx.compose(&tx).compose(&rz).compose(&tz),
        }
    }
}

/// How a DH table is read beside its rows: the moving joints' values at q = 0 given
/// apart (`offsets`, the rows' variables left 0), angles (alpha, theta and revolute
/// offsets) in degrees, the tool transform, and the joints' names and limits.
#[derive(Clone, Debug, Default)]
pub struct DhOptions {
    pub offsets: Option<Vec<f64>>,
    pub degrees: bool,
    pub tool: Se3,
    pub joints: JointOptions,
}

/// `from_dh` of a table as a user writes it (`DhOptions`): its angles converted to
/// radians and the offsets applied first.
pub fn from_dh_table(
    mut rows: Vec<DhRow>,
    convention: DhConvention,
    types: &[DhJoint],
    options: &DhOptions,
) -> Result<Model> {
    let unit = if options.degrees {
        std::f64::consts::PI / 180.0
    } else {
        1.0
    };
    for r in &mut rows {
        r.alpha *= unit;
        r.theta *= unit;
    }
    if let Some(offsets) = &options.offsets {
        apply_offsets(&mut rows, types, offsets, unit)?;
    }
    from_dh(&rows, convention, types, &options.tool, &options.joints)
}

/// Builds a chain from a DH table; `types[i]` says what row i's joint does and
/// `tool` is appended after the last row. Names and limits are per moving joint.
pub fn from_dh(
    rows: &[DhRow],
    convention: DhConvention,
    types: &[DhJoint],
    tool: &Se3,
    options: &JointOptions,
) -> Result<Model> {
    let table = Counted::Has {
        whole: "the DH table",
        parts: "rows",
    };
    crate::error::check_count("joint_types", types.len(), rows.len(), table)?;
    check_pose("the tool transform", tool)?;
    let dof = types.iter().filter(|t| **t != DhJoint::Fixed).count();
    let (names, limits) = options.resolve(dof)?;
    let mut joints = Vec::with_capacity(dof);
    // The fixed transform from the last link frame that no joint has absorbed yet.
    let mut pending = Se3::IDENTITY;
    for (i, (row, ty)) in rows.iter().zip(types).enumerate() {
        check_finite(
            &format!("DH row {i}"),
            &[row.a, row.alpha, row.d, row.theta],
        )?;
        let row_t = row.transform(convention);
        let kind = match ty {
            DhJoint::Fixed => {
                pending = pending.compose(&row_t);
                continue;
            }
            DhJoint::Revolute => JointKind::Revolute,
            DhJoint::Prismatic => JointKind::Prismatic,
        };
        let k = joints.len();
        let placement = match convention {
            DhConvention::Standard => pending,
            DhConvention::Modified => pending.compose(&row_t),
        };
        joints.push(Joint {
            name: names[k].clone(),
            kind,
            placement,
            axis: [0.0, 0.0, 1.0],
            limits: limits[k],
        });
        pending = match convention {
            DhConvention::Standard => row_t,
            DhConvention::Modified => Se3::IDENTITY,
        };
    }
    super::chain(joints, pending.compose(tool), Vec::new())
}
