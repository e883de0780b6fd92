//! Collision queries on `Robot`: `collides`, `distance` (batched over the leading axes
//! of q, GIL released) and `contacts` (one q), against a `Scene` and the robot's own
//! links, with the core's `CollisionOptions` (`options=` or its keywords); and the
//! robot's collision geometry for drawing and cross-checks (its disabled pairs:
//! `disabled_pairs.rs`).

use std::collections::HashMap;
use std::mem::MaybeUninit;
use std::path::PathBuf;
use std::sync::Arc;

use numpy::PyArrayDyn;
use pyo3::prelude::*;
use pyo3::types::PyDict;

use nutarm_core::algo::batch::Rows;
use nutarm_core::build::urdf::urdf_geometry;
use nutarm_core::build::{nut_arm_geometry, NutArmRadii};
use nutarm_core::build::{NutArmParams, UrdfChain};
use nutarm_core::collision::{self, CollisionOptions, Other};
use nutarm_core::geometry::mesh::MeshSource;
use nutarm_core::geometry::RobotGeometry;
use nutarm_core::scene::Scene as CoreScene;
use nutarm_core::{Error, Model};

use crate::convert::new_array;
use crate::errors::{to_py, OrPy};
use crate::options::{self as opts, Keywords};
use crate::robot::Robot;
use crate::scene::Scene;
use crate::shapes::shape_dict;

/// The nut arm with its collision geometry, `radii` overriding the defaults by name.
pub fn with_nut_arm_geometry(
    model: Model,
    params: &NutArmParams,
    radii: HashMap<String, f64>,
) -> PyResult<Robot> {
    let mut r = NutArmRadii::default();
    for (key, value) in radii {
        let slot = match key.as_str() {
            "column" => &mut r.column,
            "sleeve" => &mut r.sleeve,
            "slider" => &mut r.slider,
            "forearm" => &mut r.forearm,
            "socket" => &mut r.socket,
            "socket_length" => &mut r.socket_length,
            other => {
                return Err(to_py(Error::UnknownChoice {
                    name: "radii key".into(),
                    value: other.into(),
                    choices: "a part of the nut arm: column, sleeve, slider, forearm, socket (or socket_length)",
                }))
            }
        };
        *slot = value;
    }
    let geometry = nut_arm_geometry(&model, params, &r).or_py()?;
    let mut robot = Robot::wrap(model);
    robot.geometry = Some(Arc::new(geometry));
    Ok(robot)
}

/// URDF mesh names resolved: `package://pkg/rest` through `package_dirs`, `file://`
/// paths as they are, others relative to the URDF file's folder.
pub struct UrdfMeshes {
    pub folder: PathBuf,
    pub package_dirs: HashMap<String, PathBuf>,
}

impl MeshSource for UrdfMeshes {
    fn bytes(&self, file: &str) -> Result<Vec<u8>, String> {
        let path = if let Some(rest) = file.strip_prefix("package://") {
            let (package, inner) = rest.split_once('/').unwrap_or((rest, ""));
            let dir = self.package_dirs.get(package).ok_or_else(|| {
                format!(
                    "'{file}': the package '{package}' is not in package_dirs (give from_urdf(..., package_dirs={{'{package}': '/its/folder'}}))"
                )
            })?;
            dir.join(inner)
        } else if let Some(abs) = file.strip_prefix("file://") {
            PathBuf::from(abs)
        } else {
            self.folder.join(file)
        };
        crate::files::read_bytes(&path).map_err(|e| e.to_string())
    }
}

/// The robot with the collision geometry of its URDF, where the links have some.
pub fn with_urdf_geometry(
    model: Model,
    text: &str,
    chain: &UrdfChain,
    meshes: &UrdfMeshes,
    srdf: Option<&str>,
) -> Result<Robot, Error> {
    let geometry = urdf_geometry(text, chain, &model, meshes, srdf)?;
    let mut robot = Robot::wrap(model);
    robot.geometry = geometry.map(Arc::new);
    Ok(robot)
}

impl Robot {
    pub(crate) fn collision_geometry(&self) -> PyResult<&RobotGeometry> {
        self.geometry
            .as_deref()
            .ok_or_else(|| to_py(Error::NoCollisionGeometry))
    }

    /// A row-wise query of the robot against `scene` over q's leading axes (`batch`
    /// is `collides_batch` or `distance_batch`): whether q was one configuration, and
    /// the values.
    fn scene_query<'py>(
        &self,
        py: Python<'py>,
        q: &Bound<'py, PyAny>,
        scene: &Scene,
        options: CollisionOptions,
        limits: &str,
        batch: impl Fn(SceneQuery<'_>, &Rows<'_>, &mut [MaybeUninit<f64>]) -> Result<(), Error>
            + Send
            + Sync,
    ) -> PyResult<(bool, Bound<'py, PyArrayDyn<f64>>)> {
        let on = (self.collision_geometry()?, &*scene.scene, options);
        let c = self.configs(q, limits)?;
        let out = self.run_batch(py, &c, &[], |m, rows, out| {
            batch((m, on.0, on.1, on.2), rows, out)
        })?;
        Ok((c.lead.is_empty(), out))
    }
}

