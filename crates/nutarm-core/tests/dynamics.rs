//! Dynamics against physical identities and closed forms, on random chains of every
//! joint kind with random rigid bodies (rotational inertia included):
//! M symmetric positive definite; τ = M q̈ + n; forward(inverse(q̈)) = q̈; Ṁ − 2C
//! skew-symmetric (Ṁ by central differences along q̇); C q̇ + g = n; q̇ = q̈ = 0 gives the
//! statics' gravity torques and, with a tool wrench, τ = g(q) + Jᵀ F; ½ q̇ᵀ M q̇ equals
//! the bodies' kinetic energy from link twists found by differencing FK. Tolerances are
//! stated per test (relative to the scale of the compared quantity).

#![allow(clippy::needless_range_loop)] // index loops compare matrices entry by entry

mod common;

use common::*;
use nutarm_core::algo::{self, Frame, ToolWrench};
use nutarm_core::lie::{cross, dot, Se3};
use nutarm_core::{Body, Inertia, Joint, JointKind, Model};
use proptest::prelude::*;

/// A random chain whose links carry random rigid bodies: mass, offset centre and a
/// rotational inertia tr(S)E − S for S = A Aᵀ (every such matrix is a body's).
fn chain_with_bodies() -> impl Strategy<Value = (Model, Vec<f64>, Vec<f64>, Vec<f64>)> {
    random_chain().prop_flat_map(|(model, q)| {
        let n = model.dof();
        let body = (
            0.1..2.0f64,
            prop::array::uniform3(-0.5..0.5f64),
            prop::array::uniform9(-0.6..0.6f64),
        );
        (
            Just((model, q)),
            prop::collection::vec(body, n),
            prop::collection::vec(-2.0..2.0f64, n),
            prop::collection::vec(-2.0..2.0f64, n),
        )
            .prop_map(|((model, q), bodies, qd, qdd)| {
                let bodies = bodies
                    .into_iter()
                    .enumerate()
                    .map(|(i, (mass, com, a))| Body {
                        link: i + 1,
                        inertia: Inertia {
                            mass,
                            com,
                            rotational: rotational_from(a),
                        },
                    })
                    .collect();
                (model.with_bodies(bodies).unwrap(), q, qd, qdd)
            })
    })
}

/// A random chain as the PoE door and the nut arm build them: translation-only
/// placements and joint axes ±x, ±y, ±z, of every joint kind, with random rigid
/// bodies. Inverse dynamics takes a path of its own for such joints (the transform
/// kept as shift-then-turn), which the general chains above never reach.
fn axis_aligned_chain_with_bodies() -> impl Strategy<Value = (Model, Vec<f64>, Vec<f64>, Vec<f64>)>
{
    let joint = (
        0..3usize,
        0..6usize,
        prop::array::uniform3(-0.6..0.6f64),
        -0.2..0.2f64,
        (-3.0..3.0f64, -2.0..2.0f64, -2.0..2.0f64),
        (0.1..2.0f64, prop::array::uniform3(-0.5..0.5f64)),
        prop::array::uniform9(-0.6..0.6f64),
    );
    prop::collection::vec(joint, 1..=7).prop_map(|spec| {
        let (mut joints, mut bodies) = (Vec::new(), Vec::new());
        let (mut q, mut qd, mut qdd) = (Vec::new(), Vec::new(), Vec::new());
        for (i, (kind, axis, xyz, pitch, (qi, qdi, qddi), (mass, com), a)) in
            spec.into_iter().enumerate()
        {
            let mut unit = [0.0; 3];
            unit[axis % 3] = if axis < 3 { 1.0 } else { -1.0 };
            joints.push(Joint {
                name: format!("j{i}"),
                kind: match kind {
                    0 => JointKind::Revolute,
                    1 => JointKind::Prismatic,
                    _ => JointKind::Helical { pitch },
                },
                placement: Se3::from_translation(xyz),
                axis: unit,
                limits: [f64::NEG_INFINITY, f64::INFINITY],
            });
            bodies.push(Body {
                link: i + 1,
                inertia: Inertia {
                    mass,
                    com,
                    rotational: rotational_from(a),
                },
            });
            q.push(qi);
            qd.push(qdi);
            qdd.push(qddi);
        }
        let tool = Se3::from_translation([0.1, 0.0, 0.2]);
        let model = Model::new(joints, tool, Vec::new()).unwrap();
        (model.with_bodies(bodies).unwrap(), q, qd, qdd)
    })
}

fn rotational_from(a: [f64; 9]) -> [[f64; 3]; 3] {
    let row = |r: usize| [a[3 * r], a[3 * r + 1], a[3 * r + 2]];
    let s: [[f64; 3]; 3] = std::array::from_fn(|r| std::array::from_fn(|c| dot(row(r), row(c))));
    let tr = s[0][0] + s[1][1] + s[2][2];
    std::array::from_fn(|r| std::array::from_fn(|c| if r == c { tr } else { 0.0 } - s[r][c]))
}

