//! The figures a scenario asks for, built from a run's typed results: time histories, PSDs
//! (with the analytic spectrum of a theoretical source), both side by side, RMS bars,
//! coherence, and the singular values of ADE gust matrices.

use crate::convert::analytic_psd_hz;
use crate::error::{Result, StudyError};
use crate::schema::{Figure as FigureSpec, FigureKind, Scenario, Source};
use crate::series::Signals;
use crate::spectra::PairCoherence;
use std::collections::BTreeMap;
use turb_analysis::Spectrum;
use turb_plot::{BarFigure, Figure, Line, LineFigure, LineStyle, Panel};
use turb_spectra::Component;

/// What the figures of a run are drawn from.
#[derive(Debug, Clone, Copy)]
pub struct FigureData<'a> {
    /// The scenario (for the analytic spectra of theoretical sources).
    pub scenario: &'a Scenario,
    /// Every series by name.
    pub series: &'a BTreeMap<String, Signals>,
    /// The conditions series of wind sources (`NAME_conditions`), for time histories.
    pub conditions: &'a BTreeMap<String, Signals>,
    /// The Welch PSD of every channel of every series.
    pub psds: &'a BTreeMap<String, Vec<Spectrum>>,
    /// The RMS of every channel of every series.
    pub rms: &'a BTreeMap<String, BTreeMap<String, f64>>,
    /// The coherence pairs.
    pub coherences: &'a [PairCoherence],
    /// The singular values of the gust matrix of each ADE source.
    pub singular_values: &'a BTreeMap<String, Vec<f64>>,
}

impl<'a> FigureData<'a> {
    /// The series or conditions series `name` (validated to exist).
    fn get(&self, name: &str) -> &'a Signals {
        self.series.get(name).or_else(|| self.conditions.get(name)).expect("validated name")
    }
}

/// The highest frequency a PSD or coherence panel shows, as a fraction of the sample rate:
/// above it the first-order-hold interpolation of the inputs notches the response towards
/// the Nyquist frequency, which carries no information about the turbulence.
pub const PSD_MAX_FRACTION_OF_FS: f64 = 0.4;

/// The thesis's analysis band, 0.1-10 rad/s, in Hz: shaded on PSD and coherence panels.
pub const ANALYSIS_BAND_HZ: [f64; 2] =
    [0.1 / (2.0 * std::f64::consts::PI), 10.0 / (2.0 * std::f64::consts::PI)];

/// Builds figure `k` from `f`. Time, PSD and coherence figures leave out the channels that
/// are identically zero in every series (such as the Hybrid model's p, q, r) and say so in
/// the title.
pub fn build(k: &str, f: &FigureSpec, d: &FigureData) -> Result<Figure> {
    let first = d.get(&f.series[0]);
    let channels: Vec<String> = f.channels.clone().unwrap_or_else(|| first.names().to_vec());
    if f.kind != FigureKind::SingularValues {
        check_channels(k, f, &channels, d)?;
    }
    let (channels, title) = if f.kind.is_bar() {
        (channels, f.title.clone())
    } else {
        drop_zero_channels(f, channels, d)
    };
    let grid = |panels: Vec<Panel>| {
        let columns = if panels.len() > 3 { 2 } else { 1 };
        Figure::Line(LineFigure { title: title.clone(), panels, columns })
    };
    Ok(match f.kind {
        FigureKind::Time => grid(channels.iter().map(|c| time_panel(f, c, d)).collect()),
        FigureKind::Psd => {
            grid(channels.iter().map(|c| psd_panel(f, c, d)).collect::<Result<_>>()?)
        }
        FigureKind::TimePsd => {
            let mut panels = Vec::new();
            for c in &channels {
                panels.push(time_panel(f, c, d));
                panels.push(psd_panel(f, c, d)?);
            }
            Figure::Line(LineFigure { title: title.clone(), panels, columns: 2 })
        }
        FigureKind::Rms => Figure::Bar(rms_figure(k, f, &channels, first, d.rms)?),
        FigureKind::Coherence => grid(channels.iter().map(|c| coherence_panel(f, c, d)).collect()),
        FigureKind::SingularValues => Figure::Bar(singular_value_figure(k, f, d.singular_values)?),
    })
}

fn check_channels(k: &str, f: &FigureSpec, channels: &[String], d: &FigureData) -> Result<()> {
    for ch in channels {
        for name in &f.series {
            if d.get(name).channel(ch).is_err() {
                return Err(StudyError::Invalid(format!(
                    "figures.{k}: series '{name}' has no channel '{ch}'"
                )));
            }
        }
    }
    Ok(())
}

