//! Running an ensemble: batches of lanes in parallel, statistics reduced on the fly, then
//! combined across realizations in realization order.

use crate::config::{ValidEnsemble, block_steps};
use crate::error::{EnsembleError, Result};
use rayon::prelude::*;
use turb_analysis::WelchAccumulator;
use turb_lti_sim::BatchStepper;

/// A value across realizations and its standard error.
#[derive(Debug, Clone, Copy, PartialEq)]
#[cfg_attr(feature = "serde", derive(serde::Serialize, serde::Deserialize))]
pub struct AcrossRealizations {
    /// The ensemble estimate.
    pub value: f64,
    /// Its standard error from the spread over independent realizations.
    pub standard_error: f64,
}

/// The statistics of one output channel.
#[derive(Debug, Clone, PartialEq)]
#[cfg_attr(feature = "serde", derive(serde::Serialize, serde::Deserialize))]
pub struct ChannelStatistics {
    /// Channel name.
    pub name: String,
    /// Its unit (`ft/s`, `rad/s`, ... as the system names it).
    pub unit: String,
    /// Mean: the average of the realizations' time means; standard error `sd / sqrt(R)`.
    pub mean: AcrossRealizations,
    /// RMS: `sqrt` of the average of the realizations' mean squares; standard error by the
    /// delta method, `se(mean square) / (2 rms)`.
    pub rms: AcrossRealizations,
    /// Each realization's time mean (realization order).
    pub realization_means: Vec<f64>,
    /// Each realization's mean square (realization order), unit squared.
    pub realization_mean_squares: Vec<f64>,
    /// The Welch PSD averaged over realizations (unit^2/Hz), when asked for.
    pub psd: Option<PsdStatistics>,
}

/// A Welch PSD averaged over realizations.
#[derive(Debug, Clone, PartialEq)]
#[cfg_attr(feature = "serde", derive(serde::Serialize, serde::Deserialize))]
pub struct PsdStatistics {
    /// Frequencies, Hz.
    pub frequency_hz: Vec<f64>,
    /// Mean over realizations of each realization's Welch PSD, unit^2/Hz.
    pub mean: Vec<f64>,
    /// Standard error of that mean, `sd / sqrt(R)` per bin.
    pub standard_error: Vec<f64>,
    /// Segments per realization.
    pub n_segments: usize,
}

/// The ensemble's statistics.
#[derive(Debug, Clone, PartialEq)]
#[cfg_attr(feature = "serde", derive(serde::Serialize, serde::Deserialize))]
pub struct EnsembleStatistics {
    /// Number of realizations.
    pub realizations: usize,
    /// Steps per realization that entered the statistics (after the discarded warm-up).
    pub steps_used: usize,
    /// Sample time, s.
    pub dt_s: f64,
    /// One entry per output channel.
    pub channels: Vec<ChannelStatistics>,
}

/// Per-lane results of one batch: `channels x lanes` sums and the PSDs.
struct BatchResult {
    lanes: usize,
    mean: Vec<f64>,
    mean_square: Vec<f64>,
    /// `[channel][lane]` PSD values.
    psd: Vec<Vec<Vec<f64>>>,
}

/// Runs the ensemble: [`ValidEnsemble::run`].
pub fn ensemble_statistics(ensemble: &ValidEnsemble) -> Result<EnsembleStatistics> {
    ensemble.run()
}

impl ValidEnsemble {
    /// Runs every realization and reduces them. Batches of lanes run in parallel (rayon);
    /// each lane's numbers equal the scalar generator's (and the scalar stepper's) and
    /// the reduction goes in realization order, so the result is identical for any lane
    /// and thread count.
    pub fn run(&self) -> Result<EnsembleStatistics> {
        self.run_until(&|| false)
    }

    /// [`ValidEnsemble::run`], asking `stop` between gust blocks (a few hundred steps of a
    /// batch, well under a millisecond each): when it says `true` the run ends with
    /// [`EnsembleError::Interrupted`] (Ctrl-C from Python, a signal on the command line).
    pub fn run_until(&self, stop: &(dyn Fn() -> bool + Sync)) -> Result<EnsembleStatistics> {
        let (r, first) = (self.cfg.realizations, self.cfg.first_realization);
        let batches: Vec<(u64, usize)> =
            (0..r).step_by(self.lanes).map(|s| (first + s as u64, self.lanes.min(r - s))).collect();
        let work = || batches.par_iter().map(|&(f, l)| self.run_batch(f, l, stop)).collect();
        let results: Result<Vec<BatchResult>> = match self.cfg.threads {
            Some(n) => rayon::ThreadPoolBuilder::new()
                .num_threads(n)
                .build()
                .map_err(|e| crate::error::invalid("threads", "a pool rayon can build", e))?
                .install(work),
            None => work(),
        };
        Ok(self.combine(&results?))
    }

