//! The turbulence options of every front end (the command line flattens them, Python and the
//! scenario schema build them), validated once into parameters.
//!
//! - [`IntensityOptions`]: what sets the intensities and scale lengths apart from the
//!   altitude (the specification, W20 or a severity, the exceedance row, the span, the unit);
//!   the wind environment takes these alone, its altitude following the flight path.
//! - [`TurbulenceOptions`]: a spectral model at one condition: the intensity options with an
//!   altitude (or an isotropic sigma and length) and the true airspeed.
//!   [`TurbulenceOptions::check`] gives [`ValidTurbulence`], the parameters in the options'
//!   unit ([`TurbulenceSpec::params`]).

use crate::altitude::{Exceedance, Severity};
use crate::description::TurbulenceSpec;
use crate::error::Result;
use crate::model::{Model, Specification};
use crate::params::TurbulenceParams;
use crate::psd::Spectra;
use crate::units::LengthUnit;

/// The intensity and scale-length options that do not depend on the altitude.
#[derive(Debug, Clone, Copy, PartialEq, Default)]
#[cfg_attr(feature = "clap", derive(clap::Args))]
pub struct IntensityOptions {
    /// Specification whose scale-length convention is used: mil-f-8785c, or mil-hdbk-1797
    /// (v, w lengths half of 8785C's)
    #[cfg_attr(feature = "clap", arg(long, value_enum, default_value_t = Specification::MilF8785C))]
    pub spec: Specification,
    /// Wind speed at 20 ft (6 m), length/s: the low-altitude intensities
    #[cfg_attr(
        feature = "clap",
        arg(long, allow_hyphen_values = true, conflicts_with = "severity")
    )]
    pub w20: Option<f64>,
    /// Severity preset: W20 and the exceedance probability above 1000 ft (light: 15 kt,
    /// 1e-2; moderate: 30 kt, 1e-3; severe: 45 kt, 1e-5)
    #[cfg_attr(feature = "clap", arg(long, value_enum))]
    pub severity: Option<Severity>,
    /// Exceedance probability row for altitudes above 1000 ft [default: 1e-2, or the
    /// severity's]
    #[cfg_attr(feature = "clap", arg(long, value_enum))]
    pub exceedance: Option<Exceedance>,
    /// Span b, length (wingspan; 4 R for a rotorcraft as in the thesis)
    #[cfg_attr(feature = "clap", arg(long, allow_hyphen_values = true))]
    pub span: f64,
    /// Length unit of every input and output: ft (feet, ft/s: the MIL specifications and the
    /// thesis) or m (metres, m/s)
    #[cfg_attr(feature = "clap", arg(long, value_enum, default_value_t = LengthUnit::Feet))]
    pub units: LengthUnit,
}

impl IntensityOptions {
    /// The description at `altitude` (or, with `isotropic`, an isotropic sigma and length in
    /// place of an altitude), in these options' unit.
    pub fn description(
        &self,
        altitude: Option<f64>,
        isotropic: (Option<f64>, Option<f64>),
    ) -> TurbulenceSpec {
        TurbulenceSpec {
            spec: self.spec,
            altitude,
            w20: self.w20,
            severity: self.severity,
            exceedance: self.exceedance,
            sigma: isotropic.0,
            length: isotropic.1,
            span: self.span,
            units: self.units,
        }
    }
}

/// A spectral model at one condition: the options of `turb gust` and `turb spectrum`, of
/// Python's `turb.turbulence(...)`.
#[derive(Debug, Clone, Copy, PartialEq)]
#[cfg_attr(feature = "clap", derive(clap::Args))]
pub struct TurbulenceOptions {
    /// Spectral model: dryden (rational spectra) or von-karman (Kolmogorov -5/3)
    #[cfg_attr(feature = "clap", arg(long, value_enum))]
    pub model: Model,
    #[allow(missing_docs)] // flattened: documented on its own type
    #[cfg_attr(feature = "clap", command(flatten))]
    pub intensity: IntensityOptions,
    /// Altitude above ground (length unit of --units); sets scale lengths and intensities
    #[cfg_attr(feature = "clap", arg(long, allow_hyphen_values = true))]
    pub altitude: Option<f64>,
    /// Intensity sigma for all three axes, length/s (instead of --altitude)
    #[cfg_attr(feature = "clap", arg(long, allow_hyphen_values = true, requires = "length", conflicts_with_all = ["altitude", "w20", "severity"]))]
    pub sigma: Option<f64>,
    /// Scale length L for all axes (8785C; under mil-hdbk-1797 L_v = L_w = L / 2), length
    #[cfg_attr(feature = "clap", arg(long, allow_hyphen_values = true, requires = "sigma"))]
    pub length: Option<f64>,
    /// True airspeed, length/s (> 0: the frozen-field models need motion through the air)
    #[cfg_attr(feature = "clap", arg(long, allow_hyphen_values = true))]
    pub airspeed: f64,
}

