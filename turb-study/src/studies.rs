//! Studies beyond the thesis's figures: variance against step size, PSD by realization
//! method, CETI extraction and fit, the Iris frequency response. Each gives a table
//! (`<name>.csv`), a figure (`<name>.png/svg`) and its summary.

use crate::convert::{analytic_psd_hz, gust_config, spectra, theoretical_series, welch_params};
use crate::error::{Result, Stop, StudyError};
use crate::results::StudyResult;
use crate::schema::{
    CetiFitStudy, IrisFrequencyStudy, MethodPsdStudy, Scenario, Source, Study, TheoreticalSource,
    VarianceStudy,
};
use crate::series::GUST_CHANNELS;
use crate::summary::{
    CetiFitRecord, IrisCaseRecord, MethodPsdRecord, SlopeRecord, StudyRecord, VarianceRatios,
    VarianceRecord,
};
use rayon::prelude::*;
use std::collections::BTreeMap;
use std::f64::consts::PI;
use turb_analysis::Spectrum;
use turb_ceti::FirstOrderCeti;
use turb_lti_sim::Matrix;
use turb_output::Table;
use turb_plot::{Line, LineFigure, LineStyle, Panel};
use turb_spectra::Component;
use turb_vehicles::LinearVehicle;

fn usage(e: impl std::fmt::Display) -> StudyError {
    StudyError::Invalid(e.to_string())
}

fn source<'a>(s: &'a Scenario, name: &str) -> &'a TheoreticalSource {
    match &s.sources[name] {
        Source::Theoretical(t) => t,
        _ => unreachable!("validated"),
    }
}

/// Runs one study (named `k`) of the scenario `s`; `vehicles` are the open-loop models.
pub fn run_study(
    k: &str,
    study: &Study,
    (s, resolved): (&Scenario, &crate::validate::Resolved),
    vehicles: &BTreeMap<String, LinearVehicle>,
    stop: Stop,
) -> Result<StudyResult> {
    match study {
        Study::VarianceVsDt(v) => variance_vs_dt(k, v, s, stop),
        Study::MethodPsd(m) => method_psd(m, s),
        Study::CetiFit(c) => ceti_fit(c, s, vehicles),
        Study::IrisFrequencyResponse(f) => iris_frequency(f, vehicles),
        Study::CetiAdeFidelity(f) => {
            crate::fidelity::ceti_ade_fidelity(k, f, (s, &resolved.cetis[&f.ceti]), stop)
        }
        Study::CetiAdeSensitivity(f) => {
            crate::sensitivity::ceti_ade_sensitivity(k, f, (s, &resolved.cetis[&f.ceti]), stop)
        }
        Study::CetiExtraction(e) => {
            crate::extraction::ceti_extraction(k, e, (s, &resolved.cetis[&e.ceti]))
        }
        Study::RotorField(f) => crate::rotor_field::rotor_field(k, f, s, stop),
        Study::BladeElement(b) => crate::rotor_blades::blade_element(k, b, s, stop),
    }
}

