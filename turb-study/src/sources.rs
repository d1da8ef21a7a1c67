//! The turbulence sources of a study: theoretical gusts (Dryden, von Karman), CETI control
//! histories (UH-60, Iris+), the Hybrid model, and the ADE mappings of CETI histories through
//! a vehicle. Each returns its series and its record in `summary.json`.

use crate::convert::spectra;
use crate::error::{Context, Result, Stop, StudyError};
use crate::schema::{AdeSource, CetiSource, FitUnits, HybridSource, TheoreticalSource, WindSource};
use crate::series::{Signals, gusts};
use crate::summary::{
    CetiRecord, EnsembleComponent, EnsembleRecord, HybridRecord, NormalizedEnsemble, SourceRecord,
    TheoreticalRecord, WindRecord,
};
use std::collections::BTreeMap;
use std::path::Path;
use turb_ade::records::{AdeRecord, IrisAdeRecord};
use turb_ceti::{CetiModel, FirstOrderCeti, Uh60Ceti, Uh60Coefficients, ValidCeti};
use turb_ensemble::EnsembleConfig;
use turb_filters::{NoiseSource, ValidGustConfig};
use turb_output::Table;
use turb_output::limits::Limits;
use turb_spectra::{Component, IntensityOptions, LengthUnit, TurbulenceParams};
use turb_vehicles::{LinearVehicle, RotorGusts};
use turb_wind::{
    DiscreteGust, FlightState, TRAJECTORY_COLUMNS, Trajectory, ValidWindConfig, WindConfig,
    WindOptions, WindSample,
};

/// A theoretical source: `n` samples of its checked configuration `cfg`
/// ([`crate::convert::gust_config`]), with the analytic standard deviations and the sampling
/// error of a realized sigma over the record.
pub fn theoretical(
    t: &TheoreticalSource,
    cfg: &ValidGustConfig,
    n: usize,
    stop: Stop,
) -> Result<(Signals, SourceRecord)> {
    let dt_s = cfg.config().dt;
    let g = cfg.record(n, 0)?;
    let p = TurbulenceParams::try_from(t)?;
    let sp = spectra(t)?;
    let analytic_std: Vec<f64> = Component::ALL.iter().map(|c| sp.variance(*c).sqrt()).collect();
    // Sampling error of a realized sigma over the record: for an exponential correlation
    // with time tau = L / V the variance estimate has relative variance 2 tau / T (T >> tau),
    // so sigma has relative standard error sqrt(tau / (2 T)).
    let record_s = (n - 1) as f64 * dt_s;
    let airspeed_ft_s = crate::convert::airspeed_ft_s(t)?;
    let tau: Vec<f64> = p.length().iter().map(|l| l / airspeed_ft_s).collect();
    let sampling: Vec<f64> = tau.iter().map(|x| (x / (2.0 * record_s)).sqrt()).collect();
    let ensemble = t.realizations.map(|r| ensemble(cfg, n, r, stop)).transpose()?;
    let info = SourceRecord::Theoretical(TheoreticalRecord {
        model: t.model.name().into(),
        spec: t.spec.name().into(),
        method: t.method.name().into(),
        sigma_ft_s: p.sigma(),
        length_ft: p.length(),
        span_ft: p.span(),
        airspeed_ft_s,
        analytic_std,
        correlation_time_s: tau,
        sigma_sampling_rel_std: sampling,
        ensemble,
    });
    Ok((g, info))
}

