//! Welch's averaged periodogram: PSD, cross spectral density, coherence and the H1
//! transfer-function estimate, with the definitions and defaults of `scipy.signal.welch`,
//! `csd` and `coherence` (SciPy 1.x).
//!
//! For each segment `s` of `nperseg` samples (start `s * (nperseg - noverlap)`, as many
//! whole segments as fit: `(N - noverlap) / (nperseg - noverlap)`):
//! detrend, multiply by the window `w`, zero-pad to `nfft`, real FFT: `X_s(f_k)`. Then
//! `P_xy(f_k) = scale * avg_s conj(X_s(f_k)) Y_s(f_k)` with
//! `scale = 1 / (fs sum w^2)` for `Scaling::Density` (units^2 / Hz) or `1 / (sum w)^2` for
//! `Scaling::Spectrum` (units^2). One-sided output (the default for real data) doubles
//! every bin except DC and, for even `nfft`, Nyquist; `f_k = k fs / nfft`. The average is
//! the mean, or the median divided by SciPy's bias `1 + sum_{i=1}^{(n-1)/2} (1/(2i+1) - 1/(2i))`
//! (real and imaginary parts separately for a CSD).
//!
//! Defaults (equal to `scipy.signal.welch(x)`): `fs = 1`, periodic Hann window,
//! `nperseg = 256` (cut to `N` when the record is shorter, as SciPy does), `noverlap =
//! nperseg / 2`, `nfft = nperseg`, constant detrend, density scaling, one-sided, mean.
//!
//! Coherence is `|P_xy|^2 / (P_xx P_yy)` (`scipy.signal.coherence`, MATLAB `mscohere`); the
//! H1 estimate is `P_xy / P_xx` with SciPy's `P_xy = conj(X) Y`, i.e. MATLAB's
//! `tfestimate(x, y)` (which writes it `P_yx / P_xx`).
//!
//! The FFTs are realfft's; the per-segment work is one pass over the data for the detrend,
//! window and copy, and no allocation after the plan. Mean averages run on all cores with a
//! fixed chunking of the segments, so results do not depend on the thread count.

mod complex;
mod stream;
mod variance;

pub use stream::WelchAccumulator;

use crate::error::{AnalysisError, Result, check_finite, check_positive};
use crate::window::Window;
use num_complex::Complex;
use realfft::{RealFftPlanner, RealToComplex};
use std::sync::Arc;
use turb_signals::Signals;

/// Detrending applied to each segment before windowing.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
#[cfg_attr(feature = "serde", derive(serde::Serialize, serde::Deserialize))]
#[cfg_attr(feature = "serde", serde(rename_all = "lowercase"))]
pub enum Detrend {
    /// Subtract the segment mean (SciPy default).
    #[default]
    Constant,
    /// Subtract the least-squares straight line.
    Linear,
    /// Leave the segment as it is.
    None,
}

/// Normalization of the estimate.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
#[cfg_attr(feature = "serde", derive(serde::Serialize, serde::Deserialize))]
#[cfg_attr(feature = "serde", serde(rename_all = "lowercase"))]
pub enum Scaling {
    /// Power spectral density, units^2 / Hz (SciPy default).
    #[default]
    Density,
    /// Power spectrum, units^2 (each bin the power of a sinusoid at that frequency).
    Spectrum,
}

/// How segment periodograms are combined.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
#[cfg_attr(feature = "serde", derive(serde::Serialize, serde::Deserialize))]
#[cfg_attr(feature = "serde", serde(rename_all = "lowercase"))]
pub enum Average {
    /// Arithmetic mean (SciPy default).
    #[default]
    Mean,
    /// Median, bias-corrected as SciPy does; robust to transients.
    Median,
}

turb_names::names!(Detrend, "detrend", { Constant => "constant", Linear => "linear", None => "none" });
turb_names::names!(Scaling, "scaling", { Density => "density", Spectrum => "spectrum" });
turb_names::names!(Average, "average", { Mean => "mean", Median => "median" });

