//! `Robot.from_urdf` and `Robot.to_urdf`: the file reading (bounded) happens here,
//! the parsing in the core. Parse errors name the file, the line and the element.

use std::path::PathBuf;

use pyo3::prelude::*;
use pyo3::types::PyString;

use nutarm_core::build::{from_urdf, to_urdf, UrdfChain};

use crate::errors::OrPy;
use crate::files::{parse_error, read_text};
use crate::robot::Robot;

const KIND: &str = "a URDF file";

#[pymethods]
impl Robot {
    /// A chain read from URDF: a path (str or os.PathLike) or the XML text itself (a
    /// str starting with '<'). `base` and `tip` name the chain's end links; by default
    /// the root link and the only leaf (several leaves: the error lists them).
    ///
    /// Revolute, continuous, prismatic and fixed joints make the chain; floating and
    /// planar joints and mimic joints may sit off the chain (a chain holding one is
    /// refused, naming the joint); each link's inertial
    /// mass at its centre of mass becomes a point mass (fixed links included); links off
    /// the chain ride along with their joints at 0. DTDs are refused. A bad file raises
    /// `ParseError` naming the file, line and element.
    ///
    /// `<collision>` elements become the robot's collision geometry (box, cylinder,
    /// sphere; STL/OBJ meshes as their convex hulls): `package://pkg/...` names are
    /// found through `package_dirs` {pkg: folder}, other names relative to the file.
    /// `srdf`, a path, adds its `<disable_collisions>` pairs. Given either, a mesh that
    /// cannot be read is an error naming it; given neither, such a robot loads for
    /// kinematics without collision geometry.
    #[staticmethod]
    ///
    /// `tool_axis` is the direction, in the tool frame, along which the tool points into
    /// the work (default +z, or +x for a chain of the nut arm's shape).
    #[pyo3(signature = (path_or_text, base = None, tip = None, package_dirs = None, srdf = None,
                        tool_axis = None))]
    fn from_urdf(
        py: Python<'_>,
        path_or_text: &Bound<'_, PyAny>,
        base: Option<String>,
        tip: Option<String>,
        package_dirs: Option<std::collections::HashMap<String, PathBuf>>,
        srdf: Option<PathBuf>,
        tool_axis: Option<[f64; 3]>,
    ) -> PyResult<Robot> {
        let inline = match path_or_text.cast::<PyString>() {
            Ok(s) => {
                // A byte-order mark is an encoding's signature, not part of the text.
                let s = s.to_str()?.trim_start_matches('\u{feff}');
                let start = s.trim_start();
                (start.is_empty() || start.starts_with('<')).then(|| s.to_string())
            }
            Err(_) => None,
        };
        let (source, text) = match inline {
            Some(text) => ("<string>".to_string(), text),
            None => {
                let path: PathBuf = path_or_text.extract()?;
                (path.display().to_string(), read_text(py, &path, KIND)?)
            }
        };
        let named = |k: &str, v: &Option<String>| v.as_ref().map(|v| format!(", {k}='{v}'"));
        let origin = format!(
            "from_urdf('{source}'{}{})",
            named("base", &base).unwrap_or_default(),
            named("tip", &tip).unwrap_or_default()
        );
        let chain = UrdfChain { base, tip };
        let meshes = crate::collision::UrdfMeshes {
            folder: PathBuf::from(&source)
                .parent()
                .map(PathBuf::from)
                .unwrap_or_default(),
            package_dirs: package_dirs.unwrap_or_default(),
        };
        let strict = !meshes.package_dirs.is_empty() || srdf.is_some();
        let srdf = srdf
            .map(|p| read_text(py, &p, "an SRDF file"))
            .transpose()?;
        let robot = py.detach(|| {
            let model = from_urdf(&text, &chain)?;
            let model = match tool_axis {
                Some(axis) => model.with_tool_axis(axis)?,
                None => model,
            };
            match crate::collision::with_urdf_geometry(
                model.clone(),
                &text,
                &chain,
                &meshes,
                srdf.as_deref(),
            ) {
                Err(_) if !strict => Ok(Robot::wrap(model)),
                result => result,
            }
        });
        robot
            .map(|r| r.named_source(origin))
            .map_err(|e| parse_error(py, &source, e))
    }

    /// The robot as URDF text: links `link0` (base) … `linkN` and a `tool` link on a
    /// fixed joint, point masses as inertials (zero rotational inertia). Reading it back
    /// (here or with urdfdom/Pinocchio) gives the same FK, Jacobians and gravity torques.
    /// Helical joints have no URDF type and raise `ModelError`.
    #[pyo3(signature = (name = "robot"))]
    fn to_urdf(&self, name: &str) -> PyResult<String> {
        to_urdf(&self.model, name).or_py()
    }
}
