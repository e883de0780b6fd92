//! Timings of the core on the nut arm: one FK, one space Jacobian, one gravity-torque
//! call, a 100,000-row FK batch (rayon), and IK: one closed-form solve (pose, position
//! with pitch, position alone), one LM solve, and 100,000-row closed-form batches (solves per
//! second). `cargo bench -p nutarm-core` prints the
//! median of several repeats; `cargo test` does not build it. Peers are compared from
//! Python in `benchmarks/`.

mod common;

use common::{median_seconds, REPEATS};
use std::hint::black_box;
use std::time::Duration;

use nutarm_core::algo::ik::rrpr::{batch::RowSolution, RrprGeometry};
use nutarm_core::algo::ik::{self, IkOptions, Target};
use nutarm_core::algo::{self, batch, Frame};
use nutarm_core::build::{nut_arm, NutArmParams};
use nutarm_core::Model;

/// Each repeat runs the call this long at least, so that the clock's resolution is
/// negligible.
const MIN_REPEAT: Duration = Duration::from_millis(100);

/// Deterministic configurations inside the joint limits (a small LCG: no extra crate).
fn configs(model: &Model, rows: usize) -> Vec<f64> {
    let mut state = 0x2545_f491_4f6c_dd1d_u64;
    let mut unit = move || {
        state = state
            .wrapping_mul(6_364_136_223_846_793_005)
            .wrapping_add(1_442_695_040_888_963_407);
        (state >> 11) as f64 / (1u64 << 53) as f64
    };
    let mut q = Vec::with_capacity(rows * model.dof());
    for _ in 0..rows {
        for j in model.joints() {
            let [lo, hi] = j.limits;
            q.push(lo + (hi - lo) * unit());
        }
    }
    q
}

/// Median time of one call of `f` (ns), printed.
fn time(name: &str, f: impl FnMut()) -> f64 {
    let median = median_seconds(MIN_REPEAT, f) * 1e9;
    println!("{name:32} {median:>14.1} ns  (median of {REPEATS})");
    median
}

fn main() {
    let model = nut_arm(&NutArmParams::default()).expect("the built-in arm is valid");
    let q = configs(&model, 1);
    let mut jac = vec![0.0; 6 * model.dof()];
    let mut tau = vec![0.0; model.dof()];
    time("fk", || {
        black_box(algo::fk(&model, black_box(&q)).ok());
    });
    time("jacobian (space)", || {
        black_box(algo::jacobian(&model, black_box(&q), Frame::Space, &mut jac).ok());
    });
    time("gravity torques", || {
        let g = [0.0, 0.0, -9.81];
        black_box(algo::gravity_torques(&model, black_box(&q), g, &mut tau).ok());
    });
    let rows = 100_000;
    let qs = configs(&model, rows);
    let mut out = vec![0.0; 16 * rows];
    time("check 100k rows", || {
        black_box(batch::Rows::new(&model, black_box(&qs)).ok());
    });
    let checked = batch::Rows::new(&model, &qs).expect("configurations within limits");
    time("fk batch, 100k rows", || {
        black_box(batch::fk_batch(&model, black_box(&checked), &mut out).ok());
    });
    batch::fk_batch(&model, &checked, &mut out).expect("FK of checked rows");
    ik_rows(&model, &out);
}

/// IK timings on targets = FK of the configurations (`poses`: row-major 4×4 per row).
fn ik_rows(model: &Model, poses: &[f64]) {
    let g = RrprGeometry::from_model(model).expect("the built-in arm is nut-arm shaped");
    let rows = poses.len() / 16;
    let points: Vec<f64> = poses
        .chunks_exact(16)
        .flat_map(|m| [m[3], m[7], m[11]])
        .collect();
    // The front-plane pitch: the tool x axis (column 0) in the vertical plane through
    // the target, as bench_ik.py computes it.
    let pitches: Vec<f64> = poses
        .chunks_exact(16)
        .map(|m| {
            let (s, c) = m[7].atan2(m[3]).sin_cos();
            m[8].atan2(m[0] * c + m[4] * s)
        })
        .collect();
    let pose0 = nutarm_core::lie::Se3::from_matrix_slice(&poses[..16]);
    let p0 = [points[0], points[1], points[2]];
    time("ik closed form, pose", || {
        black_box(g.solve_pose(black_box(&pose0), None).ok());
    });
    time("ik closed form, position+pitch", || {
        black_box(g.solve_with_pitch(black_box(p0), pitches[0], None).ok());
    });
    time("ik closed form, position family", || {
        black_box(g.family(black_box(p0), None).ok());
    });
    let opts = IkOptions::default();
    time("ik LM, pose", || {
        black_box(ik::solve(model, black_box(&Target::Pose(pose0)), None, &opts).ok());
    });
    let mut out = vec![RowSolution::default(); rows];
    let per_row = |ns: f64| rows as f64 / ns * 1e3;
    let ns = time("ik closed form batch, pose", || {
        black_box(ik::rrpr::batch::closed_form_poses(&g, poses, &mut out).ok());
    });
    println!("{:32} {:>14.3} M solves/s", "", per_row(ns));
    let ns = time("ik closed form batch, pitch", || {
        black_box(ik::rrpr::batch::closed_form_with_pitch(&g, &points, &pitches, &mut out).ok());
    });
    println!("{:32} {:>14.3} M solves/s", "", per_row(ns));
}
