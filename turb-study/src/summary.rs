//! `summary.json`: the numbers of a run, typed. Serialized through `serde_json::Value`, so
//! every object's keys are sorted and the file is a function of the scenario alone.

use serde::Serialize;
use std::collections::BTreeMap;

/// The content of `summary.json`.
#[derive(Debug, Clone, Serialize, PartialEq)]
pub struct Summary {
    /// Scenario name.
    pub name: String,
    /// Scenario title.
    pub title: String,
    /// Time step of the records, s.
    pub dt_s: f64,
    /// Record length, s.
    pub duration_s: f64,
    /// Samples per record.
    pub samples: usize,
    /// Base seed.
    pub seed: u64,
    /// Each vehicle's states, inputs and modes, open and closed loop.
    pub vehicles: BTreeMap<String, VehicleSummary>,
    /// Each source's parameters and closed forms (one record per kind).
    pub sources: BTreeMap<String, SourceRecord>,
    /// RMS of each channel of each series (its unit; the mean is not removed).
    pub rms: BTreeMap<String, BTreeMap<String, f64>>,
    /// Batch-means standard error of each RMS (20 batches; its unit), as the compared pairs'
    /// `standard_errors`; optimistic where a batch is not much longer than the slowest mode.
    pub rms_standard_error: BTreeMap<String, BTreeMap<String, f64>>,
    /// Mean of each channel of each series over the record (its unit): with the RMS it
    /// gives the standard deviation, `sqrt(rms^2 - mean^2)`.
    pub mean: BTreeMap<String, BTreeMap<String, f64>>,
    /// `<test>_vs_<reference>`: the RMS of each shared channel of a compared pair.
    pub compare: BTreeMap<String, BTreeMap<String, RmsComparison>>,
    /// `<test>_vs_<reference>`: the mean coherence of each shared channel over 0.1-10 rad/s.
    pub coherence: BTreeMap<String, BTreeMap<String, BandCoherence>>,
    /// Each study's numbers.
    pub studies: BTreeMap<String, StudyRecord>,
    /// Each figure's title and files.
    pub figures: BTreeMap<String, FigureFiles>,
}

impl Summary {
    /// `summary.json` as written: pretty JSON with sorted keys and a final newline.
    pub fn to_json(&self) -> String {
        let value = serde_json::to_value(self).expect("a summary serializes");
        serde_json::to_string_pretty(&value).expect("a value serializes") + "\n"
    }
}

/// A vehicle of the study.
#[derive(Debug, Clone, Serialize, PartialEq)]
pub struct VehicleSummary {
    /// Model name.
    pub name: String,
    /// State names.
    pub states: Vec<String>,
    /// Control-input names.
    pub inputs: Vec<String>,
    /// Open-loop eigenvalues with their mode names.
    pub open_loop: Vec<Eigenvalue>,
    /// Closed-loop eigenvalues (the open loop's when not stabilized).
    pub closed_loop: Vec<Eigenvalue>,
    /// State-feedback gain `K` of the mirror stabilization (`u = -K x`), rows by input.
    pub feedback_gain: Option<Vec<Vec<f64>>>,
}

/// One eigenvalue, rad/s, and the mode it belongs to.
#[derive(Debug, Clone, Serialize, PartialEq)]
pub struct Eigenvalue {
    /// Real part, 1/s.
    pub re: f64,
    /// Imaginary part, rad/s.
    pub im: f64,
    /// Mode name (`heave subsidence`, `regressing flap`, ...).
    pub mode: String,
}

/// RMS of one channel of a compared pair.
#[derive(Debug, Clone, Copy, Serialize, PartialEq)]
pub struct RmsComparison {
    /// RMS of the reference series.
    pub reference_rms: f64,
    /// RMS of the test series.
    pub test_rms: f64,
    /// `|test - reference|`.
    pub abs_diff: f64,
    /// `(test - reference) / reference`.
    pub rel_diff: f64,
    /// Sampling uncertainty of this one record: batch means
    /// ([`turb_analysis::BatchMeans`], 20 batches); absent for a record of fewer than 40
    /// samples.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub standard_errors: Option<RmsStandardErrors>,
}

/// Batch-means standard errors of an [`RmsComparison`]: each RMS by the delta method on its
/// mean square, and `rel_diff` through the RMS ratio of the two records, whose correlation
/// (one noise drives both) is kept ([`turb_analysis::ValidBatchMeans::rms_ratio`]). They are
/// consistent when a batch is much longer than the correlation times stated beside them;
/// a lightly damped mode with a time constant near the batch length makes them low, so
/// independent realizations (`ceti-ade-fidelity`) are the better judge where offered.
#[derive(Debug, Clone, Copy, Serialize, PartialEq)]
pub struct RmsStandardErrors {
    /// Standard error of `reference_rms`.
    pub reference_rms: f64,
    /// Standard error of `test_rms`.
    pub test_rms: f64,
    /// Standard error of `rel_diff`.
    pub rel_diff: f64,
    /// Integrated correlation time of the reference's square, s.
    pub reference_correlation_time_s: f64,
    /// Integrated correlation time of the ratio's linearized series, s.
    pub rel_diff_correlation_time_s: f64,
    /// Length of one batch, s.
    pub batch_length_s: f64,
}

