//! Every batch path, small enough to run under Miri (`./dev miri`), which reports any
//! read of uninitialised memory, out-of-bounds access or data race. The batches write
//! into uninitialised buffers, as they do into new NumPy arrays from Python, and the
//! test then reads every value: a value a batch failed to write is a Miri error. 300 rows take the parallel path (rayon tasks);
//! each row is compared with the single call to 1e-12 (natively they agree exactly;
//! Miri perturbs sin and cos by a few ulps on every call, as platforms may).

use std::mem::MaybeUninit;

use nutarm_core::algo::batch::{self, Rows};
use nutarm_core::algo::ik::rrpr::{batch as cf, RrprGeometry};
use nutarm_core::algo::{self, Frame};
use nutarm_core::build::{nut_arm, NutArmParams};

const ROWS: usize = 300;

/// A buffer nobody has written.
fn fresh(n: usize) -> Vec<MaybeUninit<f64>> {
    vec![MaybeUninit::uninit(); n]
}

/// The values a batch wrote into a `fresh` buffer.
#[allow(unsafe_code)]
fn written(buf: Vec<MaybeUninit<f64>>) -> Vec<f64> {
    // SAFETY: only after a batch returned Ok, which writes every value; if one did
    // not, this read is what Miri reports.
    buf.into_iter()
        .map(|v| unsafe { v.assume_init() })
        .collect()
}

fn close(a: &[f64], b: &[f64], tol: f64) -> bool {
    a.len() == b.len() && a.iter().zip(b).all(|(x, y)| (x - y).abs() <= tol)
}

fn configs() -> Vec<f64> {
    (0..ROWS * 4)
        .map(|k| {
            let t = (k as f64 * 0.618_033_988_75).fract();
            match k % 4 {
                2 => t,              // slider in [0, 1] m
                1 => -1.5 + 3.0 * t, // shoulder inside ±89°
                _ => -3.0 + 6.0 * t, // yaw and elbow inside ±179°
            }
        })
        .collect()
}

#[test]
fn every_batch_matches_its_single_call() {
    let model = nut_arm(&NutArmParams::default()).unwrap();
    let qs = configs();
    let rows = Rows::new(&model, &qs).unwrap();
    let mut poses = fresh(16 * ROWS);
    batch::fk_batch(&model, &rows, poses.as_mut_slice()).unwrap();
    let mut frames = fresh(16 * 5 * ROWS);
    batch::fk_frames_batch(&model, &rows, frames.as_mut_slice()).unwrap();
    let mut jac = fresh(24 * ROWS);
    batch::jacobian_batch(&model, &rows, Frame::World, jac.as_mut_slice()).unwrap();
    let mut tau = fresh(4 * ROWS);
    let w = [0.0, 0.0, 0.0, 0.0, 0.0, -10.0];
    batch::joint_torques_batch(&model, &rows, &w, Frame::World, tau.as_mut_slice()).unwrap();
    let mut grav = fresh(4 * ROWS);
    batch::gravity_torques_batch(&model, &rows, [0.0, 0.0, -9.81], grav.as_mut_slice()).unwrap();
    let mut masses = fresh(9 * ROWS);
    batch::mass_positions_batch(&model, &rows, masses.as_mut_slice()).unwrap();
    let (poses, frames, jac) = (written(poses), written(frames), written(jac));
    let (tau, grav, masses) = (written(tau), written(grav), written(masses));
    for (r, q) in qs.chunks_exact(4).enumerate() {
        let mut m = [0.0; 16];
        algo::fk(&model, q).unwrap().write_matrix(&mut m);
        assert!(close(&poses[16 * r..16 * r + 16], &m, 1e-12));
        assert!(close(&frames[80 * r + 64..80 * r + 80], &m, 1e-12));
        let mut j = [0.0; 24];
        algo::jacobian(&model, q, Frame::World, &mut j).unwrap();
        assert!(close(&jac[24 * r..24 * r + 24], &j, 1e-12));
        let mut t = [0.0; 4];
        algo::joint_torques(&model, q, w, Frame::World, &mut t).unwrap();
        assert!(close(&tau[4 * r..4 * r + 4], &t, 1e-12));
        algo::gravity_torques(&model, q, [0.0, 0.0, -9.81], &mut t).unwrap();
        assert!(close(&grav[4 * r..4 * r + 4], &t, 1e-12));
        // The tool point mass sits at the tool origin.
        assert!((0..3).all(|k| (masses[9 * r + 6 + k] - m[4 * k + 3]).abs() < 1e-12));
    }
    let g = RrprGeometry::from_model(&model).unwrap();
    let points: Vec<f64> = poses
        .chunks_exact(16)
        .flat_map(|m| [m[3], m[7], m[11]])
        .collect();
    let mut out = vec![cf::RowSolution::default(); ROWS];
    cf::closed_form_poses(&g, &poses, &mut out).unwrap();
    for (r, o) in out.iter().enumerate() {
        let single = g
            .solve_pose(
                &nutarm_core::lie::Se3::from_matrix_slice(&poses[16 * r..]),
                None,
            )
            .unwrap();
        assert!(close(&o.q, &single.solution.unwrap().q, 1e-9));
    }
    cf::closed_form_positions(&g, &points, &mut out).unwrap();
    assert!(out.iter().all(|o| o.status == cf::RowStatus::Solved));
    cf::closed_form_with_pitch(&g, &points, &[0.3], &mut out).unwrap();
    assert!(out
        .iter()
        .all(|o| o.q.iter().all(|v| v.is_finite()) || o.status != cf::RowStatus::Solved));
}
