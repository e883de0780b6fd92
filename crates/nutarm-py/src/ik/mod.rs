//! Inverse kinematics on `Robot`: `ik` and `ik_batch` (Levenberg–Marquardt, any
//! chain), and for nut-arm-shaped chains `ik_closed_form` (every branch with its limit
//! status) and `ik_closed_form_batch`. The seed's gradient descent is `ik_gradient`
//! (`gradient.rs`). Options and their defaults are the core's `IkOptions`.

use pyo3::prelude::*;

use nutarm_core::algo::ik::rrpr::{
    self, batch::RowSolution, Family, PitchSolutions, PoseSolution, RrprGeometry, Solution,
};
use nutarm_core::algo::ik::{self, IkOptions, Target};
use nutarm_core::lie::Se3;
use nutarm_core::Error;

use crate::convert::{check_finite, read, shape_str, Values};
use crate::errors::{to_py, OrPy, ShapeError};
use crate::robot::Robot;

mod gradient;
mod results;

pub use results::{ClosedFormBatch, ClosedFormIk, IkBatchResult, IkBranch, IkResult};

/// Batches at least this long release the GIL.
const DETACH_ROWS: usize = 64;

/// Target rows read from Python: (3,) points or (4, 4) poses, one or (N, ...). A
/// float64 C-contiguous array is borrowed, not copied (a 200k-pose batch is 25.6 MB).
struct TargetRows<'py> {
    /// 3 or 16 values per row.
    per_row: usize,
    data: Values<'py>,
    single: bool,
}

impl TargetRows<'_> {
    fn values(&self) -> &[f64] {
        self.data.as_slice()
    }
}

fn read_targets<'py>(obj: &Bound<'py, PyAny>, batch: bool) -> PyResult<TargetRows<'py>> {
    let v = read(obj, "target")?;
    let shape = v.shape();
    let (per_row, single) = match shape.as_slice() {
        [3] if !batch => (3, true),
        [4, 4] if !batch => (16, true),
        [_, 3] if batch => (3, false),
        [_, 4, 4] if batch => (16, false),
        _ => {
            let want = if batch {
                "(N, 3) positions or (N, 4, 4) poses"
            } else {
                "a 3-vector or a 4×4 pose"
            };
            return Err(ShapeError::new_err(format!(
                "target has shape {}: give {want}",
                shape_str(&shape)
            )));
        }
    };
    let values = v.as_slice();
    let lead = if single { vec![] } else { vec![shape[0]] };
    check_finite(values, per_row, &lead, "target")?;
    if per_row == 16 {
        for (k, m) in values.chunks_exact(16).enumerate() {
            if m[12..16] != [0.0, 0.0, 0.0, 1.0] {
                return Err(to_py(Error::InvalidArgument(format!(
                    "target{} has bottom row {:?}; a pose has (0, 0, 0, 1)",
                    if single {
                        String::new()
                    } else {
                        format!("[{k}]")
                    },
                    &m[12..16]
                ))));
            }
        }
    }
    Ok(TargetRows {
        per_row,
        data: v,
        single,
    })
}

fn point(row: &[f64]) -> [f64; 3] {
    [row[0], row[1], row[2]]
}

/// One row as a numeric target for `task`; `axis` is the axis task's direction(s).
fn target_of(
    task: &str,
    row: &[f64],
    axis: Option<[f64; 3]>,
    tool_axis: [f64; 3],
) -> PyResult<Target> {
    let pose = (row.len() == 16).then(|| Se3::from_matrix_slice(row));
    match (task, pose) {
        ("pose", Some(t)) => Ok(Target::Pose(t)),
        ("pose", None) => Err(ShapeError::new_err("task='pose' needs a 4×4 target pose")),
        ("position", Some(t)) => Ok(Target::Position(t.trans)),
        ("position", None) => Ok(Target::Position(point(row))),
        ("axis", p) => {
            let (pt, from_pose) = match p {
                Some(t) => (t.trans, Some(t.act_vector(tool_axis))),
                None => (point(row), None),
            };
            let axis = axis.or(from_pose).ok_or_else(|| {
                to_py(Error::InvalidArgument(
                    "task='axis' needs the approach direction: pass axis=(ax, ay, az) or a 4×4 target pose".into(),
                ))
            })?;
            Ok(Target::Axis { point: pt, axis })
        }
        (other, _) => Err(to_py(Error::InvalidArgument(format!(
            "task='{other}': give \"pose\", \"position\" or \"axis\" (position + tool axis)"
        )))),
    }
}

