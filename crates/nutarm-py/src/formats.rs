//! The core's file-format schemas for `nutarm help FORMAT` and the manual: each key as
//! documented (the core's `FileKey`, as a frozen class), and the keys each reader
//! accepts by table (which a test compares).

use nutarm_core::build::model_file::schema::{model_reader_keys, MODEL_KEYS};
use nutarm_core::scene::reader::schema::{scene_reader_keys, SCENE_KEYS};
use nutarm_core::text::FileKey;
use pyo3::prelude::*;
use pyo3::types::{IntoPyDict, PyDict};

use crate::errors::OrPy;

/// One documented key of a model or scene file: its table, key, TOML type (`kind`),
/// units, default and meaning, all as the manual prints them.
#[pyclass(frozen, module = "nutarm._core", name = "FileKey")]
pub struct FileKeyPy(&'static FileKey);

#[pymethods]
impl FileKeyPy {
    /// "the file" for top-level keys, "[units]", "[[nut]]", ...
    #[getter]
    fn table(&self) -> &'static str {
        self.0.table
    }
    #[getter]
    fn key(&self) -> &'static str {
        self.0.key
    }
    /// The TOML type: "string", "number", "[x, y, z]", "table", ...
    #[getter]
    fn kind(&self) -> &'static str {
        self.0.kind
    }
    #[getter]
    fn units(&self) -> &'static str {
        self.0.units
    }
    /// The default as the manual shows it ("required" where it has none).
    #[getter]
    fn default(&self) -> &'static str {
        self.0.default
    }
    #[getter]
    fn meaning(&self) -> &'static str {
        self.0.meaning
    }
    fn __repr__(&self) -> String {
        format!("FileKey({} {})", self.0.table, self.0.key)
    }
}

fn core_format(name: &str) -> PyResult<&'static [FileKey]> {
    match name {
        "model" => Ok(MODEL_KEYS),
        "scene" => Ok(SCENE_KEYS),
        _ => Err(nutarm_core::Error::UnknownChoice {
            name: "format".into(),
            value: name.into(),
            choices: "'model' or 'scene' (the files the core reads)",
        })
        .or_py(),
    }
}

/// Every key of a model or scene file, as documented, in the manual's order.
#[pyfunction]
fn file_keys(name: &str) -> PyResult<Vec<FileKeyPy>> {
    Ok(core_format(name)?.iter().map(FileKeyPy).collect())
}

/// The keys the model-file or scene reader accepts, by table (in the manual's order).
#[pyfunction]
fn reader_keys<'py>(py: Python<'py>, name: &str) -> PyResult<Bound<'py, PyDict>> {
    core_format(name)?;
    let by_table = if name == "model" {
        model_reader_keys()
    } else {
        scene_reader_keys()
    };
    by_table.into_py_dict(py)
}

pub fn register(m: &Bound<'_, PyModule>) -> PyResult<()> {
    m.add_class::<FileKeyPy>()?;
    m.add_function(wrap_pyfunction!(file_keys, m)?)?;
    m.add_function(wrap_pyfunction!(reader_keys, m)?)?;
    Ok(())
}
