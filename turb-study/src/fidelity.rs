//! The thesis's central experiment across model fidelity (`ceti-ade-fidelity`): a vehicle
//! preset at each fidelity level (quasi-static, flapping, flapping-inflow, full), driven by a
//! CETI model and by the CETI-ADE gusts through each gust matrix, over `R` independent
//! realizations of the CETI noise.
//!
//! At every level the vehicle is closed by pole mirroring (as the thesis and every thesis
//! scenario here) and
//!
//! - the CETI response is `x' = A_cl x + B delta`, `delta` realization `r` of the CETI
//!   source's noise (`docs/noise-streams.md`; realization 0 is the source's own record, and
//!   no realization of one seed is another seed's) on the inputs it names
//!   (an Iris CETI drives `lon` alone; the other inputs are held at zero), and `B_CETI` below
//!   is made of those inputs' columns;
//! - the ADE response is `x' = A_cl x + Bt x_t`, `x_t = Bt+ B_CETI delta` (`turb_ade`), with
//!   `B_CETI = B`, or, where the controls act through actuator states (servos, motors, delays:
//!   the `full` level), `B_CETI` the control matrix at the actuator outputs
//!   ([`turb_ade::control_matrix_at_actuator_outputs`]): through `B` itself the fit is zero
//!   with residual 1, because no gust reaches an actuator row.
//!
//! Per realization and axis `u v w p q r`: the RMS of both responses, their relative
//! difference `(RMS_ADE - RMS_CETI) / RMS_CETI`, the Welch coherence (the scenario's
//! `[analysis.welch]` options) averaged over 0.1-10 rad/s and over 6-12 Hz, and the RMS of the
//! gust components. Each is then given as the mean over the realizations with the standard
//! error `sd / sqrt(R)` (independent realizations, so no correlation time enters). Where the
//! PSDs agree is told by the ADE / CETI power ratio, `10 log10(sum G_ADE / sum G_CETI)` over
//! the Welch bins of each band of [`PSD_BANDS_HZ`] (per realization, then mean and standard
//! error): 0 dB where they agree, positive where the ADE response is the stronger (the
//! thesis saw that around 10 Hz; here it is the servo roll-off of the `full` level, given
//! beside as `servo_rolloff_db`).
//!
//! The numbers do not depend on the thread count: every (level, realization) job draws the
//! streams of its realization number and the sums run in job order afterwards.

use crate::convert::welch_params;
use crate::error::{Context, Result, Stop, StudyError};
use crate::results::StudyResult;
use crate::schema::{CetiSource, FidelityStudy, Scenario, Source};
use crate::series::{GUST_CHANNELS, Signals};
use crate::summary::{
    FidelityBtRecord, FidelityLevelRecord, FidelityRecord, FrequencyAdeRecord, MeanSe, StudyRecord,
};
use rayon::prelude::*;
use std::collections::BTreeMap;
use std::f64::consts::PI;
use turb_ade::{
    AdeMapping, BtVariant, FrequencyAdeOptions, ResponseFit, Weighting,
    control_matrix_at_actuator_outputs, frequency_ade, gust_matrix, response_fit,
};
use turb_analysis::{Spectrum, ValidWelch};
use turb_lti_sim::{NoiseSource, TransferFunction};
use turb_names::Params;
use turb_output::Table;
use turb_plot::{Line, LineFigure, LineStyle, Panel};
use turb_vehicles::{
    Actuation, AttitudeAxis, Fidelity, LinearVehicle, Stabilization, TimeConstants,
    attitude_bandwidth, presets, time_constants,
};

/// The thesis's band of interest, rad/s.
const BAND_RAD_S: [f64; 2] = [0.1, 10.0];
/// The band where the thesis saw high coherence, Hz.
const COHERENCE_BAND_HZ: [f64; 2] = [6.0, 12.0];
/// The bands of the PSD power ratio, Hz, with their keys in the summary: three decades and
/// the band around 10 Hz where the thesis saw the ADE response the stronger.
pub const PSD_BANDS_HZ: [(&str, [f64; 2]); 4] = [
    ("0p01_0p1_hz", [0.01, 0.1]),
    ("0p1_1_hz", [0.1, 1.0]),
    ("1_10_hz", [1.0, 10.0]),
    ("8_12_hz", [8.0, 12.0]),
];

