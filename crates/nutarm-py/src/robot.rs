//! The `Robot` class: one immutable chain, its collision geometry, and the methods on them.
//! Every method takes `q` of shape (..., dof) and broadcasts over the leading axes;
//! batches run in Rust with the GIL released, spread over cores.

use std::ffi::CString;
use std::mem::MaybeUninit;
use std::sync::{Arc, OnceLock};

use numpy::PyArrayDyn;
use pyo3::prelude::*;

use nutarm_core::algo::batch::{self, Rows};
use nutarm_core::algo::ik::rrpr::RrprGeometry;
use nutarm_core::algo::{self, Frame};
use nutarm_core::geometry::RobotGeometry;
use nutarm_core::{Error, Model};

use crate::convert::{leading_shape, new_batch_array, read, shape_str, Values};
use crate::errors::{to_py, JointLimitWarning, OrPy};

/// Batches at least this long release the GIL; shorter ones are not worth the switch.
const DETACH_ROWS: usize = 256;

/// A serial chain of revolute, prismatic and helical joints.
///
/// Build one with `nutarm.nut_arm()`, `Robot.from_poe`, `Robot.from_dh` or
/// `Robot.from_urdf`. Twists are (ω, v) and wrenches (m, f), as in Lynch & Park.
#[pyclass(frozen, module = "nutarm", name = "Robot")]
#[derive(Debug)]
pub struct Robot {
    pub model: Arc<Model>,
    /// The collision shapes on the links, where the robot has them (see collision.rs).
    pub geometry: Option<Arc<RobotGeometry>>,
    /// The closed form's geometry (or why the chain has none), derived once on first use.
    pub rrpr: OnceLock<Result<RrprGeometry, Error>>,
    /// Where the chain came from, for `repr`: "nut_arm(...)", "from_urdf('ur5.urdf')", …
    pub source: String,
}

/// What to do with q outside the joint limits (warn by default).
#[derive(Clone, Copy, Debug, PartialEq, Eq, Default)]
pub enum LimitPolicy {
    Raise,
    #[default]
    Warn,
    Ignore,
}

impl LimitPolicy {
    /// The policy's name, as `parse` reads it.
    pub fn name(self) -> &'static str {
        match self {
            LimitPolicy::Raise => "raise",
            LimitPolicy::Warn => "warn",
            LimitPolicy::Ignore => "ignore",
        }
    }

    pub fn parse(s: &str) -> PyResult<Self> {
        match s {
            "raise" => Ok(LimitPolicy::Raise),
            "warn" => Ok(LimitPolicy::Warn),
            "ignore" => Ok(LimitPolicy::Ignore),
            other => Err(to_py(Error::UnknownChoice {
                name: "limits".into(),
                value: other.into(),
                choices: "\"raise\", \"warn\" or \"ignore\"",
            })),
        }
    }
}

/// Joint configurations read from Python with their shape checked; their values are
/// checked (finite, within limits) once, by `Robot::run_batch`, in the core's `Rows`.
#[derive(Debug)]
pub struct Configs<'py> {
    pub values: Values<'py>,
    /// The shape before the joint axis: () for one configuration.
    pub lead: Vec<usize>,
    pub policy: LimitPolicy,
}

impl Configs<'_> {
    /// The output shape: the leading shape followed by `tail`.
    pub fn out_shape(&self, tail: &[usize]) -> Vec<usize> {
        self.lead.iter().chain(tail).copied().collect()
    }
}

impl Robot {
    pub fn wrap(model: Model) -> Robot {
        Robot {
            model: Arc::new(model),
            geometry: None,
            rrpr: OnceLock::new(),
            source: "a chain".into(),
        }
    }

    /// The same links with `model` as their chain (new masses, limits or tool): the
    /// collision geometry stays, the source says how the robot was derived.
    pub fn derived(&self, model: Model, how: &str) -> Robot {
        Robot {
            model: Arc::new(model),
            geometry: self.geometry.clone(),
            rrpr: OnceLock::new(),
            source: format!("{}.{how}", self.source),
        }
    }

    /// The same robot, its source named (for `repr`).
    pub fn named_source(self, source: impl Into<String>) -> Robot {
        Robot {
            source: source.into(),
            ..self
        }
    }