/// `channels` without those identically zero in every series of `f`, and the title with a
/// note of what was left out.
fn drop_zero_channels(
    f: &FigureSpec,
    channels: Vec<String>,
    d: &FigureData,
) -> (Vec<String>, String) {
    let zero = |ch: &String| {
        f.series.iter().all(|s| d.get(s).channel(ch).is_ok_and(|x| x.iter().all(|v| *v == 0.0)))
    };
    let (dropped, kept): (Vec<String>, Vec<String>) = channels.into_iter().partition(zero);
    if dropped.is_empty() || kept.is_empty() {
        let mut all = kept;
        all.extend(dropped);
        return (all, f.title.clone());
    }
    (kept, format!("{} ({} identically zero, not drawn)", f.title, dropped.join(", ")))
}

/// Series after the first are dashed, so a curve drawn over another one still shows.
fn style_of(i: usize) -> LineStyle {
    if i == 0 { LineStyle::Solid } else { LineStyle::Dashed }
}

/// The frequency range of a spectral panel: the first nonzero bin to
/// [`PSD_MAX_FRACTION_OF_FS`] of the sample rate.
fn spectral_range(lines: &[Line], fs_hz: f64) -> Option<[f64; 2]> {
    let lo = lines.iter().filter_map(|l| l.x.first().copied()).fold(f64::INFINITY, f64::min);
    lo.is_finite().then_some([lo, PSD_MAX_FRACTION_OF_FS * fs_hz])
}

/// The shaded analysis band of spectral panels.
fn analysis_band() -> Option<([f64; 2], String)> {
    Some((ANALYSIS_BAND_HZ, "0.1-10 rad/s (analysis band)".into()))
}

fn label_of(f: &FigureSpec, i: usize) -> String {
    f.labels.as_ref().map_or_else(|| f.series[i].clone(), |l| l[i].clone())
}

fn y_label(name: &str, unit: &str) -> String {
    if unit.is_empty() { name.to_string() } else { format!("{name}, {unit}") }
}

fn psd_unit(unit: &str) -> String {
    if unit.is_empty() { "1/Hz".into() } else { format!("({unit})²/Hz") }
}

/// Channel `ch` of every series up to `t_max_s` (default 60 s).
fn time_panel(f: &FigureSpec, ch: &str, d: &FigureData) -> Panel {
    let t_max = f.t_max_s.unwrap_or(60.0);
    let first = d.get(&f.series[0]);
    let lines = f
        .series
        .iter()
        .enumerate()
        .map(|(i, name)| {
            let ser = d.get(name);
            let time = ser.time_s();
            let m = time.iter().take_while(|t| **t <= t_max + 1e-9).count();
            Line {
                label: label_of(f, i),
                x: time[..m].to_vec(),
                y: ser.channel(ch).expect("checked")[..m].to_vec(),
                style: style_of(i),
                colour: i,
            }
        })
        .collect();
    let record = first.time_s().last().copied().unwrap_or(0.0);
    let window = if record > t_max + 1e-9 {
        format!("first {t_max:.0} s of {record:.0} s")
    } else {
        format!("{record:.0} s")
    };
    Panel {
        title: format!("{ch}: time history, {window}"),
        x_label: "time, s".into(),
        y_label: y_label(ch, first.unit(ch).unwrap_or("")),
        log_x: false,
        log_y: false,
        lines,
        ..Default::default()
    }
}

/// The Welch PSD of channel `ch` of every series (the zero-frequency bin left out of the
/// log axis), with the analytic spectrum of `f.analytic` dashed.
fn psd_panel(f: &FigureSpec, ch: &str, d: &FigureData) -> Result<Panel> {
    let first = &d.series[&f.series[0]];
    let mut lines: Vec<Line> = f
        .series
        .iter()
        .enumerate()
        .map(|(i, name)| {
            let j = d.series[name].index(ch).expect("checked");
            let p = &d.psds[name][j];
            Line {
                label: label_of(f, i),
                x: p.frequency_hz[1..].to_vec(),
                y: p.values[1..].to_vec(),
                style: style_of(i),
                colour: i,
            }
        })
        .collect();
    if let (Some(a), Some(c)) = (&f.analytic, ch.parse::<Component>().ok())
        && let Source::Theoretical(t) = &d.scenario.sources[a]
    {
        let fx = lines[0].x.clone();
        lines.push(Line {
            label: format!("analytic {}", t.model),
            y: analytic_psd_hz(t, c, &fx)?,
            x: fx,
            style: LineStyle::Dashed,
            colour: 6,
        });
    }
    Ok(Panel {
        title: format!("{ch}: PSD (Welch)"),
        x_label: "frequency, Hz".into(),
        y_label: psd_unit(first.unit(ch).unwrap_or("")),
        log_x: true,
        log_y: true,
        x_range: spectral_range(&lines, 1.0 / first.dt_s()),
        shade_x: analysis_band(),
        lines,
        ..Default::default()
    })
}

