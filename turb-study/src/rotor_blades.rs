//! `blade-element`: a rotorcraft flown through the modal field ([`turb_field::modes`])
//! sampled at its hubs and at its blades ([`crate::blade_element`]), the field frozen and
//! evolving (random sweeping), over a list of airspeeds, hover included
//! (`docs/spatial-turbulence.md` sections 9 and 10).
//!
//! Per airspeed `V` and realization, one draw of the modes gives both fields: the frozen
//! one (`omega_n = 0`) and the evolving one (`omega_n` of the sweeping velocity `V_s`), the
//! same wavevectors and amplitudes. Each is sampled both ways in the same pass:
//!
//! - **hub-sampled**: every hub's `u v w` and no disk rates, the per-rotor model of section
//!   8 (for a single-rotor helicopter no gradient reaches the rotor at all);
//! - **blade-element sampled**: the stations of every rotor of 3 or more blades reduced to
//!   the disk's mean normal velocity and its disk rates (section 10).
//!
//! So the comparisons are paired (common random numbers): hub against blade on the same
//! field, frozen against evolving on the same modes. The closed loop's responses (roll and
//! pitch rates `p, q`, rad/s; attitudes `phi, theta`, rad) come from `lsim` of the
//! blade-element system (the hub-sampled inputs are the same system with the disk rates
//! zero). Per realization, after a settling time of ten closed-loop slowest time constants
//! (at most half the record):
//!
//! - the mean square about the record mean, averaged over the realizations into the RMS
//!   with its delta-method standard error;
//! - the Welch PSD (Hann, segments of [`NPERSEG`] samples or the record, half overlap) and
//!   its power in each band of [`BANDS_HZ`]; the per-realization ratio blade over hub in
//!   dB, averaged over the realizations with its standard error (paired, so the common
//!   part of the two cancels).
//!
//! A band is called attenuated by blade-element sampling when its ratio is below 0 dB by
//! more than two standard errors. A frozen field in hover is constant at every hub: its
//! hub-sampled response has no fluctuation and no ratio is formed.
//!
//! Noise: realization `r` of the stream `studies.KEY.modes.V` (V the airspeed in ft/s) of
//! the source's seed: each airspeed draws its own modes.

use crate::blade_element::BladeElement;
use crate::error::{Context, Result, Stop, StudyError};
use crate::results::StudyResult;
use crate::schema::{BladeElementStudy, Scenario, Source};
use crate::summary::{BladeElementAxis, BladeElementCase, BladeElementField, BladeElementRecord};
use crate::summary::{MeanSe, StudyRecord};
use rayon::prelude::*;
use std::collections::BTreeMap;
use turb_analysis::{Detrend, WelchParams};
use turb_field::{ModalSettings, Station, ValidModalField};
use turb_lti_sim::{Interpolation, Matrix, NoiseSource, StateSpace, lsim};
use turb_output::Table;
use turb_output::number::number;
use turb_plot::{Line, LineFigure, LineStyle, Panel};
use turb_spectra::{TurbulenceParams, ValidTurbulence};
use turb_vehicles::{RotorGusts, presets, time_constants};

/// The responses compared, name and unit: the closed loop's outputs `p q`, its states
/// `phi theta`.
pub const AXES: [(&str, &str); 4] =
    [("p", "rad/s"), ("q", "rad/s"), ("phi", "rad"), ("theta", "rad")];

/// The bands of the power ratios, Hz, with their keys in the summary.
pub const BANDS_HZ: [(&str, [f64; 2]); 3] =
    [("0p1_1_hz", [0.1, 1.0]), ("1_10_hz", [1.0, 10.0]), ("10_40_hz", [10.0, 40.0])];

/// Welch segment, samples (at most the record after settling).
pub const NPERSEG: usize = 1024;

/// Modes per field unless the study gives them.
pub const DEFAULT_MODES: usize = 128;

/// The fields compared, by name.
const FIELDS: [&str; 2] = ["frozen", "evolving"];

/// The closed loop and its blade-element system with the four responses as outputs.
struct Flight {
    rotors: RotorGusts,
    system: StateSpace,
    settle_s: f64,
}

/// Memory held by the study, bytes: per realization in flight (one per thread) the four
/// input records (`n x 6N`, up to 8 rotors) and the responses (outputs and states, up to 64).
pub fn memory_bytes(b: &BladeElementStudy, n: f64, threads: f64) -> f64 {
    let per = 8.0 * n * (4.0 * 48.0 + 4.0 * (4.0 + 64.0));
    threads.min(b.realizations as f64) * per
}

