//! Automatic disabling of self-collision pairs, as MoveIt's setup assistant does it:
//! sample configurations within the joint limits and drop the link pairs that touch in
//! none of them (they cannot meet) or in all of them (they always do, by construction).
//! A pair that meets only rarely can be missed, so the count is generous and seeded.

use super::robot::{DisabledPair, PairVerdict, RobotGeometry};
use crate::algo::rng::SplitMix64;
use crate::model::Model;

/// The default number of sampled configurations.
pub const SAMPLES: usize = 2000;

impl RobotGeometry {
    /// The geometry with every link pair that never or always touches over `samples`
    /// seeded configurations left out of self-collision (see the module's note).
    pub fn disable_by_sampling(self, model: &Model, samples: usize, seed: u64) -> RobotGeometry {
        let pairs = self.self_pairs().to_vec();
        if pairs.is_empty() || samples == 0 {
            return self;
        }
        let mut rng = SplitMix64::new(seed);
        let mut frames = Vec::new();
        let mut q = vec![0.0; model.dof()];
        // hits[k]: in how many samples shape pair k touched.
        let mut hits = vec![0usize; pairs.len()];
        for _ in 0..samples {
            for (qi, joint) in q.iter_mut().zip(model.joints()) {
                let [lo, hi] = joint.sampling_range();
                *qi = lo + (hi - lo) * rng.next_f64();
            }
            let placed = self.placed(model, &q, &mut frames);
            for (k, &[i, j]) in pairs.iter().enumerate() {
                if placed[i].bounds().overlaps(&placed[j].bounds())
                    && placed[i].intersects(&placed[j])
                {
                    hits[k] += 1;
                }
            }
        }
        // A link pair's verdict comes from its shape pairs together: never if none of
        // them touched, always if one of them touched in every sample.
        let shapes = self.shapes();
        let mut link_pairs: Vec<[usize; 2]> = pairs
            .iter()
            .map(|&[i, j]| {
                let (a, b) = (shapes[i].link, shapes[j].link);
                [a.min(b), a.max(b)]
            })
            .collect();
        link_pairs.sort_unstable();
        link_pairs.dedup();
        let mut verdicts = Vec::new();
        for links in link_pairs {
            let members: Vec<usize> = (0..pairs.len())
                .filter(|&k| {
                    let (a, b) = (shapes[pairs[k][0]].link, shapes[pairs[k][1]].link);
                    [a.min(b), a.max(b)] == links
                })
                .collect();
            let total: usize = members.iter().map(|&k| hits[k]).sum();
            let verdict = if total == 0 {
                Some(PairVerdict::Never)
            } else if members.iter().any(|&k| hits[k] == samples) {
                Some(PairVerdict::Always)
            } else {
                None
            };
            if let Some(verdict) = verdict {
                verdicts.push(DisabledPair { links, verdict });
            }
        }
        self.with_verdicts(verdicts)
    }
}
