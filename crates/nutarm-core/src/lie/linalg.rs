//! The small dense linear algebra the algorithms share: AᵀB of 3×3 matrices, a
//! Cholesky solve for the damped normal equations of least squares, and the rotation
//! test that model placements and IK targets both use.

use super::so3::{det, orthonormality_error, Mat3};

/// AᵀB. For rotations, the rotation from B's frame to A's: log(AᵀB) is the angle
/// between them.
///
/// ```
/// use nutarm_core::lie::{exp_so3, rot_t_mul};
/// let a = exp_so3([0.0, 0.0, 0.3]);
/// let b = exp_so3([0.0, 0.0, 0.5]);
/// let d = rot_t_mul(&a, &b); // a rotation of 0.2 rad about z
/// assert!((d[1][0] - 0.2_f64.sin()).abs() < 1e-15);
/// ```
#[inline]
pub fn rot_t_mul(a: &Mat3, b: &Mat3) -> Mat3 {
    std::array::from_fn(|i| std::array::from_fn(|j| (0..3).map(|k| a[k][i] * b[k][j]).sum()))
}

/// Solves the k × k symmetric positive definite system a x = b in place by Cholesky
/// (a row-major, its lower triangle overwritten by the factor; b becomes x). False if
/// a is not positive definite to working precision.
///
/// ```
/// use nutarm_core::lie::solve_spd;
/// let mut a = [4.0, 2.0, 2.0, 3.0];
/// let mut b = [2.0, 1.0];
/// assert!(solve_spd(&mut a, &mut b, 2));
/// assert!((b[0] - 0.5).abs() < 1e-15 && b[1].abs() < 1e-15);
/// ```
pub fn solve_spd(a: &mut [f64], b: &mut [f64], k: usize) -> bool {
    for j in 0..k {
        let mut d = a[j * k + j];
        for m in 0..j {
            d -= a[j * k + m] * a[j * k + m];
        }
        if d <= 0.0 || !d.is_finite() {
            return false;
        }
        let d = d.sqrt();
        a[j * k + j] = d;
        for i in j + 1..k {
            let mut s = a[i * k + j];
            for m in 0..j {
                s -= a[i * k + m] * a[j * k + m];
            }
            a[i * k + j] = s / d;
        }
    }
    for i in 0..k {
        let mut s = b[i];
        for m in 0..i {
            s -= a[i * k + m] * b[m];
        }
        b[i] = s / a[i * k + i];
    }
    for i in (0..k).rev() {
        let mut s = b[i];
        for m in i + 1..k {
            s -= a[m * k + i] * b[m];
        }
        b[i] = s / a[i * k + i];
    }
    true
}

/// How far `r` is from a rotation, `(|RᵀR − I|, det R)`, if that is beyond `tolerance`
/// or the determinant is not positive; `None` for a rotation.
pub(crate) fn rotation_defect(r: &Mat3, tolerance: f64) -> Option<(f64, f64)> {
    let (err, det) = (orthonormality_error(r), det(r));
    (err > tolerance || det <= 0.0).then_some((err, det))
}