fn mass(m: &Model, q: &[f64]) -> Vec<f64> {
    let mut out = vec![0.0; m.dof() * m.dof()];
    algo::mass_matrix(m, q, &mut out).unwrap();
    out
}

fn nle(m: &Model, q: &[f64], qd: &[f64], g: [f64; 3]) -> Vec<f64> {
    let mut out = vec![0.0; m.dof()];
    algo::nonlinear_effects(m, q, qd, g, &mut out).unwrap();
    out
}

fn coriolis(m: &Model, q: &[f64], qd: &[f64]) -> Vec<f64> {
    let mut out = vec![0.0; m.dof() * m.dof()];
    algo::coriolis_matrix(m, q, qd, &mut out).unwrap();
    out
}

fn mat_vec(a: &[f64], x: &[f64]) -> Vec<f64> {
    let n = x.len();
    (0..n)
        .map(|i| (0..n).map(|j| a[i * n + j] * x[j]).sum())
        .collect()
}

fn scale(v: &[f64]) -> f64 {
    v.iter().fold(1.0f64, |a, x| a.max(x.abs()))
}

fn assert_close(a: &[f64], b: &[f64], tol: f64, what: &str) {
    let s = scale(b);
    for (k, (x, y)) in a.iter().zip(b).enumerate() {
        assert!(
            (x - y).abs() <= tol * s,
            "{what}[{k}]: {x} vs {y} (scale {s})"
        );
    }
}

/// Cholesky succeeds with pivots above `eps` times the largest diagonal entry.
fn positive_definite(m: &[f64], n: usize, eps: f64) -> bool {
    let mut l = vec![0.0f64; n * n];
    let top = (0..n).map(|i| m[i * n + i]).fold(0.0f64, f64::max);
    for j in 0..n {
        let d = m[j * n + j] - (0..j).map(|k| l[j * n + k].powi(2)).sum::<f64>();
        if d <= eps * top {
            return false;
        }
        l[j * n + j] = d.sqrt();
        for i in j + 1..n {
            let s = m[i * n + j] - (0..j).map(|k| l[i * n + k] * l[j * n + k]).sum::<f64>();
            l[i * n + j] = s / l[j * n + j];
        }
    }
    true
}

