//! The collision shapes a robot carries: each fixed to a link at a placement, and the
//! pairs of shapes tested for self-collision. Immutable, like `Model`, and built for one.

use super::adapter::{Collider, Placed};
use super::shape::Shape;
use crate::error::{Counted, Error, ModelError, Result};
use crate::lie::Se3;
use crate::model::Model;
use std::sync::OnceLock;

/// One shape on one link: `link` 0 is the base, `link` i + 1 is moved by joint i;
/// `placement` is the shape's frame in the link's frame.
#[derive(Clone, Debug, PartialEq)]
pub struct LinkShape {
    pub name: String,
    pub link: usize,
    pub placement: Se3,
    pub shape: Shape,
}

/// Why a pair of links is not tested for self-collision.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum PairVerdict {
    /// Joined by one joint: their shapes meet at the joint by construction.
    Adjacent,
    /// Never touched in any sampled configuration.
    Never,
    /// Touched in every sampled configuration.
    Always,
    /// Disabled by the caller (or an SRDF file).
    ByHand,
}

/// A link pair left out of the self-collision test, and why.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct DisabledPair {
    pub links: [usize; 2],
    pub verdict: PairVerdict,
}

#[derive(Clone, Debug)]
pub struct RobotGeometry {
    shapes: Vec<LinkShape>,
    colliders: Vec<Collider>,
    link_names: Vec<String>,
    /// Shape index pairs (i < j) tested for self-collision.
    self_pairs: Vec<[usize; 2]>,
    disabled: Vec<DisabledPair>,
    dof: usize,
    /// The shapes' covers as a robot of spheres (`covering`), made when first asked.
    covering: OnceLock<Option<Box<RobotGeometry>>>,
}

impl RobotGeometry {
    /// Geometry for `model`: `link_names` names links 0..=dof. Every pair of shapes on
    /// non-adjacent links is tested for self-collision until disabled.
    pub fn new(model: &Model, link_names: Vec<String>, shapes: Vec<LinkShape>) -> Result<Self> {
        let dof = model.dof();
        model.check_len(
            "the link names (less the base)",
            link_names.len().saturating_sub(1),
        )?;
        let mut colliders = Vec::with_capacity(shapes.len());
        for (i, s) in shapes.iter().enumerate() {
            let who = format!("shape {i} ('{}')", s.name);
            if s.link > dof {
                return Err(Error::Model(ModelError::NoSuchLink {
                    who,
                    link: s.link,
                    links: dof,
                }));
            }
            crate::model::check_pose(&format!("{who} placement"), &s.placement)?;
            let shape = s.shape.clone().checked(&who)?;
            if matches!(shape, Shape::HalfSpace { .. }) {
                return Err(Error::Model(ModelError::UnboundedLink { who }));
            }
            colliders.push(Collider::new(&shape).map_err(|p| p.of(&who))?);
        }
        Ok(Self::assemble(shapes, colliders, link_names, dof))
    }

    /// The shapes that `keep` picks by index, in order, as `new` would make them
    /// (adjacent links disabled, no other pair), with the colliders already compiled
    /// here: a hull's or mesh's is its hull and cover, far dearer than the copy.
    pub(crate) fn subset(&self, keep: impl Fn(usize) -> bool) -> RobotGeometry {
        let picked = (0..self.shapes.len()).filter(|&i| keep(i));
        let (shapes, colliders) = picked
            .map(|i| (self.shapes[i].clone(), self.colliders[i].clone()))
            .unzip();
        Self::assemble(shapes, colliders, self.link_names.clone(), self.dof)
    }

    /// Checked shapes and their colliders into a geometry, adjacent links disabled.
    fn assemble(
        shapes: Vec<LinkShape>,
        colliders: Vec<Collider>,
        link_names: Vec<String>,
        dof: usize,
    ) -> RobotGeometry {
        let mut geometry = RobotGeometry {
            shapes,
            colliders,
            link_names,
            self_pairs: Vec::new(),
            disabled: Vec::new(),
            dof,
            covering: OnceLock::new(),
        };
        let links = geometry.links_with_shapes();
        for (k, &a) in links.iter().enumerate() {
            for &b in &links[k + 1..] {
                if b == a + 1 {
                    geometry.disabled.push(DisabledPair {
                        links: [a, b],
                        verdict: PairVerdict::Adjacent,
                    });
                }
            }
        }
        geometry.rebuild_pairs();
        geometry
    }