    /// Reads q of shape (..., dof) and the limit policy.
    pub fn configs<'py>(&self, q: &Bound<'py, PyAny>, limits: &str) -> PyResult<Configs<'py>> {
        self.configs_with(q, LimitPolicy::parse(limits)?)
    }

    /// Reads q of shape (..., dof), to be checked under `policy`.
    pub fn configs_with<'py>(
        &self,
        q: &Bound<'py, PyAny>,
        policy: LimitPolicy,
    ) -> PyResult<Configs<'py>> {
        let values = read(q, "q")?;
        let n = self.model.dof();
        let lead = match &values {
            // One configuration, the common call: no shape list and no message to build.
            Values::Flat(v) if v.len() == n => Vec::new(),
            _ => leading_shape(&values.shape(), n, "q", &format!("the arm has {n} joints"))?,
        };
        Ok(Configs {
            values,
            lead,
            policy,
        })
    }

    /// Checks the configurations in one pass (finite; limits per the policy), then runs
    /// a row-wise batch function into a new array of shape (..., *tail), with the GIL
    /// released for long batches.
    pub fn run_batch<'py>(
        &self,
        py: Python<'py>,
        c: &Configs<'py>,
        tail: &[usize],
        f: impl Fn(&Model, &Rows<'_>, &mut [MaybeUninit<f64>]) -> Result<(), Error> + Send + Sync,
    ) -> PyResult<Bound<'py, PyArrayDyn<f64>>> {
        let model = &*self.model;
        let rows = Rows::with_shape(model, c.values.as_slice(), &c.lead).or_py()?;
        self.apply_limit_policy(py, c, &rows)?;
        new_batch_array(py, &c.out_shape(tail), |out| {
            if rows.len() >= DETACH_ROWS {
                py.detach(|| f(model, &rows, out)).or_py()
            } else {
                f(model, &rows, out).or_py()
            }
        })
    }

    /// Raises or warns about the configurations outside the joint limits, naming the
    /// first and counting them all.
    fn apply_limit_policy(&self, py: Python<'_>, c: &Configs<'_>, rows: &Rows<'_>) -> PyResult<()> {
        if c.policy == LimitPolicy::Ignore {
            return Ok(());
        }
        let Some(violation) = rows.limit_report(&self.model) else {
            return Ok(());
        };
        match c.policy {
            LimitPolicy::Raise => Err(to_py(violation)),
            _ => {
                let msg = format!("{violation}; pass limits='raise' to make this an error or limits='ignore' to silence it");
                let category = py.get_type::<JointLimitWarning>();
                let cmsg = CString::new(msg).unwrap_or_default();
                PyErr::warn(py, category.as_any(), &cmsg, 2)
            }
        }
    }
}

/// Gravity from the `g` argument: None is 9.81 m/s² along −z, a number a magnitude
/// along −z, else a finite 3-vector.
pub(crate) fn gravity_vector(g: Option<&Bound<'_, PyAny>>) -> PyResult<[f64; 3]> {
    let g = match g {
        None => return Ok([0.0, 0.0, -9.81]),
        Some(g) => g,
    };
    let v = match g.extract::<f64>() {
        Ok(m) => [0.0, 0.0, -m],
        Err(_) => {
            let v = read(g, "g")?;
            match v.as_slice() {
                [x, y, z] if v.shape().len() == 1 => [*x, *y, *z],
                _ => {
                    return Err(crate::errors::to_py(nutarm_core::Error::ArrayShape {
                        what: "g".into(),
                        got: v.shape(),
                        needs: ": give a number (m/s² along −z) or a 3-vector".into(),
                    }))
                }
            }
        }
    };
    match v.iter().position(|x| !x.is_finite()) {
        None => Ok(v),
        Some(i) => Err(to_py(Error::NonFinite {
            what: format!("g[{i}]"),
            value: v[i],
        })),
    }
}

/// What the viewer's drag follower asks the core instead of deciding itself.
#[pymethods]
impl Robot {
    /// Whether `ik_closed_form` takes this chain (the nut arm's family: base yaw, then
    /// pitch–slide–pitch in a vertical plane), decided once by the core.
    #[getter]
    fn has_closed_form(&self) -> bool {
        self.geometry().is_ok()
    }

    /// How far apart two postures are: the largest joint-wise |Δq| (rad or m), revolute
    /// joints compared modulo a turn (the task check's measure of "the same posture").
    fn posture_gap(&self, a: Vec<f64>, b: Vec<f64>) -> PyResult<f64> {
        self.model.check_values("a", &a).or_py()?;
        self.model.check_values("b", &b).or_py()?;
        Ok(nutarm_core::task::posture_gap(&self.model, &a, &b))
    }
}

