//! The crate's one seeded random generator and the derivation of independent
//! streams from a master seed. Every random draw — the optimizers' sparks
//! and particles, the plant's current and obstacle motion, the sonar's
//! dropouts, the campaign's scenarios — comes from an [`Rng`] seeded by
//! [`rng_from_seed`] or from the SplitMix64 hash [`splitmix64`]; a
//! stochastic element that must not depend on another gets its own seed from
//! [`stream_seed`]. Nothing here is an equation of the paper (its runs are
//! single); the streams are documented in `docs/plant.md`, "Integration and
//! time", and `docs/campaign.md`.
//!
//! This module imports nothing else of the crate.
//!
//! ```
//! use auv_formation::rng::{rng_from_seed, splitmix64, stream_seed};
//! use rand::RngExt;
//!
//! // SplitMix64's first output from state 0 (the reference value).
//! assert_eq!(splitmix64(0), 0xE220_A839_7B1D_CDAF);
//!
//! // Two streams of one master seed: reproducible, and different.
//! let (current, obstacle) = (stream_seed(7, 1), stream_seed(7, 1 << 32));
//! assert_eq!(current, stream_seed(7, 1));
//! assert_ne!(current, obstacle);
//! let mut a = rng_from_seed(current);
//! let mut b = rng_from_seed(current);
//! assert_eq!(a.random::<u64>(), b.random::<u64>());
//! ```
//!
//! ## References
//! * G. L. Steele, D. Lea, C. H. Flood (2014), "Fast splittable pseudorandom
//!   number generators", OOPSLA 2014 (SplitMix64).
//! * D. Blackman, S. Vigna (2021), "Scrambled linear pseudorandom number
//!   generators", ACM Trans. Math. Softw. 47(4) (xoshiro256++).

/// The random number generator every stochastic part of the crate draws
/// from: seeded by the caller, fast, serializable (so an FMU can save and
/// restore it).
pub type Rng = rand_xoshiro::Xoshiro256PlusPlus;

/// Build an [`Rng`] from a 64-bit seed (the same seed gives the same stream).
pub fn rng_from_seed(seed: u64) -> Rng {
    use rand::SeedableRng;
    Rng::seed_from_u64(seed)
}

/// SplitMix64's increment γ = ⌊2⁶⁴/φ⌋ (φ the golden ratio), odd.
pub const GOLDEN_GAMMA: u64 = 0x9E37_79B9_7F4A_7C15;

/// The output of SplitMix64 for state `z`: `z + γ` ([`GOLDEN_GAMMA`]) passed
/// through the generator's finalizer (two xor-shift-multiply rounds and a
/// final xor-shift). The n-th output of a SplitMix64 generator started at
/// `s` is `splitmix64(s + (n − 1)·γ)`; as a hash it is a bijection of `u64`.
#[inline]
pub fn splitmix64(z: u64) -> u64 {
    let mut z = z.wrapping_add(GOLDEN_GAMMA);
    z = (z ^ (z >> 30)).wrapping_mul(0xBF58_476D_1CE4_E5B9);
    z = (z ^ (z >> 27)).wrapping_mul(0x94D0_49BB_1331_11EB);
    z ^ (z >> 31)
}

/// The seed of random stream `stream` of master seed `seed`: the SplitMix64
/// hash of the seed xored with the hash of the (offset) stream index,
/// `splitmix64(seed ^ splitmix64(stream + 0x5E_ED0F_0CEA))`.
///
/// Different stream indices give seeds that are, for any practical purpose,
/// unrelated, so the stochastic elements of one run (the current, each
/// obstacle, the sonar dropouts, the campaign's scenarios) draw independent
/// streams, and adding one element does not shift the draws of another. The
/// streams the plant uses are its `STREAM_*` constants.
#[inline]
pub fn stream_seed(seed: u64, stream: u64) -> u64 {
    splitmix64(seed ^ splitmix64(stream.wrapping_add(0x005E_ED0F_0CEA)))
}

#[cfg(test)]
mod tests {
    use super::*;
    use rand::RngExt;

    /// Values of the hashes as the plant (`splitmix`, `stream_seed`) and the
    /// optimizer bench (`splitmix`) computed them before they moved here.
    #[test]
    fn splitmix64_known_values() {
        let want = [
            (0, 0xe220_a839_7b1d_cdaf),
            (1, 0x910a_2dec_8902_5cc1),
            (42, 0xbdd7_3226_2feb_6e95),
            (0xDEAD_BEEF, 0x4adf_b90f_68c9_eb9b),
            (u64::MAX, 0xe4d9_7177_1b65_2c20),
        ];
        for (z, w) in want {
            assert_eq!(splitmix64(z), w, "splitmix64({z:#x})");
        }
    }

    #[test]
    fn stream_seed_known_values() {
        let want = [
            ((1, 1), 0xb8f9_7cf1_8d8d_a64b),
            ((1, 1 << 32), 0x3510_78cf_593f_6259),
            ((5, 2), 0x6efa_c842_8be7_ae00),
            ((0, 0), 0x7978_1a33_2fb9_9195),
        ];
        for ((s, k), w) in want {
            assert_eq!(stream_seed(s, k), w, "stream_seed({s}, {k:#x})");
        }
    }

    #[test]
    fn streams_are_reproducible() {
        for (s, k) in [(1, 1), (42, 1 << 32), (u64::MAX, 7)] {
            let mut a = rng_from_seed(stream_seed(s, k));
            let mut b = rng_from_seed(stream_seed(s, k));
            let xa: Vec<u64> = (0..64).map(|_| a.random()).collect();
            let xb: Vec<u64> = (0..64).map(|_| b.random()).collect();
            assert_eq!(xa, xb);
        }
    }

    #[test]
    fn distinct_streams_differ() {
        // seeds: 1000 streams of two master seeds, all different
        let mut seeds: Vec<u64> = (0..2u64)
            .flat_map(|s| (0..1000u64).map(move |k| stream_seed(s, k)))
            .collect();
        seeds.sort_unstable();
        seeds.dedup();
        assert_eq!(seeds.len(), 2000);
        // draws: two neighbouring streams share no leading output
        let mut a = rng_from_seed(stream_seed(1, 1));
        let mut b = rng_from_seed(stream_seed(1, 2));
        let same = (0..1000)
            .filter(|_| a.random::<u64>() == b.random::<u64>())
            .count();
        assert_eq!(same, 0);
    }

    #[test]
    fn splitmix64_is_the_generator_output() {
        // the n-th output from state s is splitmix64(s + (n − 1)γ): the
        // reference sequence from state 0
        let seq: Vec<u64> = (0..3u64)
            .map(|n| splitmix64(n.wrapping_mul(GOLDEN_GAMMA)))
            .collect();
        assert_eq!(
            seq,
            [
                0xe220_a839_7b1d_cdaf,
                0x6e78_9e6a_a1b9_65f4,
                0x06c4_5d18_8009_454f
            ]
        );
    }
}