/// Mean magnitude-squared coherence of one channel pair over the thesis's band of interest.
#[derive(Debug, Clone, Copy, Serialize, PartialEq)]
pub struct BandCoherence {
    /// Mean over the Welch bins in 0.1-10 rad/s.
    pub mean_0p1_10_rad_s: f64,
}

/// A figure's title and files.
#[derive(Debug, Clone, Serialize, PartialEq)]
pub struct FigureFiles {
    /// Title.
    pub title: String,
    /// Raster file name.
    pub png: String,
    /// Vector file name.
    pub svg: String,
}

/// A source's record in `summary.json`, tagged by `kind`.
#[derive(Debug, Clone, Serialize, PartialEq)]
#[serde(tag = "kind", rename_all = "kebab-case")]
pub enum SourceRecord {
    /// A Dryden or von Karman source.
    Theoretical(TheoreticalRecord),
    /// The wind along a trajectory.
    Wind(WindRecord),
    /// A CETI control-history source.
    Ceti(CetiRecord),
    /// The Hybrid model.
    Hybrid(HybridRecord),
    /// The ADE mapping of a CETI source through a vehicle.
    Ade(AdeRecord),
    /// The Iris longitudinal ADE of a CETI source.
    IrisAde(IrisAdeRecord),
    /// The correlated field at a vehicle's hubs.
    Field(FieldSourceRecord),
}

/// A field source: its turbulence, its points and what the synthesis met.
#[derive(Debug, Clone, Serialize, PartialEq)]
pub struct FieldSourceRecord {
    /// Spectrum form (`dryden`, `von-karman`).
    pub model: String,
    /// The theoretical source whose turbulence it has.
    pub turbulence: String,
    /// `veers` (the field at the hubs, `turb_field::field`) or `modes` (the modal field,
    /// `turb_field::modes`).
    pub synthesis: String,
    /// The coherence model.
    pub coherence: String,
    /// `tensor` (the full 3N x 3N isotropic tensor) or `per-component`.
    pub layout: String,
    /// Intensities `[sigma_u, sigma_v, sigma_w]`, ft/s.
    pub sigma_ft_s: [f64; 3],
    /// Scale lengths `[L_u, L_v, L_w]` (MIL-F-8785C), ft.
    pub length_ft: [f64; 3],
    /// Airspeed, ft/s.
    pub airspeed_ft_s: f64,
    /// The points: each hub's label and position, ft (body axes).
    pub points: BTreeMap<String, [f64; 3]>,
    /// The synthesis block, s, and whether the record is one block (not the overlap-add
    /// stream).
    pub block_s: f64,
    /// Whether the record is made whole from one block.
    pub whole: bool,
    /// Frequency bins factored by eigendecomposition (not positive definite to Cholesky).
    pub semidefinite_bins: usize,
    /// The modal field's modes per field (absent for Veers).
    pub modes: Option<usize>,
    /// The modal field's sweeping velocity, ft/s (absent for Veers).
    pub sweep_velocity_ft_s: Option<f64>,
    /// The blade stations, fractions of the radius (absent: the hubs).
    pub stations: Option<Vec<f64>>,
    /// The realized RMS of each channel (ft/s; rad/s for the disk rates), beside the analytic
    /// sigma of its component.
    pub rms_ft_s: BTreeMap<String, f64>,
}

/// A theoretical source: its parameters, the analytic sigmas and the sampling error of a
/// realized sigma over the record.
#[derive(Debug, Clone, Serialize, PartialEq)]
pub struct TheoreticalRecord {
    /// Spectrum form (`dryden`, `von-karman`).
    pub model: String,
    /// Specification (`mil-f-8785c`, `mil-hdbk-1797`).
    pub spec: String,
    /// Realization method.
    pub method: String,
    /// Intensities `[sigma_u, sigma_v, sigma_w]`, ft/s.
    pub sigma_ft_s: [f64; 3],
    /// Scale lengths `[L_u, L_v, L_w]`, ft.
    pub length_ft: [f64; 3],
    /// Wing span (rotor diameter) for the rotational gusts, ft.
    pub span_ft: f64,
    /// True airspeed, ft/s.
    pub airspeed_ft_s: f64,
    /// Analytic standard deviations of `u v w p q r` (ft/s, rad/s).
    pub analytic_std: Vec<f64>,
    /// Correlation times `L / V` of `u v w`, s.
    pub correlation_time_s: Vec<f64>,
    /// Relative standard error of a realized sigma over the record, `sqrt(tau / (2 T))`.
    pub sigma_sampling_rel_std: Vec<f64>,
    /// Statistics across independent realizations (the source's `realizations` key).
    #[serde(skip_serializing_if = "Option::is_none")]
    pub ensemble: Option<EnsembleRecord>,
}

