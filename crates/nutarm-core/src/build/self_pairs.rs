//! Automatic disabling of self-collision pairs, as MoveIt's setup assistant does it:
//! sample configurations within the joint limits and drop the link pairs that touch in
//! none of them (they cannot meet) or in all of them (they always do, by construction).
//! A pair that meets only rarely can be missed, so the count is generous and seeded.
//!
//! A link pair is settled as soon as the samples show it both touching and apart (it
//! then stays tested whatever the other samples show), so only the pairs that end up
//! disabled are tested in every sample; the verdicts are those of the full count.

use crate::algo::rng::{random_configuration, SplitMix64};
use crate::geometry::{DisabledPair, PairVerdict, RobotGeometry};
use crate::model::Model;

/// The default number of sampled configurations.
pub const SAMPLES: usize = 2000;

/// One link pair under sampling: its shape pairs and what the samples showed.
struct Tally {
    links: [usize; 2],
    /// Indices into the shape pairs.
    members: Vec<usize>,
    /// Per member: in how many samples it touched.
    hits: Vec<usize>,
    /// Per member: whether it was apart in some sample.
    missed: Vec<bool>,
    /// Touching and apart both seen: the pair stays tested.
    settled: bool,
}

impl RobotGeometry {
    /// The geometry with every link pair that never or always touches over `samples`
    /// seeded configurations left out of self-collision (see the module's note).
    pub fn disable_by_sampling(self, model: &Model, samples: usize, seed: u64) -> RobotGeometry {
        let verdicts = self.sampled_verdicts(model, samples, seed, &[]);
        self.with_verdicts(verdicts)
    }

    /// The sampled verdicts of the link pairs still tested, less those in `skip`
    /// (settled by the caller), sorted by link pair. The configurations drawn do not
    /// depend on `skip`, so each pair's verdict is the same with or without it.
    pub(crate) fn sampled_verdicts(
        &self,
        model: &Model,
        samples: usize,
        seed: u64,
        skip: &[[usize; 2]],
    ) -> Vec<DisabledPair> {
        let pairs = self.self_pairs();
        let shapes = self.shapes();
        let link_pair = |&[i, j]: &[usize; 2]| {
            let (a, b) = (shapes[i].link, shapes[j].link);
            [a.min(b), a.max(b)]
        };
        let mut links: Vec<[usize; 2]> = pairs.iter().map(link_pair).collect();
        links.sort_unstable();
        links.dedup();
        links.retain(|l| !skip.contains(l));
        if links.is_empty() || samples == 0 {
            return Vec::new();
        }
        let mut tallies: Vec<Tally> = links
            .into_iter()
            .map(|links| {
                let members: Vec<usize> = (0..pairs.len())
                    .filter(|&k| link_pair(&pairs[k]) == links)
                    .collect();
                Tally {
                    links,
                    hits: vec![0; members.len()],
                    missed: vec![false; members.len()],
                    members,
                    settled: false,
                }
            })
            .collect();
        let mut rng = SplitMix64::new(seed);
        let mut frames = Vec::new();
        let mut q = vec![0.0; model.dof()];
        let mut open = tallies.len();
        for _ in 0..samples {
            // Every sample draws every joint, whether or not pairs remain open.
            random_configuration(model, &mut rng, &mut q);
            if open == 0 {
                continue;
            }
            crate::algo::fk::link_frames(model, &q, &mut frames);
            let placed = self.placed(&frames);
            for t in tallies.iter_mut().filter(|t| !t.settled) {
                for (m, &k) in t.members.iter().enumerate() {
                    let [i, j] = pairs[k];
                    if placed[i].bounds().overlaps(&placed[j].bounds())
                        && placed[i].intersects(&placed[j])
                    {
                        t.hits[m] += 1;
                    } else {
                        t.missed[m] = true;
                    }
                }
                if t.hits.iter().any(|&h| h > 0) && t.missed.iter().all(|&m| m) {
                    t.settled = true;
                    open -= 1;
                }
            }
        }
        // A link pair's verdict comes from its shape pairs together: never if none of
        // them touched, always if one of them touched in every sample.
        tallies
            .into_iter()
            .filter(|t| !t.settled)
            .filter_map(|t| {
                let verdict = if t.hits.iter().all(|&h| h == 0) {
                    PairVerdict::Never
                } else if t.hits.contains(&samples) {
                    PairVerdict::Always
                } else {
                    return None;
                };
                Some(DisabledPair {
                    links: t.links,
                    verdict,
                })
            })
            .collect()
    }
}
