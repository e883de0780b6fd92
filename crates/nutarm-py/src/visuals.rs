//! `Robot.urdf_visuals`: a URDF file's `<visual>` elements placed on the model's links,
//! for the viewer to draw (it loads the mesh files; the core only names them).

use std::path::PathBuf;

use pyo3::prelude::*;
use pyo3::types::PyDict;

use nutarm_core::build::urdf::{urdf_visuals, VisualGeometry};
use nutarm_core::build::{from_urdf, UrdfChain};

use crate::files::{parse_error, read_text};
use crate::robot::Robot;
use crate::shapes::shape_dict;

#[pymethods]
impl Robot {
    /// The `<visual>` elements of the URDF file at `path` on the chain from `base` to
    /// `tip` (as `from_urdf` reads it), in file order: dicts with `name`, `link` (0 the
    /// base, k + 1 moved by joint k) and its `link_name`, the `urdf_link` it belongs to,
    /// `pose` (4×4, in that link's frame),
    /// `rgba` (the material's colour or None) and the geometry: `type` "box", "sphere"
    /// or "cylinder" with their sizes, or "mesh_file" with `filename` as the URDF names
    /// it (`package://…` or relative to the file) and `scale`. A bad file raises
    /// `ParseError` naming the file, line and element.
    #[staticmethod]
    #[pyo3(signature = (path, base = None, tip = None))]
    fn urdf_visuals<'py>(
        py: Python<'py>,
        path: PathBuf,
        base: Option<String>,
        tip: Option<String>,
    ) -> PyResult<Vec<Bound<'py, PyDict>>> {
        let source = path.display().to_string();
        let text = read_text(py, &path, "a URDF file")?;
        let chain = UrdfChain { base, tip };
        let read = py.detach(|| {
            let model = from_urdf(&text, &chain)?;
            urdf_visuals(&text, &chain, &model)
        });
        let visuals = read.map_err(|e| parse_error(py, &source, e))?;
        visuals
            .iter()
            .map(|v| {
                let d = match &v.geometry {
                    VisualGeometry::Shape(s) => shape_dict(py, &v.name, s, &v.placement)?,
                    VisualGeometry::Mesh { filename, scale } => {
                        let d = PyDict::new(py);
                        d.set_item("type", "mesh_file")?;
                        d.set_item("filename", filename)?;
                        d.set_item("scale", scale)?;
                        d.set_item("name", &v.name)?;
                        d.set_item("pose", v.placement.to_matrix())?;
                        d
                    }
                };
                d.set_item("link", v.link)?;
                d.set_item("link_name", &v.link_name)?;
                d.set_item("urdf_link", &v.urdf_link)?;
                d.set_item("rgba", v.rgba)?;
                Ok(d)
            })
            .collect()
    }
}
