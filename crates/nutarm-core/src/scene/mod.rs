//! A scene: named obstacles at poses in the world frame (the robot's base frame unless
//! the robot is mounted `with_base`), the nuts to tighten and the jobs written for them. Parts are added one at a time (each checked and placed once, amortised
//! O(1)); the broad phase (an AABB tree over the bounded obstacles) is built on the
//! first query after a change, so a scene of n parts costs one O(n log n) build
//! rather than one per part.

mod job;
mod nut;
pub mod reader;

use std::collections::HashSet;
use std::sync::OnceLock;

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
    /// The shape's frame in the world frame.
    pub pose: Se3,
}

#[derive(Clone, Debug, Default)]
pub struct Scene {
    /// world_T_base that the scene asks for (`[base]` in a file), if any: the pose
    /// the command line and viewer mount the arm at.
    base: Option<Se3>,
    obstacles: Vec<Obstacle>,
    nuts: Vec<Nut>,
    obstacle_names: HashSet<String>,
    nut_names: HashSet<String>,
    /// The jobs written in the file (`[[job]]`), their nuts all in `nuts`.
    jobs: Vec<JobSpec>,
    /// The obstacles compiled for queries, placed once (obstacles do not move).
    fixed: Vec<Anchored>,
    /// Indices of the unbounded obstacles (half-spaces), tested every time.
    unbounded: Vec<usize>,
    /// Built from `fixed` on the first query after a change.
    broadphase: OnceLock<Broadphase>,
}

fn duplicate(kind: &'static str, name: &str) -> Error {
    Error::Model(ModelError::DuplicateName {
        kind,
        name: name.into(),
    })
}

impl Scene {
    /// Checks every obstacle (sizes, unique names) and nut.
    pub fn new(obstacles: Vec<Obstacle>, nuts: Vec<Nut>) -> Result<Scene> {
        let mut scene = Scene::default();
        for o in obstacles {
            scene.add_obstacle(o)?;
        }
        for n in nuts {
            scene.add_nut(n)?;
        }
        Ok(scene)
    }

    /// Adds one obstacle after checking it (size, pose, a name not yet used); on an
    /// error the scene is unchanged.
    pub fn add_obstacle(&mut self, o: Obstacle) -> Result<()> {
        if self.obstacle_names.contains(&o.name) {
            return Err(duplicate("obstacle", &o.name));
        }
        let i = self.obstacles.len();
        let who = format!("obstacle {i} ('{}')", o.name);
        crate::model::check_pose(&format!("{who} pose"), &o.pose)?;
        let shape = o.shape.checked(&who)?;
        let collider = Collider::new(&shape).map_err(|p| p.of(&who))?;
        let anchored = Anchored::new(collider, &o.pose);
        if anchored.is_half_space() {
            self.unbounded.push(i);
        }
        self.fixed.push(anchored);
        self.obstacle_names.insert(o.name.clone());
        self.obstacles.push(Obstacle { shape, ..o });
        self.broadphase = OnceLock::new();
        Ok(())
    }

    /// Adds one nut after checking it (finite numbers, a unit axis, a name not yet
    /// used); on an error the scene is unchanged.
    pub fn add_nut(&mut self, n: Nut) -> Result<()> {
        if self.nut_names.contains(&n.name) {
            return Err(duplicate("nut", &n.name));
        }
        let n = n.checked()?;
        self.nut_names.insert(n.name.clone());
        self.nuts.push(n);
        Ok(())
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
        self.broadphase.get_or_init(|| {
            let leaves: Vec<_> = (self.fixed.iter().enumerate())
                .filter(|(_, f)| !f.is_half_space())
                .map(|(i, f)| (i, f.placed().bounds()))
                .collect();
            Broadphase::new(&leaves)
        })
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn cube(i: usize) -> Obstacle {
        Obstacle {
            name: format!("b{i}"),
            shape: Shape::Box { size: [0.1; 3] },
            pose: Se3::from_translation([0.2 * i as f64, 0.0, 0.0]),
        }
    }

    /// Adding parts never builds the tree; the first query builds it once over all
    /// of them, and the next addition drops it.
    #[test]
    fn the_broad_phase_is_built_on_the_first_query_not_per_part() {
        let mut scene = Scene::default();
        for i in 0..500 {
            scene.add_obstacle(cube(i)).unwrap();
            scene
                .add_nut(Nut::new(&format!("n{i}"), [0.0; 3], [0.0, 0.0, 1.0]))
                .unwrap();
            assert!(scene.broadphase.get().is_none(), "built at part {i}");
        }
        let first: *const Broadphase = scene.broadphase();
        assert!(std::ptr::eq(first, scene.broadphase()), "built twice");
        let mut hits = Vec::new();
        let probe = scene.placed(7).bounds();
        scene.broadphase().overlapping(&probe, |k| {
            hits.push(k);
            true
        });
        assert_eq!(hits, [7]);
        scene.add_obstacle(cube(500)).unwrap();
        assert!(scene.broadphase.get().is_none());
    }

    #[test]
    fn a_refused_part_leaves_the_scene_unchanged() {
        let mut scene = Scene::new(vec![cube(0)], vec![]).unwrap();
        let _ = scene.broadphase();
        assert!(scene.add_obstacle(cube(0)).is_err());
        let bad = Obstacle {
            shape: Shape::Box {
                size: [f64::NAN, 1.0, 1.0],
            },
            ..cube(1)
        };
        assert!(scene.add_obstacle(bad).is_err());
        assert_eq!(scene.obstacles().len(), 1);
        assert!(scene.broadphase.get().is_some());
        scene.add_obstacle(cube(1)).unwrap();
        assert_eq!(scene.obstacles()[1].name, "b1");
    }
}
