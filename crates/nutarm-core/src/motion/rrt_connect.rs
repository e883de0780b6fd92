//! RRT-Connect (Kuffner & LaValle 2000): two trees, rooted at the start and the goal,
//! grow toward random samples in turn; each new node pulls the other tree toward it
//! greedily, and the plan is found when they meet. Distances are the motion bound's
//! (metres of the furthest-moving point), so a step means the same Cartesian motion
//! whichever joint makes it.

use super::edge::{Clearances, EdgeChecker};
use super::lerp;
use crate::algo::rng::SplitMix64;

pub(crate) struct Tree {
    nodes: Vec<Vec<f64>>,
    /// The nodes scaled by the motion bound's weights, one after another: the
    /// bound's distance is their L1 distance, scanned contiguously (`nearest`).
    scaled: Vec<f64>,
    /// `nearest`'s query, scaled.
    query: Vec<f64>,
    parent: Vec<usize>,
    /// Each node's dynamic-domain radius (m of the motion bound; +∞ until a step
    /// from it is blocked).
    radius: Vec<f64>,
    /// Whether a blocked step keeps its free part (`PlanOptions::keep_blocked_part`).
    keep_blocked: bool,
    /// Each node's clearance bounds, as the walk that placed it left them (the roots:
    /// unknown), so that walks from it start there.
    clear: Vec<Option<Clearances>>,
}

enum Growth {
    Trapped,
    Advanced(usize),
    Reached(usize),
}

impl Tree {
    fn new(check: &EdgeChecker<'_>, root: Vec<f64>, keep_blocked: bool) -> Self {
        let w = check.bound.weights();
        Tree {
            keep_blocked,
            scaled: root.iter().zip(w).map(|(x, w)| x * w).collect(),
            query: Vec::new(),
            nodes: vec![root],
            parent: vec![0],
            radius: vec![f64::INFINITY],
            clear: vec![None],
        }
    }

    /// The nearest node to `q` and its distance (the motion bound's sweep).
    fn nearest(&mut self, check: &EdgeChecker<'_>, q: &[f64]) -> (usize, f64) {
        let w = check.bound.weights();
        self.query.clear();
        self.query.extend(q.iter().zip(w).map(|(x, w)| x * w));
        let mut best = (0, f64::INFINITY);
        for (i, n) in self.scaled.chunks_exact(q.len()).enumerate() {
            let d: f64 = n.iter().zip(&self.query).map(|(x, y)| (x - y).abs()).sum();
            if d < best.1 {
                best = (i, d);
            }
        }
        best
    }

    /// One step of at most `step` from the nearest node toward `target`.
    fn extend(&mut self, check: &EdgeChecker<'_>, target: &[f64], step: f64) -> Growth {
        let (near, _) = self.nearest(check, target);
        self.extend_from(check, near, target, step, None)
    }

    /// One step of at most `step` from node `near` toward `target`; with `domain`
    /// (dynamic domains on), a blocked step sets the node's radius to it and a free
    /// one grows it.
    fn extend_from(
        &mut self,
        check: &EdgeChecker<'_>,
        near: usize,
        target: &[f64],
        step: f64,
        domain: Option<f64>,
    ) -> Growth {
        let from = &self.nodes[near];
        let d = check.bound.sweep(from, target);
        let (new, reached) = if d <= step {
            (target.to_vec(), true)
        } else {
            (lerp(from, target, step / d), false)
        };
        // A blocked step keeps its free part (as OMPL's RRTConnect keeps the last valid
        // state): in a narrow passage the trees creep along the walls instead of
        // waiting for a sample that points down the passage. Without (`keep_blocked`
        // off, as VAMP), the step is only asked whether it is free (`clear`), which
        // refutes most blocked steps in a few checks.
        let walked = if self.keep_blocked {
            let (reach, clear) = check.walk(from, &new, self.clear[near].as_ref());
            (reach, Some(clear))
        } else {
            match check.clear(from, &new, self.clear[near].as_ref()) {
                Some(clear) => (1.0, Some(clear)),
                None => (0.0, None),
            }
        };
        let (new, reached, clear) = match walked {
            (reach, Some(clear)) if reach >= 1.0 => {
                if domain.is_some() {
                    self.radius[near] *= 1.0 + DOMAIN_GROWTH;
                }
                (new, reached, clear)
            }
            (reach, clear) => {
                // Blocked: samples far beyond here mostly point into the wall.
                if let Some(r) = domain {
                    self.radius[near] = r;
                }
                match clear {
                    Some(c) if self.keep_blocked && reach * d.min(step) > check.resolution() => {
                        (lerp(from, &new, reach), false, c)
                    }
                    _ => return Growth::Trapped,
                }
            }
        };
        let w = check.bound.weights();
        self.scaled.extend(new.iter().zip(w).map(|(x, w)| x * w));
        self.nodes.push(new);
        self.parent.push(near);
        self.radius.push(f64::INFINITY);
        self.clear.push(Some(clear));
        let i = self.nodes.len() - 1;
        if reached {
            Growth::Reached(i)
        } else {
            Growth::Advanced(i)
        }
    }