/// One gust matrix at one level: its fit and the closed loop it drives.
struct VariantModel {
    variant: BtVariant,
    map: AdeMapping,
    residual_through_inputs: f64,
    flown: LinearVehicle,
    /// The frequency-domain ADE of the same gust matrix: its mapping on the CETI channels
    /// (6 x channels) and fit, and the static mapping's fit in the same metric.
    frequency: FrequencyVariant,
}

/// The frequency-domain ADE beside the static one ([`turb_ade::frequency`]).
struct FrequencyVariant {
    mapping: turb_lti_sim::Matrix,
    fit: ResponseFit,
    static_fit: ResponseFit,
}

/// One fidelity level: the closed loop, the CETI it flies and its gust matrices.
pub(crate) struct LevelModel {
    closed: LinearVehicle,
    /// The CETI flown at this level (the source's, or the one extracted on this level).
    ceti: turb_ceti::ValidCeti,
    /// For each vehicle input, the CETI channel that drives it (the others are held at 0).
    drive: Vec<Option<usize>>,
    states: usize,
    through_actuators: bool,
    max_pq: f64,
    /// The first-order servo time constant, s, where this level keeps servos.
    servo_s: Option<f64>,
    closed_loop: ClosedLoop,
    variants: Vec<VariantModel>,
}

/// The closed loop's slowest time constant and, under the attitude-hold law, its ADS-33
/// attitude bandwidths ([`turb_vehicles::control_law`]).
#[derive(Debug, Clone, Copy)]
struct ClosedLoop {
    time_constants: TimeConstants,
    roll_bandwidth_rad_s: Option<f64>,
    pitch_bandwidth_rad_s: Option<f64>,
}

/// What one realization at one level gives, per axis.
struct Run {
    ceti_rms: [f64; 6],
    /// Whether the CETI reaches the axis ([`EXCITED_FRACTION`]); the coherence and band
    /// ratios of the others are not computed (NaN here, absent from the summary).
    excited: [bool; 6],
    /// The servo roll-off its CETI response saw, per band and axis, dB (NaN without servos).
    servo_rolloff_db: [[f64; 6]; 4],
    variants: Vec<VariantRun>,
}

/// An axis whose CETI response RMS is below this fraction of the largest one (in any unit)
/// is not excited (a longitudinal CETI leaves the lateral axes at round-off): its relative
/// difference, coherence and band ratios would be ratios of round-off.
pub const EXCITED_FRACTION: f64 = 1e-6;

/// One gust matrix's share of a [`Run`].
struct VariantRun {
    gust_rms: [f64; 6],
    ade_rms: [f64; 6],
    /// The response RMS and gust RMS under the frequency-domain ADE.
    frequency_ade_rms: [f64; 6],
    frequency_gust_rms: [f64; 6],
    coherence_band: [f64; 6],
    coherence_6_12: [f64; 6],
    /// Per band of [`PSD_BANDS_HZ`], per axis, dB.
    psd_ratio_db: [[f64; 6]; 4],
}

/// Memory held by the study, bytes: the records in flight (one job per thread: the CETI
/// record, each variant's static and frequency-domain ADE gusts, and the responses, at most
/// 64 channels each, and the six CETI spectra of `nperseg / 2 + 1` bins) and each job's
/// numbers.
pub fn memory_bytes(f: &FidelityStudy, n: f64, nperseg: usize, threads: f64) -> f64 {
    let v = f.bt.len() as f64;
    let jobs = (f.levels.len() * f.realizations) as f64;
    let spectra = 6.0 * (nperseg / 2 + 1) as f64;
    let records = n * (4.0 + 2.0 * 6.0 * v + (1.0 + 2.0 * v) * 64.0);
    let in_flight = threads.min(jobs) * 8.0 * (records + spectra);
    in_flight + jobs * (1.0 + v) * 64.0 * 8.0
}