/// A wind source: its options, the trajectory, and what the environment did along it (the
/// ranges of the parameters it used, the steps at the airspeed floor, the frozen-field
/// validity ratio).
#[derive(Debug, Clone, Serialize, PartialEq)]
pub struct WindRecord {
    /// Spectrum form (`dryden`, `von-karman`).
    pub model: String,
    /// Specification (`mil-f-8785c`, `mil-hdbk-1797`).
    pub spec: String,
    /// Realization method.
    pub method: String,
    /// The trajectory file, as the scenario names it.
    pub trajectory: String,
    /// Its rows.
    pub trajectory_rows: usize,
    /// Mean wind at 20 ft, ft/s.
    pub mean_wind_20ft_ft_s: f64,
    /// Where the mean wind comes from, deg.
    pub wind_from_deg: f64,
    /// The mean-wind profile (`none`, `log`, `power`).
    pub shear: String,
    /// The airspeed floor, ft/s.
    pub airspeed_floor_ft_s: f64,
    /// Samples at the airspeed floor.
    pub floored_samples: usize,
    /// Samples whose height was clamped into the shear law's band.
    pub shear_clamped_samples: usize,
    /// Lowest and highest height, ft.
    pub height_range_ft: [f64; 2],
    /// Largest `sigma_u, sigma_v, sigma_w` used, ft/s.
    pub sigma_max_ft_s: [f64; 3],
    /// Largest `sigma_u / V_used` along the path: the frozen-field (Taylor) assumption
    /// wants it small.
    pub sigma_u_over_airspeed_max: f64,
    /// Number of 1-cosine gusts.
    pub discrete_gusts: usize,
    /// RMS over the record of `u_g / sigma_u, v_g / sigma_v, w_g / sigma_w` (the generator's
    /// outputs before any rotation): the normalized processes have unit variance at every
    /// step, so each is 1 within the sampling error of one record.
    pub normalized_rms: [f64; 3],
    /// The normalized outputs across independent realizations (the `realizations` key).
    #[serde(skip_serializing_if = "Option::is_none")]
    pub normalized_ensemble: Option<NormalizedEnsemble>,
}

/// The mean square over the record of `u_g / sigma_u, v_g / sigma_v, w_g / sigma_w`,
/// averaged over independent realizations of the path, with its standard error across
/// them (`sd / sqrt(R)`): the normalized form keeps these processes at unit variance at
/// every step (the exact method exactly; other methods by their discretization's ratio).
#[derive(Debug, Clone, Serialize, PartialEq)]
pub struct NormalizedEnsemble {
    /// Realizations.
    pub realizations: usize,
    /// Mean over realizations of each component's mean square.
    pub mean_square: [f64; 3],
    /// Its standard error.
    pub mean_square_standard_error: [f64; 3],
}

/// Each component's statistics across `realizations` independent records of the source's
/// length (realization 0 is the series written).
#[derive(Debug, Clone, Serialize, PartialEq)]
pub struct EnsembleRecord {
    /// Number of realizations.
    pub realizations: usize,
    /// Samples per realization.
    pub samples: usize,
    /// One entry per component, `u v w p q r`.
    pub components: Vec<EnsembleComponent>,
}

/// One component across realizations: the estimates, their standard errors and the
/// method's predicted RMS to judge them against.
#[derive(Debug, Clone, Serialize, PartialEq)]
pub struct EnsembleComponent {
    /// Component name.
    pub name: String,
    /// Unit (`ft/s`, `rad/s`).
    pub unit: String,
    /// Mean of the realizations' time means.
    pub mean: f64,
    /// Its standard error, `sd / sqrt(R)`.
    pub mean_standard_error: f64,
    /// `sqrt` of the mean of the realizations' mean squares.
    pub rms: f64,
    /// Its standard error (delta method, `se(mean square) / (2 rms)`).
    pub rms_standard_error: f64,
    /// The method's predicted RMS (square root of its predicted variance; zero mean).
    pub predicted_rms: f64,
    /// `(rms - predicted_rms) / rms_standard_error`: the difference in standard errors
    /// (about N(0, 1) for many realizations when the method delivers its predicted
    /// variance); `null` when the standard error is zero (a channel that never moves).
    pub rms_z: Option<f64>,
}

/// A CETI source's model and its closed-form RMS.
#[derive(Debug, Clone, Serialize, PartialEq)]
#[serde(untagged)]
pub enum CetiRecord {
    /// The UH-60 CETI model.
    Uh60 {
        /// `uh60`.
        model: String,
        /// Turbulence intensity the model is scaled to, ft/s (the thesis's when absent).
        sigma_ft_s: Option<f64>,
        /// Airspeed of the model, ft/s (the thesis's when absent).
        u0_ft_s: Option<f64>,
        /// Scale length, ft.
        length_ft: f64,
        /// Closed-form RMS of the cyclic channels under unit-intensity noise, in.
        cyclic_rms_closed_form_in: f64,
        /// RMS of the cyclic channels predicted for the record's noise convention and step
        /// (the discrete stationary variance), in.
        cyclic_rms_predicted_in: f64,
        /// The noise convention (`unit-intensity`, `unit-variance-samples`).
        noise: String,
    },
    /// The Iris+ first-order CETI `K / (s + a)`.
    IrisPlus {
        /// `iris-plus`.
        model: String,
        /// `K`, rad/s per unit noise.
        gain: f64,
        /// `a`, rad/s.
        break_rad_s: f64,
        /// `K / sqrt(2 a)`, rad/s (unit-intensity noise).
        rms_closed_form: f64,
        /// RMS predicted for the record's noise convention and step, rad/s.
        rms_predicted: f64,
        /// The noise convention (`unit-intensity`, `unit-variance-samples`).
        noise: String,
    },
}

