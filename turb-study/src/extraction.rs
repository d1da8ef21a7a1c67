//! The CETI extracted on the vehicle it drives (`ceti-extraction`): at each fidelity level,
//! the preset closed by the study's control law flies the spectra of a theoretical
//! turbulence; the control spectra that best reproduce its body-output response
//! ([`turb_ade::extract_control_spectra`], analytic, no sampling error) are fitted with the
//! thesis's CETI form (first order `K / (s + a)` for `lat lon ped`, the second-order form
//! for `col`, [`turb_ceti::fit_first_order`] / [`turb_ceti::fit_second_order`]), and the
//! output PSDs the extracted and the published CETI drive are set against the turbulence's
//! ([`turb_ade::output_psd_distance`]).

use crate::convert::{airspeed_ft_s, gust_config, spectra, welch_params};
use crate::error::{Context, Result, StudyError};
use crate::extraction_welch::{Flights, welch_check};
use crate::results::StudyResult;
use crate::schema::{ExtractionStudy, Scenario, Source, TheoreticalSource};
use crate::summary::{ChannelFitRecord, ExtractionLevelRecord, ExtractionRecord, StudyRecord};
use std::collections::BTreeMap;
use std::f64::consts::PI;
use turb_ade::{FrequencyAdeOptions, extract_control_spectra, output_psd_distance};
use turb_filters::Method;
use turb_lti_sim::{NoiseSource, TransferFunction};
use turb_names::Params;
use turb_output::Table;
use turb_plot::{Line, LineFigure, LineStyle, Panel};
use turb_vehicles::presets;

/// The grid of the extraction, points per decade.
const POINTS_PER_DECADE: usize = 50;

/// The bytes the study holds at its peak for records of `n` samples: per realization in
/// flight (one per thread, four flights each) the record with its warm-up (taken as twice
/// the record), its inputs, and outputs and states (at most 64 each); the FFT turbulence
/// record (eight times as long, six axes) and the correlated controls' spectra (FFT length up
/// to four times the record, eight inputs); and the map of the correlated controls (up to
/// `n` frequencies of 8 inputs by 4 noises, complex).
pub fn memory_bytes(e: &ExtractionStudy, n: f64, threads: f64) -> f64 {
    let per_flight = 8.0 * 2.0 * n * (6.0 + 4.0 + 2.0 * 64.0);
    let synthesis = 8.0 * (8.0 * 2.0 * n * 6.0 + 4.0 * 2.0 * n * 8.0 * 2.0);
    let realizations = e.realizations.unwrap_or(0) as f64;
    threads.min(realizations) * (4.0 * per_flight + synthesis) + 16.0 * n * 32.0
}

/// Runs the study `k`.
pub fn ceti_extraction(
    k: &str,
    e: &ExtractionStudy,
    (s, ceti): (&Scenario, &turb_ceti::ValidCeti),
) -> Result<StudyResult> {
    let Source::Theoretical(t) = &s.sources[&e.source] else { unreachable!("validated") };
    let turbulence_shape = Turbulence::of(t)?;
    let gust = |w: f64| turbulence_shape.shape(w);
    let band = grid(e.band_rad_s)?;
    let channels: Vec<&str> = ceti.channels().iter().map(|(n, _)| *n).collect();
    let dt = s.scenario.dt_s;
    let turbulence = gust_config(t, Method::Fft, dt, s.noise_of(&e.source))?;
    let welch = welch_params(&s.analysis.welch, 1.0 / dt).check(ceti.samples)?;
    let mut levels = BTreeMap::new();
    let mut columns = vec![band.omega_rad_s.iter().map(|w| w / (2.0 * PI)).collect::<Vec<_>>()];
    let mut names = vec!["frequency_hz".to_string()];
    for &level in &e.levels {
        let open = presets::preset_at(&e.preset, level)
            .ok_or_else(|| StudyError::Invalid(format!("'{}' is not a preset", e.preset)))??;
        let (flown, _) = e.control_law.apply(&open)?;
        let label = format!("{} at {level}", e.preset);
        let fits = fit_channels(&flown, &gust, &band, ceti).context(|| label.clone())?;
        let flights = Flights {
            turbulence: &turbulence,
            published: ceti,
            extracted_noise: NoiseSource::new(
                ceti.noise.seed,
                &format!("studies.{k}.extracted.{}", level.name()),
            ),
            correlated_noise: NoiseSource::new(
                ceti.noise.seed,
                &format!("studies.{k}.correlated.{}", level.name()),
            ),
            extraction_band: &band,
            realizations: e.realizations.unwrap_or(0),
            samples: ceti.samples,
            welch: &welch,
            band_hz: e.band_rad_s.map(|w| w / (2.0 * PI)),
        };
        let rec =
            level_record(&flown, (&fits, &band), &flights, &gust).context(|| label.clone())?;
        for (name, (psd, fit)) in &fits.spectra {
            names.push(format!("{level}_{name}_extracted"));
            columns.push(psd.clone());
            names.push(format!("{level}_{name}_fit"));
            columns.push(fit.clone());
        }
        levels.insert(level.name().to_string(), rec);
    }
    let published: Vec<Vec<f64>> = ceti
        .transfer_functions
        .iter()
        .map(|tf| tf.freq_response(&band.omega_rad_s).iter().map(|z| 2.0 * z.norm_sqr()).collect())
        .collect();
    for (name, p) in channels.iter().zip(&published) {
        names.push(format!("published_{name}"));
        columns.push(p.clone());
    }
    let record = ExtractionRecord {
        preset: e.preset.clone(),
        control_law: e.control_law.name().to_string(),
        band_rad_s: e.band_rad_s,
        level_order: e.levels.iter().map(|l| l.name().to_string()).collect(),
        levels,
    };
    let table = Table::new(names, columns);
    let figure = figure(k, &record, &table, &channels);
    Ok(StudyResult { table, figure, summary: StudyRecord::CetiExtraction(record) })
}