/// Welch parameters, as a builder (defaults equal `scipy.signal.welch`'s). Validate them
/// against a record length with [`WelchParams::check`].
#[derive(Debug, Clone, PartialEq)]
#[cfg_attr(feature = "serde", derive(serde::Serialize, serde::Deserialize))]
#[cfg_attr(feature = "serde", serde(deny_unknown_fields, default))]
pub struct WelchParams {
    /// Sampling frequency in Hz (default 1).
    pub fs_hz: f64,
    /// Window (default Hann, periodic).
    pub window: Window,
    /// Segment length (default 256; cut to the record length when longer).
    pub nperseg: usize,
    /// Overlap in samples (default `nperseg / 2`).
    pub noverlap: Option<usize>,
    /// FFT length, >= nperseg (default `nperseg`).
    pub nfft: Option<usize>,
    /// Detrend per segment (default constant).
    pub detrend: Detrend,
    /// Density or spectrum (default density).
    pub scaling: Scaling,
    /// Mean or median (default mean).
    pub average: Average,
    /// One-sided output (default true); false gives all `nfft` bins in `fftfreq` order.
    pub onesided: bool,
}

impl Default for WelchParams {
    fn default() -> Self {
        Self {
            fs_hz: 1.0,
            window: Window::Hann,
            nperseg: 256,
            noverlap: None,
            nfft: None,
            detrend: Detrend::Constant,
            scaling: Scaling::Density,
            average: Average::Mean,
            onesided: true,
        }
    }
}

impl WelchParams {
    /// SciPy's defaults at sampling frequency `fs_hz`.
    pub fn new(fs_hz: f64) -> Self {
        Self { fs_hz, ..Self::default() }
    }
    /// Sets the window.
    pub fn window(mut self, w: Window) -> Self {
        self.window = w;
        self
    }
    /// Sets the segment length.
    pub fn nperseg(mut self, n: usize) -> Self {
        self.nperseg = n;
        self
    }
    /// Sets the overlap in samples.
    pub fn noverlap(mut self, n: usize) -> Self {
        self.noverlap = Some(n);
        self
    }
    /// Sets the FFT length.
    pub fn nfft(mut self, n: usize) -> Self {
        self.nfft = Some(n);
        self
    }
    /// Sets the detrend.
    pub fn detrend(mut self, d: Detrend) -> Self {
        self.detrend = d;
        self
    }
    /// Sets the scaling.
    pub fn scaling(mut self, s: Scaling) -> Self {
        self.scaling = s;
        self
    }
    /// Sets the averaging.
    pub fn average(mut self, a: Average) -> Self {
        self.average = a;
        self
    }
    /// One-sided (true) or two-sided output.
    pub fn onesided(mut self, o: bool) -> Self {
        self.onesided = o;
        self
    }

    /// The sizes these parameters resolve to for a record of `n_samples`: every check of
    /// [`WelchParams::check`] but the FFT plan, with nothing allocated, so that the memory
    /// an estimate will hold ([`WelchSizes::memory_bytes`]) can be judged first.
    pub fn sizes(&self, n_samples: usize) -> Result<WelchSizes> {
        check_positive("fs_hz", self.fs_hz)?;
        if n_samples == 0 {
            return Err(AnalysisError::TooShort { name: "x", needed: 1, got: 0 });
        }
        if self.nperseg == 0 {
            return Err(AnalysisError::InvalidParameter(turb_names::InvalidParameter::new(
                "nperseg", ">= 1", "0",
            )));
        }
        let nperseg = self.nperseg.min(n_samples);
        let noverlap = self.noverlap.unwrap_or(nperseg / 2);
        if noverlap >= nperseg {
            return Err(AnalysisError::InvalidParameter(turb_names::InvalidParameter::new(
                "noverlap",
                format!("< nperseg ({nperseg})"),
                noverlap.to_string(),
            )));
        }
        let nfft = self.nfft.unwrap_or(nperseg);
        if nfft < nperseg {
            return Err(AnalysisError::InvalidParameter(turb_names::InvalidParameter::new(
                "nfft",
                format!(">= nperseg ({nperseg})"),
                nfft.to_string(),
            )));
        }
        if nfft > MAX_NFFT {
            return Err(AnalysisError::InvalidParameter(turb_names::InvalidParameter::new(
                "nfft",
                format!("<= {MAX_NFFT} (2^30: each FFT buffer is 8 bytes a point)"),
                nfft.to_string(),
            )));
        }
        let step = nperseg - noverlap;
        let n_segments = (n_samples - noverlap) / step;
        Ok(WelchSizes { nperseg, noverlap, nfft, n_segments, average: self.average })
    }