/// What a scene query runs on: the chain, its geometry, the scene, the options.
type SceneQuery<'a> = (
    &'a Model,
    &'a RobotGeometry,
    &'a CoreScene,
    CollisionOptions,
);

#[pymethods]
impl Robot {
    /// Whether the robot at q touches the scene or (with `self_collision`) itself:
    /// a bool for one q, a bool array of q's leading shape otherwise.
    #[pyo3(signature = (q, scene, *, limits = "warn", **options))]
    fn collides<'py>(
        &self,
        py: Python<'py>,
        q: &Bound<'py, PyAny>,
        scene: &Scene,
        limits: &str,
        options: Option<&Bound<'py, PyDict>>,
    ) -> PyResult<Bound<'py, PyAny>> {
        let o = opts::collision_query(&Keywords::new("collides", options, &[opts::COLLIDE])?)?;
        let (one, out) = self.scene_query(py, q, scene, o, limits, |(m, g, s, o), rows, out| {
            collision::collides_batch(m, g, s, rows, o, out)
        })?;
        if one {
            return out.call_method0("item")?.call_method0("__bool__");
        }
        out.call_method1("astype", ("bool",))
    }

    /// The signed minimum distance (m; negative = penetration depth) between the robot
    /// and the scene and, with `self_collision`, between its own links.
    #[pyo3(signature = (q, scene, *, limits = "warn", **options))]
    fn distance<'py>(
        &self,
        py: Python<'py>,
        q: &Bound<'py, PyAny>,
        scene: &Scene,
        limits: &str,
        options: Option<&Bound<'py, PyDict>>,
    ) -> PyResult<Bound<'py, PyAny>> {
        let o = opts::collision_query(&Keywords::new("distance", options, &[opts::COLLIDE])?)?;
        let (one, out) = self.scene_query(py, q, scene, o, limits, |(m, g, s, o), rows, out| {
            collision::distance_batch(m, g, s, rows, o, out)
        })?;
        if one {
            return out.call_method0("item");
        }
        Ok(out.into_any())
    }

    /// For one q, every pair within `margin` (m), closest first: dicts with the robot
    /// shape and its link, the other (an obstacle, or a shape and its link), the signed
    /// distance and the witness points in the base frame.
    #[pyo3(signature = (q, scene, margin = 0.0, **options))]
    fn contacts<'py>(
        &self,
        py: Python<'py>,
        q: Vec<f64>,
        scene: &Scene,
        margin: f64,
        options: Option<&Bound<'py, PyDict>>,
    ) -> PyResult<Vec<Bound<'py, PyDict>>> {
        let o = opts::collision_query(&Keywords::new("contacts", options, &[opts::COLLIDE])?)?;
        let g = self.collision_geometry()?;
        let found = collision::contacts(&self.model, g, &scene.scene, &q, o, margin).or_py()?;
        let shapes = g.shapes();
        let links = g.link_names();
        found
            .iter()
            .map(|c| {
                let d = PyDict::new(py);
                d.set_item("shape", &shapes[c.shape].name)?;
                d.set_item("link", &links[shapes[c.shape].link])?;
                match c.other {
                    Other::Obstacle(k) => {
                        d.set_item("other", &scene.scene.obstacles()[k].name)?;
                        d.set_item("other_link", py.None())?;
                    }
                    Other::Shape(j) => {
                        d.set_item("other", &shapes[j].name)?;
                        d.set_item("other_link", &links[shapes[j].link])?;
                    }
                }
                d.set_item("distance", c.distance)?;
                d.set_item("point", c.on_shape)?;
                d.set_item("other_point", c.on_other)?;
                Ok(d)
            })
            .collect()
    }

    /// Each collision shape's pose at q (rad, m) in the base frame, (n, 4, 4): the pose
    /// collision queries place it at. Limits are not checked: a drawing shows any q.
    fn shape_poses<'py>(
        &self,
        py: Python<'py>,
        q: Vec<f64>,
    ) -> PyResult<Bound<'py, PyArrayDyn<f64>>> {
        let poses = match self.geometry.as_deref() {
            Some(g) => collision::shape_poses(&self.model, g, &q).or_py()?,
            None => Vec::new(), // no shapes, as `collision_shapes` lists none
        };
        new_array(py, &[poses.len(), 4, 4], |out| {
            out.chunks_exact_mut(16)
                .zip(&poses)
                .for_each(|(o, p)| p.write_matrix(o));
            Ok(())
        })
    }

    /// The collision shapes: dicts with name, link (index), link_name, type, the
    /// shape's parameters, and pose (4×4, its placement in the link's frame).
    #[getter]
    fn collision_shapes<'py>(&self, py: Python<'py>) -> PyResult<Vec<Bound<'py, PyDict>>> {
        let Some(g) = self.geometry.as_deref() else {
            return Ok(Vec::new());
        };
        g.shapes()
            .iter()
            .map(|s| {
                let d = shape_dict(py, &s.name, &s.shape, &s.placement)?;
                d.set_item("link", s.link)?;
                d.set_item("link_name", &g.link_names()[s.link])?;
                Ok(d)
            })
            .collect()
    }
}