fn to_branch(py: Python<'_>, s: &Solution, names: &[&str]) -> PyResult<Py<IkBranch>> {
    let (blocked_by, message) = match s.blocked {
        None => (None, None),
        Some(hit) => (
            Some(names[hit.joint].to_string()),
            Some(rrpr::Unreachable::Blocked(hit).describe(names)),
        ),
    };
    Py::new(
        py,
        IkBranch {
            branch: s.branch.name(),
            q: s.q,
            within_limits: s.within_limits(),
            blocked_by,
            message,
        },
    )
}

fn vec3(v: Option<Vec<f64>>, what: &str) -> PyResult<Option<[f64; 3]>> {
    match v {
        None => Ok(None),
        Some(v) if v.len() == 3 => Ok(Some([v[0], v[1], v[2]])),
        Some(v) => Err(ShapeError::new_err(format!(
            "{what} has {} values, give 3",
            v.len()
        ))),
    }
}

impl Robot {
    /// The closed form's geometry, read off the chain on first use and kept.
    pub(crate) fn geometry(&self) -> PyResult<&RrprGeometry> {
        self.rrpr
            .get_or_init(|| RrprGeometry::from_model(&self.model))
            .as_ref()
            .map_err(|e| to_py(e.clone()))
    }

    pub(crate) fn names(&self) -> Vec<&str> {
        self.model
            .joints()
            .iter()
            .map(|j| j.name.as_str())
            .collect()
    }

    pub(crate) fn q_near(&self, q: Option<Vec<f64>>, what: &str) -> PyResult<Option<Vec<f64>>> {
        if let Some(q) = &q {
            self.model.check_q(q).map_err(|e| match e {
                Error::Shape { got, .. } => ShapeError::new_err(format!(
                    "{what} has {got} values, the arm has {} joints",
                    self.model.dof()
                )),
                e => to_py(e),
            })?;
        }
        Ok(q)
    }
}

