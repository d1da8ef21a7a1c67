//! Scale lengths and intensities from altitude (MIL-F-8785C section 3.7, as in
//! `docs/turbulence.md` section 4). Altitude in feet internally; constructors take
//! the caller's unit.
//!
//! - Low altitude (`h < 1000 ft`, axes along the mean wind):
//!   `L_w = h`, `L_u = L_v = h / (0.177 + 0.000823 h)^1.2`,
//!   `sigma_w = 0.1 W20`, `sigma_u = sigma_v = sigma_w / (0.177 + 0.000823 h)^0.4`.
//! - Medium/high altitude (`h > 2000 ft`): isotropic, `L = 1750 ft` (Dryden) or `2500 ft`
//!   (von Karman); `sigma` from the probability-of-exceedance table, linear in altitude.
//! - 1000-2000 ft: parameter interpolation (as JSBSim): each `sigma` and `L` linear in `h`
//!   between the low-altitude values at 1000 ft and the medium/high values at 2000 ft.
//!   (MATLAB's blocks are described as interpolating outputs instead; not offered.)
//!
//! MIL-HDBK-1797 lengths are those with `L_v`, `L_w` halved ([`TurbulenceParams::to_spec`]).

use crate::error::{Result, SpectraError, positive};
use crate::model::{Model, Specification};
use crate::params::TurbulenceParams;
use crate::units::{FT_S_PER_KNOT, LengthUnit};

/// Probability of exceedance rows of the MIL-F-8785C high-altitude intensity table.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
#[cfg_attr(feature = "serde", derive(serde::Serialize, serde::Deserialize))]
pub enum Exceedance {
    /// 2e-1
    P2e1,
    /// 1e-1
    P1e1,
    /// 1e-2 (light)
    P1e2,
    /// 1e-3 (moderate)
    P1e3,
    /// 1e-4
    P1e4,
    /// 1e-5 (severe)
    P1e5,
    /// 1e-6
    P1e6,
}

turb_names::names!(Exceedance, "exceedance", {
    P2e1 => "2e-1" | "0.2",
    P1e1 => "1e-1" | "0.1",
    P1e2 => "1e-2" | "0.01",
    P1e3 => "1e-3" | "0.001",
    P1e4 => "1e-4",
    P1e5 => "1e-5",
    P1e6 => "1e-6",
});

/// The MIL-F-8785C table altitudes, ft.
pub const TABLE_ALTITUDE_FT: [f64; 12] = [
    500.0, 1750.0, 3750.0, 7500.0, 15000.0, 25000.0, 35000.0, 45000.0, 55000.0, 65000.0, 75000.0,
    80000.0,
];

/// The MIL-F-8785C table: sigma (ft/s) per exceedance row (2e-1 .. 1e-6) and altitude.
pub const TABLE_SIGMA_FT_S: [[f64; 12]; 7] = [
    [3.2, 2.2, 1.5, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0],
    [4.2, 3.6, 3.3, 1.6, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0],
    [6.6, 6.9, 7.4, 6.7, 4.6, 2.7, 0.4, 0.0, 0.0, 0.0, 0.0, 0.0],
    [8.6, 9.6, 10.6, 10.1, 8.0, 6.6, 5.0, 4.2, 2.7, 0.0, 0.0, 0.0],
    [11.8, 13.0, 16.0, 15.1, 11.6, 9.7, 8.1, 8.2, 7.9, 4.9, 3.2, 2.1],
    [15.6, 17.6, 23.0, 23.6, 22.1, 20.0, 16.0, 15.1, 12.1, 7.9, 6.2, 5.1],
    [18.7, 21.5, 28.4, 30.2, 30.7, 31.0, 25.2, 23.1, 17.5, 10.7, 8.4, 7.2],
];

impl Exceedance {
    /// Row index in [`TABLE_SIGMA_FT_S`].
    pub fn row(self) -> usize {
        self as usize
    }
    /// The probability value.
    pub fn probability(self) -> f64 {
        [2e-1, 1e-1, 1e-2, 1e-3, 1e-4, 1e-5, 1e-6][self.row()]
    }
}

/// Turbulence severity presets: W20 and the matching exceedance probability.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
#[cfg_attr(feature = "serde", derive(serde::Serialize, serde::Deserialize))]
#[cfg_attr(feature = "serde", serde(rename_all = "lowercase"))]
pub enum Severity {
    /// W20 = 15 kt, exceedance 1e-2.
    Light,
    /// W20 = 30 kt, exceedance 1e-3.
    Moderate,
    /// W20 = 45 kt, exceedance 1e-5.
    Severe,
}

impl Severity {
    /// Wind speed at 20 ft in ft/s (15, 30, 45 kt).
    pub fn w20_ft_s(self) -> f64 {
        FT_S_PER_KNOT
            * match self {
                Severity::Light => 15.0,
                Severity::Moderate => 30.0,
                Severity::Severe => 45.0,
            }
    }
    /// Exceedance probability used above 2000 ft.
    pub fn exceedance(self) -> Exceedance {
        match self {
            Severity::Light => Exceedance::P1e2,
            Severity::Moderate => Exceedance::P1e3,
            Severity::Severe => Exceedance::P1e5,
        }
    }
}

turb_names::names!(Severity, "severity", {
    Light => "light", Moderate => "moderate", Severe => "severe",
});

fn bracket(h_ft: f64) -> f64 {
    0.177 + 0.000823 * h_ft
}