/// Realized variance / analytic variance for each method and step (mean over realizations),
/// beside the method's own predicted variance for that record length.
fn variance_vs_dt(k: &str, v: &VarianceStudy, s: &Scenario, stop: Stop) -> Result<StudyResult> {
    let t = source(s, &v.source);
    let analytic = spectra(t)?;
    let var_a: Vec<f64> = Component::ALL.iter().map(|c| analytic.variance(*c)).collect();
    let mut names = vec!["dt_s".to_string()];
    let mut cols = vec![v.dt_s.clone()];
    let mut sum = BTreeMap::new();
    // Every (method, step) configuration, then every realization of each, in parallel; the
    // sums run in a fixed order afterwards, so the numbers do not depend on the thread count.
    let noise = s.noise_of(&v.source);
    let mut cfgs = Vec::new();
    for m in &v.methods {
        for dt in &v.dt_s {
            let cfg = gust_config(t, *m, *dt, noise)
                .map_err(|e| StudyError::Invalid(format!("studies.{k}: {m} at dt {dt} s: {e}")))?;
            cfgs.push((cfg, (v.duration_s / dt).round() as usize));
        }
    }
    // Point j takes realizations j R .. (j + 1) R - 1 of the source, or 0 .. R - 1 with
    // common_noise (a paired comparison).
    let per = v.realizations as u64;
    let first = |j: usize| if v.common_noise { 0 } else { j as u64 * per };
    let jobs: Vec<(usize, u64)> =
        (0..cfgs.len()).flat_map(|j| (0..per).map(move |r| (j, first(j) + r))).collect();
    let variances: Vec<[f64; 6]> = jobs
        .par_iter()
        .map(|&(j, r)| -> Result<[f64; 6]> {
            stop.check()?;
            let (cfg, n) = &cfgs[j];
            let g = cfg.generate(*n, r)?;
            let mut out = [0.0; 6];
            for (c, o) in out.iter_mut().enumerate() {
                *o = turb_analysis::variance(&g.component(c), 0)?;
            }
            Ok(out)
        })
        .collect::<Result<_>>()?;
    let predictions: Vec<[f64; 6]> =
        cfgs.par_iter().map(|(cfg, n)| Ok(cfg.predicted_variance(*n)?)).collect::<Result<_>>()?;
    for (mi, m) in v.methods.iter().enumerate() {
        let mut realized = vec![vec![0.0; v.dt_s.len()]; 6];
        let mut predicted = vec![vec![0.0; v.dt_s.len()]; 6];
        for i in 0..v.dt_s.len() {
            let j = mi * v.dt_s.len() + i;
            for r in 0..v.realizations {
                let var = &variances[j * v.realizations + r];
                for c in 0..6 {
                    realized[c][i] += var[c] / var_a[c] / v.realizations as f64;
                }
            }
            for c in 0..6 {
                predicted[c][i] = predictions[j][c] / var_a[c];
            }
        }
        let mut ms = BTreeMap::new();
        for (c, name) in GUST_CHANNELS.iter().enumerate() {
            names.push(format!("{m}_{name}_realized"));
            cols.push(realized[c].clone());
            names.push(format!("{m}_{name}_predicted"));
            cols.push(predicted[c].clone());
            let ratios = VarianceRatios {
                realized_ratio: realized[c].clone(),
                predicted_ratio: predicted[c].clone(),
            };
            ms.insert(name.to_string(), ratios);
        }
        sum.insert(m.name().to_string(), ms);
    }
    let figure = variance_figure(v, &names, &cols);
    Ok(StudyResult {
        table: Table::new(names, cols),
        figure,
        summary: StudyRecord::VarianceVsDt(VarianceRecord {
            analytic_variance: var_a,
            dt_s: v.dt_s.clone(),
            methods: sum,
        }),
    })
}

/// Realized and predicted variance ratios of `u w p r` against the step, one colour a method.
fn variance_figure(v: &VarianceStudy, names: &[String], cols: &[Vec<f64>]) -> LineFigure {
    let panels = [0usize, 2, 3, 5]
        .iter()
        .map(|&c| {
            let mut lines = Vec::new();
            for (mi, m) in v.methods.iter().enumerate() {
                let col = |suffix: &str| {
                    let key = format!("{m}_{}_{suffix}", GUST_CHANNELS[c]);
                    cols[names.iter().position(|n| *n == key).expect("written")].clone()
                };
                lines.push(Line {
                    label: format!("{m} realized"),
                    x: v.dt_s.clone(),
                    y: col("realized"),
                    style: LineStyle::Points,
                    colour: mi,
                });
                lines.push(Line {
                    label: String::new(),
                    x: v.dt_s.clone(),
                    y: col("predicted"),
                    style: LineStyle::Dashed,
                    colour: mi,
                });
            }
            Panel {
                title: format!(
                    "{}: realized / analytic variance (sinusoids, fft predicted for realization 0)",
                    GUST_CHANNELS[c]
                ),
                x_label: "step size dt, s".into(),
                y_label: "variance ratio".into(),
                log_x: true,
                log_y: false,
                lines,
                ..Default::default()
            }
        })
        .collect();
    LineFigure {
        title: format!(
            "Realized variance against step ({} x {} s); dashed: each method's prediction",
            v.realizations, v.duration_s
        ),
        panels,
        columns: 2,
    }
}

