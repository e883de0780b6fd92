//! The Coriolis matrix C(q, q̇) with C q̇ the velocity-product efforts and Ṁ − 2C
//! skew-symmetric: the Christoffel-consistent factorisation of Echeandia & Wensing
//! (2021), which Pinocchio's `computeCoriolisMatrix` also computes.
//!
//! In base-frame spatial vectors, body i has inertia I_i, twist V_i and Jacobian J_i
//! (columns S_k for the joints k ≤ i that move it, each turning with its link:
//! Ṡ_k = V_k ×ₘ S_k), and
//!   C = Σ_i J_iᵀ (I_i J̇_i + B_i J_i),   B_i = ½ (V_i ×* I_i − I_i V_i ×ₘ + (I_i V_i)×̄*),
//! where (h)×̄* v = v ×* h. With the composites Î_k = Σ_{i ≥ k} I_i, B̂_k = Σ_{i ≥ k} B_i:
//!   C_jk = S_jᵀ (Î_k Ṡ_k + B̂_k S_k)           for j ≤ k,
//!   C_jk = (Î_j S_j)ᵀ Ṡ_k + (B̂_jᵀ S_j)ᵀ S_k   for j > k.

use super::spatial::{
    cross_force_bar_matrix, cross_motion, cross_motion_matrix, dot6, mat_add6, mat_mul6,
    mat_t_vec6, mat_vec6, twist_add, twist_scale, twist_vec, Mat6, Vec6,
};
use crate::algo::fk::walk;
use crate::algo::scratch::with_scratch;
use crate::lie::Twist;
use crate::model::Model;

#[derive(Clone, Copy)]
struct Column {
    s: Vec6,
    sd: Vec6,
    /// Î_k and B̂_k, summed from the tip back.
    i: Mat6,
    b: Mat6,
}

const EMPTY: Column = Column {
    s: [0.0; 6],
    sd: [0.0; 6],
    i: [[0.0; 6]; 6],
    b: [[0.0; 6]; 6],
};

/// C(q, q̇), dof × dof row-major into `out`. Inputs are trusted.
pub(crate) fn coriolis_unchecked(model: &Model, q: &[f64], qd: &[f64], out: &mut [f64]) {
    let n = model.dof();
    with_scratch(n, EMPTY, |cols| {
        let mut v = Twist::default();
        walk(model, q, |k, t, joint| {
            let s = t.act_twist(joint.unit_twist());
            v = twist_add(&v, &twist_scale(qd[k], &s));
            let inertia = model.link_inertias()[k].transformed(t);
            let i = inertia.matrix();
            let vx = cross_motion_matrix(&v);
            // V ×* I = −(V ×ₘ)ᵀ I.
            let vxf_i: Mat6 = std::array::from_fn(|r| {
                std::array::from_fn(|c| -(0..6).map(|m| vx[m][r] * i[m][c]).sum::<f64>())
            });
            let i_vx = mat_mul6(&i, &vx);
            let bar = cross_force_bar_matrix(&inertia.momentum(&v));
            let b = std::array::from_fn(|r| {
                std::array::from_fn(|c| 0.5 * (vxf_i[r][c] - i_vx[r][c] + bar[r][c]))
            });
            cols[k] = Column {
                s: twist_vec(&s),
                sd: twist_vec(&cross_motion(&v, &s)),
                i,
                b,
            };
        });
        for k in (0..n.saturating_sub(1)).rev() {
            cols[k].i = mat_add6(&cols[k].i, &cols[k + 1].i);
            cols[k].b = mat_add6(&cols[k].b, &cols[k + 1].b);
        }
        for (k, ck) in cols.iter().enumerate() {
            let isd = mat_vec6(&ck.i, &ck.sd);
            let bs = mat_vec6(&ck.b, &ck.s);
            let f: Vec6 = std::array::from_fn(|r| isd[r] + bs[r]);
            for (j, cj) in cols[..=k].iter().enumerate() {
                out[j * n + k] = dot6(&cj.s, &f);
            }
            let is = mat_vec6(&ck.i, &ck.s);
            let bts = mat_t_vec6(&ck.b, &ck.s);
            for (m, cm) in cols[..k].iter().enumerate() {
                // Row k, column m < k: (Î_k S_k)ᵀ Ṡ_m + (B̂_kᵀ S_k)ᵀ S_m.
                out[k * n + m] = dot6(&is, &cm.sd) + dot6(&bts, &cm.s);
            }
        }
    });
}
