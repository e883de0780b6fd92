//! The base as a pose (`Robot.with_base`, `Robot.base`, `Scene.base`) and base
//! placement (`Robot._place`, wrapped by `nutarm.place`): the core's `place` module.

use std::sync::Arc;

use numpy::PyArrayDyn;
use pyo3::prelude::*;
use pyo3::types::PyDict;

use nutarm_core::advice::{advise, Advice, Suggestion, Unsuggested, LENGTH_NAMES};
use nutarm_core::lie::Se3;
use nutarm_core::place;
use nutarm_core::task::{approach_postures, TaskOptions};

use crate::convert::new_array;
use crate::convert::read_pose;
use crate::errors::OrPy;
use crate::options::{self as opts, Keywords};
use crate::robot::Robot;
use crate::scene::nut_arg;
use crate::scene::Scene;

fn pose_array<'py>(py: Python<'py>, t: &Se3) -> PyResult<Bound<'py, PyArrayDyn<f64>>> {
    new_array(py, &[4, 4], |o| {
        t.write_matrix(o);
        Ok(())
    })
}

fn array<'py>(
    py: Python<'py>,
    shape: &[usize],
    v: impl Iterator<Item = f64>,
) -> PyResult<Bound<'py, PyArrayDyn<f64>>> {
    let v: Vec<f64> = v.collect();
    new_array(py, shape, |o| {
        o.copy_from_slice(&v);
        Ok(())
    })
}

#[pymethods]
impl Robot {
    /// The same robot mounted at `world_T_base` (4×4, replacing any base pose): FK,
    /// Jacobians, collision, the task and plans are then in the world (the scene's)
    /// frame. The closed-form IK and the capability map stay in the base frame and
    /// refuse a mounted robot.
    #[allow(non_snake_case)] // the Python keyword reads as the pose it is
    fn with_base(&self, world_T_base: &Bound<'_, PyAny>) -> PyResult<Robot> {
        let t = read_pose(world_T_base, "world_T_base")?;
        let model = (*self.model).clone().with_base(&t).or_py()?;
        Ok(self.derived(model, "with_base(...)"))
    }

    /// world_T_base (4×4): where the arm is mounted (identity unless `with_base`).
    #[getter]
    fn base<'py>(&self, py: Python<'py>) -> PyResult<Bound<'py, PyArrayDyn<f64>>> {
        pose_array(py, self.model.base())
    }

    /// The core of `nutarm.place` (see there).
    #[pyo3(signature = (scene, nuts, **options))]
    fn _place(
        &self,
        py: Python<'_>,
        scene: &Scene,
        nuts: Vec<Bound<'_, PyAny>>,
        options: Option<&Bound<'_, PyDict>>,
    ) -> PyResult<Placement> {
        let options = opts::place(self, &Keywords::new("_place", options, &[opts::PLACE])?)?;
        let list = nuts
            .iter()
            .map(|n| nut_arg(scene, n))
            .collect::<PyResult<Vec<_>>>()?;
        let names = list.iter().map(|n| n.name.clone()).collect();
        let g = self.collision_geometry()?;
        let p = py
            .detach(|| place::place(&self.model, g, &scene.scene, &list, &options))
            .or_py()?;
        Ok(Placement {
            p: Arc::new(p),
            names,
        })
    }
}

