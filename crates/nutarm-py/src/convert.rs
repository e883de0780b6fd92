//! Arrays in and out. Inputs may be NumPy arrays of any dtype and layout, lists or
//! tuples; float64 C-contiguous arrays are read in place, anything else is converted
//! once by NumPy. Shapes are checked here so that messages can name them.

use std::mem::MaybeUninit;

use numpy::{PyArrayDyn, PyArrayMethods, PyReadonlyArrayDyn, PyUntypedArrayMethods};
use pyo3::prelude::*;
use pyo3::types::{IntoPyDict, PyList, PyTuple};

use nutarm_core::error::check_bottom_row;
use nutarm_core::error::entry_name;
use nutarm_core::lie::Se3;
use nutarm_core::Error;

use crate::errors::{to_py, OrPy};

/// Values read from Python, with their shape.
#[derive(Debug)]
pub enum Values<'py> {
    Array(PyReadonlyArrayDyn<'py, f64>),
    Flat(Vec<f64>),
}

impl Values<'_> {
    pub fn as_slice(&self) -> &[f64] {
        match self {
            // Only C-contiguous arrays are kept as `Array`, so this cannot fail.
            Values::Array(a) => a.as_slice().unwrap_or(&[]),
            Values::Flat(v) => v,
        }
    }

    pub fn shape(&self) -> Vec<usize> {
        match self {
            Values::Array(a) => a.shape().to_vec(),
            Values::Flat(v) => vec![v.len()],
        }
    }
}

/// One-dimensional float64 arrays up to this many values (one configuration, one
/// wrench) are copied: a copy of a few numbers costs less than registering a borrow
/// with rust-numpy's borrow checker and releasing it again.
const COPY_VALUES: usize = 64;

/// Reads `obj` as real numbers. A flat list or tuple of numbers is read directly;
/// anything else goes through `numpy.asarray(obj, dtype=float64, order="C")` (which,
/// unlike `ascontiguousarray`, keeps a scalar 0-dimensional so that its shape can be named).
pub fn read<'py>(obj: &Bound<'py, PyAny>, what: &str) -> PyResult<Values<'py>> {
    if obj.is_none() {
        // NumPy reads None as a 0-dimensional NaN: say what was given instead.
        return Err(to_py(Error::WrongType {
            what: what.into(),
            expected: REAL_ARRAY,
            got: "None".into(),
        }));
    }
    if let Ok(a) = obj.cast::<PyArrayDyn<f64>>() {
        if a.is_c_contiguous() {
            if a.ndim() == 1 && a.len() <= COPY_VALUES {
                // `to_vec` copies under the GIL, which no borrow can outlast here.
                let v = a
                    .to_vec()
                    .map_err(|e| type_error(obj, what, &e.to_string()))?;
                return Ok(Values::Flat(v));
            }
            return Ok(Values::Array(a.try_readonly()?));
        }
    } else if obj.is_instance_of::<PyList>() || obj.is_instance_of::<PyTuple>() {
        if let Ok(v) = obj.extract::<Vec<f64>>() {
            return Ok(Values::Flat(v));
        }
    }
    let py = obj.py();
    let np = py.import("numpy")?;
    let kwargs = [
        ("dtype", np.getattr("float64")?),
        ("order", "C".into_pyobject(py)?.into_any()),
    ]
    .into_py_dict(py)?;
    let converted = np
        .call_method("asarray", (obj,), Some(&kwargs))
        .map_err(|e| type_error(obj, what, &e.to_string()))?;
    let a = converted
        .cast_into::<PyArrayDyn<f64>>()
        .map_err(|_| type_error(obj, what, "not an array"))?;
    Ok(Values::Array(a.try_readonly()?))
}

fn type_error(obj: &Bound<'_, PyAny>, what: &str, why: &str) -> PyErr {
    let ty = obj
        .get_type()
        .name()
        .map(|n| n.to_string())
        .unwrap_or_else(|_| "?".into());
    to_py(Error::WrongType {
        what: what.into(),
        expected: REAL_ARRAY,
        got: format!("a {ty} that NumPy cannot read as one ({why})"),
    })
}

/// What `read` takes, for its `WrongType` errors.
const REAL_ARRAY: &str = "an array of real numbers";

/// "(10, 3)" for a shape.
pub fn shape_str(shape: &[usize]) -> String {
    nutarm_core::error::shape_text(shape)
}

