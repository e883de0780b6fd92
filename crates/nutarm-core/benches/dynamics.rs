//! Timings of the core's dynamics on the nut arm: one inverse dynamics, mass matrix,
//! Coriolis matrix and forward dynamics call, and a 100,000-row inverse-dynamics batch
//! (rayon). `cargo bench -p nutarm-core --bench dynamics` prints medians of several
//! repeats. Peers are compared from Python in `benchmarks/bench_dynamics.py`.

mod common;

use common::{median_seconds, REPEATS};
use std::hint::black_box;
use std::time::Duration;

use nutarm_core::algo::dynamics::batch::{inverse_dynamics_batch, MotionRows, PerRow};
use nutarm_core::algo::{self, batch::Rows};
use nutarm_core::build::{nut_arm, NutArmParams};

const MIN_REPEAT: Duration = Duration::from_millis(100);
const G: [f64; 3] = [0.0, 0.0, -9.81];

/// Median time of one call of `f` (ns), printed.
fn time(name: &str, f: impl FnMut()) {
    let median = median_seconds(MIN_REPEAT, f) * 1e9;
    println!("{name:32} {median:>14.1} ns  (median of {REPEATS})");
}

fn main() {
    let model = nut_arm(&NutArmParams::default()).unwrap();
    let q = [0.3, 0.4, 0.5, -0.6];
    let qd = [0.1, -0.2, 0.3, 0.4];
    let qdd = [1.0, -0.5, 0.2, 0.3];
    let mut out = [0.0; 16];
    time("inverse_dynamics", || {
        algo::inverse_dynamics(&model, &q, &qd, &qdd, G, None, &mut out[..4]).unwrap();
        black_box(&out);
    });
    time("mass_matrix", || {
        algo::mass_matrix(&model, &q, &mut out).unwrap();
        black_box(&out);
    });
    time("coriolis_matrix", || {
        algo::coriolis_matrix(&model, &q, &qd, &mut out).unwrap();
        black_box(&out);
    });
    time("forward_dynamics", || {
        algo::forward_dynamics(&model, &q, &qd, &qdd, G, &mut out[..4]).unwrap();
        black_box(&out);
    });
    let n = 100_000;
    let qs: Vec<f64> = (0..n)
        .flat_map(|k| q.map(|x| x * (k % 7) as f64 / 7.0))
        .collect();
    let rates: Vec<f64> = (0..n).flat_map(|_| qd).collect();
    let mut outs = vec![0.0; 4 * n];
    time("inverse_dynamics ×100,000", || {
        let rows = Rows::new(&model, &qs).unwrap();
        let r = PerRow::new("qd", &rates, 4, n).unwrap();
        let motion = MotionRows {
            qd: r,
            qdd: r,
            g: G,
            wrench: None,
        };
        inverse_dynamics_batch(&model, &rows, &motion, &mut outs).unwrap();
        black_box(&outs);
    });
}
