//! The fastest order of a pass: the open path through every seat that minimises
//! `entry[first] + Σ transfer[a][b] + exit[last]` (the pass's transfer times; the
//! approach, dwell and retract at each nut cost the same in any order). Held–Karp's
//! dynamic programme over subsets: exact, O(2ⁿ n²), so up to `MOST` seats.

use crate::error::{check_count, check_finite, Counted, Error, Result};

/// The most seats the exact search takes (2¹⁶ · 16² ≈ 1.7e7 steps).
pub const MOST: usize = 16;

/// The order (indices into `entry`) that minimises the pass's time, and that time.
/// `transfer[a][b]` is the time from seat a to seat b; `entry[a]` from where the pass
/// starts to seat a; `exit[a]` from seat a to where it ends (zeros for "anywhere").
pub fn fastest_order(
    entry: &[f64],
    transfer: &[Vec<f64>],
    exit: &[f64],
) -> Result<(Vec<usize>, f64)> {
    let n = entry.len();
    if n > MOST {
        return Err(Error::InvalidValue {
            name: "the nuts to order".into(),
            value: n as f64,
            expected: format!("at most {MOST} for the exact search"),
        });
    }
    let per = Counted::OnePer("seat");
    check_count("exit", exit.len(), n, per)?;
    check_count("transfer", transfer.len(), n, per)?;
    check_finite("entry", entry)?;
    check_finite("exit", exit)?;
    for (i, row) in transfer.iter().enumerate() {
        check_count(&format!("transfer[{i}]"), row.len(), n, per)?;
        check_finite(&format!("transfer[{i}]"), row)?;
    }
    if n == 0 {
        return Ok((Vec::new(), 0.0));
    }
    let full = 1usize << n;
    // best[set][last]: the least time to visit `set`, ending at `last` (in set).
    let mut best = vec![f64::INFINITY; full * n];
    let mut from = vec![usize::MAX; full * n];
    for (a, &e) in entry.iter().enumerate() {
        best[(1 << a) * n + a] = e;
    }
    for set in 1..full {
        for last in 0..n {
            let t = best[set * n + last];
            if set & (1 << last) == 0 || !t.is_finite() {
                continue;
            }
            for (next, &step) in transfer[last].iter().enumerate() {
                if set & (1 << next) != 0 {
                    continue;
                }
                let k = (set | 1 << next) * n + next;
                let c = t + step;
                if c < best[k] {
                    best[k] = c;
                    from[k] = last;
                }
            }
        }
    }
    let all = full - 1;
    let (mut last, total) = (0..n)
        .map(|a| (a, best[all * n + a] + exit[a]))
        .min_by(|x, y| x.1.total_cmp(&y.1))
        .expect("n > 0");
    let mut order = vec![last];
    let mut set = all;
    while order.len() < n {
        let prev = from[set * n + last];
        set &= !(1 << last);
        last = prev;
        order.push(last);
    }
    order.reverse();
    Ok((order, total))
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::algo::rng::SplitMix64;

    fn cost(order: &[usize], entry: &[f64], m: &[Vec<f64>], exit: &[f64]) -> f64 {
        let inner: f64 = order.windows(2).map(|w| m[w[0]][w[1]]).sum();
        entry[order[0]] + inner + exit[order[order.len() - 1]]
    }

    fn permutations(n: usize) -> Vec<Vec<usize>> {
        if n == 0 {
            return vec![vec![]];
        }
        let mut out = Vec::new();
        for p in permutations(n - 1) {
            for i in 0..=p.len() {
                let mut q = p.clone();
                q.insert(i, n - 1);
                out.push(q);
            }
        }
        out
    }

    #[test]
    fn equals_exhaustive_search_on_random_matrices() {
        let mut rng = SplitMix64::new(7);
        for n in 1..=7 {
            for _ in 0..5 {
                let mut r = || rng.next_f64() * 3.0;
                let entry: Vec<f64> = (0..n).map(|_| r()).collect();
                let exit: Vec<f64> = (0..n).map(|_| r()).collect();
                let m: Vec<Vec<f64>> = (0..n).map(|_| (0..n).map(|_| r()).collect()).collect();
                let (order, total) = fastest_order(&entry, &m, &exit).unwrap();
                let brute = permutations(n)
                    .iter()
                    .map(|p| cost(p, &entry, &m, &exit))
                    .fold(f64::INFINITY, f64::min);
                assert!((total - brute).abs() < 1e-12, "n = {n}");
                assert!((cost(&order, &entry, &m, &exit) - total).abs() < 1e-12);
                let mut sorted = order.clone();
                sorted.sort_unstable();
                assert_eq!(sorted, (0..n).collect::<Vec<_>>());
            }
        }
    }

    #[test]
    fn bad_matrices_are_refused() {
        let e = fastest_order(&[0.0, 1.0], &[vec![0.0, 1.0]], &[0.0, 0.0]).unwrap_err();
        assert!(e.to_string().contains("transfer has 1 values"), "{e}");
        let nan = vec![vec![0.0, f64::NAN], vec![1.0, 0.0]];
        let e = fastest_order(&[0.0, 1.0], &nan, &[0.0, 0.0]).unwrap_err();
        assert!(e.to_string().contains("transfer[0][1] = NaN"), "{e}");
    }
}
