//! Welch PSDs of many series fed sample by sample, without storing the records:
//! [`WelchAccumulator`].
//!
//! The series advance in lockstep (one row of one sample per series at a time, as the
//! lanes of a batch simulation do). Each series keeps the last `nperseg` samples; when a
//! segment is complete it is detrended, windowed and transformed as in
//! [`ValidWelch::psd`], its `|X|^2` added to a running sum, and the buffer shifted by
//! `nperseg - noverlap`. The sums are grouped as the record version groups them (chunks of
//! [`CHUNK`] segments added from zero, then the chunk sums in order), so the result equals
//! [`ValidWelch::psd`] of the whole record bit for bit.

use super::{Average, CHUNK, SegmentFft, Spectrum, ValidWelch};
use crate::error::{AnalysisError, Result};

/// Running Welch PSDs of `series` series (mean average); see the [module docs](self).
pub struct WelchAccumulator {
    welch: ValidWelch,
    series: usize,
    /// `series x nperseg`: the current segment of each series.
    buffer: Vec<f64>,
    /// Samples in the current segment (the same for every series).
    filled: usize,
    /// Samples pushed so far.
    pushed: usize,
    /// `series x bins`: sum of the finished chunks; and of the current chunk.
    total: Vec<f64>,
    chunk: Vec<f64>,
    segments: usize,
    /// First non-finite sample: (sample index, value).
    bad: Option<(usize, f64)>,
    engine: SegmentFft,
}

impl std::fmt::Debug for WelchAccumulator {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.debug_struct("WelchAccumulator")
            .field("welch", &self.welch)
            .field("series", &self.series)
            .field("pushed", &self.pushed)
            .field("segments", &self.segments)
            .finish()
    }
}

impl ValidWelch {
    /// An accumulator for `series` series fed in lockstep. The median average needs every
    /// segment and is an error; so is `series == 0`.
    pub fn accumulator(&self, series: usize) -> Result<WelchAccumulator> {
        if self.params.average == Average::Median {
            return Err(AnalysisError::InvalidParameter(turb_names::InvalidParameter::new(
                "average",
                "mean for a running (streamed) Welch estimate",
                "median",
            )));
        }
        if series == 0 {
            return Err(AnalysisError::InvalidParameter(turb_names::InvalidParameter::new(
                "series", ">= 1", "0",
            )));
        }
        let bins = self.n_rfft();
        Ok(WelchAccumulator {
            welch: self.clone(),
            series,
            buffer: vec![0.0; series * self.nperseg],
            filled: 0,
            pushed: 0,
            total: vec![0.0; series * bins],
            chunk: vec![0.0; series * bins],
            segments: 0,
            bad: None,
            engine: SegmentFft::new(self),
        })
    }
}

impl WelchAccumulator {
    /// Memory an accumulator of `series` series of `welch` holds, bytes (buffers only).
    pub fn memory_bytes(welch: &ValidWelch, series: usize) -> u128 {
        let per_series = welch.nperseg + 2 * welch.n_rfft();
        (series as u128) * (per_series as u128) * 8
    }

    /// Number of series.
    pub fn series(&self) -> usize {
        self.series
    }
    /// Segments completed so far.
    pub fn n_segments(&self) -> usize {
        self.segments
    }

    /// Appends one sample to every series (`row[i]` to series `i`).
    ///
    /// # Panics
    /// If `row.len() != series` (a programming error in a loop).
    pub fn push(&mut self, row: &[f64]) {
        assert_eq!(row.len(), self.series, "push: one sample per series");
        let n = self.welch.nperseg;
        for (i, &v) in row.iter().enumerate() {
            if !v.is_finite() && self.bad.is_none() {
                self.bad = Some((self.pushed, v));
            }
            self.buffer[i * n + self.filled] = v;
        }
        self.filled += 1;
        self.pushed += 1;
        if self.filled == n {
            self.finish_segment();
        }
    }

    fn finish_segment(&mut self) {
        let (n, bins) = (self.welch.nperseg, self.welch.n_rfft());
        for i in 0..self.series {
            let seg = &self.buffer[i * n..(i + 1) * n];
            let xs = self.engine.transform(&self.welch, seg);
            for (a, z) in self.chunk[i * bins..(i + 1) * bins].iter_mut().zip(xs) {
                *a += z.norm_sqr();
            }
            self.buffer.copy_within(i * n + self.welch.step..(i + 1) * n, i * n);
        }
        self.filled = self.welch.noverlap;
        self.segments += 1;
        if self.segments.is_multiple_of(CHUNK) {
            self.close_chunk();
        }
    }

    fn close_chunk(&mut self) {
        for (t, c) in self.total.iter_mut().zip(self.chunk.iter_mut()) {
            *t += *c;
            *c = 0.0;
        }
    }

    /// The PSD of every series so far (as [`ValidWelch::psd`] of the pushed records).
    ///
    /// Errors: a non-finite sample (naming its sample index), or fewer samples than one
    /// segment.
    pub fn spectra(&self) -> Result<Vec<Spectrum>> {
        if let Some((index, value)) = self.bad {
            return Err(AnalysisError::NonFinite { name: "streamed record", index, value });
        }
        if self.segments == 0 {
            return Err(AnalysisError::TooShort {
                name: "streamed record",
                needed: self.welch.nperseg,
                got: self.pushed,
            });
        }
        let w = &self.welch;
        let bins = w.n_rfft();
        let f = w.scale / self.segments as f64;
        let open = !self.segments.is_multiple_of(CHUNK);
        Ok((0..self.series)
            .map(|i| {
                let vals: Vec<f64> = (0..bins)
                    .map(|k| {
                        let mut t = self.total[i * bins + k];
                        if open {
                            t += self.chunk[i * bins + k];
                        }
                        t * f * w.side_factor(k)
                    })
                    .collect();
                let values = if w.params.onesided { vals } else { w.mirror_real(&vals) };
                Spectrum { frequency_hz: w.frequencies_hz(), values, n_segments: self.segments }
            })
            .collect())
    }
}