/// Runs the study `k`.
pub fn blade_element(
    k: &str,
    b: &BladeElementStudy,
    s: &Scenario,
    stop: Stop,
) -> Result<StudyResult> {
    let Source::Theoretical(t) = &s.sources[&b.source] else { unreachable!("validated") };
    let flight = flight(b).context(|| format!("studies.{k}: {} at {}", b.preset, b.level))?;
    let sampler = BladeElement::new(&flight.rotors, &b.stations)?;
    let turbulence = crate::convert::turbulence(t)?;
    let params = TurbulenceParams::try_from(t)?;
    let dt = s.scenario.dt_s;
    let n = (b.duration_s / dt).round() as usize;
    let skip = ((flight.settle_s / dt).ceil() as usize).min(n / 2);
    let seed = s.noise_of(&b.source).seed;
    let mut cases = Vec::new();
    let mut psds = Vec::new();
    for &v in &b.airspeeds_ft_s {
        stop.check()?;
        let fields = fields(
            k,
            b,
            (&sampler, &flight.rotors),
            ValidTurbulence { airspeed: v, ..turbulence },
            (dt, n, seed),
        )?;
        let runs: Vec<Run> = (0..b.realizations as u64)
            .into_par_iter()
            .map(|r| run(&flight, &sampler, &fields, r, skip))
            .collect::<Result<_>>()?;
        cases.push(case(v, &runs)?);
        psds.push(mean_psds(&runs));
    }
    let frequency =
        turb_analysis::welch(&vec![0.0; n - skip], &welch_params(dt, n - skip))?.frequency_hz;
    let record = BladeElementRecord {
        preset: b.preset.clone(),
        level: b.level.to_string(),
        control_law: b.control_law.to_string(),
        blade_element_rotors: (0..flight.rotors.hubs().len())
            .filter(|&i| sampler.is_blade_element(i))
            .map(|i| flight.rotors.hubs()[i].label.clone())
            .collect(),
        stations: b.stations.clone(),
        modes: b.modes.unwrap_or(DEFAULT_MODES),
        sweep_velocity_ft_s: b.sweep_velocity_ft_s,
        sigma_ft_s: params.sigma(),
        length_ft: params.length(),
        realizations: b.realizations,
        duration_s: b.duration_s,
        settle_s: skip as f64 * dt,
        cases,
    };
    let table = table(b, &frequency, &psds);
    let figure = figure(k, b, &table);
    Ok(StudyResult { table, figure, summary: StudyRecord::BladeElement(record) })
}

/// The preset at the level, closed by the control law; its blade-element system with the
/// outputs `p q` and the states `phi theta`.
fn flight(b: &BladeElementStudy) -> Result<Flight> {
    let parts = presets::preset_parts(&b.preset)
        .ok_or_else(|| StudyError::Invalid(format!("'{}' has no rotor model", b.preset)))??;
    let open = parts.at(b.level)?;
    let (closed, _) = b.control_law.apply(&open)?;
    let rotors = parts.rotor_gusts(b.level)?;
    let full = rotors.blade_element_system(&closed)?;
    let ns = full.a().nrows();
    let row = |name: &str| -> Result<Vec<f64>> {
        if let Some(o) = closed.output_names().iter().position(|x| *x == name) {
            return Ok((0..ns).map(|j| closed.c()[(o, j)]).collect());
        }
        let i = closed.states().iter().position(|(x, _)| x == name).ok_or_else(|| {
            StudyError::Invalid(format!("the vehicle has no output or state '{name}'"))
        })?;
        Ok((0..ns).map(|j| f64::from(j == i)).collect())
    };
    let rows: Vec<Vec<f64>> = AXES.iter().map(|(name, _)| row(name)).collect::<Result<_>>()?;
    let c = Matrix::from_fn(AXES.len(), ns, |i, j| rows[i][j]);
    let d = Matrix::zeros(AXES.len(), full.b().ncols());
    let system = StateSpace::new(full.a().clone(), full.b().clone(), c, d)?;
    let settle_s = 10.0 * time_constants(&closed)?.slowest_s;
    Ok(Flight { rotors, system, settle_s })
}

/// The frozen and the evolving field of one airspeed: one stream of modes (the sweep only
/// sets the frequencies), checked at the hubs and the blade stations.
fn fields(
    k: &str,
    b: &BladeElementStudy,
    (sampler, rotors): (&BladeElement, &RotorGusts),
    turbulence: ValidTurbulence,
    (dt, n, seed): (f64, usize, u64),
) -> Result<[ValidModalField; 2]> {
    let hubs = rotors.hubs().iter().map(|h| turb_field::Point::new(h.label.clone(), h.position_ft));
    let mut stations = Station::fixed(hubs.collect())?;
    stations.extend(sampler.stations());
    let noise =
        NoiseSource::new(seed, &format!("studies.{k}.modes.{}", number(turbulence.airspeed)));
    let modes = b.modes.unwrap_or(DEFAULT_MODES);
    let field = |sweep: f64| {
        ValidModalField::new(
            turbulence,
            stations.clone(),
            (dt, n),
            noise,
            ModalSettings { modes, sweep },
        )
    };
    Ok([field(0.0)?, field(b.sweep_velocity_ft_s)?])
}

