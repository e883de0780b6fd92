//! URDF text → the links and joints it declares, each with its line, every number
//! checked. Nothing here knows about chains; `tree` assembles them.

mod dynamics;

use roxmltree::{Document, Node, ParsingOptions};

use super::{MAX_NODES, MAX_TEXT_BYTES};
use crate::error::{Error, Result};
use crate::lie::{norm, Mat3, Se3, Vec3};

/// The link's `<inertial>`: mass, centre of mass and rotational inertia about it, both
/// in the link frame (the `<origin rpy>` of the inertial already applied).
#[derive(Clone, Copy, Debug)]
pub(super) struct Inertial {
    pub mass: f64,
    pub com: Vec3,
    pub rotational: Mat3,
}

#[derive(Debug)]
pub(super) struct Link {
    pub name: String,
    pub line: usize,
    pub inertial: Option<Inertial>,
}

#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub(super) enum Motion {
    Revolute,
    Prismatic,
    Fixed,
    /// `floating` (6 DOF) and `planar` (3 DOF): read so that a tree holding them can be
    /// used, frozen at 0 like any joint off the chain; a chain cannot hold them.
    Floating,
    Planar,
}

#[derive(Debug)]
pub(super) struct UrdfJoint {
    pub name: String,
    pub line: usize,
    pub motion: Motion,
    pub parent: String,
    pub child: String,
    /// The child link's frame in the parent link's frame at q = 0.
    pub origin: Se3,
    /// Unit axis in the joint (= child link) frame; unused on fixed joints.
    pub axis: Vec3,
    /// [lower, upper]; ±∞ for continuous joints.
    pub limits: [f64; 2],
    /// The joint this one mimics, if any.
    pub mimics: Option<String>,
    /// `<limit effort velocity>`; ∞ where not given (see `dynamics`).
    pub effort: f64,
    pub velocity: f64,
    /// `<dynamics armature>`, a nutarm extension (see `dynamics`); 0 where not given.
    pub armature: f64,
}

#[derive(Debug)]
pub(super) struct Description {
    pub robot_line: usize,
    pub links: Vec<Link>,
    pub joints: Vec<UrdfJoint>,
}

/// Parses the XML and reads every `<link>` and `<joint>` child of `<robot>`; other
/// elements (visuals, collisions, materials, transmissions, gazebo, …) are skipped.
pub(super) fn parse(text: &str) -> Result<Description> {
    if text.len() > MAX_TEXT_BYTES {
        return Err(Error::Parse {
            line: 1,
            element: "the document".into(),
            message: format!(
                "the text is {} bytes, over the bound of {MAX_TEXT_BYTES} bytes for a URDF file",
                text.len()
            ),
        });
    }
    // DTDs stay refused (the default): they are how entity bombs and external
    // entities get in, and URDF does not use them.
    let options = ParsingOptions {
        allow_dtd: false,
        nodes_limit: MAX_NODES,
        ..ParsingOptions::default()
    };
    let doc = Document::parse_with_options(text, options).map_err(|e| xml_error(text, e))?;
    let robot = doc.root_element();
    let at = Context::of(text);
    if robot.tag_name().name() != "robot" {
        return Err(at.fail(robot, "the root element must be <robot>"));
    }
    let mut links = Vec::new();
    let mut joints = Vec::new();
    for node in robot.children().filter(Node::is_element) {
        match node.tag_name().name() {
            "link" => links.push(at.link(node)?),
            "joint" => joints.push(at.joint(node)?),
            _ => {}
        }
    }
    Ok(Description {
        robot_line: at.line(robot),
        links,
        joints,
    })
}

fn xml_error(text: &str, e: roxmltree::Error) -> Error {
    let mut line = e.pos().row as usize;
    let message = match e {
        roxmltree::Error::DtdDetected => {
            // roxmltree reports no position for this one; the DTD starts at "<!DOCTYPE".
            if let Some(at) = text.find("<!DOCTYPE") {
                line = 1 + text[..at].matches('\n').count();
            }
            "the document has a DTD (<!DOCTYPE>), which is refused: DTDs carry entity bombs and \
             external entities, and URDF does not use them"
                .to_string()
        }
        roxmltree::Error::UnexpectedEndOfStream => {
            // Reported without a position: the text ends too early, so blame its last line.
            line = 1 + text.trim_end().matches('\n').count();
            "malformed XML: the text ends before the document does (truncated?)".to_string()
        }
        roxmltree::Error::NodesLimitReached => {
            format!("the document has more than {MAX_NODES} XML nodes, the bound for a URDF file")
        }
        other => format!("malformed XML: {other}"),
    };
    Error::Parse {
        line,
        element: "the XML".into(),
        message,
    }
}