/// The turbulence of a theoretical source as the extraction takes it: its spectra, airspeed
/// and rate signs, shaped as the FFT method realizes it ([`turb_filters::fft::shaping`]:
/// `q` and `r` coherent with `w` and `v`).
pub(crate) struct Turbulence {
    spectra: turb_spectra::Spectra,
    airspeed_ft_s: f64,
    signs: turb_filters::RateSigns,
}

impl Turbulence {
    /// The turbulence of source `t`.
    pub(crate) fn of(t: &TheoreticalSource) -> Result<Self> {
        let this =
            Turbulence { spectra: spectra(t)?, airspeed_ft_s: airspeed_ft_s(t)?, signs: t.signs };
        // the shaping's only error, a non-positive airspeed, is refused here once
        turb_filters::fft::shaping(&this.spectra, this.airspeed_ft_s, this.signs, 1.0)?;
        Ok(this)
    }

    /// The shaping at `w` rad/s ([`turb_ade::extraction::GustShape`]).
    pub(crate) fn shape(&self, w: f64) -> Vec<[turb_lti_sim::c64; 6]> {
        turb_filters::fft::shaping(&self.spectra, self.airspeed_ft_s, self.signs, w)
            .map(|f| f.to_vec())
            .unwrap_or_default()
    }
}

/// The extraction grid over `band_rad_s`.
pub(crate) fn grid([lo, hi]: [f64; 2]) -> Result<turb_ade::ValidFrequencyAde> {
    Ok(FrequencyAdeOptions { low_rad_s: lo, high_rad_s: hi, points_per_decade: POINTS_PER_DECADE }
        .check()?)
}

/// A channel's name with its extracted and fitted spectra, one-sided per Hz.
pub(crate) type ChannelSpectra = (String, (Vec<f64>, Vec<f64>));

/// The CETI form fitted to each channel of `ceti` on `flown`: the transfer functions by
/// vehicle input (fitted and published), the fit records, and each channel's extracted and
/// fitted spectra (one-sided per Hz) for the table.
pub(crate) struct Fits {
    pub fitted_by_input: Vec<Option<TransferFunction>>,
    pub published_by_input: Vec<Option<TransferFunction>>,
    pub records: BTreeMap<String, ChannelFitRecord>,
    pub spectra: Vec<ChannelSpectra>,
}