/// Runs the study `k`.
pub fn ceti_ade_fidelity(
    k: &str,
    f: &FidelityStudy,
    (s, ceti): (&Scenario, &turb_ceti::ValidCeti),
    stop: Stop,
) -> Result<StudyResult> {
    let turbulence = match &f.extracted_from {
        Some(e) => {
            let Source::Theoretical(t) = &s.sources[e] else { unreachable!("validated") };
            Some(crate::extraction::Turbulence::of(t)?)
        }
        None => None,
    };
    let models: Vec<(String, LevelModel)> = f
        .levels
        .iter()
        .map(|&l| {
            let open = presets::preset_at(&f.preset, l)
                .ok_or_else(|| StudyError::Invalid(format!("'{}' is not a preset", f.preset)))??;
            let servo_s = first_order_servo_s(&f.preset, l)?;
            let label = format!("{} at {l}", f.preset);
            let flown_ceti = match &turbulence {
                Some(t) => {
                    let noise = NoiseSource::new(
                        ceti.noise.seed,
                        &format!("studies.{k}.extracted.{}", l.name()),
                    );
                    let (closed, _) = f.control_law.apply(&open)?;
                    crate::extraction::extracted_ceti(&closed, t, BAND_RAD_S, (ceti, noise))
                        .context(|| label.clone())?
                }
                None => ceti.clone(),
            };
            let model = level_model((open, servo_s), f.control_law, &f.bt, &flown_ceti)
                .context(|| label.clone())?;
            Ok((l.name().to_string(), model))
        })
        .collect::<Result<_>>()?;
    let points = Points {
        ceti: &f.ceti,
        preset: &f.preset,
        law: f.control_law,
        realizations: f.realizations,
    };
    let (mut record, table) = run_points(&points, models, (s, ceti), stop)?;
    if let Some(e) = &f.extracted_from {
        record.ceti_form = format!("extracted in {e}");
    }
    let figure = figure(k, &record, &f.bt, ("fidelity", "fidelity level"));
    Ok(StudyResult { table, figure, summary: StudyRecord::CetiAdeFidelity(record) })
}

/// What the points of a fidelity or sensitivity study share.
pub(crate) struct Points<'a> {
    /// The CETI source's name.
    pub ceti: &'a str,
    pub preset: &'a str,
    pub law: Stabilization,
    pub realizations: usize,
}

/// Flies every point (a fidelity level, or one value of a swept parameter: its label and
/// model) over the realizations and reduces the runs to the record and the runs table.
pub(crate) fn run_points(
    p: &Points,
    models: Vec<(String, LevelModel)>,
    (s, ceti): (&Scenario, &turb_ceti::ValidCeti),
    stop: Stop,
) -> Result<(FidelityRecord, Table)> {
    let Source::Ceti(c) = &s.sources[p.ceti] else { unreachable!("validated") };
    let (dt, n) = (ceti.dt_s, ceti.samples);
    let wp = welch_params(&s.analysis.welch, 1.0 / dt).check(n)?;
    let jobs: Vec<(usize, usize)> =
        (0..models.len()).flat_map(|i| (0..p.realizations).map(move |r| (i, r))).collect();
    let runs: Vec<Run> = jobs
        .par_iter()
        .map(|&(i, r)| {
            stop.check()?;
            run_one(&models[i].1, (c, &models[i].1.ceti), r as u64, &wp)
                .context(|| format!("{} at {}, realization {r}", p.preset, models[i].0))
        })
        .collect::<Result<_>>()?;
    let mut levels = BTreeMap::new();
    for ((label, m), point_runs) in models.iter().zip(runs.chunks(p.realizations)) {
        levels.insert(label.clone(), level_record(m, point_runs)?);
    }
    let record = FidelityRecord {
        preset: p.preset.to_string(),
        control_law: p.law.name().to_string(),
        realizations: p.realizations,
        seed: ceti.noise.seed,
        ceti_form: "published".into(),
        duration_s: (n - 1) as f64 * dt,
        level_order: models.iter().map(|(label, _)| label.clone()).collect(),
        levels,
    };
    let bare: Vec<&LevelModel> = models.iter().map(|(_, m)| m).collect();
    let table = runs_table(&bare, &runs, p.realizations);
    Ok((record, table))
}

