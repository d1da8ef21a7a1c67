//! The time grid of a generated record, shared by `turb gust`, `turb ceti`, `turb ade` and
//! `turb hybrid`: `--dt` and `--duration`, `n = round(duration / dt) + 1` samples.

use crate::error::Result;
use clap::Args;
use turb_output::limits::sample_count;

/// `--dt` and `--duration`.
#[derive(Debug, Clone, Args)]
pub struct RecordArgs {
    /// Time step, s
    #[arg(long, allow_hyphen_values = true)]
    pub dt: f64,
    /// Duration, s
    #[arg(long, allow_hyphen_values = true)]
    pub duration: f64,
}

impl RecordArgs {
    /// The number of samples, both options checked finite and > 0 and the count against
    /// the largest a time grid can count.
    pub fn samples(&self) -> Result<usize> {
        Ok(sample_count(self.duration, self.dt, "--duration", "--dt")?)
    }
}