/// Extracts the control spectra of `flown` in `gust` over `band` and fits the CETI form to
/// each channel of `ceti` (first order, or the published second-order form where it is
/// identifiable in the band).
pub(crate) fn fit_channels(
    flown: &turb_vehicles::LinearVehicle,
    gust: turb_ade::extraction::GustShape,
    band: &turb_ade::ValidFrequencyAde,
    ceti: &turb_ceti::ValidCeti,
) -> Result<Fits> {
    let extracted = extract_control_spectra(flown, gust, band)?;
    let (f_lo, f_hi) =
        (band.omega_rad_s[0] / (2.0 * PI), band.omega_rad_s.last().unwrap() / (2.0 * PI));
    let mut fits = Fits {
        fitted_by_input: vec![None; flown.n_inputs()],
        published_by_input: vec![None; flown.n_inputs()],
        records: BTreeMap::new(),
        spectra: Vec::new(),
    };
    for (c, (name, _)) in ceti.channels().iter().enumerate() {
        let j = flown.input_index(name)?;
        let psd = extracted.one_sided_per_hz(j);
        let published = &ceti.transfer_functions[c];
        let second =
            (published.den().len() == 3).then(|| second_order(&psd, (f_lo, f_hi), published));
        let (tf, rec) = match second {
            Some(Ok(fitted)) => fitted,
            // first order, or the second-order form not identifiable in the band (its zero and
            // second pole beyond it): the first-order form, which the record says
            _ => first_order(&psd, (f_lo, f_hi), published).context(|| name.to_string())?,
        };
        let fit_psd =
            tf.freq_response(&extracted.omega_rad_s).iter().map(|z| 2.0 * z.norm_sqr()).collect();
        fits.spectra.push((name.to_string(), (psd.values, fit_psd)));
        fits.records.insert(name.to_string(), rec);
        fits.fitted_by_input[j] = Some(tf);
        fits.published_by_input[j] = Some(published.clone());
    }
    Ok(fits)
}

/// The CETI extracted on `flown` in `turbulence` over `band_rad_s`, as a CETI source to fly:
/// the channels of `ceti` with their fitted forms, unit-intensity noise drawn from `noise`,
/// on `ceti`'s grid.
pub(crate) fn extracted_ceti(
    flown: &turb_vehicles::LinearVehicle,
    turbulence: &Turbulence,
    band_rad_s: [f64; 2],
    (ceti, noise): (&turb_ceti::ValidCeti, NoiseSource),
) -> Result<turb_ceti::ValidCeti> {
    let gust = |w: f64| turbulence.shape(w);
    let fits = fit_channels(flown, &gust, &grid(band_rad_s)?, ceti)?;
    let transfer_functions = ceti
        .channels()
        .iter()
        .map(|(name, _)| Ok(fits.fitted_by_input[flown.input_index(name)?].clone()))
        .collect::<Result<Option<Vec<_>>>>()?
        .ok_or_else(|| StudyError::Invalid("a CETI channel was not fitted".into()))?;
    Ok(turb_ceti::ValidCeti {
        transfer_functions,
        noise,
        convention: turb_ceti::NoiseConvention::UnitIntensity,
        ..ceti.clone()
    })
}

/// One level: the fits beside the published CETI, the output distances and the simulated
/// check.
fn level_record(
    flown: &turb_vehicles::LinearVehicle,
    (fits, band): (&Fits, &turb_ade::ValidFrequencyAde),
    flights: &Flights,
    gust: turb_ade::extraction::GustShape,
) -> Result<ExtractionLevelRecord> {
    let (fitted_tf, published_tf) = (&fits.fitted_by_input, &fits.published_by_input);
    let ours = output_psd_distance(flown, fitted_tf, gust, band)?;
    let theirs = output_psd_distance(flown, published_tf, gust, band)?;
    let limits = turb_ade::extraction_limits(flown, gust, band)?;
    let welch_check = (flights.realizations > 0)
        .then(|| welch_check(flown, (fitted_tf, published_tf), gust, flights))
        .transpose()?;
    let by_output = |names: &[String], x: &[f64]| -> BTreeMap<String, f64> {
        names.iter().cloned().zip(x.iter().copied()).collect()
    };
    Ok(ExtractionLevelRecord {
        channels: fits.records.clone(),
        extracted_power_ratio_db: by_output(&ours.outputs, &ours.power_ratio_db),
        extracted_shape_rms_db: by_output(&ours.outputs, &ours.rms_db),
        published_power_ratio_db: by_output(&theirs.outputs, &theirs.power_ratio_db),
        published_shape_rms_db: by_output(&theirs.outputs, &theirs.rms_db),
        correlated_shape_rms_db: by_output(&limits.correlated.outputs, &limits.correlated.rms_db),
        independent_shape_rms_db: by_output(
            &limits.independent.outputs,
            &limits.independent.rms_db,
        ),
        welch_check,
    })
}