/// Turns a node and a message into a `Parse` error with the node's line.
pub(super) struct Context {
    /// Byte offsets of the text's line breaks: a node's line by binary search, where
    /// `Document::text_pos_at` rescans the text from its start (quadratic over a file).
    newlines: Vec<usize>,
}

impl Context {
    pub(super) fn of(text: &str) -> Context {
        Context {
            newlines: text.match_indices('\n').map(|(i, _)| i).collect(),
        }
    }

    pub(super) fn line(&self, node: Node) -> usize {
        1 + self.newlines.partition_point(|&at| at < node.range().start)
    }

    pub(super) fn fail(&self, node: Node, message: impl Into<String>) -> Error {
        Error::Parse {
            line: self.line(node),
            element: describe(node),
            message: message.into(),
        }
    }

    fn name(&self, node: Node) -> Result<String> {
        match node.attribute("name") {
            Some(n) if !n.trim().is_empty() => Ok(n.to_string()),
            _ => Err(self.fail(node, "a name attribute is required")),
        }
    }

    fn link(&self, node: Node) -> Result<Link> {
        let name = self.name(node)?;
        let inertial = match child(node, "inertial") {
            None => None,
            Some(inertial) => Some(self.inertial(inertial)?),
        };
        Ok(Link {
            name,
            line: self.line(node),
            inertial,
        })
    }

    fn inertial(&self, node: Node) -> Result<Inertial> {
        let origin = self.origin(node)?;
        let com = origin.trans;
        let mass_node =
            child(node, "mass").ok_or_else(|| self.fail(node, "an <inertial> needs a <mass>"))?;
        let [mass] = self.numbers::<1>(mass_node, "value")?;
        if mass < 0.0 {
            return Err(self.fail(
                mass_node,
                format!("value = {mass}: a mass must not be negative"),
            ));
        }
        let rotational = self.rotational_inertia(node, &origin.rot)?;
        Ok(Inertial {
            mass,
            com,
            rotational,
        })
    }

    fn joint(&self, node: Node) -> Result<UrdfJoint> {
        let name = self.name(node)?;
        let kind = node
            .attribute("type")
            .ok_or_else(|| self.fail(node, "a type attribute is required"))?;
        let (motion, continuous) = match kind {
            "revolute" => (Motion::Revolute, false),
            "continuous" => (Motion::Revolute, true),
            "prismatic" => (Motion::Prismatic, false),
            "fixed" => (Motion::Fixed, false),
            "floating" => (Motion::Floating, false),
            "planar" => (Motion::Planar, false),
            other => {
                return Err(self.fail(
                    node,
                    format!(
                        "type = \"{other}\" is not a URDF joint type: give revolute, continuous, \
                         prismatic, fixed, floating or planar"
                    ),
                ))
            }
        };
        let parent = self.link_ref(node, "parent")?;
        let child_link = self.link_ref(node, "child")?;
        let origin = self.origin(node)?;
        let axis = self.axis(node, motion)?;
        let limits = match motion {
            Motion::Fixed | Motion::Floating | Motion::Planar => [0.0, 0.0],
            _ if continuous => [f64::NEG_INFINITY, f64::INFINITY],
            _ => self.limits(node, kind)?,
        };
        let [effort, velocity] = self.effort_velocity(node, motion)?;
        let armature = self.armature(node)?;
        let mimics = match child(node, "mimic") {
            None => None,
            Some(m) => Some(
                m.attribute("joint")
                    .ok_or_else(|| self.fail(m, "a joint attribute is required"))?
                    .to_string(),
            ),
        };
        Ok(UrdfJoint {
            name,
            line: self.line(node),
            motion,
            parent,
            child: child_link,
            origin,
            axis,
            limits,
            mimics,
            effort,
            velocity,
            armature,
        })
    }

    /// `<parent link="…"/>` or `<child link="…"/>`.
    fn link_ref(&self, joint: Node, tag: &str) -> Result<String> {
        let node = child(joint, tag)
            .ok_or_else(|| self.fail(joint, format!("a <{tag} link=\"…\"/> is required")))?;
        node.attribute("link")
            .map(str::to_string)
            .ok_or_else(|| self.fail(node, "a link attribute is required"))
    }

