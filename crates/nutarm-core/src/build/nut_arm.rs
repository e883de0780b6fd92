//! The built-in RRPR nut-tightening arm of the seed report, with the geometry of
//! docs/conventions.md: base yaw about +z; shoulder pitch about −y through (0, 0, L0), positive
//! raising the boom; extension along the boom; elbow pitch about −y through the elbow
//! at L1 + q2 along the boom; tool L3 beyond the elbow, identity rotation at home.
//!
//! Its space screws (ω, v), with v = −ω × r for a point r on the axis:
//!   S0 = (0, 0, 1,  0, 0, 0)
//!   S1 = (0, −1, 0, L0, 0, 0)        r = (0, 0, L0)
//!   S2 = (0, 0, 0,  1, 0, 0)         prismatic along x
//!   S3 = (0, −1, 0, L0, 0, −L1)      r = (L1, 0, L0)
//! The seed's table prints v3 = (L0, 0, L1): the sign of its last entry is wrong.

use super::{from_poe, JointOptions};
use crate::algo::ik::rrpr::{check_lengths, JOINT_NAMES};
use crate::error::{check_finite, Result};
use crate::lie::{Se3, Vec3};
use crate::model::{Inertia, Model, PointMass};

/// Lengths (m) and point masses (kg) of the arm.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct NutArmParams {
    /// L0 (base to shoulder), L1 (shoulder to elbow at q2 = 0), L3 (elbow to tool).
    pub lengths: [f64; 3],
    /// Point masses at the shoulder, the elbow and the tool point.
    pub masses: [f64; 3],
}

impl Default for NutArmParams {
    fn default() -> Self {
        NutArmParams {
            lengths: [0.5, 1.1, 0.5],
            masses: [0.05, 0.10, 0.05],
        }
    }
}

/// Joint limits: yaw ±180°, shoulder [−89°, 90°], slider [0, 1] m, elbow ±179°.
pub fn limits() -> [[f64; 2]; 4] {
    let deg = std::f64::consts::PI / 180.0;
    [
        [-180.0 * deg, 180.0 * deg],
        [-89.0 * deg, 90.0 * deg],
        [0.0, 1.0],
        [-179.0 * deg, 179.0 * deg],
    ]
}

/// The built-in arm with these lengths and masses.
///
/// ```
/// use nutarm_core::build::{nut_arm, NutArmParams};
/// let arm = nut_arm(&NutArmParams { lengths: [5.0, 11.0, 5.0], ..Default::default() })?;
/// assert_eq!(arm.dof(), 4);
/// # Ok::<(), nutarm_core::Error>(())
/// ```
pub fn nut_arm(params: &NutArmParams) -> Result<Model> {
    check_lengths(&params.lengths)?;
    let [l0, l1, l3] = params.lengths;
    let screws = [
        [0.0, 0.0, 1.0, 0.0, 0.0, 0.0],
        [0.0, -1.0, 0.0, l0, 0.0, 0.0],
        [0.0, 0.0, 0.0, 1.0, 0.0, 0.0],
        [0.0, -1.0, 0.0, l0, 0.0, -l1],
    ];
    let home = Se3::from_translation([l1 + l3, 0.0, l0]);
    let options = JointOptions {
        names: Some(JOINT_NAMES.iter().map(|s| s.to_string()).collect()),
        limits: Some(limits().to_vec()),
    };
    let model = from_poe(&screws, &home, &options)?;
    let [shoulder, elbow, tool] = params.masses;
    let masses = vec![
        point_mass_at_home(&model, 1, shoulder, [0.0, 0.0, l0])?,
        point_mass_at_home(&model, 3, elbow, [l1, 0.0, l0])?,
        point_mass_at_home(&model, 4, tool, [l1 + l3, 0.0, l0])?,
    ];
    model.with_point_masses(masses)
}

/// A point mass on `link` given by its position in the base frame at q = 0.
pub fn point_mass_at_home(
    model: &Model,
    link: usize,
    mass: f64,
    p_home: Vec3,
) -> Result<PointMass> {
    check_finite("the mass position", &p_home)?;
    let body = super::model_file::body_at_home(model, link, &Inertia::point(mass, p_home))?;
    let com = body.inertia.com;
    Ok(PointMass { link, mass, com })
}