/// The Hybrid model's constants.
#[derive(Debug, Clone, Serialize, PartialEq)]
pub struct HybridRecord {
    /// Scale of the lateral channels.
    pub lateral_scale: f64,
    /// Where the scale comes from: `thesis` (0.2), `given`, or `calibrated to sigma_u = ..`.
    pub lateral_scale_basis: String,
    /// The u_t (and v_t) RMS in closed form, ft/s.
    pub u_rms_closed_form_ft_s: f64,
    /// `u_t` per lagged Iris input, ft/s per rad/s.
    pub u_per_delta: f64,
    /// `w_t` per UH-60 collective, ft/s per in.
    pub w_per_col_ft_s_per_in: f64,
    /// Iris CETI gain `K`.
    pub iris_gain: f64,
    /// Iris CETI break frequency `a`, rad/s.
    pub iris_break_rad_s: f64,
}

pub use turb_ade::records::{AdeRecord, IrisAdeRecord, MappingDiagnostics};

/// A study's record in `summary.json` (one shape per study kind, untagged).
#[derive(Debug, Clone, Serialize, PartialEq)]
#[serde(untagged)]
pub enum StudyRecord {
    /// `variance-vs-dt`.
    VarianceVsDt(VarianceRecord),
    /// `method-psd`.
    MethodPsd(MethodPsdRecord),
    /// `ceti-fit`.
    CetiFit(CetiFitRecord),
    /// `iris-frequency-response`: each case (`mq_hover`, `mq_zero`).
    IrisFrequencyResponse(BTreeMap<String, IrisCaseRecord>),
    /// `ceti-ade-fidelity`.
    CetiAdeFidelity(FidelityRecord),
    /// A `ceti-ade-sensitivity` study.
    CetiAdeSensitivity(SensitivityRecord),
    /// A `ceti-extraction` study.
    CetiExtraction(ExtractionRecord),
    /// A `rotor-field` study.
    RotorField(RotorFieldRecord),
    /// A `blade-element` study.
    BladeElement(BladeElementRecord),
}

/// A multirotor flown through the field at its hubs against the point model
/// (`rotor-field`, [`crate::rotor_field`]).
#[derive(Debug, Clone, Serialize, PartialEq)]
pub struct RotorFieldRecord {
    /// The vehicle preset.
    pub preset: String,
    /// Its fidelity level.
    pub level: String,
    /// How the loop is closed.
    pub control_law: String,
    /// The field's coherence model.
    pub coherence: String,
    /// States of the closed loop.
    pub states: usize,
    /// Rotors (per-rotor inputs `3 hubs`).
    pub hubs: usize,
    /// Lateral distance between the right and left hubs, ft.
    pub lateral_spacing_ft: f64,
    /// Longitudinal distance between the front and rear hubs, ft.
    pub longitudinal_spacing_ft: f64,
    /// The point model's span b, ft.
    pub point_span_ft: f64,
    /// Independent realizations per model and altitude.
    pub realizations: usize,
    /// Length of each realization, s.
    pub duration_s: f64,
    /// Samples skipped at the start of each response (ten slowest time constants), s.
    pub settle_s: f64,
    /// The band power ratio within which the point model is called adequate, dB.
    pub adequate_db: f64,
    /// One entry per altitude, in the study's order.
    pub cases: Vec<RotorFieldCase>,
}

/// A `blade-element` study ([`crate::rotor_blades`]).
#[derive(Debug, Clone, Serialize, PartialEq)]
pub struct BladeElementRecord {
    /// The preset.
    pub preset: String,
    /// The fidelity level.
    pub level: String,
    /// The control law.
    pub control_law: String,
    /// The rotors sampled at their blades (3 or more blades), by label.
    pub blade_element_rotors: Vec<String>,
    /// The blade stations, fractions of the radius.
    pub stations: Vec<f64>,
    /// Modes per field.
    pub modes: usize,
    /// The evolving field's sweeping velocity, ft/s.
    pub sweep_velocity_ft_s: f64,
    /// Intensities `[sigma_u, sigma_v, sigma_w]`, ft/s, and scale lengths, ft (MIL-F-8785C).
    pub sigma_ft_s: [f64; 3],
    /// Scale lengths `[L_u, L_v, L_w]`, ft.
    pub length_ft: [f64; 3],
    /// Realizations per airspeed, each of `duration_s`, the first `settle_s` dropped.
    pub realizations: usize,
    /// Length of each realization, s.
    pub duration_s: f64,
    /// Settling time dropped from each record, s.
    pub settle_s: f64,
    /// Per airspeed, in order.
    pub cases: Vec<BladeElementCase>,
}

/// One airspeed of a `blade-element` study.
#[derive(Debug, Clone, Serialize, PartialEq)]
pub struct BladeElementCase {
    /// Airspeed, ft/s.
    pub airspeed_ft_s: f64,
    /// `frozen` and `evolving` (by name).
    pub fields: BTreeMap<String, BladeElementField>,
}