/// The vehicle `open` (its servo time constant `servo_s` where it keeps servos) closed by `law`,
/// and the ADE fit of each gust matrix.
/// The CETI channels `channels` must be inputs of the vehicle; `B_CETI` is made of their
/// columns (an Iris CETI drives `lon` alone).
pub(crate) fn level_model(
    (open, servo_s): (LinearVehicle, Option<f64>),
    law: Stabilization,
    variants: &[BtVariant],
    ceti: &turb_ceti::ValidCeti,
) -> Result<LevelModel> {
    let channels: Vec<String> = ceti.channels().iter().map(|(name, _)| name.to_string()).collect();
    let preset = open.name().to_string();
    let (closed, gain) = law.apply(&open)?;
    let gain = gain.expect("the study closes the loop (validated)");
    // the ADS-33 attitude bandwidth belongs to an attitude-command law
    let bandwidth = |axis| -> Result<Option<f64>> {
        if law != Stabilization::AttitudeHold {
            return Ok(None);
        }
        Ok(attitude_bandwidth(&closed, &gain, axis)?)
    };
    let closed_loop = ClosedLoop {
        time_constants: time_constants(&closed)?,
        roll_bandwidth_rad_s: bandwidth(AttitudeAxis::Roll)?,
        pitch_bandwidth_rad_s: bandwidth(AttitudeAxis::Pitch)?,
    };
    let inputs = open.input_names();
    let cols: Vec<usize> = channels
        .iter()
        .map(|c| {
            inputs.iter().position(|i| i == c).ok_or_else(|| {
                StudyError::Invalid(format!(
                    "the CETI channel '{c}' is not an input of {preset} ({})",
                    inputs.join(", ")
                ))
            })
        })
        .collect::<Result<_>>()?;
    let drive: Vec<Option<usize>> =
        (0..inputs.len()).map(|i| cols.iter().position(|&c| c == i)).collect();
    let by_input: Vec<Option<TransferFunction>> =
        drive.iter().map(|d| d.map(|j| ceti.transfer_functions[j].clone())).collect();
    let band = FrequencyAdeOptions::default().check()?;
    let take = |m: &turb_lti_sim::Matrix| {
        turb_lti_sim::Matrix::from_fn(m.nrows(), cols.len(), |i, j| m[(i, cols[j])])
    };
    let (b_eff, b) = (control_matrix_at_actuator_outputs(&open)?, open.b());
    let through_actuators = b_eff != *b;
    let (b_ceti, b_direct) = (take(&b_eff), take(b));
    let mut models = Vec::new();
    for v in variants {
        let bt = gust_matrix(&open, *v);
        let map = AdeMapping::weighted(&bt, &b_ceti, Weighting::None, None)?;
        let direct = AdeMapping::weighted(&bt, &b_direct, Weighting::None, None)?;
        let flown = closed.with_gust_matrix(bt)?;
        let on_inputs = turb_lti_sim::Matrix::from_fn(6, inputs.len(), |g, i| {
            drive[i].map_or(0.0, |j| map.mapping[(g, j)])
        });
        let static_fit = response_fit(&flown, &by_input, &on_inputs, &band)?;
        let ade = frequency_ade(&flown, &by_input, &band)?;
        let frequency = FrequencyVariant { mapping: take(&ade.mapping), fit: ade.fit, static_fit };
        models.push(VariantModel {
            variant: *v,
            map,
            residual_through_inputs: direct.residual,
            flown,
            frequency,
        });
    }
    Ok(LevelModel {
        ceti: ceti.clone(),
        drive,
        states: open.n_states(),
        through_actuators,
        max_pq: max_pq_column_entry(&open),
        servo_s,
        closed_loop,
        closed,
        variants: models,
    })
}

/// The time constant of the preset's first-order servos, s, where `level` keeps them.
pub(crate) fn first_order_servo_s(preset: &str, level: Fidelity) -> Result<Option<f64>> {
    let Some(parts) = presets::preset_parts(preset) else { return Ok(None) };
    Ok(servo_time_constant_s(parts?.actuation(), level))
}

/// The time constant of first-order servos `a`, s, where `level` keeps them (none for a
/// second-order servo).
pub(crate) fn servo_time_constant_s(a: &Actuation, level: Fidelity) -> Option<f64> {
    let first_order = a.servo_damping_ratio.is_none();
    a.servo_time_constant_s.filter(|_| first_order && level.keeps(turb_vehicles::StateKind::Servo))
}

/// The largest |A(i, p)| and |A(i, q)| over the rows other than phi' and theta'.
fn max_pq_column_entry(v: &LinearVehicle) -> f64 {
    let names = v.state_names();
    let cols: Vec<usize> = ["p", "q"].iter().filter_map(|s| v.state_index(s).ok()).collect();
    (0..v.n_states())
        .filter(|&i| !matches!(names[i], "phi" | "theta"))
        .flat_map(|i| cols.iter().map(move |&j| (i, j)))
        .map(|(i, j)| v.a()[(i, j)].abs())
        .fold(0.0, f64::max)
}

