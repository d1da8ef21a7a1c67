//! The scenario file schema (TOML). Every table rejects unknown keys; units are in the key
//! names (feet, seconds, as the thesis). See `scenarios/README.md` for a worked example.

use serde::{Deserialize, Deserializer};
use std::collections::BTreeMap;
use std::str::FromStr;
use turb_ade::BtVariant;
use turb_analysis::{Detrend, Window};
use turb_ceti::CetiKind;
use turb_filters::{Method, RateSigns};
use turb_names::ParseNameError;
use turb_spectra::{
    Component, Exceedance, LengthUnit, Model, Severity, Specification, TurbulenceSpec,
};
use turb_vehicles::Stabilization;

/// The variant structs of a table whose entries pick their variant with `kind`.
trait Kinded: Sized {
    /// The table (`sources`, `studies`).
    const TABLE: &'static str;
    /// The kinds, in order.
    const KINDS: &'static [&'static str];
    /// The entry `v` (its `kind` removed) as the variant `kind`; `None` for an unknown kind.
    fn from_kind(kind: &str, v: toml::Value) -> Option<Result<Self, VariantError>>;
}

/// Where in an entry a variant failed (the path below the entry, `.` for the entry) and why.
type VariantError = (String, String);

fn variant<T: serde::de::DeserializeOwned>(v: toml::Value) -> Result<T, VariantError> {
    serde_path_to_error::deserialize(v)
        .map_err(|e| (e.path().to_string(), e.into_inner().message().trim().to_string()))
}

impl Kinded for Source {
    const TABLE: &'static str = "sources";
    const KINDS: &'static [&'static str] =
        &["theoretical", "wind", "ceti", "ade", "iris-ade", "hybrid", "field"];
    fn from_kind(kind: &str, v: toml::Value) -> Option<Result<Self, VariantError>> {
        Some(match kind {
            "theoretical" => variant(v).map(Source::Theoretical),
            "wind" => variant(v).map(Source::Wind),
            "ceti" => variant(v).map(Source::Ceti),
            "ade" => variant(v).map(Source::Ade),
            "iris-ade" => variant(v).map(Source::IrisAde),
            "hybrid" => variant(v).map(Source::Hybrid),
            "field" => variant(v).map(Source::Field),
            _ => return None,
        })
    }
}

impl Kinded for Study {
    const TABLE: &'static str = "studies";
    const KINDS: &'static [&'static str] = &[
        "variance-vs-dt",
        "method-psd",
        "ceti-fit",
        "iris-frequency-response",
        "rotor-field",
        "blade-element",
    ];
    fn from_kind(kind: &str, v: toml::Value) -> Option<Result<Self, VariantError>> {
        Some(match kind {
            "variance-vs-dt" => variant(v).map(Study::VarianceVsDt),
            "method-psd" => variant(v).map(Study::MethodPsd),
            "ceti-fit" => variant(v).map(Study::CetiFit),
            "iris-frequency-response" => variant(v).map(Study::IrisFrequencyResponse),
            "ceti-ade-fidelity" => variant(v).map(Study::CetiAdeFidelity),
            "ceti-ade-sensitivity" => variant(v).map(Study::CetiAdeSensitivity),
            "ceti-extraction" => variant(v).map(Study::CetiExtraction),
            "rotor-field" => variant(v).map(Study::RotorField),
            "blade-element" => variant(v).map(Study::BladeElement),
            _ => return None,
        })
    }
}

/// A table of `[TABLE.NAME]` entries whose `kind` selects a variant. Each entry is read into
/// its variant's struct directly, not through serde's internally tagged enums (which buffer
/// the entry and lose the path), so an error names the whole key: `sources.NAME.method`.
fn kinded<'de, D: Deserializer<'de>, T: Kinded>(d: D) -> Result<BTreeMap<String, T>, D::Error> {
    use serde::de::Error;
    let raw = BTreeMap::<String, toml::Table>::deserialize(d)?;
    let mut out = BTreeMap::new();
    for (name, mut table) in raw {
        let key = format!("{}.{name}", T::TABLE);
        let kinds = T::KINDS.join(", ");
        let kind = match table.remove("kind") {
            Some(toml::Value::String(k)) => k,
            Some(_) => return Err(D::Error::custom(format!("key '{key}.kind': not a string"))),
            None => return Err(D::Error::custom(format!("key '{key}.kind': missing ({kinds})"))),
        };
        let entry = T::from_kind(&kind, toml::Value::Table(table)).ok_or_else(|| {
            D::Error::custom(format!("key '{key}.kind': '{kind}' is not one of {kinds}"))
        })?;
        let entry = entry.map_err(|(path, message)| {
            let at = if path == "." { key.clone() } else { format!("{key}.{path}") };
            D::Error::custom(format!("key '{at}': {message}"))
        })?;
        out.insert(name, entry);
    }
    Ok(out)
}

/// A name of a library enum, parsed by its `FromStr` (the command line's spelling, aliases
/// included, and its error).
fn named<'de, D: Deserializer<'de>, T: FromStr<Err = ParseNameError>>(d: D) -> Result<T, D::Error> {
    let s = String::deserialize(d)?;
    s.parse().map_err(serde::de::Error::custom)
}

