//! Welch options shared by `turb psd` and `turb coherence` (defaults: scipy.signal.welch).

use crate::error::{CliError, Result};
use clap::{Args, ValueEnum};
use turb_analysis::{Average, Detrend, Scaling, WelchParams, Window};
use turb_output::Table;

/// Window names as on the command line.
#[derive(Debug, Clone, Copy, ValueEnum)]
pub enum WindowArg {
    /// Periodic Hann (default)
    Hann,
    /// Periodic Hamming
    Hamming,
    /// Periodic Blackman
    Blackman,
    /// Rectangular
    Boxcar,
}

/// Detrend names as on the command line.
#[derive(Debug, Clone, Copy, ValueEnum)]
pub enum DetrendArg {
    /// Subtract each segment's mean (default)
    Constant,
    /// Subtract each segment's least-squares line
    Linear,
    /// No detrending
    None,
}

/// Scaling names as on the command line.
#[derive(Debug, Clone, Copy, ValueEnum)]
pub enum ScalingArg {
    /// units^2/Hz (default)
    Density,
    /// units^2
    Spectrum,
}

/// Average names as on the command line.
#[derive(Debug, Clone, Copy, ValueEnum)]
pub enum AverageArg {
    /// Mean of the segment periodograms (default)
    Mean,
    /// Bias-corrected median
    Median,
}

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
    /// Window
    #[arg(long, value_enum, default_value = "hann")]
    pub window: WindowArg,
    /// Detrend per segment
    #[arg(long, value_enum, default_value = "constant")]
    pub detrend: DetrendArg,
    /// Scaling
    #[arg(long, value_enum, default_value = "density")]
    pub scaling: ScalingArg,
    /// Averaging of segments
    #[arg(long, value_enum, default_value = "mean")]
    pub average: AverageArg,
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
            window: match self.window {
                WindowArg::Hann => Window::Hann,
                WindowArg::Hamming => Window::Hamming,
                WindowArg::Blackman => Window::Blackman,
                WindowArg::Boxcar => Window::Boxcar,
            },
            nperseg: self.nperseg,
            noverlap: self.noverlap,
            nfft: self.nfft,
            detrend: match self.detrend {
                DetrendArg::Constant => Detrend::Constant,
                DetrendArg::Linear => Detrend::Linear,
                DetrendArg::None => Detrend::None,
            },
            scaling: match self.scaling {
                ScalingArg::Density => Scaling::Density,
                ScalingArg::Spectrum => Scaling::Spectrum,
            },
            average: match self.average {
                AverageArg::Mean => Average::Mean,
                AverageArg::Median => Average::Median,
            },
            onesided: true,
        })
    }
}

/// Looks up a column by name, or says which columns exist.
pub fn column<'a>(table: &'a Table, name: &str, path: &str) -> Result<&'a [f64]> {
    table.column(name).ok_or_else(|| {
        CliError::Usage(format!("{path}: no column '{name}' (columns: {})", table.names.join(", ")))
    })
}