/// One realization at one level.
fn run_one(
    m: &LevelModel,
    (c, valid): (&CetiSource, &turb_ceti::ValidCeti),
    realization: u64,
    wp: &ValidWelch,
) -> Result<Run> {
    let (ceti, _) = crate::sources::ceti(c, valid, realization)?;
    let ceti_resp = m.closed.control_response(&all_inputs(m, &ceti)?)?;
    let mut ceti_rms = [0.0; 6];
    let mut ceti_psd = Vec::new();
    for (a, axis) in GUST_CHANNELS.iter().enumerate() {
        let x = ceti_resp.channel(axis)?;
        ceti_rms[a] = turb_analysis::rms(x)?;
        ceti_psd.push(wp.psd(x)?);
    }
    let largest = ceti_rms.iter().copied().fold(0.0, f64::max);
    let excited = ceti_rms.map(|r| r > EXCITED_FRACTION * largest);
    let servo_rolloff_db = servo_rolloff_db(m.servo_s, &ceti_psd, excited);
    let reference = Reference { response: &ceti_resp, psd: &ceti_psd, excited };
    let variants = m
        .variants
        .iter()
        .map(|v| variant_run(v, &ceti, &reference, m.closed.gust_units(), wp))
        .collect::<Result<_>>()?;
    Ok(Run { ceti_rms, excited, servo_rolloff_db, variants })
}

/// The vehicle's inputs from the CETI channels, zero where no channel drives one.
fn all_inputs(m: &LevelModel, ceti: &Signals) -> Result<Signals> {
    let (names, units): (Vec<String>, Vec<String>) = m.closed.inputs().iter().cloned().unzip();
    let channels: Vec<Vec<f64>> = m
        .drive
        .iter()
        .zip(&units)
        .map(|(d, unit)| match d {
            Some(j) if ceti.units()[*j] != *unit => Err(StudyError::Invalid(format!(
                "the CETI channel '{}' is in {}, the vehicle's input in {unit}",
                ceti.names()[*j],
                ceti.units()[*j]
            ))),
            Some(j) => Ok(ceti.channel_at(*j).to_vec()),
            None => Ok(vec![0.0; ceti.len()]),
        })
        .collect::<Result<_>>()?;
    Ok(Signals::from_channels(ceti.dt_s(), names, units, channels)?)
}

/// The CETI response of one run, its PSDs and the axes it excites.
struct Reference<'a> {
    response: &'a Signals,
    psd: &'a [Spectrum],
    excited: [bool; 6],
}

/// The ADE gusts of one gust matrix and the response they drive, against the CETI's
/// response and its PSDs on the axes it excites.
fn variant_run(
    v: &VariantModel,
    ceti: &Signals,
    reference: &Reference,
    units: [&str; 6],
    wp: &ValidWelch,
) -> Result<VariantRun> {
    let gusts = v.map.map_signals(ceti, units)?;
    let resp = v.flown.gust_response(&gusts)?;
    let frequency_gusts = turb_ade::map_control_signals(&v.frequency.mapping, ceti, units)?;
    let frequency_resp = v.flown.gust_response(&frequency_gusts)?;
    let mut out = VariantRun {
        gust_rms: [0.0; 6],
        ade_rms: [0.0; 6],
        frequency_ade_rms: [0.0; 6],
        frequency_gust_rms: [0.0; 6],
        coherence_band: [f64::NAN; 6],
        coherence_6_12: [f64::NAN; 6],
        psd_ratio_db: [[f64::NAN; 6]; 4],
    };
    let band_hz = BAND_RAD_S.map(|w| w / (2.0 * PI));
    for (a, axis) in GUST_CHANNELS.iter().enumerate() {
        out.gust_rms[a] = turb_analysis::rms(gusts.channel(axis)?)?;
        let (x, y) = (reference.response.channel(axis)?, resp.channel(axis)?);
        out.ade_rms[a] = turb_analysis::rms(y)?;
        out.frequency_ade_rms[a] = turb_analysis::rms(frequency_resp.channel(axis)?)?;
        out.frequency_gust_rms[a] = turb_analysis::rms(frequency_gusts.channel(axis)?)?;
        if !reference.excited[a] {
            continue;
        }
        let coh = wp.coherence(x, y)?;
        out.coherence_band[a] = band_mean(&coh, band_hz, axis)?;
        out.coherence_6_12[a] = band_mean(&coh, COHERENCE_BAND_HZ, axis)?;
        let psd = wp.psd(y)?;
        for (b, (_, band)) in PSD_BANDS_HZ.iter().enumerate() {
            out.psd_ratio_db[b][a] = power_ratio_db(&psd, &reference.psd[a], *band, axis)?;
        }
    }
    Ok(out)
}

