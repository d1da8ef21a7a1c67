//! Welch options shared by `turb psd` and `turb coherence` (defaults: scipy.signal.welch).

use crate::error::{CliError, Result};
use clap::Args;
use turb_analysis::{Average, Detrend, Scaling, WelchParams, WelchSizes, Window};
use turb_output::Table;
use turb_output::limits::{Limits, quoted};

/// Welch options.
#[derive(Debug, Clone, Args)]
pub struct WelchArgs {
    /// Sampling frequency in Hz [default: 1 / (time step) of the `time` column]
    #[arg(long, allow_hyphen_values = true)]
    pub fs: Option<f64>,
    /// Samples per segment
    #[arg(long, default_value_t = 256, allow_hyphen_values = true)]
    pub nperseg: usize,
    /// Overlap in samples [default: nperseg / 2]
    #[arg(long, allow_hyphen_values = true)]
    pub noverlap: Option<usize>,
    /// FFT length (zero padding) [default: nperseg]
    #[arg(long, allow_hyphen_values = true)]
    pub nfft: Option<usize>,
    /// Window (periodic Hann, Hamming, Blackman; rectangular boxcar)
    #[arg(long, value_enum, default_value = "hann")]
    pub window: Window,
    /// Detrend per segment: the segment's mean, its least-squares line, or none
    #[arg(long, value_enum, default_value = "constant")]
    pub detrend: Detrend,
    /// Scaling: density (units^2/Hz) or spectrum (units^2)
    #[arg(long, value_enum, default_value = "density")]
    pub scaling: Scaling,
    /// Averaging of segments: mean, or the bias-corrected median
    #[arg(long, value_enum, default_value = "mean")]
    pub average: Average,
}

impl WelchArgs {
    /// Welch parameters; `fs` from the option or from the table's `time` column.
    pub fn params(&self, table: &Table, path: &str) -> Result<WelchParams> {
        let fs = match self.fs {
            Some(fs) => fs,
            None => {
                let t = table.column("time").ok_or_else(|| {
                    CliError::Usage(format!("{path}: no 'time' column; give --fs"))
                })?;
                let dt = turb_lti_sim::lsim::uniform_step(t)
                    .map_err(|e| CliError::Format { path: path.into(), message: e.to_string() })?;
                if dt == 0.0 {
                    return Err(CliError::Usage(format!("{path}: one sample; give --fs")));
                }
                1.0 / dt
            }
        };
        Ok(WelchParams {
            fs_hz: fs,
            window: self.window,
            nperseg: self.nperseg,
            noverlap: self.noverlap,
            nfft: self.nfft,
            detrend: self.detrend,
            scaling: self.scaling,
            average: self.average,
            onesided: true,
        })
    }
}

/// Refuses a Welch estimate of `sizes` whose buffers ([`WelchSizes::memory_bytes`]) and
/// output table (`table_bytes`) are above the cap, before any of them is allocated.
pub fn check_welch_memory(limits: &Limits, sizes: &WelchSizes, table_bytes: f64) -> Result<()> {
    let threads = std::thread::available_parallelism().map_or(1, |t| t.get());
    let bytes = sizes.memory_bytes(threads) + table_bytes;
    let what = format!("the Welch estimate at --nfft {} (--nperseg {})", sizes.nfft, sizes.nperseg);
    let detail = format!("FFT buffers of {threads} threads and the output table as text");
    Ok(limits.check(&what, bytes, &detail)?)
}

/// Looks up a column by name, or says which columns exist.
pub fn column<'a>(table: &'a Table, name: &str, path: &str) -> Result<&'a [f64]> {
    table.column(name).ok_or_else(|| {
        let names: Vec<String> = table.names.iter().map(|n| quoted(n)).collect();
        CliError::Usage(format!(
            "{path}: no column '{}' (columns: {})",
            quoted(name),
            names.join(", ")
        ))
    })
}