proptest! {
    #![proptest_config(config(200))]

    #[test]
    fn mass_matrix_is_symmetric_positive_definite((m, q, _, _) in chain_with_bodies()) {
        let n = m.dof();
        let mm = mass(&m, &q);
        for i in 0..n {
            for j in 0..n {
                prop_assert!((mm[i * n + j] - mm[j * n + i]).abs() <= 1e-12 * scale(&mm));
            }
        }
        prop_assert!(positive_definite(&mm, n, 1e-12));
    }

    /// 1e-10 relative: the three algorithms share only the model.
    #[test]
    fn inverse_is_mass_matrix_times_acceleration_plus_bias((m, q, qd, qdd) in chain_with_bodies()) {
        let tau = rnea(&m, &q, &qd, &qdd, G);
        let mq = mat_vec(&mass(&m, &q), &qdd);
        let n_ = nle(&m, &q, &qd, G);
        let sum: Vec<f64> = mq.iter().zip(&n_).map(|(a, b)| a + b).collect();
        assert_close(&tau, &sum, 1e-10, "τ − (M q̈ + n)");
    }

    /// On axis-aligned chains RNEA equals M q̈ + C q̇ + g(q) from the mass matrix (CRBA),
    /// the Coriolis matrix and the statics, none of which shares RNEA's joint
    /// transforms; and ABA inverts it. 1e-10 relative (1e-8 for q̈).
    #[test]
    fn axis_aligned_inverse_dynamics_is_the_sum_of_its_parts((m, q, qd, qdd) in axis_aligned_chain_with_bodies()) {
        let mut g = vec![0.0; m.dof()];
        algo::gravity_torques(&m, &q, G, &mut g).unwrap();
        let mq = mat_vec(&mass(&m, &q), &qdd);
        let cqd = mat_vec(&coriolis(&m, &q, &qd), &qd);
        let sum: Vec<f64> = (0..m.dof()).map(|i| mq[i] + cqd[i] + g[i]).collect();
        let tau = rnea(&m, &q, &qd, &qdd, G);
        assert_close(&tau, &sum, 1e-10, "τ − (M q̈ + C q̇ + g)");
        let mut back = vec![0.0; m.dof()];
        algo::forward_dynamics(&m, &q, &qd, &tau, G, &mut back).unwrap();
        assert_close(&back, &qdd, 1e-8, "q̈");
    }

    /// ABA and RNEA invert each other; 1e-8 relative to q̈ (M's conditioning enters).
    #[test]
    fn forward_dynamics_inverts_inverse_dynamics((m, q, qd, qdd) in chain_with_bodies()) {
        let tau = rnea(&m, &q, &qd, &qdd, G);
        let mut back = vec![0.0; m.dof()];
        algo::forward_dynamics(&m, &q, &qd, &tau, G, &mut back).unwrap();
        assert_close(&back, &qdd, 1e-8, "q̈");
    }

    /// Ṁ − 2C is skew-symmetric and C q̇ = n − g; Ṁ by central differences along q̇
    /// (h = 1e-6, error O(h²) against values of order 1: 1e-6 relative).
    #[test]
    fn coriolis_matrix_is_consistent((m, q, qd, _) in chain_with_bodies()) {
        let n = m.dof();
        let h = 1e-6;
        let shifted = |s: f64| -> Vec<f64> { q.iter().zip(&qd).map(|(a, b)| a + s * b).collect() };
        let (mp, mn) = (mass(&m, &shifted(h)), mass(&m, &shifted(-h)));
        let c = coriolis(&m, &q, &qd);
        let n_dot: Vec<f64> = mp.iter().zip(&mn).map(|(a, b)| (a - b) / (2.0 * h)).collect();
        let s = scale(&n_dot).max(scale(&c));
        for i in 0..n {
            for j in 0..n {
                let a = n_dot[i * n + j] - 2.0 * c[i * n + j];
                let b = n_dot[j * n + i] - 2.0 * c[j * n + i];
                prop_assert!((a + b).abs() <= 1e-6 * s, "(Ṁ − 2C) + (Ṁ − 2C)ᵀ at {i},{j}: {}", a + b);
            }
        }
        let cqd = mat_vec(&c, &qd);
        let bias: Vec<f64> = nle(&m, &q, &qd, [0.0; 3]);
        assert_close(&cqd, &bias, 1e-10, "C q̇ − (n − g)");
    }

    /// At rest the dynamics are the statics: gravity torques, and with a tool wrench
    /// g(q) + Jᵀ F in every frame. 1e-10 relative.
    #[test]
    fn at_rest_dynamics_is_statics((m, q, _, _) in chain_with_bodies(), w in prop::array::uniform6(-5.0..5.0f64)) {
        let zero = vec![0.0; m.dof()];
        let mut g = vec![0.0; m.dof()];
        algo::gravity_torques(&m, &q, G, &mut g).unwrap();
        assert_close(&rnea(&m, &q, &zero, &zero, G), &g, 1e-10, "τ(q̇ = q̈ = 0) − g(q)");
        for frame in [Frame::Space, Frame::Body, Frame::World] {
            let mut statics = vec![0.0; m.dof()];
            algo::joint_torques(&m, &q, w, frame, &mut statics).unwrap();
            let expected: Vec<f64> = statics.iter().zip(&g).map(|(a, b)| a + b).collect();
            let mut tau = vec![0.0; m.dof()];
            let tool = Some(ToolWrench { wrench: w, frame });
            algo::inverse_dynamics(&m, &q, &zero, &zero, G, tool, &mut tau).unwrap();
            assert_close(&tau, &expected, 1e-10, "τ − (g + Jᵀ F)");
        }
    }

    /// ½ q̇ᵀ M q̇ = Σ ½ (m |v_c|² + ωᵀ I_c ω) with each link's body twist (ω, v) from
    /// central differences of FK: log(T(q − h q̇)⁻¹ T(q + h q̇)) / 2h (error O(h²), 1e-7).
    #[test]
    fn kinetic_energy_from_link_twists((m, q, qd, _) in chain_with_bodies()) {
        let n = m.dof();
        let h = 1e-5;
        let frames = |s: f64| {
            let qs: Vec<f64> = q.iter().zip(&qd).map(|(a, b)| a + s * b).collect();
            let mut f = vec![Se3::IDENTITY; n + 1];
            algo::fk_frames(&m, &qs, &mut f).unwrap();
            f
        };
        let (fp, fm) = (frames(h), frames(-h));
        let mut energy = 0.0;
        for b in m.bodies() {
            let k = b.link - 1;
            let t = fm[k].inverse().compose(&fp[k]).log();
            let w: [f64; 3] = std::array::from_fn(|i| t.w[i] / (2.0 * h));
            let v: [f64; 3] = std::array::from_fn(|i| t.v[i] / (2.0 * h));
            let i = &b.inertia;
            let wc = cross(w, i.com);
            let vc = [v[0] + wc[0], v[1] + wc[1], v[2] + wc[2]];
            let iw: [f64; 3] = std::array::from_fn(|r| dot(i.rotational[r], w));
            energy += 0.5 * (i.mass * dot(vc, vc) + dot(w, iw));
        }
        let mq = mat_vec(&mass(&m, &q), &qd);
        let quadratic = 0.5 * dot_n(&qd, &mq);
        prop_assert!((quadratic - energy).abs() <= 1e-7 * energy.max(1.0), "{quadratic} vs {energy}");
    }
}

fn dot_n(a: &[f64], b: &[f64]) -> f64 {
    a.iter().zip(b).map(|(x, y)| x * y).sum()
}
