//! Dynamics over batches of rows, spread over cores like the kinematics
//! (`algo::batch`): `q` comes as checked `Rows`, every other per-joint input as a
//! `PerRow`, one row for all configurations or one per configuration.

use super::wrenches::{
    bearing_loads_unchecked, joint_wrenches_unchecked, Inputs, WrenchFrame, BEARING_COLUMNS,
};
use super::{
    aba_unchecked, check_accelerations, coriolis_unchecked, crba_unchecked,
    inverse_dynamics_unchecked, nonlinear_effects_unchecked, ToolWrench,
};
use crate::algo::batch::{prepare, run_rows, Rows};
use crate::algo::out::{try_for_each_row, Out};
use crate::algo::Frame;
use crate::error::{all_finite, check_count, check_finite, Counted, Error, Result};
use crate::lie::Vec3;
use crate::model::Model;

/// A checked input of `width` values per configuration: one row shared by every
/// configuration, or one row each.
#[derive(Clone, Copy, Debug)]
pub struct PerRow<'a> {
    values: &'a [f64],
    width: usize,
    shared: bool,
}

impl<'a> PerRow<'a> {
    /// Checks that `values` holds one row or `count` rows of `width` finite values;
    /// errors name the input `what` and the entry, e.g. "qd[17, 2] = NaN".
    pub fn new(what: &str, values: &'a [f64], width: usize, count: usize) -> Result<PerRow<'a>> {
        let shared = values.len() == width;
        if !shared {
            check_count(
                what,
                values.len(),
                width * count,
                Counted::SharedOrPerRow { width },
            )?;
        }
        let first_bad = (!all_finite(values))
            .then(|| values.iter().position(|v| !v.is_finite()))
            .flatten();
        if let Some(k) = first_bad {
            let name = if shared {
                format!("{what}[{k}]")
            } else {
                format!("{what}[{}, {}]", k / width.max(1), k % width.max(1))
            };
            return Err(Error::NonFinite {
                what: name,
                value: values[k],
            });
        }
        Ok(PerRow {
            values,
            width,
            shared,
        })
    }

    #[inline(always)]
    pub(crate) fn row(&self, r: usize) -> &'a [f64] {
        if self.shared {
            self.values
        } else {
            &self.values[r * self.width..(r + 1) * self.width]
        }
    }
}

/// Checks that a `PerRow` input has one value per joint.
fn check_width(model: &Model, what: &str, input: &PerRow<'_>) -> Result<()> {
    model.check_len(&format!("each row of {what}"), input.width)
}

/// A batch's motion and loads: q̇ and q̈ (one row for every configuration or one
/// each), gravity `g` and, when given, the wrench the tool applies.
#[derive(Clone, Copy, Debug)]
pub struct MotionRows<'a> {
    pub qd: PerRow<'a>,
    pub qdd: PerRow<'a>,
    pub g: Vec3,
    pub wrench: Option<WrenchRows<'a>>,
}

/// A tool wrench given per row (6 values (m, f) per row, or one for every row),
/// expressed in `frame` as for the Jacobian of that name.
#[derive(Clone, Copy, Debug)]
pub struct WrenchRows<'a> {
    pub rows: PerRow<'a>,
    pub frame: Frame,
}

impl MotionRows<'_> {
    /// Checks the widths (one value per joint, 6 per wrench) and `g`.
    fn check(&self, model: &Model) -> Result<()> {
        check_width(model, "qd", &self.qd)?;
        check_width(model, "qdd", &self.qdd)?;
        check_finite("g", &self.g)?;
        match &self.wrench {
            Some(w) => check_wrench(&w.rows),
            None => Ok(()),
        }
    }

    /// Row `r`'s motion and loads at the configuration `q`.
    #[inline(always)]
    fn at<'q>(&'q self, q: &'q [f64], r: usize) -> Inputs<'q> {
        Inputs {
            q,
            qd: self.qd.row(r),
            qdd: self.qdd.row(r),
            g: self.g,
            tool: self.wrench.map(|w| ToolWrench {
                wrench: std::array::from_fn(|k| w.rows.row(r)[k]),
                frame: w.frame,
            }),
        }
    }
}

