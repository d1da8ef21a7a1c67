//! Welch estimates of complex records: the two-sided PSD, CSD and coherence SciPy gives for
//! complex input (`scipy.signal.welch(z)` warns "Input data is complex, switching to
//! return_onesided=False" and returns all `nfft` bins in `fftfreq` order).
//!
//! Per segment: detrend (the complex mean, or the least-squares line of the real and the
//! imaginary part, as `scipy.signal.detrend` does for complex data), window, zero-pad to
//! `nfft`, complex FFT (rustfft); `P_xy(f_k) = scale * avg_s conj(X_s(f_k)) Y_s(f_k)` with the
//! real records' `scale`, no one-sided doubling. A median average takes the median of the real
//! and of the imaginary parts, bias-corrected, as SciPy does.

use super::{ComplexSpectrum, Detrend, Spectrum, ValidWelch, linear_fit, median, median_bias};
use crate::error::{AnalysisError, Result};
use crate::welch::Average;
use num_complex::Complex;
use rustfft::FftPlanner;

impl ValidWelch {
    /// The two-sided cross spectral density `avg conj(X) Y` of complex records (SciPy's
    /// `csd(x, y)` of complex input). The parameters must be two-sided.
    pub fn csd_complex(&self, x: &[Complex<f64>], y: &[Complex<f64>]) -> Result<ComplexSpectrum> {
        self.check_complex(x, y)?;
        let (ns, nfft) = (self.n_segments, self.nfft);
        let fft = FftPlanner::<f64>::new().plan_fft_forward(nfft);
        let mut scratch = vec![Complex::new(0.0, 0.0); fft.get_inplace_scratch_len()];
        let (mut bx, mut by) =
            (vec![Complex::new(0.0, 0.0); nfft], vec![Complex::new(0.0, 0.0); nfft]);
        let use_median = self.params.average == Average::Median;
        let mut all = vec![Complex::new(0.0, 0.0); if use_median { nfft * ns } else { 0 }];
        let mut sum = vec![Complex::new(0.0, 0.0); nfft];
        for s in 0..ns {
            let range = s * self.step..s * self.step + self.nperseg;
            self.prepare_complex(&x[range.clone()], &mut bx);
            fft.process_with_scratch(&mut bx, &mut scratch);
            self.prepare_complex(&y[range], &mut by);
            fft.process_with_scratch(&mut by, &mut scratch);
            for (k, (a, b)) in bx.iter().zip(&by).enumerate() {
                let p = a.conj() * b;
                if use_median {
                    all[k * ns + s] = p;
                } else {
                    sum[k] += p;
                }
            }
        }
        let values = if use_median {
            let bias = median_bias(ns);
            let (mut re, mut im) = (vec![0.0; ns], vec![0.0; ns]);
            (0..nfft)
                .map(|k| {
                    for s in 0..ns {
                        re[s] = all[k * ns + s].re;
                        im[s] = all[k * ns + s].im;
                    }
                    Complex::new(median(&mut re), median(&mut im)) * (self.scale / bias)
                })
                .collect()
        } else {
            sum.iter().map(|p| p * (self.scale / ns as f64)).collect()
        };
        Ok(ComplexSpectrum { frequency_hz: self.frequencies_hz(), values, n_segments: ns })
    }

    /// The two-sided PSD of a complex record (SciPy's `welch(z)`): the real part of its CSD
    /// with itself.
    pub fn psd_complex(&self, x: &[Complex<f64>]) -> Result<Spectrum> {
        let c = self.csd_complex(x, x)?;
        let values = c.values.iter().map(|v| v.re).collect();
        Ok(Spectrum { frequency_hz: c.frequency_hz, values, n_segments: c.n_segments })
    }

    /// Magnitude-squared coherence of complex records, two-sided; bins where either
    /// auto-spectrum is zero give 0.
    pub fn coherence_complex(&self, x: &[Complex<f64>], y: &[Complex<f64>]) -> Result<Spectrum> {
        let pxy = self.csd_complex(x, y)?;
        let (pxx, pyy) = (self.psd_complex(x)?, self.psd_complex(y)?);
        Ok(super::coherence_of_spectra(pxy, &pxx.values, &pyy.values))
    }

    fn check_complex(&self, x: &[Complex<f64>], y: &[Complex<f64>]) -> Result<()> {
        if self.params.onesided {
            return Err(AnalysisError::InvalidParameter(turb_names::InvalidParameter::new(
                "onesided",
                "false for complex records (their spectrum is two-sided)",
                "true",
            )));
        }
        if x.len() != y.len() {
            return Err(AnalysisError::LengthMismatch {
                name: "x and y",
                left: x.len(),
                right: y.len(),
            });
        }
        self.check_count("x", x.len())?;
        for (name, z) in [("x", x), ("y", y)] {
            if let Some(i) = z.iter().position(|v| !(v.re.is_finite() && v.im.is_finite())) {
                return Err(AnalysisError::NonFinite { name, index: i, value: f64::NAN });
            }
        }
        Ok(())
    }

    /// Detrended, windowed, zero-padded segment `seg` into `buf` (`nfft` long).
    fn prepare_complex(&self, seg: &[Complex<f64>], buf: &mut [Complex<f64>]) {
        let n = seg.len();
        let tbar = (n as f64 - 1.0) / 2.0;
        // The trend `mean + slope (i - tbar)` of the real and of the imaginary part.
        let part = |f: fn(&Complex<f64>) -> f64| -> (f64, f64) {
            let x: Vec<f64> = seg.iter().map(f).collect();
            match self.params.detrend {
                Detrend::None => (0.0, 0.0),
                Detrend::Constant => (x.iter().sum::<f64>() / n as f64, 0.0),
                Detrend::Linear => {
                    let (slope, mean) = linear_fit(&x);
                    (mean, slope)
                }
            }
        };
        let ((mr, sr), (mi, si)) = (part(|z| z.re), part(|z| z.im));
        for (i, b) in buf.iter_mut().enumerate() {
            *b = match seg.get(i) {
                Some(z) => {
                    let t = i as f64 - tbar;
                    Complex::new(z.re - mr - sr * t, z.im - mi - si * t) * self.win[i]
                }
                None => Complex::new(0.0, 0.0),
            };
        }
    }
}
