//! The CETI extracted on the vehicle it drives (`ceti-extraction`): at each fidelity level,
//! the preset closed by the study's control law flies the spectra of a theoretical
//! turbulence; the control spectra that best reproduce its body-output response
//! ([`turb_ade::extract_control_spectra`], analytic, no sampling error) are fitted with the
//! thesis's CETI form (first order `K / (s + a)` for `lat lon ped`, the second-order form
//! for `col`, [`turb_ceti::fit_first_order`] / [`turb_ceti::fit_second_order`]), and the
//! output PSDs the extracted and the published CETI drive are set against the turbulence's
//! ([`turb_ade::output_psd_distance`]).

use crate::convert::{airspeed_ft_s, spectra};
use crate::error::{Context, Result, StudyError};
use crate::results::StudyResult;
use crate::schema::{ExtractionStudy, Scenario, Source};
use crate::summary::{ChannelFitRecord, ExtractionLevelRecord, ExtractionRecord, StudyRecord};
use std::collections::BTreeMap;
use std::f64::consts::PI;
use turb_ade::{FrequencyAdeOptions, extract_control_spectra, output_psd_distance};
use turb_lti_sim::TransferFunction;
use turb_names::Params;
use turb_output::Table;
use turb_plot::{Line, LineFigure, LineStyle, Panel};
use turb_spectra::Component;
use turb_vehicles::presets;

/// The grid of the extraction, points per decade.
const POINTS_PER_DECADE: usize = 50;

/// Runs the study `k`.
pub fn ceti_extraction(
    k: &str,
    e: &ExtractionStudy,
    (s, ceti): (&Scenario, &turb_ceti::ValidCeti),
) -> Result<StudyResult> {
    let Source::Theoretical(t) = &s.sources[&e.source] else { unreachable!("validated") };
    let (sp, v) = (spectra(t)?, airspeed_ft_s(t)?);
    let axes = [Component::U, Component::V, Component::W, Component::P, Component::Q, Component::R];
    // two-sided per rad/s (variance = (1/2 pi) int S dw): pi times the one-sided Phi
    let gust = |g: usize, w: f64| PI * sp.temporal(axes[g], w, v).unwrap_or(0.0);
    let [lo, hi] = e.band_rad_s;
    let band =
        FrequencyAdeOptions { low_rad_s: lo, high_rad_s: hi, points_per_decade: POINTS_PER_DECADE }
            .check()?;
    let channels: Vec<&str> = ceti.channels().iter().map(|(n, _)| *n).collect();
    let mut levels = BTreeMap::new();
    let mut columns = vec![band.omega_rad_s.iter().map(|w| w / (2.0 * PI)).collect::<Vec<_>>()];
    let mut names = vec!["frequency_hz".to_string()];
    for &level in &e.levels {
        let open = presets::preset_at(&e.preset, level)
            .ok_or_else(|| StudyError::Invalid(format!("'{}' is not a preset", e.preset)))??;
        let (flown, _) = e.control_law.apply(&open)?;
        let label = format!("{} at {level}", e.preset);
        let extracted = extract_control_spectra(&flown, &gust, &band).context(|| label.clone())?;
        let (rec, fitted) = level_record(&flown, (&extracted, &band), ceti, &gust, &channels)
            .context(|| label.clone())?;
        for (name, (psd, fit)) in &fitted {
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

/// One level: the fits beside the published CETI and the output distances; with each
/// channel's extracted and fitted spectra (one-sided per Hz) for the table.
#[allow(clippy::type_complexity)]
fn level_record(
    flown: &turb_vehicles::LinearVehicle,
    (extracted, band): (&turb_ade::ExtractedSpectra, &turb_ade::ValidFrequencyAde),
    ceti: &turb_ceti::ValidCeti,
    gust: turb_ade::extraction::GustPsd,
    channels: &[&str],
) -> Result<(ExtractionLevelRecord, Vec<(String, (Vec<f64>, Vec<f64>))>)> {
    let (f_lo, f_hi) =
        (band.omega_rad_s[0] / (2.0 * PI), band.omega_rad_s.last().unwrap() / (2.0 * PI));
    let mut records = BTreeMap::new();
    let mut fitted_tf = vec![None; flown.n_inputs()];
    let mut published_tf = vec![None; flown.n_inputs()];
    let mut spectra = Vec::new();
    for (c, name) in channels.iter().enumerate() {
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
        spectra.push((name.to_string(), (psd.values, fit_psd)));
        records.insert(name.to_string(), rec);
        fitted_tf[j] = Some(tf);
        published_tf[j] = Some(published.clone());
    }
    let ours = output_psd_distance(flown, &fitted_tf, gust, band)?;
    let theirs = output_psd_distance(flown, &published_tf, gust, band)?;
    let by_output = |names: &[String], x: &[f64]| -> BTreeMap<String, f64> {
        names.iter().cloned().zip(x.iter().copied()).collect()
    };
    Ok((
        ExtractionLevelRecord {
            channels: records,
            extracted_power_ratio_db: by_output(&ours.outputs, &ours.power_ratio_db),
            extracted_shape_rms_db: by_output(&ours.outputs, &ours.rms_db),
            published_power_ratio_db: by_output(&theirs.outputs, &theirs.power_ratio_db),
            published_shape_rms_db: by_output(&theirs.outputs, &theirs.rms_db),
        },
        spectra,
    ))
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
/// CETI (dotted colour), one-sided per Hz.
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
