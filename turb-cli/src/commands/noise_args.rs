//! The noise options every command that draws noise shares: `--seed` and `--common-noise`.
//! Each command draws its own stream family by default (`gust`, `ceti`, `wind`, `hybrid`;
//! `docs/noise-streams.md`), so two commands given one seed are independent;
//! `--common-noise STREAM` draws another's (a command's tag, or a scenario source's
//! `sources.NAME`) for a paired comparison.

use clap::Args;
use turb_lti_sim::NoiseSource;

/// `--seed` and `--common-noise`.
#[derive(Debug, Clone, Args)]
pub struct NoiseArgs {
    /// Seed of the noise streams
    #[arg(long, default_value_t = 0, allow_hyphen_values = true)]
    pub seed: u64,
    /// Draw the noise of this stream instead of the command's own: another command's tag
    /// (gust, ceti, wind, hybrid) or a scenario source's sources.NAME, for a paired comparison
    /// with common random numbers [default: the command's tag]
    #[arg(long, value_name = "STREAM")]
    pub common_noise: Option<String>,
}

impl NoiseArgs {
    /// The noise source: the seed and the stream `--common-noise` names, or `own`.
    pub fn source(&self, own: &str) -> NoiseSource {
        NoiseSource::new(self.seed, self.common_noise.as_deref().unwrap_or(own))
    }
}