/// One verified suggestion as a dict: `kind`, `fixes` (the failure's code) and its
/// numbers (`base` 4×4 with `distance` m and `yaw` rad; `tolerance` rad; `joint` and
/// `joints` and their `efforts`; `joint`, `stop`, `limit` and `by`; `travel` m;
/// `factor` and the joints' `stiffness`).
fn advice_dict<'py>(py: Python<'py>, robot: &Robot, a: &Advice) -> PyResult<Bound<'py, PyDict>> {
    let d = PyDict::new(py);
    d.set_item("kind", a.suggestion.kind())?;
    d.set_item("fixes", a.fixes)?;
    let name = |j: usize| robot.model.joints()[j].name.clone();
    match &a.suggestion {
        Suggestion::Base {
            base,
            distance,
            yaw,
        } => {
            d.set_item("base", pose_array(py, base)?)?;
            d.set_item("distance", distance)?;
            d.set_item("yaw", yaw)?;
        }
        Suggestion::Tolerance { tolerance } => d.set_item("tolerance", tolerance)?,
        Suggestion::Effort { needs } => {
            let joints: Vec<String> = needs.iter().map(|(j, _)| name(*j)).collect();
            let efforts: Vec<f64> = needs.iter().map(|(_, e)| *e).collect();
            d.set_item("joints", joints)?;
            d.set_item("efforts", efforts)?;
        }
        Suggestion::Limits {
            joint,
            upper,
            limit,
            by,
        } => {
            d.set_item("joint", name(*joint))?;
            d.set_item("stop", if *upper { "upper" } else { "lower" })?;
            d.set_item("limit", limit)?;
            d.set_item("by", by)?;
        }
        Suggestion::Travel { travel } => d.set_item("travel", travel)?,
        Suggestion::Stiffness { factor, joints } => {
            d.set_item("factor", factor)?;
            d.set_item("stiffness", joints)?;
        }
        Suggestion::Length { length, value, by } => {
            d.set_item("length", LENGTH_NAMES[*length])?;
            d.set_item("value", value)?;
            d.set_item("by", by)?;
        }
    }
    Ok(d)
}

/// A (failure, kind) that got no suggestion: `fixes`, `kind`, the reason's `reason`
/// code and its sentence `why`.
fn unsuggested_dict<'py>(py: Python<'py>, u: &Unsuggested) -> PyResult<Bound<'py, PyDict>> {
    let d = PyDict::new(py);
    d.set_item("kind", u.kind)?;
    d.set_item("fixes", u.fixes)?;
    d.set_item("reason", u.reason.code())?;
    d.set_item("why", u.reason.to_string())?;
    Ok(d)
}

#[pymethods]
impl Robot {
    /// What to change so that `nut` (a `Nut` or a name) is feasible: `suggestions`, per
    /// failure the verified suggestions of each kind (see `advice_dict`), and
    /// `unsuggested`, the (failure, kind) pairs tried that got none, with why (see
    /// `unsuggested_dict`); both empty when it is feasible. `base_radius` (m) bounds
    /// the base search around the current base; `stiffness` turns the stiffness check on.
    #[pyo3(signature = (scene, nut, **options))]
    fn advise<'py>(
        &self,
        py: Python<'py>,
        scene: &Scene,
        nut: &Bound<'py, PyAny>,
        options: Option<&Bound<'py, PyDict>>,
    ) -> PyResult<Bound<'py, PyDict>> {
        let options = opts::advice(self, &Keywords::new("advise", options, &[opts::ADVICE])?)?;
        let (nut, g) = (nut_arg(scene, nut)?, self.collision_geometry()?);
        let report = py
            .detach(|| advise(&self.model, g, &scene.scene, &nut, &options))
            .or_py()?;
        let d = PyDict::new(py);
        let given = report.advice.iter().map(|a| advice_dict(py, self, a));
        d.set_item("suggestions", given.collect::<PyResult<Vec<_>>>()?)?;
        let none = report.unsuggested.iter().map(|u| unsuggested_dict(py, u));
        d.set_item("unsuggested", none.collect::<PyResult<Vec<_>>>()?)?;
        Ok(d)
    }
}

#[pymethods]
impl Robot {
    /// Where the chosen posture's approach to `nut` stops, when it fails (the posture
    /// in contact for a hit): q, or None when the approach is free or never followed.
    fn approach_stop<'py>(
        &self,
        py: Python<'py>,
        scene: &Scene,
        nut: &Bound<'py, PyAny>,
    ) -> PyResult<Option<Bound<'py, PyArrayDyn<f64>>>> {
        let task = TaskOptions::for_model(&self.model);
        let (nut, g) = (nut_arg(scene, nut)?, self.collision_geometry()?);
        let found = py
            .detach(|| approach_postures(&self.model, g, &scene.scene, &nut, &task))
            .or_py()?;
        let q = found.blocked;
        q.map(|q| array(py, &[q.len()], q.into_iter())).transpose()
    }
}

#[pymethods]
impl Scene {
    /// The base pose world_T_base (4×4) the scene file asks for (`[base]`), or None.
    #[getter]
    fn base<'py>(&self, py: Python<'py>) -> PyResult<Option<Bound<'py, PyArrayDyn<f64>>>> {
        self.scene.base().map(|b| pose_array(py, b)).transpose()
    }
}

