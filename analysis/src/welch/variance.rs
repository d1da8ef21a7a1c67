//! The sampling error of a Welch PSD (mean average) of a Gaussian process, from the
//! settings alone (Welch 1967; `docs/ceti-ade.md` section 6b, where the CETI extraction's
//! check uses it).
//!
//! Away from DC and Nyquist, each bin of the estimate is approximately the true density
//! times `chi2(nu) / nu`. With `K` segments of window `w`, step `S`, the relative variance
//! is
//!
//! `var(P) / P^2 = (1 / K) [1 + 2 sum_{j=1}^{K-1} (1 - j / K) c(j)^2]`,
//! `c(j) = sum_n w(n) w(n + j S) / sum_n w(n)^2`,
//!
//! (`c(1) = 1/6` for Hann at 50 % overlap), so `nu = 2 / (relative variance)`. Neighbouring
//! bins of one estimate are correlated through the window: for bins `m` apart (FFT length
//! `nfft`) the correlation of the periodogram values is
//!
//! `r(m) = |sum_n w(n)^2 exp(-2 pi i m n / nfft)|^2 / (sum_n w(n)^2)^2`
//!
//! (`4/9`, `1/36`, then 0 for periodic Hann without zero padding), which makes `M` bins worth
//! about `M / (1 + 2 sum_m r(m))` independent ones. The process's spectrum is taken as locally
//! flat across the window's main lobe; where it is not (a sharp resonance within a bin or
//! two), both the variance and the correlation are larger.

use super::{Average, ValidWelch};

impl ValidWelch {
    /// The relative variance `var(P) / P^2` of a bin of the PSD (mean average) of a
    /// Gaussian process, from the window, the step and the segment count (see the
    /// [module docs](self)); `None` for the median average, whose variance this formula
    /// does not give.
    pub fn psd_relative_variance(&self) -> Option<f64> {
        if self.params.average != Average::Mean {
            return None;
        }
        let k = self.n_segments;
        let energy: f64 = self.win.iter().map(|w| w * w).sum();
        let overlap_sum: f64 = (1..k)
            .map(|j| j * self.step)
            .take_while(|&lag| lag < self.nperseg)
            .map(|lag| {
                let c =
                    (0..self.nperseg - lag).map(|n| self.win[n] * self.win[n + lag]).sum::<f64>()
                        / energy;
                let j = lag / self.step;
                (1.0 - j as f64 / k as f64) * c * c
            })
            .sum();
        Some((1.0 + 2.0 * overlap_sum) / k as f64)
    }

    /// The equivalent degrees of freedom of a PSD bin, `2 / relative variance`.
    pub fn psd_degrees_of_freedom(&self) -> Option<f64> {
        self.psd_relative_variance().map(|v| 2.0 / v)
    }

    /// The correlation `r(m)` of PSD bins `m` apart through the window (see the
    /// [module docs](self)); 1 at `m = 0`.
    pub fn bin_correlation(&self, m: usize) -> f64 {
        let energy: f64 = self.win.iter().map(|w| w * w).sum();
        let phase = -2.0 * std::f64::consts::PI * m as f64 / self.nfft as f64;
        let (re, im) = self.win.iter().enumerate().fold((0.0, 0.0), |(re, im), (n, w)| {
            let a = phase * n as f64;
            (re + w * w * a.cos(), im + w * w * a.sin())
        });
        (re * re + im * im) / (energy * energy)
    }

    /// How many bins `M` adjacent bins are worth as independent ones: `M / (1 + 2 sum_m
    /// r(m))`, the sum over the lags up to the first whose correlation is below 1e-6 (at
    /// least 1).
    pub fn independent_bins(&self, m: usize) -> f64 {
        let spread: f64 =
            (1..m).map(|lag| self.bin_correlation(lag)).take_while(|r| *r > 1e-6).sum();
        (m as f64 / (1.0 + 2.0 * spread)).max(1.0)
    }
}
