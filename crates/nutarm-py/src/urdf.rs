//! `Robot.from_urdf` and `Robot.to_urdf`: the file reading (bounded) happens here,
//! the parsing in the core. Parse errors name the file, the line and the element.

use std::io::Read;
use std::path::{Path, PathBuf};

use pyo3::exceptions::PyOSError;
use pyo3::prelude::*;
use pyo3::types::PyString;

use nutarm_core::build::urdf::MAX_TEXT_BYTES;
use nutarm_core::build::{from_urdf, to_urdf, UrdfChain};
use nutarm_core::Error;

use crate::errors::{parse_error_in, OrPy};
use crate::robot::Robot;

/// A `ParseError` with the message "{source}: line N, element: message" and the
/// attributes `source`, `line` and `element` for programs to read.
fn parse_error(source: &str, line: usize, element: &str, message: &str) -> PyErr {
    let e = Error::Parse {
        line,
        element: element.into(),
        message: message.into(),
    };
    parse_error_in(source, e)
}

/// An `OSError` naming the file: `OSError(errno, strerror, filename)`, which Python
/// turns into the matching subclass (`FileNotFoundError`, `IsADirectoryError`, ...).
fn os_error(path: &Path, e: &std::io::Error) -> PyErr {
    let filename = path.display().to_string();
    match e.raw_os_error() {
        Some(errno) => {
            // The C library's text without Rust's " (os error N)" suffix.
            let text = e.to_string();
            let strerror = text
                .strip_suffix(&format!(" (os error {errno})"))
                .unwrap_or(&text)
                .to_string();
            PyOSError::new_err((errno, strerror, filename))
        }
        None => PyOSError::new_err(format!("{filename}: {e}")),
    }
}

/// The text of a URDF file, refusing files over the bound before reading them whole.
fn read_file(path: &PathBuf) -> PyResult<String> {
    let source = path.display().to_string();
    let file = std::fs::File::open(path).map_err(|e| os_error(path, &e))?;
    let mut bytes = Vec::new();
    file.take(MAX_TEXT_BYTES as u64 + 1)
        .read_to_end(&mut bytes)
        .map_err(|e| os_error(path, &e))?;
    if bytes.len() > MAX_TEXT_BYTES {
        let message =
            format!("the file is over the bound of {MAX_TEXT_BYTES} bytes for a URDF file");
        return Err(parse_error(&source, 1, "the document", &message));
    }
    let bytes = bytes.strip_prefix(b"\xef\xbb\xbf").unwrap_or(&bytes);
    match std::str::from_utf8(bytes) {
        Ok(text) => Ok(text.to_string()),
        Err(e) => {
            let line = 1 + bytes[..e.valid_up_to()]
                .iter()
                .filter(|&&b| b == b'\n')
                .count();
            Err(parse_error(
                &source,
                line,
                "the document",
                "the file is not UTF-8 text",
            ))
        }
    }
}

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
    #[pyo3(signature = (path_or_text, base = None, tip = None, package_dirs = None, srdf = None))]
    fn from_urdf(
        py: Python<'_>,
        path_or_text: &Bound<'_, PyAny>,
        base: Option<String>,
        tip: Option<String>,
        package_dirs: Option<std::collections::HashMap<String, PathBuf>>,
        srdf: Option<PathBuf>,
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
                (path.display().to_string(), read_file(&path)?)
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
        let srdf = srdf.map(|p| read_file(&p)).transpose()?;
        let robot = py.detach(|| {
            let model = from_urdf(&text, &chain)?;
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
        match robot {
            Ok(r) => Ok(r.named_source(origin)),
            Err(Error::Parse {
                line,
                element,
                message,
            }) => Err(parse_error(&source, line, &element, &message)),
            Err(e) => Err(e).or_py(),
        }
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