fn named_opt<'de, D: Deserializer<'de>, T: FromStr<Err = ParseNameError>>(
    d: D,
) -> Result<Option<T>, D::Error> {
    let s = Option::<String>::deserialize(d)?;
    s.map(|s| s.parse().map_err(serde::de::Error::custom)).transpose()
}

fn named_vec<'de, D: Deserializer<'de>, T: FromStr<Err = ParseNameError>>(
    d: D,
) -> Result<Vec<T>, D::Error> {
    let v = Vec::<String>::deserialize(d)?;
    v.iter().map(|s| s.parse().map_err(serde::de::Error::custom)).collect()
}

/// A whole study: named turbulence sources, vehicles, simulations, analyses, studies and
/// figures. Names (the table keys) become file names in the output folder.
#[derive(Debug, Clone, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Scenario {
    /// Name, time base and seed.
    pub scenario: Header,
    /// Turbulence sources by name.
    #[serde(default, deserialize_with = "kinded")]
    pub sources: BTreeMap<String, Source>,
    /// Vehicles by name.
    #[serde(default)]
    pub vehicles: BTreeMap<String, VehicleSpec>,
    /// Simulations by name (a vehicle driven by a source).
    #[serde(default)]
    pub simulations: BTreeMap<String, Simulation>,
    /// Welch options, comparisons and coherences.
    #[serde(default)]
    pub analysis: Analysis,
    /// Studies beyond series and spectra (each writes its own CSV and figure).
    #[serde(default, deserialize_with = "kinded")]
    pub studies: BTreeMap<String, Study>,
    /// Figures by name.
    #[serde(default)]
    pub figures: BTreeMap<String, Figure>,
}

impl Scenario {
    /// A quick version of the study (for a first look and for tests): every duration capped
    /// at `max_duration_s` and one realization per study point. Spectra, seeds and options
    /// are unchanged, so its numbers are a shorter sample of the same processes.
    pub fn quick(mut self, max_duration_s: f64) -> Self {
        self.scenario.duration_s = self.scenario.duration_s.min(max_duration_s);
        for st in self.studies.values_mut() {
            match st {
                Study::VarianceVsDt(v) => {
                    v.duration_s = v.duration_s.min(max_duration_s);
                    v.realizations = 1;
                }
                Study::MethodPsd(m) => m.duration_s = m.duration_s.min(max_duration_s),
                Study::RotorField(r) => r.duration_s = r.duration_s.min(max_duration_s),
                Study::BladeElement(b) => b.duration_s = b.duration_s.min(max_duration_s),
                Study::CetiFit(_)
                | Study::IrisFrequencyResponse(_)
                | Study::CetiAdeFidelity(_)
                | Study::CetiAdeSensitivity(_)
                | Study::CetiExtraction(_) => {}
            }
        }
        self
    }
}

/// `[scenario]`: what the study is and its time base.
#[derive(Debug, Clone, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Header {
    /// Short name (the output folder of `cargo xtask reproduce`).
    pub name: String,
    /// One-line title.
    pub title: String,
    /// Longer description.
    #[serde(default)]
    pub description: String,
    /// Sample step, s (the thesis: 0.01 s, 100 Hz).
    pub dt_s: f64,
    /// Duration of every series, s.
    pub duration_s: f64,
    /// Base seed; a source's own `seed` overrides it.
    pub seed: u64,
}

/// A turbulence source (`kind` selects the variant).
// A few hundred bytes per source of a scenario parsed once: boxing the theoretical variant
// would buy nothing and add a dereference to every match.
#[allow(clippy::large_enum_variant)]
#[derive(Debug, Clone)]
pub enum Source {
    /// Dryden or von Karman gusts u v w p q r (ft/s, rad/s).
    Theoretical(TheoreticalSource),
    /// The wind along a flight path: body-axis u v w p q r (ft/s, rad/s) from a trajectory.
    Wind(WindSource),
    /// CETI control histories (UH-60: lat lon ped col, in; Iris+: lon).
    Ceti(CetiSource),
    /// The gust equivalent (ADE) of a UH-60 CETI source through a vehicle's gust matrix.
    Ade(AdeSource),
    /// The Iris ADE (thesis eq. 25, M_q = 0): u_t from a lagged Iris CETI source.
    IrisAde(IrisAdeSource),
    /// The thesis's Hybrid model.
    Hybrid(HybridSource),
    /// The correlated field at a multirotor's hubs: `u v w` per rotor (ft/s).
    Field(FieldSource),
}

