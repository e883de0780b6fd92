//! The link pairs left out of self-collision, as Python sees them: each a frozen
//! `DisabledPair` named as MoveIt's SRDF names its `<disable_collisions>` (link1,
//! link2, reason), and the robot with more of them.

use std::sync::Arc;

use pyo3::prelude::*;

use nutarm_core::geometry::PairVerdict;

use crate::errors::OrPy;
use crate::robot::Robot;

/// Two links whose self-collision is not tested, and why: "adjacent" (a joint joins
/// them), "never" or "always" (found by sampling), or "by hand".
#[pyclass(frozen, eq, module = "nutarm._core", name = "DisabledPair")]
#[derive(Clone, Debug, PartialEq)]
pub struct DisabledPair {
    #[pyo3(get)]
    link1: String,
    #[pyo3(get)]
    link2: String,
    #[pyo3(get)]
    reason: &'static str,
}

fn reason(v: PairVerdict) -> &'static str {
    match v {
        PairVerdict::Adjacent => "adjacent",
        PairVerdict::Never => "never",
        PairVerdict::Always => "always",
        PairVerdict::ByHand => "by hand",
    }
}

#[pymethods]
impl DisabledPair {
    fn __repr__(&self) -> String {
        format!(
            "DisabledPair(link1={:?}, link2={:?}, reason={:?})",
            self.link1, self.link2, self.reason
        )
    }
}

#[pymethods]
impl Robot {
    /// The link pairs left out of self-collision (`DisabledPair`: link1, link2, reason).
    #[getter]
    fn disabled_collision_pairs(&self) -> Vec<DisabledPair> {
        let Some(g) = self.geometry.as_deref() else {
            return Vec::new();
        };
        let names = g.link_names();
        g.disabled_pairs()
            .iter()
            .map(|d| DisabledPair {
                link1: names[d.links[0]].clone(),
                link2: names[d.links[1]].clone(),
                reason: reason(d.verdict),
            })
            .collect()
    }

    /// The same robot with these link pairs (by name) left out of self-collision.
    fn with_disabled_collisions(&self, pairs: Vec<(String, String)>) -> PyResult<Robot> {
        let g = self.collision_geometry()?.clone();
        let g = g.with_disabled(&pairs).or_py()?;
        Ok(Robot {
            geometry: Some(Arc::new(g)),
            ..self.derived((*self.model).clone(), "with_disabled_collisions(...)")
        })
    }
}

pub fn register(m: &Bound<'_, PyModule>) -> PyResult<()> {
    m.add_class::<DisabledPair>()
}
