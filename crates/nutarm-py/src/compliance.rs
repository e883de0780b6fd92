//! Stiffness and deflection on `Robot`: joint stiffness, the links' tubes and the
//! tool's deflection under a wrench (core: `algo::compliance`).

use numpy::PyArrayDyn;
use pyo3::prelude::*;
use pyo3::types::PyDict;

use nutarm_core::algo::compliance::deflection_batch;
use nutarm_core::algo::dynamics::batch::PerRow;
use nutarm_core::algo::Frame;
use nutarm_core::build::nut_arm_beams::nut_arm_beams;
use nutarm_core::model::{Beam, BeamEnd, TubeSection};

use crate::description_types::BeamPy;
use crate::dynamics::{count, per_row};
use crate::errors::OrPy;
use crate::options::{self as opts, Keywords};
use crate::robot::Robot;

/// A link by index (0: the base) or by the name of one of its frames.
#[derive(FromPyObject)]
enum LinkRef {
    Index(usize),
    Name(String),
}

#[pymethods]
impl Robot {
    /// Joint stiffness per joint (N·m/rad, N/m for a slider; `inf`: rigid).
    #[getter]
    fn joint_stiffness(&self) -> Vec<f64> {
        self.model.joint_stiffness().to_vec()
    }

    /// The same chain with this stiffness per joint (N·m/rad, N/m; `inf`: rigid).
    fn with_joint_stiffness(&self, stiffness: Vec<f64>) -> PyResult<Robot> {
        let model = (*self.model)
            .clone()
            .with_joint_stiffness(stiffness)
            .or_py()?;
        Ok(self.derived(model, "with_joint_stiffness(...)"))
    }

    /// The links' beams (`Beam`: name, root and tip, each a link and a point in its
    /// frame; link 0: the base).
    #[getter]
    fn beams(&self) -> Vec<BeamPy> {
        self.model.beams().iter().cloned().map(BeamPy).collect()
    }

    /// The same chain with one more beam: a straight tube (diameters in m, moduli in
    /// Pa) from `root` to `tip`, each (link, point in that link's frame), the link by
    /// index or by a frame's name (a URDF link's, see `link_names`).
    #[pyo3(signature = (name, root, tip, **section))]
    fn with_beam(
        &self,
        name: String,
        root: (LinkRef, [f64; 3]),
        tip: (LinkRef, [f64; 3]),
        section: Option<&Bound<'_, PyDict>>,
    ) -> PyResult<Robot> {
        let section = opts::tube(&Keywords::new("with_beam", section, &[opts::TUBE])?)?;
        let end = |(link, point): (LinkRef, [f64; 3])| match link {
            LinkRef::Index(link) => Ok(BeamEnd { link, point }),
            LinkRef::Name(frame) => self.model.beam_end(&frame, point).or_py(),
        };
        let beam = Beam {
            name,
            root: end(root)?,
            tip: end(tip)?,
            section,
        };
        let mut beams = self.model.beams().to_vec();
        beams.push(beam);
        let model = (*self.model).clone().with_beams(beams).or_py()?;
        Ok(self.derived(model, "with_beam(...)"))
    }

    /// The nut arm's column, sleeve, slider and forearm as tubes of one section
    /// (diameters in m, moduli in Pa; default steel), replacing any beams.
    #[pyo3(signature = (outer_diameter, inner_diameter = 0.0, **moduli))]
    fn with_tubes(
        &self,
        outer_diameter: f64,
        inner_diameter: f64,
        moduli: Option<&Bound<'_, PyDict>>,
    ) -> PyResult<Robot> {
        let kw = Keywords::new("with_tubes", moduli, &[opts::MODULI])?;
        let section = opts::moduli(&kw, TubeSection::steel(outer_diameter, inner_diameter))?;
        let beams = nut_arm_beams(&self.model, &[section; 4]).or_py()?;
        let model = (*self.model).clone().with_beams(beams).or_py()?;
        Ok(self.derived(model, "with_tubes(...)"))
    }

    /// The tool's small displacement twist (δθ, δp), shape (..., 6), under the wrench
    /// F = (m, f) that it applies to its environment; both in `frame` as for `jacobian`
    /// ("world": rotation and the tool origin's displacement in base axes). δ = −C F
    /// with C = J K⁻¹ Jᵀ + the links' beams: the tool gives way against its push.
    #[pyo3(signature = (q, wrench, *, frame = "world", limits = "warn"))]
    fn deflection<'py>(
        &self,
        q: &Bound<'py, PyAny>,
        wrench: &Bound<'py, PyAny>,
        frame: &str,
        limits: &str,
    ) -> PyResult<Bound<'py, PyArrayDyn<f64>>> {
        let frame: Frame = frame.parse().or_py()?;
        let c = self.configs(q, limits)?;
        let w = per_row(wrench, "wrench", 6, &c)?;
        let w = PerRow::new("wrench", w.as_slice(), 6, count(&c)).or_py()?;
        self.run_batch(q.py(), &c, &[6], move |m, rows, o| {
            deflection_batch(m, rows, &w, frame, o)
        })
    }
}