/// RMS bars: one unit, or the channels of each unit (`u v w: ft/s; p q r: rad/s`) on a log
/// axis.
fn rms_figure(
    k: &str,
    f: &FigureSpec,
    channels: &[String],
    first: &Signals,
    rms: &BTreeMap<String, BTreeMap<String, f64>>,
) -> Result<BarFigure> {
    let mut by_unit: Vec<(String, Vec<String>)> = Vec::new();
    for c in channels {
        let u = first.unit(c).unwrap_or("").to_string();
        match by_unit.iter_mut().find(|(x, _)| *x == u) {
            Some((_, cs)) => cs.push(c.clone()),
            None => by_unit.push((u, vec![c.clone()])),
        }
    }
    let mixed = by_unit.len() > 1;
    let y_label = if mixed {
        let parts: Vec<String> =
            by_unit.iter().map(|(u, cs)| format!("{}: {u}", cs.join(" "))).collect();
        format!("RMS ({})", parts.join("; "))
    } else {
        format!("RMS, {}", by_unit[0].0)
    };
    let mut series = Vec::new();
    for (i, name) in f.series.iter().enumerate() {
        let values = channels
            .iter()
            .map(|c| {
                rms.get(name).and_then(|r| r.get(c)).copied().ok_or_else(|| {
                    StudyError::Invalid(format!("figures.{k}: no RMS of '{name}' channel '{c}'"))
                })
            })
            .collect::<Result<Vec<f64>>>()?;
        series.push((label_of(f, i), values));
    }
    Ok(BarFigure {
        title: f.title.clone(),
        y_label,
        categories: channels.to_vec(),
        series,
        log_y: mixed,
    })
}

/// The coherence of channel `ch` of each series with its reference (the last pair that
/// tests the series), on one y range, [0, 1], in every panel.
fn coherence_panel(f: &FigureSpec, ch: &str, d: &FigureData) -> Panel {
    let coherences = d.coherences;
    let lines = f
        .series
        .iter()
        .enumerate()
        .filter_map(|(i, name)| {
            let pair = coherences.iter().rev().find(|p| &p.test == name)?;
            let j = pair.names.iter().position(|n| n == ch)?;
            Some(Line {
                label: label_of(f, i),
                x: pair.spectra[j].frequency_hz[1..].to_vec(),
                y: pair.spectra[j].values[1..].to_vec(),
                style: style_of(i),
                colour: i,
            })
        })
        .collect::<Vec<_>>();
    let fs = 1.0 / d.get(&f.series[0]).dt_s();
    Panel {
        title: format!("{ch}: magnitude-squared coherence"),
        x_label: "frequency, Hz".into(),
        y_label: "coherence".into(),
        log_x: true,
        log_y: false,
        x_range: spectral_range(&lines, fs),
        y_range: Some([0.0, 1.02]),
        shade_x: analysis_band(),
        lines,
        ..Default::default()
    }
}

/// The singular values of each ADE source's gust matrix, largest first, on a log axis.
fn singular_value_figure(
    k: &str,
    f: &FigureSpec,
    singular_values: &BTreeMap<String, Vec<f64>>,
) -> Result<BarFigure> {
    let sv: Vec<Vec<f64>> = f
        .series
        .iter()
        .map(|name| {
            singular_values.get(name).cloned().ok_or_else(|| {
                StudyError::Invalid(format!("figures.{k}: '{name}' is not an ade source"))
            })
        })
        .collect::<Result<_>>()?;
    let m = sv.iter().map(Vec::len).max().unwrap_or(0);
    Ok(BarFigure {
        title: f.title.clone(),
        y_label: "singular value of Bt (1/s, mixed units)".into(),
        categories: (1..=m).map(|i| format!("σ{i}")).collect(),
        series: sv.into_iter().enumerate().map(|(i, v)| (label_of(f, i), v)).collect(),
        log_y: true,
    })
}