/// Base poses over a floor region and yaws, each scored by the task check: see
/// `nutarm.place`. Maps are (yaw, y, x); `feasible_map` adds the nut axis.
#[pyclass(module = "nutarm._core", frozen, name = "Placement")]
pub struct Placement {
    p: Arc<place::Placement>,
    names: Vec<String>,
}

#[pymethods]
impl Placement {
    /// world_T_base (4×4) of the best pose: most nuts, then the largest worst margin
    /// ratio, then the largest approach clearance.
    #[getter]
    fn best<'py>(&self, py: Python<'py>) -> PyResult<Bound<'py, PyArrayDyn<f64>>> {
        pose_array(py, &self.p.best)
    }

    /// Per nut, in the order given, whether it is feasible at the best pose.
    #[getter]
    fn feasible(&self) -> Vec<bool> {
        self.p.best_feasible().to_vec()
    }

    /// The fraction of the nuts feasible at the best pose.
    #[getter]
    fn coverage(&self) -> f64 {
        let n = self.p.nuts.max(1) as f64;
        self.p.best_score().count as f64 / n
    }

    #[getter]
    fn nuts(&self) -> Vec<String> {
        self.names.clone()
    }

    /// The best pose's worst margin ratio and approach clearance (m).
    #[getter]
    fn worst_margin_ratio(&self) -> f64 {
        self.p.best_score().worst_margin_ratio
    }

    #[getter]
    fn clearance(&self) -> f64 {
        self.p.best_score().clearance
    }

    #[getter]
    fn best_index(&self) -> [usize; 3] {
        self.p.best_index
    }

    #[getter]
    fn x<'py>(&self, py: Python<'py>) -> PyResult<Bound<'py, PyArrayDyn<f64>>> {
        array(py, &[self.p.x.len()], self.p.x.iter().copied())
    }

    #[getter]
    fn y<'py>(&self, py: Python<'py>) -> PyResult<Bound<'py, PyArrayDyn<f64>>> {
        array(py, &[self.p.y.len()], self.p.y.iter().copied())
    }

    /// The base yaws, rad.
    #[getter]
    fn yaws<'py>(&self, py: Python<'py>) -> PyResult<Bound<'py, PyArrayDyn<f64>>> {
        array(py, &[self.p.yaws.len()], self.p.yaws.iter().copied())
    }

    /// Feasible nuts per pose, (yaw, y, x).
    #[getter]
    fn count_map<'py>(&self, py: Python<'py>) -> PyResult<Bound<'py, PyArrayDyn<f64>>> {
        let shape = [self.p.yaws.len(), self.p.y.len(), self.p.x.len()];
        array(py, &shape, self.p.scores.iter().map(|s| s.count as f64))
    }

    /// Whether each nut is feasible at each pose, (yaw, y, x, nut), 1.0 or 0.0.
    #[getter]
    fn feasible_map<'py>(&self, py: Python<'py>) -> PyResult<Bound<'py, PyArrayDyn<f64>>> {
        let shape = [
            self.p.yaws.len(),
            self.p.y.len(),
            self.p.x.len(),
            self.p.nuts,
        ];
        array(
            py,
            &shape,
            self.p.feasible.iter().map(|&b| f64::from(u8::from(b))),
        )
    }

    /// Per-(pose, nut) task checks run, the pairs the inversion left (over every
    /// yaw), and the checks of a brute-force search (poses × nuts).
    #[getter]
    fn task_checks(&self) -> usize {
        self.p.task_checks
    }

    #[getter]
    fn candidates(&self) -> usize {
        self.p.candidates
    }

    #[getter]
    fn brute_force(&self) -> usize {
        self.p.brute_force
    }

    /// Whether one yaw decided every yaw (see the core's `yaw_symmetric`).
    #[getter]
    fn yaw_symmetric(&self) -> bool {
        self.p.yaw_symmetric
    }

    fn __repr__(&self) -> String {
        let s = self.p.best_score();
        let [x, y, z] = self.p.best.trans;
        format!(
            "Placement(best at ({x:.3}, {y:.3}, {z:.3}) m, yaw {:.1}°: {} of {} nuts, \
             {} task checks of {} brute force)",
            self.p.yaws[self.p.best_index[0]].to_degrees(),
            s.count,
            self.p.nuts,
            self.p.task_checks,
            self.p.brute_force
        )
    }
}
