//! A scene: named obstacles at poses in the world frame (the robot's base frame unless
//! the robot is mounted `with_base`), and the nuts to
//! tighten. Immutable once built; the broad phase (an AABB tree over the bounded
//! obstacles) is built with it, so that far obstacles cost little per query.

mod job;
mod nut;
pub mod reader;

pub use crate::geometry::mesh::MeshSource;
pub use job::{JobSpec, Pattern};
pub use nut::Nut;
pub use reader::parse_scene;

use crate::error::{Error, ModelError, Result};
use crate::geometry::adapter::{Anchored, Broadphase, Collider, Placed};
use crate::geometry::Shape;
use crate::lie::Se3;

#[derive(Clone, Debug, PartialEq)]
pub struct Obstacle {
    pub name: String,
    pub shape: Shape,
    /// The shape's frame in the base frame.
    pub pose: Se3,
}

#[derive(Clone, Debug)]
pub struct Scene {
    /// world_T_base that the scene asks for (`[base]` in a file), if any: the pose
    /// the command line and viewer mount the arm at.
    base: Option<Se3>,
    obstacles: Vec<Obstacle>,
    nuts: Vec<Nut>,
    /// The jobs written in the file (`[[job]]`), their nuts all in `nuts`.
    jobs: Vec<JobSpec>,
    /// The obstacles compiled for queries, placed once (obstacles do not move).
    fixed: Vec<Anchored>,
    /// Indices of the unbounded obstacles (half-spaces), tested every time.
    unbounded: Vec<usize>,
    broadphase: Broadphase,
}

impl Default for Scene {
    fn default() -> Self {
        Scene {
            base: None,
            obstacles: Vec::new(),
            nuts: Vec::new(),
            jobs: Vec::new(),
            fixed: Vec::new(),
            unbounded: Vec::new(),
            broadphase: Broadphase::new(&[]),
        }
    }
}

fn duplicate(kind: &'static str, name: &str) -> Error {
    Error::Model(ModelError::DuplicateName {
        kind,
        name: name.into(),
    })
}

impl Scene {
    /// Checks every obstacle (sizes, unique names) and nut, and builds the broad phase.
    pub fn new(obstacles: Vec<Obstacle>, nuts: Vec<Nut>) -> Result<Scene> {
        let mut checked = Vec::with_capacity(obstacles.len());
        let mut fixed = Vec::with_capacity(obstacles.len());
        for (i, o) in obstacles.into_iter().enumerate() {
            if checked.iter().any(|c: &Obstacle| c.name == o.name) {
                return Err(duplicate("obstacle", &o.name));
            }
            let who = format!("obstacle {i} ('{}')", o.name);
            crate::model::check_pose(&format!("{who} pose"), &o.pose)?;
            let shape = o.shape.checked(&who)?;
            let collider = Collider::new(&shape).map_err(|p| p.of(&who))?;
            fixed.push(Anchored::new(collider, &o.pose));
            checked.push(Obstacle { shape, ..o });
        }
        let mut kept = Vec::with_capacity(nuts.len());
        for n in nuts {
            if kept.iter().any(|k: &Nut| k.name == n.name) {
                return Err(duplicate("nut", &n.name));
            }
            kept.push(n.checked()?);
        }
        let mut unbounded = Vec::new();
        let mut leaves = Vec::new();
        for (i, f) in fixed.iter().enumerate() {
            if f.is_half_space() {
                unbounded.push(i);
            } else {
                leaves.push((i, f.placed().bounds()));
            }
        }
        Ok(Scene {
            base: None,
            obstacles: checked,
            nuts: kept,
            jobs: Vec::new(),
            fixed,
            unbounded,
            broadphase: Broadphase::new(&leaves),
        })
    }

    /// This scene and one more obstacle.
    pub fn with_obstacle(&self, obstacle: Obstacle) -> Result<Scene> {
        let mut obstacles = self.obstacles.clone();
        obstacles.push(obstacle);
        Scene::new(obstacles, self.nuts.clone())?
            .with_jobs(self.jobs.clone())?
            .with_base(self.base)
    }

    /// This scene and one more nut.
    pub fn with_nut(&self, nut: Nut) -> Result<Scene> {
        let mut nuts = self.nuts.clone();
        nuts.push(nut);
        Scene::new(self.obstacles.clone(), nuts)?
            .with_jobs(self.jobs.clone())?
            .with_base(self.base)
    }

    /// This scene with `jobs`; every nut they name must be in the scene (an
    /// `UnknownName` error otherwise).
    pub fn with_jobs(mut self, jobs: Vec<JobSpec>) -> Result<Scene> {
        for job in &jobs {
            for n in &job.nuts {
                self.nut(n)?;
            }
        }
        self.jobs = jobs;
        Ok(self)
    }

    pub fn jobs(&self) -> &[JobSpec] {
        &self.jobs
    }

    /// This scene asking for the arm at `world_T_base` (or for none).
    pub fn with_base(mut self, world_t_base: Option<Se3>) -> Result<Scene> {
        if let Some(b) = &world_t_base {
            crate::model::check_pose("the scene's base pose", b)?;
        }
        self.base = world_t_base;
        Ok(self)
    }

    /// The base pose world_T_base the scene asks for, if any.
    pub fn base(&self) -> Option<&Se3> {
        self.base.as_ref()
    }

    pub fn obstacles(&self) -> &[Obstacle] {
        &self.obstacles
    }

    pub fn nuts(&self) -> &[Nut] {
        &self.nuts
    }

    /// The nut named `name`, or an error listing the scene's nuts.
    ///
    /// ```
    /// use nutarm_core::scene::{Nut, Scene};
    /// use nutarm_core::Error;
    /// let scene = Scene::new(vec![], vec![Nut::new("m8", [1.0, 0.0, 1.0], [0.0, 0.0, 1.0])])?;
    /// assert_eq!(scene.nut("m8")?.position, [1.0, 0.0, 1.0]);
    /// let e = scene.nut("m10").unwrap_err();
    /// assert!(matches!(e, Error::UnknownName { known, .. } if known == ["m8"]));
    /// # Ok::<(), nutarm_core::Error>(())
    /// ```
    pub fn nut(&self, name: &str) -> Result<&Nut> {
        self.nuts
            .iter()
            .find(|n| n.name == name)
            .ok_or_else(|| Error::UnknownName {
                owner: "scene",
                kind: "nut",
                name: name.into(),
                known: self.nuts.iter().map(|n| n.name.clone()).collect(),
            })
    }

    pub(crate) fn placed(&self, i: usize) -> Placed<'_> {
        self.fixed[i].placed()
    }

    pub(crate) fn unbounded(&self) -> &[usize] {
        &self.unbounded
    }

    pub(crate) fn broadphase(&self) -> &Broadphase {
        &self.broadphase
    }
}
