//! SO(3) and SE(3) helpers for `nutarm.lie`, computed by the core's `lie` module:
//! exponential and logarithm, adjoint, roll-pitch-yaw angles and quaternions
//! (x, y, z, w). Rotations and poses given to them are checked to be ones.

use numpy::PyArrayDyn;
use pyo3::prelude::*;

use nutarm_core::lie::{self, Mat3, Se3, Twist};
use nutarm_core::model::check_pose;
use nutarm_core::Error;

use crate::convert::read_pose;
use crate::convert::{new_array, read, shape_str};
use crate::errors::{to_py, OrPy};

/// Reads exactly N finite numbers (of any shape with N entries, named `what`).
fn numbers<const N: usize>(
    obj: &Bound<'_, PyAny>,
    what: &str,
    shape: &[usize],
) -> PyResult<[f64; N]> {
    let v = read(obj, what)?;
    if v.shape() != shape {
        return Err(to_py(Error::ArrayShape {
            what: what.into(),
            got: v.shape(),
            needs: format!(", it needs {}", shape_str(shape)),
        }));
    }
    let s = v.as_slice();
    if let Some(i) = s.iter().position(|x| !x.is_finite()) {
        return Err(to_py(Error::NonFinite {
            what: format!("{what}[{i}]"),
            value: s[i],
        }));
    }
    Ok(std::array::from_fn(|k| s[k]))
}

fn rotation(obj: &Bound<'_, PyAny>, what: &str) -> PyResult<Mat3> {
    let m: [f64; 9] = numbers(obj, what, &[3, 3])?;
    let r = [[m[0], m[1], m[2]], [m[3], m[4], m[5]], [m[6], m[7], m[8]]];
    check_pose(what, &Se3::from_rotation(r)).or_py()?;
    Ok(r)
}

fn pose(obj: &Bound<'_, PyAny>, what: &str) -> PyResult<Se3> {
    let t = read_pose(obj, what)?;
    check_pose(what, &t).or_py()?;
    Ok(t)
}

fn array<'py>(
    py: Python<'py>,
    shape: &[usize],
    values: &[f64],
) -> PyResult<Bound<'py, PyArrayDyn<f64>>> {
    new_array(py, shape, |out| {
        out.copy_from_slice(values);
        Ok(())
    })
}

fn flat3(m: &Mat3) -> [f64; 9] {
    std::array::from_fn(|k| m[k / 3][k % 3])
}

/// exp([ξ]) for twist coordinates ξ = (ω, v): a 4×4 pose.
#[pyfunction]
pub fn se3_exp<'py>(
    py: Python<'py>,
    xi: &Bound<'py, PyAny>,
) -> PyResult<Bound<'py, PyArrayDyn<f64>>> {
    let t = Se3::exp(Twist::from_array(numbers(xi, "xi", &[6])?));
    let mut out = [0.0; 16];
    t.write_matrix(&mut out);
    array(py, &[4, 4], &out)
}

/// log(T) as twist coordinates (ω, v) with ‖ω‖ ≤ π.
#[pyfunction]
pub fn se3_log<'py>(
    py: Python<'py>,
    t: &Bound<'py, PyAny>,
) -> PyResult<Bound<'py, PyArrayDyn<f64>>> {
    array(py, &[6], &pose(t, "T")?.log().to_array())
}

/// exp([ω]): the rotation by ‖ω‖ about ω.
#[pyfunction]
pub fn so3_exp<'py>(
    py: Python<'py>,
    omega: &Bound<'py, PyAny>,
) -> PyResult<Bound<'py, PyArrayDyn<f64>>> {
    array(
        py,
        &[3, 3],
        &flat3(&lie::exp_so3(numbers(omega, "omega", &[3])?)),
    )
}

/// log(R) as exponential coordinates θ ω̂, θ ∈ [0, π].
#[pyfunction]
pub fn so3_log<'py>(
    py: Python<'py>,
    r: &Bound<'py, PyAny>,
) -> PyResult<Bound<'py, PyArrayDyn<f64>>> {
    array(py, &[3], &lie::log_so3(&rotation(r, "R")?))
}

/// The 6×6 adjoint Ad_T acting on twists (ω, v).
#[pyfunction]
pub fn adjoint<'py>(
    py: Python<'py>,
    t: &Bound<'py, PyAny>,
) -> PyResult<Bound<'py, PyArrayDyn<f64>>> {
    let ad = lie::adjoint(&pose(t, "T")?);
    let flat: Vec<f64> = ad.iter().flatten().copied().collect();
    array(py, &[6, 6], &flat)
}

/// R = Rz(yaw) Ry(pitch) Rx(roll) from (roll, pitch, yaw), the URDF rule.
#[pyfunction]
pub fn rpy_to_rotation<'py>(
    py: Python<'py>,
    rpy: &Bound<'py, PyAny>,
) -> PyResult<Bound<'py, PyArrayDyn<f64>>> {
    array(
        py,
        &[3, 3],
        &flat3(&lie::rotation_of_rpy(numbers(rpy, "rpy", &[3])?)),
    )
}

/// (roll, pitch, yaw) of R; at pitch = ±90° yaw is 0.
#[pyfunction]
pub fn rotation_to_rpy<'py>(
    py: Python<'py>,
    r: &Bound<'py, PyAny>,
) -> PyResult<Bound<'py, PyArrayDyn<f64>>> {
    array(py, &[3], &lie::rpy_of(&rotation(r, "R")?))
}

/// The rotation of the quaternion (x, y, z, w) (normalised first; zero is an error).
#[pyfunction]
pub fn quaternion_to_rotation<'py>(
    py: Python<'py>,
    q: &Bound<'py, PyAny>,
) -> PyResult<Bound<'py, PyArrayDyn<f64>>> {
    let q: [f64; 4] = numbers(q, "quaternion", &[4])?;
    if q.iter().map(|c| c * c).sum::<f64>() < 1e-24 {
        return Err(to_py(Error::InvalidValue {
            name: "the quaternion's length".into(),
            value: q.iter().map(|c| c * c).sum::<f64>().sqrt(),
            expected: "a quaternion that is not zero: a zero quaternion names no rotation".into(),
        }));
    }
    array(py, &[3, 3], &flat3(&lie::rotation_of_quaternion(q)))
}

/// The unit quaternion (x, y, z, w) of R, with w ≥ 0.
#[pyfunction]
pub fn rotation_to_quaternion<'py>(
    py: Python<'py>,
    r: &Bound<'py, PyAny>,
) -> PyResult<Bound<'py, PyArrayDyn<f64>>> {
    array(py, &[4], &lie::quaternion_of(&rotation(r, "R")?))
}

pub fn register(m: &Bound<'_, PyModule>) -> PyResult<()> {
    m.add_function(wrap_pyfunction!(se3_exp, m)?)?;
    m.add_function(wrap_pyfunction!(se3_log, m)?)?;
    m.add_function(wrap_pyfunction!(so3_exp, m)?)?;
    m.add_function(wrap_pyfunction!(so3_log, m)?)?;
    m.add_function(wrap_pyfunction!(adjoint, m)?)?;
    m.add_function(wrap_pyfunction!(rpy_to_rotation, m)?)?;
    m.add_function(wrap_pyfunction!(rotation_to_rpy, m)?)?;
    m.add_function(wrap_pyfunction!(quaternion_to_rotation, m)?)?;
    m.add_function(wrap_pyfunction!(rotation_to_quaternion, m)?)?;
    Ok(())
}