/// One realization's statistics: per field, per sampling (hub, blade), per axis the mean
/// square about the mean, the band powers and the PSD.
struct Run {
    stats: [[Vec<AxisStats>; 2]; 2],
}

struct AxisStats {
    mean_square: f64,
    bands: [f64; 3],
    psd: Vec<f64>,
}

fn run(
    flight: &Flight,
    sampler: &BladeElement,
    fields: &[ValidModalField; 2],
    r: u64,
    skip: usize,
) -> Result<Run> {
    let mut stats: [[Vec<AxisStats>; 2]; 2] = Default::default();
    for (f, field) in fields.iter().enumerate() {
        let (hub, blade) = inputs(sampler.clone(), field, r)?;
        for (j, rec) in [hub, blade].iter().enumerate() {
            stats[f][j] = responses(&flight.system, rec, (field.dt(), skip))?;
        }
    }
    Ok(Run { stats })
}

/// Realization `r` of `field` as the hub-sampled and the blade-element inputs (`n x 6N`
/// each, time-major).
fn inputs(
    mut sampler: BladeElement,
    field: &ValidModalField,
    r: u64,
) -> Result<(Vec<f64>, Vec<f64>)> {
    let (n, dt, v, w) = (field.samples(), field.dt(), field.airspeed(), sampler.width());
    let mut stream = field.stream(r)?;
    let (mut hub, mut blade) = (vec![0.0; n * w], vec![0.0; n * w]);
    for (k, (h, b)) in hub.chunks_mut(w).zip(blade.chunks_mut(w)).enumerate() {
        let air = |x: [f64; 3], t: f64, wanted: [bool; 3]| {
            stream.components([x[0] + v * t, x[1], x[2]], t, wanted)
        };
        sampler.sample_with_hubs(k as f64 * dt, air, b, Some(h))?;
    }
    Ok((hub, blade))
}

/// The four responses to `inputs`: their statistics after `skip` samples.
fn responses(
    system: &StateSpace,
    inputs: &[f64],
    (dt, skip): (f64, usize),
) -> Result<Vec<AxisStats>> {
    let n = inputs.len() / system.b().ncols();
    let time: Vec<f64> = (0..n).map(|i| i as f64 * dt).collect();
    let out = lsim(system, inputs, &time, None, Interpolation::Foh)?;
    let p = out.n_outputs;
    let welch = welch_params(dt, n - skip);
    (0..p)
        .map(|o| {
            let y: Vec<f64> = out.outputs[skip * p..].iter().skip(o).step_by(p).copied().collect();
            let mean = y.iter().sum::<f64>() / y.len() as f64;
            let mean_square = y.iter().map(|v| (v - mean).powi(2)).sum::<f64>() / y.len() as f64;
            let spectrum = turb_analysis::welch(&y, &welch)?;
            let df = spectrum.frequency_hz.get(1).copied().unwrap_or(1.0);
            let bands = BANDS_HZ.map(|(_, [lo, hi])| {
                let inside = spectrum.frequency_hz.iter().zip(&spectrum.values);
                inside.filter(|(f, _)| (lo..hi).contains(*f)).map(|(_, s)| s * df).sum()
            });
            Ok(AxisStats { mean_square, bands, psd: spectrum.values })
        })
        .collect()
}

fn welch_params(dt: f64, samples: usize) -> WelchParams {
    WelchParams::new(1.0 / dt).nperseg(NPERSEG.min(samples)).detrend(Detrend::Constant)
}

