//! The time grid of a generated record: a step and a duration, `n = round(duration / dt) + 1`
//! samples `t_k = k dt`. The one option set of every command, function and scenario key that
//! generates a record (`--dt`, `--duration` on the command line; `dt`, `duration` in Python).

use crate::limits::grid_samples;
use turb_names::InvalidParameter;

/// The step and the duration of a record, s.
#[derive(Debug, Clone, Copy, PartialEq)]
#[cfg_attr(feature = "clap", derive(clap::Args))]
pub struct RecordOptions {
    /// Time step, s
    #[cfg_attr(feature = "clap", arg(long, allow_hyphen_values = true))]
    pub dt: f64,
    /// Duration, s
    #[cfg_attr(feature = "clap", arg(long, allow_hyphen_values = true))]
    pub duration: f64,
}

impl RecordOptions {
    /// A record of `duration` s at steps of `dt` s.
    pub fn new(dt: f64, duration: f64) -> Self {
        Self { dt, duration }
    }

    /// The number of samples `round(duration / dt) + 1`, both options checked finite and
    /// > 0 and the count against the largest a time grid can count ([`grid_samples`]).
    pub fn samples(&self) -> Result<usize, InvalidParameter> {
        grid_samples(self.duration, self.dt, ("duration", "dt"))
    }
}
