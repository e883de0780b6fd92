//! The links and joints of a URDF as a tree: names resolved, one parent per link,
//! one root, no cycles (the serial chain through it is `chain`'s).

use std::collections::HashMap;

use super::parse::{Description, UrdfJoint};
use crate::error::{Error, Result};

/// Link and joint indices of a checked description.
pub(super) struct Tree<'d> {
    pub(super) d: &'d Description,
    /// The joint whose child each link is; `None` for the root.
    pub(super) parent_joint: Vec<Option<usize>>,
    /// The joints whose parent each link is.
    pub(super) child_joints: Vec<Vec<usize>>,
    /// Each joint's (parent, child) link indices.
    pub(super) ends: Vec<(usize, usize)>,
    link_index: HashMap<&'d str, usize>,
    pub(super) joint_names: HashMap<&'d str, usize>,
}

pub(super) fn err(line: usize, element: String, message: String) -> Error {
    Error::Parse {
        line,
        element,
        message,
    }
}

pub(super) fn joint_element(j: &UrdfJoint) -> String {
    format!("<joint name=\"{}\">", j.name)
}

impl<'d> Tree<'d> {
    pub(super) fn new(d: &'d Description) -> Result<Tree<'d>> {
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

    pub(super) fn link(&self, role: &str, name: &str) -> Result<usize> {
        self.link_index.get(name).copied().ok_or_else(|| {
            err(
                self.d.robot_line,
                "<robot>".into(),
                format!("the {role} link '{name}' is not a <link> of this robot"),
            )
        })
    }

    pub(super) fn root(&self) -> usize {
        self.parent_joint
            .iter()
            .position(Option::is_none)
            .unwrap_or_default()
    }

    /// The links below `base` (base included), parents before children.
    pub(super) fn subtree(&self, base: usize) -> Vec<usize> {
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
    pub(super) fn path(&self, base: usize, tip: usize) -> Result<Vec<usize>> {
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
