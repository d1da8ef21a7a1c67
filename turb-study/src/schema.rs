//! The scenario file schema (TOML). Every table rejects unknown keys; units are in the key
//! names (feet, seconds, as the thesis). See `scenarios/README.md` for a worked example.

use serde::Deserialize;
use std::collections::BTreeMap;
use turb_ade::BtVariant;

/// A whole study: named turbulence sources, vehicles, simulations, analyses, studies and
/// figures. Names (the table keys) become file names in the output folder.
#[derive(Debug, Clone, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Scenario {
    /// Name, time base and seed.
    pub scenario: Header,
    /// Turbulence sources by name.
    #[serde(default)]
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
    #[serde(default)]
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
                Study::CetiFit(_) | Study::IrisFrequencyResponse(_) => {}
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
#[derive(Debug, Clone, Deserialize)]
#[serde(tag = "kind", rename_all = "kebab-case")]
pub enum Source {
    /// Dryden or von Karman gusts u v w p q r (ft/s, rad/s).
    Theoretical(TheoreticalSource),
    /// CETI control histories (UH-60: lat lon ped col, in; Iris+: lon).
    Ceti(CetiSource),
    /// The gust equivalent (ADE) of a UH-60 CETI source through a vehicle's gust matrix.
    Ade(AdeSource),
    /// The Iris ADE (thesis eq. 25, M_q = 0): u_t from a lagged Iris CETI source.
    IrisAde(IrisAdeSource),
    /// The thesis's Hybrid model.
    Hybrid(HybridSource),
}

/// `kind = "theoretical"`.
#[derive(Debug, Clone, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct TheoreticalSource {
    /// `dryden` or `von-karman`.
    pub model: String,
    /// `mil-f-8785c` (default) or `mil-hdbk-1797`.
    #[serde(default = "default_spec")]
    pub spec: String,
    /// Realization: zoh, tustin, recursive, exact, sinusoids, fft.
    #[serde(default = "default_method")]
    pub method: String,
    /// Altitude above ground, ft (with `w20_ft_s` or `severity`).
    pub altitude_ft: Option<f64>,
    /// Wind speed at 20 ft, ft/s.
    pub w20_ft_s: Option<f64>,
    /// `light`, `moderate` or `severe`.
    pub severity: Option<String>,
    /// Isotropic intensity, ft/s (with `length_ft`, instead of altitude).
    pub sigma_ft_s: Option<f64>,
    /// Isotropic scale length, ft.
    pub length_ft: Option<f64>,
    /// Airspeed (the thesis hovers in wind: V = W20), ft/s.
    pub airspeed_ft_s: f64,
    /// Span (rotorcraft: 4 R), ft.
    pub span_ft: f64,
    /// Rate-gust signs: `+q-r` (default, MIL-F-8785C upper signs), `+q+r` (JSBSim), `-q+r`.
    #[serde(default = "default_signs")]
    pub signs: String,
    /// Seed (default: the scenario's).
    pub seed: Option<u64>,
}

fn default_signs() -> String {
    "+q-r".into()
}

fn default_spec() -> String {
    "mil-f-8785c".into()
}
fn default_method() -> String {
    "zoh".into()
}

/// `kind = "ceti"`.
#[derive(Debug, Clone, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct CetiSource {
    /// `uh60` or `iris-plus`.
    pub model: String,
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
    /// Seed (default: the scenario's).
    pub seed: Option<u64>,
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
    /// Seed (default: the scenario's).
    pub seed: Option<u64>,
}

/// A vehicle: a preset or a model file, optionally stabilized.
#[derive(Debug, Clone, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct VehicleSpec {
    /// Preset name: uh60, nasa-quad, nasa-quad-rpm, iris-plus, iris-plus-longitudinal.
    pub preset: Option<String>,
    /// Or a model file (.json, .toml), relative to the scenario file.
    pub file: Option<String>,
    /// Model fidelity of a preset: `quasi-static` (default), `tpp`, `flapping`,
    /// `flapping-inflow`, `full` (`docs/rotor-dynamics.md`).
    #[serde(default)]
    pub fidelity: Option<turb_vehicles::Fidelity>,
    /// `mirror` (default: the thesis closes the loop) or `none`.
    #[serde(default = "default_stabilize")]
    pub stabilize: String,
}

fn default_stabilize() -> String {
    "mirror".into()
}

/// A simulation: a vehicle driven by a source. CETI sources drive the control inputs (their
/// channels must be the vehicle's inputs); gust sources drive the gust matrix.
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
#[derive(Debug, Clone, Deserialize, serde::Serialize, PartialEq)]
#[serde(deny_unknown_fields)]
pub struct WelchSpec {
    /// Segment length.
    #[serde(default = "default_nperseg")]
    pub nperseg: usize,
    /// Overlap (default nperseg / 2).
    pub noverlap: Option<usize>,
    /// FFT length (default nperseg).
    pub nfft: Option<usize>,
    /// hann, hamming, blackman, boxcar.
    #[serde(default = "default_window")]
    pub window: String,
    /// constant, linear, none.
    #[serde(default = "default_detrend")]
    pub detrend: String,
}

fn default_nperseg() -> usize {
    4096
}
fn default_window() -> String {
    "hann".into()
}
fn default_detrend() -> String {
    "constant".into()
}

impl Default for WelchSpec {
    fn default() -> Self {
        Self {
            nperseg: default_nperseg(),
            noverlap: None,
            nfft: None,
            window: default_window(),
            detrend: default_detrend(),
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
#[derive(Debug, Clone, Deserialize)]
#[serde(tag = "kind", rename_all = "kebab-case")]
pub enum Study {
    /// Realized variance of each method against step size, relative to the analytic variance.
    VarianceVsDt(VarianceStudy),
    /// Each method's PSD against the analytic spectrum, with the -5/3 and -2 slopes marked.
    MethodPsd(MethodPsdStudy),
    /// CETI extraction from a physics vehicle's response to gusts, and its first-order fit.
    CetiFit(CetiFitStudy),
    /// W_noise -> q frequency response of the Iris CETI and CETI-ADE paths (thesis fig. 12).
    IrisFrequencyResponse(IrisFrequencyStudy),
}

/// `kind = "variance-vs-dt"`.
#[derive(Debug, Clone, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct VarianceStudy {
    /// A theoretical source (its parameters; its method is replaced by each of `methods`).
    pub source: String,
    /// Methods compared.
    pub methods: Vec<String>,
    /// Step sizes, s.
    pub dt_s: Vec<f64>,
    /// Length of each realization, s.
    pub duration_s: f64,
    /// Realizations averaged per point.
    pub realizations: usize,
}

/// `kind = "method-psd"`.
#[derive(Debug, Clone, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct MethodPsdStudy {
    /// A theoretical source.
    pub source: String,
    /// Methods compared.
    pub methods: Vec<String>,
    /// Component shown: u, v, w, p, q, r.
    pub component: String,
    /// Duration of each series, s.
    pub duration_s: f64,
    /// Band of the slope fit, Hz.
    pub slope_band_hz: [f64; 2],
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

/// A figure of series already computed.
#[derive(Debug, Clone, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Figure {
    /// `time`, `psd`, `time-psd`, `rms`, `coherence` or `singular-values`.
    pub kind: String,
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