/// `kind = "field"`: the correlated field ([`turb_field`]) at the rotor hubs of a vehicle,
/// channels `u_LABEL v_LABEL w_LABEL` per rotor (ft/s, body axes; the labels are the
/// preset's, `rotor1` ..). A simulation of that vehicle flies it through its per-rotor
/// inputs ([`turb_vehicles::rotor_gusts`]).
#[derive(Debug, Clone, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct FieldSource {
    /// A theoretical source, in ft, whose turbulence the field has: its model, spec,
    /// intensities, lengths and airspeed (its method, span and signs do not apply; its noise
    /// is its own, not this source's).
    pub turbulence: String,
    /// A vehicle of the scenario, a preset with a rotor model: the points are its hubs.
    pub vehicle: String,
    /// `isotropic` (default: the exact coherence of the model), `iec` or `davenport`.
    #[serde(default, deserialize_with = "named")]
    pub coherence: turb_field::CoherenceModel,
    /// The Davenport decay constant (default 7).
    pub decay: Option<f64>,
    /// The synthesis block, s (default: the field's choice, `turb_field::ValidField::new`).
    pub block_s: Option<f64>,
    /// Blade stations as fractions `r / R` in `(0, 1]`: blade-element sampling
    /// ([`crate::blade_element`]) of the modal field; the channels are then each hub's
    /// `u v w` (its normal component the disk's mean `w_0`) and each disk's rates
    /// `p_LABEL q_LABEL r_LABEL` (rad/s). Absent: the field at the hubs.
    pub stations: Option<Vec<f64>>,
    /// Fourier modes per field of the modal field (default 256). Giving it, `stations` or
    /// `sweep_velocity_ft_s` makes the field the modal one (`turb_field::modes`).
    pub modes: Option<usize>,
    /// The modal field's random-sweeping velocity, ft/s rms per component (default 0: frozen);
    /// with it the turbulence's airspeed may be 0 (hover).
    pub sweep_velocity_ft_s: Option<f64>,
    /// Seed (default: the scenario's).
    pub seed: Option<u64>,
    /// Draw the noise of the source of this name instead of this source's own.
    pub common_noise: Option<String>,
}

impl FieldSource {
    /// Whether the field is the modal one (blade stations, modes or sweeping given).
    pub fn is_modal(&self) -> bool {
        self.stations.is_some() || self.modes.is_some() || self.sweep_velocity_ft_s.is_some()
    }
}

/// `kind = "theoretical"`.
#[derive(Debug, Clone, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct TheoreticalSource {
    /// `dryden` or `von-karman`.
    #[serde(deserialize_with = "named")]
    pub model: Model,
    /// `mil-f-8785c` (default) or `mil-hdbk-1797`.
    #[serde(default = "default_spec", deserialize_with = "named")]
    pub spec: Specification,
    /// Realization: zoh (default), tustin, recursive, exact, sinusoids, fft.
    #[serde(default = "default_method", deserialize_with = "named")]
    pub method: Method,
    /// Altitude above ground, ft (with `w20_ft_s` or `severity` below 2000 ft; the
    /// low-altitude model below 1000 ft, the exceedance table above 2000 ft, both
    /// interpolated between).
    pub altitude_ft: Option<f64>,
    /// Altitude above ground, m (instead of `altitude_ft`).
    pub altitude_m: Option<f64>,
    /// Wind speed at 20 ft, ft/s.
    pub w20_ft_s: Option<f64>,
    /// Wind speed at 20 ft (6 m), m/s.
    pub w20_m_s: Option<f64>,
    /// `light`, `moderate` or `severe` (its W20 and exceedance probability).
    #[serde(default, deserialize_with = "named_opt")]
    pub severity: Option<Severity>,
    /// Exceedance row of the medium/high-altitude table: 2e-1, 1e-1, 1e-2, 1e-3, 1e-4, 1e-5,
    /// 1e-6 (default 1e-2, or the severity's).
    #[serde(default, deserialize_with = "named_opt")]
    pub exceedance: Option<Exceedance>,
    /// Isotropic intensity, ft/s (with `length_ft`, instead of altitude).
    pub sigma_ft_s: Option<f64>,
    /// Isotropic intensity, m/s (with `length_m`).
    pub sigma_m_s: Option<f64>,
    /// Isotropic scale length, ft.
    pub length_ft: Option<f64>,
    /// Isotropic scale length, m.
    pub length_m: Option<f64>,
    /// Airspeed (the thesis hovers in wind: V = W20), ft/s.
    pub airspeed_ft_s: Option<f64>,
    /// Airspeed, m/s (instead of `airspeed_ft_s`).
    pub airspeed_m_s: Option<f64>,
    /// Span (rotorcraft: 4 R), ft.
    pub span_ft: Option<f64>,
    /// Span, m (instead of `span_ft`).
    pub span_m: Option<f64>,
    /// Rate-gust signs: `+q-r` (default, MIL-F-8785C upper signs), `+q+r` (JSBSim), `-q+r`.
    #[serde(default, deserialize_with = "named")]
    pub signs: RateSigns,
    /// Seed (default: the scenario's).
    pub seed: Option<u64>,
    /// Draw the noise of the source of this name (its seed and streams: a paired
    /// comparison with common random numbers) instead of this source's own.
    pub common_noise: Option<String>,
    /// Also run this many independent realizations (>= 2; a state-space method) of the
    /// record, realization 0 being the series written, and record each component's mean
    /// and RMS across them with standard errors ([`turb_ensemble`]).
    pub realizations: Option<usize>,
}

impl TheoreticalSource {
    /// The unit the source is given in: every length and speed key in feet (`_ft`, `_ft_s`)
    /// or every one in metres (`_m`, `_m_s`), never a mix.
    pub fn units(&self) -> Result<LengthUnit, String> {
        let feet = [self.altitude_ft, self.w20_ft_s, self.sigma_ft_s, self.length_ft]
            .into_iter()
            .chain([self.airspeed_ft_s, self.span_ft])
            .any(|v| v.is_some());
        let metres = [self.altitude_m, self.w20_m_s, self.sigma_m_s, self.length_m]
            .into_iter()
            .chain([self.airspeed_m_s, self.span_m])
            .any(|v| v.is_some());
        match (feet, metres) {
            (true, true) => {
                Err("give every length and speed in ft or every one in m, not both".into())
            }
            (false, true) => Ok(LengthUnit::Meters),
            _ => Ok(LengthUnit::Feet),
        }
    }