/// Inverse dynamics per row, dof values per row, the tool's wrench applied when given.
pub fn inverse_dynamics_batch<'o>(
    model: &Model,
    rows: &Rows<'_>,
    motion: &MotionRows<'_>,
    out: impl Into<Out<'o>>,
) -> Result<()> {
    motion.check(model)?;
    run_rows(model, rows, out, model.dof(), |r, q, o| {
        let x = motion.at(q, r);
        inverse_dynamics_unchecked(model, q, x.qd, x.qdd, x.g, x.tool.as_ref(), o)
    })
}

/// Checks that a wrench input has 6 values (m, f) per row.
pub(crate) fn check_wrench(w: &PerRow<'_>) -> Result<()> {
    let wrench = Counted::Has {
        whole: "a wrench",
        parts: "values (m, f)",
    };
    check_count("each wrench", w.width, 6, wrench)
}

/// Joint reaction wrenches per row (`wrenches::joint_wrenches`), 6 × dof values per
/// row in `frame`.
pub fn joint_wrenches_batch<'o>(
    model: &Model,
    rows: &Rows<'_>,
    motion: &MotionRows<'_>,
    frame: WrenchFrame,
    out: impl Into<Out<'o>>,
) -> Result<()> {
    motion.check(model)?;
    run_rows(model, rows, out, 6 * model.dof(), |r, q, o| {
        joint_wrenches_unchecked(model, &motion.at(q, r), frame, o)
    })
}

/// Bearing loads per row (`wrenches::bearing_loads`), 4 × dof values per row.
pub fn bearing_loads_batch<'o>(
    model: &Model,
    rows: &Rows<'_>,
    motion: &MotionRows<'_>,
    out: impl Into<Out<'o>>,
) -> Result<()> {
    motion.check(model)?;
    let width = BEARING_COLUMNS * model.dof();
    run_rows(model, rows, out, width, |r, q, o| {
        bearing_loads_unchecked(model, &motion.at(q, r), o)
    })
}

/// Mass matrices, dof² values (row-major) per row.
pub fn mass_matrix_batch<'o>(
    model: &Model,
    rows: &Rows<'_>,
    out: impl Into<Out<'o>>,
) -> Result<()> {
    let n = model.dof();
    run_rows(model, rows, out, n * n, |_, q, o| {
        crba_unchecked(model, q, o)
    })
}

/// C(q, q̇) q̇ + g(q), dof values per row.
pub fn nonlinear_effects_batch<'o>(
    model: &Model,
    rows: &Rows<'_>,
    qd: &PerRow<'_>,
    g: Vec3,
    out: impl Into<Out<'o>>,
) -> Result<()> {
    let n = model.dof();
    check_width(model, "qd", qd)?;
    check_finite("g", &g)?;
    run_rows(model, rows, out, n, |r, q, o| {
        nonlinear_effects_unchecked(model, q, qd.row(r), g, o)
    })
}

/// Coriolis matrices C(q, q̇), dof² values (row-major) per row.
pub fn coriolis_matrix_batch<'o>(
    model: &Model,
    rows: &Rows<'_>,
    qd: &PerRow<'_>,
    out: impl Into<Out<'o>>,
) -> Result<()> {
    let n = model.dof();
    check_width(model, "qd", qd)?;
    run_rows(model, rows, out, n * n, |r, q, o| {
        coriolis_unchecked(model, q, qd.row(r), o)
    })
}

/// Forward dynamics q̈, dof values per row; fails naming the first row where the
/// mass matrix is singular.
pub fn forward_dynamics_batch<'o>(
    model: &Model,
    rows: &Rows<'_>,
    qd: &PerRow<'_>,
    tau: &PerRow<'_>,
    g: Vec3,
    out: impl Into<Out<'o>>,
) -> Result<()> {
    let n = model.dof();
    let out = out.into();
    prepare(model, rows, &out, n)?;
    let out = out.into_slots();
    check_width(model, "qd", qd)?;
    check_width(model, "tau", tau)?;
    check_finite("g", &g)?;
    if n == 0 {
        return Ok(()); // no joints: nothing to accelerate
    }
    // Row by row, so that the first singular row (in row order) is the one named.
    try_for_each_row(rows.as_slice(), n, out, n, 0.0, |r, q, o| {
        aba_unchecked(model, q, qd.row(r), tau.row(r), g, o);
        check_accelerations(model, o, Some(r))
    })
}
