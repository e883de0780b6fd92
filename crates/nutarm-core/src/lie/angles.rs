//! Other coordinates of a rotation: roll-pitch-yaw angles (the URDF rule,
//! R = Rz(yaw) Ry(pitch) Rx(roll)) and unit quaternions, stored (x, y, z, w) with the
//! scalar last as in ROS, Eigen's `coeffs()` and SciPy.

use super::so3::{mat_mul, rotation_about, Mat3};
use super::vec3::Vec3;

/// R = Rz(yaw) Ry(pitch) Rx(roll) from (roll, pitch, yaw).
pub fn rotation_of_rpy(rpy: Vec3) -> Mat3 {
    mat_mul(
        &rotation_about([0.0, 0.0, 1.0], rpy[2]),
        &mat_mul(
            &rotation_about([0.0, 1.0, 0.0], rpy[1]),
            &rotation_about([1.0, 0.0, 0.0], rpy[0]),
        ),
    )
}

/// Roll, pitch, yaw with R = Rz(yaw) Ry(pitch) Rx(roll). At pitch = ±90° only
/// roll ∓ yaw is determined; yaw is then taken as 0.
///
/// Every other R has two solutions, (r, p, y) and (r + π, π − p, y + π). Of the two the
/// one with the smaller |roll| + |yaw| is written: a turn about y alone then reads back
/// as one (rpy = (0, 2, 0), not (π, π − 2, π), whose sin π = 1.2e-16 would leak into
/// the other axes).
pub fn rpy_of(r: &Mat3) -> Vec3 {
    use std::f64::consts::PI;
    let cos_pitch = r[0][0].hypot(r[1][0]);
    let pitch = (-r[2][0]).atan2(cos_pitch);
    if cos_pitch < 1e-12 {
        return [(-r[1][2]).atan2(r[1][1]), pitch, 0.0];
    }
    let (roll, yaw) = (r[2][1].atan2(r[2][2]), r[1][0].atan2(r[0][0]));
    let flip = |a: f64| if a > 0.0 { a - PI } else { a + PI };
    let other = [flip(roll), (PI - pitch.abs()).copysign(pitch), flip(yaw)];
    // The margin keeps the usual solution (pitch within ±90°) in ties.
    if other[0].abs() + other[2].abs() + 1e-9 < roll.abs() + yaw.abs() {
        other
    } else {
        [roll, pitch, yaw]
    }
}

/// The rotation of a quaternion (x, y, z, w); it is normalised first, so any non-zero
/// quaternion names a rotation (the caller checks for zero).
pub fn rotation_of_quaternion(q: [f64; 4]) -> Mat3 {
    let n = (q[0] * q[0] + q[1] * q[1] + q[2] * q[2] + q[3] * q[3]).sqrt();
    let [x, y, z, w] = [q[0] / n, q[1] / n, q[2] / n, q[3] / n];
    [
        [
            1.0 - 2.0 * (y * y + z * z),
            2.0 * (x * y - z * w),
            2.0 * (x * z + y * w),
        ],
        [
            2.0 * (x * y + z * w),
            1.0 - 2.0 * (x * x + z * z),
            2.0 * (y * z - x * w),
        ],
        [
            2.0 * (x * z - y * w),
            2.0 * (y * z + x * w),
            1.0 - 2.0 * (x * x + y * y),
        ],
    ]
}

/// The unit quaternion (x, y, z, w) of a rotation, with w ≥ 0 (q and −q name the same
/// rotation). Shepperd's method: the square root is taken of the largest of 1 + tr R
/// and 1 + 2 R_kk − tr R, so that no division is by a small number.
pub fn quaternion_of(r: &Mat3) -> [f64; 4] {
    let tr = r[0][0] + r[1][1] + r[2][2];
    let candidates = [tr, r[0][0], r[1][1], r[2][2]];
    let k = (0..4)
        .max_by(|&a, &b| candidates[a].total_cmp(&candidates[b]))
        .unwrap_or(0);
    let q = if k == 0 {
        let s = 2.0 * (1.0 + tr).sqrt();
        [
            (r[2][1] - r[1][2]) / s,
            (r[0][2] - r[2][0]) / s,
            (r[1][0] - r[0][1]) / s,
            s / 4.0,
        ]
    } else {
        let i = k - 1;
        let (j, l) = ((i + 1) % 3, (i + 2) % 3);
        let s = 2.0 * (1.0 + r[i][i] - r[j][j] - r[l][l]).sqrt();
        let mut v = [0.0; 4];
        v[i] = s / 4.0;
        v[j] = (r[j][i] + r[i][j]) / s;
        v[l] = (r[l][i] + r[i][l]) / s;
        v[3] = (r[l][j] - r[j][l]) / s;
        v
    };
    if q[3] < 0.0 {
        q.map(|c| -c)
    } else {
        q
    }
}