    /// The description, in the source's unit ([`Self::units`]).
    pub fn description(&self) -> Result<TurbulenceSpec, String> {
        let units = self.units()?;
        let pick =
            |ft: Option<f64>, m: Option<f64>| if units == LengthUnit::Meters { m } else { ft };
        Ok(TurbulenceSpec {
            spec: self.spec,
            altitude: pick(self.altitude_ft, self.altitude_m),
            w20: pick(self.w20_ft_s, self.w20_m_s),
            severity: self.severity,
            exceedance: self.exceedance,
            sigma: pick(self.sigma_ft_s, self.sigma_m_s),
            length: pick(self.length_ft, self.length_m),
            span: pick(self.span_ft, self.span_m).ok_or("give span_ft (or span_m)")?,
            units,
        })
    }

    /// The airspeed, ft/s (given as `airspeed_ft_s` or `airspeed_m_s`).
    pub fn airspeed_ft_s(&self) -> Result<f64, String> {
        match self.units()? {
            LengthUnit::Meters => self.airspeed_m_s.map(|v| LengthUnit::Meters.to_feet(v)),
            LengthUnit::Feet => self.airspeed_ft_s,
        }
        .ok_or_else(|| "give airspeed_ft_s (or airspeed_m_s)".to_string())
    }
}

fn default_spec() -> Specification {
    Specification::MilF8785C
}
fn default_method() -> Method {
    Method::Zoh
}

/// `kind = "wind"`: the wind environment ([`turb_wind`]) along a trajectory file; every
/// length and speed key in ft.
#[derive(Debug, Clone, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct WindSource {
    /// Trajectory CSV (relative to the scenario file) with the columns `time` (s),
    /// `height` (above ground), `airspeed` (true, relative to the air mass), `phi`, `theta`,
    /// `psi` (3-2-1 attitude), at any increasing times: interpolated linearly onto the
    /// scenario's samples, which it must cover.
    pub trajectory: String,
    /// Length unit of the trajectory's height and airspeed: `ft` (default) or `m`.
    #[serde(default = "default_feet", deserialize_with = "named")]
    pub trajectory_units: LengthUnit,
    /// Angle unit of the trajectory's attitude: `rad` (default) or `deg`.
    #[serde(default = "default_rad", deserialize_with = "named")]
    pub angles: turb_wind::AngleUnit,
    /// `dryden` or `von-karman`.
    #[serde(deserialize_with = "named")]
    pub model: Model,
    /// `mil-f-8785c` (default) or `mil-hdbk-1797`.
    #[serde(default = "default_spec", deserialize_with = "named")]
    pub spec: Specification,
    /// A state-space realization: zoh (default), tustin, recursive, exact.
    #[serde(default = "default_method", deserialize_with = "named")]
    pub method: Method,
    /// Wind speed at 20 ft, ft/s (the low-altitude intensities).
    pub w20_ft_s: Option<f64>,
    /// `light`, `moderate` or `severe` (its W20 and exceedance probability).
    #[serde(default, deserialize_with = "named_opt")]
    pub severity: Option<Severity>,
    /// Exceedance row above 1000 ft (default 1e-2, or the severity's).
    #[serde(default, deserialize_with = "named_opt")]
    pub exceedance: Option<Exceedance>,
    /// Span (rotorcraft: 4 R), ft.
    pub span_ft: f64,
    /// Mean wind at 20 ft, ft/s (default the turbulence's W20).
    pub mean_wind_ft_s: Option<f64>,
    /// Where the mean wind comes from, deg clockwise from north (default 0).
    #[serde(default)]
    pub wind_from_deg: f64,
    /// Mean-wind profile: `none` (default), `log`, `power`.
    #[serde(default = "default_shear", deserialize_with = "named")]
    pub shear: turb_wind::ShearLaw,
    /// Flight phase of the log law's roughness: `c` (default, 0.15 ft) or `other` (2 ft).
    #[serde(default = "default_phase", deserialize_with = "named")]
    pub flight_phase: turb_wind::FlightPhase,
    /// Power-law exponent (default 1/7).
    #[serde(default = "default_exponent")]
    pub shear_exponent: f64,
    /// Smallest airspeed the turbulence models take (hover), ft/s (default 1).
    pub airspeed_floor_ft_s: Option<f64>,
    /// 1-cosine gusts in body axes.
    #[serde(default)]
    pub discrete_gusts: Vec<DiscreteGustKeys>,
    /// Rate-gust signs (default `+q-r`).
    #[serde(default, deserialize_with = "named")]
    pub signs: RateSigns,
    /// Seed (default: the scenario's).
    pub seed: Option<u64>,
    /// Draw the noise of the source of this name (its seed and streams: a paired
    /// comparison with common random numbers) instead of this source's own.
    pub common_noise: Option<String>,
    /// Also fly the path through this many independent realizations (>= 2; realization 0
    /// is the series written) and record the mean square of each normalized output
    /// `u_g / sigma_u ...` across them, with its standard error.
    pub realizations: Option<usize>,
}

