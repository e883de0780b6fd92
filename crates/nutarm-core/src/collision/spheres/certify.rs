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
//! floor) are refined to their spheres. The result is the step every sphere and pair
//! taken exactly would give, from a handful of ball tests and a few spheres per step.

use super::{dist, SphereWorld};
use crate::lie::{Se3, Vec3};

/// The spheres' and balls' centres and motion sums at one configuration, filled
/// lazily (spheres only where a ball test is refined): scratch for the sphere path.
#[derive(Clone, Debug, Default)]
pub(crate) struct Centres {
    /// The configuration's number: a sphere's entry is current where its stamp is.
    stamp: u32,
    spheres: Vec<Vec3>,
    placed: Vec<u32>,
    /// Per sphere, `dof + 1` motion sums (`MotionBound::chain_into`).
    chains: Vec<(f64, f64)>,
    chained: Vec<u32>,
    balls: Vec<Vec3>,
    ball_chains: Vec<(f64, f64)>,
    /// Ball tests: (step bound, clearance bound, which).
    tests: Vec<(f64, f64, usize)>,
}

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

#[inline]
fn minus((a, r): (f64, f64), (b, s): (f64, f64)) -> (f64, f64) {
    (a - b, r - s)
}

impl Centres {
    /// A new configuration: nothing placed yet but the balls.
    fn begin(&mut self, sw: &SphereWorld, frames: &[Se3]) {
        let n = sw.link.len();
        if self.placed.len() != n {
            self.spheres = vec![[0.0; 3]; n];
            self.placed = vec![0; n];
            self.chained = vec![0; n];
            self.stamp = 0;
        }
        self.stamp = self.stamp.wrapping_add(1);
        if self.stamp == 0 {
            // Wrapped: no entry may look current.
            self.placed.iter_mut().for_each(|p| *p = u32::MAX);
            self.chained.iter_mut().for_each(|p| *p = u32::MAX);
            self.stamp = 1;
        }
        self.balls.clear();
        self.balls
            .extend(sw.balls.iter().map(|b| frames[b.link].act_point(b.local)));
    }

    #[inline]
    fn centre(&mut self, sw: &SphereWorld, frames: &[Se3], k: usize) -> Vec3 {
        if self.placed[k] != self.stamp {
            self.placed[k] = self.stamp;
            self.spheres[k] = frames[sw.link[k]].act_point(sw.local[k]);
        }
        self.spheres[k]
    }

    /// Sphere k's motion sums (its centre's), `dof + 1` of them.
    #[inline]
    fn chain(
        &mut self,
        sw: &SphereWorld,
        frames: &[Se3],
        k: usize,
        rows: usize,
        sums: &impl Fn(Vec3, usize, f64, &mut [(f64, f64)]),
    ) -> &[(f64, f64)] {
        if self.chains.len() != sw.link.len() * rows {
            self.chains = vec![(0.0, 0.0); sw.link.len() * rows];
        }
        if self.chained[k] != self.stamp {
            self.chained[k] = self.stamp;
            let c = self.centre(sw, frames, k);
            sums(
                c,
                sw.link[k],
                0.0,
                &mut self.chains[k * rows..(k + 1) * rows],
            );
        }
        &self.chains[k * rows..(k + 1) * rows]
    }
}