/// `realizations` records of `n` samples of `cfg` (realizations `0..realizations`), reduced
/// to each component's mean and RMS with standard errors across them.
fn ensemble(
    cfg: &ValidGustConfig,
    n: usize,
    realizations: usize,
    stop: Stop,
) -> Result<EnsembleRecord> {
    let stats = EnsembleConfig::new(cfg.clone(), n, realizations).check()?.run_until(stop.0)?;
    let predicted = cfg.predicted_variance(n)?;
    let components = stats
        .channels
        .iter()
        .zip(predicted)
        .map(|(c, v)| {
            let (rms, se, predicted_rms) = (c.rms.value, c.rms.standard_error, v.sqrt());
            EnsembleComponent {
                name: c.name.clone(),
                unit: c.unit.clone(),
                mean: c.mean.value,
                mean_standard_error: c.mean.standard_error,
                rms,
                rms_standard_error: se,
                predicted_rms,
                rms_z: (se > 0.0).then(|| (rms - predicted_rms) / se),
            }
        })
        .collect();
    Ok(EnsembleRecord { realizations, samples: n, components })
}

/// A CETI source: the control histories of the UH-60 (four channels, in) or the Iris+
/// (`lon`, rad/s) CETI model driven by white noise of the source's convention, as `valid`
/// ([`crate::convert::ceti`]) checked them. The record is realization `realization` of the
/// source's noise (0 for the scenario's series; the fidelity study draws the others).
pub fn ceti(
    c: &CetiSource,
    valid: &ValidCeti,
    realization: u64,
) -> Result<(Signals, SourceRecord)> {
    let convention = c.noise.name().to_string();
    let predicted_rms = || -> Result<f64> { Ok(valid.predicted_variance()?[0].sqrt()) };
    let info = match &valid.model {
        CetiModel::Uh60(m) => CetiRecord::Uh60 {
            model: "uh60".into(),
            sigma_ft_s: c.sigma_ft_s,
            u0_ft_s: c.u0_ft_s,
            length_ft: c.length_ft,
            cyclic_rms_closed_form_in: m.cyclic_rms_closed_form(),
            cyclic_rms_predicted_in: predicted_rms()?,
            noise: convention,
        },
        CetiModel::IrisPlus(m) => CetiRecord::IrisPlus {
            model: "iris-plus".into(),
            gain: m.gain,
            break_rad_s: m.break_rad_s,
            rms_closed_form: m.gain / (2.0 * m.break_rad_s).sqrt(),
            rms_predicted: predicted_rms()?,
            noise: convention,
        },
    };
    let h = valid.record(realization).context(|| "CETI".into())?;
    Ok((h, SourceRecord::Ceti(info)))
}

/// The Hybrid model: the Iris+ longitudinal ADE scaled to the UH-60's lateral CETI; its
/// lateral scale the thesis's 0.2, the one given, or the one that makes the u_t RMS the
/// analytic sigma_u of `calibrate` (a theoretical source, with its name).
pub fn hybrid(
    k: &str,
    h: &HybridSource,
    calibrate: Option<(&str, &TheoreticalSource)>,
    (dt_s, n, noise): (f64, usize, NoiseSource),
) -> Result<(Signals, SourceRecord)> {
    let c = Uh60Ceti::new(Uh60Coefficients::default(), h.sigma_ft_s, h.u0_ft_s, h.length_ft)
        .context(|| k.into())?;
    let m = turb_ade::hybrid::HybridModel::thesis(c).context(|| k.into())?;
    let (scale, basis) = match (h.lateral_scale, calibrate) {
        (Some(x), _) => (x, "given".to_string()),
        (None, Some((name, t))) => {
            let sigma = crate::convert::spectra(t)?.variance(turb_spectra::Component::U).sqrt();
            let x = m.calibrated_scale(sigma).context(|| k.into())?;
            (x, format!("calibrated to sigma_u = {sigma:.4} ft/s of '{name}'"))
        }
        (None, None) => (turb_ade::hybrid::HybridModel::THESIS_LATERAL_SCALE, "thesis".into()),
    };
    let m = m.with_lateral_scale(scale).context(|| k.into())?;
    let g = m.generate(dt_s, n, (noise, 0)).context(|| k.into())?;
    let info = SourceRecord::Hybrid(HybridRecord {
        lateral_scale: m.lateral_scale,
        lateral_scale_basis: basis,
        u_rms_closed_form_ft_s: m.u_rms_closed_form(),
        u_per_delta: m.u_per_delta,
        w_per_col_ft_s_per_in: m.w_per_col,
        iris_gain: m.iris.gain,
        iris_break_rad_s: m.iris.break_rad_s,
    });
    Ok((g, info))
}

