//! From the scenario schema to the library types: turbulence parameters, spectral models,
//! generator configurations, CETI models and Welch options. Each conversion checks what it
//! converts; its error names the option and the value.

use crate::error::{Context, Result, StudyError};
use crate::schema::{CetiSource, TheoreticalSource, WelchSpec};
use serde::Serialize;
use std::f64::consts::PI;
use turb_analysis::{Average, Detrend, Scaling, WelchParams, Window};
use turb_ceti::{Uh60Ceti, Uh60Coefficients};
use turb_filters::{GustConfig, Method, RateSigns, ValidGustConfig};
use turb_spectra::{
    Component, LengthUnit, Model, Severity, Specification, Spectra, TurbulenceParams,
};

/// The gust components in channel order `u v w p q r`.
pub const COMPONENTS: [Component; 6] =
    [Component::U, Component::V, Component::W, Component::P, Component::Q, Component::R];

fn invalid(message: String) -> StudyError {
    StudyError::Invalid(message)
}

impl TryFrom<&TheoreticalSource> for TurbulenceParams {
    type Error = StudyError;

    /// Turbulence parameters of a theoretical source (feet): `sigma_ft_s` and `length_ft`
    /// given, or the low-altitude model at `altitude_ft` with `w20_ft_s` or a severity.
    fn try_from(t: &TheoreticalSource) -> Result<Self> {
        let spec = match t.spec.as_str() {
            "mil-f-8785c" => Specification::MilF8785C,
            "mil-hdbk-1797" => Specification::MilHdbk1797,
            s => return Err(invalid(format!("spec '{s}' is not mil-f-8785c or mil-hdbk-1797"))),
        };
        if let (Some(s), Some(l)) = (t.sigma_ft_s, t.length_ft) {
            return Ok(TurbulenceParams::isotropic(spec, s, l, t.span_ft, LengthUnit::Feet)?);
        }
        let h = t.altitude_ft.ok_or_else(|| {
            invalid(
                "give altitude_ft (with w20_ft_s or severity) or sigma_ft_s and length_ft".into(),
            )
        })?;
        let w20 = match (t.w20_ft_s, t.severity.as_deref()) {
            (Some(w), None) => w,
            (None, Some("light")) => Severity::Light.w20_ft_s(),
            (None, Some("moderate")) => Severity::Moderate.w20_ft_s(),
            (None, Some("severe")) => Severity::Severe.w20_ft_s(),
            (None, Some(s)) => {
                return Err(invalid(format!("severity '{s}' is not light, moderate or severe")));
            }
            _ => return Err(invalid("give one of w20_ft_s and severity with altitude_ft".into())),
        };
        Ok(TurbulenceParams::low_altitude(spec, h, w20, t.span_ft, LengthUnit::Feet)?)
    }
}

impl TryFrom<&TheoreticalSource> for Model {
    type Error = StudyError;

    /// The spectral model of a theoretical source.
    fn try_from(t: &TheoreticalSource) -> Result<Self> {
        match t.model.as_str() {
            "dryden" => Ok(Model::Dryden),
            "von-karman" => Ok(Model::VonKarman),
            m => Err(invalid(format!("model '{m}' is not dryden or von-karman"))),
        }
    }
}

impl TryFrom<&TheoreticalSource> for RateSigns {
    type Error = StudyError;

    /// The rate-gust signs of a theoretical source.
    fn try_from(t: &TheoreticalSource) -> Result<Self> {
        match t.signs.as_str() {
            "+q-r" => Ok(RateSigns::PlusQMinusR),
            "+q+r" => Ok(RateSigns::PlusQPlusR),
            "-q+r" => Ok(RateSigns::MinusQPlusR),
            x => Err(invalid(format!("signs '{x}' is not +q-r, +q+r or -q+r"))),
        }
    }
}

/// The realization method of a theoretical source.
pub fn method(name: &str) -> Result<Method> {
    Method::parse(name).ok_or_else(|| {
        invalid(format!("'{name}' is not one of zoh, tustin, recursive, exact, sinusoids, fft"))
    })
}

/// The analytic spectra of a theoretical source.
pub fn spectra(t: &TheoreticalSource) -> Result<Spectra> {
    Ok(Spectra::new(Model::try_from(t)?, TurbulenceParams::try_from(t)?))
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

/// The checked generator configuration of a theoretical source with a given method and step.
pub fn gust_config(
    t: &TheoreticalSource,
    method: Method,
    dt_s: f64,
    seed: u64,
) -> Result<ValidGustConfig> {
    Ok(GustConfig::new(Model::try_from(t)?, TurbulenceParams::try_from(t)?, t.airspeed_ft_s, dt_s)
        .method(method)
        .signs(RateSigns::try_from(t)?)
        .seed(seed)
        .check()?)
}

/// Gust samples (`n` rows of `u v w p q r`) of a theoretical source: realization
/// `realization` of the stream `seed`.
pub fn theoretical_series(
    t: &TheoreticalSource,
    method: Method,
    dt_s: f64,
    n: usize,
    seed: u64,
    realization: u64,
) -> Result<Vec<[f64; 6]>> {
    let cfg = gust_config(t, method, dt_s, seed)?;
    Ok(cfg.generate(n, realization)?.samples)
}

/// Analytic one-sided PSD per Hz of component `c` at frequencies `f_hz`:
/// `G(f) = 2 pi Phi(omega = 2 pi f)` with `Phi` the two-sided temporal PSD per rad/s.
pub fn analytic_psd_hz(t: &TheoreticalSource, c: Component, f_hz: &[f64]) -> Result<Vec<f64>> {
    let s = spectra(t)?;
    f_hz.iter().map(|f| Ok(2.0 * PI * s.temporal(c, 2.0 * PI * f, t.airspeed_ft_s)?)).collect()
}

/// The component of a gust channel name (`u` ... `r`).
pub fn component(name: &str) -> Option<Component> {
    Some(match name {
        "u" => Component::U,
        "v" => Component::V,
        "w" => Component::W,
        "p" => Component::P,
        "q" => Component::Q,
        "r" => Component::R,
        _ => return None,
    })
}

/// Welch parameters of the scenario's options at `fs_hz` (density scaling, mean average).
pub fn welch_params(w: &WelchSpec, fs_hz: f64) -> Result<WelchParams> {
    let mut p = WelchParams::new(fs_hz).nperseg(w.nperseg);
    if let Some(o) = w.noverlap {
        p = p.noverlap(o);
    }
    if let Some(n) = w.nfft {
        p = p.nfft(n);
    }
    p = p.window(match w.window.as_str() {
        "hann" => Window::Hann,
        "hamming" => Window::Hamming,
        "blackman" => Window::Blackman,
        "boxcar" => Window::Boxcar,
        x => {
            return Err(invalid(format!(
                "analysis.welch.window '{x}' is not hann, hamming, blackman or boxcar"
            )));
        }
    });
    p = p.detrend(match w.detrend.as_str() {
        "constant" => Detrend::Constant,
        "linear" => Detrend::Linear,
        "none" => Detrend::None,
        x => {
            return Err(invalid(format!(
                "analysis.welch.detrend '{x}' is not constant, linear or none"
            )));
        }
    });
    Ok(p.scaling(Scaling::Density).average(Average::Mean))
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
    pub window: String,
    /// Detrending of each segment.
    pub detrend: String,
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
            window: w.window.clone(),
            detrend: w.detrend.clone(),
            scaling: "density",
            average: "mean",
            onesided: true,
        }
    }
}