/// Each method's PSD of one component against the analytic spectrum, with slope fits.
fn method_psd(m: &MethodPsdStudy, s: &Scenario) -> Result<StudyResult> {
    let t = source(s, &m.source);
    let dt = s.scenario.dt_s;
    let n = (m.duration_s / dt).round() as usize;
    let comp = m.component;
    let wp = welch_params(&s.analysis.welch, 1.0 / dt).check(n)?;
    let mut names = vec!["frequency_hz".to_string()];
    let mut cols: Vec<Vec<f64>> = Vec::new();
    let mut lines = Vec::new();
    let mut sum = BTreeMap::new();
    let (lo, hi) = (m.slope_band_hz[0], m.slope_band_hz[1]);
    let noise = s.noise_of(&m.source);
    for (i, me) in m.methods.iter().enumerate() {
        // Method i: realization i of the source, or 0 for all with common_noise.
        let realization = if m.common_noise { 0 } else { i as u64 };
        let g = theoretical_series(t, *me, (dt, n), noise, realization)?;
        let p = wp.psd(g.channel(comp.name())?)?;
        if cols.is_empty() {
            cols.push(p.frequency_hz.clone());
        }
        let fit = turb_analysis::spectral_slope(&p.frequency_hz, &p.values, lo, hi)?;
        let record =
            SlopeRecord { slope: fit.slope, r_squared: fit.r_squared, n_points: fit.n_points };
        sum.insert(me.name().to_string(), record);
        names.push(me.name().to_string());
        cols.push(p.values.clone());
        lines.push(Line {
            label: format!("{me} (slope {:.2})", fit.slope),
            x: p.frequency_hz[1..].to_vec(),
            y: p.values[1..].to_vec(),
            style: LineStyle::Solid,
            colour: i,
        });
    }
    let f = cols[0].clone();
    let analytic = analytic_psd_hz(t, comp, &f)?;
    let afit = turb_analysis::spectral_slope(&f, &analytic, lo, hi)?;
    names.push("analytic".into());
    cols.push(analytic.clone());
    let table = Table::new(names, cols);
    lines.push(Line {
        label: format!("analytic {} (slope {:.2})", t.model, afit.slope),
        x: f[1..].to_vec(),
        y: analytic[1..].to_vec(),
        style: LineStyle::Dashed,
        colour: 6,
    });
    let figure = method_psd_figure(m, dt, &f, &analytic, lines);
    let summary = StudyRecord::MethodPsd(MethodPsdRecord {
        component: m.component.name().into(),
        band_hz: m.slope_band_hz,
        methods: sum,
        analytic_slope: afit.slope,
    });
    Ok(StudyResult { table, figure, summary })
}