/// An ADE source: the CETI series `ceti` mapped to gusts through vehicle `v`'s gust matrix;
/// the record is the mapping's diagnostics, given with the singular values of the (weighted)
/// gust matrix.
pub fn ade(
    k: &str,
    a: &AdeSource,
    ceti: &Signals,
    v: &LinearVehicle,
) -> Result<(Signals, AdeRecord, Vec<f64>)> {
    if ceti.names() != v.input_names().as_slice() {
        return Err(StudyError::Invalid(format!(
            "sources.{k}: the CETI channels ({}) are not the inputs of vehicle '{}' ({})",
            ceti.names().join(", "),
            a.vehicle,
            v.input_names().join(", ")
        )));
    }
    let fit = match a.fit_units {
        FitUnits::Ft => v.clone(),
        FitUnits::M => v.with_velocities_in_m_s().context(|| k.into())?,
    };
    let mut map =
        turb_ade::vehicle_mapping_weighted(&fit, a.bt, a.weighting, None).context(|| k.into())?;
    if a.fit_units == FitUnits::M && a.bt != turb_ade::BtVariant::Physics {
        // A-column gust matrices take u_t, v_t, w_t in the units of the velocity states
        // (m/s here); the physics Bt takes ft/s. The gusts leave in ft/s either way.
        for i in 0..3 {
            for j in 0..map.mapping.ncols() {
                map.mapping[(i, j)] /= turb_spectra::units::M_PER_FT;
            }
        }
    }
    let g = map.map_signals(ceti, v.gust_units()).context(|| k.into())?;
    let info = AdeRecord::new(&map, v, a.bt);
    Ok((g, info, map.pinv.singular_values.clone()))
}

/// The Iris ADE of an `iris-plus` CETI source's record ([`turb_ade::hybrid::IrisAde`], the
/// one implementation of `turb ade --ceti iris-plus` and Python's `turb.iris_ade`).
pub fn iris_ade(
    k: &str,
    ceti_name: &str,
    c: &Signals,
    v: &LinearVehicle,
) -> Result<(Signals, SourceRecord)> {
    let lon = c.channel("lon").map_err(|_| {
        StudyError::Invalid(format!("sources.{k}: CETI '{ceti_name}' has no lon channel"))
    })?;
    let ade = turb_ade::hybrid::IrisAde::new(v).context(|| k.into())?;
    let g =
        ade.map_record(lon, c.dt_s(), &FirstOrderCeti::iris_plus_derived()).context(|| k.into())?;
    Ok((g, SourceRecord::IrisAde(IrisAdeRecord::new(&ade))))
}

/// The two series of a wind source: the body-axis wind `u v w p q r` (ft/s, rad/s) and
/// the conditions along the path (`NAME_conditions`: height, airspeed used, sigma and L of
/// each component, mean wind, the NED wind, `sigma_u / V`, and the generator's outputs
/// `u_g v_g w_g` divided by their sigma, which are unit-variance processes all along).
pub struct WindSeries {
    /// The body-axis wind.
    pub wind: Signals,
    /// The conditions.
    pub conditions: Signals,
}

/// Channels of a wind source's conditions series, with their units.
pub const WIND_CONDITIONS: [(&str, &str); 16] = [
    ("height", "ft"),
    ("airspeed_used", "ft/s"),
    ("sigma_u", "ft/s"),
    ("sigma_v", "ft/s"),
    ("sigma_w", "ft/s"),
    ("length_u", "ft"),
    ("length_v", "ft"),
    ("length_w", "ft"),
    ("mean_wind", "ft/s"),
    ("wind_north", "ft/s"),
    ("wind_east", "ft/s"),
    ("wind_down", "ft/s"),
    ("sigma_u_over_airspeed", ""),
    ("u_g_normalized", ""),
    ("v_g_normalized", ""),
    ("w_g_normalized", ""),
];

