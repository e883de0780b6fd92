//! Pickling: a robot goes to `multiprocessing` and Dask workers as its parts (joints,
//! tool, bodies with their inertia, motion limits, named frames, collision geometry,
//! source, tool axis), read back exactly.

use pyo3::prelude::*;
use std::sync::Arc;

use pyo3::types::{PyDict, PyTuple};

use nutarm_core::error::Counted;
use nutarm_core::geometry::{LinkShape, RobotGeometry};
use nutarm_core::lie::{Mat3, Se3, Vec3};
use nutarm_core::{Body, Inertia, Joint, JointKind, LinkFrame, Model, MotionLimits};

use crate::errors::{to_py, OrPy};
use crate::robot::Robot;
use crate::shapes::{shape_dict, shape_from_state};

/// One joint as plain values: (name, kind, helical pitch, placement as 16 row-major
/// values, axis, limits).
type JointParts = (String, String, f64, Vec<f64>, [f64; 3], [f64; 2]);
/// (link, mass, centre of mass, rotational inertia about it).
type BodyParts = (usize, f64, Vec3, Mat3);
/// (name, link, offset as 16 row-major values).
type FrameParts = (String, usize, Vec<f64>);
/// (link names, shapes as `collision_shapes` gives them, disabled link pairs).
type GeometryParts<'py> = (Vec<String>, Vec<Bound<'py, PyDict>>, Vec<(String, String)>);

fn matrix(t: &Se3) -> Vec<f64> {
    let mut m = vec![0.0; 16];
    t.write_matrix(&mut m);
    m
}

fn joint_parts(j: &Joint) -> JointParts {
    let pitch = match j.kind {
        JointKind::Helical { pitch } => pitch,
        _ => 0.0,
    };
    let kind = j.kind.name().to_string();
    (
        j.name.clone(),
        kind,
        pitch,
        matrix(&j.placement),
        j.axis,
        j.limits,
    )
}

fn joint_of((name, kind, pitch, placement, axis, limits): JointParts) -> PyResult<Joint> {
    let kind = match kind.as_str() {
        "revolute" => JointKind::Revolute,
        "prismatic" => JointKind::Prismatic,
        "helical" => JointKind::Helical { pitch },
        other => {
            return Err(to_py(nutarm_core::Error::Model(
                nutarm_core::error::ModelError::UnknownJointKind {
                    joint: name,
                    kind: other.into(),
                },
            )))
        }
    };
    if placement.len() != 16 {
        return Err(pose_count(
            format!("joint '{name}' placement"),
            placement.len(),
        ));
    }
    Ok(Joint {
        name,
        kind,
        placement: Se3::from_matrix_slice(&placement),
        axis,
        limits,
    })
}

/// A pickled pose of `got` values where a 4×4 pose has 16.
fn pose_count(what: String, got: usize) -> PyErr {
    to_py(nutarm_core::Error::Shape {
        what,
        got,
        expected: 16,
        counted: Counted::Has {
            whole: "a 4×4 pose",
            parts: "values",
        },
    })
}

fn pose_of(what: &str, values: &[f64]) -> PyResult<Se3> {
    if values.len() != 16 {
        return Err(pose_count(what.into(), values.len()));
    }
    Ok(Se3::from_matrix_slice(values))
}

fn geometry_parts<'py>(py: Python<'py>, g: &RobotGeometry) -> PyResult<GeometryParts<'py>> {
    let names = g.link_names().to_vec();
    let shapes = g
        .shapes()
        .iter()
        .map(|s| {
            let d = shape_dict(py, &s.name, &s.shape, &s.placement)?;
            d.set_item("link", s.link)?;
            Ok(d)
        })
        .collect::<PyResult<_>>()?;
    let disabled = g
        .disabled_pairs()
        .iter()
        .map(|d| (names[d.links[0]].clone(), names[d.links[1]].clone()))
        .collect();
    Ok((names, shapes, disabled))
}

