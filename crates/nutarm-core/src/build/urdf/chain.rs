//! The serial chain from a base link to a tip link of a URDF tree, as a `Model`: fixed
//! joints folded into the next placement, inertials carried onto the moving links, the
//! joints a serial chain cannot hold refused with the reason.

use super::parse::{Description, Motion, UrdfJoint};
use super::tree::{err, joint_element, Tree};
use super::UrdfChain;
use crate::error::Result;
use crate::lie::Se3;
use crate::model::{Body, Inertia, Joint, JointKind, LinkFrame, Model, MotionLimits};

/// The serial chain of `chain` in a checked description.
///
/// Fixed joints fold into the next placement (or the tool). Every link below the
/// base carries its inertial as a body, expressed in the frame of the moving link it
/// rides on; joints off the chain (a gripper's fingers, say) are frozen at 0.
pub(super) fn build(d: &Description, chain: &UrdfChain) -> Result<Model> {
    let tree = Tree::new(d)?;
    let base = match &chain.base {
        Some(name) => tree.link("base", name)?,
        None => tree.root(),
    };
    let below = tree.subtree(base);
    let tip = match &chain.tip {
        Some(name) => tree.link("tip", name)?,
        None => single_leaf(&tree, &below)?,
    };
    let path = tree.path(base, tip)?;
    let mut on_path = vec![false; d.joints.len()];
    for &j in &path {
        on_path[j] = true;
    }

    // For each link: the moving link it rides on (0 = base) and its frame in that link's frame.
    let mut rides_on: Vec<Option<(usize, Se3)>> = vec![None; d.links.len()];
    rides_on[base] = Some((0, Se3::IDENTITY));
    let mut joints = Vec::new();
    let mut motion_limits = Vec::new();
    let mut armature = Vec::new();
    for &link in &below[1..] {
        let j = tree.parent_joint[link].unwrap_or_default();
        let joint = &d.joints[j];
        let Some((carrier, frame)) = rides_on[tree.ends[j].0] else {
            continue;
        };
        let placement = frame.compose(&joint.origin);
        let moving = if on_path[j] {
            tree.chain_kind(joint)?
        } else {
            None
        };
        rides_on[link] = if let Some(kind) = moving {
            joints.push(Joint {
                name: joint.name.clone(),
                kind,
                placement,
                axis: joint.axis,
                limits: joint.limits,
            });
            motion_limits.push(MotionLimits {
                effort: joint.effort,
                velocity: joint.velocity,
                acceleration: f64::INFINITY,
            });
            armature.push(joint.armature);
            Some((joints.len(), Se3::IDENTITY))
        } else {
            Some((carrier, placement))
        };
    }
    let tool = rides_on[tip].map_or(Se3::IDENTITY, |(_, t)| t);
    let bodies = below
        .iter()
        .filter_map(|&l| {
            let inertial = d.links[l].inertial?;
            let (link, frame) = rides_on[l]?;
            let own = Inertia {
                mass: inertial.mass,
                com: inertial.com,
                rotational: inertial.rotational,
            };
            let has_inertia = inertial.mass > 0.0 || own.rotational != Inertia::ZERO.rotational;
            has_inertia.then(|| Body {
                link,
                inertia: own.transformed(&frame),
            })
        })
        .collect();
    // What the chain's own checks still find (say, fixed offsets that overflow when
    // folded together) belongs to no one element: it is put on <robot>.
    let mut frames: Vec<LinkFrame> = below
        .iter()
        .filter_map(|&l| {
            let (link, offset) = rides_on[l]?;
            let name = d.links[l].name.clone();
            Some(LinkFrame { name, link, offset })
        })
        .collect();
    if !frames.iter().any(|f| f.name == "tool") {
        let link = joints.len();
        frames.push(LinkFrame {
            name: "tool".into(),
            link,
            offset: tool,
        });
    }
    crate::build::chain(joints, tool, Vec::new())
        .and_then(|m| m.with_bodies(bodies))
        .and_then(|m| m.with_frames(frames))
        .and_then(|m| m.with_motion_limits(motion_limits))
        .and_then(|m| m.with_armature(armature))
        .map_err(|e| err(d.robot_line, "<robot>".into(), e.to_string()))
}

impl Tree<'_> {
    /// What a joint on the chain becomes (`None`: a fixed joint, folded into the next
    /// placement); the joints a serial chain of independent one-axis joints cannot hold
    /// are refused, saying why.
    fn chain_kind(&self, joint: &UrdfJoint) -> Result<Option<JointKind>> {
        let refuse = |why: String| err(joint.line, joint_element(joint), why);
        if joint.motion == Motion::Fixed {
            return Ok(None); // a <mimic> on a fixed joint couples nothing
        }
        if let Some(m) = &joint.mimics {
            let missing = if self.joint_names.contains_key(m.as_str()) {
                ""
            } else {
                ", which this robot does not have"
            };
            return Err(refuse(format!(
                "it mimics joint '{m}'{missing}: a coupled joint cannot be part of the chain, \
                 whose joints move independently (choose a base and tip that leave it out)"
            )));
        }
        let (what, dof) = match joint.motion {
            Motion::Revolute => return Ok(Some(JointKind::Revolute)),
            Motion::Prismatic => return Ok(Some(JointKind::Prismatic)),
            Motion::Fixed => return Ok(None),
            Motion::Floating => ("floating", 6),
            Motion::Planar => ("planar", 3),
        };
        Err(refuse(format!(
            "it is a {what} joint ({dof} degrees of freedom) on the chain, which holds \
             one-axis joints only: choose a base link below it"
        )))
    }
}

/// The one link below the base without children, or an error listing them all.
fn single_leaf(tree: &Tree, below: &[usize]) -> Result<usize> {
    let leaves: Vec<usize> = below
        .iter()
        .copied()
        .filter(|&l| tree.child_joints[l].is_empty())
        .collect();
    match leaves[..] {
        [leaf] => Ok(leaf),
        _ => {
            let names: Vec<&str> = leaves
                .iter()
                .map(|&l| tree.d.links[l].name.as_str())
                .collect();
            Err(err(
                tree.d.robot_line,
                "<robot>".into(),
                format!(
                    "the robot has {} leaf links ({}): say which one is the tool with tip=",
                    names.len(),
                    names.join(", ")
                ),
            ))
        }
    }
}
