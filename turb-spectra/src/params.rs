//! Validated turbulence parameters: intensities, scale lengths (in one specification's
//! convention), span, and the length unit they are expressed in.

use crate::error::{Result, positive};
use crate::model::Specification;
use crate::units::LengthUnit;

/// Intensities `sigma_u, sigma_v, sigma_w` (length/s), scale lengths `L_u, L_v, L_w`
/// (length) in the convention of `spec`, and the span `b` (length; wingspan, or `4 R` for a
/// rotorcraft as the thesis uses) that sets the rate spectra.
///
/// The lengths belong to `spec`: MIL-HDBK-1797's `L_v`, `L_w` are half of MIL-F-8785C's for
/// the same physical turbulence. Use [`TurbulenceParams::to_spec`] to convert; the spectra
/// in [`crate::psd`] always read the lengths with the formulas of the same specification.
#[derive(Debug, Clone, Copy, PartialEq)]
#[cfg_attr(feature = "serde", derive(serde::Serialize, serde::Deserialize))]
pub struct TurbulenceParams {
    spec: Specification,
    sigma: [f64; 3],
    length: [f64; 3],
    span: f64,
    units: LengthUnit,
}

impl TurbulenceParams {
    /// Builds from explicit values; every value must be finite and > 0.
    pub fn new(
        spec: Specification,
        sigma_uvw: [f64; 3],
        length_uvw: [f64; 3],
        span: f64,
        units: LengthUnit,
    ) -> Result<Self> {
        const S: [&str; 3] = ["sigma_u", "sigma_v", "sigma_w"];
        const L: [&str; 3] = ["length_u", "length_v", "length_w"];
        for i in 0..3 {
            positive(S[i], sigma_uvw[i])?;
            positive(L[i], length_uvw[i])?;
        }
        positive("span", span)?;
        Ok(Self { spec, sigma: sigma_uvw, length: length_uvw, span, units })
    }

    /// One intensity and one scale length for all three axes (isotropic, as the medium/high
    /// altitude model and the CLI's `--sigma S --length L`). `length` is the 8785C length
    /// L; in 1797 convention `L_v = L_w = L / 2` are stored.
    pub fn isotropic(
        spec: Specification,
        sigma: f64,
        length: f64,
        span: f64,
        units: LengthUnit,
    ) -> Result<Self> {
        let p = Self::new(Specification::MilF8785C, [sigma; 3], [length; 3], span, units)?;
        Ok(p.to_spec(spec))
    }

    /// The same physical turbulence in the other specification's convention.
    pub fn to_spec(&self, spec: Specification) -> Self {
        let factor = match (self.spec, spec) {
            (a, b) if a == b => 1.0,
            (Specification::MilF8785C, Specification::MilHdbk1797) => 0.5,
            _ => 2.0,
        };
        let mut out = *self;
        out.spec = spec;
        out.length[1] *= factor;
        out.length[2] *= factor;
        out
    }

    /// The same parameters with a different span.
    pub fn with_span(&self, span: f64) -> Result<Self> {
        positive("span", span)?;
        Ok(Self { span, ..*self })
    }

    /// The specification whose convention the lengths follow.
    pub fn spec(&self) -> Specification {
        self.spec
    }
    /// `[sigma_u, sigma_v, sigma_w]` in length/s.
    pub fn sigma(&self) -> [f64; 3] {
        self.sigma
    }
    /// `[L_u, L_v, L_w]` in length, in `spec()`'s convention.
    pub fn length(&self) -> [f64; 3] {
        self.length
    }
    /// Span b in length.
    pub fn span(&self) -> f64 {
        self.span
    }
    /// Length unit of every value.
    pub fn units(&self) -> LengthUnit {
        self.units
    }

    /// The same turbulence expressed in another length unit.
    pub fn in_units(&self, units: LengthUnit) -> Self {
        let f = units.from_feet(self.units.to_feet(1.0));
        Self {
            sigma: self.sigma.map(|s| s * f),
            length: self.length.map(|l| l * f),
            span: self.span * f,
            units,
            ..*self
        }
    }
}
