//! Seeded, independent noise streams: one PCG stream per (realization, noise channel).
//!
//! `Pcg64::new(state, stream)` with the state derived from the seed by SplitMix64 and the
//! stream id `realization * 8 + channel`: PCG streams with different increments are
//! distinct sequences, so channels and realizations never share random numbers, and a
//! realization's numbers do not depend on how many others are drawn or in which thread.

use rand_pcg::Pcg64;

fn splitmix64(mut z: u64) -> u64 {
    z = z.wrapping_add(0x9E37_79B9_7F4A_7C15);
    z = (z ^ (z >> 30)).wrapping_mul(0xBF58_476D_1CE4_E5B9);
    z = (z ^ (z >> 27)).wrapping_mul(0x94D0_49BB_1331_11EB);
    z ^ (z >> 31)
}

/// The generator of noise channel `channel` (0..8) of realization `realization`.
pub fn channel_rng(seed: u64, realization: u64, channel: u64) -> Pcg64 {
    let hi = splitmix64(seed);
    let lo = splitmix64(hi ^ seed.rotate_left(17));
    let state = ((hi as u128) << 64) | lo as u128;
    Pcg64::new(state, ((realization as u128) << 3) | channel as u128)
}
