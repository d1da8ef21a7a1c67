//! Sum of sinusoids (Shinozuka): `x(t) = sum_k sqrt(2 Phi_t(omega_k) d omega_k)
//! cos(omega_k t + phi_k)`, `phi_k ~ U[0, 2 pi)`, on the exact (irrational for von Karman)
//! temporal spectrum. q and r take w's and v's phasors through the rate filter's complex
//! gain `G(j omega) = +-(j omega / V) / (1 + j omega tau)`, so their spectra are exactly
//! `|G|^2 Phi_w` and `|G|^2 Phi_v` and they are correlated with w and v as specified.
//!
//! Evaluation is by phasor recurrence, `z_k <- z_k e^{j omega_k T}`: one complex multiply
//! per term per sample and no `cos()` in the loop; every 1024 samples each phasor is
//! renormalized to unit magnitude so rounding cannot make it grow or decay.
//!
//! Frequencies: `n_terms` bins of width `d omega` over `[omega_min, omega_max]` (default
//! `[0, pi / T]`), at bin centres (`Uniform`, period `2 pi / d omega`) or at a uniformly
//! random point of each bin (`Jittered`, default, which breaks the period). The realized
//! variance is `sum_k Phi_t(omega_k) d omega_k |G|^2`, the truncated and discretized target;
//! [`SinusoidBank::predicted_variance`] reports it per realization.

use crate::error::{FilterError, Result, filled, positive, reserved};
use crate::forming::{RateSigns, rate_time_constants};
use num_complex::Complex;
use rand::RngExt;
use rand_pcg::Pcg64;
use std::f64::consts::PI;
use turb_spectra::{Component, Spectra};

/// Frequency placement within each bin.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
#[cfg_attr(feature = "serde", derive(serde::Serialize, serde::Deserialize))]
#[cfg_attr(feature = "serde", serde(rename_all = "lowercase"))]
pub enum Spacing {
    /// Bin centres: periodic with period `2 pi / d omega`.
    Uniform,
    /// A uniformly random frequency in each bin (default).
    #[default]
    Jittered,
}

/// Options of the sum-of-sinusoids method.
#[derive(Debug, Clone, Copy, PartialEq)]
#[cfg_attr(feature = "serde", derive(serde::Serialize, serde::Deserialize))]
pub struct SinusoidOptions {
    /// Terms per noise channel (default 2048).
    pub n_terms: usize,
    /// Lowest frequency in rad/s (default 0).
    pub omega_min_rad_s: f64,
    /// Highest frequency in rad/s (default: Nyquist, pi / T).
    pub omega_max_rad_s: Option<f64>,
    /// Frequency placement (default jittered).
    pub spacing: Spacing,
}

impl SinusoidOptions {
    /// The defaults: 2048 jittered terms per channel from 0 to the Nyquist frequency.
    pub const DEFAULT: SinusoidOptions = SinusoidOptions {
        n_terms: 2048,
        omega_min_rad_s: 0.0,
        omega_max_rad_s: None,
        spacing: Spacing::Jittered,
    };
}

impl Default for SinusoidOptions {
    fn default() -> Self {
        Self::DEFAULT
    }
}

const RENORM: u32 = 1024;

/// Phasors of one noise channel and its one or two outputs.
#[derive(Debug, Clone)]
struct Bank {
    rot: Vec<Complex<f64>>,
    z: Vec<Complex<f64>>,
    coef: [Vec<Complex<f64>>; 2],
    outputs: usize,
}

/// The four channels' phasor banks.
#[derive(Debug, Clone)]
pub struct SinusoidBank {
    banks: [Bank; 4],
    count: u32,
}

