//! What dynamics reads from URDF: a link's `<inertia>`, a joint's
//! `<limit effort velocity>` and its `<dynamics armature>`.
//!
//! `armature` is nutarm's extension of URDF's `<dynamics damping friction>` (other
//! readers ignore an unknown attribute): the rotor inertia reflected through the gear,
//! J_rotor·N² in kg·m² (kg for a prismatic joint), as Pinocchio's `model.armature`.
//!
//! URDF has no way to say "unlimited": a missing attribute, 0 (the common placeholder)
//! and the largest double (what `to_urdf` writes for an unlimited joint) all read as ∞.

use roxmltree::Node;

use super::{child, Context, Motion};
use crate::error::Result;
use crate::lie::Mat3;
use crate::model::Inertia;

impl Context {
    /// The `<inertia ixx ixy ixz iyy iyz izz>` of an `<inertial>`, given in the axes of
    /// its `<origin rpy>` (rotation `rot` from the link frame), returned in the link's
    /// axes: R I Rᵀ. A missing element or attribute is 0.
    pub(super) fn rotational_inertia(&self, inertial: Node, rot: &Mat3) -> Result<Mat3> {
        let Some(node) = child(inertial, "inertia") else {
            return Ok([[0.0; 3]; 3]);
        };
        let read =
            |attr| -> Result<f64> { Ok(self.optional::<1>(node, attr)?.map_or(0.0, |[v]| v)) };
        let (xx, xy, xz) = (read("ixx")?, read("ixy")?, read("ixz")?);
        let (yy, yz, zz) = (read("iyy")?, read("iyz")?, read("izz")?);
        let body = Inertia {
            mass: 0.0,
            com: [0.0; 3],
            rotational: [[xx, xy, xz], [xy, yy, yz], [xz, yz, zz]],
        };
        body.validate("the inertia")
            .map_err(|e| self.fail(node, e.to_string()))?;
        let rotation = crate::lie::Se3::from_rotation(*rot);
        Ok(body.transformed(&rotation).rotational)
    }

    /// `[effort, velocity]` from the `<limit>` of a moving joint; ∞ where absent.
    pub(super) fn effort_velocity(&self, joint: Node, motion: Motion) -> Result<[f64; 2]> {
        let unlimited = [f64::INFINITY; 2];
        let Some(node) = child(joint, "limit").filter(|_| motion != Motion::Fixed) else {
            return Ok(unlimited);
        };
        let mut out = unlimited;
        for (slot, attr) in out.iter_mut().zip(["effort", "velocity"]) {
            let Some([v]) = self.optional::<1>(node, attr)? else {
                continue;
            };
            if v < 0.0 {
                return Err(self.fail(
                    node,
                    format!("{attr} = {v}: a limit on a magnitude must not be negative"),
                ));
            }
            if v > 0.0 && v < f64::MAX {
                *slot = v;
            }
        }
        Ok(out)
    }

    /// `<dynamics armature>` of a joint; 0 where absent.
    pub(super) fn armature(&self, joint: Node) -> Result<f64> {
        let Some(node) = child(joint, "dynamics") else {
            return Ok(0.0);
        };
        match self.optional::<1>(node, "armature")? {
            None => Ok(0.0),
            Some([v]) if v >= 0.0 => Ok(v),
            Some([v]) => Err(self.fail(
                node,
                format!("armature = {v} kg·m²: a rotor inertia must not be negative"),
            )),
        }
    }
}
