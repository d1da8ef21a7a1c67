//! Seeded, independent noise streams: one PCG stream per (seed, source, realization,
//! channel). The scheme and its derivation are in `docs/noise-streams.md`.
//!
//! A [`NoiseSource`] is the user's seed and the source's identity: the 64-bit SipHash-2-4
//! (keys 0, 0) of its name's UTF-8 bytes, the name being a scenario source's key, or on the
//! command line the command's own tag (`gust`, `field`, `ceti`, `wind`, `hybrid`). The generator of
//! realization `r`, noise channel `c` is `Pcg64::new(state, stream)` where
//!
//! ```text
//! message = "turb-noise-v1" || seed || identity || r || c        (each u64 little-endian)
//! state   = SipHash-2-4-128(keys 0, 0; message || 0x00)
//! stream  = SipHash-2-4-128(keys 0, 0; message || 0x01)
//! ```
//!
//! (the `siphasher` crate; not `std`'s `DefaultHasher`, whose output may change between Rust
//! releases). So the 128-bit state and the 128-bit increment of every generator depend on all
//! four numbers: two different (seed, identity, realization, channel) give unrelated generators
//! (equal only if SipHash-128 collides, about 2^-128 a pair), whatever the two sources, seeds
//! or realizations are. Realization `r` of seed `s` is never realization `r'` of seed `s'`,
//! and a Dryden source and a CETI source of one scenario never share a stream, unless the
//! user asks for it by giving both the same identity (`common_noise`). A realization's
//! numbers do not depend on how many others are drawn or in which thread: lane `k` of a batch
//! is realization `first + k`.

use rand_pcg::Pcg64;
use siphasher::sip::SipHasher24;
use siphasher::sip128::{Hasher128, SipHasher24 as SipHasher24x128};
use std::hash::Hasher;

/// The domain of the messages hashed into generator seeds (format version 1).
const DOMAIN: &[u8] = b"turb-noise-v1";

/// The noise options of everything that draws noise: the seed and, for a paired comparison
/// with common random numbers, the stream to draw instead of one's own (`--seed`,
/// `--common-noise` on the command line; `seed`, `common_noise` in Python).
#[derive(Debug, Clone, Default, PartialEq, Eq)]
#[cfg_attr(feature = "clap", derive(clap::Args))]
pub struct NoiseOptions {
    /// Seed of the noise streams
    #[cfg_attr(feature = "clap", arg(long, default_value_t = 0, allow_hyphen_values = true))]
    pub seed: u64,
    /// Draw the noise of this stream instead of the command's own: another command's tag
    /// (gust, field, field-modes, ceti, wind, hybrid) or a scenario source's sources.NAME, for
    /// a paired comparison with common random numbers [default: the command's tag]
    #[cfg_attr(feature = "clap", arg(long, value_name = "STREAM"))]
    pub common_noise: Option<String>,
}

impl NoiseOptions {
    /// The noise source: the seed and the stream `common_noise` names, or `own` (the tag of
    /// the command or the name of the source that draws).
    pub fn source(&self, own: &str) -> NoiseSource {
        NoiseSource::new(self.seed, self.common_noise.as_deref().unwrap_or(own))
    }
}

/// The identity of a noise source: the seed and the hash of the source's name.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
pub struct NoiseSource {
    /// The user's seed.
    pub seed: u64,
    /// SipHash-2-4 (keys 0, 0) of the source's name.
    pub identity: u64,
}

impl NoiseSource {
    /// The source named `name` (a scenario source's key, or a command's tag) with `seed`.
    pub fn new(seed: u64, name: &str) -> Self {
        Self { seed, identity: identity(name) }
    }

    /// The same source with another seed.
    pub fn with_seed(self, seed: u64) -> Self {
        Self { seed, ..self }
    }

    /// The generator of noise channel `channel` of realization `realization`.
    pub fn channel(&self, realization: u64, channel: u64) -> Pcg64 {
        let mut message = [0u8; DOMAIN.len() + 33];
        message[..DOMAIN.len()].copy_from_slice(DOMAIN);
        let words = [self.seed, self.identity, realization, channel];
        for (i, w) in words.iter().enumerate() {
            let at = DOMAIN.len() + 8 * i;
            message[at..at + 8].copy_from_slice(&w.to_le_bytes());
        }
        let mut half = |tag: u8| {
            *message.last_mut().expect("a tag byte") = tag;
            let mut h = SipHasher24x128::new_with_keys(0, 0);
            h.write(&message);
            h.finish128().as_u128()
        };
        let state = half(0);
        let stream = half(1);
        Pcg64::new(state, stream)
    }
}

/// The identity of a source named `name`: SipHash-2-4 with keys (0, 0) of its UTF-8 bytes.
pub fn identity(name: &str) -> u64 {
    let mut h = SipHasher24::new_with_keys(0, 0);
    h.write(name.as_bytes());
    h.finish()
}

#[cfg(test)]
mod tests {
    use super::*;
    use rand_pcg::rand_core::Rng;

    /// Reference values from an independent implementation of the scheme (SipHash-2-4 and
    /// PCG XSL RR 128/64 written out in Python from their papers, checked against the SipHash
    /// paper's vectors for the key 00..0f: 0x726fdb47dd0e0e31, and the 128-bit
    /// a3817f04ba25a8e6 6df67214c7550293).
    #[test]
    fn the_scheme_equals_an_independent_implementation() {
        assert_eq!(identity(""), 0x1e92_4b9d_7377_00d7);
        assert_eq!(identity("gust"), 0x75ab_7ad0_a1c7_4743);
        let mut g = NoiseSource::new(7, "gust").channel(0, 0);
        let first: Vec<u64> = (0..3).map(|_| g.next_u64()).collect();
        assert_eq!(first, [0xf989_dc60_4b3c_8f4f, 0x1d68_4a4c_b69c_8117, 0xb0ed_e529_740a_5886]);
        let mut h = NoiseSource::new(7, "ceti").channel(3, 2);
        assert_eq!([h.next_u64(), h.next_u64()], [0x6b2e_d3ae_5c4c_292a, 0x2e88_fdd2_6383_5ef0]);
    }

    #[test]
    fn every_part_of_the_key_changes_the_stream() {
        let first = |s: NoiseSource, r: u64, c: u64| s.channel(r, c).next_u64();
        let a = NoiseSource::new(7, "gust");
        let base = first(a, 0, 0);
        assert_eq!(base, first(NoiseSource::new(7, "gust"), 0, 0), "deterministic");
        for other in [
            first(NoiseSource::new(8, "gust"), 0, 0),
            first(NoiseSource::new(7, "ceti"), 0, 0),
            first(a, 1, 0),
            first(a, 0, 1),
            // realization 1 of seed 7 is not realization 0 of seed 8 (the old seed + r scheme)
            first(NoiseSource::new(8, "gust"), 1, 0),
        ] {
            assert_ne!(base, other);
        }
        assert_ne!(first(a, 1, 0), first(NoiseSource::new(8, "gust"), 0, 0));
    }
}