/// A wind source: the environment along the trajectory file (relative to `base`),
/// interpolated onto `n` samples at `dt_s`.
pub fn wind(
    w: &WindSource,
    cfg: &ValidWindConfig,
    base: &Path,
    n: usize,
    stop: Stop,
) -> Result<(WindSeries, SourceRecord)> {
    let dt_s = cfg.config().dt_s;
    let path = trajectory(w, base)?;
    let states = path.resample(dt_s, n)?;
    let samples = cfg.record(0, &states)?;
    let rows: Vec<[f64; 6]> = samples
        .iter()
        .map(|s| {
            let [u, v, ww] = s.body_ft_s;
            let [p, q, r] = s.rates_rad_s;
            [u, v, ww, p, q, r]
        })
        .collect();
    let conditions: Vec<[f64; 16]> = samples
        .iter()
        .zip(&states)
        .map(|(s, f)| {
            let ([su, sv, sw], [lu, lv, lw], [n, e, d]) = (s.sigma_ft_s, s.length_ft, s.ned_ft_s);
            let (v, g) = (s.airspeed_used_ft_s, s.turbulence);
            let (h, m) = (f.height_ft, s.mean_wind_ft_s);
            [h, v, su, sv, sw, lu, lv, lw, m, n, e, d, su / v, g[0] / su, g[1] / sv, g[2] / sw]
        })
        .collect();
    let names = WIND_CONDITIONS.map(|(n, _)| n.to_string()).to_vec();
    let units = WIND_CONDITIONS.map(|(_, u)| u.to_string()).to_vec();
    let conditions = Signals::from_frames(dt_s, names, units, &conditions)
        .map_err(turb_lti_sim::LtiError::from)?;
    let mut record = wind_record(w, cfg, path.states().len(), &samples, &states);
    record.normalized_ensemble =
        w.realizations.map(|r| normalized_ensemble(cfg, &states, r, stop)).transpose()?;
    Ok((WindSeries { wind: gusts(dt_s, &rows)?, conditions }, SourceRecord::Wind(record)))
}

/// The trajectory file of a wind source, read and checked.
fn trajectory(w: &WindSource, base: &Path) -> Result<Trajectory> {
    let file = crate::checks::scenario_file(base, &w.trajectory, "trajectory")
        .map_err(StudyError::Invalid)?;
    let shown = file.to_string_lossy().to_string();
    let table = Table::read_csv(&shown, &Limits::default())?;
    let mut cols = Vec::with_capacity(TRAJECTORY_COLUMNS.len());
    for name in TRAJECTORY_COLUMNS {
        cols.push(table.column(name).ok_or_else(|| {
            StudyError::Invalid(format!(
                "{shown}: no '{name}' column (need {})",
                TRAJECTORY_COLUMNS.join(",")
            ))
        })?);
    }
    let cols: [&[f64]; 6] = cols.try_into().expect("six columns");
    Trajectory::from_columns(cols, w.trajectory_units, w.angles)
        .map_err(|e| StudyError::Invalid(format!("{shown}: {e}")))
}

/// The environment's configuration of a wind source ([`WindOptions`], every key in ft).
pub(crate) fn wind_config(
    w: &WindSource,
    dt_s: f64,
    noise: NoiseSource,
) -> std::result::Result<WindConfig, turb_wind::WindError> {
    let intensity = IntensityOptions {
        spec: w.spec,
        w20: w.w20_ft_s,
        severity: w.severity,
        exceedance: w.exceedance,
        span: w.span_ft,
        units: LengthUnit::Feet,
    };
    let options = WindOptions {
        mean_wind: w.mean_wind_ft_s,
        wind_direction: w.wind_from_deg,
        shear: w.shear,
        flight_phase: w.flight_phase,
        shear_exponent: w.shear_exponent,
        discrete_gust: w
            .discrete_gusts
            .iter()
            .map(|g| DiscreteGust {
                axis: g.axis,
                amplitude: g.amplitude_ft_s,
                length: g.length_ft,
                start_s: g.start_s,
            })
            .collect(),
        airspeed_floor: w.airspeed_floor_ft_s,
        method: w.method,
        signs: w.signs,
        ..WindOptions::new(w.model, intensity)
    };
    options.config_drawing(dt_s, noise)
}

