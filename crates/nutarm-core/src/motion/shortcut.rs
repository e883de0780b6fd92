//! Path shortcutting: join two random points of the path by a straight edge wherever
//! that edge is free, dropping what lay between. Points are drawn along the path's
//! length (in the motion bound's metric), so long detours are tried most.

use super::edge::EdgeChecker;
use super::lerp;
use crate::algo::rng::SplitMix64;

/// The point at arc length `s` of `path` (cumulative lengths `cum`) and its segment.
fn point_at(path: &[Vec<f64>], cum: &[f64], s: f64) -> (usize, Vec<f64>) {
    let i = cum.partition_point(|&c| c <= s).clamp(1, path.len() - 1) - 1;
    let len = cum[i + 1] - cum[i];
    let t = if len > 0.0 {
        ((s - cum[i]) / len).clamp(0.0, 1.0)
    } else {
        0.0
    };
    (i, lerp(&path[i], &path[i + 1], t))
}

fn lengths(check: &EdgeChecker<'_>, path: &[Vec<f64>]) -> Vec<f64> {
    let mut cum = vec![0.0];
    for w in path.windows(2) {
        cum.push(cum.last().unwrap() + check.bound.sweep(&w[0], &w[1]));
    }
    cum
}

/// `rounds` shortcut attempts on `path` (its first and last points stay).
pub(crate) fn shortcut(
    check: &EdgeChecker<'_>,
    mut path: Vec<Vec<f64>>,
    rounds: usize,
    rng: &mut SplitMix64,
) -> Vec<Vec<f64>> {
    // The waypoints that see each other go first, then, as OMPL's `reduceVertices`,
    // random shortcuts until as many attempts in a row as the path has waypoints have
    // failed: further tries mostly re-walk the same corners.
    path = drop_redundant(check, path);
    let patience = path.len();
    let mut failed = 0;
    for _ in 0..rounds {
        if path.len() < 3 || failed >= patience {
            break;
        }
        let cum = lengths(check, &path);
        let total = *cum.last().unwrap();
        let (mut s0, mut s1) = (rng.uniform(0.0, total), rng.uniform(0.0, total));
        if s0 > s1 {
            std::mem::swap(&mut s0, &mut s1);
        }
        let (i, a) = point_at(&path, &cum, s0);
        let (j, b) = point_at(&path, &cum, s1);
        if i == j {
            continue; // on one straight segment already
        }
        if !check.edge_free(&a, &b) {
            failed += 1;
        } else {
            failed = 0;
            // path[..=i], a, b, path[j + 1..]: a and b lie on segments i and j.
            let mut next = path[..=i].to_vec();
            next.push(a);
            next.push(b);
            next.extend_from_slice(&path[j + 1..]);
            next.dedup();
            path = next;
        }
    }
    drop_redundant(check, path)
}

/// Removes every waypoint whose neighbours see each other directly.
fn drop_redundant(check: &EdgeChecker<'_>, path: Vec<Vec<f64>>) -> Vec<Vec<f64>> {
    let mut out: Vec<Vec<f64>> = vec![path[0].clone()];
    let mut i = 0;
    while i + 1 < path.len() {
        // The furthest waypoint reachable from out's last point by one free edge.
        let mut j = path.len() - 1;
        while j > i + 1 && !check.edge_free(out.last().unwrap(), &path[j]) {
            j -= 1;
        }
        out.push(path[j].clone());
        i = j;
    }
    out
}