#[pymethods]
impl Robot {
    /// Inverse kinematics by damped least squares (Levenberg–Marquardt) for any chain,
    /// joint limits kept inside the iteration. `task` is "pose" (target a 4×4
    /// base_T_tool), "position" (a 3-vector, or a pose whose position is used) or "axis"
    /// (a point and the tool axis' direction: give `axis=`, or a pose whose `tool_axis`
    /// column is used).
    ///
    /// From `q0` (default: each joint at 0, or at the middle of its limits where they
    /// exclude 0) and then up to `restarts` seeded random starts, each attempt
    /// `max_iterations` trials; `all_solutions=True` spends them all and collects the
    /// distinct solutions. Converged means FK within position_tolerance (m) and
    /// orientation_tolerance (rad). `method` is "lm", the only one; the seed's gradient
    /// descent is `ik_gradient`.
    #[pyo3(signature = (target, task = "pose", q0 = None, method = "lm", *,
                        position_tolerance = IkOptions::default().position_tolerance,
                        orientation_tolerance = IkOptions::default().orientation_tolerance,
                        max_iterations = IkOptions::default().max_iterations as i64,
                        restarts = IkOptions::default().restarts as i64,
                        seed = IkOptions::default().seed as i64,
                        tool_axis = None, axis = None,
                        all_solutions = IkOptions::default().all_solutions))]
    #[allow(clippy::too_many_arguments)]
    fn ik(
        &self,
        py: Python<'_>,
        target: &Bound<'_, PyAny>,
        task: &str,
        q0: Option<Vec<f64>>,
        method: &str,
        position_tolerance: f64,
        orientation_tolerance: f64,
        max_iterations: i64,
        restarts: i64,
        seed: i64,
        tool_axis: Option<Vec<f64>>,
        axis: Option<Vec<f64>>,
        all_solutions: bool,
    ) -> PyResult<IkResult> {
        check_method(method)?;
        let rows = read_targets(target, false)?;
        let q0 = self.q_near(q0, "q0")?;
        let opts = IkOptions {
            position_tolerance,
            orientation_tolerance,
            max_iterations: count("max_iterations", max_iterations)?,
            restarts: count("restarts", restarts)?,
            seed: count("seed", seed)? as u64,
            tool_axis: vec3(tool_axis, "tool_axis")?.unwrap_or(IkOptions::default().tool_axis),
            all_solutions,
        };
        let t = target_of(task, rows.values(), vec3(axis, "axis")?, opts.tool_axis)?;
        let model = &*self.model;
        let r = py
            .detach(|| ik::solve(model, &t, q0.as_deref(), &opts))
            .or_py()?;
        Ok(IkResult::from_lm(r))
    }

    /// Numeric IK (Levenberg–Marquardt) for many targets at once, in Rust on all cores
    /// with the GIL released: `targets` (N, 3) positions or (N, 4, 4) poses; `axis`
    /// (N, 3) or (3,) for task="axis" with positions. Options as for `ik`.
    #[pyo3(signature = (targets, task = "pose", q0 = None, *,
                        position_tolerance = IkOptions::default().position_tolerance,
                        orientation_tolerance = IkOptions::default().orientation_tolerance,
                        max_iterations = IkOptions::default().max_iterations as i64,
                        restarts = IkOptions::default().restarts as i64,
                        seed = IkOptions::default().seed as i64,
                        tool_axis = None, axis = None))]
    #[allow(clippy::too_many_arguments)]
    fn ik_batch(
        &self,
        py: Python<'_>,
        targets: &Bound<'_, PyAny>,
        task: &str,
        q0: Option<Vec<f64>>,
        position_tolerance: f64,
        orientation_tolerance: f64,
        max_iterations: i64,
        restarts: i64,
        seed: i64,
        tool_axis: Option<Vec<f64>>,
        axis: Option<&Bound<'_, PyAny>>,
    ) -> PyResult<IkBatchResult> {
        let rows = read_targets(targets, true)?;
        let q0 = self.q_near(q0, "q0")?;
        let n = rows.values().len() / rows.per_row;
        let opts = IkOptions {
            position_tolerance,
            orientation_tolerance,
            max_iterations: count("max_iterations", max_iterations)?,
            restarts: count("restarts", restarts)?,
            seed: count("seed", seed)? as u64,
            tool_axis: vec3(tool_axis, "tool_axis")?.unwrap_or(IkOptions::default().tool_axis),
            all_solutions: false,
        };
        let axes: Option<Vec<f64>> = match axis {
            None => None,
            Some(a) => {
                let v = read(a, "axis")?;
                let flat = v.as_slice().to_vec();
                match v.shape().as_slice() {
                    [3] => Some(flat.iter().copied().cycle().take(3 * n).collect()),
                    [m, 3] if *m == n => Some(flat),
                    s => {
                        return Err(ShapeError::new_err(format!(
                            "axis has shape {}: give (3,) or ({n}, 3)",
                            shape_str(s)
                        )))
                    }
                }
            }
        };
        let list: Vec<Target> = rows
            .values()
            .chunks_exact(rows.per_row)
            .enumerate()
            .map(|(k, row)| {
                target_of(
                    task,
                    row,
                    axes.as_ref().map(|a| point(&a[3 * k..])),
                    opts.tool_axis,
                )
            })
            .collect::<PyResult<_>>()?;
        let model = &*self.model;
        let solve = || ik::solve_many(model, &list, q0.as_deref(), &opts);
        let results = if n >= DETACH_ROWS {
            py.detach(solve)
        } else {
            solve()
        }
        .or_py()?;
        Ok(IkBatchResult {
            rows: n,
            dof: model.dof(),
            q: results.iter().flat_map(|r| r.q.iter().copied()).collect(),
            converged: results.iter().map(|r| r.converged).collect(),
            position_error: results.iter().map(|r| r.position_error).collect(),
            orientation_error: results.iter().map(|r| r.orientation_error).collect(),
            iterations: results.iter().map(|r| r.iterations as f64).collect(),
            stop: results.iter().map(|r| r.stop.name()).collect(),
        })
    }

    /// Closed-form IK for nut-arm-shaped chains (base yaw, then pitch–slide–pitch in
    /// a vertical plane), exact and with every branch:
    /// - a 3-vector with `pitch` (rad; the tool axis' elevation in the vertical plane
    ///   through the target, i.e. q1 + q3 of the front branch): both branches, front
    ///   (boom towards the target) and back (yaw + π, mirrored pitch), each flagged;
    /// - a 3-vector alone: the family over the tool pitch, the allowed pitch intervals
    ///   per branch and one pick (with `q_near`: its side and tool pitch if allowed,
    ///   else the nearest allowed pitch; without: the middle of the widest interval);
    /// - a 4×4 pose: the unique solution, or the nearest reachable orientation and
    ///   `orientation_error`, how far off it is.
    ///
    /// On the base axis the yaw is free: it comes from `q_near` (or 0) and `yaw_free`
    /// says so. Unreachable targets get a `reason` with numbers.
    #[pyo3(signature = (target, pitch = None, q_near = None))]
    fn ik_closed_form(
        &self,
        py: Python<'_>,
        target: &Bound<'_, PyAny>,
        pitch: Option<f64>,
        q_near: Option<Vec<f64>>,
    ) -> PyResult<ClosedFormIk> {
        let g = self.geometry()?;
        let rows = read_targets(target, false)?;
        let near = self
            .q_near(q_near, "q_near")?
            .map(|q| [q[0], q[1], q[2], q[3]]);
        let names = self.names();
        let describe = |r: Option<rrpr::Unreachable>| r.map(|r| r.describe(&names));
        debug_assert!(rows.single);
        if rows.per_row == 16 {
            if pitch.is_some() {
                return Err(to_py(Error::InvalidArgument(
                    "pitch is given by the pose's orientation; pass a 3-vector to set it".into(),
                )));
            }
            let PoseSolution {
                solution,
                orientation_error,
                yaw_free,
                reason,
            } = g
                .solve_pose(&Se3::from_matrix_slice(rows.values()), near.as_ref())
                .or_py()?;
            let branches = solution
                .iter()
                .map(|s| to_branch(py, s, &names))
                .collect::<PyResult<_>>()?;
            return Ok(ClosedFormIk {
                task: "pose",
                pick: solution.map(|s| s.q),
                branches,
                pitch_intervals: None,
                yaw_free,
                orientation_error,
                reason: describe(reason),
            });
        }
        let p = point(rows.values());
        if let Some(phi) = pitch {
            let PitchSolutions {
                solutions,
                yaw_free,
                reason,
            } = g.solve_with_pitch(p, phi, near.as_ref()).or_py()?;
            let pick = solutions.iter().find(|s| s.within_limits()).map(|s| s.q);
            let branches = solutions
                .iter()
                .map(|s| to_branch(py, s, &names))
                .collect::<PyResult<_>>()?;
            return Ok(ClosedFormIk {
                task: "pitch",
                pick,
                branches,
                pitch_intervals: None,
                yaw_free,
                orientation_error: 0.0,
                reason: describe(reason),
            });
        }
        let Family {
            branches: families,
            yaw_free,
            pick,
            reason,
        } = g.family(p, near.as_ref()).or_py()?;
        let family = Family {
            branches: families,
            yaw_free,
            pick,
            reason,
        };
        let branches = g
            .branch_representatives(p, &family, near.as_ref())
            .or_py()?
            .iter()
            .map(|s| to_branch(py, s, &names))
            .collect::<PyResult<_>>()?;
        let Family {
            branches: families, ..
        } = family;
        let intervals = families
            .iter()
            .map(|f| {
                (
                    f.branch.name(),
                    f.pitch_intervals.iter().map(|a| (a[0], a[1])).collect(),
                )
            })
            .collect();
        Ok(ClosedFormIk {
            task: "position",
            pick: pick.map(|s| s.q),
            branches,
            pitch_intervals: Some(intervals),
            yaw_free,
            orientation_error: 0.0,
            reason: describe(reason),
        })
    }

    /// Closed-form IK for many targets in Rust on all cores, GIL released: (N, 3)
    /// positions (each the family's default pick, or with `pitch` — one number or (N,)
    /// — the first branch within limits, front before back) or (N, 4, 4) poses.
    #[pyo3(signature = (targets, pitch = None))]
    fn ik_closed_form_batch(
        &self,
        py: Python<'_>,
        targets: &Bound<'_, PyAny>,
        pitch: Option<&Bound<'_, PyAny>>,
    ) -> PyResult<ClosedFormBatch> {
        let g = self.geometry()?;
        let rows = read_targets(targets, true)?;
        let n = rows.values().len() / rows.per_row;
        let mut out = vec![RowSolution::default(); n];
        let values = rows.values();
        let pose = rows.per_row == 16;
        match (pose, pitch) {
            (true, Some(_)) => {
                return Err(to_py(Error::InvalidArgument(
                    "pitch is given by the poses' orientations; pass (N, 3) positions to set it"
                        .into(),
                )))
            }
            (true, None) => py
                .detach(|| rrpr::batch::closed_form_poses(g, values, &mut out))
                .or_py()?,
            (false, None) => py
                .detach(|| rrpr::batch::closed_form_positions(g, values, &mut out))
                .or_py()?,
            (false, Some(pitch)) => {
                let v = read(pitch, "pitch")?;
                let pitches = v.as_slice();
                if pitches.len() != 1 && pitches.len() != n {
                    return Err(ShapeError::new_err(format!(
                        "pitch has shape {}: give one number or one per target ({n},)",
                        shape_str(&v.shape())
                    )));
                }
                py.detach(|| rrpr::batch::closed_form_with_pitch(g, values, pitches, &mut out))
                    .or_py()?
            }
        }
        Ok(ClosedFormBatch { rows: out, pose })
    }
}