/// One field (frozen or evolving) at one airspeed: per axis (by name) the comparison.
#[derive(Debug, Clone, Serialize, PartialEq)]
pub struct BladeElementField {
    /// `p q` (rad/s) and `phi theta` (rad), by name.
    pub axes: BTreeMap<String, BladeElementAxis>,
}

/// One response axis: hub-sampled against blade-element sampled (common random numbers).
#[derive(Debug, Clone, Serialize, PartialEq)]
pub struct BladeElementAxis {
    /// The unit.
    pub unit: String,
    /// The RMS about the record mean, hub-sampled (none for a frozen field in hover, which
    /// is constant at every hub).
    pub rms_hub: Option<MeanSe>,
    /// The RMS about the record mean, blade-element sampled.
    pub rms_blade: MeanSe,
    /// Per band of [`crate::rotor_blades::BANDS_HZ`] (by key), the paired per-realization
    /// power ratio blade over hub, dB (none where the hub record is constant).
    pub band_ratio_db: BTreeMap<String, Option<MeanSe>>,
    /// Per band, whether blade-element sampling attenuates the band: the ratio below 0 dB by
    /// more than 2 standard errors.
    pub attenuated: BTreeMap<String, bool>,
}

/// One altitude of a `rotor-field` study.
#[derive(Debug, Clone, Serialize, PartialEq)]
pub struct RotorFieldCase {
    /// Altitude above ground, ft.
    pub altitude_ft: f64,
    /// `sigma_u, sigma_v, sigma_w`, ft/s.
    pub sigma_ft_s: [f64; 3],
    /// `L_u, L_v, L_w` (MIL-F-8785C), ft.
    pub length_ft: [f64; 3],
    /// The lateral hub spacing over `L_w`.
    pub lateral_spacing_over_lw: f64,
    /// The longitudinal hub spacing over `L_w`.
    pub longitudinal_spacing_over_lw: f64,
    /// The field's two-point lateral gradient spectrum over the MIL `Phi_p` (span b), per
    /// `Omega L_w` of [`crate::rotor_field::GRADIENT_OMEGA_L`] (by key, e.g. `0p01`).
    pub gradient_over_p_g: BTreeMap<String, f64>,
    /// Per response axis (`p`, `q`, `w`).
    pub axes: BTreeMap<String, RotorFieldAxis>,
}

/// One response axis of one altitude.
#[derive(Debug, Clone, Serialize, PartialEq)]
pub struct RotorFieldAxis {
    /// The response's unit.
    pub unit: String,
    /// RMS of the per-rotor response from the analytic PSD (to the Nyquist frequency).
    pub analytic_rms_rotors: f64,
    /// RMS of the point-model response from the analytic PSD.
    pub analytic_rms_point: f64,
    /// `analytic_rms_rotors / analytic_rms_point`.
    pub rms_ratio: f64,
    /// Simulated RMS of the per-rotor response, over the realizations.
    pub simulated_rms_rotors: MeanSe,
    /// Simulated RMS of the point-model response.
    pub simulated_rms_point: MeanSe,
    /// `(simulated - analytic) / standard error`, per-rotor.
    pub z_rotors: f64,
    /// The same for the point model.
    pub z_point: f64,
    /// Per decade of [`crate::rotor_field::BANDS_HZ`] (by its key, e.g. `0p1_1_hz`), the
    /// power ratio per-rotor over point, `10 log10(int S_rot / int S_point)`, dB.
    pub band_ratio_db: BTreeMap<String, f64>,
}

/// A mean over independent realizations and its standard error (`sd / sqrt(R)`, sd with
/// `R - 1` in the denominator: Student's t with `R - 1` degrees of freedom).
#[derive(Debug, Clone, Copy, Serialize, PartialEq)]
pub struct MeanSe {
    /// Mean over the realizations.
    pub mean: f64,
    /// Its standard error.
    pub standard_error: f64,
    /// The spread of one realization (`sd`): the sampling error of a single record.
    pub standard_deviation: f64,
}

impl MeanSe {
    /// The mean of the independent samples `x`, its standard error `sd / sqrt(n)` and the
    /// spread `sd` (`n - 1` in its denominator); an error for fewer than two samples.
    pub fn of(x: &[f64]) -> Result<Self, turb_analysis::AnalysisError> {
        let mean = turb_analysis::mean(x)?;
        let sd = turb_analysis::std(x, 1)?;
        Ok(MeanSe { mean, standard_error: sd / (x.len() as f64).sqrt(), standard_deviation: sd })
    }

    /// The RMS `sqrt(mean(ms))` of per-realization mean squares `ms`, with the delta-method
    /// standard error and spread (`/ (2 RMS)`; 0 for an RMS of 0 with no spread).
    pub fn rms_of(ms: &[f64]) -> Result<Self, turb_analysis::AnalysisError> {
        let m = MeanSe::of(ms)?;
        let rms = m.mean.sqrt();
        let scale = 1.0 / (2.0 * rms.max(f64::MIN_POSITIVE));
        Ok(MeanSe {
            mean: rms,
            standard_error: m.standard_error * scale,
            standard_deviation: m.standard_deviation * scale,
        })
    }
}

