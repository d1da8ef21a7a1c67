//! How a user describes turbulence, on the command line or in a scenario file: one
//! description, so `turb gust`, `turb spectrum` and scenarios accept the same things.
//!
//! Either an isotropic `sigma` and `length`, or an `altitude` above ground with
//!
//! - below 1000 ft, the low-altitude model from `w20` (or a severity's W20);
//! - above 2000 ft, the medium/high-altitude model from the exceedance table (the row given,
//!   else the severity's, else 1e-2);
//! - in between, both sets of parameters interpolated linearly in altitude
//!   ([`TurbulenceParams::from_altitude`]; `docs/turbulence.md` section 4).
//!
//! Every length and speed is in `units` (ft and ft/s by default, or m and m/s).

use crate::altitude::{Exceedance, Severity};
use crate::error::{Result, SpectraError};
use crate::model::{Model, Specification};
use crate::params::TurbulenceParams;
use crate::units::LengthUnit;

/// A description of turbulence parameters, checked and turned into [`TurbulenceParams`] by
/// [`TurbulenceSpec::params`].
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct TurbulenceSpec {
    /// Whose scale-length convention the parameters use.
    pub spec: Specification,
    /// Altitude above ground, length (with `w20` or `severity` below 2000 ft).
    pub altitude: Option<f64>,
    /// Wind speed at 20 ft (6 m), length/s.
    pub w20: Option<f64>,
    /// A severity preset: its W20 and its exceedance probability.
    pub severity: Option<Severity>,
    /// The exceedance row of the medium/high-altitude table.
    pub exceedance: Option<Exceedance>,
    /// Isotropic intensity, length/s (with `length`, instead of an altitude).
    pub sigma: Option<f64>,
    /// Isotropic scale length (MIL-F-8785C convention: under MIL-HDBK-1797 `L_v = L_w = L/2`).
    pub length: Option<f64>,
    /// Span `b` (wingspan; `4 R` for a rotorcraft, as the thesis), length.
    pub span: f64,
    /// The unit of every length and speed above.
    pub units: LengthUnit,
}

fn incomplete(message: &'static str) -> SpectraError {
    SpectraError::Description(message)
}

impl TurbulenceSpec {
    /// The turbulence parameters this describes for `model` (whose scale length the
    /// medium/high-altitude model takes), in `units`. Refuses a description that gives both
    /// an altitude and an isotropic sigma, one of sigma and length without the other, both
    /// `w20` and a severity, or neither below 2000 ft.
    pub fn params(&self, model: Model) -> Result<TurbulenceParams> {
        let (spec, span, units) = (self.spec, self.span, self.units);
        match (self.sigma, self.length, self.altitude) {
            (Some(_), Some(_), Some(_)) => {
                Err(incomplete("give an altitude or an isotropic sigma and length, not both"))
            }
            (Some(s), Some(l), None) => TurbulenceParams::isotropic(spec, s, l, span, units),
            (Some(_), None, _) | (None, Some(_), _) => {
                Err(incomplete("give sigma and length together"))
            }
            (None, None, None) => Err(incomplete(
                "give an altitude (with w20 or a severity) or an isotropic sigma and length",
            )),
            (None, None, Some(h)) => self.at_altitude(model, h),
        }
    }

    fn at_altitude(&self, model: Model, altitude: f64) -> Result<TurbulenceParams> {
        let (spec, span, units) = (self.spec, self.span, self.units);
        let exceedance =
            self.exceedance.or(self.severity.map(Severity::exceedance)).unwrap_or(Exceedance::P1e2);
        let w20 = match (self.w20, self.severity) {
            (Some(_), Some(_)) => return Err(incomplete("give w20 or a severity, not both")),
            (Some(w), None) => w,
            (None, Some(s)) => units.from_feet(s.w20_ft_s()),
            (None, None) => {
                if units.to_feet(altitude) >= 2000.0 {
                    return TurbulenceParams::medium_high(
                        spec, model, altitude, exceedance, span, units,
                    );
                }
                return Err(incomplete("give w20 or a severity with an altitude below 2000 ft"));
            }
        };
        TurbulenceParams::from_altitude(spec, model, altitude, w20, exceedance, span, units)
    }
}