    /// Validates against a record of `n_samples` and resolves the defaults (the window and
    /// the FFT plan are made here: judge [`WelchParams::sizes`]' memory estimate first where
    /// `nfft` comes from a user).
    pub fn check(&self, n_samples: usize) -> Result<ValidWelch> {
        let WelchSizes { nperseg, noverlap, nfft, n_segments, .. } = self.sizes(n_samples)?;
        let win = self.window.samples(nperseg);
        let scale = match self.scaling {
            Scaling::Density => 1.0 / (self.fs_hz * win.iter().map(|w| w * w).sum::<f64>()),
            Scaling::Spectrum => 1.0 / win.iter().sum::<f64>().powi(2),
        };
        Ok(ValidWelch {
            params: self.clone(),
            nperseg,
            noverlap,
            nfft,
            step: nperseg - noverlap,
            n_segments,
            win,
            scale,
            fft: RealFftPlanner::<f64>::new().plan_fft_forward(nfft),
            threads: std::thread::available_parallelism().map_or(1, |n| n.get()),
        })
    }
}

/// The sizes of a Welch estimate, resolved by [`WelchParams::sizes`].
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct WelchSizes {
    /// Segment length, samples.
    pub nperseg: usize,
    /// Overlap, samples.
    pub noverlap: usize,
    /// FFT length, samples.
    pub nfft: usize,
    /// Segments averaged.
    pub n_segments: usize,
    /// How they are averaged.
    pub average: Average,
}

impl WelchSizes {
    /// An upper estimate of the bytes a PSD, CSD or coherence holds at its peak with
    /// `threads` threads, the input record not counted: the window (`8 nperseg`); the FFT
    /// plan and, per thread, two segment pipelines (input, output and scratch), where the
    /// transform works at length `m = nfft` when `nfft`'s prime factors are all at most 31
    /// and at `m = 4 nfft` otherwise (rustfft's Bluestein and Rader plans run an inner
    /// transform of about twice the next power of two); the per-chunk partial sums and, for
    /// a median, every segment's periodogram; the output spectra (three of a coherence).
    /// Measured against the peak resident size of `turb coherence` (2 threads, nfft 2^20
    /// and the prime 1048583): 1.8 and 1.4 times it.
    pub fn memory_bytes(&self, threads: usize) -> f64 {
        let nfft = self.nfft as f64;
        let bins = (self.nfft / 2 + 1) as f64;
        let m = if largest_prime_factor(self.nfft) <= 31 { nfft } else { 4.0 * nfft };
        let pipeline = 8.0 * nfft + 16.0 * bins + 32.0 * m;
        let threads = threads.max(1) as f64;
        let held = match self.average {
            Average::Mean => self.n_segments.div_ceil(CHUNK),
            Average::Median => self.n_segments,
        } as f64;
        8.0 * self.nperseg as f64
            + 32.0 * m
            + threads * 2.0 * pipeline
            + 16.0 * bins * held
            + 4.0 * 16.0 * nfft
    }
}

/// The largest prime factor of `n` (1 for 0 and 1), by trial division.
fn largest_prime_factor(mut n: usize) -> usize {
    let mut largest = 1;
    let mut p = 2;
    while p * p <= n {
        while n.is_multiple_of(p) {
            largest = p;
            n /= p;
        }
        p += 1;
    }
    largest.max(if n > 1 { n } else { 1 })
}

/// The largest FFT length [`WelchParams::check`] accepts: 2^30 points, 8 GiB per real
/// buffer. A larger zero padding resolves nothing a user can see and only risks the memory.
pub const MAX_NFFT: usize = 1 << 30;

/// Parameters checked against a record length, with the window and FFT plan ready.
/// Reuse it for many records of the same length.
#[derive(Clone)]
pub struct ValidWelch {
    params: WelchParams,
    nperseg: usize,
    noverlap: usize,
    nfft: usize,
    step: usize,
    n_segments: usize,
    win: Vec<f64>,
    scale: f64,
    fft: Arc<dyn RealToComplex<f64>>,
    threads: usize,
}

