//! The links and joints of a URDF as a tree: names resolved, one parent per link,
//! one root, no cycles; then the serial chain from a base link to a tip link.

use std::collections::HashMap;

use super::parse::{Description, Motion, UrdfJoint};
use super::UrdfChain;
use crate::error::{Error, Result};
use crate::lie::Se3;
use crate::model::{Body, Inertia, Joint, JointKind, Model, MotionLimits};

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
        for joint in &d.joints {
            if let Some(m) = &joint.mimics {
                if !joint_names.contains_key(m.as_str()) {
                    return Err(err(
                        joint.line,
                        joint_element(joint),
                        format!("its <mimic> names joint '{m}', which this robot does not have"),
                    ));
                }
            }
        }
        let tree = Tree {
            d,
            parent_joint,
            child_joints,
            ends,
            link_index,
        };
        tree.check_acyclic()?;
        Ok(tree)
    }

    /// Every link must reach a root by walking up its parents; one that walks longer
    /// than there are links is on a cycle. Then there must be exactly one root.
    fn check_acyclic(&self) -> Result<()> {
        let n = self.d.links.len();
        for start in 0..n {
            let mut link = start;
            let mut steps = 0;
            while let Some(j) = self.parent_joint[link] {
                link = self.ends[j].0;
                steps += 1;
                if steps > n {
                    return Err(self.cycle_error(start));
                }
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
    for &link in &below[1..] {
        let j = tree.parent_joint[link].unwrap_or_default();
        let joint = &d.joints[j];
        let Some((carrier, frame)) = rides_on[tree.ends[j].0] else {
            continue;
        };
        let placement = frame.compose(&joint.origin);
        rides_on[link] = if on_path[j] && joint.motion != Motion::Fixed {
            if let Some(m) = &joint.mimics {
                return Err(err(
                    joint.line,
                    joint_element(joint),
                    format!("it mimics joint '{m}': coupled joints cannot be part of the chain"),
                ));
            }
            let kind = if joint.motion == Motion::Revolute {
                JointKind::Revolute
            } else {
                JointKind::Prismatic
            };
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
    Model::new(joints, tool, Vec::new())
        .and_then(|m| m.with_bodies(bodies))
        .and_then(|m| m.with_motion_limits(motion_limits))
        .map_err(|e| err(d.robot_line, "<robot>".into(), e.to_string()))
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
