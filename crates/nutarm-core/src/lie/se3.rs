//! SE(3): rigid poses, twists (ω, v), wrenches (m, f), the exponential map, its
//! inverse and the adjoint.

use super::so3::{self, mat_mul, mat_vec, transpose, Mat3, IDENTITY};
use super::vec3::{add, cross, dot, norm, scale, sub, Vec3};

/// Below this angle the coefficients of V(θ) and V⁻¹(θ) come from Taylor series: their
/// closed forms subtract nearly equal numbers there (θ − sin θ, 1 − (θ/2)cot(θ/2)),
/// and the series, truncated after θ⁶, is exact to far below an ulp (θ⁸/10⁹ < 1e-25).
const SMALL_ANGLE: f64 = 1e-2;

/// A rigid transform `x ↦ rot · x + trans`, the 4×4 matrix [[R, p], [0, 1]].
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Se3 {
    pub rot: Mat3,
    pub trans: Vec3,
}

/// A twist (ω, v): angular velocity and the velocity of the point at the frame origin.
#[derive(Clone, Copy, Debug, PartialEq, Default)]
pub struct Twist {
    pub w: Vec3,
    pub v: Vec3,
}

/// A wrench (m, f): moment about the frame origin and force.
#[derive(Clone, Copy, Debug, PartialEq, Default)]
pub struct Wrench {
    pub m: Vec3,
    pub f: Vec3,
}

impl Twist {
    pub fn to_array(self) -> [f64; 6] {
        let (w, v) = (self.w, self.v);
        [w[0], w[1], w[2], v[0], v[1], v[2]]
    }

    pub fn from_array(a: [f64; 6]) -> Self {
        Twist {
            w: [a[0], a[1], a[2]],
            v: [a[3], a[4], a[5]],
        }
    }

    /// The power a wrench delivers along this twist: m·ω + f·v.
    pub fn power(self, wrench: Wrench) -> f64 {
        dot(self.w, wrench.m) + dot(self.v, wrench.f)
    }
}

impl Wrench {
    pub fn from_array(a: [f64; 6]) -> Self {
        Wrench {
            m: [a[0], a[1], a[2]],
            f: [a[3], a[4], a[5]],
        }
    }

    /// The wrench of a force `f` acting through the point `p`: (p × f, f).
    pub fn of_force_at(p: Vec3, f: Vec3) -> Self {
        Wrench { m: cross(p, f), f }
    }
}

impl std::ops::Add for Wrench {
    type Output = Wrench;
    fn add(self, o: Wrench) -> Wrench {
        Wrench {
            m: add(self.m, o.m),
            f: add(self.f, o.f),
        }
    }
}

impl Default for Se3 {
    fn default() -> Self {
        Self::IDENTITY
    }
}

impl Se3 {
    pub const IDENTITY: Se3 = Se3 {
        rot: IDENTITY,
        trans: [0.0; 3],
    };

    pub fn from_translation(trans: Vec3) -> Self {
        Se3 {
            rot: IDENTITY,
            trans,
        }
    }

    pub fn from_rotation(rot: Mat3) -> Self {
        Se3 {
            rot,
            trans: [0.0; 3],
        }
    }

    /// Rotation by `angle` about the unit `axis` through the origin.
    pub fn rotation_about(axis: Vec3, angle: f64) -> Self {
        Se3::from_rotation(so3::rotation_about(axis, angle))
    }

    /// Rotation from roll-pitch-yaw angles, R = Rz(yaw) Ry(pitch) Rx(roll) (the URDF rule).
    pub fn from_rpy(xyz: Vec3, rpy: Vec3) -> Self {
        Se3 {
            rot: super::angles::rotation_of_rpy(rpy),
            trans: xyz,
        }
    }

    #[inline]
    pub fn compose(&self, other: &Se3) -> Se3 {
        Se3 {
            rot: mat_mul(&self.rot, &other.rot),
            trans: add(mat_vec(&self.rot, other.trans), self.trans),
        }
    }

    #[inline]
    pub fn inverse(&self) -> Se3 {
        let rt = transpose(&self.rot);
        Se3 {
            rot: rt,
            trans: scale(-1.0, mat_vec(&rt, self.trans)),
        }
    }

    /// `self · Trans(v)`: the origin moves by v, read in this frame's axes.
    #[inline]
    pub fn translated(&self, v: Vec3) -> Se3 {
        Se3 {
            rot: self.rot,
            trans: self.act_point(v),
        }
    }

    /// `self · Rot(sign · e_K, angle)`, sign = ±1: right-multiplying by a rotation
    /// about a coordinate axis mixes two columns, 12 products where the general
    /// product takes 27 and Rodrigues' matrix more.
    #[inline(always)]
    pub fn rotated_about_coordinate<const K: usize>(&self, sign: f64, angle: f64) -> Se3 {
        let (s, c) = angle.sin_cos();
        let s = sign * s;
        // Rot(e_K) sends e_i to c·e_i + s·e_j and e_j to c·e_j − s·e_i, where (K, i, j)
        // is a cyclic order of (0, 1, 2); columns i and j of the product follow.
        let (i, j) = ((K + 1) % 3, (K + 2) % 3);
        let mut rot = self.rot;
        for row in &mut rot {
            let (ri, rj) = (row[i], row[j]);
            row[i] = c * ri + s * rj;
            row[j] = c * rj - s * ri;
        }
        Se3 {
            rot,
            trans: self.trans,
        }
    }