/// `[[sources.NAME.discrete_gusts]]`: a MIL-F-8785C 1-cosine gust of one body axis.
#[derive(Debug, Clone, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct DiscreteGustKeys {
    /// `u`, `v` or `w`.
    #[serde(deserialize_with = "named")]
    pub axis: turb_wind::Axis,
    /// Amplitude, ft/s (either sign).
    pub amplitude_ft_s: f64,
    /// Build-up length, ft.
    pub length_ft: f64,
    /// Start time, s.
    pub start_s: f64,
}

fn default_feet() -> LengthUnit {
    LengthUnit::Feet
}
fn default_rad() -> turb_wind::AngleUnit {
    turb_wind::AngleUnit::Rad
}
fn default_shear() -> turb_wind::ShearLaw {
    turb_wind::ShearLaw::None
}
fn default_phase() -> turb_wind::FlightPhase {
    turb_wind::FlightPhase::C
}
fn default_exponent() -> f64 {
    turb_wind::DEFAULT_POWER_EXPONENT
}

/// `kind = "ceti"`.
#[derive(Debug, Clone, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct CetiSource {
    /// `uh60` or `iris-plus`.
    #[serde(deserialize_with = "named")]
    pub model: CetiKind,
    /// sigma_v = sigma_w, ft/s (UH-60).
    pub sigma_ft_s: Option<f64>,
    /// Mean wind U0, ft/s (UH-60).
    pub u0_ft_s: Option<f64>,
    /// Length L, ft (UH-60; default the rotor radius 26.83 ft).
    #[serde(default = "default_length")]
    pub length_ft: f64,
    /// The alternative published UH-60 coefficient set.
    #[serde(default)]
    pub alternative: bool,
    /// The white noise: `unit-intensity` (default; statistics independent of the step) or
    /// `unit-variance-samples` (MATLAB `randn` held over each step: intensity dt, so every
    /// RMS scales with sqrt(dt)).
    #[serde(default)]
    pub noise: turb_ceti::NoiseConvention,
    /// Seed (default: the scenario's).
    pub seed: Option<u64>,
    /// Draw the noise of the source of this name (its seed and streams: a paired
    /// comparison with common random numbers) instead of this source's own.
    pub common_noise: Option<String>,
}

fn default_length() -> f64 {
    26.83
}

/// `kind = "ade"`.
#[derive(Debug, Clone, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct AdeSource {
    /// The CETI source mapped (its histories, sample for sample).
    pub ceti: String,
    /// The vehicle whose B is B_CETI and whose A (or Bt) gives the gust matrix.
    pub vehicle: String,
    /// `columns`, `columns-no-kinematics` or `physics`.
    pub bt: BtVariant,
    /// Row weighting of the fit: `none` (default, the thesis's) or `row-norm`
    /// (unit-invariant).
    #[serde(default)]
    pub weighting: turb_ade::Weighting,
    /// Units of the vehicle's velocity states in the fit: `ft` (default, the model's) or `m`
    /// ([`turb_vehicles::LinearVehicle::with_velocities_in_m_s`]). The gusts come out in
    /// ft/s and rad/s either way; the unweighted fit moves with the units, the row-norm one
    /// does not.
    #[serde(default)]
    pub fit_units: FitUnits,
}

/// The units of a vehicle's velocity states in an ADE fit.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default, Deserialize)]
#[serde(rename_all = "lowercase")]
pub enum FitUnits {
    /// ft/s, as the model is written.
    #[default]
    Ft,
    /// m/s.
    M,
}

/// `kind = "iris-ade"`.
#[derive(Debug, Clone, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct IrisAdeSource {
    /// The Iris CETI source (`lon`).
    pub ceti: String,
    /// The 4-state Iris longitudinal vehicle (states u q theta delta_lag).
    pub vehicle: String,
}

/// `kind = "hybrid"`.
#[derive(Debug, Clone, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct HybridSource {
    /// UH-60 collective CETI sigma_w, ft/s.
    pub sigma_ft_s: f64,
    /// UH-60 CETI mean wind, ft/s.
    pub u0_ft_s: f64,
    /// UH-60 CETI length, ft.
    #[serde(default = "default_length")]
    pub length_ft: f64,
    /// Scale of u_t and v_t (default the thesis's 0.2, chosen for the identified Iris K).
    pub lateral_scale: Option<f64>,
    /// Or a theoretical source whose analytic sigma_u the u_t and v_t RMS are calibrated to.
    pub calibrate_to: Option<String>,
    /// Seed (default: the scenario's).
    pub seed: Option<u64>,
    /// Draw the noise of the source of this name (its seed and streams: a paired
    /// comparison with common random numbers) instead of this source's own.
    pub common_noise: Option<String>,
}

