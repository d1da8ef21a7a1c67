//! Turbulence options shared by `turb gust` and `turb spectrum`.

use crate::error::Result;
use clap::Args;
use turb_spectra::{
    Exceedance, LengthUnit, Model, Severity, Specification, TurbulenceParams, TurbulenceSpec,
};

/// Options that define the turbulence.
#[derive(Debug, Clone, Args)]
pub struct TurbulenceArgs {
    /// Spectral model: dryden (rational spectra) or von-karman (Kolmogorov -5/3)
    #[arg(long, value_enum)]
    pub model: Model,
    /// Specification whose scale-length convention is used: mil-f-8785c, or mil-hdbk-1797
    /// (v, w lengths half of 8785C's)
    #[arg(long, value_enum, default_value = "mil-f-8785c")]
    pub spec: Specification,
    /// Altitude above ground (length unit of --units); sets scale lengths and intensities
    #[arg(long, allow_hyphen_values = true)]
    pub altitude: Option<f64>,
    /// Wind speed at 20 ft (6 m), length/s
    #[arg(long, allow_hyphen_values = true, conflicts_with = "severity")]
    pub w20: Option<f64>,
    /// Severity preset: W20 and the exceedance probability above 1000 ft (light: 15 kt,
    /// 1e-2; moderate: 30 kt, 1e-3; severe: 45 kt, 1e-5)
    #[arg(long, value_enum)]
    pub severity: Option<Severity>,
    /// Exceedance probability row for altitudes above 1000 ft [default: 1e-2, or the severity's]
    #[arg(long, value_enum)]
    pub exceedance: Option<Exceedance>,
    /// Intensity sigma for all three axes, length/s (instead of --altitude)
    #[arg(long, allow_hyphen_values = true, requires = "length", conflicts_with_all = ["altitude", "w20", "severity"])]
    pub sigma: Option<f64>,
    /// Scale length L for all axes (8785C; under mil-hdbk-1797 L_v = L_w = L / 2), length
    #[arg(long, allow_hyphen_values = true, requires = "sigma")]
    pub length: Option<f64>,
    /// True airspeed, length/s (> 0: the frozen-field models need motion through the air)
    #[arg(long, allow_hyphen_values = true)]
    pub airspeed: f64,
    /// Span b, length (wingspan; 4 R for a rotorcraft as in the thesis)
    #[arg(long, allow_hyphen_values = true)]
    pub span: f64,
    /// Length unit of every input and output: ft (feet, ft/s: the MIL specifications and the
    /// thesis) or m (metres, m/s)
    #[arg(long, value_enum, default_value = "ft")]
    pub units: LengthUnit,
}

impl TurbulenceArgs {
    /// The turbulence description the options give (the one `turb_spectra::TurbulenceSpec`
    /// scenarios use too).
    pub fn description(&self) -> TurbulenceSpec {
        TurbulenceSpec {
            spec: self.spec,
            altitude: self.altitude,
            w20: self.w20,
            severity: self.severity,
            exceedance: self.exceedance,
            sigma: self.sigma,
            length: self.length,
            span: self.span,
            units: self.units,
        }
    }

    /// Validated turbulence parameters.
    pub fn params(&self) -> Result<TurbulenceParams> {
        Ok(self.description().params(self.model)?)
    }
}