/// The CETI-ADE experiment across fidelity levels (`ceti-ade-fidelity`).
#[derive(Debug, Clone, Serialize, PartialEq)]
pub struct FidelityRecord {
    /// The vehicle preset.
    pub preset: String,
    /// How the loop is closed at every level (`mirror` or `acah`).
    pub control_law: String,
    /// Independent realizations per level (realizations `0 .. realizations - 1` of the CETI
    /// source's noise).
    pub realizations: usize,
    /// The CETI source's seed.
    pub seed: u64,
    /// The CETI flown: `published` (the CETI source's forms) or `extracted in SOURCE` (the
    /// one extracted at each level in the turbulence of the theoretical source SOURCE).
    pub ceti_form: String,
    /// Length of each realization, s.
    pub duration_s: f64,
    /// The levels in the study's order.
    pub level_order: Vec<String>,
    /// Each level's results, by level name.
    pub levels: BTreeMap<String, FidelityLevelRecord>,
}

/// A `ceti-ade-sensitivity` study: the parameter, its values and, in `record`, one point
/// per value (`level_order` holds the labels `<parameter> = <value>`; each point has the
/// fields of a fidelity level).
#[derive(Debug, Clone, Serialize, PartialEq)]
pub struct SensitivityRecord {
    /// The parameter swept.
    pub parameter: String,
    /// Its values, in order.
    pub values: Vec<f64>,
    /// The fidelity level flown.
    pub level: String,
    /// The points, as a fidelity record over them.
    pub record: FidelityRecord,
}

/// A `ceti-extraction` study: per level, the fitted CETI of each channel beside the
/// published one, and how far each drives the outputs from the turbulence's.
#[derive(Debug, Clone, Serialize, PartialEq)]
pub struct ExtractionRecord {
    /// The preset.
    pub preset: String,
    /// How the loop is closed.
    pub control_law: String,
    /// The band, rad/s.
    pub band_rad_s: [f64; 2],
    /// The levels, in order.
    pub level_order: Vec<String>,
    /// Per level.
    pub levels: BTreeMap<String, ExtractionLevelRecord>,
}

/// One level of an [`ExtractionRecord`].
#[derive(Debug, Clone, Serialize, PartialEq)]
pub struct ExtractionLevelRecord {
    /// Per channel of the CETI: the extracted CETI's gain and break (first-order channels,
    /// `K / (s + a)`) or gain, zero and poles (the second-order collective), beside the
    /// published CETI's, and the fit's RMS error, dB.
    pub channels: BTreeMap<String, ChannelFitRecord>,
    /// Per output: `10 log10` of the band power the extracted CETI drives over the
    /// turbulence's, dB.
    pub extracted_power_ratio_db: BTreeMap<String, f64>,
    /// Per output: the RMS over the band of the dB difference of the two output PSDs.
    pub extracted_shape_rms_db: BTreeMap<String, f64>,
    /// The same for the published CETI.
    pub published_power_ratio_db: BTreeMap<String, f64>,
    /// The same for the published CETI.
    pub published_shape_rms_db: BTreeMap<String, f64>,
    /// Per output, the shape RMS, dB, of the extracted controls with their cross-spectra:
    /// the least squares' residual, which no control input beats
    /// ([`turb_ade::ExtractionLimits`]).
    pub correlated_shape_rms_db: BTreeMap<String, f64>,
    /// Per output, the shape RMS, dB, of independent channels of the extracted spectra
    /// (no fitted form): what a perfect fit of any independent-channel CETI gives.
    pub independent_shape_rms_db: BTreeMap<String, f64>,
    /// The vehicle flown by the turbulence, the extracted and the published CETI and the
    /// correlated controls, their Welch PSDs against each other
    /// (`turb_study::extraction_welch`); absent from a study without `realizations`.
    pub welch_check: Option<ExtractionWelchRecord>,
}

/// The simulated check of an extraction at one level: the Welch settings, the bound they
/// give, and per output the distance of each CETI's flight from the turbulence's.
#[derive(Debug, Clone, Serialize, PartialEq)]
pub struct ExtractionWelchRecord {
    /// Independent realizations of each flight.
    pub realizations: usize,
    /// Welch segments of one record.
    pub segments: usize,
    /// The warm-up flown before each record is kept (five slowest time constants), s.
    pub warmup_s: f64,
    /// Welch bins in the band.
    pub bins: usize,
    /// What they are worth as independent bins.
    pub independent_bins: f64,
    /// Degrees of freedom of a realization-mean PSD bin.
    pub degrees_of_freedom: f64,
    /// The standard deviation of a bin's dB difference where the spectra are equal, dB.
    pub bin_sigma_db: f64,
    /// The bound on the band RMS of the dB difference, dB.
    pub allowed_rms_db: f64,
    /// Per output, the extracted CETI's flight.
    pub extracted: BTreeMap<String, WelchDistanceRecord>,
    /// Per output, the published CETI's flight.
    pub published: BTreeMap<String, WelchDistanceRecord>,
    /// Per output, the flight of the extracted controls with their cross-spectra (its
    /// analytic distance is `correlated_rms_db`).
    pub correlated: BTreeMap<String, WelchDistanceRecord>,
}