impl std::fmt::Debug for ValidWelch {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.debug_struct("ValidWelch")
            .field("params", &self.params)
            .field("nperseg", &self.nperseg)
            .field("noverlap", &self.noverlap)
            .field("nfft", &self.nfft)
            .field("n_segments", &self.n_segments)
            .finish()
    }
}

/// A real spectrum: PSD, or coherence, against frequency.
#[derive(Debug, Clone, PartialEq)]
pub struct Spectrum {
    /// Frequencies in Hz (one-sided: `k fs / nfft`; two-sided: `fftfreq` order).
    pub frequency_hz: Vec<f64>,
    /// Values: units^2/Hz (density), units^2 (spectrum) or dimensionless (coherence).
    pub values: Vec<f64>,
    /// Number of segments averaged.
    pub n_segments: usize,
}

/// A complex spectrum: CSD or transfer-function estimate.
#[derive(Debug, Clone, PartialEq)]
pub struct ComplexSpectrum {
    /// Frequencies in Hz.
    pub frequency_hz: Vec<f64>,
    /// Complex values.
    pub values: Vec<Complex<f64>>,
    /// Number of segments averaged.
    pub n_segments: usize,
}

impl ValidWelch {
    /// Resolved segment length.
    pub fn nperseg(&self) -> usize {
        self.nperseg
    }
    /// Resolved overlap.
    pub fn noverlap(&self) -> usize {
        self.noverlap
    }
    /// Resolved FFT length.
    pub fn nfft(&self) -> usize {
        self.nfft
    }
    /// Number of segments a record of the checked length gives.
    pub fn n_segments(&self) -> usize {
        self.n_segments
    }
    /// Uses at most `n` threads (default: all cores; 0 is taken as 1). The result does not
    /// depend on this number, only the speed does.
    pub fn with_threads(mut self, n: usize) -> Self {
        self.threads = n.max(1);
        self
    }

    /// The parameters these were resolved from.
    pub fn params(&self) -> &WelchParams {
        &self.params
    }

    fn n_rfft(&self) -> usize {
        self.nfft / 2 + 1
    }

    /// Output frequencies in Hz.
    pub fn frequencies_hz(&self) -> Vec<f64> {
        let (n, fs) = (self.nfft, self.params.fs_hz);
        if self.params.onesided {
            (0..self.n_rfft()).map(|k| k as f64 * fs / n as f64).collect()
        } else {
            (0..n)
                .map(|k| {
                    let kk = if k < n.div_ceil(2) { k as f64 } else { k as f64 - n as f64 };
                    kk * fs / n as f64
                })
                .collect()
        }
    }

    fn check_len(&self, name: &'static str, x: &[f64]) -> Result<()> {
        self.check_count(name, x.len())?;
        check_finite(name, x)
    }

    /// A record of `len` samples gives the checked number of segments (any length that
    /// does is accepted).
    fn check_count(&self, name: &'static str, len: usize) -> Result<()> {
        let expected = self.n_segments * self.step + self.noverlap;
        if len < expected || (len - self.noverlap) / self.step != self.n_segments {
            return Err(AnalysisError::LengthMismatch { name, left: len, right: expected });
        }
        Ok(())
    }

    /// Per-bin one-sided factor (2 except DC and an even-nfft Nyquist bin), or 1.
    fn side_factor(&self, k: usize) -> f64 {
        if !self.params.onesided || k == 0 || (self.nfft.is_multiple_of(2) && k == self.nfft / 2) {
            1.0
        } else {
            2.0
        }
    }

    /// Welch PSD of channel `name` of `signals` (its unit squared per Hz with density
    /// scaling).
    pub fn psd_of(&self, signals: &Signals, name: &str) -> Result<Spectrum> {
        self.psd(signals.channel(name)?)
    }

    /// Magnitude-squared coherence of channel `name` of `x` and of `y`.
    pub fn coherence_of(&self, x: &Signals, y: &Signals, name: &str) -> Result<Spectrum> {
        self.coherence(x.channel(name)?, y.channel(name)?)
    }