/// One airspeed's summary from its realizations.
fn case(v: f64, runs: &[Run]) -> Result<BladeElementCase> {
    let mut fields = BTreeMap::new();
    for (f, name) in FIELDS.iter().enumerate() {
        let constant_hubs = v == 0.0 && f == 0;
        let mut axes = BTreeMap::new();
        for (a, (axis, unit)) in AXES.iter().enumerate() {
            let ms =
                |j: usize| runs.iter().map(|r| r.stats[f][j][a].mean_square).collect::<Vec<_>>();
            let rms_hub = if constant_hubs { None } else { Some(MeanSe::rms_of(&ms(0))?) };
            let mut band_ratio_db = BTreeMap::new();
            let mut attenuated = BTreeMap::new();
            for (i, (key, _)) in BANDS_HZ.iter().enumerate() {
                let ratio = if constant_hubs {
                    None
                } else {
                    let db: Vec<f64> = runs
                        .iter()
                        .map(|r| {
                            10.0 * (r.stats[f][1][a].bands[i] / r.stats[f][0][a].bands[i]).log10()
                        })
                        .collect();
                    Some(MeanSe::of(&db)?)
                };
                attenuated.insert(
                    key.to_string(),
                    ratio.as_ref().is_some_and(|m| m.mean + 2.0 * m.standard_error < 0.0),
                );
                band_ratio_db.insert(key.to_string(), ratio);
            }
            let record = BladeElementAxis {
                unit: unit.to_string(),
                rms_hub,
                rms_blade: MeanSe::rms_of(&ms(1))?,
                band_ratio_db,
                attenuated,
            };
            axes.insert(axis.to_string(), record);
        }
        fields.insert(name.to_string(), BladeElementField { axes });
    }
    Ok(BladeElementCase { airspeed_ft_s: v, fields })
}

/// The realization-mean PSD per field, sampling and axis.
fn mean_psds(runs: &[Run]) -> [[Vec<Vec<f64>>; 2]; 2] {
    let mut out: [[Vec<Vec<f64>>; 2]; 2] = Default::default();
    for (f, per_field) in out.iter_mut().enumerate() {
        for (j, per_sampling) in per_field.iter_mut().enumerate() {
            *per_sampling = (0..AXES.len())
                .map(|a| {
                    let len = runs[0].stats[f][j][a].psd.len();
                    (0..len)
                        .map(|i| {
                            runs.iter().map(|r| r.stats[f][j][a].psd[i]).sum::<f64>()
                                / runs.len() as f64
                        })
                        .collect()
                })
                .collect();
        }
    }
    out
}

/// Frequency, then per airspeed, field, axis and sampling the realization-mean PSD
/// (one-sided per Hz), `v{V}_{field}_{axis}_{hub|blade}`.
fn table(b: &BladeElementStudy, frequency: &[f64], psds: &[[[Vec<Vec<f64>>; 2]; 2]]) -> Table {
    let mut names = vec!["frequency_hz".to_string()];
    let mut cols = vec![frequency.to_vec()];
    for (v, per_v) in b.airspeeds_ft_s.iter().zip(psds) {
        for (f, field) in FIELDS.iter().enumerate() {
            for (a, (axis, _)) in AXES.iter().enumerate() {
                for (j, sampling) in ["hub", "blade"].iter().enumerate() {
                    names.push(format!("v{}_{field}_{axis}_{sampling}", number(*v)));
                    cols.push(per_v[f][j][a].clone());
                }
            }
        }
    }
    Table::new(names, cols)
}

/// Per axis, the PSD ratio blade over hub (dB) of every airspeed and field against
/// frequency (none for the frozen field in hover).
fn figure(k: &str, b: &BladeElementStudy, table: &Table) -> LineFigure {
    let col = |name: &str| table.column(name).map(|c| c.to_vec()).unwrap_or_default();
    let x: Vec<f64> = col("frequency_hz");
    let panels = AXES
        .iter()
        .map(|(axis, _)| {
            let mut lines = Vec::new();
            for v in &b.airspeeds_ft_s {
                for (f, field) in FIELDS.iter().enumerate() {
                    if *v == 0.0 && f == 0 {
                        continue;
                    }
                    let stem = format!("v{}_{field}_{axis}", number(*v));
                    let (hub, blade) = (col(&format!("{stem}_hub")), col(&format!("{stem}_blade")));
                    let ratio: Vec<f64> =
                        hub.iter().zip(&blade).map(|(h, b)| 10.0 * (b / h).log10()).collect();
                    lines.push(Line {
                        label: format!("V = {} ft/s, {field}", number(*v)),
                        x: x[1..].to_vec(),
                        y: ratio[1..].to_vec(),
                        style: if f == 0 { LineStyle::Solid } else { LineStyle::Dashed },
                        colour: lines.len(),
                    });
                }
            }
            Panel {
                title: format!("{axis}: blade-element over hub-sampled, PSD ratio"),
                x_label: "frequency, Hz".into(),
                y_label: "dB".into(),
                log_x: true,
                log_y: false,
                lines,
                ..Panel::default()
            }
        })
        .collect();
    LineFigure {
        title: format!(
            "{k}: {} ({}, {}) blade-element against hub-sampled turbulence",
            b.preset, b.level, b.control_law
        ),
        panels,
        columns: 2,
    }
}