/// The mean of a spectrum over `[lo, hi]` Hz; an error when no bin lies there or the mean is
/// not finite (a channel without power has no coherence).
fn band_mean(s: &Spectrum, [lo, hi]: [f64; 2], axis: &str) -> Result<f64> {
    let m = turb_analysis::mean(&crate::spectra::in_band(s, [lo, hi])).map_err(|e| {
        StudyError::Invalid(format!("{axis}: coherence over {lo:.3}-{hi:.3} Hz: {e}"))
    })?;
    if m.is_finite() {
        Ok(m)
    } else {
        Err(StudyError::Invalid(format!(
            "{axis}: the coherence over {lo:.3}-{hi:.3} Hz is not finite (a response without power)"
        )))
    }
}

/// Per-axis [`MeanSe::of`] of a per-realization quantity.
fn per_axis(runs: usize, value: impl Fn(usize, usize) -> f64) -> Result<BTreeMap<String, MeanSe>> {
    per_axis_on([true; 6], runs, value)
}

/// [`per_axis`] on the axes marked in `on` only.
fn per_axis_on(
    on: [bool; 6],
    runs: usize,
    value: impl Fn(usize, usize) -> f64,
) -> Result<BTreeMap<String, MeanSe>> {
    let mut m = BTreeMap::new();
    for (a, axis) in GUST_CHANNELS.iter().enumerate().filter(|(a, _)| on[*a]) {
        let x: Vec<f64> = (0..runs).map(|r| value(r, a)).collect();
        m.insert(axis.to_string(), MeanSe::of(&x)?);
    }
    Ok(m)
}

/// The axes every run excites.
fn excited_in_all<'a>(runs: impl IntoIterator<Item = &'a Run>) -> [bool; 6] {
    runs.into_iter().fold([true; 6], |acc, r| std::array::from_fn(|a| acc[a] && r.excited[a]))
}

/// `10 log10(sum G_ade / sum G_ceti)` over the bins in `[lo, hi]` Hz, dB; an error when
/// the band holds no bin or the CETI response has no power there.
fn power_ratio_db(ade: &Spectrum, ceti: &Spectrum, [lo, hi]: [f64; 2], axis: &str) -> Result<f64> {
    let sum = |p: &Spectrum| -> f64 { crate::spectra::in_band(p, [lo, hi]).iter().sum() };
    let r = 10.0 * (sum(ade) / sum(ceti)).log10();
    if r.is_finite() {
        Ok(r)
    } else {
        Err(StudyError::Invalid(format!(
            "{axis}: no PSD power ratio over {lo}-{hi} Hz (no bin there, or no power)"
        )))
    }
}

/// The summary of one level from its runs.
/// The servo roll-off the CETI response of one run saw, per band of [`PSD_BANDS_HZ`] and
/// axis, dB: `10 log10(sum G |1 + j 2 pi f tau|^2 / sum G)` over the band's bins of the
/// CETI response PSD `G` (the power the response would have before a servo of time
/// constant `tau`, weighted as the band ratio weights it); NaN without a servo or where the
/// axis is not excited.
fn servo_rolloff_db(servo_s: Option<f64>, psd: &[Spectrum], excited: [bool; 6]) -> [[f64; 6]; 4] {
    let mut out = [[f64::NAN; 6]; 4];
    let Some(tau) = servo_s else { return out };
    for (b, (_, [lo, hi])) in PSD_BANDS_HZ.iter().enumerate() {
        for a in (0..6).filter(|&a| excited[a]) {
            let (mut before, mut after) = (0.0, 0.0);
            for (f, g) in psd[a].frequency_hz.iter().zip(&psd[a].values) {
                if (*lo..=*hi).contains(f) {
                    before += g * (1.0 + (2.0 * PI * f * tau).powi(2));
                    after += g;
                }
            }
            out[b][a] = 10.0 * (before / after).log10();
        }
    }
    out
}

