//! What a `Robot` is, read off its chain: the joints (names, types, limits, pitches),
//! the home pose, the point masses, the screw axes, and its `repr`.

use numpy::PyArrayDyn;
use pyo3::prelude::*;

use nutarm_core::algo;
use nutarm_core::algo::{screws, ScrewFrame};
use nutarm_core::JointKind;

use crate::convert::new_array;
use crate::description_types::PointMassPy;
use crate::errors::OrPy;
use crate::robot::Robot;

#[pymethods]
impl Robot {
    /// Number of joints.
    #[getter]
    fn dof(&self) -> usize {
        self.model.dof()
    }

    #[getter]
    fn joint_names(&self) -> Vec<String> {
        self.model.joints().iter().map(|j| j.name.clone()).collect()
    }

    /// "revolute", "prismatic" or "helical" per joint.
    #[getter]
    fn joint_types(&self) -> Vec<&'static str> {
        self.model.joints().iter().map(|j| j.kind.name()).collect()
    }

    /// Joint limits as a (dof, 2) array of [lower, upper], rad or m.
    #[getter]
    fn limits<'py>(&self, py: Python<'py>) -> PyResult<Bound<'py, PyArrayDyn<f64>>> {
        new_array(py, &[self.model.dof(), 2], |out| {
            for (o, j) in out.chunks_exact_mut(2).zip(self.model.joints()) {
                o.copy_from_slice(&j.limits);
            }
            Ok(())
        })
    }

    /// The joints (indices) whose value in `q` (rad, m) is outside their limits, by the
    /// rule every check uses (1e-9 of slack).
    fn outside_limits(&self, q: Vec<f64>) -> PyResult<Vec<usize>> {
        self.model.check_q(&q).or_py()?;
        Ok(self.model.outside_limits(&q))
    }

    /// Helical pitches (m/rad) per joint, 0 for revolute and prismatic joints.
    #[getter]
    fn pitches(&self) -> Vec<f64> {
        let pitch = |k| {
            if let JointKind::Helical { pitch } = k {
                pitch
            } else {
                0.0
            }
        };
        self.model.joints().iter().map(|j| pitch(j.kind)).collect()
    }

    /// The tool pose at q = 0 (M in Lynch & Park).
    #[getter]
    fn home<'py>(&self, py: Python<'py>) -> PyResult<Bound<'py, PyArrayDyn<f64>>> {
        let zero = vec![0.0; self.model.dof()];
        let t = algo::fk(&self.model, &zero).or_py()?;
        new_array(py, &[4, 4], |out| {
            t.write_matrix(out);
            Ok(())
        })
    }

    /// Point masses (`PointMass`: link, mass in kg, position in the link's frame in m);
    /// link 0 is the base.
    #[getter]
    fn masses(&self) -> Vec<PointMassPy> {
        self.model
            .masses()
            .iter()
            .cloned()
            .map(PointMassPy)
            .collect()
    }

    /// Screw axes at home as a (dof, 6) array of (ω, v): `space` S_i or `body` B_i.
    #[pyo3(signature = (frame = "space"))]
    fn screws<'py>(&self, py: Python<'py>, frame: &str) -> PyResult<Bound<'py, PyArrayDyn<f64>>> {
        let frame: ScrewFrame = frame.parse().or_py()?;
        let s = screws(&self.model, frame).or_py()?;
        new_array(py, &[s.len(), 6], |out| {
            for (o, si) in out.chunks_exact_mut(6).zip(&s) {
                o.copy_from_slice(si);
            }
            Ok(())
        })
    }

    fn __repr__(&self) -> String {
        let joints: Vec<String> = self
            .model
            .joints()
            .iter()
            .map(|j| format!("{} ({})", j.name, j.kind.name()))
            .collect();
        format!(
            "Robot(dof={}, joints=[{}], source={})",
            self.model.dof(),
            joints.join(", "),
            self.source
        )
    }
}
