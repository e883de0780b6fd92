//! Pickling: a robot goes to `multiprocessing` and Dask workers as its chain's parts
//! (joints, tool, point masses, source), read back by `Model::new` exactly.

use pyo3::prelude::*;
use pyo3::types::PyTuple;

use nutarm_core::lie::Se3;
use nutarm_core::{Joint, JointKind, Model, PointMass};

use crate::errors::{to_py, OrPy};
use crate::robot::Robot;

/// One joint as plain values: (name, kind, helical pitch, placement as 16 row-major
/// values, axis, limits).
type JointParts = (String, String, f64, Vec<f64>, [f64; 3], [f64; 2]);
type MassParts = (usize, f64, [f64; 3]);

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
            return Err(to_py(nutarm_core::Error::Model(format!(
                "joint '{name}' has kind '{other}': give revolute, prismatic or helical"
            ))))
        }
    };
    if placement.len() != 16 {
        return Err(crate::errors::ShapeError::new_err(format!(
            "joint '{name}' placement has {} values, a 4×4 pose has 16",
            placement.len()
        )));
    }
    Ok(Joint {
        name,
        kind,
        placement: Se3::from_matrix_slice(&placement),
        axis,
        limits,
    })
}

#[pymethods]
impl Robot {
    /// `pickle` support: the chain's parts, rebuilt by `Robot._from_parts`.
    fn __reduce__<'py>(&self, py: Python<'py>) -> PyResult<Bound<'py, PyTuple>> {
        let m = &self.model;
        let joints: Vec<JointParts> = m.joints().iter().map(joint_parts).collect();
        let masses: Vec<MassParts> = m.masses().iter().map(|p| (p.link, p.mass, p.com)).collect();
        let rebuild = py.get_type::<Robot>().getattr("_from_parts")?;
        let args = (joints, matrix(m.tool()), masses, self.source.clone());
        PyTuple::new(py, [rebuild.into_any(), args.into_pyobject(py)?.into_any()])
    }

    /// The inverse of `__reduce__`.
    #[staticmethod]
    fn _from_parts(
        joints: Vec<JointParts>,
        tool: Vec<f64>,
        masses: Vec<MassParts>,
        source: String,
    ) -> PyResult<Robot> {
        let joints = joints.into_iter().map(joint_of).collect::<PyResult<_>>()?;
        let masses = masses
            .into_iter()
            .map(|(link, mass, com)| PointMass { link, mass, com })
            .collect();
        if tool.len() != 16 {
            return Err(crate::errors::ShapeError::new_err(format!(
                "tool has {} values, a 4×4 pose has 16",
                tool.len()
            )));
        }
        let tool = Se3::from_matrix_slice(&tool);
        Ok(Robot::wrap(Model::new(joints, tool, masses).or_py()?).named_source(source))
    }
}
