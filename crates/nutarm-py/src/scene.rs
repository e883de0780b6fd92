//! `nutarm.Scene`: obstacles and nuts in the robot's base frame. The core holds the
//! scene; each `add_*` adds one part in place (amortised O(1): the core builds its
//! broad phase on the next query; a scene shared elsewhere is copied first). Files
//! (the scene and its meshes) are read here, parsed in the core.

use std::path::PathBuf;
use std::sync::Arc;

use pyo3::prelude::*;
use pyo3::types::{PyDict, PyTuple};

use nutarm_core::geometry::mesh::{parse_mesh, MeshFormat};
use nutarm_core::geometry::Shape;
use nutarm_core::lie::{Se3, Vec3};
use nutarm_core::scene::{self as core, Obstacle};
use nutarm_core::task::nut_wrench;
use nutarm_core::Error;

use crate::convert::read_pose;
use crate::errors::{to_py, OrPy};
use crate::files::read_bytes;
use crate::options::{self as opts, Keywords};
use crate::shapes::shape_dict;

/// A nut to tighten (see `Scene.add_nut`): SI units, angles in radians.
#[pyclass(frozen, module = "nutarm", name = "Nut")]
pub struct Nut {
    #[pyo3(get)]
    name: String,
    #[pyo3(get)]
    position: Vec3,
    #[pyo3(get)]
    axis: Vec3,
    #[pyo3(get)]
    torque: f64,
    #[pyo3(get)]
    breakaway: f64,
    #[pyo3(get)]
    push: f64,
    #[pyo3(get)]
    tolerance: f64,
    #[pyo3(get)]
    standoff: f64,
    #[pyo3(get)]
    seat: f64,
}

#[pymethods]
impl Nut {
    fn __repr__(&self) -> String {
        format!(
            "Nut('{}', position={:?}, axis={:?}, torque={}, push={})",
            self.name, self.position, self.axis, self.torque, self.push
        )
    }
}

/// The nut's numbers the core computes, so no floor above re-derives them.
#[pymethods]
impl Nut {
    /// The wrench the socket applies (`task::nut_wrench`): (−torque·breakaway·axis,
    /// −push·axis), N·m then N, world frame at the tool point.
    #[getter]
    fn wrench(&self) -> [f64; 6] {
        nut_wrench(&self.to_core())
    }
}

impl Nut {
    /// The core's nut with these numbers.
    fn to_core(&self) -> core::Nut {
        core::Nut {
            name: self.name.clone(),
            position: self.position,
            axis: self.axis,
            torque: self.torque,
            breakaway: self.breakaway,
            push: self.push,
            tolerance: self.tolerance,
            standoff: self.standoff,
            seat: self.seat,
        }
    }
}

impl From<&core::Nut> for Nut {
    fn from(n: &core::Nut) -> Nut {
        Nut {
            name: n.name.clone(),
            position: n.position,
            axis: n.axis,
            torque: n.torque,
            breakaway: n.breakaway,
            push: n.push,
            tolerance: n.tolerance,
            standoff: n.standoff,
            seat: n.seat,
        }
    }
}

/// Obstacles and nuts around a robot, in its base frame (metres).
#[pyclass(module = "nutarm", name = "Scene")]
pub struct Scene {
    pub scene: Arc<core::Scene>,
}

/// A pose from None (identity), a 3-vector (a position) or a 4×4 transform.
fn pose_arg(pose: Option<&Bound<'_, PyAny>>, what: &str) -> PyResult<Se3> {
    match pose {
        None => Ok(Se3::IDENTITY),
        Some(p) => match p.extract::<[f64; 3]>() {
            Ok(position) => Ok(Se3::from_translation(position)),
            Err(_) => read_pose(p, what),
        },
    }
}

impl Scene {
    fn add(&mut self, name: &str, shape: Shape, pose: Se3) -> PyResult<()> {
        let obstacle = Obstacle {
            name: name.to_string(),
            shape,
            pose,
        };
        Arc::make_mut(&mut self.scene)
            .add_obstacle(obstacle)
            .or_py()
    }
}

#[pymethods]
impl Scene {
    #[new]
    fn new() -> Scene {
        Scene {
            scene: Arc::new(core::Scene::default()),
        }
    }

    /// A box of full extents `size` (m) at `pose` (4×4, or a position; default identity).
    #[pyo3(signature = (name, size, pose = None))]
    fn add_box(
        &mut self,
        name: &str,
        size: [f64; 3],
        pose: Option<&Bound<'_, PyAny>>,
    ) -> PyResult<()> {
        self.add(name, Shape::Box { size }, pose_arg(pose, "pose")?)
    }

    #[pyo3(signature = (name, radius, position = [0.0; 3]))]
    fn add_sphere(&mut self, name: &str, radius: f64, position: [f64; 3]) -> PyResult<()> {
        self.add(
            name,
            Shape::Sphere { radius },
            Se3::from_translation(position),
        )
    }