/// One CETI's flight against the turbulence's on one output.
#[derive(Debug, Clone, Serialize, PartialEq)]
pub struct WelchDistanceRecord {
    /// The RMS over the band's bins of `10 log10` of the realization-mean PSDs' ratio, dB.
    pub rms_db: f64,
    /// Its part beyond the sampling error, `sqrt(rms^2 - sigma^2)`, dB.
    pub systematic_rms_db: f64,
    /// Whether `rms_db` is within the bound.
    pub within: bool,
    /// The band power ratio of the realization means, dB, with its standard error (delta
    /// method) and the spread of one realization.
    pub power_ratio_db: MeanSe,
    /// The analytic RMS dB difference on the same bins (no sampling error), dB.
    pub analytic_rms_db: f64,
    /// The analytic band power ratio on the same bins, dB.
    pub analytic_power_ratio_db: f64,
    /// The analytic shape RMS on the same bins of the extracted controls with their
    /// cross-spectra (the least squares' residual), dB.
    pub correlated_rms_db: f64,
    /// The same for independent channels of the extracted spectra (no fitted form), dB.
    pub independent_rms_db: f64,
}

/// One CETI channel, extracted and published.
#[derive(Debug, Clone, Serialize, PartialEq)]
pub struct ChannelFitRecord {
    /// The form fitted: `first-order`, or `second-order` for the collective where its zero
    /// and second pole are identifiable in the band (else the first-order form).
    pub form: String,
    /// The gain K of the extracted CETI (input unit per unit-intensity noise, times
    /// sqrt(rad/s) for first order).
    pub gain: f64,
    /// Its poles, rad/s (one for first order, two for the collective).
    pub poles_rad_s: Vec<f64>,
    /// Its zeros, rad/s (none for first order).
    pub zeros_rad_s: Vec<f64>,
    /// The fit's weighted RMS log error, dB.
    pub fit_rms_error_db: f64,
    /// The published CETI's gain K.
    pub published_gain: f64,
    /// Its poles, rad/s.
    pub published_poles_rad_s: Vec<f64>,
}

/// One fidelity level of a [`FidelityRecord`].
#[derive(Debug, Clone, Serialize, PartialEq)]
pub struct FidelityLevelRecord {
    /// Number of states.
    pub states: usize,
    /// The slowest time constant `1 / |Re(lambda)|` of the decaying closed-loop poles, s.
    pub slowest_time_constant_s: f64,
    /// Closed-loop poles left neutral or unstable (`Re(lambda) >= -1e-9` 1/s): pole
    /// mirroring keeps the heading integrator, the attitude-hold law none.
    pub neutral_or_unstable_poles: usize,
    /// Under the attitude-hold law, the ADS-33 roll attitude bandwidth (the -135 deg phase
    /// frequency of phi / phi_c from the closed-loop frequency response), rad/s.
    pub roll_bandwidth_rad_s: Option<f64>,
    /// The same for pitch, rad/s.
    pub pitch_bandwidth_rad_s: Option<f64>,
    /// `inputs` (B_CETI = B) or `actuator-outputs` (B_CETI = B with the actuator states
    /// residualized, [`turb_ade::control_matrix_at_actuator_outputs`]).
    pub b_ceti: String,
    /// Largest |A(i, p)|, |A(i, q)| over the rows other than the kinematic ones (1/s, ft/s
    /// per rad/s ...): the scale the unit kinematic entries compete with.
    pub max_abs_pq_column_entry: f64,
    /// Relative Frobenius difference of the mappings of `columns` and
    /// `columns-no-phi-theta`, when both are studied: zero means identical gust components.
    pub variant_mapping_rel_diff: Option<f64>,
    /// The axes the CETI excites in every realization (response RMS above
    /// [`crate::fidelity::EXCITED_FRACTION`] of the largest); relative differences,
    /// coherences and band ratios are given for these only.
    pub excited_axes: Vec<String>,
    /// CETI response RMS per axis (ft/s, rad/s).
    pub ceti_rms: BTreeMap<String, MeanSe>,
    /// Each gust matrix's results, by variant name.
    pub bt: BTreeMap<String, FidelityBtRecord>,
    /// Where the level has first-order servos of time constant `tau` on the controls: per
    /// band of [`crate::fidelity::PSD_BANDS_HZ`] and excited axis, the servo roll-off its
    /// CETI response saw, `10 log10(sum G |1 + j 2 pi f tau|^2 / sum G)` over the band's
    /// Welch bins of the CETI response PSD `G`, dB: the predicted rise of the ADE / CETI
    /// power ratio over the same model without servos, since the ADE enters after them
    /// (empty without servos).
    pub servo_rolloff_db: BTreeMap<String, BTreeMap<String, MeanSe>>,
}

