//! The spectra of a study's series: the Welch PSD and RMS of every channel, RMS comparisons
//! of pairs, and the coherence of pairs with its mean over the thesis's band of interest.

use crate::error::{Result, StudyError};
use crate::series::{Signals, shared_channels};
use crate::summary::{BandCoherence, RmsComparison, RmsStandardErrors};
use std::collections::BTreeMap;
use std::f64::consts::PI;
use turb_analysis::{Spectrum, ValidWelch};
use turb_output::Table;

/// The Welch PSD of every channel of `ser`, in channel order.
pub fn psds(ser: &Signals, wp: &ValidWelch) -> Result<Vec<Spectrum>> {
    Ok(ser.iter().map(|(_, _, c)| wp.psd(c)).collect::<std::result::Result<_, _>>()?)
}

/// The PSDs as a table: `frequency_hz`, then one column per channel.
pub fn psd_table(names: &[String], spectra: &[Spectrum]) -> Table {
    let mut header = vec!["frequency_hz".to_string()];
    header.extend(names.iter().cloned());
    let mut cols = vec![spectra[0].frequency_hz.clone()];
    cols.extend(spectra.iter().map(|p| p.values.clone()));
    Table::new(header, cols)
}

/// The RMS of every channel of `ser`.
pub fn rms(ser: &Signals) -> Result<BTreeMap<String, f64>> {
    let mut r = BTreeMap::new();
    for (name, _, c) in ser.iter() {
        r.insert(name.to_string(), turb_analysis::rms(c)?);
    }
    Ok(r)
}

/// The batch-means standard error of the RMS of every channel of `ser` (20 batches,
/// [`turb_analysis::ValidBatchMeans::rms`]); empty for a record of fewer than 40 samples.
pub fn rms_standard_errors(ser: &Signals) -> Result<BTreeMap<String, f64>> {
    let mut r = BTreeMap::new();
    let Ok(bm) = turb_analysis::BatchMeans::new(ser.dt_s()).check(ser.len()) else {
        return Ok(r);
    };
    for (name, _, c) in ser.iter() {
        r.insert(name.to_string(), bm.rms(c)?.standard_error);
    }
    Ok(r)
}

/// The mean of every channel of `ser`.
pub fn means(ser: &Signals) -> Result<BTreeMap<String, f64>> {
    let mut r = BTreeMap::new();
    for (name, _, c) in ser.iter() {
        r.insert(name.to_string(), turb_analysis::mean(c)?);
    }
    Ok(r)
}

/// The RMS of each channel two series share, with batch-means standard errors
/// ([`RmsStandardErrors`]).
pub fn compare(reference: &Signals, test: &Signals) -> Result<BTreeMap<String, RmsComparison>> {
    let mut c = BTreeMap::new();
    let dt = reference.dt_s();
    let bm = turb_analysis::BatchMeans::new(dt).check(reference.len().min(test.len())).ok();
    for name in shared_channels(reference, test) {
        let (x, y) = (reference.channel(&name)?, test.channel(&name)?);
        let ra = turb_analysis::rms(x)?;
        let rb = turb_analysis::rms(y)?;
        let diff = rb - ra;
        let standard_errors = match &bm {
            Some(bm) => Some(standard_errors(bm, x, y, dt)?),
            None => None,
        };
        c.insert(
            name,
            RmsComparison {
                reference_rms: ra,
                test_rms: rb,
                abs_diff: diff.abs(),
                rel_diff: diff / ra,
                standard_errors,
            },
        );
    }
    Ok(c)
}

/// The batch-means standard errors of the RMS of `x` (reference) and `y` (test) and of
/// their relative difference.
fn standard_errors(
    bm: &turb_analysis::ValidBatchMeans,
    x: &[f64],
    y: &[f64],
    dt: f64,
) -> Result<RmsStandardErrors> {
    let (ea, eb) = (bm.rms(x)?, bm.rms(y)?);
    let ratio = bm.rms_ratio(x, y)?;
    Ok(RmsStandardErrors {
        reference_rms: ea.standard_error,
        test_rms: eb.standard_error,
        rel_diff: ratio.standard_error,
        reference_correlation_time_s: ea.correlation_time_s,
        rel_diff_correlation_time_s: ratio.correlation_time_s,
        batch_length_s: ea.batch_length as f64 * dt,
    })
}

/// The coherence of each channel a (reference, test) pair shares.
#[derive(Debug, Clone, PartialEq)]
pub struct PairCoherence {
    /// The reference series.
    pub reference: String,
    /// The test series.
    pub test: String,
    /// The shared channels.
    pub names: Vec<String>,
    /// Magnitude-squared coherence of each shared channel.
    pub spectra: Vec<Spectrum>,
    /// Its mean over 0.1-10 rad/s, by channel.
    pub band: BTreeMap<String, BandCoherence>,
}

impl PairCoherence {
    /// `<test>_vs_<reference>`: the pair's key in `summary.json` and its file name.
    pub fn key(&self) -> String {
        format!("{}_vs_{}", self.test, self.reference)
    }

    /// The coherences as a table: `frequency_hz`, then one column per shared channel.
    pub fn table(&self) -> Table {
        psd_table(&self.names, &self.spectra)
    }
}

/// The values of a spectrum at its bins in `[lo, hi]` Hz.
pub fn in_band(s: &Spectrum, [lo, hi]: [f64; 2]) -> Vec<f64> {
    s.frequency_hz
        .iter()
        .zip(&s.values)
        .filter(|(f, _)| **f >= lo && **f <= hi)
        .map(|(_, v)| *v)
        .collect()
}

/// The coherence of every channel `a` (reference) and `b` (test) share, with its mean over
/// the thesis's band of interest, 0.1-10 rad/s.
pub fn coherence(
    reference: &str,
    test: &str,
    a: &Signals,
    b: &Signals,
    wp: &ValidWelch,
) -> Result<PairCoherence> {
    let names = shared_channels(a, b);
    if names.is_empty() {
        return Err(StudyError::Invalid(format!("'{reference}' and '{test}' share no channel")));
    }
    let (lo, hi) = (0.1 / (2.0 * PI), 10.0 / (2.0 * PI));
    let mut spectra = Vec::new();
    let mut band = BTreeMap::new();
    for name in &names {
        let coh = wp.coherence(a.channel(name)?, b.channel(name)?)?;
        let in_band = in_band(&coh, [lo, hi]);
        if in_band.is_empty() {
            return Err(StudyError::Invalid(format!(
                "no frequency bin of the Welch PSD lies in 0.1-10 rad/s (bin width {:.3} Hz): the record or nperseg is too short",
                coh.frequency_hz.get(1).copied().unwrap_or(f64::NAN)
            )));
        }
        band.insert(
            name.clone(),
            BandCoherence { mean_0p1_10_rad_s: turb_analysis::mean(&in_band)? },
        );
        spectra.push(coh);
    }
    Ok(PairCoherence { reference: reference.into(), test: test.into(), names, spectra, band })
}
