//! # turb-analysis: spectral analysis with SciPy's definitions
//!
//! Welch power spectral density, cross spectral density, coherence and the H1
//! transfer-function estimate ([`mod@welch`] module), time-domain statistics and band-limited
//! RMS ([`stats`]), log-log spectral slope fits ([`slope`]) and unit conversions
//! ([`units`]).
//!
//! Defaults equal `scipy.signal.welch` (periodic Hann, 256-sample segments, 50 % overlap,
//! constant detrend, density scaling, one-sided, mean), so a PSD computed here and one
//! computed by SciPy on the same record agree to round-off. Normalization caveat: a
//! one-sided density in units^2/Hz integrates over `[0, fs/2]` to the variance; divide by
//! `2 pi` for a density per rad/s ([`units::psd_per_hz_to_per_rad_s`]).
//!
//! ```
//! use turb_analysis::welch::{welch, WelchParams};
//! // white noise of variance 4 sampled at 100 Hz: one-sided level 2 * 4 / 100 = 0.08 /Hz
//! let x: Vec<f64> = (0..4096).map(|k| if k % 2 == 0 { 2.0 } else { -2.0 }).collect();
//! let p = welch(&x, &WelchParams::new(100.0)).unwrap();
//! assert_eq!(p.frequency_hz.len(), 129);
//! assert!((p.frequency_hz[128] - 50.0).abs() < 1e-12);
//! ```
//!
//! Not for: spectrograms, multitaper or parametric (AR) estimates.

#![warn(missing_docs)]

pub mod error;
pub mod options;
pub mod slope;
pub mod stats;
pub mod uncertainty;
pub mod units;
pub mod welch;
pub mod window;

pub use error::{AnalysisError, Result};
pub use options::WelchOptions;
pub use slope::{SlopeFit, spectral_slope};
pub use stats::{band_power, band_rms, mean, rms, std, trigamma, variance};
pub use turb_signals::{SignalError, Signals};
pub use uncertainty::{BatchMeans, Estimate, ValidBatchMeans};
pub use welch::{
    Average, ComplexSpectrum, Detrend, MAX_NFFT, Scaling, Spectrum, ValidWelch, WelchAccumulator,
    WelchParams, WelchSizes, coherence, csd, transfer_h1, welch,
};
pub use window::Window;
