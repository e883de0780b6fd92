//! One configuration's certificate on the sphere path, by branch and bound over the
//! link balls: the least clearance where it matters (at most the walk's floor) and the
//! longest fraction of the edge, either way from here, over which no sphere can reach
//! an obstacle or another sphere (conservative advancement's step).
//!
//! A ball's distance to an obstacle, or to another link's ball, bounds every member
//! sphere's (or sphere pair's) clearance from below, and the ball's motion bound (its
//! centre's levers plus its members' reach) bounds every member centre's motion from
//! above. So each ball test gives a step no member can shorten below; only the tests
//! whose step is shorter than the best one found so far (or whose bound reaches the
//! floor) are refined, through their cells (`cells`), to their spheres. The result is
//! the step every sphere and pair taken exactly would give, from a handful of ball
//! tests and a few spheres per step.
//!
//! Along one edge (the bisection's certificates, `whole`), a ball test whose bound
//! stays above the floor over the whole edge, by its motion bound taken at a checked
//! point, is not asked again at the edge's later points.

use super::centres::Centres;
use super::{dist, SphereWorld};
use crate::lie::{Se3, Vec3};

/// The fraction of the edge over which a point with motion sums (A, R) moves at most
/// m: s A / (1 − s R) ≤ m (`MotionBound::rates`); 0 where m ≤ 0.
#[inline]
fn within(m: f64, (a, r): (f64, f64)) -> f64 {
    if m <= 0.0 {
        0.0
    } else if !m.is_finite() {
        f64::INFINITY
    } else {
        m / (a + m * r)
    }
}

/// Visits the tests `parts` (step bound, clearance bound, which) that could matter:
/// the one with the shortest step bound first, then each whose step bound is below
/// the best step so far or whose clearance bound reaches the floor; the others only
/// lower `least` to their bound. With `stop`, returns as soon as `least` is at most
/// the floor.
#[inline(always)]
fn best_first(
    parts: &[(f64, f64, usize)],
    floor: f64,
    stop: bool,
    mut visit: impl FnMut(usize, &mut f64, &mut f64),
    least: &mut f64,
    step: &mut f64,
) {
    let first = (0..parts.len()).min_by(|&x, &y| parts[x].0.total_cmp(&parts[y].0));
    if let Some(f) = first {
        visit(parts[f].2, least, step);
    }
    for (x, &(t, bound, which)) in parts.iter().enumerate() {
        if stop && *least <= floor {
            return;
        }
        if Some(x) == first {
            continue;
        }
        if t < *step || bound <= floor {
            visit(which, least, step);
        } else {
            *least = least.min(bound);
        }
    }
}

#[inline]
fn minus((a, r): (f64, f64), (b, s): (f64, f64)) -> (f64, f64) {
    (a - b, r - s)
}

impl SphereWorld {
    /// Whether some sphere touches an obstacle or another sphere (a self pair) at the
    /// link frames `frames`: spheres are visited only inside balls that touch
    /// something.
    pub(crate) fn collides(&self, frames: &[Se3], c: &mut Centres) -> bool {
        c.begin(self, frames);
        for (inv, prim) in &self.obstacles {
            for (b, ball) in self.balls.iter().enumerate() {
                if ball.cells.is_empty()
                    || prim.distance(inv.act_point(c.balls[b])) - ball.radius > 0.0
                {
                    continue;
                }
                for &x in &ball.cells {
                    let cell = &self.cells[x];
                    let p = c.cell(self, frames, x);
                    if prim.distance(inv.act_point(p)) - cell.radius > 0.0 {
                        continue;
                    }
                    for &k in &cell.to_scene {
                        let p = c.centre(self, frames, k);
                        if prim.distance(inv.act_point(p)) <= self.radius[k] {
                            return true;
                        }
                    }
                }
            }
        }
        for g in &self.groups {
            let gap = dist(c.balls[g.near], c.balls[g.far]);
            if gap - self.balls[g.near].radius - self.balls[g.far].radius > 0.0 {
                continue;
            }
            for block in &g.blocks {
                let (cf, cn) = (
                    c.cell(self, frames, block.far),
                    c.cell(self, frames, block.near),
                );
                if dist(cf, cn) - self.cells[block.far].radius - self.cells[block.near].radius > 0.0
                {
                    continue;
                }
                for (k, nears) in &block.rows {
                    let ck = c.centre(self, frames, *k);
                    for &j in nears {
                        let cj = c.centre(self, frames, j);
                        if dist(ck, cj) <= self.radius[*k] + self.radius[j] {
                            return true;
                        }
                    }
                }
            }
        }
        false
    }

