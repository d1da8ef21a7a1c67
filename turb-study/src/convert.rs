//! From the scenario schema to the library types: turbulence parameters, spectral models,
//! generator configurations, CETI models and Welch options. Each conversion checks what it
//! converts; its error names the option and the value.

use crate::error::{Context, Result, StudyError};
use crate::schema::{CetiSource, TheoreticalSource, WelchSpec};
use crate::series::Signals;
use serde::Serialize;
use std::f64::consts::PI;
use turb_analysis::{Average, Scaling, WelchParams};
use turb_ceti::{Uh60Ceti, Uh60Coefficients};
use turb_filters::{GustConfig, Method, NoiseSource, ValidGustConfig};
use turb_spectra::{Component, LengthUnit, Spectra, TurbulenceParams};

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

/// The analytic spectra of a theoretical source.
pub fn spectra(t: &TheoreticalSource) -> Result<Spectra> {
    Ok(Spectra::new(t.model, TurbulenceParams::try_from(t)?))
}

/// The UH-60 CETI model of a CETI source.
pub fn uh60_ceti(c: &CetiSource) -> Result<Uh60Ceti> {
    let (Some(s), Some(u0)) = (c.sigma_ft_s, c.u0_ft_s) else {
        return Err(invalid("the uh60 CETI needs sigma_ft_s and u0_ft_s".into()));
    };
    let coeffs =
        if c.alternative { Uh60Coefficients::alternative() } else { Uh60Coefficients::default() };
    Uh60Ceti::new(coeffs, s, u0, c.length_ft).context(|| "uh60 CETI".into())
}

/// The checked generator configuration of a theoretical source with a given method and step,
/// drawing from `noise` (the source's, [`Scenario::noise_of`](crate::Scenario::noise_of)).
pub fn gust_config(
    t: &TheoreticalSource,
    method: Method,
    dt_s: f64,
    noise: NoiseSource,
) -> Result<ValidGustConfig> {
    Ok(GustConfig::new(t.model, TurbulenceParams::try_from(t)?, airspeed_ft_s(t)?, dt_s)
        .method(method)
        .signs(t.signs)
        .noise(noise)
        .check()?)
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
    let mut p = WelchParams::new(fs_hz).nperseg(w.nperseg);
    if let Some(o) = w.noverlap {
        p = p.noverlap(o);
    }
    if let Some(n) = w.nfft {
        p = p.nfft(n);
    }
    p = p.window(w.window).detrend(w.detrend);
    p.scaling(Scaling::Density).average(Average::Mean)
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
