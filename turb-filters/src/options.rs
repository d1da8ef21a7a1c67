//! The options of a gust record, as every front end gives them (`turb gust` flattens them;
//! Python's `turb.gust` and the scenario's theoretical sources build them), checked once into
//! a generator configuration and a sample count; and the memory a generator and a record
//! hold, for a front end to judge against its cap before the work.

use crate::error::Result;
use crate::forming::RateSigns;
use crate::generator::{GUST_STREAM, GustConfig, Method, ValidGustConfig};
use crate::sinusoids::SinusoidOptions;
use turb_lti_sim::{NoiseOptions, NoiseSource};
use turb_output::RecordOptions;
use turb_spectra::{TurbulenceOptions, ValidTurbulence};

/// Bytes of the sinusoid bank per term: four channels of rotor, coefficient and phasor
/// (16 bytes each), two of them with a rate coefficient.
pub const SINUSOID_BYTES_PER_TERM: f64 = 4.0 * 48.0 + 2.0 * 16.0;

/// Bytes a whole record holds per sample: the six components (48 B), and for `fft` its two
/// half-length complex spectra (2 x 16 B per 2 samples) and its real buffer (8 B).
pub fn record_bytes_per_sample(method: Method) -> f64 {
    if method == Method::Fft { 48.0 + 24.0 } else { 48.0 }
}

/// How a gust record is realized, apart from the turbulence and the time grid: the method,
/// the noise, the rate-filter signs and the sinusoid term count.
#[derive(Debug, Clone, PartialEq)]
#[cfg_attr(feature = "clap", derive(clap::Args))]
pub struct RealizationOptions {
    /// Realization method: ZOH forming filters (MATLAB's continuous blocks), Tustin (JSBSim
    /// ttTustin), the MIL-HDBK-1797 recursion (Dryden only), covariance-exact (Van Loan) at any
    /// step, sum of sinusoids or FFT synthesis on the exact spectrum
    #[cfg_attr(feature = "clap", arg(long, value_enum, default_value = "zoh"))]
    pub method: Method,
    #[allow(missing_docs)] // flattened: documented on its own type
    #[cfg_attr(feature = "clap", command(flatten))]
    pub noise: NoiseOptions,
    /// Sign pair of the q and r filters: +q-r (MIL upper signs, MATLAB's default), +q+r
    /// (JSBSim), -q+r
    #[cfg_attr(
        feature = "clap",
        arg(long, value_enum, default_value = "+q-r", allow_hyphen_values = true)
    )]
    pub signs: RateSigns,
    /// Terms per noise channel for --method sinusoids
    #[cfg_attr(feature = "clap", arg(long, default_value_t = 2048, allow_hyphen_values = true))]
    pub terms: usize,
}

impl Default for RealizationOptions {
    /// ZOH, seed 0 of one's own stream, `+q-r`, 2048 sinusoid terms.
    fn default() -> Self {
        Self {
            method: Method::Zoh,
            noise: NoiseOptions::default(),
            signs: RateSigns::default(),
            terms: SinusoidOptions::DEFAULT.n_terms,
        }
    }
}

impl RealizationOptions {
    /// The method with the sinusoid term count of [`RealizationOptions::terms`].
    pub fn method_with_terms(&self) -> Method {
        match self.method {
            Method::Sinusoids(o) => Method::Sinusoids(SinusoidOptions { n_terms: self.terms, ..o }),
            other => other,
        }
    }

    /// Bytes the configuration holds before any sample: the sinusoid bank of
    /// [`RealizationOptions::terms`] terms per channel (0 for the other methods), which the
    /// configuration's check builds.
    pub fn setup_bytes(&self) -> f64 {
        match self.method {
            Method::Sinusoids(_) => self.terms as f64 * SINUSOID_BYTES_PER_TERM,
            _ => 0.0,
        }
    }

    /// The checked generator configuration of `turbulence` at step `dt_s` drawing the
    /// options' noise: the stream `common_noise` names, or `own` (a command's tag such as
    /// [`GUST_STREAM`], or a scenario source's name).
    pub fn config(
        &self,
        turbulence: &ValidTurbulence,
        dt_s: f64,
        own: &str,
    ) -> Result<ValidGustConfig> {
        self.config_drawing(turbulence, dt_s, self.noise.source(own))
    }

    /// [`RealizationOptions::config`] drawing `noise` (its seed and identity) instead of the
    /// options' own.
    pub fn config_drawing(
        &self,
        turbulence: &ValidTurbulence,
        dt_s: f64,
        noise: NoiseSource,
    ) -> Result<ValidGustConfig> {
        GustConfig::new(turbulence.model, turbulence.params, turbulence.airspeed, dt_s)
            .method(self.method_with_terms())
            .signs(self.signs)
            .noise(noise)
            .check()
    }
}

/// Everything that defines one gust record: the turbulence, the time grid and the
/// realization (`turb gust`).
#[derive(Debug, Clone, PartialEq)]
#[cfg_attr(feature = "clap", derive(clap::Args))]
pub struct GustOptions {
    #[allow(missing_docs)] // flattened: documented on its own type
    #[cfg_attr(feature = "clap", command(flatten))]
    pub turbulence: TurbulenceOptions,
    #[allow(missing_docs)] // flattened: documented on its own type
    #[cfg_attr(feature = "clap", command(flatten))]
    pub record: RecordOptions,
    #[allow(missing_docs)] // flattened: documented on its own type
    #[cfg_attr(feature = "clap", command(flatten))]
    pub realization: RealizationOptions,
}

/// Checked gust options: the generator configuration and the record's sample count.
#[derive(Debug, Clone)]
pub struct ValidGustOptions {
    /// The generator configuration (noise: the options' stream, [`GUST_STREAM`] unless told).
    pub config: ValidGustConfig,
    /// Samples of the record, `round(duration / dt) + 1`.
    pub samples: usize,
}

impl turb_names::Params for GustOptions {
    type Valid = ValidGustOptions;
    type Error = crate::FilterError;

    /// The turbulence parameters, the sample count, then the generator configuration
    /// drawing the stream of the options' noise (own tag [`GUST_STREAM`]).
    fn check(&self) -> Result<ValidGustOptions> {
        let turbulence = self.turbulence.check()?;
        let samples = self.record.samples()?;
        let config = self.realization.config(&turbulence, self.record.dt, GUST_STREAM)?;
        Ok(ValidGustOptions { config, samples })
    }
}
