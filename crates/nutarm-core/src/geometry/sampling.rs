//! Automatic disabling of self-collision pairs, as MoveIt's setup assistant does it:
//! sample configurations within the joint limits and drop the link pairs that touch in
//! none of them (they cannot meet) or in all of them (they always do, by construction).
//! A pair that meets only rarely can be missed, so the count is generous and seeded.

use super::robot::{DisabledPair, PairVerdict, RobotGeometry};
use crate::model::{JointKind, Model};

/// The default number of sampled configurations.
pub const SAMPLES: usize = 2000;

/// SplitMix64: a small, good, seedable generator (no dependency for 20 lines).
struct SplitMix(u64);

impl SplitMix {
    fn next_unit(&mut self) -> f64 {
        self.0 = self.0.wrapping_add(0x9E37_79B9_7F4A_7C15);
        let mut z = self.0;
        z = (z ^ (z >> 30)).wrapping_mul(0xBF58_476D_1CE4_E5B9);
        z = (z ^ (z >> 27)).wrapping_mul(0x94D0_49BB_1331_11EB);
        z ^= z >> 31;
        (z >> 11) as f64 / (1u64 << 53) as f64
    }
}

/// The sampling range of a joint: its limits, or one turn / ±1 m where unlimited.
fn range(model: &Model, i: usize) -> [f64; 2] {
    let j = &model.joints()[i];
    let [lo, hi] = j.limits;
    let default = match j.kind {
        JointKind::Prismatic => 1.0,
        _ => std::f64::consts::PI,
    };
    [
        if lo.is_finite() { lo } else { -default },
        if hi.is_finite() { hi } else { default },
    ]
}

impl RobotGeometry {
    /// The geometry with every link pair that never or always touches over `samples`
    /// seeded configurations left out of self-collision (see the module's note).
    pub fn disable_by_sampling(self, model: &Model, samples: usize, seed: u64) -> RobotGeometry {
        let pairs = self.self_pairs().to_vec();
        if pairs.is_empty() || samples == 0 {
            return self;
        }
        let mut rng = SplitMix(seed);
        let mut frames = Vec::new();
        let mut q = vec![0.0; model.dof()];
        // hits[k]: in how many samples shape pair k touched.
        let mut hits = vec![0usize; pairs.len()];
        for _ in 0..samples {
            for (i, qi) in q.iter_mut().enumerate() {
                let [lo, hi] = range(model, i);
                *qi = lo + (hi - lo) * rng.next_unit();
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
