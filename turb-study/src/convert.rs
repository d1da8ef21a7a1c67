//! From the scenario schema to the library types: turbulence parameters, spectral models,
//! generator configurations, CETI models and Welch options. Each conversion checks what it
//! converts; its error names the option and the value.

use crate::error::{Context, Result, StudyError};
use crate::schema::{CetiSource, TheoreticalSource, WelchSpec};
use crate::series::Signals;
use serde::Serialize;
use std::f64::consts::PI;
use turb_analysis::{Average, Scaling, WelchOptions, WelchParams};
use turb_ceti::{CetiOptions, Uh60Condition, ValidCeti};
use turb_filters::{Method, NoiseSource, RealizationOptions, ValidGustConfig};
use turb_lti_sim::NoiseOptions;
use turb_output::RecordOptions;
use turb_spectra::{Component, LengthUnit, Spectra, TurbulenceParams, ValidTurbulence};

fn invalid(message: String) -> StudyError {
    StudyError::Invalid(message)
}

impl TryFrom<&TheoreticalSource> for TurbulenceParams {
    type Error = StudyError;

    /// Turbulence parameters of a theoretical source, in feet whatever unit the source is
    /// given in ([`TurbulenceSpec::params`]: isotropic, or from the altitude).
    fn try_from(t: &TheoreticalSource) -> Result<Self> {
        let description = t.description().map_err(invalid)?;
        Ok(description.params(t.model)?.in_units(LengthUnit::Feet))
    }
}

/// The airspeed of a theoretical source, ft/s.
pub fn airspeed_ft_s(t: &TheoreticalSource) -> Result<f64> {
    t.airspeed_ft_s().map_err(invalid)
}

/// The checked turbulence of a theoretical source: its model, its parameters and its
/// airspeed, in feet.
pub fn turbulence(t: &TheoreticalSource) -> Result<ValidTurbulence> {
    let params = TurbulenceParams::try_from(t)?;
    Ok(ValidTurbulence { model: t.model, params, airspeed: airspeed_ft_s(t)? })
}

/// The analytic spectra of a theoretical source.
pub fn spectra(t: &TheoreticalSource) -> Result<Spectra> {
    Ok(Spectra::new(t.model, TurbulenceParams::try_from(t)?))
}

/// The CETI options of a CETI source on the scenario's grid (`dt_s`, `duration_s`); its
/// noise is drawn from the source's stream ([`ceti`]).
pub fn ceti_options(c: &CetiSource, (dt_s, duration_s): (f64, f64)) -> CetiOptions {
    CetiOptions {
        condition: Uh60Condition { sigma: c.sigma_ft_s, u0: c.u0_ft_s, length: c.length_ft },
        alternative: c.alternative,
        record: RecordOptions::new(dt_s, duration_s),
        noise: NoiseOptions::default(),
        convention: c.noise,
    }
}

/// The checked CETI model, grid and noise of a CETI source drawing from `noise` (the
/// source's, [`Scenario::noise_of`](crate::Scenario::noise_of)).
pub fn ceti(c: &CetiSource, grid: (f64, f64), noise: NoiseSource) -> Result<ValidCeti> {
    ceti_options(c, grid).check_drawing(c.model, noise).context(|| format!("{} CETI", c.model))
}

/// The checked generator configuration of a theoretical source with a given method and step,
/// drawing from `noise` (the source's, [`Scenario::noise_of`](crate::Scenario::noise_of)).
pub fn gust_config(
    t: &TheoreticalSource,
    method: Method,
    dt_s: f64,
    noise: NoiseSource,
) -> Result<ValidGustConfig> {
    let options = RealizationOptions { method, signs: t.signs, ..RealizationOptions::default() };
    Ok(options.config_drawing(&turbulence(t)?, dt_s, noise)?)
}

/// Gust signals (`n` samples of `u v w p q r`, ft/s and rad/s) of a theoretical source:
/// realization `realization` of `noise`.
pub fn theoretical_series(
    t: &TheoreticalSource,
    method: Method,
    (dt_s, n): (f64, usize),
    noise: NoiseSource,
    realization: u64,
) -> Result<Signals> {
    let cfg = gust_config(t, method, dt_s, noise)?;
    Ok(cfg.record(n, realization)?)
}

/// Analytic one-sided PSD per Hz of component `c` at frequencies `f_hz`:
/// `G(f) = 2 pi Phi(omega = 2 pi f)` with `Phi` the two-sided temporal PSD per rad/s.
pub fn analytic_psd_hz(t: &TheoreticalSource, c: Component, f_hz: &[f64]) -> Result<Vec<f64>> {
    let s = spectra(t)?;
    let v = airspeed_ft_s(t)?;
    f_hz.iter().map(|f| Ok(2.0 * PI * s.temporal(c, 2.0 * PI * f, v)?)).collect()
}

/// Welch parameters of the scenario's options at `fs_hz` (density scaling, mean average).
pub fn welch_params(w: &WelchSpec, fs_hz: f64) -> WelchParams {
    let options = WelchOptions {
        fs: None,
        nperseg: w.nperseg,
        noverlap: w.noverlap,
        nfft: w.nfft,
        window: w.window,
        detrend: w.detrend,
        scaling: Scaling::Density,
        average: Average::Mean,
    };
    options.params_at(fs_hz)
}

/// The Welch options as recorded beside each PSD file (`<series>_psd.json`).
#[derive(Debug, Clone, Serialize, PartialEq)]
pub struct PsdRecord {
    /// The series file the PSD is of.
    pub series_file: String,
    /// Sampling frequency, Hz.
    pub fs_hz: f64,
    /// Segment length, samples.
    pub nperseg: usize,
    /// Overlap, samples (default: half a segment).
    pub noverlap: Option<usize>,
    /// FFT length, samples (default: the segment length).
    pub nfft: Option<usize>,
    /// Window name.
    pub window: &'static str,
    /// Detrending of each segment.
    pub detrend: &'static str,
    /// Always `density`: PSD per Hz.
    pub scaling: &'static str,
    /// Always `mean`: segments averaged.
    pub average: &'static str,
    /// Always `true`: one-sided.
    pub onesided: bool,
}

impl PsdRecord {
    /// The record of the Welch options `w` at `fs_hz` for the PSD of `series_file`.
    pub fn new(w: &WelchSpec, fs_hz: f64, series_file: String) -> Self {
        PsdRecord {
            series_file,
            fs_hz,
            nperseg: w.nperseg,
            noverlap: w.noverlap,
            nfft: w.nfft,
            window: w.window.name(),
            detrend: w.detrend.name(),
            scaling: "density",
            average: "mean",
            onesided: true,
        }
    }
}