    /// The image of a point.
    #[inline]
    pub fn act_point(&self, p: Vec3) -> Vec3 {
        add(mat_vec(&self.rot, p), self.trans)
    }

    /// The image of a direction (rotation only).
    #[inline]
    pub fn act_vector(&self, v: Vec3) -> Vec3 {
        mat_vec(&self.rot, v)
    }

    /// Row-major 4×4 homogeneous matrix.
    pub fn to_matrix(&self) -> [[f64; 4]; 4] {
        let (r, p) = (&self.rot, &self.trans);
        [
            [r[0][0], r[0][1], r[0][2], p[0]],
            [r[1][0], r[1][1], r[1][2], p[1]],
            [r[2][0], r[2][1], r[2][2], p[2]],
            [0.0, 0.0, 0.0, 1.0],
        ]
    }

    /// Writes the 16 entries of the 4×4 matrix, row-major, into `out`.
    #[inline]
    pub fn write_matrix(&self, out: &mut [f64]) {
        let (r, p) = (&self.rot, &self.trans);
        out[..16].copy_from_slice(&[
            r[0][0], r[0][1], r[0][2], p[0], r[1][0], r[1][1], r[1][2], p[1], r[2][0], r[2][1],
            r[2][2], p[2], 0.0, 0.0, 0.0, 1.0,
        ]);
    }

    /// Reads a row-major 4×4 matrix; the bottom row is not checked here (see `model`).
    pub fn from_matrix_slice(m: &[f64]) -> Se3 {
        Se3 {
            rot: [[m[0], m[1], m[2]], [m[4], m[5], m[6]], [m[8], m[9], m[10]]],
            trans: [m[3], m[7], m[11]],
        }
    }

    /// Change a twist's frame: Ad_T V = (R ω, p × R ω + R v).
    #[inline]
    pub fn act_twist(&self, t: Twist) -> Twist {
        let w = mat_vec(&self.rot, t.w);
        Twist {
            w,
            v: add(cross(self.trans, w), mat_vec(&self.rot, t.v)),
        }
    }

    /// Change a wrench's frame, dual to `act_twist`: (R m + p × R f, R f).
    #[inline]
    pub fn act_wrench(&self, w: Wrench) -> Wrench {
        let f = mat_vec(&self.rot, w.f);
        Wrench {
            m: add(mat_vec(&self.rot, w.m), cross(self.trans, f)),
            f,
        }
    }

    /// exp([S] θ) for a twist-coordinate vector ξ = S θ = (ω, v).
    pub fn exp(xi: Twist) -> Se3 {
        let theta = norm(xi.w);
        let rot = so3::exp_so3(xi.w);
        // p = V v with V = I + a[ω] + b[ω]², a = (1 − cos θ)/θ², b = (θ − sin θ)/θ³.
        let t2 = theta * theta;
        let (a, b) = if theta < SMALL_ANGLE {
            (
                0.5 - t2 / 24.0 + t2 * t2 / 720.0 - t2 * t2 * t2 / 40320.0,
                1.0 / 6.0 - t2 / 120.0 + t2 * t2 / 5040.0 - t2 * t2 * t2 / 362880.0,
            )
        } else {
            // 1 − cos θ = 2 sin²(θ/2) keeps its digits for small θ.
            let half = (0.5 * theta).sin();
            (2.0 * half * half / t2, (theta - theta.sin()) / (t2 * theta))
        };
        let wv = cross(xi.w, xi.v);
        let wwv = cross(xi.w, wv);
        Se3 {
            rot,
            trans: add(xi.v, add(scale(a, wv), scale(b, wwv))),
        }
    }

    /// log(T) as a twist-coordinate vector (ω, v) with ‖ω‖ in [0, π].
    pub fn log(&self) -> Twist {
        let w = so3::log_so3(&self.rot);
        let theta = norm(w);
        // v = V⁻¹ p, V⁻¹ = I − ½[ω] + c[ω]², c = (1 − (θ/2) cot(θ/2)) / θ².
        let t2 = theta * theta;
        let c = if theta < SMALL_ANGLE {
            1.0 / 12.0 + t2 / 720.0 + t2 * t2 / 30240.0 + t2 * t2 * t2 / 1209600.0
        } else {
            // θ sin θ / (2(1 − cos θ)) = (θ/2) cot(θ/2), without the 1 − cos θ cancellation.
            let half = 0.5 * theta;
            (1.0 - half * half.cos() / half.sin()) / t2
        };
        let p = self.trans;
        let wp = cross(w, p);
        let wwp = cross(w, wp);
        Twist {
            w,
            v: add(sub(p, scale(0.5, wp)), scale(c, wwp)),
        }
    }
}

/// The 6×6 adjoint matrix Ad_T = [[R, 0], [[p]R, R]], row-major, acting on (ω, v).
pub fn adjoint(t: &Se3) -> [[f64; 6]; 6] {
    let mut ad = [[0.0; 6]; 6];
    for j in 0..3 {
        let col = [t.rot[0][j], t.rot[1][j], t.rot[2][j]];
        let pc = cross(t.trans, col);
        for i in 0..3 {
            ad[i][j] = col[i];
            ad[i + 3][j + 3] = col[i];
            ad[i + 3][j] = pc[i];
        }
    }
    ad
}
