//! The nut arm's dynamics from Rust: the efforts of one motion, its mass matrix, the
//! accelerations back from those efforts, and a batch of 1,000 states.

use nutarm_core::algo::batch::Rows;
use nutarm_core::algo::dynamics::batch::{inverse_dynamics_batch, MotionRows, PerRow};
use nutarm_core::algo::{self, Frame, ToolWrench};
use nutarm_core::build::{nut_arm, NutArmParams};

fn main() -> nutarm_core::Result<()> {
    let arm = nut_arm(&NutArmParams::default())?;
    let g = [0.0, 0.0, -9.81];
    let (q, qd, qdd) = (
        [0.0, 0.8, 0.5, -0.8],
        [0.5, 0.2, 0.1, -0.3],
        [1.0, 0.0, 0.5, 0.0],
    );
    let mut tau = [0.0; 4];
    algo::inverse_dynamics(&arm, &q, &qd, &qdd, g, None, &mut tau)?;
    println!("τ = {tau:?} (N·m, N·m, N, N·m)");
    // Pressing 10 N down at the tool adds Jᵀ F.
    let press = ToolWrench {
        wrench: [0.0, 0.0, 0.0, 0.0, 0.0, -10.0],
        frame: Frame::World,
    };
    let mut pressing = [0.0; 4];
    algo::inverse_dynamics(&arm, &q, &qd, &qdd, g, Some(press), &mut pressing)?;
    println!("τ pressing 10 N down = {pressing:?}");
    let mut m = [0.0; 16];
    algo::mass_matrix(&arm, &q, &mut m)?;
    println!("M = {m:?}");
    let mut back = [0.0; 4];
    algo::forward_dynamics(&arm, &q, &qd, &tau, g, &mut back)?;
    println!("q̈ from τ = {back:?} (was {qdd:?})");
    let qs: Vec<f64> = (0..1000)
        .flat_map(|k| q.map(|x| x * k as f64 / 1000.0))
        .collect();
    let rows = Rows::new(&arm, &qs)?;
    let (rates, accelerations) = (
        PerRow::new("qd", &qd, 4, 1000)?,
        PerRow::new("qdd", &qdd, 4, 1000)?,
    );
    let mut out = vec![0.0; 4000];
    let motion = MotionRows {
        qd: rates,
        qdd: accelerations,
        g,
        wrench: None,
    };
    inverse_dynamics_batch(&arm, &rows, &motion, &mut out)?;
    println!("last of 1,000 rows: {:?}", &out[3996..]);
    Ok(())
}