fn level_record(m: &LevelModel, runs: &[Run]) -> Result<FidelityLevelRecord> {
    let r = runs.len();
    let on = excited_in_all(runs);
    let mut bt = BTreeMap::new();
    for (j, v) in m.variants.iter().enumerate() {
        let vr = |run: usize| &runs[run].variants[j];
        let mut psd_ratio_db = BTreeMap::new();
        for (b, (key, _)) in PSD_BANDS_HZ.iter().enumerate() {
            let ratio = per_axis_on(on, r, |k, a| vr(k).psd_ratio_db[b][a])?;
            psd_ratio_db.insert(key.to_string(), ratio);
        }
        let record = FidelityBtRecord {
            residual: v.map.residual,
            residual_through_inputs: v.residual_through_inputs,
            singular_values: v.map.pinv.singular_values.clone(),
            condition_number: v.map.condition_number,
            gust_rms: per_axis(r, |k, a| vr(k).gust_rms[a])?,
            ade_rms: per_axis(r, |k, a| vr(k).ade_rms[a])?,
            rel_diff: per_axis_on(on, r, |k, a| vr(k).ade_rms[a] / runs[k].ceti_rms[a] - 1.0)?,
            coherence_0p1_10_rad_s: per_axis_on(on, r, |k, a| vr(k).coherence_band[a])?,
            coherence_6_12_hz: per_axis_on(on, r, |k, a| vr(k).coherence_6_12[a])?,
            psd_ratio_db,
            frequency_ade: FrequencyAdeRecord {
                residual: v.frequency.fit.residual,
                row_residuals: row_residuals(&v.frequency.fit),
                static_residual: v.frequency.static_fit.residual,
                static_row_residuals: row_residuals(&v.frequency.static_fit),
                gust_rms: per_axis(r, |k, a| vr(k).frequency_gust_rms[a])?,
                ade_rms: per_axis(r, |k, a| vr(k).frequency_ade_rms[a])?,
                rel_diff: per_axis_on(on, r, |k, a| {
                    vr(k).frequency_ade_rms[a] / runs[k].ceti_rms[a] - 1.0
                })?,
            },
        };
        bt.insert(v.variant.name().to_string(), record);
    }
    let mut servo_rolloff_db = BTreeMap::new();
    if m.servo_s.is_some() {
        for (b, (key, _)) in PSD_BANDS_HZ.iter().enumerate() {
            let rolloff = per_axis_on(on, r, |k, a| runs[k].servo_rolloff_db[b][a])?;
            servo_rolloff_db.insert(key.to_string(), rolloff);
        }
    }
    Ok(FidelityLevelRecord {
        slowest_time_constant_s: m.closed_loop.time_constants.slowest_s,
        neutral_or_unstable_poles: m.closed_loop.time_constants.neutral_or_unstable,
        roll_bandwidth_rad_s: m.closed_loop.roll_bandwidth_rad_s,
        pitch_bandwidth_rad_s: m.closed_loop.pitch_bandwidth_rad_s,
        states: m.states,
        b_ceti: if m.through_actuators { "actuator-outputs" } else { "inputs" }.into(),
        max_abs_pq_column_entry: m.max_pq,
        variant_mapping_rel_diff: variant_mapping_rel_diff(m),
        excited_axes: GUST_CHANNELS
            .iter()
            .zip(on)
            .filter(|(_, e)| *e)
            .map(|(a, _)| a.to_string())
            .collect(),
        ceti_rms: per_axis(r, |k, a| runs[k].ceti_rms[a])?,
        bt,
        servo_rolloff_db,
    })
}

/// The per-output residuals of a fit by output name (outputs the CETI does not reach left
/// out).
fn row_residuals(fit: &ResponseFit) -> BTreeMap<String, f64> {
    fit.outputs
        .iter()
        .zip(&fit.row_residuals)
        .filter_map(|(name, r)| r.map(|r| (name.clone(), r)))
        .collect()
}

/// `||M_columns - M_no_phi_theta||_F / ||M_no_phi_theta||_F` when both are studied.
fn variant_mapping_rel_diff(m: &LevelModel) -> Option<f64> {
    let find = |b: BtVariant| m.variants.iter().find(|v| v.variant == b).map(|v| &v.map.mapping);
    let (a, b) = (find(BtVariant::Columns)?, find(BtVariant::ColumnsNoPhiTheta)?);
    let frob = |x: &turb_lti_sim::Matrix| x.norm_l2();
    Some(frob(&(a - b)) / frob(b))
}