impl SphereWorld {
    /// Whether some sphere touches an obstacle or another sphere (a self pair) at the
    /// link frames `frames`: spheres are visited only inside balls that touch
    /// something.
    pub(crate) fn collides(&self, frames: &[Se3], c: &mut Centres) -> bool {
        c.begin(self, frames);
        for (inv, prim) in &self.obstacles {
            for (b, ball) in self.balls.iter().enumerate() {
                if ball.members.is_empty()
                    || prim.distance(inv.act_point(c.balls[b])) - ball.radius > 0.0
                {
                    continue;
                }
                for &k in &ball.members {
                    let p = c.centre(self, frames, k);
                    if prim.distance(inv.act_point(p)) <= self.radius[k] {
                        return true;
                    }
                }
            }
        }
        for g in &self.groups {
            let near = &self.balls[g.near];
            let gap = dist(c.balls[g.near], c.balls[g.far]);
            if gap - near.radius - self.balls[g.far].radius > 0.0 {
                continue;
            }
            for (k, nears) in &g.rows {
                let ck = c.centre(self, frames, *k);
                if dist(ck, c.balls[g.near]) - near.radius > self.radius[*k] {
                    continue;
                }
                for &j in nears {
                    let cj = c.centre(self, frames, j);
                    if dist(ck, cj) <= self.radius[*k] + self.radius[j] {
                        return true;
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
    /// sphere and pair, exactly as if each were taken. `sums(centre, link, reach,
    /// out)` writes the motion sums of the points within `reach` of a centre on a
    /// link over the first m joints, m = 0 ..= `dof` (`MotionBound::chain_into`).
    pub(crate) fn certify(
        &self,
        frames: &[Se3],
        floor: f64,
        dof: usize,
        sums: impl Fn(Vec3, usize, f64, &mut [(f64, f64)]),
        c: &mut Centres,
    ) -> (f64, f64) {
        let rows = dof + 1;
        c.begin(self, frames);
        c.ball_chains.resize(self.balls.len() * rows, (0.0, 0.0));
        for (b, ball) in self.balls.iter().enumerate() {
            let out = &mut c.ball_chains[b * rows..(b + 1) * rows];
            sums(c.balls[b], ball.link, ball.reach, out);
        }
        // The ball tests: obstacle o and ball b at o · balls + b, then the groups.
        let nb = self.balls.len();
        let mut tests = std::mem::take(&mut c.tests);
        tests.clear();
        for (o, (inv, prim)) in self.obstacles.iter().enumerate() {
            for (b, ball) in self.balls.iter().enumerate() {
                if ball.members.is_empty() {
                    continue;
                }
                let bound = prim.distance(inv.act_point(c.balls[b])) - ball.radius;
                let rate = c.ball_chains[b * rows + dof];
                tests.push((within(bound, rate), bound, o * nb + b));
            }
        }
        let scene_tests = self.obstacles.len() * nb;
        for (x, g) in self.groups.iter().enumerate() {
            let (near, far) = (&self.balls[g.near], &self.balls[g.far]);
            let bound = dist(c.balls[g.near], c.balls[g.far]) - near.radius - far.radius;
            // The farther link's ball moves relative to the nearer link.
            let r = g.far * rows;
            let rate = minus(c.ball_chains[r + far.link], c.ball_chains[r + near.link]);
            tests.push((within(bound, rate), bound, scene_tests + x));
        }
        let (mut least, mut step) = (f64::INFINITY, f64::INFINITY);
        // A sphere's own motion sums are taken only where its ball's (which bound
        // them) would shorten the step.
        let refine = |which: usize, c: &mut Centres, least: &mut f64, step: &mut f64| {
            if which < scene_tests {
                let (inv, prim) = &self.obstacles[which / nb];
                let b = which % nb;
                let ball_rate = c.ball_chains[b * rows + dof];
                for &k in &self.balls[b].members {
                    let p = c.centre(self, frames, k);
                    let d = prim.distance(inv.act_point(p)) - self.radius[k];
                    *least = least.min(d);
                    if within(d, ball_rate) < *step {
                        let rate = c.chain(self, frames, k, rows, &sums)[dof];
                        *step = step.min(within(d, rate));
                    }
                }
            } else {
                // Each far sphere against the near ball first, then its partners.
                let g = &self.groups[which - scene_tests];
                let (near, base) = (&self.balls[g.near], self.balls[g.near].link);
                let r = g.far * rows;
                let far_link = self.balls[g.far].link;
                let ball_rate = minus(c.ball_chains[r + far_link], c.ball_chains[r + base]);
                for (k, nears) in &g.rows {
                    let ck = c.centre(self, frames, *k);
                    let bound = dist(ck, c.balls[g.near]) - near.radius - self.radius[*k];
                    if bound > floor && within(bound, ball_rate) >= *step {
                        *least = least.min(bound);
                        continue;
                    }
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
        };
        // The shortest ball step first: its spheres usually set the step, so few
        // other tests remain below it.
        let first = (0..tests.len()).min_by(|&x, &y| tests[x].0.total_cmp(&tests[y].0));
        if let Some(f) = first {
            refine(tests[f].2, c, &mut least, &mut step);
        }
        for (x, &(t, bound, which)) in tests.iter().enumerate() {
            if Some(x) == first {
                continue;
            }
            if t < step || bound <= floor {
                refine(which, c, &mut least, &mut step);
            } else {
                least = least.min(bound);
            }
        }
        c.tests = tests;
        (least, step)
    }
}