    /// Steps toward `target` until it is reached or blocked. After the first step the
    /// newest node is the nearest to the target (each step heads straight for it), so
    /// the tree is searched once.
    fn connect(&mut self, check: &EdgeChecker<'_>, target: &[f64], step: f64) -> Growth {
        let mut growth = self.extend(check, target, step);
        while let Growth::Advanced(i) = growth {
            growth = self.extend_from(check, i, target, step, None);
        }
        growth
    }

    /// The nodes from `i` back to the root.
    fn branch(&self, mut i: usize) -> Vec<Vec<f64>> {
        let mut out = vec![self.nodes[i].clone()];
        while i != 0 {
            i = self.parent[i];
            out.push(self.nodes[i].clone());
        }
        out
    }

    pub(crate) fn len(&self) -> usize {
        self.nodes.len()
    }
}

/// A free step from a node grows its dynamic-domain radius by this fraction (Yershova
/// et al.'s α; VAMP's default is 10⁻⁴, which leaves it all but fixed).
const DOMAIN_GROWTH: f64 = 1e-4;

/// How the trees sample (`PlanOptions`' sampling fields).
#[derive(Clone, Copy, Debug)]
pub(crate) struct Sampling {
    pub step: f64,
    /// Every other sample of each tree moves one joint of a random node.
    pub single_joint: bool,
    /// Dynamic domains with this radius (m): a sample farther from its nearest node
    /// than the node's radius is drawn again (at most `REDRAWS` times).
    pub dynamic_domain: Option<f64>,
    pub keep_blocked: bool,
}

/// The most draws for one dynamic-domain sample before the last is taken anyway.
const REDRAWS: usize = 100;

/// What a search ended with: a path (start first) or nothing, with its effort.
pub(crate) struct Search {
    pub path: Option<Vec<Vec<f64>>>,
    pub iterations: usize,
    pub nodes: usize,
}

/// Grows the two trees for at most `max_iterations` samples or until `out_of_time`.
pub(crate) fn rrt_connect(
    check: &EdgeChecker<'_>,
    start: &[f64],
    goal: &[f64],
    sampling: Sampling,
    max_iterations: usize,
    rng: &mut SplitMix64,
    out_of_time: impl Fn() -> bool,
) -> Search {
    let limits: Vec<[f64; 2]> = check.model.joints().iter().map(|j| j.limits).collect();
    let keep = sampling.keep_blocked;
    let mut trees = [
        Tree::new(check, start.to_vec(), keep),
        Tree::new(check, goal.to_vec(), keep),
    ];
    let mut sample = vec![0.0; start.len()];
    for it in 0..max_iterations {
        if out_of_time() {
            return Search {
                path: None,
                iterations: it,
                nodes: trees[0].len() + trees[1].len(),
            };
        }
        // Tree 0 grows toward the sample on even iterations, tree 1 on odd ones.
        let (a, b) = if it % 2 == 0 { (0, 1) } else { (1, 0) };
        let range = |j: usize| {
            let [lo, hi] = limits[j];
            // Unlimited joints sample one turn, which covers every posture.
            if lo.is_finite() && hi.is_finite() {
                (lo, hi)
            } else {
                (-std::f64::consts::PI, std::f64::consts::PI)
            }
        };
        // Some samples of a tree move one joint of one of its nodes: a pocket (the
        // nut arm at home under the shelf) is often left by a sequence of
        // single-joint moves (yaw between the legs, pitch up, fold the elbow down)
        // that full-space samples point along only by chance. On a 7-joint arm
        // among shelves they mostly waste iterations (`PlanOptions::single_joint`).
        let step = sampling.step;
        let growth = if sampling.single_joint && (it / 2) % 2 == 1 {
            let from = (rng.next_u64() % trees[a].len() as u64) as usize;
            sample.copy_from_slice(&trees[a].nodes[from]);
            let j = (rng.next_u64() % sample.len() as u64) as usize;
            let (lo, hi) = range(j);
            sample[j] = rng.uniform(lo, hi);
            trees[a].extend_from(check, from, &sample, step, None)
        } else {
            let mut near = (0, 0.0);
            for _ in 0..REDRAWS {
                for (j, x) in sample.iter_mut().enumerate() {
                    let (lo, hi) = range(j);
                    *x = rng.uniform(lo, hi);
                }
                near = trees[a].nearest(check, &sample);
                if near.1 <= trees[a].radius[near.0] {
                    break;
                }
            }
            trees[a].extend_from(check, near.0, &sample, step, sampling.dynamic_domain)
        };
        let new = match growth {
            Growth::Trapped => continue,
            Growth::Advanced(i) | Growth::Reached(i) => i,
        };
        let target = trees[a].nodes[new].clone();
        if let Growth::Reached(j) = trees[b].connect(check, &target, step) {
            let (from_start, from_goal) = if a == 0 { (new, j) } else { (j, new) };
            let mut path = trees[0].branch(from_start);
            path.reverse();
            // The meeting node is the last of the start branch and the first of the goal's.
            path.extend(trees[1].branch(from_goal).into_iter().skip(1));
            return Search {
                path: Some(path),
                iterations: it + 1,
                nodes: trees[0].len() + trees[1].len(),
            };
        }
    }
    Search {
        path: None,
        iterations: max_iterations,
        nodes: trees[0].len() + trees[1].len(),
    }
}
