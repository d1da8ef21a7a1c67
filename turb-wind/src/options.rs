//! The options of a wind environment, as every front end gives them (`turb wind` flattens
//! them; Python's `turb.WindConfig` and the scenario's `wind` sources build them): lengths
//! and speeds in the options' unit, converted to feet once here, in
//! [`WindOptions::config`].

use crate::environment::{NoiseSource, WindConfig};
use crate::error::Result;
use crate::gust::{Axis, GustStart, OneMinusCosine};
use crate::shear::{DEFAULT_POWER_EXPONENT, FlightPhase, Shear, ShearLaw};
use turb_filters::{Method, RateSigns};
use turb_lti_sim::NoiseOptions;
use turb_spectra::{IntensityOptions, LengthUnit, Model};

/// A 1-cosine gust in body axes, in the options' unit: `AXIS:AMPLITUDE:LENGTH:START` on the
/// command line (`w:3:80:5`).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct DiscreteGust {
    /// The body axis.
    pub axis: Axis,
    /// Amplitude, length/s (either sign).
    pub amplitude: f64,
    /// Build-up length.
    pub length: f64,
    /// Start time, s.
    pub start_s: f64,
}

impl std::str::FromStr for DiscreteGust {
    type Err = String;

    /// `AXIS:AMPLITUDE:LENGTH:START` (axis u, v or w; three finite numbers).
    fn from_str(text: &str) -> std::result::Result<Self, String> {
        let bad = |why: &str| {
            format!(
                "'{}': {why} (AXIS:AMPLITUDE:LENGTH:START, e.g. w:3:80:5)",
                turb_output::limits::quoted(text)
            )
        };
        let parts: Vec<&str> = text.split(':').collect();
        let [axis, amplitude, length, start] = parts[..] else { return Err(bad("four fields")) };
        let axis: Axis =
            axis.parse().map_err(|e: turb_names::ParseNameError| bad(&e.to_string()))?;
        let num = |s: &str, name: &str| {
            s.parse::<f64>()
                .ok()
                .filter(|v| v.is_finite())
                .ok_or_else(|| bad(&format!("{name} must be a finite number")))
        };
        Ok(DiscreteGust {
            axis,
            amplitude: num(amplitude, "amplitude")?,
            length: num(length, "length")?,
            start_s: num(start, "start")?,
        })
    }
}

/// Everything that defines a wind environment but the flight path and the step.
#[derive(Debug, Clone, PartialEq)]
#[cfg_attr(feature = "clap", derive(clap::Args))]
pub struct WindOptions {
    /// Spectral model: dryden or von-karman
    #[cfg_attr(feature = "clap", arg(long, value_enum))]
    pub model: Model,
    #[allow(missing_docs)] // flattened: documented on its own type
    #[cfg_attr(feature = "clap", command(flatten))]
    pub intensity: IntensityOptions,
    /// Mean wind at 20 ft, length/s [default: --w20, or the severity's]
    #[cfg_attr(feature = "clap", arg(long, allow_hyphen_values = true))]
    pub mean_wind: Option<f64>,
    /// Direction the mean wind comes from, deg clockwise from north
    #[cfg_attr(feature = "clap", arg(long, default_value_t = 0.0, allow_hyphen_values = true))]
    pub wind_direction: f64,
    /// Mean-wind profile with height
    #[cfg_attr(feature = "clap", arg(long, value_enum, default_value = "none"))]
    pub shear: ShearLaw,
    /// Flight phase of the logarithmic profile's roughness length (c: 0.15 ft, other: 2 ft)
    #[cfg_attr(feature = "clap", arg(long, value_enum, default_value = "c"))]
    pub flight_phase: FlightPhase,
    /// Exponent of the power-law profile
    #[cfg_attr(
        feature = "clap",
        arg(long, default_value_t = DEFAULT_POWER_EXPONENT, allow_hyphen_values = true)
    )]
    pub shear_exponent: f64,
    /// A 1-cosine gust AXIS:AMPLITUDE:LENGTH:START (axis u, v or w in body axes; amplitude
    /// length/s; build-up length; start time s), repeatable
    #[cfg_attr(feature = "clap", arg(long, allow_hyphen_values = true))]
    pub discrete_gust: Vec<DiscreteGust>,
    /// Smallest airspeed the turbulence models take (hover), length/s [default: 1 ft/s]
    #[cfg_attr(feature = "clap", arg(long, allow_hyphen_values = true))]
    pub airspeed_floor: Option<f64>,
    /// Realization method (state-space methods)
    #[cfg_attr(feature = "clap", arg(long, value_enum, default_value = "zoh"))]
    pub method: Method,
    #[allow(missing_docs)] // flattened: documented on its own type
    #[cfg_attr(feature = "clap", command(flatten))]
    pub noise: NoiseOptions,
    /// Sign pair of the q and r filters
    #[cfg_attr(
        feature = "clap",
        arg(long, value_enum, default_value = "+q-r", allow_hyphen_values = true)
    )]
    pub signs: RateSigns,
}

impl WindOptions {
    /// The defaults of every option but the model and the intensities: wind from north, no
    /// shear, flight phase c, the 1/7 power law's exponent, no gusts, the 1 ft/s floor, ZOH,
    /// seed 0, `+q-r`.
    pub fn new(model: Model, intensity: IntensityOptions) -> Self {
        Self {
            model,
            intensity,
            mean_wind: None,
            wind_direction: 0.0,
            shear: ShearLaw::None,
            flight_phase: FlightPhase::C,
            shear_exponent: DEFAULT_POWER_EXPONENT,
            discrete_gust: Vec::new(),
            airspeed_floor: None,
            method: Method::Zoh,
            noise: NoiseOptions::default(),
            signs: RateSigns::default(),
        }
    }

    /// The environment's configuration at step `dt_s` (every length and speed converted
    /// from the options' unit to ft), drawing the options' noise: the stream `common_noise`
    /// names, or `own` (a command's tag such as [`WIND_STREAM`](crate::WIND_STREAM), or a scenario source's name).
    pub fn config(&self, dt_s: f64, own: &str) -> Result<WindConfig> {
        self.config_drawing(dt_s, self.noise.source(own))
    }

    /// [`WindOptions::config`] drawing `noise` instead of the options' own.
    pub fn config_drawing(&self, dt_s: f64, noise: NoiseSource) -> Result<WindConfig> {
        let ft = self.intensity.units.to_feet(1.0);
        let scaled = |v: Option<f64>| v.map(|x| x * ft);
        let intensity = IntensityOptions {
            w20: scaled(self.intensity.w20),
            span: self.intensity.span * ft,
            units: LengthUnit::Feet,
            ..self.intensity
        };
        let mut cfg = WindConfig::new(self.model, intensity.description(None, (None, None)), dt_s);
        cfg.method = self.method;
        cfg.noise = noise;
        cfg.signs = self.signs;
        cfg.wind_from_deg = self.wind_direction;
        cfg.mean_wind_20ft_ft_s = scaled(self.mean_wind);
        cfg.shear = Shear::from_law(self.shear, self.flight_phase, self.shear_exponent)?;
        if let Some(floor) = self.airspeed_floor {
            cfg.airspeed_floor_ft_s = crate::error::positive("airspeed_floor", floor)? * ft;
        }
        cfg.gusts = self
            .discrete_gust
            .iter()
            .map(|g| OneMinusCosine {
                axis: g.axis,
                amplitude_ft_s: g.amplitude * ft,
                length_ft: g.length * ft,
                start: GustStart::TimeS(g.start_s),
            })
            .collect();
        Ok(cfg)
    }
}