    /// At the link frames `frames`: (least clearance, step). The least clearance is
    /// exact where it is at most `floor` (else a bound above `floor`); the step is the
    /// fraction of the edge, forward or back, over which no sphere's centre moves more
    /// than its clearance to the scene, nor a self pair's farther centre (relative to
    /// the nearer one's link) more than the pair's clearance: the least over every
    /// sphere and pair asked, exactly as if each were taken. `sums(centre, link,
    /// reach, out)` writes the motion sums of the points within `reach` of a centre on
    /// a link over the first m joints, m = 0 ..= `dof` (`MotionBound::chain_into`).
    ///
    /// `whole`: the fraction of the edge, either way from here, that covers all of it
    /// (max(t, 1 − t) at fraction t), or +∞ for a lone configuration. The motion
    /// bound taken here holds both ways along the edge (it depends on the joints'
    /// |δᵢ| only), so a ball test whose bound stays above `floor` over `whole` (its
    /// members move less than the bound's margin over the floor) reaches neither
    /// contact nor the floor anywhere on this edge: it is dropped from the edge's
    /// later certificates (`Centres::new_edge` starts an edge). Those then leave it
    /// out: their steps can only be longer, and stay safe because the dropped tests
    /// are safe on all of the edge; whether a point is above the floor is unchanged,
    /// since every dropped test stays above it. An edge is refused at its first
    /// point within the floor, so with `whole` finite the certificate stops at the
    /// first clearance found at most `floor` and returns it (not the least, and no
    /// meaningful step).
    pub(crate) fn certify(
        &self,
        frames: &[Se3],
        floor: f64,
        dof: usize,
        sums: impl Fn(Vec3, usize, f64, &mut [(f64, f64)]),
        whole: f64,
        c: &mut Centres,
    ) -> (f64, f64) {
        let rows = dof + 1;
        c.begin(self, frames);
        c.ball_chains.resize(self.balls.len() * rows, (0.0, 0.0));
        // The ball tests: obstacle o and ball b at o · balls + b, then the groups.
        let nb = self.balls.len();
        let scene_tests = self.obstacles.len() * nb;
        // A lone configuration (`whole` infinite) asks every test, whatever an edge
        // before it left.
        if !(c.on_edge && whole.is_finite()) {
            c.live.clear();
            let scene = (0..scene_tests).filter(|&x| !self.balls[x % nb].cells.is_empty());
            c.live
                .extend(scene.chain(scene_tests..scene_tests + self.groups.len()));
        }
        let mut tests = std::mem::take(&mut c.tests);
        let mut keep = std::mem::take(&mut c.keep);
        keep.clear();
        let live = std::mem::take(&mut c.live);
        tests.clear();
        for &which in &live {
            let (bound, rate) = if which < scene_tests {
                let (inv, prim) = &self.obstacles[which / nb];
                let b = which % nb;
                let bound = prim.distance(inv.act_point(c.balls[b])) - self.balls[b].radius;
                (bound, c.ball_chain(self, b, rows, &sums)[dof])
            } else {
                let g = &self.groups[which - scene_tests];
                let (near, far) = (&self.balls[g.near], &self.balls[g.far]);
                let bound = dist(c.balls[g.near], c.balls[g.far]) - near.radius - far.radius;
                // The farther link's ball moves relative to the nearer link.
                let ch = c.ball_chain(self, g.far, rows, &sums);
                (bound, minus(ch[far.link], ch[near.link]))
            };
            tests.push((within(bound, rate), bound, which));
            keep.push(within(bound - floor, rate));
        }
        let (mut least, mut step) = (f64::INFINITY, f64::INFINITY);
        // A ball test is refined cell by cell (a scene test) or by cell pairs (a
        // self group): a cell's bound is below its members' clearances, and its
        // members move no faster than the ball's rate says, so a cell (pair) whose
        // step from that bound is not below the best step found, and whose bound is
        // above the floor, holds nothing that could change the result. The cell with
        // the shortest such step is refined first, so the others meet a real step.
        // A sphere's own motion sums are taken only where its ball's would shorten
        // the step.
        let refine = |which: usize, c: &mut Centres, least: &mut f64, step: &mut f64| {
            if which < scene_tests {
                let (inv, prim) = &self.obstacles[which / nb];
                let b = which % nb;
                let ball_rate = c.ball_chains[b * rows + dof];
                for &x in &self.balls[b].cells {
                    let p = c.cell(self, frames, x);
                    let bound = prim.distance(inv.act_point(p)) - self.cells[x].radius;
                    if bound > floor && within(bound, ball_rate) >= *step {
                        *least = least.min(bound);
                        continue;
                    }
                    for &k in &self.cells[x].to_scene {
                        let p = c.centre(self, frames, k);
                        let d = prim.distance(inv.act_point(p)) - self.radius[k];
                        *least = least.min(d);
                        if within(d, ball_rate) < *step {
                            let rate = c.chain(self, frames, k, rows, &sums)[dof];
                            *step = step.min(within(d, rate));
                        }
                    }
                }
            } else {
                // By cell pairs, then per far sphere against its partners.
                let g = &self.groups[which - scene_tests];
                let base = self.balls[g.near].link;
                let r = g.far * rows;
                let far_link = self.balls[g.far].link;
                let ball_rate = minus(c.ball_chains[r + far_link], c.ball_chains[r + base]);
                for block in &g.blocks {
                    let cf = c.cell(self, frames, block.far);
                    let cn = c.cell(self, frames, block.near);
                    let (rf, rn) = (self.cells[block.far].radius, self.cells[block.near].radius);
                    let bound = dist(cf, cn) - rf - rn;
                    if bound > floor && within(bound, ball_rate) >= *step {
                        *least = least.min(bound);
                        continue;
                    }
                    for (k, nears) in &block.rows {
                        let ck = c.centre(self, frames, *k);
                        let mut d = f64::INFINITY;
                        for &j in nears {
                            let cj = c.centre(self, frames, j);
                            d = d.min(dist(ck, cj) - self.radius[j]);
                        }
                        let d = d - self.radius[*k];
                        *least = least.min(d);
                        if within(d, ball_rate) < *step {
                            let ch = c.chain(self, frames, *k, rows, &sums);
                            *step = step.min(within(d, minus(ch[far_link], ch[base])));
                        }
                    }
                }
            }
        };
        // The shortest ball step first: its spheres usually set the step, so few
        // other tests remain below it.
        let on_edge = whole.is_finite();
        let visit = |x, l: &mut f64, st: &mut f64| refine(x, c, l, st);
        best_first(&tests, floor, on_edge, visit, &mut least, &mut step);
        c.live = live;
        c.on_edge = on_edge;
        if on_edge {
            c.live.clear();
            let kept = tests.iter().zip(&keep).filter(|(_, &k)| k <= whole);
            c.live.extend(kept.map(|(t, _)| t.2));
        }
        c.tests = tests;
        c.keep = keep;
        (least, step)
    }
}