/// The method PSDs with the analytic spectrum, and reference slopes -5/3 and -2 anchored on
/// the analytic spectrum at the fit band's low edge.
fn method_psd_figure(
    m: &MethodPsdStudy,
    dt: f64,
    f: &[f64],
    analytic: &[f64],
    mut lines: Vec<Line>,
) -> LineFigure {
    let (lo, hi) = (m.slope_band_hz[0], m.slope_band_hz[1]);
    let ci = m.component.index();
    let j = f.iter().position(|x| *x >= lo).unwrap_or(1).max(1);
    for (slope, label, colour) in
        [(-5.0 / 3.0, "slope -5/3 (von Karman)", 5), (-2.0, "slope -2 (Dryden)", 7)]
    {
        let xs: Vec<f64> = vec![f[j], hi];
        let ys: Vec<f64> = xs.iter().map(|x| analytic[j] * 3.0 * (x / f[j]).powf(slope)).collect();
        lines.push(Line { label: label.into(), x: xs, y: ys, style: LineStyle::Dashed, colour });
    }
    LineFigure {
        title: format!(
            "{}-component PSD by realization method ({} s at dt {} s) against the analytic spectrum",
            m.component, m.duration_s, dt
        ),
        panels: vec![Panel {
            title: format!("{} PSD; slopes fitted over {lo}-{hi} Hz", m.component),
            x_label: "frequency, Hz".into(),
            y_label: if ci < 3 { "(ft/s)²/Hz".into() } else { "(rad/s)²/Hz".into() },
            log_x: true,
            log_y: true,
            lines,
            // The analytic spectrum's range, a decade below: Tustin's zero at Nyquist and
            // ZOH's roll-off would otherwise take the axis.
            y_min: analytic[1..]
                .iter()
                .copied()
                .fold(f64::INFINITY, f64::min)
                .is_finite()
                .then(|| analytic[1..].iter().copied().fold(f64::INFINITY, f64::min) / 10.0),
            ..Panel::default()
        }],
        columns: 1,
    }
}

/// CETI extraction delta = B+ Bt x_g from a physics vehicle's response to gusts, and its
/// first-order fit.
fn ceti_fit(
    c: &CetiFitStudy,
    s: &Scenario,
    vehicles: &BTreeMap<String, LinearVehicle>,
) -> Result<StudyResult> {
    let t = source(s, &c.source);
    let v = &vehicles[&c.vehicle];
    v.input_index(&c.channel).map_err(|_| {
        StudyError::Invalid(format!(
            "ceti-fit: vehicle '{}' has no input '{}'",
            c.vehicle, c.channel
        ))
    })?;
    let dt = s.scenario.dt_s;
    let n = (s.scenario.duration_s / dt).round() as usize + 1;
    let g = theoretical_series(t, t.method, (dt, n), s.noise_of(&c.source), 0)?;
    let d = turb_ade::ceti_equivalent(v, &g).map_err(usage)?;
    let p = welch_params(&s.analysis.welch, 1.0 / dt).check(n)?.psd(d.channel(&c.channel)?)?;
    let fit = turb_ceti::fit_first_order(&p, c.band_hz[0], c.band_hz[1]).map_err(usage)?;
    let model: Vec<f64> = p
        .frequency_hz
        .iter()
        .map(|f| {
            let w = 2.0 * PI * f;
            2.0 * fit.gain * fit.gain / (w * w + fit.break_rad_s * fit.break_rad_s)
        })
        .collect();
    let shipped = FirstOrderCeti::iris_plus_derived();
    let table = Table::new(
        vec!["frequency_hz".into(), "extracted".into(), "fit".into()],
        vec![p.frequency_hz.clone(), p.values.clone(), model.clone()],
    );
    let title = format!(
        "CETI extraction on {} ({}), first-order fit over {}-{} Hz",
        v.name(),
        c.channel,
        c.band_hz[0],
        c.band_hz[1]
    );
    let figure = ceti_fit_figure(title, d.unit(&c.channel)?, &p, &fit, &model);
    let summary = StudyRecord::CetiFit(CetiFitRecord {
        fit,
        shipped_gain: shipped.gain,
        shipped_break_rad_s: shipped.break_rad_s,
    });
    Ok(StudyResult { table, figure, summary })
}

