//! Targets read from Python: (3,) points or (4, 4) poses, one or (N, ...), checked
//! once, and the numeric task built from a row.

use pyo3::prelude::*;

use nutarm_core::algo::ik::Target;
use nutarm_core::error::{check_bottom_row, Counted};
use nutarm_core::lie::Se3;
use nutarm_core::Error;

use crate::convert::{check_finite, read, Values};
use crate::errors::{to_py, OrPy};

/// Target rows read from Python: (3,) points or (4, 4) poses, one or (N, ...). A
/// float64 C-contiguous array is borrowed, not copied (a 200k-pose batch is 25.6 MB).
pub(super) struct TargetRows<'py> {
    /// 3 or 16 values per row.
    pub(super) per_row: usize,
    pub(super) data: Values<'py>,
    pub(super) single: bool,
}

impl TargetRows<'_> {
    pub(super) fn values(&self) -> &[f64] {
        self.data.as_slice()
    }
}

pub(super) fn read_targets<'py>(obj: &Bound<'py, PyAny>, batch: bool) -> PyResult<TargetRows<'py>> {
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
            return Err(to_py(Error::ArrayShape {
                what: "target".into(),
                got: shape,
                needs: format!(": give {want}"),
            }));
        }
    };
    let values = v.as_slice();
    let lead = if single { vec![] } else { vec![shape[0]] };
    check_finite(values, per_row, &lead, "target")?;
    if per_row == 16 {
        for (k, m) in values.chunks_exact(16).enumerate() {
            let what = if single {
                "target".into()
            } else {
                format!("target[{k}]")
            };
            check_bottom_row(&what, m).or_py()?;
        }
    }
    Ok(TargetRows {
        per_row,
        data: v,
        single,
    })
}

pub(super) fn point(row: &[f64]) -> [f64; 3] {
    [row[0], row[1], row[2]]
}

/// One row as a numeric target for `task`; `axis` is the axis task's direction(s).
pub(super) fn target_of(
    task: &str,
    row: &[f64],
    axis: Option<[f64; 3]>,
    tool_axis: [f64; 3],
) -> PyResult<Target> {
    let pose = (row.len() == 16).then(|| Se3::from_matrix_slice(row));
    match (task, pose) {
        ("pose", Some(t)) => Ok(Target::Pose(t)),
        ("pose", None) => Err(to_py(Error::ArrayShape {
            what: "target".into(),
            got: vec![row.len()],
            needs: ": task='pose' needs a 4×4 target pose".into(),
        })),
        ("position", Some(t)) => Ok(Target::Position(t.trans)),
        ("position", None) => Ok(Target::Position(point(row))),
        ("axis", p) => {
            let (pt, from_pose) = match p {
                Some(t) => (t.trans, Some(t.act_vector(tool_axis))),
                None => (point(row), None),
            };
            let axis = axis.or(from_pose).ok_or_else(|| {
                to_py(Error::Conflict {
                    given: "task='axis'",
                    with: "a 3-vector target and no axis",
                    instead: "it needs the approach direction: pass axis=(ax, ay, az) or a 4×4 target pose",
                })
            })?;
            Ok(Target::Axis { point: pt, axis })
        }
        (other, _) => Err(to_py(Error::UnknownChoice {
            name: "task".into(),
            value: other.into(),
            choices: "\"pose\", \"position\" or \"axis\" (position + tool axis)",
        })),
    }
}

pub(crate) fn vec3(v: Option<Vec<f64>>, what: &str) -> PyResult<Option<[f64; 3]>> {
    match v {
        None => Ok(None),
        Some(v) if v.len() == 3 => Ok(Some([v[0], v[1], v[2]])),
        Some(v) => Err(to_py(Error::Shape {
            what: what.into(),
            got: v.len(),
            expected: 3,
            counted: Counted::Has {
                whole: "a 3-vector",
                parts: "values",
            },
        })),
    }
}