    /// The links that carry at least one shape, in order.
    fn links_with_shapes(&self) -> Vec<usize> {
        let mut links: Vec<usize> = self.shapes.iter().map(|s| s.link).collect();
        links.sort_unstable();
        links.dedup();
        links
    }

    fn is_disabled(&self, a: usize, b: usize) -> bool {
        let key = [a.min(b), a.max(b)];
        self.disabled.iter().any(|d| d.links == key)
    }

    /// The shape pairs on distinct links that are not disabled.
    fn rebuild_pairs(&mut self) {
        let mut pairs = Vec::new();
        for i in 0..self.shapes.len() {
            for j in i + 1..self.shapes.len() {
                let (a, b) = (self.shapes[i].link, self.shapes[j].link);
                if a != b && !self.is_disabled(a, b) {
                    pairs.push([i, j]);
                }
            }
        }
        self.self_pairs = pairs;
        self.covering = OnceLock::new();
    }

    /// The same geometry with these link pairs (by name) left out of self-collision.
    pub fn with_disabled(mut self, pairs: &[(String, String)]) -> Result<Self> {
        for (a, b) in pairs {
            let (a, b) = (self.link_index(a)?, self.link_index(b)?);
            if a != b && !self.is_disabled(a, b) {
                self.disabled.push(DisabledPair {
                    links: [a.min(b), a.max(b)],
                    verdict: PairVerdict::ByHand,
                });
            }
        }
        self.rebuild_pairs();
        Ok(self)
    }

    /// Records sampled verdicts (see `sampling`) and drops those pairs.
    pub(crate) fn with_verdicts(mut self, verdicts: Vec<DisabledPair>) -> Self {
        self.disabled.extend(verdicts);
        self.rebuild_pairs();
        self
    }

    pub fn link_index(&self, name: &str) -> Result<usize> {
        self.link_names
            .iter()
            .position(|n| n == name)
            .ok_or_else(|| Error::UnknownName {
                owner: "robot",
                kind: "link",
                name: name.into(),
                known: self.link_names.clone(),
            })
    }

    pub fn shapes(&self) -> &[LinkShape] {
        &self.shapes
    }

    pub fn link_names(&self) -> &[String] {
        &self.link_names
    }

    /// Shape index pairs tested for self-collision.
    pub fn self_pairs(&self) -> &[[usize; 2]] {
        &self.self_pairs
    }

    pub fn disabled_pairs(&self) -> &[DisabledPair] {
        &self.disabled
    }

    /// The number of joints of the model this geometry was built for.
    pub fn dof(&self) -> usize {
        self.dof
    }

    /// Every shape placed on the link frames `frames` (base first, as
    /// `algo::fk::link_frames` gives them): geometry is told where its links are.
    pub(crate) fn placed(&self, frames: &[Se3]) -> Vec<Placed<'_>> {
        (0..self.shapes.len())
            .map(|i| self.place(i, frames))
            .collect()
    }

    /// Shape `i` placed on its link's frame from `frames` (`link_frames`).
    pub(crate) fn place(&self, i: usize, frames: &[Se3]) -> Placed<'_> {
        let s = &self.shapes[i];
        self.colliders[i].at(&frames[s.link].compose(&s.placement))
    }

    /// The shapes' covers as a robot of spheres on the same links with the same link
    /// pairs disabled (`cover::covering_geometry`), made once for this geometry
    /// (it takes each hull's cover, built at load); `None` where a shape has none.
    pub(crate) fn covering(&self, model: &Model) -> Option<&RobotGeometry> {
        self.covering
            .get_or_init(|| super::cover::covering_geometry(model, self).map(Box::new))
            .as_deref()
    }

    /// Shape `i` compiled for queries.
    pub(crate) fn collider(&self, i: usize) -> &Collider {
        &self.colliders[i]
    }

    /// Fails unless this geometry was built for a model with `model`'s joints.
    pub fn check_model(&self, model: &Model) -> Result<()> {
        let what = "the collision geometry's links (less the base)";
        crate::error::check_count(what, self.dof, model.dof(), Counted::JOINTS)
    }
}