fn geometry_of(
    model: &Model,
    (names, shapes, disabled): GeometryParts<'_>,
) -> PyResult<RobotGeometry> {
    let shapes = shapes
        .iter()
        .map(|d| {
            let get = |k: &str| {
                d.get_item(k)?.ok_or_else(|| {
                    to_py(nutarm_core::Error::MissingKey {
                        what: "a link shape",
                        key: k.into(),
                    })
                })
            };
            let pose: [[f64; 4]; 4] = get("pose")?.extract()?;
            let flat: Vec<f64> = pose.iter().flatten().copied().collect();
            Ok(LinkShape {
                name: get("name")?.extract()?,
                link: get("link")?.extract()?,
                placement: pose_of("a link shape's pose", &flat)?,
                shape: shape_from_state(d)?,
            })
        })
        .collect::<PyResult<_>>()?;
    // The pairs found by sampling come back as pairs given by hand: the same pairs
    // are tested, without sampling again.
    RobotGeometry::new(model, names, shapes)
        .and_then(|g| g.with_disabled(&disabled))
        .or_py()
}

/// A robot's parts by name, as `__reduce__` writes them and `_from_parts` reads them.
#[derive(FromPyObject)]
#[pyo3(from_item_all)]
struct RobotParts<'py> {
    joints: Vec<JointParts>,
    tool: Vec<f64>,
    bodies: Vec<BodyParts>,
    limits: Vec<[f64; 3]>,
    frames: Vec<FrameParts>,
    geometry: Option<GeometryParts<'py>>,
    source: String,
    tool_axis: [f64; 3],
}

#[pymethods]
impl Robot {
    /// `pickle` support: the robot's parts, rebuilt by `Robot._from_parts`.
    fn __reduce__<'py>(&self, py: Python<'py>) -> PyResult<Bound<'py, PyTuple>> {
        let m = &self.model;
        let joints: Vec<JointParts> = m.joints().iter().map(joint_parts).collect();
        let bodies: Vec<BodyParts> = m
            .bodies()
            .iter()
            .map(|b| (b.link, b.inertia.mass, b.inertia.com, b.inertia.rotational))
            .collect();
        let limits: Vec<[f64; 3]> = m
            .motion_limits()
            .iter()
            .map(|l| [l.effort, l.velocity, l.acceleration])
            .collect();
        let frames: Vec<FrameParts> = m
            .frames()
            .iter()
            .map(|f| (f.name.clone(), f.link, matrix(&f.offset)))
            .collect();
        let geometry = self
            .geometry
            .as_deref()
            .map(|g| geometry_parts(py, g))
            .transpose()?;
        let parts = PyDict::new(py);
        parts.set_item("joints", joints)?;
        parts.set_item("tool", matrix(m.tool()))?;
        parts.set_item("bodies", bodies)?;
        parts.set_item("limits", limits)?;
        parts.set_item("frames", frames)?;
        parts.set_item("geometry", geometry)?;
        parts.set_item("source", self.source.clone())?;
        parts.set_item("tool_axis", m.tool_axis())?;
        let rebuild = py.get_type::<Robot>().getattr("_from_parts")?;
        let args = (parts,).into_pyobject(py)?;
        PyTuple::new(py, [rebuild.into_any(), args.into_any()])
    }

    /// The inverse of `__reduce__`.
    #[staticmethod]
    fn _from_parts(parts: RobotParts<'_>) -> PyResult<Robot> {
        let RobotParts {
            joints,
            tool,
            bodies,
            limits,
            frames,
            geometry,
            source,
            tool_axis,
        } = parts;
        let joints = joints.into_iter().map(joint_of).collect::<PyResult<_>>()?;
        let tool = pose_of("tool", &tool)?;
        let bodies = bodies
            .into_iter()
            .map(|(link, mass, com, rotational)| Body {
                link,
                inertia: Inertia {
                    mass,
                    com,
                    rotational,
                },
            })
            .collect();
        let limits = limits
            .into_iter()
            .map(|[effort, velocity, acceleration]| MotionLimits {
                effort,
                velocity,
                acceleration,
            })
            .collect();
        let frames = frames
            .into_iter()
            .map(|(name, link, offset)| {
                Ok(LinkFrame {
                    offset: pose_of("a frame's offset", &offset)?,
                    name,
                    link,
                })
            })
            .collect::<PyResult<_>>()?;
        let model = Model::new(joints, tool, Vec::new())
            .and_then(|m| m.with_bodies(bodies))
            .and_then(|m| m.with_motion_limits(limits))
            .and_then(|m| m.with_frames(frames))
            .and_then(|m| m.with_tool_axis(tool_axis))
            .or_py()?;
        let geometry = geometry.map(|g| geometry_of(&model, g)).transpose()?;
        let mut robot = Robot::wrap(model).named_source(source);
        robot.geometry = geometry.map(Arc::new);
        Ok(robot)
    }
}