/// Every run as a row: `level` and `bt` (indices into the study's `levels` and `bt` lists),
/// `realization`, then per axis the CETI and ADE response RMS and the gust-component RMS,
/// and the coherence means of the axes excited in every run.
fn runs_table(models: &[&LevelModel], runs: &[Run], realizations: usize) -> Table {
    let on = excited_in_all(runs);
    let axes = |q: &str, all: bool| -> Vec<String> {
        GUST_CHANNELS
            .iter()
            .zip(on)
            .filter(|(_, e)| all || *e)
            .map(|(a, _)| format!("{q}_{a}"))
            .collect()
    };
    let mut names = vec!["level".to_string(), "bt".into(), "realization".into()];
    for q in ["ceti_rms", "ade_rms", "gust_rms"] {
        names.extend(axes(q, true));
    }
    for q in ["coherence_0p1_10_rad_s", "coherence_6_12_hz"] {
        names.extend(axes(q, false));
    }
    let mut cols = vec![Vec::new(); names.len()];
    for (i, m) in models.iter().enumerate() {
        for j in 0..m.variants.len() {
            for r in 0..realizations {
                let run = &runs[i * realizations + r];
                let v = &run.variants[j];
                let mut row = vec![i as f64, j as f64, r as f64];
                for values in [run.ceti_rms, v.ade_rms, v.gust_rms] {
                    row.extend(values);
                }
                for values in [v.coherence_band, v.coherence_6_12] {
                    row.extend(values.iter().zip(on).filter(|(_, e)| *e).map(|(x, _)| *x));
                }
                cols.iter_mut().zip(row).for_each(|(c, x)| c.push(x));
            }
        }
    }
    Table::new(names, cols)
}

/// A line through the levels with +-2 standard-error bars (unlabelled segments).
fn with_error_bars(label: &str, colour: usize, values: &[MeanSe]) -> Vec<Line> {
    // categories (levels) as markers without lines between them, each axis set a little
    // aside (by its colour index) so that the error bars of the six axes do not overlap
    let aside = (colour as f64 - 2.5) * 0.05;
    let x: Vec<f64> = (0..values.len()).map(|i| i as f64 + aside).collect();
    let y: Vec<f64> = values.iter().map(|v| v.mean).collect();
    let mut lines =
        vec![Line { label: label.into(), x: x.clone(), y, style: LineStyle::Points, colour }];
    for (i, v) in values.iter().enumerate() {
        let e = 2.0 * v.standard_error;
        lines.push(Line {
            label: String::new(),
            x: vec![x[i], x[i]],
            y: vec![v.mean - e, v.mean + e],
            style: LineStyle::Solid,
            colour,
        });
    }
    lines
}

/// Which per-axis numbers of a gust matrix's record a panel shows.
type Pick = fn(&FidelityBtRecord) -> &BTreeMap<String, MeanSe>;

/// One line per axis through the levels of gust matrix `bt`, values times `scale`.
fn axis_lines(rec: &FidelityRecord, bt: &str, pick: Pick, scale: f64) -> Vec<Line> {
    let scaled = |m: MeanSe| MeanSe {
        mean: m.mean * scale,
        standard_error: m.standard_error * scale,
        standard_deviation: m.standard_deviation * scale,
    };
    let mut lines = Vec::new();
    for (c, axis) in GUST_CHANNELS.iter().enumerate() {
        // an axis not excited at some level has no value there: not drawn
        let v: Option<Vec<MeanSe>> = rec
            .level_order
            .iter()
            .map(|l| pick(&rec.levels[l].bt[bt]).get(*axis).copied().map(scaled))
            .collect();
        if let Some(v) = v {
            lines.extend(with_error_bars(axis, c, &v));
        }
    }
    lines
}

/// Per gust matrix: the relative RMS difference and the coherence over 0.1-10 rad/s of each
/// axis against the level, with +-2 standard errors.
pub(crate) fn figure(
    k: &str,
    rec: &FidelityRecord,
    bt: &[BtVariant],
    (across, x_label): (&str, &str),
) -> LineFigure {
    let x_label = x_label.to_string();
    let categories = Some(rec.level_order.clone());
    let mut panels = Vec::new();
    for b in bt {
        let name = b.name();
        panels.push(Panel {
            title: format!("Bt = {name}: (RMS ADE - RMS CETI) / RMS CETI"),
            x_label: x_label.clone(),
            y_label: "relative RMS difference, %".into(),
            lines: axis_lines(rec, name, |r| &r.rel_diff, 100.0),
            x_categories: categories.clone(),
            ..Panel::default()
        });
        panels.push(Panel {
            title: format!("Bt = {name}: mean coherence over 0.1-10 rad/s"),
            x_label: x_label.clone(),
            y_label: "coherence".into(),
            lines: axis_lines(rec, name, |r| &r.coherence_0p1_10_rad_s, 1.0),
            y_range: Some([0.0, 1.02]),
            x_categories: categories.clone(),
            ..Panel::default()
        });
    }
    LineFigure {
        title: format!(
            "{k}: {} CETI vs CETI-ADE across {across}, closed by {} ({} realizations of {:.0} s; bars +-2 standard errors)",
            rec.preset, rec.control_law, rec.realizations, rec.duration_s
        ),
        panels,
        columns: 2,
    }
}