/// What the environment did along the path.
fn wind_record(
    w: &WindSource,
    cfg: &ValidWindConfig,
    rows: usize,
    samples: &[WindSample],
    states: &[FlightState],
) -> WindRecord {
    let max3 = |f: &dyn Fn(&WindSample) -> [f64; 3]| {
        samples.iter().map(f).fold([0.0f64; 3], |m, x| [0, 1, 2].map(|i| m[i].max(x[i])))
    };
    let heights = states.iter().map(|s| s.height_ft);
    let c = cfg.config();
    WindRecord {
        model: w.model.name().into(),
        spec: w.spec.name().into(),
        method: w.method.name().into(),
        trajectory: w.trajectory.clone(),
        trajectory_rows: rows,
        mean_wind_20ft_ft_s: cfg.mean_wind_20ft_ft_s(),
        wind_from_deg: c.wind_from_deg,
        shear: w.shear.name().into(),
        airspeed_floor_ft_s: c.airspeed_floor_ft_s,
        floored_samples: samples.iter().filter(|s| s.floored).count(),
        shear_clamped_samples: samples.iter().filter(|s| s.shear_clamped).count(),
        height_range_ft: [
            heights.clone().fold(f64::INFINITY, f64::min),
            heights.fold(f64::NEG_INFINITY, f64::max),
        ],
        sigma_max_ft_s: max3(&|s| s.sigma_ft_s),
        sigma_u_over_airspeed_max: samples
            .iter()
            .map(|s| s.sigma_ft_s[0] / s.airspeed_used_ft_s)
            .fold(0.0, f64::max),
        discrete_gusts: w.discrete_gusts.len(),
        normalized_rms: normalized_mean_square(samples.iter()).map(f64::sqrt),
        normalized_ensemble: None,
    }
}

/// The mean square over the samples of `u_g / sigma_u, v_g / sigma_v, w_g / sigma_w`.
fn normalized_mean_square<'a>(samples: impl Iterator<Item = &'a WindSample>) -> [f64; 3] {
    let mut sum = NormalizedSum::default();
    samples.for_each(|s| sum.add(s));
    sum.mean()
}

/// Running sums of the squared normalized outputs.
#[derive(Default)]
struct NormalizedSum {
    sum: [f64; 3],
    n: usize,
}

impl NormalizedSum {
    fn add(&mut self, s: &WindSample) {
        for (i, acc) in self.sum.iter_mut().enumerate() {
            *acc += (s.turbulence[i] / s.sigma_ft_s[i]).powi(2);
        }
        self.n += 1;
    }

    fn mean(&self) -> [f64; 3] {
        self.sum.map(|x| x / self.n as f64)
    }
}

/// The path flown through realizations `0..r` (in parallel, combined in realization order:
/// the same numbers for any thread count), each reduced to its normalized mean squares.
fn normalized_ensemble(
    cfg: &ValidWindConfig,
    states: &[FlightState],
    r: usize,
    stop: Stop,
) -> Result<NormalizedEnsemble> {
    use rayon::prelude::*;
    let each: Vec<[f64; 3]> = (0..r as u64)
        .into_par_iter()
        .map(|k| {
            stop.check()?;
            let mut env = cfg.environment(k, &states[0])?;
            let mut sum = NormalizedSum::default();
            for s in states {
                sum.add(&env.step(s)?);
            }
            Ok(sum.mean())
        })
        .collect::<Result<_>>()?;
    let rf = r as f64;
    let mean = [0, 1, 2].map(|i| each.iter().map(|m| m[i]).sum::<f64>() / rf);
    let se = [0, 1, 2].map(|i| {
        let ss: f64 = each.iter().map(|m| (m[i] - mean[i]).powi(2)).sum();
        (ss / (rf - 1.0) / rf).sqrt()
    });
    Ok(NormalizedEnsemble { realizations: r, mean_square: mean, mean_square_standard_error: se })
}