    /// Welch PSD of `x` (whose length must give the checked number of segments).
    pub fn psd(&self, x: &[f64]) -> Result<Spectrum> {
        self.check_len("x", x)?;
        let nb = self.n_rfft();
        let vals: Vec<f64> = match self.params.average {
            Average::Mean => {
                let acc = self.sum_over_segments(0.0, |[eng, _], s, acc| {
                    let xs = eng.transform(self, &x[s * self.step..s * self.step + self.nperseg]);
                    for (a, z) in acc.iter_mut().zip(xs) {
                        *a += z.norm_sqr();
                    }
                });
                let f = self.scale / self.n_segments as f64;
                acc.iter().enumerate().map(|(k, a)| a * f * self.side_factor(k)).collect()
            }
            Average::Median => {
                let mut eng = SegmentFft::new(self);
                let mut all = vec![0.0; nb * self.n_segments];
                for s in 0..self.n_segments {
                    let xs = eng.transform(self, &x[s * self.step..s * self.step + self.nperseg]);
                    for (k, z) in xs.iter().enumerate() {
                        all[k * self.n_segments + s] = z.norm_sqr();
                    }
                }
                let bias = median_bias(self.n_segments);
                (0..nb)
                    .map(|k| {
                        let col = &mut all[k * self.n_segments..(k + 1) * self.n_segments];
                        median(col) * self.scale * self.side_factor(k) / bias
                    })
                    .collect()
            }
        };
        let values = if self.params.onesided { vals } else { self.mirror_real(&vals) };
        Ok(Spectrum { frequency_hz: self.frequencies_hz(), values, n_segments: self.n_segments })
    }

    /// Cross spectral density `P_xy = avg conj(X) Y` (SciPy's `csd(x, y)`).
    pub fn csd(&self, x: &[f64], y: &[f64]) -> Result<ComplexSpectrum> {
        if x.len() != y.len() {
            return Err(AnalysisError::LengthMismatch {
                name: "x and y",
                left: x.len(),
                right: y.len(),
            });
        }
        self.check_len("x", x)?;
        self.check_len("y", y)?;
        let nb = self.n_rfft();
        let ns = self.n_segments;
        let use_median = self.params.average == Average::Median;
        let mut all = vec![Complex::new(0.0, 0.0); if use_median { nb * ns } else { 0 }];
        let mut acc = Vec::new();
        if use_median {
            let (mut ex, mut ey) = (SegmentFft::new(self), SegmentFft::new(self));
            for s in 0..ns {
                let range = s * self.step..s * self.step + self.nperseg;
                let xs = ex.transform(self, &x[range.clone()]);
                let ys = ey.transform(self, &y[range]);
                for (k, (a, b)) in xs.iter().zip(ys).enumerate() {
                    all[k * ns + s] = a.conj() * b;
                }
            }
        } else {
            acc = self.sum_over_segments(Complex::new(0.0, 0.0), |[ex, ey], s, acc| {
                let range = s * self.step..s * self.step + self.nperseg;
                let xs = ex.transform(self, &x[range.clone()]);
                let ys = ey.transform(self, &y[range]);
                for ((a, b), p) in xs.iter().zip(ys).zip(acc.iter_mut()) {
                    *p += a.conj() * b;
                }
            });
        }
        let vals: Vec<Complex<f64>> = if all.is_empty() {
            let f = self.scale / ns as f64;
            acc.iter().enumerate().map(|(k, a)| a * (f * self.side_factor(k))).collect()
        } else {
            let bias = median_bias(ns);
            let mut re = vec![0.0; ns];
            let mut im = vec![0.0; ns];
            (0..nb)
                .map(|k| {
                    for s in 0..ns {
                        re[s] = all[k * ns + s].re;
                        im[s] = all[k * ns + s].im;
                    }
                    Complex::new(median(&mut re), median(&mut im))
                        * (self.scale * self.side_factor(k) / bias)
                })
                .collect()
        };
        let values = if self.params.onesided {
            vals
        } else {
            let n = self.nfft;
            (0..n).map(|k| if k < nb { vals[k] } else { vals[n - k].conj() }).collect()
        };
        Ok(ComplexSpectrum { frequency_hz: self.frequencies_hz(), values, n_segments: ns })
    }

