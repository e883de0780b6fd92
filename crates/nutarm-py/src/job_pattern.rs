//! The orders of a job's pass for `nutarm.job`: the star pattern round the fitted bolt
//! circle (`BoltCircle`, the core's struct) and the fastest order.

use numpy::PyArray1;
use pyo3::prelude::*;

use nutarm_core::job::{self, BoltCircle};

use crate::errors::OrPy;

/// The circle fitted to a joint's nuts (`job::BoltCircle`).
#[pyclass(frozen, module = "nutarm", name = "BoltCircle")]
pub struct BoltCirclePy(BoltCircle);

#[pymethods]
impl BoltCirclePy {
    /// (3,) its centre, m.
    #[getter]
    fn center<'py>(&self, py: Python<'py>) -> Bound<'py, PyArray1<f64>> {
        PyArray1::from_slice(py, &self.0.center)
    }
    /// (3,) its unit normal: the nuts' mean axis.
    #[getter]
    fn normal<'py>(&self, py: Python<'py>) -> Bound<'py, PyArray1<f64>> {
        PyArray1::from_slice(py, &self.0.normal)
    }
    /// m.
    #[getter]
    fn radius(&self) -> f64 {
        self.0.radius
    }
    /// The RMS distance of the projected nuts from the circle, m: how well they fit.
    #[getter]
    fn rms(&self) -> f64 {
        self.0.rms
    }
    /// Each nut's angle round the circle, rad (counter-clockwise about the normal,
    /// from the first nut, in [0, 2π)).
    #[getter]
    fn angles<'py>(&self, py: Python<'py>) -> Bound<'py, PyArray1<f64>> {
        PyArray1::from_slice(py, &self.0.angles)
    }
    /// The nuts' indices round the circle: bolt 1 (the first nut) first.
    fn numbering(&self) -> Vec<usize> {
        self.0.numbering()
    }
    fn __repr__(&self) -> String {
        let c = &self.0;
        let [x, y, z] = c.center;
        format!(
            "BoltCircle({} nuts, radius {:.4} m round ({x:.4}, {y:.4}, {z:.4}) m, rms {:.2e} m)",
            c.angles.len(),
            c.radius,
            c.rms
        )
    }
}

/// A pass in PCC-1's legacy cross pattern: the nuts' indices in the order tightened
/// and the circle they were numbered round.
#[pyclass(frozen, module = "nutarm", name = "StarOrder")]
pub struct StarOrder {
    #[pyo3(get)]
    order: Vec<usize>,
    circle: BoltCircle,
}

#[pymethods]
impl StarOrder {
    #[getter]
    fn circle(&self) -> BoltCirclePy {
        BoltCirclePy(self.circle.clone())
    }
    fn __repr__(&self) -> String {
        format!("StarOrder(order={:?})", self.order)
    }
}

/// The nuts' star order and their fitted bolt circle.
#[pyfunction]
fn _star_order(positions: Vec<[f64; 3]>, axes: Vec<[f64; 3]>) -> PyResult<StarOrder> {
    let (order, circle) = job::star_order(&positions, &axes).or_py()?;
    Ok(StarOrder { order, circle })
}

/// PCC-1's legacy cross pattern: bolt numbers (1-based) in the order tightened.
#[pyfunction]
fn _legacy_cross(count: usize) -> PyResult<Vec<usize>> {
    job::legacy_cross(count).or_py()
}

/// The order of least time through a pass (`job::fastest_order`, an exact search).
#[pyclass(frozen, module = "nutarm", name = "FastestOrder")]
pub struct FastestOrder {
    /// The seats (indices into the entry times) in the order visited.
    #[pyo3(get)]
    order: Vec<usize>,
    /// The pass's time in that order, s.
    #[pyo3(get)]
    seconds: f64,
}

#[pymethods]
impl FastestOrder {
    fn __repr__(&self) -> String {
        format!(
            "FastestOrder(order={:?}, seconds={})",
            self.order, self.seconds
        )
    }
}

/// The order of least time through a pass (exact search) and that time.
#[pyfunction]
fn _fastest_order(
    entry: Vec<f64>,
    transfer: Vec<Vec<f64>>,
    exit: Vec<f64>,
) -> PyResult<FastestOrder> {
    let (order, seconds) = job::fastest_order(&entry, &transfer, &exit).or_py()?;
    Ok(FastestOrder { order, seconds })
}

pub fn register(m: &Bound<'_, PyModule>) -> PyResult<()> {
    m.add_class::<BoltCirclePy>()?;
    m.add_class::<StarOrder>()?;
    m.add_class::<FastestOrder>()?;
    m.add_function(wrap_pyfunction!(_star_order, m)?)?;
    m.add_function(wrap_pyfunction!(_legacy_cross, m)?)?;
    m.add_function(wrap_pyfunction!(_fastest_order, m)?)?;
    Ok(())
}