/// `method` of `ik`: "lm" is the only method; the seed's gradient descent has its own.
fn check_method(method: &str) -> PyResult<()> {
    match method {
        "lm" => Ok(()),
        "gradient" => Err(to_py(Error::InvalidArgument(
            "method='gradient': the seed's gradient descent is Robot.ik_gradient(target, ...)"
                .into(),
        ))),
        other => Err(to_py(Error::InvalidArgument(format!(
            "method='{other}': give \"lm\" (Levenberg–Marquardt, the only method of ik)"
        )))),
    }
}

/// A count option (`restarts`, `seed`, `max_iterations`) as usize, or an error naming it.
pub(crate) fn count(what: &str, v: i64) -> PyResult<usize> {
    usize::try_from(v).map_err(|_| {
        to_py(Error::InvalidArgument(format!(
            "{what} = {v}: give a whole number ≥ 0"
        )))
    })
}

pub fn register(m: &Bound<'_, PyModule>) -> PyResult<()> {
    m.add_class::<IkResult>()?;
    m.add_class::<IkBatchResult>()?;
    m.add_class::<IkBranch>()?;
    m.add_class::<ClosedFormIk>()?;
    m.add_class::<ClosedFormBatch>()?;
    m.add_function(wrap_pyfunction!(gradient::option_defaults, m)?)?;
    Ok(())
}
