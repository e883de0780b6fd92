//! Scene files: `Scene.load` and `Scene.from_toml`, the bounded file reading (shared
//! with mesh files), and parse errors that name the file, line and key.

use std::path::{Path, PathBuf};
use std::sync::Arc;

use pyo3::prelude::*;

use nutarm_core::scene::{self as core, MeshSource};
use nutarm_core::Error;

use crate::errors::OrPy;
use crate::files::{file_error, parse_error};
use crate::scene::Scene;

/// The largest scene or mesh file read: 64 MiB.
const MAX_FILE_BYTES: u64 = 64 * 1024 * 1024;

/// Reads a file whole, refusing files over the bound.
pub fn read_bytes(path: &Path) -> Result<Vec<u8>, Error> {
    use std::io::Read;
    let file = std::fs::File::open(path).map_err(|e| file_error(path, &e))?;
    let mut bytes = Vec::new();
    file.take(MAX_FILE_BYTES + 1)
        .read_to_end(&mut bytes)
        .map_err(|e| file_error(path, &e))?;
    if bytes.len() as u64 > MAX_FILE_BYTES {
        return Err(Error::FileTooLarge {
            path: path.display().to_string(),
            limit: MAX_FILE_BYTES,
        });
    }
    Ok(bytes)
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
