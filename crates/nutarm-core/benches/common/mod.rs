//! What the core's benches share: the median time of one call.

use std::time::{Duration, Instant};

/// Timed runs of each row; the median is reported.
pub const REPEATS: usize = 9;

/// The median seconds per call of `f` over `REPEATS` runs, each run making enough
/// calls to last at least `min_run` (so that the clock's resolution does not matter).
pub fn median_seconds(min_run: Duration, mut f: impl FnMut()) -> f64 {
    let mut calls = 1u32;
    while {
        let start = Instant::now();
        (0..calls).for_each(|_| f());
        start.elapsed() < min_run
    } {
        calls *= 2;
    }
    let mut s: Vec<f64> = (0..REPEATS)
        .map(|_| {
            let start = Instant::now();
            (0..calls).for_each(|_| f());
            start.elapsed().as_secs_f64() / f64::from(calls)
        })
        .collect();
    s.sort_by(f64::total_cmp);
    s[REPEATS / 2]
}