/// Low-altitude parameters (8785C lengths) in feet: `([sigma_u, sigma_v, sigma_w], [L_u, L_v, L_w])`.
fn low_altitude_ft(h_ft: f64, w20_ft_s: f64) -> ([f64; 3], [f64; 3]) {
    let b = bracket(h_ft);
    let l_uv = h_ft / b.powf(1.2);
    let sw = 0.1 * w20_ft_s;
    let suv = sw / b.powf(0.4);
    ([suv, suv, sw], [l_uv, l_uv, h_ft])
}

/// sigma (ft/s) from the exceedance table, linear in altitude between table columns.
pub fn table_sigma_ft_s(h_ft: f64, exceedance: Exceedance) -> Result<f64> {
    let (lo, hi) = (TABLE_ALTITUDE_FT[0], TABLE_ALTITUDE_FT[11]);
    if !(h_ft.is_finite() && (lo..=hi).contains(&h_ft)) {
        return Err(SpectraError::InvalidParameter(turb_names::InvalidParameter::new(
            "altitude_ft (exceedance table)",
            "within 500-80000 ft",
            h_ft,
        )));
    }
    let row = &TABLE_SIGMA_FT_S[exceedance.row()];
    let i = TABLE_ALTITUDE_FT.partition_point(|&a| a <= h_ft).clamp(1, 11);
    let (a0, a1) = (TABLE_ALTITUDE_FT[i - 1], TABLE_ALTITUDE_FT[i]);
    Ok(row[i - 1] + (row[i] - row[i - 1]) * (h_ft - a0) / (a1 - a0))
}

/// Medium/high-altitude scale length, ft: 1750 (Dryden) or 2500 (von Karman).
pub fn medium_high_length_ft(model: Model) -> f64 {
    match model {
        Model::Dryden => 1750.0,
        Model::VonKarman => 2500.0,
    }
}

impl TurbulenceParams {
    /// Low-altitude model (`0 < h < 1000 ft`) from altitude and W20, in `units` (altitude,
    /// W20 and span in that unit). The specification says nothing below 10 ft (MATLAB
    /// clamps there); this takes any `h > 0`.
    pub fn low_altitude(
        spec: Specification,
        altitude: f64,
        w20: f64,
        span: f64,
        units: LengthUnit,
    ) -> Result<Self> {
        let h_ft = units.to_feet(positive("altitude", altitude)?);
        if h_ft > 1000.0 {
            return Err(SpectraError::InvalidParameter(turb_names::InvalidParameter::new(
                "altitude (low-altitude model, ft)",
                "<= 1000 ft",
                h_ft,
            )));
        }
        let w20_ft = units.to_feet(positive("w20", w20)?);
        let (s, l) = low_altitude_ft(h_ft, w20_ft);
        Self::from_feet(spec, s, l, span, units)
    }

    /// Medium/high-altitude model (`h >= 2000 ft` in the specification; the table is read
    /// from 500 ft up): isotropic, sigma from the exceedance table.
    pub fn medium_high(
        spec: Specification,
        model: Model,
        altitude: f64,
        exceedance: Exceedance,
        span: f64,
        units: LengthUnit,
    ) -> Result<Self> {
        let h_ft = units.to_feet(positive("altitude", altitude)?);
        let s = table_sigma_ft_s(h_ft, exceedance)?;
        if s <= 0.0 {
            return Err(SpectraError::InvalidParameter(turb_names::InvalidParameter::new(
                "sigma from the exceedance table (ft/s) at this altitude",
                "> 0 (the table has no turbulence here)",
                s,
            )));
        }
        let l = medium_high_length_ft(model);
        Self::from_feet(spec, [s; 3], [l; 3], span, units)
    }

    /// Any altitude: low altitude below 1000 ft, medium/high above 2000 ft, and parameter
    /// interpolation in between (see the module docs).
    pub fn from_altitude(
        spec: Specification,
        model: Model,
        altitude: f64,
        w20: f64,
        exceedance: Exceedance,
        span: f64,
        units: LengthUnit,
    ) -> Result<Self> {
        let h_ft = units.to_feet(positive("altitude", altitude)?);
        if h_ft <= 1000.0 {
            return Self::low_altitude(spec, altitude, w20, span, units);
        }
        if h_ft >= 2000.0 {
            return Self::medium_high(spec, model, altitude, exceedance, span, units);
        }
        let w20_ft = units.to_feet(positive("w20", w20)?);
        let (s0, l0) = low_altitude_ft(1000.0, w20_ft);
        let s1 = table_sigma_ft_s(2000.0, exceedance)?;
        let l1 = medium_high_length_ft(model);
        let t = (h_ft - 1000.0) / 1000.0;
        let s = s0.map(|s| s + (s1 - s) * t);
        let l = l0.map(|l| l + (l1 - l) * t);
        Self::from_feet(spec, s, l, span, units)
    }

    /// From values in feet (8785C lengths) to `units` and `spec`.
    fn from_feet(
        spec: Specification,
        s_ft: [f64; 3],
        l_ft: [f64; 3],
        span: f64,
        units: LengthUnit,
    ) -> Result<Self> {
        let p = Self::new(
            Specification::MilF8785C,
            s_ft.map(|v| units.from_feet(v)),
            l_ft.map(|v| units.from_feet(v)),
            span,
            units,
        )?;
        Ok(p.to_spec(spec))
    }
}