/// The extracted CETI spectrum `p` (unit `unit`) with its first-order fit `model`.
fn ceti_fit_figure(
    title: String,
    unit: &str,
    p: &Spectrum,
    fit: &turb_ceti::FirstOrderFit,
    model: &[f64],
) -> LineFigure {
    LineFigure {
        title,
        panels: vec![Panel {
            title: format!(
                "K = {:.3}, a = {:.2} rad/s, fit error {:.2} dB RMS",
                fit.gain, fit.break_rad_s, fit.rms_error_db
            ),
            x_label: "frequency, Hz".into(),
            y_label: format!("({unit})²/Hz"),
            log_x: true,
            log_y: true,
            lines: vec![
                Line {
                    label: "extracted CETI (Welch)".into(),
                    x: p.frequency_hz[1..].to_vec(),
                    y: p.values[1..].to_vec(),
                    style: LineStyle::Solid,
                    colour: 0,
                },
                Line {
                    label: "fit 2K²/(ω²+a²)".into(),
                    x: p.frequency_hz[1..].to_vec(),
                    y: model[1..].to_vec(),
                    style: LineStyle::Dashed,
                    colour: 1,
                },
            ],
            ..Default::default()
        }],
        columns: 1,
    }
}

/// `|q / W_noise|` of the CETI and the CETI-ADE path against frequency `w` (rad/s).
/// The CETI and CETI-ADE curves of one case: magnitude (log) or phase (deg, linear).
fn ceti_ade_panel(title: String, w: &[f64], ceti: Vec<f64>, ade: Vec<f64>, phase: bool) -> Panel {
    let line = |label: &str, y: Vec<f64>, style, colour| Line {
        label: label.into(),
        x: w.to_vec(),
        y,
        style,
        colour,
    };
    let y_label =
        if phase { "phase of q / W_noise, deg" } else { "|q / W_noise|, rad/s per unit noise" };
    Panel {
        title,
        x_label: "ω, rad/s".into(),
        y_label: y_label.into(),
        log_x: true,
        log_y: !phase,
        lines: vec![
            line("CETI", ceti, LineStyle::Solid, 0),
            line("CETI-ADE", ade, LineStyle::Dashed, 1),
        ],
        ..Default::default()
    }
}

/// Phase in degrees, unwrapped along the frequency grid (steps above 180 deg removed).
fn unwrapped_phase_deg(h: &[turb_lti_sim::c64]) -> Vec<f64> {
    let mut out: Vec<f64> = Vec::with_capacity(h.len());
    for z in h {
        let mut p = z.arg().to_degrees();
        if let Some(prev) = out.last() {
            p -= 360.0 * ((p - prev) / 360.0).round();
        }
        out.push(p);
    }
    out
}

/// The two frequency responses of one Iris case (`mq`: `None` the hover M_q, or a value),
/// with its record.
fn iris_case(
    hover: &LinearVehicle,
    mq: Option<f64>,
    w: &[f64],
    gw: &[turb_lti_sim::c64],
) -> Result<(IrisCaseRecord, Vec<turb_lti_sim::c64>, Vec<turb_lti_sim::c64>)> {
    let long = turb_vehicles::presets::iris_longitudinal(hover, mq, 20.0, 0.02).map_err(usage)?;
    let d = |row: &str, column: &str| long.derivative(row, column);
    let lag = -d("delta_lag", "delta_lag")?;
    let (xu, mu, mq_val) = (d("u", "u")?, d("q", "u")?, d("q", "q")?);
    let bt = Matrix::from_fn(3, 2, |i, j| match (i, j) {
        (0, 0) => -xu,
        (1, 0) => -mu,
        (1, 1) => -mq_val,
        _ => 0.0,
    });
    let control = [d("u", "delta_lag")?, d("q", "delta_lag")?, d("theta", "delta_lag")?];
    let b = Matrix::from_fn(3, 1, |i, _| control[i]);
    let map = turb_ade::AdeMapping::new(&bt, &b, None).map_err(usage)?;
    let (mu, mqg) = (map.mapping[(0, 0)], map.mapping[(1, 0)]);
    let hc = long.system().freq_response(w)?;
    let hg = long.gust_system().map_err(usage)?.freq_response(w)?;
    let (mut ceti, mut ade, mut max_rel) = (Vec::new(), Vec::new(), 0.0f64);
    for i in 0..w.len() {
        let s = turb_lti_sim::c64::new(0.0, w[i]);
        let lagw = turb_lti_sim::c64::new(lag, 0.0) / (s + lag);
        let hce = gw[i] * hc[i][(1, 0)];
        let had = gw[i] * lagw * (hg[i][(1, 0)] * mu + hg[i][(1, 4)] * mqg);
        max_rel = max_rel.max((had - hce).norm() / hce.norm());
        ceti.push(hce);
        ade.push(had);
    }
    let record = IrisCaseRecord {
        m_q_per_s: mq_val,
        u_t_per_delta: mu,
        q_t_per_delta: mqg,
        max_rel_diff: max_rel,
        residual: map.residual,
    };
    Ok((record, ceti, ade))
}