impl SinusoidBank {
    /// Draws frequencies (if jittered) and phases from the channel generators `rngs`.
    pub fn new(
        spectra: &Spectra,
        airspeed: f64,
        dt: f64,
        signs: RateSigns,
        opts: &SinusoidOptions,
        rngs: &mut [Pcg64; 4],
    ) -> Result<Self> {
        positive("dt", dt)?;
        positive("airspeed", airspeed)?;
        if opts.n_terms == 0 {
            return Err(FilterError::InvalidParameter(turb_names::InvalidParameter::new(
                "n_terms", ">= 1", 0.0,
            )));
        }
        let w_max = opts.omega_max_rad_s.unwrap_or(PI / dt);
        positive("omega_max_rad_s", w_max)?;
        if !(opts.omega_min_rad_s.is_finite()
            && opts.omega_min_rad_s >= 0.0
            && opts.omega_min_rad_s < w_max)
        {
            return Err(FilterError::InvalidParameter(turb_names::InvalidParameter::new(
                "omega_min_rad_s",
                "finite, >= 0 and < omega_max_rad_s",
                opts.omega_min_rad_s,
            )));
        }
        let dw = (w_max - opts.omega_min_rad_s) / opts.n_terms as f64;
        let (sq, sr) = signs.signs();
        let (tau_q, tau_r) = rate_time_constants(spectra.params().span(), airspeed);
        let gain = |sign: f64, tau: f64, w: f64| {
            Complex::new(0.0, sign * w / airspeed) / Complex::new(1.0, w * tau)
        };
        let mut make = |ch: usize, comp: Component, rate: Option<(f64, f64)>| -> Result<Bank> {
            let rng = &mut rngs[ch];
            const WHAT: &str = "sinusoid terms (n_terms)";
            let mut rot = reserved(opts.n_terms, WHAT)?;
            let mut coef0 = reserved(opts.n_terms, WHAT)?;
            let mut coef1 = reserved(if rate.is_some() { opts.n_terms } else { 0 }, WHAT)?;
            for k in 0..opts.n_terms {
                let off = match opts.spacing {
                    Spacing::Uniform => 0.5,
                    Spacing::Jittered => rng.random::<f64>(),
                };
                let w = opts.omega_min_rad_s + (k as f64 + off) * dw;
                let phase = 2.0 * PI * rng.random::<f64>();
                let amp = (2.0 * spectra.temporal(comp, w, airspeed)? * dw).sqrt();
                let c = Complex::from_polar(amp, phase);
                rot.push(Complex::from_polar(1.0, w * dt));
                coef0.push(c);
                if let Some((sign, tau)) = rate {
                    coef1.push(c * gain(sign, tau, w));
                }
            }
            let outputs = if rate.is_some() { 2 } else { 1 };
            Ok(Bank {
                z: filled(rot.len(), Complex::new(1.0, 0.0), WHAT)?,
                rot,
                coef: [coef0, coef1],
                outputs,
            })
        };
        Ok(Self {
            banks: [
                make(0, Component::U, None)?,
                make(1, Component::V, Some((sr, tau_r)))?,
                make(2, Component::W, Some((sq, tau_q)))?,
                make(3, Component::P, None)?,
            ],
            count: 0,
        })
    }

    /// One sample of `[u, v, w, p, q, r]`, then advances time by T.
    #[inline]
    pub fn step(&mut self, out: &mut [f64; 6]) {
        const MAP: [[usize; 2]; 4] = [[0, 0], [1, 5], [2, 4], [3, 3]];
        self.count += 1;
        let renorm = self.count.is_multiple_of(RENORM);
        for (b, map) in self.banks.iter_mut().zip(MAP) {
            let (mut y0, mut y1) = (0.0, 0.0);
            if b.outputs == 2 {
                for k in 0..b.z.len() {
                    let z = b.z[k];
                    y0 += b.coef[0][k].re * z.re - b.coef[0][k].im * z.im;
                    y1 += b.coef[1][k].re * z.re - b.coef[1][k].im * z.im;
                    b.z[k] = z * b.rot[k];
                }
                out[map[1]] = y1;
            } else {
                for k in 0..b.z.len() {
                    let z = b.z[k];
                    y0 += b.coef[0][k].re * z.re - b.coef[0][k].im * z.im;
                    b.z[k] = z * b.rot[k];
                }
            }
            out[map[0]] = y0;
            if renorm {
                for z in b.z.iter_mut() {
                    *z /= z.norm();
                }
            }
        }
    }

    /// Variance of this realization's sum, `sum_k |c_k|^2 / 2` per output, `u v w p q r`.
    pub fn predicted_variance(&self) -> [f64; 6] {
        let s = |c: &[Complex<f64>]| c.iter().map(|c| c.norm_sqr() / 2.0).sum::<f64>();
        let b = &self.banks;
        [
            s(&b[0].coef[0]),
            s(&b[1].coef[0]),
            s(&b[2].coef[0]),
            s(&b[3].coef[0]),
            s(&b[2].coef[1]),
            s(&b[1].coef[1]),
        ]
    }
}