/// A vehicle: a preset or a model file, optionally stabilized.
#[derive(Debug, Clone, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct VehicleSpec {
    /// Preset name (one of [`turb_vehicles::Preset::NAMES`]).
    pub preset: Option<String>,
    /// Or a model file (.json, .toml), relative to the scenario file.
    pub file: Option<String>,
    /// Model fidelity of a preset: `quasi-static` (default), `tpp`, `flapping`,
    /// `flapping-inflow`, `full` (`docs/rotor-dynamics.md`).
    #[serde(default)]
    pub fidelity: Option<turb_vehicles::Fidelity>,
    /// `mirror` (default: the thesis closes the loop), `acah` (the attitude-hold law,
    /// [`turb_vehicles::control_law`]) or `none`.
    #[serde(default = "default_stabilize", deserialize_with = "named")]
    pub stabilize: Stabilization,
}

fn default_stabilize() -> Stabilization {
    Stabilization::Mirror
}

/// A simulation: a vehicle driven by a source. CETI sources drive the control inputs (their
/// channels must be the vehicle's inputs); a field source the per-rotor inputs of its
/// vehicle; the other gust sources drive the gust matrix.
#[derive(Debug, Clone, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Simulation {
    /// Vehicle name.
    pub vehicle: String,
    /// Source name.
    pub source: String,
    /// Gust matrix for gust sources (default `physics`).
    pub bt: Option<BtVariant>,
}

/// `[analysis]`.
#[derive(Debug, Clone, Default, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Analysis {
    /// Welch options of every PSD (defaults as scipy.signal.welch, nperseg 4096).
    #[serde(default)]
    pub welch: WelchSpec,
    /// RMS comparisons written to the summary.
    #[serde(default)]
    pub compare: Vec<Pair>,
    /// Coherences written as CSV and summarized.
    #[serde(default)]
    pub coherence: Vec<Pair>,
}

/// Welch options (as `turb psd`).
#[derive(Debug, Clone, Deserialize, PartialEq)]
#[serde(deny_unknown_fields)]
pub struct WelchSpec {
    /// Segment length.
    #[serde(default = "default_nperseg")]
    pub nperseg: usize,
    /// Overlap (default nperseg / 2).
    pub noverlap: Option<usize>,
    /// FFT length (default nperseg).
    pub nfft: Option<usize>,
    /// hann (default), hamming, blackman, boxcar.
    #[serde(default, deserialize_with = "named")]
    pub window: Window,
    /// constant (default), linear, none.
    #[serde(default, deserialize_with = "named")]
    pub detrend: Detrend,
}

fn default_nperseg() -> usize {
    4096
}

impl Default for WelchSpec {
    fn default() -> Self {
        Self {
            nperseg: default_nperseg(),
            noverlap: None,
            nfft: None,
            window: Window::Hann,
            detrend: Detrend::Constant,
        }
    }
}

/// Two series compared channel by channel.
#[derive(Debug, Clone, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Pair {
    /// The reference series (RMS differences are relative to it).
    pub reference: String,
    /// The compared series.
    pub test: String,
}

/// A study beyond series and spectra (`kind` selects it).
#[derive(Debug, Clone)]
pub enum Study {
    /// Realized variance of each method against step size, relative to the analytic variance.
    VarianceVsDt(VarianceStudy),
    /// Each method's PSD against the analytic spectrum, with the -5/3 and -2 slopes marked.
    MethodPsd(MethodPsdStudy),
    /// CETI extraction from a physics vehicle's response to gusts, and its first-order fit.
    CetiFit(CetiFitStudy),
    /// W_noise -> q frequency response of the Iris CETI and CETI-ADE paths (thesis fig. 12).
    IrisFrequencyResponse(IrisFrequencyStudy),
    /// The CETI-ADE comparison of a vehicle preset at each fidelity level, over independent
    /// realizations.
    CetiAdeFidelity(FidelityStudy),
    /// `kind = "ceti-ade-sensitivity"`.
    CetiAdeSensitivity(SensitivityStudy),
    /// `kind = "ceti-extraction"`.
    CetiExtraction(ExtractionStudy),
    /// `kind = "rotor-field"`.
    RotorField(RotorFieldStudy),
    /// `kind = "blade-element"`.
    BladeElement(BladeElementStudy),
}

/// `kind = "rotor-field"`: a multirotor preset flown through the correlated field at its
/// hubs (per-rotor gusts) against the point model with `p_g q_g r_g`, at each altitude
/// ([`crate::rotor_field`]).
#[derive(Debug, Clone, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct RotorFieldStudy {
    /// The theoretical source (model, spec, W20 or severity, airspeed, method of the point
    /// gusts, signs, seed); its altitude is replaced by each of `altitudes_ft` and its span
    /// by `span_ft`.
    pub source: String,
    /// The vehicle preset (one with a rotor model).
    pub preset: String,
    /// The fidelity level (default `quasi-static`).
    #[serde(default)]
    pub level: turb_vehicles::Fidelity,
    /// How the loop is closed: `mirror` (default) or `acah`.
    #[serde(default = "default_stabilize", deserialize_with = "named")]
    pub control_law: Stabilization,
    /// Altitudes above ground, ft (each finite, > 0, once).
    pub altitudes_ft: Vec<f64>,
    /// The point model's span b, ft (default: the lateral distance between the hubs on the
    /// right and on the left).
    pub span_ft: Option<f64>,
    /// The field's coherence: `isotropic` (default), `iec` or `davenport`.
    #[serde(default, deserialize_with = "named")]
    pub coherence: turb_field::CoherenceModel,
    /// Length of each realization, s.
    pub duration_s: f64,
    /// Independent realizations of each model at each altitude (>= 2).
    pub realizations: usize,
}