/// `W_noise -> q` of the Iris CETI path `G(s) H_q,lon(s)` and of the ADE path
/// `G(s) lag/(s+lag) [m_u H_q,ug(s) + m_q H_q,qg(s)]`, for the model with the hover M_q
/// (exactly equal: the q_t column of Bt is parallel to B) and with M_q = 0 (u_t only: not
/// equal), in magnitude and phase.
fn iris_frequency(
    f: &IrisFrequencyStudy,
    vehicles: &BTreeMap<String, LinearVehicle>,
) -> Result<StudyResult> {
    let hover = &vehicles[&f.hover_vehicle];
    let n = 200;
    let (w0, w1) = (f.omega_rad_s[0].ln(), f.omega_rad_s[1].ln());
    let w: Vec<f64> = (0..n).map(|i| (w0 + (w1 - w0) * i as f64 / (n - 1) as f64).exp()).collect();
    let g = FirstOrderCeti::iris_plus_derived().transfer_function().map_err(usage)?;
    let gw = g.freq_response(&w);
    let mut cols = vec![w.clone()];
    let mut names = vec!["omega_rad_s".to_string()];
    let (mut magnitude, mut phase) = (Vec::new(), Vec::new());
    let mut sum = BTreeMap::new();
    for (case, mq) in [("mq_hover", None), ("mq_zero", Some(0.0))] {
        let (record, ceti, ade) = iris_case(hover, mq, &w, &gw)?;
        let (mq_val, max_rel) = (record.m_q_per_s, record.max_rel_diff);
        sum.insert(case.to_string(), record);
        let mags = [&ceti, &ade].map(|h| h.iter().map(|z| z.norm()).collect::<Vec<f64>>());
        let phases = [&ceti, &ade].map(|h| unwrapped_phase_deg(h));
        for (what, v) in [("ceti_mag", &mags[0]), ("ade_mag", &mags[1])] {
            names.push(format!("{case}_{what}"));
            cols.push(v.clone());
        }
        for (what, v) in [("ceti_phase_deg", &phases[0]), ("ade_phase_deg", &phases[1])] {
            names.push(format!("{case}_{what}"));
            cols.push(v.clone());
        }
        let title = if mq.is_none() {
            format!("M_q = {mq_val:.3} 1/s (hover): q_t only, max |ΔH|/|H| = {max_rel:.1e}")
        } else {
            format!("M_q = 0 (thesis): u_t only, max |ΔH|/|H| = {max_rel:.2}")
        };
        let [cm, am] = mags;
        let [cp, ap] = phases;
        magnitude.push(ceti_ade_panel(title.clone(), &w, cm, am, false));
        phase.push(ceti_ade_panel(format!("{title}: phase"), &w, cp, ap, true));
    }
    magnitude.extend(phase);
    let figure = LineFigure {
        title: "Iris W_noise → q frequency response, CETI and CETI-ADE (open loop)".into(),
        panels: magnitude,
        columns: 2,
    };
    let summary = StudyRecord::IrisFrequencyResponse(sum);
    Ok(StudyResult { table: Table::new(names, cols), figure, summary })
}