/// One gust matrix at one fidelity level.
#[derive(Debug, Clone, Serialize, PartialEq)]
pub struct FidelityBtRecord {
    /// Relative residual of the fit.
    pub residual: f64,
    /// Relative residual with B_CETI = B itself (1 when the controls reach only actuator
    /// rows).
    pub residual_through_inputs: f64,
    /// Singular values of Bt.
    pub singular_values: Vec<f64>,
    /// Condition number of Bt.
    pub condition_number: f64,
    /// RMS of the gust components u_t .. r_t (ft/s, rad/s).
    pub gust_rms: BTreeMap<String, MeanSe>,
    /// ADE response RMS per axis.
    pub ade_rms: BTreeMap<String, MeanSe>,
    /// (ADE RMS - CETI RMS) / CETI RMS per axis, per realization, then averaged.
    pub rel_diff: BTreeMap<String, MeanSe>,
    /// Mean coherence of the two responses over 0.1-10 rad/s per axis.
    pub coherence_0p1_10_rad_s: BTreeMap<String, MeanSe>,
    /// Mean coherence over 6-12 Hz (the thesis's band of high coherence).
    pub coherence_6_12_hz: BTreeMap<String, MeanSe>,
    /// `10 log10` of the ADE over the CETI response power in each band of
    /// [`crate::fidelity::PSD_BANDS_HZ`] (by its key, e.g. `0p1_1_hz`), per axis, dB: 0 where
    /// the PSDs agree, positive where the ADE response is the stronger.
    pub psd_ratio_db: BTreeMap<String, BTreeMap<String, MeanSe>>,
    /// The frequency-domain ADE of the same gust matrix ([`turb_ade::frequency`]) beside
    /// this static one.
    pub frequency_ade: FrequencyAdeRecord,
}

/// The frequency-domain ADE of one gust matrix at one level: its fit over 0.1-10 rad/s (the
/// body-output response error relative to the CETI response, [`turb_ade::ResponseFit`]),
/// the static pseudo-inverse's fit in the same metric, and its gusts flown over the same
/// realizations as the static ADE.
#[derive(Debug, Clone, Serialize, PartialEq)]
pub struct FrequencyAdeRecord {
    /// Total relative response residual of the frequency-domain ADE.
    pub residual: f64,
    /// Its relative response residual per body output (`u v w p q r`).
    pub row_residuals: BTreeMap<String, f64>,
    /// Total relative response residual of the static ADE (the study's mapping).
    pub static_residual: f64,
    /// The static ADE's relative response residual per body output.
    pub static_row_residuals: BTreeMap<String, f64>,
    /// RMS of its gust components u_t .. r_t (ft/s, rad/s).
    pub gust_rms: BTreeMap<String, MeanSe>,
    /// Its response RMS per axis.
    pub ade_rms: BTreeMap<String, MeanSe>,
    /// (its RMS - CETI RMS) / CETI RMS per axis, per realization, then averaged.
    pub rel_diff: BTreeMap<String, MeanSe>,
}

/// Realized and predicted variance over analytic variance per method, channel and step.
#[derive(Debug, Clone, Serialize, PartialEq)]
pub struct VarianceRecord {
    /// Analytic variance of `u v w p q r`.
    pub analytic_variance: Vec<f64>,
    /// The steps, s.
    pub dt_s: Vec<f64>,
    /// Method -> channel -> ratios (one per step).
    pub methods: BTreeMap<String, BTreeMap<String, VarianceRatios>>,
}

/// One method and channel of [`VarianceRecord`].
#[derive(Debug, Clone, Serialize, PartialEq)]
pub struct VarianceRatios {
    /// Mean realized variance over analytic, per step.
    pub realized_ratio: Vec<f64>,
    /// The method's predicted variance over analytic, per step.
    pub predicted_ratio: Vec<f64>,
}

/// Log-log slopes of each method's PSD of one component over a band.
#[derive(Debug, Clone, Serialize, PartialEq)]
pub struct MethodPsdRecord {
    /// The component.
    pub component: String,
    /// The fit band, Hz.
    pub band_hz: [f64; 2],
    /// Method -> fit.
    pub methods: BTreeMap<String, SlopeRecord>,
    /// Slope of the analytic spectrum over the band.
    pub analytic_slope: f64,
}

/// A log-log least-squares slope.
#[derive(Debug, Clone, Copy, Serialize, PartialEq)]
pub struct SlopeRecord {
    /// Slope.
    pub slope: f64,
    /// Coefficient of determination.
    pub r_squared: f64,
    /// Bins in the band.
    pub n_points: usize,
}

/// A first-order fit `2 K^2 / (w^2 + a^2)` of an extracted CETI spectrum: the fit's fields
/// (`gain`, `break_rad_s`, their relative standard errors, `rms_error_db`, `n_bins`) beside
/// the shipped Iris+ model.
#[derive(Debug, Clone, Copy, Serialize, PartialEq)]
pub struct CetiFitRecord {
    /// The fit and its quality.
    #[serde(flatten)]
    pub fit: turb_ceti::FirstOrderFit,
    /// The shipped Iris+ `K`.
    pub shipped_gain: f64,
    /// The shipped Iris+ `a`, rad/s.
    pub shipped_break_rad_s: f64,
}

/// One case of the Iris frequency-response study.
#[derive(Debug, Clone, Copy, Serialize, PartialEq)]
pub struct IrisCaseRecord {
    /// `M_q`, 1/s.
    pub m_q_per_s: f64,
    /// `u_t` per lagged input.
    pub u_t_per_delta: f64,
    /// `q_t` per lagged input.
    pub q_t_per_delta: f64,
    /// Largest relative difference of the ADE response from the CETI response.
    pub max_rel_diff: f64,
    /// Relative residual of the mapping.
    pub residual: f64,
}
