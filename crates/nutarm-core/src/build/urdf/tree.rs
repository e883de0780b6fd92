//! The links and joints of a URDF as a tree: names resolved, one parent per link,
//! one root, no cycles; then the serial chain from a base link to a tip link.

use std::collections::HashMap;

use super::parse::{Description, Motion, UrdfJoint};
use super::UrdfChain;
use crate::error::{Error, Result};
use crate::lie::Se3;
use crate::model::{Body, Inertia, Joint, JointKind, LinkFrame, Model, MotionLimits};

/// Link and joint indices of a checked description.
struct Tree<'d> {
    d: &'d Description,
    /// The joint whose child each link is; `None` for the root.
    parent_joint: Vec<Option<usize>>,
    /// The joints whose parent each link is.
    child_joints: Vec<Vec<usize>>,
    /// Each joint's (parent, child) link indices.
    ends: Vec<(usize, usize)>,
    link_index: HashMap<&'d str, usize>,
    joint_names: HashMap<&'d str, usize>,
}

fn err(line: usize, element: String, message: String) -> Error {
    Error::Parse {
        line,
        element,
        message,
    }
}

fn joint_element(j: &UrdfJoint) -> String {
    format!("<joint name=\"{}\">", j.name)
}

impl<'d> Tree<'d> {
    fn new(d: &'d Description) -> Result<Tree<'d>> {
        if d.links.is_empty() {
            return Err(err(
                d.robot_line,
                "<robot>".into(),
                "the robot has no <link> elements".into(),
            ));
        }
        let mut link_index: HashMap<&str, usize> = HashMap::new();
        for (i, link) in d.links.iter().enumerate() {
            if let Some(&k) = link_index.get(link.name.as_str()) {
                return Err(err(
                    link.line,
                    format!("<link name=\"{}\">", link.name),
                    format!(
                        "the link name '{}' is already used on line {}",
                        link.name, d.links[k].line
                    ),
                ));
            }
            link_index.insert(link.name.as_str(), i);
        }
        let mut joint_names: HashMap<&str, usize> = HashMap::new();
        let mut parent_joint = vec![None; d.links.len()];
        let mut child_joints = vec![Vec::new(); d.links.len()];
        let mut ends = Vec::with_capacity(d.joints.len());
        for (j, joint) in d.joints.iter().enumerate() {
            let at = |message: String| err(joint.line, joint_element(joint), message);
            if let Some(&k) = joint_names.get(joint.name.as_str()) {
                return Err(at(format!(
                    "the joint name '{}' is already used on line {}",
                    joint.name, d.joints[k].line
                )));
            }
            joint_names.insert(joint.name.as_str(), j);
            let find = |role: &str, name: &str| {
                link_index.get(name).copied().ok_or_else(|| {
                    at(format!(
                        "its {role} link '{name}' is not a <link> of this robot"
                    ))
                })
            };
            let (parent, child) = (find("parent", &joint.parent)?, find("child", &joint.child)?);
            if let Some(other) = parent_joint[child] {
                let o: &UrdfJoint = &d.joints[other];
                return Err(at(format!(
                    "link '{}' has two parents: it is the child of joint '{}' (line {}) and of this joint",
                    joint.child, o.name, o.line
                )));
            }
            parent_joint[child] = Some(j);
            child_joints[parent].push(j);
            ends.push((parent, child));
        }
        let tree = Tree {
            d,
            parent_joint,
            child_joints,
            ends,
            link_index,
            joint_names,
        };
        tree.check_acyclic()?;
        Ok(tree)
    }

    /// Every link must reach a root by walking up its parents, and a walk that comes
    /// back to a link it passed is on a cycle. Each link is walked from once (walks stop
    /// at links already known to reach a root), so this is linear in the links. Then
    /// there must be exactly one root.
    fn check_acyclic(&self) -> Result<()> {
        let n = self.d.links.len();
        // 0: not seen; 1 + start: on the walk from `start`; usize::MAX: reaches a root.
        const ROOTED: usize = usize::MAX;
        let mut mark = vec![0; n];
        let mut walk = Vec::new();
        for start in 0..n {
            let mut link = start;
            while mark[link] == 0 {
                mark[link] = 1 + start;
                walk.push(link);
                match self.parent_joint[link] {
                    Some(j) => link = self.ends[j].0,
                    None => break,
                }
            }
            if mark[link] == 1 + start && self.parent_joint[link].is_some() {
                return Err(self.cycle_error(start));
            }
            for l in walk.drain(..) {
                mark[l] = ROOTED;
            }
        }
        let roots: Vec<&str> = (0..n)
            .filter(|&l| self.parent_joint[l].is_none())
            .map(|l| self.d.links[l].name.as_str())
            .collect();
        if roots.len() > 1 {
            let first = self
                .d
                .links
                .iter()
                .find(|l| l.name == roots[1])
                .map_or(1, |l| l.line);
            return Err(err(
                first,
                format!("<link name=\"{}\">", roots[1]),
                format!(
                    "the robot has {} root links ({}): URDF describes one tree, so every link but one \
                     must be some joint's child",
                    roots.len(),
                    roots.join(", ")
                ),
            ));
        }
        Ok(())
    }

    /// The error for a cycle that `start` walks into, listing the links on it.
    fn cycle_error(&self, start: usize) -> Error {
        let n = self.d.links.len();
        // Walk n steps to be surely on the cycle, then once around it.
        let up = |l: usize| self.parent_joint[l].map_or(l, |j| self.ends[j].0);
        let on_cycle = (0..n).fold(start, |l, _| up(l));
        let mut names = vec![self.d.links[on_cycle].name.as_str()];
        let mut l = up(on_cycle);
        while l != on_cycle {
            names.push(&self.d.links[l].name);
            l = up(l);
        }
        names.push(&self.d.links[on_cycle].name);
        names.reverse();
        let joint = &self.d.joints[self.parent_joint[on_cycle].unwrap_or_default()];
        let what = if self.parent_joint.iter().all(Option::is_some) {
            "the robot has no root link: "
        } else {
            ""
        };
        err(
            joint.line,
            joint_element(joint),
            format!(
                "{what}the joints form a cycle {}, and URDF describes a tree",
                names.join(" → ")
            ),
        )
    }

    fn link(&self, role: &str, name: &str) -> Result<usize> {
        self.link_index.get(name).copied().ok_or_else(|| {
            err(
                self.d.robot_line,
                "<robot>".into(),
                format!("the {role} link '{name}' is not a <link> of this robot"),
            )
        })
    }

    fn root(&self) -> usize {
        self.parent_joint
            .iter()
            .position(Option::is_none)
            .unwrap_or_default()
    }

    /// The links below `base` (base included), parents before children.
    fn subtree(&self, base: usize) -> Vec<usize> {
        let mut order = vec![base];
        let mut next = 0;
        while next < order.len() {
            let l = order[next];
            order.extend(self.child_joints[l].iter().map(|&j| self.ends[j].1));
            next += 1;
        }
        order
    }

    /// The joints from `base` down to `tip`, base first.
    fn path(&self, base: usize, tip: usize) -> Result<Vec<usize>> {
        let mut path = Vec::new();
        let mut link = tip;
        while link != base {
            let Some(j) = self.parent_joint[link] else {
                let (b, t) = (&self.d.links[base], &self.d.links[tip]);
                return Err(err(
                    t.line,
                    format!("<link name=\"{}\">", t.name),
                    format!(
                        "the tip link '{}' is not below the base link '{}'",
                        t.name, b.name
                    ),
                ));
            };
            path.push(j);
            link = self.ends[j].0;
        }
        path.reverse();
        Ok(path)
    }
}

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