    /// One batch of `lanes` realizations from `first`.
    fn run_batch(
        &self,
        first: u64,
        lanes: usize,
        stop: &(dyn Fn() -> bool + Sync),
    ) -> Result<BatchResult> {
        let mut gusts = self.cfg.gusts.batch(first, lanes)?;
        let mut stepper =
            self.cfg.system.as_ref().map(|s| BatchStepper::new(s, lanes)).transpose()?;
        let p = self.channels.len();
        let mut welch: Vec<WelchAccumulator> = match &self.welch {
            Some(w) => {
                (0..p).map(|_| w.accumulator(lanes)).collect::<std::result::Result<_, _>>()?
            }
            None => Vec::new(),
        };
        let block_steps = block_steps(lanes);
        let mut block = vec![0.0; block_steps * 6 * lanes];
        let mut y = vec![0.0; p * lanes];
        let (mut sum, mut sum_sq) = (vec![0.0; p * lanes], vec![0.0; p * lanes]);
        let (n_steps, discard) = (self.cfg.n_steps, self.cfg.discard_steps);
        for start in (0..n_steps).step_by(block_steps) {
            if stop() {
                return Err(EnsembleError::Interrupted);
            }
            let steps = block_steps.min(n_steps - start);
            gusts.fill_batch(&mut block[..steps * 6 * lanes])?;
            for (s, u) in block[..steps * 6 * lanes].chunks_exact(6 * lanes).enumerate() {
                let out: &[f64] = match &mut stepper {
                    Some(st) => {
                        st.step(u, &mut y);
                        &y
                    }
                    None => u,
                };
                if start + s < discard {
                    continue;
                }
                for ((a, b), &v) in sum.iter_mut().zip(sum_sq.iter_mut()).zip(out) {
                    *a += v;
                    *b += v * v;
                }
                for (w, row) in welch.iter_mut().zip(out.chunks_exact(lanes)) {
                    w.push(row);
                }
            }
            if !sum_sq.iter().all(|v| v.is_finite()) {
                return Err(self.non_finite(&sum_sq, first, lanes, start + steps));
            }
        }
        let n = self.used as f64;
        let psd = welch
            .iter()
            .map(|w| Ok(w.spectra()?.into_iter().map(|s| s.values).collect()))
            .collect::<Result<Vec<Vec<Vec<f64>>>>>()?;
        Ok(BatchResult {
            lanes,
            mean: sum.iter().map(|v| v / n).collect(),
            mean_square: sum_sq.iter().map(|v| v / n).collect(),
            psd,
        })
    }

    fn non_finite(&self, sum_sq: &[f64], first: u64, lanes: usize, step: usize) -> EnsembleError {
        let i = sum_sq.iter().position(|v| !v.is_finite()).unwrap_or(0);
        EnsembleError::NonFinite {
            channel: self.channels[i / lanes].0.clone(),
            realization: first + (i % lanes) as u64,
            step,
        }
    }

    /// Combines the batches' per-lane values in realization order.
    fn combine(&self, results: &[BatchResult]) -> EnsembleStatistics {
        let channels = self
            .channels
            .iter()
            .enumerate()
            .map(|(c, (name, unit))| {
                let lane_values = |f: &dyn Fn(&BatchResult) -> &[f64]| -> Vec<f64> {
                    results
                        .iter()
                        .flat_map(|b| f(b)[c * b.lanes..(c + 1) * b.lanes].to_vec())
                        .collect()
                };
                let means = lane_values(&|b| &b.mean);
                let squares = lane_values(&|b| &b.mean_square);
                let ms = mean_and_error(&squares);
                let rms = ms.value.sqrt();
                let rms_se = if rms > 0.0 { ms.standard_error / (2.0 * rms) } else { 0.0 };
                ChannelStatistics {
                    name: name.clone(),
                    unit: unit.clone(),
                    mean: mean_and_error(&means),
                    rms: AcrossRealizations { value: rms, standard_error: rms_se },
                    realization_means: means,
                    realization_mean_squares: squares,
                    psd: self.psd_statistics(results, c),
                }
            })
            .collect();
        EnsembleStatistics {
            realizations: self.cfg.realizations,
            steps_used: self.used,
            dt_s: self.cfg.gusts.config().dt,
            channels,
        }
    }

    fn psd_statistics(&self, results: &[BatchResult], c: usize) -> Option<PsdStatistics> {
        let w = self.welch.as_ref()?;
        let per: Vec<&Vec<f64>> = results.iter().flat_map(|b| b.psd[c].iter()).collect();
        let bins = per[0].len();
        let (mut mean, mut se) = (Vec::with_capacity(bins), Vec::with_capacity(bins));
        for k in 0..bins {
            let column: Vec<f64> = per.iter().map(|v| v[k]).collect();
            let e = mean_and_error(&column);
            mean.push(e.value);
            se.push(e.standard_error);
        }
        let n_segments = (self.used - w.noverlap()) / (w.nperseg() - w.noverlap());
        Some(PsdStatistics {
            frequency_hz: w.frequencies_hz(),
            mean,
            standard_error: se,
            n_segments,
        })
    }
}

/// Mean and `sd / sqrt(n)` (sd with `n - 1`), in order (Welford's recurrence).
pub(crate) fn mean_and_error(values: &[f64]) -> AcrossRealizations {
    let (mut mean, mut m2) = (0.0, 0.0);
    for (i, &v) in values.iter().enumerate() {
        let d = v - mean;
        mean += d / (i + 1) as f64;
        m2 += d * (v - mean);
    }
    let n = values.len() as f64;
    AcrossRealizations { value: mean, standard_error: (m2 / (n - 1.0) / n).sqrt() }
}
