//! The noise streams of a scenario's sources (`docs/noise-streams.md`): every source that
//! draws noise (theoretical, wind, CETI, Hybrid) has its own stream family, named
//! `sources.NAME` and seeded by its `seed` (or the scenario's), so no two sources share a
//! random number; `common_noise = "OTHER"` makes a source draw OTHER's family instead (its
//! seed and name), for a paired comparison. ADE and Iris ADE sources draw nothing: they map
//! their CETI source's record. A study of a source draws that source's realizations.

use crate::schema::{Scenario, Source};
use turb_lti_sim::NoiseSource;

/// The stream name of source `name`: `sources.NAME` (a command's own tag, `gust`, `ceti`,
/// `wind`, `hybrid`, can never be one: `turb gust --common-noise sources.NAME` draws it).
pub fn stream_name(name: &str) -> String {
    format!("sources.{name}")
}

impl Source {
    /// The source's own `seed`, for the kinds that draw noise.
    pub fn seed(&self) -> Option<u64> {
        match self {
            Source::Theoretical(t) => t.seed,
            Source::Wind(w) => w.seed,
            Source::Ceti(c) => c.seed,
            Source::Hybrid(h) => h.seed,
            Source::Field(f) => f.seed,
            Source::Ade(_) | Source::IrisAde(_) => None,
        }
    }

    /// The source whose noise this one draws instead of its own (`common_noise`).
    pub fn common_noise(&self) -> Option<&str> {
        match self {
            Source::Theoretical(t) => t.common_noise.as_deref(),
            Source::Wind(w) => w.common_noise.as_deref(),
            Source::Ceti(c) => c.common_noise.as_deref(),
            Source::Hybrid(h) => h.common_noise.as_deref(),
            Source::Field(f) => f.common_noise.as_deref(),
            Source::Ade(_) | Source::IrisAde(_) => None,
        }
    }

    /// Whether the source draws noise (every kind but the mappings of CETI sources).
    pub fn draws_noise(&self) -> bool {
        !matches!(self, Source::Ade(_) | Source::IrisAde(_))
    }
}

impl Scenario {
    /// The noise source of the source `name`: its own (`sources.NAME`, its seed or the
    /// scenario's), or that of the source its `common_noise` names. `name` must be a source
    /// of the scenario (validated).
    pub fn noise_of(&self, name: &str) -> NoiseSource {
        let src = &self.sources[name];
        let owner = src.common_noise().unwrap_or(name);
        let seed = self.sources[owner].seed().unwrap_or(self.scenario.seed);
        NoiseSource::new(seed, &stream_name(owner))
    }
}