/// Checks that the last axis has `n` entries and returns the leading shape; `expected`
/// ends the message ("the arm has 4 joints", "a wrench has 6 values (m, f)"). The
/// error carries `what`, `got` (the last axis; 1 for a single number) and `expected`
/// (`n`) like the core's shape errors.
pub fn leading_shape(
    shape: &[usize],
    n: usize,
    what: &str,
    expected: &str,
) -> PyResult<Vec<usize>> {
    match shape {
        [lead @ .., got] if *got == n => Ok(lead.to_vec()),
        _ => Err(to_py(Error::LastAxis {
            what: what.into(),
            shape: shape.to_vec(),
            expected: n,
            needs: expected.into(),
        })),
    }
}

/// Fails naming the first non-finite entry of a batch of rows of `n` values.
pub fn check_finite(values: &[f64], n: usize, lead: &[usize], what: &str) -> PyResult<()> {
    match values.iter().position(|v| !v.is_finite()) {
        None => Ok(()),
        Some(k) => Err(to_py(Error::NonFinite {
            what: entry_name(what, lead, k / n.max(1), k % n.max(1)),
            value: values[k],
        })),
    }
}

/// A new float64 array of `shape`, zeroed, filled by `fill`: for small arrays (a pose,
/// limits, a result's rows), where zeroing costs nothing.
pub fn new_array<'py>(
    py: Python<'py>,
    shape: &[usize],
    fill: impl FnOnce(&mut [f64]) -> PyResult<()>,
) -> PyResult<Bound<'py, PyArrayDyn<f64>>> {
    let arr = PyArrayDyn::<f64>::zeros(py, shape, false);
    {
        // A new array is C-contiguous and nothing else holds it: neither the borrow
        // nor the slice can fail.
        let mut view = arr.try_readwrite()?;
        let out = view.as_slice_mut()?;
        fill(out)?;
    }
    Ok(arr)
}

/// A new float64 array of `shape` for a batch to write: its memory is handed to `fill`
/// as slots not yet initialised (a `&mut [f64]` over them would be undefined
/// behaviour; zeroing a 12.8 MB FK batch first would cost a memset), and `fill` must
/// write every one (the core's batch functions do, `algo::out`). Python sees the array
/// only after `fill` succeeded; if it fails, the array is dropped unread.
pub fn new_batch_array<'py>(
    py: Python<'py>,
    shape: &[usize],
    fill: impl FnOnce(&mut [MaybeUninit<f64>]) -> PyResult<()>,
) -> PyResult<Bound<'py, PyArrayDyn<f64>>> {
    // SAFETY: `new` allocates a C-contiguous array that NumPy has not initialised.
    #[allow(unsafe_code)]
    let arr = unsafe { PyArrayDyn::<f64>::new(py, shape, false) };
    let len = shape.iter().product::<usize>();
    // SAFETY: the array was made on the line above, so no other reference to its
    // memory exists, Python's or Rust's, while `out` lives; it holds `len` contiguous
    // f64 slots, and MaybeUninit<f64> makes no claim that they are initialised.
    #[allow(unsafe_code)]
    let out = unsafe { std::slice::from_raw_parts_mut(arr.data().cast::<MaybeUninit<f64>>(), len) };
    fill(out)?;
    Ok(arr)
}

/// Reads a 4×4 homogeneous transform; the bottom row must be (0, 0, 0, 1).
pub(crate) fn read_pose(obj: &Bound<'_, PyAny>, what: &str) -> PyResult<Se3> {
    let v = read(obj, what)?;
    if v.shape() != [4, 4] {
        return Err(to_py(Error::ArrayShape {
            what: what.into(),
            got: v.shape(),
            needs: ", a pose is 4×4".into(),
        }));
    }
    let m = v.as_slice();
    check_finite(m, 4, &[4], what)?;
    check_bottom_row(what, m).or_py()?;
    Ok(Se3::from_matrix_slice(m))
}

/// A slider travel (m): positive and finite, or a typed error naming it.
pub(crate) fn travel(t: f64) -> PyResult<f64> {
    if t.is_finite() && t > 0.0 {
        return Ok(t);
    }
    Err(crate::errors::to_py(nutarm_core::Error::InvalidValue {
        name: "travel".into(),
        value: t,
        expected: "a positive slider travel in metres".into(),
    }))
}