#[pymethods]
impl Robot {
    /// Tool pose base_T_tool, shape (..., 4, 4), for q of shape (..., dof).
    ///
    /// `limits` says what q outside the joint limits does: "warn" (the default: the
    /// kinematics is defined there and sweeps visit it, but it is usually a slip),
    /// "raise" (JointLimitError) or "ignore".
    /// `link` names another frame than the tool's (see `link_names`).
    #[pyo3(signature = (q, *, link = None, limits = "warn"))]
    fn fk<'py>(
        &self,
        q: &Bound<'py, PyAny>,
        link: Option<&str>,
        limits: &str,
    ) -> PyResult<Bound<'py, PyArrayDyn<f64>>> {
        let c = self.configs(q, limits)?;
        match link {
            None => self.run_batch(q.py(), &c, &[4, 4], |m, r, o| batch::fk_batch(m, r, o)),
            Some(name) => self.run_batch(q.py(), &c, &[4, 4], move |m, r, o| {
                algo::links::link_pose_batch(m, r, name, o)
            }),
        }
    }

    /// Every link frame and then the tool: shape (..., dof + 1, 4, 4).
    #[pyo3(signature = (q, *, limits = "warn"))]
    fn fk_frames<'py>(
        &self,
        q: &Bound<'py, PyAny>,
        limits: &str,
    ) -> PyResult<Bound<'py, PyArrayDyn<f64>>> {
        let c = self.configs(q, limits)?;
        self.run_batch(q.py(), &c, &[self.model.dof() + 1, 4, 4], |m, r, o| {
            batch::fk_frames_batch(m, r, o)
        })
    }

    /// Geometric Jacobian, shape (..., 6, dof), rows (ω, v), in a named frame:
    /// "space" (spatial twist, base frame), "body" (tool frame) or "world" (ω and the
    /// tool origin's velocity in base axes, Pinocchio's LOCAL_WORLD_ALIGNED).
    /// With `link`, the Jacobian of that link's frame ("body": the link frame; "world":
    /// its origin), zero in the columns of the joints outboard of it.
    #[pyo3(signature = (q, frame = "space", *, link = None, limits = "warn"))]
    fn jacobian<'py>(
        &self,
        q: &Bound<'py, PyAny>,
        frame: &str,
        link: Option<&str>,
        limits: &str,
    ) -> PyResult<Bound<'py, PyArrayDyn<f64>>> {
        let frame: Frame = frame.parse().or_py()?;
        let c = self.configs(q, limits)?;
        let tail = [6, self.model.dof()];
        match link {
            None => self.run_batch(q.py(), &c, &tail, move |m, q, o| {
                batch::jacobian_batch(m, q, frame, o)
            }),
            Some(name) => self.run_batch(q.py(), &c, &tail, move |m, q, o| {
                algo::links::link_jacobian_batch(m, q, name, frame, o)
            }),
        }
    }

    /// τ = Jᵀ F, shape (..., dof): the joint efforts (N·m, N for prismatic joints) with
    /// which the tool applies the wrench F = (m, f) to its environment. F is expressed
    /// in `frame` like the Jacobian: "world" by default (a force at the tool point in base
    /// axes, what "press 10 N down at the tool" means), or "space" or "body"; give one
    /// wrench (6,) or one per configuration (..., 6).
    #[pyo3(signature = (q, wrench, frame = "world", *, limits = "warn"))]
    fn joint_torques<'py>(
        &self,
        q: &Bound<'py, PyAny>,
        wrench: &Bound<'py, PyAny>,
        frame: &str,
        limits: &str,
    ) -> PyResult<Bound<'py, PyArrayDyn<f64>>> {
        let frame: Frame = frame.parse().or_py()?;
        let c = self.configs(q, limits)?;
        let w = read(wrench, "wrench")?;
        let wlead = leading_shape(&w.shape(), 6, "wrench", "a wrench has 6 values (m, f)")?;
        if !wlead.is_empty() && wlead != c.lead {
            return Err(crate::errors::to_py(nutarm_core::Error::ArrayShape {
                what: "wrench".into(),
                got: w.shape(),
                needs: format!(
                    " but q has shape {}: give one wrench (6,) or one per configuration",
                    shape_str(&c.out_shape(&[self.model.dof()]))
                ),
            }));
        }
        let ws = w.as_slice();
        self.run_batch(q.py(), &c, &[self.model.dof()], move |m, q, o| {
            batch::joint_torques_batch(m, q, ws, frame, o)
        })
    }

    /// The joint efforts, shape (..., dof), that hold the point masses still against
    /// gravity: g is a magnitude along −z (default 9.81 m/s²) or a 3-vector.
    #[pyo3(signature = (q, g = None, *, limits = "warn"))]
    fn gravity_torques<'py>(
        &self,
        q: &Bound<'py, PyAny>,
        g: Option<&Bound<'py, PyAny>>,
        limits: &str,
    ) -> PyResult<Bound<'py, PyArrayDyn<f64>>> {
        let g = gravity_vector(g)?;
        let c = self.configs(q, limits)?;
        self.run_batch(q.py(), &c, &[self.model.dof()], move |m, q, o| {
            batch::gravity_torques_batch(m, q, g, o)
        })
    }

    /// The potential energy V = −Σ m g·p of the point masses (J), shape (...).
    #[pyo3(signature = (q, g = None, *, limits = "warn"))]
    fn potential_energy<'py>(
        &self,
        q: &Bound<'py, PyAny>,
        g: Option<&Bound<'py, PyAny>>,
        limits: &str,
    ) -> PyResult<Bound<'py, PyArrayDyn<f64>>> {
        let g = gravity_vector(g)?;
        let c = self.configs(q, limits)?;
        self.run_batch(q.py(), &c, &[], move |m, rows, o| {
            batch::potential_energy_batch(m, rows, g, o)
        })
    }
}