    /// Sums a per-segment contribution over all segments, in parallel and deterministically:
    /// segments are cut into fixed chunks of [`CHUNK`] (independent of the thread count),
    /// each chunk is summed in order, and the chunk sums are added in chunk order. The
    /// result is therefore identical for any number of threads.
    fn sum_over_segments<T, F>(&self, zero: T, f: F) -> Vec<T>
    where
        T: Copy + Send + Sync + std::ops::AddAssign,
        F: Fn(&mut [SegmentFft; 2], usize, &mut [T]) + Sync,
    {
        let nb = self.n_rfft();
        let n_chunks = self.n_segments.div_ceil(CHUNK);
        let threads = self.threads.min(n_chunks).max(1);
        let mut partial = vec![zero; n_chunks * nb];
        let work = |first_chunk: usize, out: &mut [T]| {
            let mut eng = [SegmentFft::new(self), SegmentFft::new(self)];
            for (c, acc) in out.chunks_exact_mut(nb).enumerate() {
                let chunk = first_chunk + c;
                for s in chunk * CHUNK..((chunk + 1) * CHUNK).min(self.n_segments) {
                    f(&mut eng, s, acc);
                }
            }
        };
        if threads == 1 {
            work(0, &mut partial);
        } else {
            let per_thread = n_chunks.div_ceil(threads);
            std::thread::scope(|scope| {
                for (t, out) in partial.chunks_mut(per_thread * nb).enumerate() {
                    let work = &work;
                    scope.spawn(move || work(t * per_thread, out));
                }
            });
        }
        let mut total = vec![zero; nb];
        for chunk in partial.chunks_exact(nb) {
            for (t, &p) in total.iter_mut().zip(chunk) {
                *t += p;
            }
        }
        total
    }

    fn mirror_real(&self, v: &[f64]) -> Vec<f64> {
        let n = self.nfft;
        (0..n).map(|k| if k < v.len() { v[k] } else { v[n - k] }).collect()
    }

    /// Magnitude-squared coherence `|P_xy|^2 / (P_xx P_yy)`, in [0, 1]; bins where either
    /// auto-spectrum is zero give 0.
    pub fn coherence(&self, x: &[f64], y: &[f64]) -> Result<Spectrum> {
        let pxy = self.csd(x, y)?;
        let (pxx, pyy) = (self.psd(x)?, self.psd(y)?);
        Ok(coherence_of_spectra(pxy, &pxx.values, &pyy.values))
    }

    /// H1 transfer-function estimate `P_xy / P_xx` from input `x` to output `y`
    /// (MATLAB `tfestimate`); bins with `P_xx = 0` give 0.
    pub fn transfer_h1(&self, x: &[f64], y: &[f64]) -> Result<ComplexSpectrum> {
        let pxy = self.csd(x, y)?;
        let pxx = self.psd(x)?;
        let values = pxy
            .values
            .iter()
            .zip(&pxx.values)
            .map(|(c, a)| if *a > 0.0 { c / a } else { Complex::new(0.0, 0.0) })
            .collect();
        Ok(ComplexSpectrum { frequency_hz: pxy.frequency_hz, values, n_segments: pxy.n_segments })
    }
}

/// `|P_xy|^2 / (P_xx P_yy)` bin by bin (0 where an auto-spectrum is 0), on `pxy`'s grid.
pub(crate) fn coherence_of_spectra(pxy: ComplexSpectrum, pxx: &[f64], pyy: &[f64]) -> Spectrum {
    let values = pxy
        .values
        .iter()
        .zip(pxx.iter().zip(pyy))
        .map(|(c, (a, b))| if *a > 0.0 && *b > 0.0 { c.norm_sqr() / (a * b) } else { 0.0 })
        .collect();
    Spectrum { frequency_hz: pxy.frequency_hz, values, n_segments: pxy.n_segments }
}

/// Segments per chunk of the deterministic parallel sum.
pub(crate) const CHUNK: usize = 32;

