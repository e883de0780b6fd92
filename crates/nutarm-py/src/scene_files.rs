//! Scene files: `Scene.load` and `Scene.from_toml` (files read by `files`, bounded),
//! and parse errors that name the file, line and key.

use std::path::{Path, PathBuf};
use std::sync::Arc;

use pyo3::prelude::*;

use nutarm_core::scene::{self as core, MeshSource};
use nutarm_core::Error;

use crate::errors::OrPy;
use crate::files::{parse_error, read_bounded, read_bytes, MAX_FILE_BYTES};
use crate::scene::Scene;

/// `read_file(path, limit=64 MiB)`: the bytes of a file that Python reads (sweep
/// files, drive catalogues), so that its failures are the same `OSError` subclasses,
/// with `errno` and `filename`, as a model's or a scene's (a file over `limit` is
/// `EFBIG`).
#[pyfunction]
#[pyo3(signature = (path, limit = MAX_FILE_BYTES))]
pub fn read_file(
    py: Python<'_>,
    path: PathBuf,
    limit: u64,
) -> PyResult<Bound<'_, pyo3::types::PyBytes>> {
    let bytes = py.detach(|| read_bounded(&path, limit)).or_py()?;
    Ok(pyo3::types::PyBytes::new(py, &bytes))
}

/// Mesh files named relative to a folder (the scene file's).
struct Folder(PathBuf);

impl MeshSource for Folder {
    fn bytes(&self, file: &str) -> Result<Vec<u8>, String> {
        read_bytes(&self.0.join(file)).map_err(|e| e.to_string())
    }
}

#[pymethods]
impl Scene {
    /// A scene read from a TOML scene file; mesh files are found relative to it. A bad
    /// file raises `ParseError` naming the file, line and key.
    #[staticmethod]
    fn load(py: Python<'_>, path: PathBuf) -> PyResult<Scene> {
        let source = path.display().to_string();
        let bytes = read_bytes(&path).or_py()?;
        let text = String::from_utf8(bytes).map_err(|_| {
            parse_error(
                py,
                &source,
                Error::Parse {
                    line: 1,
                    element: "the file".into(),
                    message: "the file is not UTF-8 text".into(),
                },
            )
        })?;
        let folder = Folder(path.parent().map(Path::to_path_buf).unwrap_or_default());
        let scene = py
            .detach(|| core::parse_scene(&text, &folder))
            .map_err(|e| parse_error(py, &source, e))?;
        Ok(Scene {
            scene: Arc::new(scene),
        })
    }

    /// A scene from the text of a scene file (no meshes: they need a folder).
    #[staticmethod]
    fn from_toml(py: Python<'_>, text: &str) -> PyResult<Scene> {
        let scene = core::parse_scene(text, &()).map_err(|e| parse_error(py, "<string>", e))?;
        Ok(Scene {
            scene: Arc::new(scene),
        })
    }
}