/// `kind = "blade-element"`: a rotorcraft preset flown through the modal field sampled at
/// its hubs and at its blades, frozen and evolving, in hover and forward flight
/// ([`crate::rotor_blades`]).
#[derive(Debug, Clone, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct BladeElementStudy {
    /// The theoretical source in ft (model, spec, altitude, W20 or severity, seed); its
    /// airspeed is replaced by each of `airspeeds_ft_s`.
    pub source: String,
    /// The vehicle preset (one with a rotor model).
    pub preset: String,
    /// The fidelity level (default `flapping`: the flap states the disk rates drive).
    #[serde(default = "default_flapping")]
    pub level: turb_vehicles::Fidelity,
    /// How the loop is closed: `mirror` (default) or `acah`.
    #[serde(default = "default_stabilize", deserialize_with = "named")]
    pub control_law: Stabilization,
    /// Airspeeds, ft/s (each finite, >= 0, once; 0 is hover).
    pub airspeeds_ft_s: Vec<f64>,
    /// Blade stations, fractions `r / R` in `(0, 1]`.
    pub stations: Vec<f64>,
    /// Fourier modes per field (default 128).
    pub modes: Option<usize>,
    /// The evolving field's sweeping velocity, ft/s (> 0).
    pub sweep_velocity_ft_s: f64,
    /// Length of each realization, s.
    pub duration_s: f64,
    /// Independent realizations per airspeed (>= 2).
    pub realizations: usize,
}

fn default_flapping() -> turb_vehicles::Fidelity {
    turb_vehicles::Fidelity::Flapping
}

/// `kind = "variance-vs-dt"`.
#[derive(Debug, Clone, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct VarianceStudy {
    /// A theoretical source (its parameters; its method is replaced by each of `methods`).
    pub source: String,
    /// Methods compared.
    #[serde(deserialize_with = "named_vec")]
    pub methods: Vec<Method>,
    /// Step sizes, s.
    pub dt_s: Vec<f64>,
    /// Length of each realization, s.
    pub duration_s: f64,
    /// Realizations averaged per point: point `j` (methods by steps, in order) takes the
    /// source's realizations `j R .. (j + 1) R - 1`, independent of every other point.
    pub realizations: usize,
    /// Every point takes the same realizations `0 .. R - 1` instead (common random numbers:
    /// the points are a paired comparison, their differences less noisy than each).
    #[serde(default)]
    pub common_noise: bool,
}

/// `kind = "method-psd"`.
#[derive(Debug, Clone, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct MethodPsdStudy {
    /// A theoretical source.
    pub source: String,
    /// Methods compared.
    #[serde(deserialize_with = "named_vec")]
    pub methods: Vec<Method>,
    /// Component shown: u, v, w, p, q, r.
    #[serde(deserialize_with = "named")]
    pub component: Component,
    /// Duration of each series, s.
    pub duration_s: f64,
    /// Band of the slope fit, Hz.
    pub slope_band_hz: [f64; 2],
    /// Method `i` runs the source's realization `i` (independent records, the default), or
    /// with `true` every method realization 0 (common random numbers: the methods' PSDs share
    /// their sampling wiggles, so their differences show the methods alone).
    #[serde(default)]
    pub common_noise: bool,
}

/// `kind = "ceti-fit"`.
#[derive(Debug, Clone, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct CetiFitStudy {
    /// The vehicle (open-loop physics model: delta = B+ Bt x_g).
    pub vehicle: String,
    /// A theoretical source.
    pub source: String,
    /// Control channel fitted (e.g. `lon`).
    pub channel: String,
    /// Fit band, Hz.
    pub band_hz: [f64; 2],
}

/// `kind = "iris-frequency-response"`.
#[derive(Debug, Clone, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct IrisFrequencyStudy {
    /// The 9-state Iris hover vehicle (its M_q is used for the M_q != 0 case).
    pub hover_vehicle: String,
    /// Frequency range, rad/s.
    pub omega_rad_s: [f64; 2],
}

/// `kind = "ceti-ade-fidelity"`.
#[derive(Debug, Clone, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct FidelityStudy {
    /// The CETI source (its model, parameters and noise; realization `r` is realization `r`
    /// of the source's streams, so realization 0 is the source's own record).
    pub ceti: String,
    /// The vehicle preset (the CETI channels must be among its inputs; the others are held
    /// at zero), closed at every level by `control_law`.
    pub preset: String,
    /// How the loop is closed at every level: `mirror` (default, the thesis's pole
    /// mirroring) or `acah` (the attitude-hold law, [`turb_vehicles::control_law`]).
    #[serde(default = "default_stabilize", deserialize_with = "named")]
    pub control_law: Stabilization,
    /// Fidelity levels compared, in order.
    pub levels: Vec<turb_vehicles::Fidelity>,
    /// Gust matrices compared.
    pub bt: Vec<BtVariant>,
    /// Independent realizations of the CETI noise at every level (>= 2).
    pub realizations: usize,
    /// A theoretical source: at every level the CETI flown is the one extracted on that
    /// level's closed loop in its turbulence over 0.1-10 rad/s (`ceti-extraction`), with the
    /// channels of `ceti` and unit-intensity noise of the study's own stream
    /// (`studies.KEY.extracted.LEVEL`), instead of `ceti`'s published forms.
    #[serde(default)]
    pub extracted_from: Option<String>,
}