/// Checked turbulence options: the model, its parameters and the airspeed, in the options'
/// unit.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct ValidTurbulence {
    /// The spectral model.
    pub model: Model,
    /// Intensities, scale lengths and span ([`TurbulenceSpec::params`]).
    pub params: TurbulenceParams,
    /// True airspeed, length/s (checked when a spectrum or generator takes it).
    pub airspeed: f64,
}

impl TurbulenceOptions {
    /// The turbulence description these options give.
    pub fn description(&self) -> TurbulenceSpec {
        self.intensity.description(self.altitude, (self.sigma, self.length))
    }
}

impl turb_names::Params for TurbulenceOptions {
    type Valid = ValidTurbulence;
    type Error = crate::SpectraError;

    /// The parameters of the description ([`TurbulenceSpec::params`]: every value checked,
    /// the error naming it).
    fn check(&self) -> Result<ValidTurbulence> {
        let params = self.description().params(self.model)?;
        Ok(ValidTurbulence { model: self.model, params, airspeed: self.airspeed })
    }
}

impl ValidTurbulence {
    /// The analytic spectra of the model at these parameters.
    pub fn spectra(&self) -> Spectra {
        Spectra::new(self.model, self.params)
    }
}

/// The options of an analytic spectrum on a logarithmic grid (`turb spectrum`).
#[derive(Debug, Clone, Copy, PartialEq)]
#[cfg_attr(feature = "clap", derive(clap::Args))]
pub struct SpectrumOptions {
    #[allow(missing_docs)] // flattened: documented on its own type
    #[cfg_attr(feature = "clap", command(flatten))]
    pub turbulence: TurbulenceOptions,
    /// Component: u, v, w (length/s), p, q, r (rad/s)
    #[cfg_attr(feature = "clap", arg(long, value_enum))]
    pub component: crate::model::Component,
    /// Lowest frequency, rad/s
    #[cfg_attr(feature = "clap", arg(long, default_value_t = 0.01, allow_hyphen_values = true))]
    pub omega_min: f64,
    /// Highest frequency, rad/s
    #[cfg_attr(feature = "clap", arg(long, default_value_t = 100.0, allow_hyphen_values = true))]
    pub omega_max: f64,
    /// Number of logarithmically spaced frequencies
    #[cfg_attr(feature = "clap", arg(long, default_value_t = 200, allow_hyphen_values = true))]
    pub points: usize,
}

/// A checked spectrum request: the spectra and the grid (nothing allocated yet).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct ValidSpectrum {
    /// The turbulence.
    pub turbulence: ValidTurbulence,
    /// The component.
    pub component: crate::model::Component,
    /// Lowest and highest frequency, rad/s (`0 < lo < hi`, both finite).
    pub omega_rad_s: (f64, f64),
    /// Number of frequencies (>= 2).
    pub points: usize,
}

impl turb_names::Params for SpectrumOptions {
    type Valid = ValidSpectrum;
    type Error = crate::SpectraError;

    /// The turbulence, then `0 < omega_min < omega_max` (finite) and `points >= 2`.
    fn check(&self) -> Result<ValidSpectrum> {
        let turbulence = self.turbulence.check()?;
        let (lo, hi) = (self.omega_min, self.omega_max);
        turb_names::positive("omega_min", lo)?;
        turb_names::finite("omega_max", hi)?;
        if hi <= lo {
            return Err(turb_names::InvalidParameter::new(
                "omega_max",
                format!("> omega_min ({lo})"),
                hi,
            )
            .into());
        }
        turb_names::at_least("points", self.points, 2)?;
        Ok(ValidSpectrum {
            turbulence,
            component: self.component,
            omega_rad_s: (lo, hi),
            points: self.points,
        })
    }
}

impl ValidSpectrum {
    /// The grid `omega_i = exp(ln lo + i (ln hi - ln lo) / (n - 1))`, rad/s (in logarithms,
    /// so that `hi / lo` cannot overflow; the last point is `hi` itself).
    pub fn omega(&self) -> Vec<f64> {
        let ((lo, hi), n) = (self.omega_rad_s, self.points);
        let (llo, lhi) = (lo.ln(), hi.ln());
        (0..n)
            .map(|i| {
                if i + 1 == n { hi } else { (llo + (lhi - llo) * i as f64 / (n - 1) as f64).exp() }
            })
            .collect()
    }

    /// The temporal PSD at `omega` ([`Spectra::temporal`]: (length/s)^2 or (rad/s)^2 per
    /// rad/s, one-sided).
    pub fn psd(&self, omega: &[f64]) -> Result<Vec<f64>> {
        let s = self.turbulence.spectra();
        omega.iter().map(|&w| s.temporal(self.component, w, self.turbulence.airspeed)).collect()
    }
}