/// The first-order CETI `K / (s + a)` fitted to `psd`, with its record.
fn first_order(
    psd: &turb_analysis::Spectrum,
    (f_lo, f_hi): (f64, f64),
    published: &TransferFunction,
) -> Result<(TransferFunction, ChannelFitRecord)> {
    let fit = turb_ceti::fit_first_order(psd, f_lo, f_hi)?;
    let tf = TransferFunction::new(&[fit.gain], &[1.0, fit.break_rad_s])?;
    let record = ChannelFitRecord {
        form: "first-order".into(),
        gain: fit.gain,
        poles_rad_s: vec![fit.break_rad_s],
        zeros_rad_s: vec![],
        fit_rms_error_db: fit.rms_error_db,
        published_gain: published.num()[0],
        published_poles_rad_s: published_poles(published),
    };
    Ok((tf, record))
}

/// The second-order CETI `K (s + z) / ((s + p1)(s + p2))` fitted to `psd`, started from the
/// published form's zero and poles.
fn second_order(
    psd: &turb_analysis::Spectrum,
    (f_lo, f_hi): (f64, f64),
    published: &TransferFunction,
) -> Result<(TransferFunction, ChannelFitRecord)> {
    let poles = published_poles(published);
    let zero = published.num()[1] / published.num()[0];
    let fit = turb_ceti::fit_second_order(psd, f_lo, f_hi, (zero, poles[0], poles[1]))?;
    let ((p1, p2), z) = (fit.poles_rad_s, fit.zero_rad_s);
    let tf = TransferFunction::new(&[fit.gain, fit.gain * z], &[1.0, p1 + p2, p1 * p2])?;
    let record = ChannelFitRecord {
        form: "second-order".into(),
        gain: fit.gain,
        poles_rad_s: vec![p1, p2],
        zeros_rad_s: vec![z],
        fit_rms_error_db: fit.rms_error_db,
        published_gain: published.num()[0],
        published_poles_rad_s: poles,
    };
    Ok((tf, record))
}

/// The real poles of a published CETI channel, rad/s (`s + a`, or the two roots of
/// `s^2 + b s + c`), ascending.
fn published_poles(tf: &TransferFunction) -> Vec<f64> {
    let d = tf.den();
    if d.len() == 2 {
        return vec![d[1]];
    }
    let disc = (d[1] * d[1] - 4.0 * d[2]).max(0.0).sqrt();
    vec![(d[1] - disc) / 2.0, (d[1] + disc) / 2.0]
}

/// Per channel: each level's extracted spectrum (solid) and fit (dashed), and the published
/// CETI (dashed, a colour of its own), one-sided per Hz.
fn figure(k: &str, rec: &ExtractionRecord, table: &Table, channels: &[&str]) -> LineFigure {
    let col = |name: &str| table.column(name).map(|c| c.to_vec()).unwrap_or_default();
    let f = col("frequency_hz");
    let panels = channels
        .iter()
        .map(|name| {
            let mut lines = Vec::new();
            for (i, level) in rec.level_order.iter().enumerate() {
                lines.push(Line {
                    label: format!("extracted, {level}"),
                    x: f.clone(),
                    y: col(&format!("{level}_{name}_extracted")),
                    style: LineStyle::Solid,
                    colour: i,
                });
                lines.push(Line {
                    label: format!("fit, {level}"),
                    x: f.clone(),
                    y: col(&format!("{level}_{name}_fit")),
                    style: LineStyle::Dashed,
                    colour: i,
                });
            }
            lines.push(Line {
                label: "published".into(),
                x: f.clone(),
                y: col(&format!("published_{name}")),
                style: LineStyle::Dashed,
                colour: rec.level_order.len(),
            });
            Panel {
                title: format!("{name}: CETI spectrum, one-sided per Hz"),
                x_label: "frequency, Hz".into(),
                y_label: "(in)²/Hz".into(),
                log_x: true,
                log_y: true,
                lines,
                ..Panel::default()
            }
        })
        .collect();
    LineFigure {
        title: format!(
            "{k}: the CETI extracted on {} ({}) against the published one",
            rec.preset, rec.control_law
        ),
        panels,
        columns: 2,
    }
}
