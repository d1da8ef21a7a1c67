//! Time-domain statistics and band-limited RMS from a PSD.

use crate::error::{AnalysisError, Result, check_finite};

fn nonempty(name: &'static str, x: &[f64]) -> Result<()> {
    if x.is_empty() {
        return Err(AnalysisError::TooShort { name, needed: 1, got: 0 });
    }
    check_finite(name, x)
}

/// Arithmetic mean.
pub fn mean(x: &[f64]) -> Result<f64> {
    nonempty("x", x)?;
    Ok(x.iter().sum::<f64>() / x.len() as f64)
}

/// Root mean square `sqrt(mean(x^2))` (the mean is not removed).
pub fn rms(x: &[f64]) -> Result<f64> {
    nonempty("x", x)?;
    Ok((x.iter().map(|v| v * v).sum::<f64>() / x.len() as f64).sqrt())
}

/// Variance with `ddof` delta degrees of freedom (`numpy.var(x, ddof=ddof)`): 0 for the
/// population variance, 1 for the unbiased sample variance. Two-pass for accuracy.
pub fn variance(x: &[f64], ddof: usize) -> Result<f64> {
    nonempty("x", x)?;
    if x.len() <= ddof {
        return Err(AnalysisError::TooShort { name: "x", needed: ddof + 1, got: x.len() });
    }
    let m = x.iter().sum::<f64>() / x.len() as f64;
    Ok(x.iter().map(|v| (v - m) * (v - m)).sum::<f64>() / (x.len() - ddof) as f64)
}

/// Standard deviation `sqrt(variance(x, ddof))` (`numpy.std(x, ddof=ddof)`).
pub fn std(x: &[f64], ddof: usize) -> Result<f64> {
    variance(x, ddof).map(f64::sqrt)
}

/// Integral of a one-sided PSD over `[f_lo, f_hi]` by the trapezoidal rule, with linear
/// interpolation at band edges between bins; units: PSD units x frequency units (for a
/// density in units^2/Hz against Hz, the variance in units^2 in that band).
pub fn band_power(frequency: &[f64], psd: &[f64], f_lo: f64, f_hi: f64) -> Result<f64> {
    if frequency.len() != psd.len() {
        return Err(AnalysisError::LengthMismatch {
            name: "frequency and psd",
            left: frequency.len(),
            right: psd.len(),
        });
    }
    if frequency.len() < 2 {
        return Err(AnalysisError::TooShort { name: "psd", needed: 2, got: frequency.len() });
    }
    check_finite("frequency", frequency)?;
    check_finite("psd", psd)?;
    if !(f_lo.is_finite() && f_hi.is_finite() && f_lo < f_hi) {
        return Err(AnalysisError::InvalidParameter(turb_names::InvalidParameter::new(
            "band",
            "finite with f_lo < f_hi",
            format!("[{f_lo}, {f_hi}]"),
        )));
    }
    if frequency.windows(2).any(|w| w[1] <= w[0]) {
        return Err(AnalysisError::InvalidParameter(turb_names::InvalidParameter::new(
            "frequency",
            "strictly increasing",
            "a non-increasing step",
        )));
    }
    let interp = |f: f64| -> f64 {
        let i = frequency.partition_point(|&x| x <= f).clamp(1, frequency.len() - 1);
        let (f0, f1) = (frequency[i - 1], frequency[i]);
        psd[i - 1] + (psd[i] - psd[i - 1]) * (f - f0) / (f1 - f0)
    };
    let lo = f_lo.max(frequency[0]);
    let hi = f_hi.min(frequency[frequency.len() - 1]);
    if lo >= hi {
        return Ok(0.0);
    }
    let mut pts: Vec<(f64, f64)> = vec![(lo, interp(lo))];
    pts.extend(
        frequency.iter().zip(psd).filter(|(f, _)| **f > lo && **f < hi).map(|(f, p)| (*f, *p)),
    );
    pts.push((hi, interp(hi)));
    Ok(pts.windows(2).map(|w| 0.5 * (w[0].1 + w[1].1) * (w[1].0 - w[0].0)).sum())
}

/// Band-limited RMS: `sqrt(band_power(...))`.
pub fn band_rms(frequency: &[f64], psd: &[f64], f_lo: f64, f_hi: f64) -> Result<f64> {
    band_power(frequency, psd, f_lo, f_hi).map(f64::sqrt)
}

/// The trigamma function `psi'(x) = sum_{k>=0} 1 / (x + k)^2` for `x > 0` (NaN otherwise):
/// the recurrence `psi'(x) = psi'(x + 1) + 1 / x^2` up to `x >= 10`, then the asymptotic
/// series `1/x + 1/(2x^2) + 1/(6x^3) - 1/(30x^5) + 1/(42x^7) - 1/(30x^9)` (the next term,
/// `5/(66x^11)`, is below 1e-12 there; Abramowitz and Stegun 6.4.12). `psi'(nu / 2)` is the variance of `ln chi2(nu)`.
pub fn trigamma(x: f64) -> f64 {
    if !(x > 0.0 && x.is_finite()) {
        return f64::NAN;
    }
    let (mut x, mut acc) = (x, 0.0);
    while x < 10.0 {
        acc += 1.0 / (x * x);
        x += 1.0;
    }
    let r = 1.0 / (x * x);
    acc + 1.0 / x + r / 2.0 + r / x * (1.0 / 6.0 - r * (1.0 / 30.0 - r * (1.0 / 42.0 - r / 30.0)))
}
