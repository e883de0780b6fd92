//! The chain's description as the core holds it, one class per core struct: a rigid
//! `Body` on a link and its `Inertia`, a `PointMass`, a named `LinkFrame`, a `Beam`
//! between two `BeamEnd`s. Read-only copies of the model's own numbers (SI units, link frames).

use pyo3::prelude::*;

use nutarm_core::model::{Beam, BeamEnd, LinkFrame};
use nutarm_core::{Body, Inertia, PointMass};

/// Mass (kg), centre of mass (m) and rotational inertia about it (kg·m²), in a
/// link's frame (`model::Inertia`).
#[pyclass(frozen, module = "nutarm._core", name = "Inertia")]
pub struct InertiaPy(pub(crate) Inertia);

#[pymethods]
impl InertiaPy {
    #[getter]
    fn mass(&self) -> f64 {
        self.0.mass
    }
    #[getter]
    fn com(&self) -> [f64; 3] {
        self.0.com
    }
    #[getter]
    fn rotational(&self) -> [[f64; 3]; 3] {
        self.0.rotational
    }
    fn __repr__(&self) -> String {
        format!("Inertia(mass={} kg, com={:?} m)", self.0.mass, self.0.com)
    }
}

/// A rigid body fixed to `link` (0: the base), its inertia in that link's frame.
#[pyclass(frozen, from_py_object, module = "nutarm._core", name = "Body")]
#[derive(Clone)]
pub struct BodyPy(pub(crate) Body);

/// A point mass (kg) at `com` (m) in link `link`'s frame (0: the base).
#[pyclass(frozen, from_py_object, module = "nutarm._core", name = "PointMass")]
#[derive(Clone)]
pub struct PointMassPy(pub(crate) PointMass);

#[pymethods]
impl PointMassPy {
    #[getter]
    fn link(&self) -> usize {
        self.0.link
    }
    #[getter]
    fn mass(&self) -> f64 {
        self.0.mass
    }
    #[getter]
    fn com(&self) -> [f64; 3] {
        self.0.com
    }
    fn __repr__(&self) -> String {
        let m = &self.0;
        format!(
            "PointMass(link={}, mass={} kg, com={:?} m)",
            m.link, m.mass, m.com
        )
    }
}

#[pymethods]
impl BodyPy {
    #[getter]
    fn link(&self) -> usize {
        self.0.link
    }
    #[getter]
    fn inertia(&self) -> InertiaPy {
        InertiaPy(self.0.inertia)
    }
    fn __repr__(&self) -> String {
        format!(
            "Body(link={}, mass={} kg)",
            self.0.link, self.0.inertia.mass
        )
    }
}

/// A named frame fixed to `link` (0: the base) at `offset` (4×4, m) in its frame.
#[pyclass(frozen, module = "nutarm._core", name = "LinkFrame")]
pub struct LinkFramePy(pub(crate) LinkFrame);

#[pymethods]
impl LinkFramePy {
    #[getter]
    fn name(&self) -> &str {
        &self.0.name
    }
    #[getter]
    fn link(&self) -> usize {
        self.0.link
    }
    #[getter]
    fn offset(&self) -> [[f64; 4]; 4] {
        self.0.offset.to_matrix()
    }
    fn __repr__(&self) -> String {
        format!("LinkFrame({:?} on link {})", self.0.name, self.0.link)
    }
}

/// One end of a beam: `point` (m) fixed in link `link`'s frame (0: the base).
#[pyclass(frozen, module = "nutarm._core", name = "BeamEnd")]
pub struct BeamEndPy(pub(crate) BeamEnd);

#[pymethods]
impl BeamEndPy {
    #[getter]
    fn link(&self) -> usize {
        self.0.link
    }
    #[getter]
    fn point(&self) -> [f64; 3] {
        self.0.point
    }
    fn __repr__(&self) -> String {
        format!("BeamEnd(link={}, point={:?} m)", self.0.link, self.0.point)
    }
}

/// A link's beam for the deflection model: `name`, from `root` (toward the base,
/// where it is held) to `tip`.
#[pyclass(frozen, module = "nutarm._core", name = "Beam")]
pub struct BeamPy(pub(crate) Beam);

#[pymethods]
impl BeamPy {
    #[getter]
    fn name(&self) -> &str {
        &self.0.name
    }
    #[getter]
    fn root(&self) -> BeamEndPy {
        BeamEndPy(self.0.root)
    }
    #[getter]
    fn tip(&self) -> BeamEndPy {
        BeamEndPy(self.0.tip)
    }
    fn __repr__(&self) -> String {
        let (name, a, b) = (&self.0.name, self.0.root.link, self.0.tip.link);
        format!("Beam({name:?}, links {a} to {b})")
    }
}

pub fn register(m: &Bound<'_, PyModule>) -> PyResult<()> {
    m.add_class::<InertiaPy>()?;
    m.add_class::<BodyPy>()?;
    m.add_class::<PointMassPy>()?;
    m.add_class::<LinkFramePy>()?;
    m.add_class::<BeamEndPy>()?;
    m.add_class::<BeamPy>()
}
