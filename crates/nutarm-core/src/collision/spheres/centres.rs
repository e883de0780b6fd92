//! The sphere path's scratch for one configuration's certificate (`certify`): the
//! spheres', cells' and balls' centres and motion sums, placed lazily and kept current
//! by a stamp per configuration, and the ball tests an edge still asks.

use super::SphereWorld;
use crate::lie::{Se3, Vec3};

/// The spheres' and balls' centres and motion sums at one configuration, filled
/// lazily (spheres only where a ball test is refined): scratch for the sphere path.
#[derive(Clone, Debug, Default)]
pub(crate) struct Centres {
    /// The configuration's number: a sphere's entry is current where its stamp is.
    pub(super) stamp: u32,
    pub(super) spheres: Vec<Vec3>,
    pub(super) placed: Vec<u32>,
    /// Per sphere, `dof + 1` motion sums (`MotionBound::chain_into`).
    pub(super) chains: Vec<(f64, f64)>,
    pub(super) chained: Vec<u32>,
    pub(super) balls: Vec<Vec3>,
    pub(super) cells: Vec<Vec3>,
    pub(super) cell_placed: Vec<u32>,
    pub(super) ball_chains: Vec<(f64, f64)>,
    pub(super) ball_chained: Vec<u32>,
    /// Ball tests: (step bound, clearance bound, which), and per test the fraction
    /// either way over which its clearance bound stays above the floor.
    pub(super) tests: Vec<(f64, f64, usize)>,
    pub(super) keep: Vec<f64>,
    /// The ball tests still asked on the current edge (`certify`'s `whole`), and
    /// whether they are this edge's (else every test is asked).
    pub(super) live: Vec<usize>,
    pub(super) on_edge: bool,
}

impl Centres {
    /// A new configuration: nothing placed yet but the balls.
    pub(super) fn begin(&mut self, sw: &SphereWorld, frames: &[Se3]) {
        let n = sw.link.len();
        if self.placed.len() != n
            || self.ball_chained.len() != sw.balls.len()
            || self.cell_placed.len() != sw.cells.len()
        {
            self.spheres = vec![[0.0; 3]; n];
            self.placed = vec![0; n];
            self.chained = vec![0; n];
            self.ball_chained = vec![0; sw.balls.len()];
            self.cells = vec![[0.0; 3]; sw.cells.len()];
            self.cell_placed = vec![0; sw.cells.len()];
            self.stamp = 0;
            self.on_edge = false;
        }
        self.stamp = self.stamp.wrapping_add(1);
        if self.stamp == 0 {
            // Wrapped: no entry may look current.
            self.placed.iter_mut().for_each(|p| *p = u32::MAX);
            self.chained.iter_mut().for_each(|p| *p = u32::MAX);
            self.ball_chained.iter_mut().for_each(|p| *p = u32::MAX);
            self.cell_placed.iter_mut().for_each(|p| *p = u32::MAX);
            self.stamp = 1;
        }
        self.balls.clear();
        self.balls
            .extend(sw.balls.iter().map(|b| frames[b.link].act_point(b.local)));
    }

    #[inline]
    pub(super) fn centre(&mut self, sw: &SphereWorld, frames: &[Se3], k: usize) -> Vec3 {
        if self.placed[k] != self.stamp {
            self.placed[k] = self.stamp;
            self.spheres[k] = frames[sw.link[k]].act_point(sw.local[k]);
        }
        self.spheres[k]
    }

    #[inline]
    pub(super) fn cell(&mut self, sw: &SphereWorld, frames: &[Se3], x: usize) -> Vec3 {
        if self.cell_placed[x] != self.stamp {
            self.cell_placed[x] = self.stamp;
            let cell = &sw.cells[x];
            self.cells[x] = frames[cell.link].act_point(cell.local);
        }
        self.cells[x]
    }

    /// A new edge: the next `certify` asks every ball test again.
    pub(crate) fn new_edge(&mut self) {
        self.on_edge = false;
    }

    /// Ball b's motion sums (`dof + 1`: its centre's, widened by its reach), taken
    /// once per configuration and only for balls some test asks about.
    #[inline]
    pub(super) fn ball_chain(
        &mut self,
        sw: &SphereWorld,
        b: usize,
        rows: usize,
        sums: &impl Fn(Vec3, usize, f64, &mut [(f64, f64)]),
    ) -> &[(f64, f64)] {
        let out = &mut self.ball_chains[b * rows..(b + 1) * rows];
        if self.ball_chained[b] != self.stamp {
            self.ball_chained[b] = self.stamp;
            let ball = &sw.balls[b];
            sums(self.balls[b], ball.link, ball.reach, out);
        }
        out
    }

    /// Sphere k's motion sums (its centre's), `dof + 1` of them.
    #[inline]
    pub(super) fn chain(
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
