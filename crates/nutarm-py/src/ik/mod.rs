//! Inverse kinematics on `Robot`: `ik` and `ik_batch` (Levenberg–Marquardt, any
//! chain); for nut-arm-shaped chains `ik_closed_form` and `ik_closed_form_batch`
//! (`closed_form.rs`). The seed's gradient descent is `ik_gradient`
//! (`gradient.rs`). Options and their defaults are the core's `IkOptions` (as Python's
//! `nutarm.IkOptions`, `options=`), built with the keywords by `crate::options`.

use pyo3::prelude::*;
use pyo3::types::PyDict;

use nutarm_core::algo::ik::rrpr::RrprGeometry;
use nutarm_core::algo::ik::{self, Target};
use nutarm_core::Error;

use crate::convert::read;
use crate::errors::{to_py, OrPy};
use crate::options::{self as opts, Keywords};
use crate::robot::Robot;
pub(crate) use targets::vec3;
use targets::{point, read_targets, target_of};

mod closed_form;
mod gradient;
mod results;
mod targets;

pub use results::{ClosedFormBatch, ClosedFormIk, IkBatchResult, IkBranch, IkResult};

/// Batches at least this long release the GIL.
const DETACH_ROWS: usize = 64;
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
            self.model.check_values(what, q).or_py()?;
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
    /// orientation_tolerance (rad). `options=` (a `nutarm.IkOptions`) starts from those
    /// options instead of the defaults; keywords given beside it replace its fields.
    /// `method` is "lm", the only one; the seed's gradient descent is `ik_gradient`.
    #[pyo3(signature = (target, task = "pose", q0 = None, method = "lm", **options))]
    fn ik(
        &self,
        py: Python<'_>,
        target: &Bound<'_, PyAny>,
        task: &str,
        q0: Option<Vec<f64>>,
        method: &str,
        options: Option<&Bound<'_, PyDict>>,
    ) -> PyResult<IkResult> {
        check_method(method)?;
        let kw = Keywords::new("ik", options, &[opts::IK, opts::IK_ALL, opts::IK_AXIS])?;
        let (rows, q0) = (read_targets(target, false)?, self.q_near(q0, "q0")?);
        let (o, axis) = (opts::ik(self, &kw)?, vec3(kw.or("axis", None)?, "axis")?);
        let t = target_of(task, rows.values(), axis, o.tool_axis)?;
        let r = py.detach(|| ik::solve(&self.model, &t, q0.as_deref(), &o));
        Ok(IkResult::from_lm(r.or_py()?))
    }

    /// Numeric IK (Levenberg–Marquardt) for many targets at once, in Rust on all cores
    /// with the GIL released: `targets` (N, 3) positions or (N, 4, 4) poses; `axis`
    /// (N, 3) or (3,) for task="axis" with positions. Options as for `ik` but
    /// `all_solutions` (one solution per target).
    #[pyo3(signature = (targets, task = "pose", q0 = None, **options))]
    fn ik_batch(
        &self,
        py: Python<'_>,
        targets: &Bound<'_, PyAny>,
        task: &str,
        q0: Option<Vec<f64>>,
        options: Option<&Bound<'_, PyDict>>,
    ) -> PyResult<IkBatchResult> {
        let kw = Keywords::new("ik_batch", options, &[opts::IK, opts::IK_AXIS])?;
        let (rows, q0, o) = (
            read_targets(targets, true)?,
            self.q_near(q0, "q0")?,
            opts::ik_batch(self, &kw)?,
        );
        let list = batch_targets(task, &rows, kw.value("axis")?.as_ref(), o.tool_axis)?;
        let solve = || ik::solve_many(&self.model, &list, q0.as_deref(), &o);
        let results = if list.len() >= DETACH_ROWS {
            py.detach(solve)
        } else {
            solve()
        };
        Ok(IkBatchResult::from_lm(&results.or_py()?, self.model.dof()))
    }
}

/// One target per row of `rows` for `task`, each row's `axis` ((3,) for all or (N, 3)).
fn batch_targets(
    task: &str,
    rows: &targets::TargetRows<'_>,
    axis: Option<&Bound<'_, PyAny>>,
    tool_axis: [f64; 3],
) -> PyResult<Vec<Target>> {
    let n = rows.values().len() / rows.per_row;
    let axes: Option<Vec<f64>> = match axis {
        None => None,
        Some(a) => {
            let v = read(a, "axis")?;
            let flat = v.as_slice().to_vec();
            match v.shape().as_slice() {
                [3] => Some(flat.iter().copied().cycle().take(3 * n).collect()),
                [m, 3] if *m == n => Some(flat),
                s => {
                    return Err(to_py(Error::ArrayShape {
                        what: "axis".into(),
                        got: s.to_vec(),
                        needs: format!(": give (3,) or ({n}, 3)"),
                    }))
                }
            }
        }
    };
    rows.values()
        .chunks_exact(rows.per_row)
        .enumerate()
        .map(|(k, row)| {
            target_of(
                task,
                row,
                axes.as_ref().map(|a| point(&a[3 * k..])),
                tool_axis,
            )
        })
        .collect()
}

/// `method` of `ik`: "lm" is the only method; the seed's gradient descent has its own.
fn check_method(method: &str) -> PyResult<()> {
    match method {
        "lm" => Ok(()),
        "gradient" => Err(to_py(Error::UnknownChoice {
            name: "method".into(),
            value: method.into(),
            choices: "\"lm\": the seed's gradient descent is Robot.ik_gradient(target, ...)",
        })),
        other => Err(to_py(Error::UnknownChoice {
            name: "method".into(),
            value: other.into(),
            choices: "\"lm\" (Levenberg–Marquardt, the only method of ik)",
        })),
    }
}

/// A count option (`restarts`, `seed`, `max_iterations`) as usize, or an error naming it.
pub(crate) fn count(what: &str, v: i64) -> PyResult<usize> {
    usize::try_from(v).map_err(|_| {
        to_py(Error::InvalidValue {
            name: what.into(),
            value: v as f64,
            expected: "a whole number ≥ 0".into(),
        })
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
