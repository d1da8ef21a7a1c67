//! The Welch options of every front end (`turb psd` and `turb coherence` flatten them; the
//! scenario's `[analysis.welch]` and Python's `welch` build them), with SciPy's defaults:
//! into [`WelchParams`] once the sampling frequency is known.

use crate::welch::{Average, Detrend, Scaling, WelchParams};
use crate::window::Window;

/// Welch options (defaults: `scipy.signal.welch`, but `nperseg` 256 whatever the length).
#[derive(Debug, Clone, PartialEq)]
#[cfg_attr(feature = "clap", derive(clap::Args))]
pub struct WelchOptions {
    /// Sampling frequency in Hz [default: 1 / (time step) of the `time` column]
    #[cfg_attr(feature = "clap", arg(long, allow_hyphen_values = true))]
    pub fs: Option<f64>,
    /// Samples per segment
    #[cfg_attr(feature = "clap", arg(long, default_value_t = 256, allow_hyphen_values = true))]
    pub nperseg: usize,
    /// Overlap in samples [default: nperseg / 2]
    #[cfg_attr(feature = "clap", arg(long, allow_hyphen_values = true))]
    pub noverlap: Option<usize>,
    /// FFT length (zero padding) [default: nperseg]
    #[cfg_attr(feature = "clap", arg(long, allow_hyphen_values = true))]
    pub nfft: Option<usize>,
    /// Window (periodic Hann, Hamming, Blackman; rectangular boxcar)
    #[cfg_attr(feature = "clap", arg(long, value_enum, default_value = "hann"))]
    pub window: Window,
    /// Detrend per segment: the segment's mean, its least-squares line, or none
    #[cfg_attr(feature = "clap", arg(long, value_enum, default_value = "constant"))]
    pub detrend: Detrend,
    /// Scaling: density (units^2/Hz) or spectrum (units^2)
    #[cfg_attr(feature = "clap", arg(long, value_enum, default_value = "density"))]
    pub scaling: Scaling,
    /// Averaging of segments: mean, or the bias-corrected median
    #[cfg_attr(feature = "clap", arg(long, value_enum, default_value = "mean"))]
    pub average: Average,
}

impl Default for WelchOptions {
    /// `nperseg` 256, half overlap, Hann, constant detrend, density, mean; `fs` from the data.
    fn default() -> Self {
        Self {
            fs: None,
            nperseg: 256,
            noverlap: None,
            nfft: None,
            window: Window::Hann,
            detrend: Detrend::Constant,
            scaling: Scaling::Density,
            average: Average::Mean,
        }
    }
}

impl WelchOptions {
    /// The one-sided Welch parameters at [`WelchOptions::fs`], or at the sampling frequency
    /// `data_fs_hz` gives (asked only when `fs` is not set: the data's step, for example).
    pub fn params<E>(&self, data_fs_hz: impl FnOnce() -> Result<f64, E>) -> Result<WelchParams, E> {
        let fs_hz = match self.fs {
            Some(fs) => fs,
            None => data_fs_hz()?,
        };
        Ok(WelchParams {
            fs_hz,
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

    /// The one-sided Welch parameters at `fs_hz` whatever [`WelchOptions::fs`] says.
    pub fn params_at(&self, fs_hz: f64) -> WelchParams {
        let at = WelchOptions { fs: Some(fs_hz), ..self.clone() };
        at.params(|| Ok::<f64, std::convert::Infallible>(fs_hz)).unwrap_or_else(|e| match e {})
    }
}
