//! Sampling uncertainty of time averages of one correlated record: non-overlapping batch
//! means.
//!
//! A time average of a correlated stationary record has a variance larger than `var(x)/N` by
//! the factor `2 tau_int`, `tau_int = 1/2 + sum_{k>=1} rho_k` the integrated autocorrelation
//! time in samples. Batch means estimate it without modelling the correlation: cut the N
//! samples into b batches of `m = floor(N/b)` samples (the last `N - b m` samples are not
//! used), average each batch to `Y_j`, and take
//!
//! `estimate = mean(Y_j)`, `standard error = sd(Y_j) / sqrt(b)` (sd with `b - 1` in the
//! denominator),
//!
//! which is consistent when the batches are much longer than the correlation time
//! (`m >> tau_int`; the bias of the variance is of relative order `tau_int / m`), and then
//! `(estimate - true) / standard error` follows Student's t with `b - 1` degrees of freedom
//! (Law and Kelton, *Simulation Modeling and Analysis*, batch-means method; the default of 20
//! batches is the usual choice between bias and degrees of freedom). The correlation time
//! implied is `tau_int = m var(Y) / (2 var(x))` samples, reported in seconds.
//!
//! The RMS uses the delta method on the mean square: `se(rms) = se(mean(x^2)) / (2 rms)`.

use crate::error::{AnalysisError, Result, check_finite};

/// Batch-means settings.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct BatchMeans {
    /// Number of batches b (>= 2; default 20).
    pub batches: usize,
    /// Sample interval, s (for the correlation time in seconds).
    pub dt_s: f64,
}

/// Checked [`BatchMeans`] for a record length: the fast path cannot fail.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct ValidBatchMeans {
    batches: usize,
    length: usize,
    dt_s: f64,
}

/// A time average with its standard error.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Estimate {
    /// The estimate (mean over the used samples).
    pub value: f64,
    /// Its standard error (t with `batches - 1` degrees of freedom).
    pub standard_error: f64,
    /// Integrated autocorrelation time implied by the batches, s.
    pub correlation_time_s: f64,
    /// Batches used.
    pub batches: usize,
    /// Samples per batch.
    pub batch_length: usize,
}

impl BatchMeans {
    /// Twenty batches at sample interval `dt_s` (s).
    pub fn new(dt_s: f64) -> Self {
        BatchMeans { batches: 20, dt_s }
    }

    /// Validates for a record of `n` samples: at least 2 batches, at least 2 samples per
    /// batch, `dt_s` finite and > 0.
    pub fn check(&self, n: usize) -> Result<ValidBatchMeans> {
        if self.batches < 2 {
            return Err(AnalysisError::InvalidParameter(turb_names::InvalidParameter::new(
                "batches",
                ">= 2",
                self.batches.to_string(),
            )));
        }
        if !(self.dt_s.is_finite() && self.dt_s > 0.0) {
            return Err(AnalysisError::InvalidParameter(turb_names::InvalidParameter::new(
                "dt_s",
                "finite and > 0",
                self.dt_s.to_string(),
            )));
        }
        let needed = self.batches.saturating_mul(2);
        if n < needed {
            return Err(AnalysisError::TooShort { name: "x", needed, got: n });
        }
        Ok(ValidBatchMeans { batches: self.batches, length: n / self.batches, dt_s: self.dt_s })
    }
}

impl ValidBatchMeans {
    /// The mean of `f(x_i)` over the used samples, with its batch-means standard error.
    fn average(&self, x: &[f64], f: impl Fn(f64) -> f64) -> Result<Estimate> {
        if x.len() < self.batches * self.length {
            return Err(AnalysisError::TooShort {
                name: "x",
                needed: self.batches * self.length,
                got: x.len(),
            });
        }
        check_finite("x", x)?;
        let used = &x[..self.batches * self.length];
        let y: Vec<f64> = used
            .chunks_exact(self.length)
            .map(|c| c.iter().map(|&v| f(v)).sum::<f64>() / self.length as f64)
            .collect();
        let b = self.batches as f64;
        let value = y.iter().sum::<f64>() / b;
        let var_y = y.iter().map(|v| (v - value).powi(2)).sum::<f64>() / (b - 1.0);
        let n = used.len() as f64;
        let var_x = used.iter().map(|&v| (f(v) - value).powi(2)).sum::<f64>() / (n - 1.0);
        let tau = if var_x > 0.0 { self.length as f64 * var_y / (2.0 * var_x) } else { 0.0 };
        Ok(Estimate {
            value,
            standard_error: (var_y / b).sqrt(),
            correlation_time_s: tau * self.dt_s,
            batches: self.batches,
            batch_length: self.length,
        })
    }

    /// The mean of `x` and its standard error.
    pub fn mean(&self, x: &[f64]) -> Result<Estimate> {
        self.average(x, |v| v)
    }

    /// The mean square of `x` and its standard error.
    pub fn mean_square(&self, x: &[f64]) -> Result<Estimate> {
        self.average(x, |v| v * v)
    }

    /// The ratio `rms(y) / rms(x)` of two records sampled together (a test response over its
    /// reference), with its standard error by the delta method on the two mean squares, their
    /// correlation kept: with `A = mean(x^2)`, `C = mean(y^2)` over the used samples and
    /// `R = sqrt(C / A)`, the batch means of `z_i = (R / 2) (y_i^2 / C - x_i^2 / A)` give
    /// `se(R)` (and the correlation time, of `z`). Records driven by one noise have a ratio
    /// far better determined than either RMS. An identically zero `x` is an error; an
    /// identically zero `y` gives 0 with standard error 0.
    pub fn rms_ratio(&self, x: &[f64], y: &[f64]) -> Result<Estimate> {
        if x.len() != y.len() {
            return Err(AnalysisError::LengthMismatch {
                name: "x, y",
                left: x.len(),
                right: y.len(),
            });
        }
        let used = (self.batches * self.length).min(x.len());
        let (a, c) = (self.mean_square(x)?.value, self.mean_square(y)?.value);
        if a <= 0.0 {
            return Err(AnalysisError::InvalidParameter(turb_names::InvalidParameter::new(
                "x",
                "not identically zero (the reference of a ratio)",
                "0",
            )));
        }
        let r = (c / a).sqrt();
        if c == 0.0 {
            // an identically zero test record: the ratio is 0 with no sampling error
            return Ok(Estimate {
                value: 0.0,
                standard_error: 0.0,
                correlation_time_s: 0.0,
                batches: self.batches,
                batch_length: self.length,
            });
        }
        let z: Vec<f64> = x[..used]
            .iter()
            .zip(&y[..used])
            .map(|(p, q)| 0.5 * r * (q * q / c - p * p / a))
            .collect();
        let e = self.mean(&z)?;
        Ok(Estimate { value: r, ..e })
    }

    /// The RMS of `x` (mean not removed) and its standard error by the delta method,
    /// `se(mean(x^2)) / (2 rms)` (the correlation time is that of `x^2`).
    pub fn rms(&self, x: &[f64]) -> Result<Estimate> {
        let ms = self.mean_square(x)?;
        let value = ms.value.sqrt();
        let standard_error = if value > 0.0 { ms.standard_error / (2.0 * value) } else { 0.0 };
        Ok(Estimate { value, standard_error, ..ms })
    }
}
