//! The core's file-format schemas for `nutarm help FORMAT` and the manual: each key as
//! documented, and the keys each reader accepts (which a test compares).

use nutarm_core::build::model_file::schema::{model_reader_keys, MODEL_KEYS};
use nutarm_core::scene::reader::schema::{scene_reader_keys, SCENE_KEYS};
use nutarm_core::text::FileKey;
use pyo3::prelude::*;

use crate::errors::OrPy;

type Row = (
    &'static str,
    &'static str,
    &'static str,
    &'static str,
    &'static str,
    &'static str,
);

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

/// (table, key, type, units, default, meaning) of every key of a model or scene file.
#[pyfunction]
fn file_keys(name: &str) -> PyResult<Vec<Row>> {
    Ok(core_format(name)?
        .iter()
        .map(|k| (k.table, k.key, k.kind, k.units, k.default, k.meaning))
        .collect())
}

/// The keys the model-file or scene reader accepts, table by table.
#[pyfunction]
fn reader_keys(name: &str) -> PyResult<Vec<(String, Vec<&'static str>)>> {
    core_format(name)?;
    Ok(if name == "model" {
        model_reader_keys()
    } else {
        scene_reader_keys()
    })
}

pub fn register(m: &Bound<'_, PyModule>) -> PyResult<()> {
    m.add_function(wrap_pyfunction!(file_keys, m)?)?;
    m.add_function(wrap_pyfunction!(reader_keys, m)?)?;
    Ok(())
}
