//! SO(3): rotation matrices, the exponential map (Rodrigues) and its inverse.
//!
//! Both maps switch to Taylor series near θ = 0, where sin θ / θ and its kin lose
//! digits, and `log_so3` has its own branch near θ = π, where the skew part of R
//! vanishes and the axis must be read from the symmetric part instead.

use super::vec3::{dot, norm, scale, Vec3};

/// A 3×3 matrix, row-major: `m[row][col]`.
pub type Mat3 = [[f64; 3]; 3];

pub(crate) const IDENTITY: Mat3 = [[1.0, 0.0, 0.0], [0.0, 1.0, 0.0], [0.0, 0.0, 1.0]];

/// Below this angle the Taylor branches are used; their truncation error there is
/// far below one ulp (θ⁴/120 < 1e-18 for θ < 1e-4 relative to the leading term).
const SMALL_ANGLE: f64 = 1e-4;

#[inline]
pub(crate) fn mat_mul(a: &Mat3, b: &Mat3) -> Mat3 {
    let mut c = [[0.0; 3]; 3];
    for (i, row) in c.iter_mut().enumerate() {
        for (j, cij) in row.iter_mut().enumerate() {
            *cij = a[i][0] * b[0][j] + a[i][1] * b[1][j] + a[i][2] * b[2][j];
        }
    }
    c
}

#[inline]
pub(crate) fn mat_vec(a: &Mat3, v: Vec3) -> Vec3 {
    [
        a[0][0] * v[0] + a[0][1] * v[1] + a[0][2] * v[2],
        a[1][0] * v[0] + a[1][1] * v[1] + a[1][2] * v[2],
        a[2][0] * v[0] + a[2][1] * v[1] + a[2][2] * v[2],
    ]
}

#[inline]
pub(crate) fn transpose(a: &Mat3) -> Mat3 {
    [
        [a[0][0], a[1][0], a[2][0]],
        [a[0][1], a[1][1], a[2][1]],
        [a[0][2], a[1][2], a[2][2]],
    ]
}

/// Rotation by `angle` about the unit vector `axis` (Rodrigues' formula).
#[inline]
pub(crate) fn rotation_about(axis: Vec3, angle: f64) -> Mat3 {
    let (s, c) = angle.sin_cos();
    let t = 1.0 - c;
    let [x, y, z] = axis;
    [
        [c + t * x * x, t * x * y - s * z, t * x * z + s * y],
        [t * x * y + s * z, c + t * y * y, t * y * z - s * x],
        [t * x * z - s * y, t * y * z + s * x, c + t * z * z],
    ]
}

/// exp([ω]) for an exponential-coordinate vector ω = θ ω̂.
pub fn exp_so3(omega: Vec3) -> Mat3 {
    let theta = norm(omega);
    if theta < SMALL_ANGLE {
        // R = I + a[ω] + b[ω]², with a = sin θ/θ, b = (1 − cos θ)/θ² by Taylor.
        let t2 = theta * theta;
        let a = 1.0 - t2 / 6.0 + t2 * t2 / 120.0;
        let b = 0.5 - t2 / 24.0 + t2 * t2 / 720.0;
        let [x, y, z] = omega;
        return [
            [
                1.0 - b * (y * y + z * z),
                -a * z + b * x * y,
                a * y + b * x * z,
            ],
            [
                a * z + b * x * y,
                1.0 - b * (x * x + z * z),
                -a * x + b * y * z,
            ],
            [
                -a * y + b * x * z,
                a * x + b * y * z,
                1.0 - b * (x * x + y * y),
            ],
        ];
    }
    rotation_about(scale(1.0 / theta, omega), theta)
}

/// log(R) as the exponential-coordinate vector θ ω̂ with θ in [0, π].
///
/// At θ = π exactly both ±ω̂ are valid; the one returned has its largest component
/// positive.
pub fn log_so3(r: &Mat3) -> Vec3 {
    let skew = [r[2][1] - r[1][2], r[0][2] - r[2][0], r[1][0] - r[0][1]]; // 2 sin θ ω̂
    let cos_theta = ((r[0][0] + r[1][1] + r[2][2] - 1.0) * 0.5).clamp(-1.0, 1.0);
    let sin_theta = 0.5 * norm(skew);
    let theta = sin_theta.atan2(cos_theta);
    if theta < SMALL_ANGLE {
        // θ / (2 sin θ) = ½ (1 + θ²/6 + 7θ⁴/360)
        let t2 = theta * theta;
        return scale(0.5 * (1.0 + t2 / 6.0 + 7.0 * t2 * t2 / 360.0), skew);
    }
    if cos_theta > -0.9 {
        return scale(theta / (2.0 * sin_theta), skew);
    }
    // Near π: (R + Rᵀ)/2 − cos θ I = (1 − cos θ) ω̂ω̂ᵀ; read ω̂ from its largest diagonal.
    let one_minus_cos = 1.0 - cos_theta;
    let b = |i: usize, j: usize| {
        let sym = 0.5 * (r[i][j] + r[j][i]);
        if i == j {
            sym - cos_theta
        } else {
            sym
        }
    };
    let k = (0..3)
        .max_by(|&i, &j| b(i, i).total_cmp(&b(j, j)))
        .unwrap_or(0);
    let wk = (b(k, k) / one_minus_cos).max(0.0).sqrt();
    let mut axis = [0.0; 3];
    for (i, a) in axis.iter_mut().enumerate() {
        *a = if i == k {
            wk
        } else {
            b(i, k) / (one_minus_cos * wk)
        };
    }
    let n = norm(axis);
    axis = scale(1.0 / n, axis);
    // The skew part carries the sign of ω̂ while θ < π; at θ = π it is zero.
    if dot(axis, skew) < 0.0 {
        axis = scale(-1.0, axis);
    }
    scale(theta, axis)
}

/// max |RᵀR − I|: how far a matrix is from being a rotation's orthonormal frame.
pub fn orthonormality_error(r: &Mat3) -> f64 {
    let rtr = mat_mul(&transpose(r), r);
    let mut err: f64 = 0.0;
    for (i, row) in rtr.iter().enumerate() {
        for (j, v) in row.iter().enumerate() {
            err = err.max((v - IDENTITY[i][j]).abs());
        }
    }
    err
}

/// Determinant of a 3×3 matrix.
pub(crate) fn det(r: &Mat3) -> f64 {
    r[0][0] * (r[1][1] * r[2][2] - r[1][2] * r[2][1])
        - r[0][1] * (r[1][0] * r[2][2] - r[1][2] * r[2][0])
        + r[0][2] * (r[1][0] * r[2][1] - r[1][1] * r[2][0])
}