/// The per-rotor gust inputs of a scenario vehicle (a preset with a rotor model, at its
/// fidelity level).
pub fn rotor_gusts(spec: &crate::schema::VehicleSpec) -> Result<RotorGusts> {
    let name = spec.preset.as_deref().ok_or_else(|| {
        StudyError::Invalid("a field needs a preset vehicle (its rotor hubs), not a file".into())
    })?;
    let parts = turb_vehicles::presets::preset_parts(name).ok_or_else(|| {
        StudyError::Invalid(format!("'{name}' has no rotor model (no hubs for a field)"))
    })??;
    Ok(parts.rotor_gusts(spec.fidelity.unwrap_or_default())?)
}

/// The rotor hubs of a scenario vehicle as field points (ft, body axes), named by label.
pub fn field_hubs(spec: &crate::schema::VehicleSpec) -> Result<Vec<turb_field::Point>> {
    let gusts = rotor_gusts(spec)?;
    Ok(gusts
        .hubs()
        .iter()
        .map(|h| turb_field::Point::new(h.label.clone(), h.position_ft))
        .collect())
}

/// A field source's record: realization 0 of the field at the hubs, channels
/// `u_LABEL v_LABEL w_LABEL` (ft/s).
pub fn field(
    f: &crate::schema::FieldSource,
    model: &FieldModel,
    t: &TheoreticalSource,
) -> Result<(Signals, SourceRecord)> {
    match model {
        FieldModel::Veers(valid) => veers_field(f, valid, t),
        FieldModel::Modal { field, blades } => modal_field(f, field, blades.clone(), t),
    }
}

/// A field source's model, checked: the Veers field at the hubs, or the modal field at the
/// hubs or (with blade stations) sampled at the blades ([`crate::blade_element`]).
#[derive(Debug, Clone)]
pub enum FieldModel {
    /// The Veers field at the hubs.
    Veers(turb_field::ValidField),
    /// The modal field, with the blade-element sampling where stations are given.
    Modal {
        /// The field (its stations: the hubs, then the blade stations).
        field: turb_field::ValidModalField,
        /// The blade-element sampling.
        blades: Option<crate::blade_element::BladeElement>,
    },
}

