//! TOML model files: `Robot.from_toml`, `Robot.load_toml` and `Robot.to_toml`. The
//! core reads and writes them; this file only reads the file and names it in errors.

use std::path::PathBuf;
use std::sync::Arc;

use pyo3::prelude::*;

use nutarm_core::build::model_file::{self, nut_arm_radii};

use crate::errors::OrPy;
use crate::files::{parse_error, read_text};
use crate::robot::Robot;

/// The robot of a model file's text; `source` names the text in errors and `repr`.
fn robot_of(py: Python<'_>, text: &str, source: &str) -> PyResult<Robot> {
    let file = py
        .detach(|| model_file::from_toml(text))
        .map_err(|e| parse_error(py, source, e))?;
    let mut robot = Robot::wrap(file.model).named_source(format!("from_toml('{source}')"));
    robot.geometry = file.geometry.map(Arc::new);
    Ok(robot)
}

#[pymethods]
impl Robot {
    /// The robot of TOML model text (see `nutarm.models`); `source` names it in errors.
    /// A bad file raises `ParseError` naming the source, line and key.
    #[staticmethod]
    #[pyo3(signature = (text, source = "<string>"))]
    fn from_toml(py: Python<'_>, text: &str, source: &str) -> PyResult<Robot> {
        robot_of(py, text, source)
    }

    /// The robot of the TOML model file at `path` (at most 10 MiB of UTF-8 text).
    #[staticmethod]
    fn load_toml(py: Python<'_>, path: PathBuf) -> PyResult<Robot> {
        let source = path.display().to_string();
        let text = read_text(py, &path, "a model file")?;
        robot_of(py, &text, &source)
    }

    /// The robot as a TOML model file: the PoE form in m, rad and kg, with its bodies,
    /// effort/velocity/acceleration limits, tool axis and (for the nut arm's geometry)
    /// collision radii. `Robot.from_toml` reads it back to the same chain.
    #[pyo3(signature = (name = "robot"))]
    fn to_toml(&self, name: &str) -> PyResult<String> {
        let radii = self.geometry.as_deref().and_then(nut_arm_radii);
        model_file::to_toml(&self.model, radii.as_ref(), name).or_py()
    }
}