/// One reusable FFT pipeline: detrend, window, zero-pad, rfft.
pub(crate) struct SegmentFft {
    input: Vec<f64>,
    output: Vec<Complex<f64>>,
    scratch: Vec<Complex<f64>>,
}

impl SegmentFft {
    pub(crate) fn new(v: &ValidWelch) -> Self {
        Self {
            input: v.fft.make_input_vec(),
            output: v.fft.make_output_vec(),
            scratch: v.fft.make_scratch_vec(),
        }
    }

    pub(crate) fn transform(&mut self, v: &ValidWelch, seg: &[f64]) -> &[Complex<f64>] {
        let n = seg.len();
        let buf = &mut self.input[..n];
        match v.params.detrend {
            Detrend::None => {
                for ((b, &x), &w) in buf.iter_mut().zip(seg).zip(&v.win) {
                    *b = x * w;
                }
            }
            Detrend::Constant => {
                let mean = seg.iter().sum::<f64>() / n as f64;
                for ((b, &x), &w) in buf.iter_mut().zip(seg).zip(&v.win) {
                    *b = (x - mean) * w;
                }
            }
            Detrend::Linear => {
                let (slope, mean) = linear_fit(seg);
                let tbar = (n as f64 - 1.0) / 2.0;
                for (i, ((b, &x), &w)) in buf.iter_mut().zip(seg).zip(&v.win).enumerate() {
                    *b = (x - mean - slope * (i as f64 - tbar)) * w;
                }
            }
        }
        self.input[n..].fill(0.0);
        v.fft
            .process_with_scratch(&mut self.input, &mut self.output, &mut self.scratch)
            .expect("buffer sizes come from the plan");
        &self.output
    }
}

/// Least-squares line through `(i, x_i)`: returns (slope, mean); the line is
/// `mean + slope (i - (n-1)/2)`.
fn linear_fit(x: &[f64]) -> (f64, f64) {
    let n = x.len() as f64;
    let mean = x.iter().sum::<f64>() / n;
    let tbar = (n - 1.0) / 2.0;
    let (mut sxy, mut sxx) = (0.0, 0.0);
    for (i, &v) in x.iter().enumerate() {
        let t = i as f64 - tbar;
        sxy += t * (v - mean);
        sxx += t * t;
    }
    (if sxx > 0.0 { sxy / sxx } else { 0.0 }, mean)
}

/// `numpy.median` (mean of the two middle values for an even count); reorders `v`.
fn median(v: &mut [f64]) -> f64 {
    let n = v.len();
    v.sort_unstable_by(f64::total_cmp);
    if !n.is_multiple_of(2) { v[n / 2] } else { 0.5 * (v[n / 2 - 1] + v[n / 2]) }
}

/// SciPy's `_median_bias(n)`: the expected median / mean of a chi^2_2 periodogram over n
/// segments, `1 + sum_{i=1}^{(n-1)/2} (1/(2i+1) - 1/(2i))`.
pub fn median_bias(n: usize) -> f64 {
    1.0 + (1..=(n.saturating_sub(1)) / 2)
        .map(|i| {
            let ii = 2.0 * i as f64;
            1.0 / (ii + 1.0) - 1.0 / ii
        })
        .sum::<f64>()
}

/// `scipy.signal.welch(x, **params)`: checks the parameters against `x` and estimates.
pub fn welch(x: &[f64], params: &WelchParams) -> Result<Spectrum> {
    params.check(x.len())?.psd(x)
}

/// `scipy.signal.csd(x, y, **params)`.
pub fn csd(x: &[f64], y: &[f64], params: &WelchParams) -> Result<ComplexSpectrum> {
    params.check(x.len())?.csd(x, y)
}

/// `scipy.signal.coherence(x, y, **params)`.
pub fn coherence(x: &[f64], y: &[f64], params: &WelchParams) -> Result<Spectrum> {
    params.check(x.len())?.coherence(x, y)
}

/// H1 transfer-function estimate from `x` to `y` (MATLAB `tfestimate`).
pub fn transfer_h1(x: &[f64], y: &[f64], params: &WelchParams) -> Result<ComplexSpectrum> {
    params.check(x.len())?.transfer_h1(x, y)
}