    /// The `<origin xyz rpy>` child of `node`; identity when absent, zeros for a
    /// missing attribute (the URDF defaults).
    pub(super) fn origin(&self, node: Node) -> Result<Se3> {
        let Some(origin) = child(node, "origin") else {
            return Ok(Se3::IDENTITY);
        };
        let xyz = self.optional::<3>(origin, "xyz")?.unwrap_or([0.0; 3]);
        let rpy = self.optional::<3>(origin, "rpy")?.unwrap_or([0.0; 3]);
        Ok(Se3::from_rpy(xyz, rpy))
    }

    /// The unit axis; (1, 0, 0) when absent (the URDF default). Zero is an error on a
    /// revolute or prismatic joint and ignored on the others (they never use it).
    fn axis(&self, joint: Node, motion: Motion) -> Result<Vec3> {
        let Some(node) = child(joint, "axis") else {
            return Ok([1.0, 0.0, 0.0]);
        };
        let xyz = self.optional::<3>(node, "xyz")?.unwrap_or([1.0, 0.0, 0.0]);
        let n = norm(xyz);
        if motion != Motion::Revolute && motion != Motion::Prismatic {
            return Ok(xyz);
        }
        if n < 1e-12 {
            return Err(self.fail(
                node,
                format!("xyz = {xyz:?}: the axis of a moving joint has zero length"),
            ));
        }
        Ok([xyz[0] / n, xyz[1] / n, xyz[2] / n])
    }

    /// `<limit lower upper>` of a revolute or prismatic joint: required, finite, and
    /// lower ≤ upper; a missing bound is 0 (the URDF default).
    fn limits(&self, joint: Node, kind: &str) -> Result<[f64; 2]> {
        let node = child(joint, "limit").ok_or_else(|| {
            self.fail(
                joint,
                format!(
                    "a {kind} joint needs <limit lower=\"…\" upper=\"…\"/> (a revolute joint without \
                     limits is type=\"continuous\")"
                ),
            )
        })?;
        let [lower] = self.optional::<1>(node, "lower")?.unwrap_or([0.0]);
        let [upper] = self.optional::<1>(node, "upper")?.unwrap_or([0.0]);
        if lower > upper {
            return Err(self.fail(node, format!("lower = {lower} exceeds upper = {upper}")));
        }
        Ok([lower, upper])
    }

    pub(super) fn numbers<const N: usize>(&self, node: Node, attr: &str) -> Result<[f64; N]> {
        self.optional::<N>(node, attr)?
            .ok_or_else(|| self.fail(node, format!("the attribute {attr} is required")))
    }

    /// Reads attribute `attr` as exactly N finite numbers separated by spaces.
    pub(super) fn optional<const N: usize>(
        &self,
        node: Node,
        attr: &str,
    ) -> Result<Option<[f64; N]>> {
        let Some(text) = node.attribute(attr) else {
            return Ok(None);
        };
        let words: Vec<&str> = text.split_whitespace().collect();
        let needs = if N == 1 {
            "one number".to_string()
        } else {
            format!("{N} numbers")
        };
        if words.len() != N {
            return Err(self.fail(
                node,
                format!(
                    "{attr} = \"{text}\" has {} values, it needs {needs}",
                    words.len()
                ),
            ));
        }
        let mut out = [0.0; N];
        for (slot, word) in out.iter_mut().zip(&words) {
            *slot = word.parse::<f64>().map_err(|_| {
                self.fail(
                    node,
                    format!("{attr} = \"{text}\": '{word}' is not a number"),
                )
            })?;
            if !slot.is_finite() {
                return Err(self.fail(node, format!("{attr} = \"{text}\": values must be finite")));
            }
        }
        Ok(Some(out))
    }
}

pub(super) fn child<'a, 'input>(node: Node<'a, 'input>, tag: &str) -> Option<Node<'a, 'input>> {
    node.children()
        .find(|c| c.is_element() && c.tag_name().name() == tag)
}

/// `<joint name="elbow">`, or `<axis> in <joint name="elbow">` for a child element.
fn describe(node: Node) -> String {
    let own = |n: Node| match n.attribute("name") {
        Some(name) => format!("<{} name=\"{name}\">", n.tag_name().name()),
        None => format!("<{}>", n.tag_name().name()),
    };
    let owner = node.ancestors().skip(1).filter(Node::is_element).find(|a| {
        matches!(a.tag_name().name(), "link" | "joint")
            && a.parent()
                .is_some_and(|p| p.parent().is_some_and(|r| r.is_root()))
    });
    match owner {
        Some(o) => format!("{} in {}", own(node), own(o)),
        None => own(node),
    }
}
