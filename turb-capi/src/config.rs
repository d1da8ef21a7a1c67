//! The two ways to configure a wind environment through the ABI: a JSON object with the
//! keys of a scenario's `wind` source (`scenarios/README.md`; no trajectory: the caller
//! steps the flight state) plus the step `dt_s`, or the C struct [`TurbWindSettings`] for the
//! common case. Both give [`WindOptions`] and a step, which [`WindOptions::config`] checks;
//! every length and speed is in ft.

use serde::{Deserialize, Deserializer};
use std::str::FromStr;
use turb_filters::{Method, RateSigns};
use turb_names::ParseNameError;
use turb_spectra::{Exceedance, IntensityOptions, LengthUnit, Model, Severity, Specification};
use turb_wind::{Axis, DEFAULT_POWER_EXPONENT, DiscreteGust, FlightPhase, ShearLaw, WindOptions};

/// The common case as a C struct: a low-altitude MIL-F-8785C environment with the default
/// realization (ZOH), no shear and no discrete gusts.
#[repr(C)]
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct TurbWindSettings {
    /// `TURB_DRYDEN` (0) or `TURB_VON_KARMAN` (1).
    pub model: i32,
    /// Wind speed at 20 ft, ft/s (> 0): the low-altitude intensities.
    pub w20_ft_s: f64,
    /// Span b, ft (> 0; a rotorcraft: 4 R).
    pub span_ft: f64,
    /// Mean wind at 20 ft, ft/s; NaN for the W20.
    pub mean_wind_ft_s: f64,
    /// Where the mean wind comes from, deg clockwise from north.
    pub wind_from_deg: f64,
    /// Time step, s (> 0).
    pub dt_s: f64,
    /// Seed of the noise streams.
    pub seed: u64,
}

/// `TurbWindSettings::model` of the Dryden model.
pub const TURB_DRYDEN: i32 = 0;
/// `TurbWindSettings::model` of the von Karman model.
pub const TURB_VON_KARMAN: i32 = 1;

impl TurbWindSettings {
    /// The options and the step.
    pub(crate) fn options(&self) -> Result<(WindOptions, f64), String> {
        let model = match self.model {
            TURB_DRYDEN => Model::Dryden,
            TURB_VON_KARMAN => Model::VonKarman,
            m => {
                return Err(format!(
                    "model: {m} is neither TURB_DRYDEN (0) nor TURB_VON_KARMAN (1)"
                ));
            }
        };
        let intensity = IntensityOptions {
            spec: Specification::MilF8785C,
            w20: Some(self.w20_ft_s),
            severity: None,
            exceedance: None,
            span: self.span_ft,
            units: LengthUnit::Feet,
        };
        let mut options = WindOptions::new(model, intensity);
        options.mean_wind = (!self.mean_wind_ft_s.is_nan()).then_some(self.mean_wind_ft_s);
        options.wind_direction = self.wind_from_deg;
        options.noise.seed = self.seed;
        Ok((options, self.dt_s))
    }
}

/// A 1-cosine gust of the JSON configuration.
#[derive(Debug, Clone, Deserialize)]
#[serde(deny_unknown_fields)]
struct GustKeys {
    #[serde(deserialize_with = "named")]
    axis: Axis,
    amplitude_ft_s: f64,
    length_ft: f64,
    start_s: f64,
}

/// The JSON configuration: a scenario's `wind` source keys without the trajectory, and
/// `dt_s`.
#[derive(Debug, Clone, Deserialize)]
#[serde(deny_unknown_fields)]
struct WindKeys {
    #[serde(deserialize_with = "named")]
    model: Model,
    #[serde(default, deserialize_with = "named_opt")]
    spec: Option<Specification>,
    #[serde(default, deserialize_with = "named_opt")]
    method: Option<Method>,
    w20_ft_s: Option<f64>,
    #[serde(default, deserialize_with = "named_opt")]
    severity: Option<Severity>,
    #[serde(default, deserialize_with = "named_opt")]
    exceedance: Option<Exceedance>,
    span_ft: f64,
    mean_wind_ft_s: Option<f64>,
    #[serde(default)]
    wind_from_deg: f64,
    #[serde(default, deserialize_with = "named_opt")]
    shear: Option<ShearLaw>,
    #[serde(default, deserialize_with = "named_opt")]
    flight_phase: Option<FlightPhase>,
    shear_exponent: Option<f64>,
    airspeed_floor_ft_s: Option<f64>,
    #[serde(default)]
    discrete_gusts: Vec<GustKeys>,
    #[serde(default, deserialize_with = "named_opt")]
    signs: Option<RateSigns>,
    #[serde(default)]
    seed: u64,
    dt_s: f64,
}

/// The options and step of a JSON configuration; errors name the key.
pub(crate) fn from_json(text: &str) -> Result<(WindOptions, f64), String> {
    let de = &mut serde_json::Deserializer::from_str(text);
    let keys: WindKeys = serde_path_to_error::deserialize(de).map_err(|e| key_error(&e))?;
    let intensity = IntensityOptions {
        spec: keys.spec.unwrap_or(Specification::MilF8785C),
        w20: keys.w20_ft_s,
        severity: keys.severity,
        exceedance: keys.exceedance,
        span: keys.span_ft,
        units: LengthUnit::Feet,
    };
    let mut options = WindOptions::new(keys.model, intensity);
    options.mean_wind = keys.mean_wind_ft_s;
    options.wind_direction = keys.wind_from_deg;
    options.shear = keys.shear.unwrap_or(ShearLaw::None);
    options.flight_phase = keys.flight_phase.unwrap_or(FlightPhase::C);
    options.shear_exponent = keys.shear_exponent.unwrap_or(DEFAULT_POWER_EXPONENT);
    options.discrete_gust = keys
        .discrete_gusts
        .iter()
        .map(|g| DiscreteGust {
            axis: g.axis,
            amplitude: g.amplitude_ft_s,
            length: g.length_ft,
            start_s: g.start_s,
        })
        .collect();
    options.airspeed_floor = keys.airspeed_floor_ft_s;
    options.method = keys.method.unwrap_or(Method::Zoh);
    options.signs = keys.signs.unwrap_or_default();
    options.noise.seed = keys.seed;
    Ok((options, keys.dt_s))
}

/// A JSON error with the key it is about.
pub(crate) fn key_error(e: &serde_path_to_error::Error<serde_json::Error>) -> String {
    let path = e.path().to_string();
    if path == "." { e.inner().to_string() } else { format!("key '{path}': {}", e.inner()) }
}

pub(crate) fn named<'de, D: Deserializer<'de>, T: FromStr<Err = ParseNameError>>(
    d: D,
) -> Result<T, D::Error> {
    let s = String::deserialize(d)?;
    s.parse().map_err(serde::de::Error::custom)
}

pub(crate) fn named_opt<'de, D: Deserializer<'de>, T: FromStr<Err = ParseNameError>>(
    d: D,
) -> Result<Option<T>, D::Error> {
    Option::<String>::deserialize(d)?
        .map(|s| s.parse().map_err(serde::de::Error::custom))
        .transpose()
}
