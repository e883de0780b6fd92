//! Which of the model's links carries each URDF link: a link rides on the moving link
//! of the nearest chain joint above it (joints off the chain frozen at 0, as the chain
//! reader does), at the composed origins of the joints in between. The collision and
//! visual readers place their elements through it.

use std::collections::HashMap;

use roxmltree::{Document, Node, ParsingOptions};

use super::parse::{child, Context};
use super::{UrdfChain, MAX_NODES};
use crate::error::{Error, ModelError, Result};
use crate::lie::Se3;
use crate::model::Model;

/// The URDF text as a tree, with DTDs refused and the node count bounded.
pub(super) fn document(text: &str) -> Result<Document<'_>> {
    let options = ParsingOptions {
        allow_dtd: false,
        nodes_limit: MAX_NODES,
        ..ParsingOptions::default()
    };
    Document::parse_with_options(text, options).map_err(|e| {
        Error::Model(ModelError::MalformedXml {
            message: e.to_string(),
        })
    })
}

/// The children of `node` with this tag.
pub(super) fn elements<'a, 'i>(
    node: Node<'a, 'i>,
    tag: &'static str,
) -> impl Iterator<Item = Node<'a, 'i>> {
    node.children()
        .filter(move |n| n.is_element() && n.tag_name().name() == tag)
}

/// One URDF link's frame at q = 0 relative to its parent, and its parent's name.
struct LinkUp<'a> {
    parent: &'a str,
    joint: &'a str,
    origin: Se3,
}

pub(super) struct Carriers<'a> {
    up: HashMap<&'a str, LinkUp<'a>>,
    /// Chain joint name → its index in the model.
    chain_index: HashMap<&'a str, usize>,
    base: String,
}

impl<'a> Carriers<'a> {
    /// The joints of the `robot` element, for the model read from it with `chain`.
    pub(super) fn new(
        robot: Node<'a, '_>,
        at: &Context,
        chain: &UrdfChain,
        model: &'a Model,
    ) -> Result<Carriers<'a>> {
        let mut up = HashMap::new();
        for j in elements(robot, "joint") {
            let (Some(p), Some(c)) = (child(j, "parent"), child(j, "child")) else {
                continue;
            };
            let (Some(parent), Some(link)) = (p.attribute("link"), c.attribute("link")) else {
                continue;
            };
            let origin = at.origin(j)?;
            up.insert(
                link,
                LinkUp {
                    parent,
                    joint: j.attribute("name").unwrap_or(""),
                    origin,
                },
            );
        }
        // Lookups by name, so that reading stays linear in the file's length.
        let chain_index = model
            .joints()
            .iter()
            .enumerate()
            .map(|(k, j)| (j.name.as_str(), k))
            .collect();
        let base = match &chain.base {
            Some(b) => b.clone(),
            None => {
                // The root: the link that is no joint's child.
                elements(robot, "link")
                    .filter_map(|l| l.attribute("name"))
                    .find(|n| !up.contains_key(n))
                    .unwrap_or_default()
                    .to_string()
            }
        };
        Ok(Carriers {
            up,
            chain_index,
            base,
        })
    }

    /// (model link, frame of the URDF link `start` in that link's frame), walking up to
    /// the nearest chain joint; None for links not below the base.
    pub(super) fn of(&self, start: &str) -> Option<(usize, Se3)> {
        let mut frame = Se3::IDENTITY;
        let mut link = start;
        loop {
            if link == self.base {
                return Some((0, frame));
            }
            let step = self.up.get(link)?;
            if let Some(&k) = self.chain_index.get(step.joint) {
                return Some((k + 1, frame));
            }
            frame = step.origin.compose(&frame);
            link = step.parent;
        }
    }

    /// The model's links by their URDF names: the base, then each chain joint's child.
    pub(super) fn link_names(&self, model: &Model) -> Vec<String> {
        let child_of: HashMap<&str, &str> = self.up.iter().map(|(l, s)| (s.joint, *l)).collect();
        let mut names = vec![self.base.clone()];
        for j in model.joints() {
            let child_link = child_of
                .get(j.name.as_str())
                .map_or(j.name.clone(), |l| l.to_string());
            names.push(child_link);
        }
        names
    }
}