/// The modal field's record: per step the hubs' `u v w`, or the blade-element inputs.
fn modal_field(
    f: &crate::schema::FieldSource,
    field: &turb_field::ValidModalField,
    blades: Option<crate::blade_element::BladeElement>,
    t: &TheoreticalSource,
) -> Result<(Signals, SourceRecord)> {
    let hubs: Vec<&turb_field::Station> = field
        .stations()
        .iter()
        .filter(|s| matches!(s.motion, turb_field::Motion::Fixed(_)))
        .collect();
    let (names, units): (Vec<String>, Vec<String>) = match &blades {
        Some(b) => b.inputs().into_iter().unzip(),
        None => hubs
            .iter()
            .flat_map(|h| ["u", "v", "w"].map(|c| (format!("{c}_{}", h.name), "ft/s".into())))
            .unzip(),
    };
    let (n, dt, v) = (field.samples(), field.dt(), field.airspeed());
    let mut values = turb_field::error::filled(n * names.len(), 0.0, "field source record")?;
    let mut stream = field.stream(0)?;
    let mut blades = blades;
    for (k, row) in values.chunks_mut(names.len()).enumerate() {
        let time = k as f64 * dt;
        let mut air = |x: [f64; 3], t: f64, wanted: [bool; 3]| {
            stream.components([x[0] + v * t, x[1], x[2]], t, wanted)
        };
        match &mut blades {
            Some(b) => b.sample(time, air, row)?,
            None => {
                for (h, out) in hubs.iter().zip(row.chunks_mut(3)) {
                    out.copy_from_slice(&air(h.motion.position(time), time, [true; 3]));
                }
            }
        }
    }
    let frames: Vec<&[f64]> = values.chunks(names.len()).collect();
    let series = Signals::from_frames(dt, names.clone(), units, &frames)
        .map_err(turb_lti_sim::LtiError::from)?;
    let mut rms = BTreeMap::new();
    for (c, name) in names.iter().enumerate() {
        let x: Vec<f64> = values.iter().skip(c).step_by(names.len()).copied().collect();
        rms.insert(name.clone(), turb_analysis::rms(&x)?);
    }
    let p = TurbulenceParams::try_from(t)?;
    let info = crate::summary::FieldSourceRecord {
        model: t.model.name().into(),
        turbulence: f.turbulence.clone(),
        synthesis: "modes".into(),
        coherence: turb_field::CoherenceModel::Isotropic.to_string(),
        layout: layout_name(field.layout()),
        sigma_ft_s: p.sigma(),
        length_ft: p.length(),
        airspeed_ft_s: crate::convert::airspeed_ft_s(t)?,
        points: hubs.iter().map(|h| (h.name.clone(), h.motion.position(0.0))).collect(),
        block_s: 0.0,
        whole: true,
        semidefinite_bins: 0,
        modes: Some(field.settings().modes),
        sweep_velocity_ft_s: Some(field.settings().sweep),
        stations: f.stations.clone(),
        rms_ft_s: rms,
    };
    Ok((series, SourceRecord::Field(info)))
}

fn layout_name(layout: turb_field::Layout) -> String {
    match layout {
        turb_field::Layout::Tensor => "tensor".into(),
        turb_field::Layout::PerComponent => "per-component".into(),
    }
}

/// The Veers field's record at the hubs.
fn veers_field(
    f: &crate::schema::FieldSource,
    valid: &turb_field::ValidField,
    t: &TheoreticalSource,
) -> Result<(Signals, SourceRecord)> {
    let record = valid.record(0)?;
    let points = valid.points().as_slice();
    let names: Vec<String> =
        points.iter().flat_map(|p| ["u", "v", "w"].map(|c| format!("{c}_{}", p.name))).collect();
    let units = vec!["ft/s".to_string(); names.len()];
    let frames: Vec<&[f64]> = record.values.chunks(names.len()).collect();
    let series = Signals::from_frames(valid.dt(), names.clone(), units, &frames)
        .map_err(turb_lti_sim::LtiError::from)?;
    let mut rms = BTreeMap::new();
    for (c, name) in names.iter().enumerate() {
        let x = record.channel(c / 3, c % 3);
        rms.insert(name.clone(), turb_analysis::rms(&x)?);
    }
    let p = TurbulenceParams::try_from(t)?;
    let info = crate::summary::FieldSourceRecord {
        model: t.model.name().into(),
        turbulence: f.turbulence.clone(),
        synthesis: "veers".into(),
        coherence: f.coherence.to_string(),
        layout: layout_name(valid.spectra().layout()),
        sigma_ft_s: p.sigma(),
        length_ft: p.length(),
        airspeed_ft_s: crate::convert::airspeed_ft_s(t)?,
        points: points.iter().map(|p| (p.name.clone(), p.offset)).collect(),
        block_s: valid.block() as f64 * valid.dt(),
        whole: valid.is_whole(),
        semidefinite_bins: record.diagnostics.semidefinite_bins,
        modes: None,
        sweep_velocity_ft_s: None,
        stations: None,
        rms_ft_s: rms,
    };
    Ok((series, SourceRecord::Field(info)))
}