/// `kind = "ceti-ade-sensitivity"`: the experiment of `ceti-ade-fidelity` at one level with
/// one physical parameter of the preset swept ([`turb_vehicles::presets::Variation`]).
#[derive(Debug, Clone, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct SensitivityStudy {
    /// The CETI source.
    pub ceti: String,
    /// The vehicle preset (one with hover parts: not `iris-plus-longitudinal`).
    pub preset: String,
    /// The fidelity level flown at every value.
    pub level: turb_vehicles::Fidelity,
    /// Gust matrices compared.
    pub bt: Vec<BtVariant>,
    /// How the loop is closed: `mirror` (default) or `acah`.
    #[serde(default = "default_stabilize", deserialize_with = "named")]
    pub control_law: Stabilization,
    /// The parameter swept: `servo-time-constant-s`, `lock-number-scale` or
    /// `inflow-apparent-mass`.
    pub parameter: SweptParameter,
    /// Its values (finite, > 0, each once).
    pub values: Vec<f64>,
    /// Independent realizations of the CETI noise at every value (>= 2).
    pub realizations: usize,
}

/// `kind = "ceti-extraction"`: the CETI extracted on a preset (closed by `control_law`) in
/// a theoretical turbulence, beside a published CETI ([`turb_ade::extraction`]).
#[derive(Debug, Clone, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct ExtractionStudy {
    /// The theoretical source whose spectra the vehicle flies.
    pub source: String,
    /// The CETI source to compare with (its channels must be the preset's inputs).
    pub ceti: String,
    /// The vehicle preset.
    pub preset: String,
    /// Fidelity levels, in order.
    pub levels: Vec<turb_vehicles::Fidelity>,
    /// How the loop is closed: `mirror` (default) or `acah`.
    #[serde(default = "default_stabilize", deserialize_with = "named")]
    pub control_law: Stabilization,
    /// The band of the extraction, the fit and the comparison, rad/s (0 < low < high).
    pub band_rad_s: [f64; 2],
    /// Independent realizations of each flight of the simulated check (2 or more); without
    /// it the study is analytic only (no `welch_check`).
    #[serde(default)]
    pub realizations: Option<usize>,
}

/// A parameter a sensitivity study sweeps.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Deserialize)]
#[serde(rename_all = "kebab-case")]
pub enum SweptParameter {
    /// The servo time constant of every control channel, s.
    ServoTimeConstantS,
    /// A factor on every rotor's Lock number.
    LockNumberScale,
    /// Every rotor's uniform-inflow apparent mass M11 (dimensionless).
    InflowApparentMass,
}

impl SweptParameter {
    /// The variation of the preset at `value`.
    pub fn variation(self, value: f64) -> turb_vehicles::presets::Variation {
        use turb_vehicles::presets::Variation;
        match self {
            SweptParameter::ServoTimeConstantS => Variation::ServoTimeConstant(value),
            SweptParameter::LockNumberScale => Variation::LockNumberScale(value),
            SweptParameter::InflowApparentMass => Variation::InflowApparentMass(value),
        }
    }
    /// The key it is written with.
    pub fn name(self) -> &'static str {
        match self {
            SweptParameter::ServoTimeConstantS => "servo-time-constant-s",
            SweptParameter::LockNumberScale => "lock-number-scale",
            SweptParameter::InflowApparentMass => "inflow-apparent-mass",
        }
    }
}

/// What a figure shows.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum FigureKind {
    /// Time histories of each channel.
    Time,
    /// The Welch PSD of each channel (with an analytic spectrum if asked).
    Psd,
    /// Time history and PSD side by side.
    TimePsd,
    /// RMS bars per channel.
    Rms,
    /// Magnitude-squared coherence of `[[analysis.coherence]]` pairs.
    Coherence,
    /// Singular values of ADE gust matrices.
    SingularValues,
}

turb_names::names!(FigureKind, "figure kind", {
    Time => "time",
    Psd => "psd",
    TimePsd => "time-psd",
    Rms => "rms",
    Coherence => "coherence",
    SingularValues => "singular-values",
});

impl FigureKind {
    /// Bar figures (RMS, singular values) also write their values as CSV.
    pub fn is_bar(self) -> bool {
        matches!(self, FigureKind::Rms | FigureKind::SingularValues)
    }
}

/// A figure of series already computed.
#[derive(Debug, Clone, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Figure {
    /// `time`, `psd`, `time-psd`, `rms`, `coherence` or `singular-values`.
    #[serde(deserialize_with = "named")]
    pub kind: FigureKind,
    /// Title.
    pub title: String,
    /// Series (sources or simulations; ADE sources for `singular-values`; for `coherence`
    /// the test series of `[[analysis.coherence]]` pairs).
    pub series: Vec<String>,
    /// Legend texts (default: the series names).
    pub labels: Option<Vec<String>>,
    /// Channels shown (default u v w p q r).
    pub channels: Option<Vec<String>>,
    /// Time shown in time histories, s (default 60).
    pub t_max_s: Option<f64>,
    /// A theoretical source whose analytic PSD is drawn over `psd` panels.
    pub analytic: Option<String>,
}
