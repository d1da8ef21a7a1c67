//! FFT synthesis of a vector Gaussian process from its shaping: `m` outputs driven by `c`
//! independent noises of unit two-sided PSD through `F(jw)` (`m x c`), so the outputs' PSD
//! matrix (two-sided, per rad/s) is `F F^H`, cross-spectra included. The same idea as
//! Veers' (1988) synthesis of wind fields, where `F` is a factor of the cross-spectral
//! matrix; here `F` is given.
//!
//! On the grid `w_k = 2 pi k / (N dt)`, `k = 1 .. N/2 - 1` (no DC, no Nyquist), each
//! frequency gets the complex coefficients
//!
//! `z_k = sqrt(2 dw / pi) F(w_k) xi_k`, `dw = 2 pi / (N dt)`,
//!
//! `xi_k` complex standard normal per noise (`E xi xi^H = I`, real and imaginary parts
//! `N(0, 1/2)`), and `x(t_n) = Re sum_k z_k e^{j w_k t_n}`, by one inverse real FFT per
//! output (realfft). Then `E x_i x_l = sum_k (dw / pi) Re (F F^H)_il(w_k)`: the Riemann sum of
//! the covariance `(1 / 2 pi) int (F F^H) dw` over both signs of `w`. Unlike
//! [`crate::fft::synthesize`] (fixed amplitudes, random phases, so that each record's
//! variance is exact), the amplitudes here are Rayleigh: each record is a sample of the
//! Gaussian process, as a record of the forming filters is. The record is periodic in
//! `N dt`; take `N` longer than the samples used where the lowest frequencies matter.
//! Frequencies where the shaping is `None` get nothing (a band-limited process).

use crate::error::{FilterError, Result, filled};
use num_complex::Complex;
use rand_distr::{Distribution, StandardNormal};
use rand_pcg::Pcg64;
use realfft::RealFftPlanner;
use std::f64::consts::PI;

/// The shaping at `w` rad/s: `F(w)` as rows (outputs) of columns (noises), or `None` where
/// the process has no power.
pub type Shaping<'a> = &'a dyn Fn(f64) -> Option<Vec<Vec<Complex<f64>>>>;

/// The first `n` samples at `dt` s of each of `outputs` outputs of the process shaped by
/// `shape` on an FFT grid of `n_fft >= n` points, noise `c` drawn from `rngs[c]` (module
/// docs). An error when `n_fft < n`, when a shaping has other than `outputs` rows or
/// `rngs.len()` columns, or is not finite.
pub fn synthesize_shaped(
    shape: Shaping,
    outputs: usize,
    (n, n_fft): (usize, usize),
    dt: f64,
    rngs: &mut [Pcg64],
) -> Result<Vec<Vec<f64>>> {
    crate::error::positive("dt", dt)?;
    if n_fft < n.max(2) {
        let need = format!(">= the samples {n} and >= 2");
        return Err(turb_names::InvalidParameter::new("n_fft", need, n_fft.to_string()).into());
    }
    let dw = 2.0 * PI / (n_fft as f64 * dt);
    let scale = (2.0 * dw / PI).sqrt();
    let zero = Complex::new(0.0, 0.0);
    let mut spectra = vec![filled(n_fft / 2 + 1, zero, "shaped spectrum (n_fft)")?; outputs];
    let mut xi = vec![zero; rngs.len()];
    for k in 1..n_fft.div_ceil(2) {
        let w = k as f64 * dw;
        // every noise draws at every frequency, so the streams do not depend on the shaping
        for (x, r) in xi.iter_mut().zip(rngs.iter_mut()) {
            let (a, b): (f64, f64) = (StandardNormal.sample(r), StandardNormal.sample(r));
            *x = Complex::new(a, b) * std::f64::consts::FRAC_1_SQRT_2;
        }
        let Some(f) = shape(w) else { continue };
        check_shape(&f, (outputs, xi.len()), w)?;
        for (spectrum, row) in spectra.iter_mut().zip(&f) {
            let z: Complex<f64> = row.iter().zip(&xi).map(|(a, x)| a * x).sum();
            spectrum[k] = z * (scale / 2.0);
        }
    }
    let c2r = RealFftPlanner::<f64>::new().plan_fft_inverse(n_fft);
    let mut buf = filled(n_fft, 0.0, "shaped record (n_fft)")?;
    let mut out = Vec::with_capacity(outputs);
    for spectrum in spectra.iter_mut() {
        c2r.process(spectrum, &mut buf)
            .map_err(|e| FilterError::NotApplicable(format!("inverse FFT: {e}")))?;
        out.push(buf[..n].to_vec());
    }
    Ok(out)
}

fn check_shape(f: &[Vec<Complex<f64>>], (rows, cols): (usize, usize), w: f64) -> Result<()> {
    if f.len() != rows || f.iter().any(|r| r.len() != cols) {
        return Err(FilterError::NotApplicable(format!(
            "the shaping at {w} rad/s is not {rows} outputs by {cols} noises"
        )));
    }
    if f.iter().flatten().any(|z| !(z.re.is_finite() && z.im.is_finite())) {
        return Err(FilterError::NotApplicable(format!("the shaping at {w} rad/s is not finite")));
    }
    Ok(())
}