    /// A flat-ended cylinder along the pose's z axis, centred on the pose's origin.
    #[pyo3(signature = (name, radius, length, pose = None))]
    fn add_cylinder(
        &mut self,
        name: &str,
        radius: f64,
        length: f64,
        pose: Option<&Bound<'_, PyAny>>,
    ) -> PyResult<()> {
        self.add(
            name,
            Shape::Cylinder { radius, length },
            pose_arg(pose, "pose")?,
        )
    }

    /// The points within `radius` of the segment a–b.
    fn add_capsule(&mut self, name: &str, a: [f64; 3], b: [f64; 3], radius: f64) -> PyResult<()> {
        self.add(name, Shape::Capsule { a, b, radius }, Se3::IDENTITY)
    }

    /// The half-space below the plane through `point`; `normal` points into free space.
    #[pyo3(signature = (name, point, normal))]
    fn add_plane(&mut self, name: &str, point: [f64; 3], normal: [f64; 3]) -> PyResult<()> {
        self.add(
            name,
            Shape::HalfSpace { normal },
            Se3::from_translation(point),
        )
    }

    /// A triangle mesh read from an STL or OBJ file, its vertices times `scale`.
    #[pyo3(signature = (name, path, pose = None, scale = 1.0))]
    fn add_mesh(
        &mut self,
        name: &str,
        path: PathBuf,
        pose: Option<&Bound<'_, PyAny>>,
        scale: f64,
    ) -> PyResult<()> {
        let source = path.display().to_string();
        let format = MeshFormat::of(&source).ok_or_else(|| {
            to_py(Error::UnknownChoice {
                name: "the mesh file's type".into(),
                value: source.clone(),
                choices: "an .stl or .obj file",
            })
        })?;
        let bytes = read_bytes(&path).or_py()?;
        let shape = parse_mesh(&bytes, format, [scale; 3]).map_err(|message| {
            to_py(
                nutarm_core::error::ModelError::BadMesh {
                    source_file: source,
                    message,
                }
                .into(),
            )
        })?;
        self.add(name, shape, pose_arg(pose, "pose")?)
    }

    /// A nut (kept for the task): `axis` along the bolt out of the surface (normalised),
    /// `torque` N·m (about −axis; negative loosens), `push` N, `tolerance` rad,
    /// `standoff` and `seat` m; `breakaway` (≥ 1) scales the torque a seized nut needs.
    /// The fields after `axis` may also come by position, in the order of `NUT`.
    #[pyo3(signature = (name, position, axis, *fields, **options))]
    fn add_nut(
        &mut self,
        name: &str,
        position: [f64; 3],
        axis: [f64; 3],
        fields: &Bound<'_, PyTuple>,
        options: Option<&Bound<'_, PyDict>>,
    ) -> PyResult<()> {
        let given = opts::by_position("add_nut", 3, opts::NUT, fields, options)?;
        let kw = Keywords::new("add_nut", given.as_ref(), &[opts::NUT, opts::NUT_BREAKAWAY])?;
        let nut = opts::nut(&kw, core::Nut::new(name, position, axis))?;
        Arc::make_mut(&mut self.scene).add_nut(nut).or_py()
    }

    /// Every obstacle as a dict: name, type, its parameters, pose (4×4).
    #[getter]
    pub(crate) fn obstacles<'py>(&self, py: Python<'py>) -> PyResult<Vec<Bound<'py, PyDict>>> {
        self.scene
            .obstacles()
            .iter()
            .map(|o| shape_dict(py, &o.name, &o.shape, &o.pose))
            .collect()
    }

    #[getter]
    fn nuts(&self) -> Vec<Nut> {
        self.scene.nuts().iter().map(Nut::from).collect()
    }

    fn nut(&self, name: &str) -> PyResult<Nut> {
        self.scene.nut(name).map(Nut::from).or_py()
    }

    fn __len__(&self) -> usize {
        self.scene.obstacles().len()
    }

    fn __repr__(&self) -> String {
        format!(
            "Scene({} obstacles, {} nuts)",
            self.scene.obstacles().len(),
            self.scene.nuts().len()
        )
    }
}

/// A nut given by name (looked up in the scene) or as a `Nut`.
pub(crate) fn nut_arg(scene: &Scene, nut: &Bound<'_, PyAny>) -> PyResult<core::Nut> {
    if let Ok(name) = nut.cast::<pyo3::types::PyString>() {
        let name = name.to_str()?;
        return scene.scene.nut(name).cloned().or_py();
    }
    let f = |key: &str| -> PyResult<f64> { nut.getattr(key)?.extract() };
    let v = |key: &str| -> PyResult<[f64; 3]> { nut.getattr(key)?.extract() };
    let breakaway = match nut.getattr("breakaway") {
        Ok(b) => b.extract()?,
        Err(_) => 1.0, // a nut-like object of its own, without one
    };
    Ok(core::Nut {
        name: nut.getattr("name")?.extract()?,
        position: v("position")?,
        axis: v("axis")?,
        torque: f("torque")?,
        breakaway,
        push: f("push")?,
        tolerance: f("tolerance")?,
        standoff: f("standoff")?,
        seat: f("seat")?,
    })
}
