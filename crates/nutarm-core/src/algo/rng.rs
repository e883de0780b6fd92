//! The crate's one random number generator: SplitMix64, small, seeded and reproducible
//! on every platform (IK restarts, benchmarks and tests draw from it), and the one way
//! to draw a random configuration of a chain.

use crate::model::Model;

/// SplitMix64 (Steele, Lea and Flood 2014): 64 bits of state, one multiply-xorshift
/// mix per draw.
///
/// ```
/// use nutarm_core::algo::rng::SplitMix64;
/// let mut a = SplitMix64::new(7);
/// let mut b = SplitMix64::new(7);
/// let x = a.next_f64();
/// assert!((0.0..1.0).contains(&x) && x == b.next_f64());
/// ```
#[derive(Clone, Debug)]
pub struct SplitMix64(u64);

impl SplitMix64 {
    pub fn new(seed: u64) -> SplitMix64 {
        SplitMix64(seed)
    }

    /// The next 64 random bits.
    pub fn next_u64(&mut self) -> u64 {
        self.0 = self.0.wrapping_add(0x9E37_79B9_7F4A_7C15);
        let mut z = self.0;
        z = (z ^ (z >> 30)).wrapping_mul(0xBF58_476D_1CE4_E5B9);
        z = (z ^ (z >> 27)).wrapping_mul(0x94D0_49BB_1331_11EB);
        z ^ (z >> 31)
    }

    /// A uniform number in [0, 1), 53 bits.
    pub fn next_f64(&mut self) -> f64 {
        (self.next_u64() >> 11) as f64 / (1u64 << 53) as f64
    }

    /// A uniform number in [lo, hi).
    pub fn uniform(&mut self, lo: f64, hi: f64) -> f64 {
        lo + (hi - lo) * self.next_f64()
    }
}

/// A configuration drawn into `out`: each joint uniform over its `sampling_range` (its
/// limits, or one turn / a stated span where a limit is open), joints in order.
pub fn random_configuration(model: &Model, rng: &mut SplitMix64, out: &mut [f64]) {
    for (o, j) in out.iter_mut().zip(model.joints()) {
        let [lo, hi] = j.sampling_range();
        *o = rng.uniform(lo, hi);
    }
}
