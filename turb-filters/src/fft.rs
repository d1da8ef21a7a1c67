//! FFT synthesis: the sum of sinusoids on the record's own frequency grid
//! `omega_k = 2 pi k / (N T)`, `k = 1 .. (N-1)/2` (no DC, no Nyquist), evaluated for all N
//! samples at once by one inverse real FFT per output (realfft): `X_k = A_k e^{j phi_k} / 2`,
//! `A_k = sqrt(2 Phi_t(omega_k) d omega)`, `d omega = 2 pi / (N T)`.
//!
//! The record is periodic with period N T and, because the frequencies lie on the DFT grid,
//! its sample variance equals `sum_k A_k^2 / 2` exactly (Parseval) — the predicted variance.
//! Block generation only: a record of N samples is made whole, not streamed.

use crate::error::{Result, filled, positive};
use crate::forming::{RateSigns, rate_time_constants};
use num_complex::Complex;
use rand::RngExt;
use rand_pcg::Pcg64;
use realfft::RealFftPlanner;
use std::f64::consts::PI;
use turb_spectra::{Component, Spectra};

/// The rate filter of `q_g` (from `w_g`) or `r_g` (from `v_g`) at `w` rad/s:
/// `j sign w / V / (1 + j w tau)` (MIL-F-8785C; `tau = 4 b / (pi V)`, the sign of the
/// convention chosen).
fn rate_gain(sign: f64, tau: f64, airspeed: f64, w: f64) -> Complex<f64> {
    Complex::new(0.0, sign * w / airspeed) / Complex::new(1.0, w * tau)
}

/// The turbulence in the frequency domain, as the FFT method realizes it: per independent
/// noise `u v w p` of unit two-sided PSD (rad/s), the response of the six axes `u v w p q r`
/// at `w` rad/s. Each noise reaches its own axis by `sqrt(pi Phi(w))` (`Phi` the one-sided
/// temporal PSD of [`Spectra::temporal`], so the two-sided PSD is `pi Phi`), and the `v` and
/// `w` noises reach `r` and `q` through the rate filter times that: the gusts' PSD matrix is
/// `F F^H`, with the `v r` and `w q` cross-spectra the records carry.
pub fn shaping(
    spectra: &Spectra,
    airspeed: f64,
    signs: RateSigns,
    w: f64,
) -> Result<[[Complex<f64>; 6]; 4]> {
    positive("airspeed", airspeed)?;
    let (sq, sr) = signs.signs();
    let (tau_q, tau_r) = rate_time_constants(spectra.params().span(), airspeed);
    let amp = |c: Component| -> Result<f64> { Ok((PI * spectra.temporal(c, w, airspeed)?).sqrt()) };
    let zero = Complex::new(0.0, 0.0);
    let mut f = [[zero; 6]; 4];
    f[0][0] = amp(Component::U)?.into();
    let v = amp(Component::V)?;
    f[1][1] = v.into();
    f[1][5] = rate_gain(sr, tau_r, airspeed, w) * v;
    let wz = amp(Component::W)?;
    f[2][2] = wz.into();
    f[2][4] = rate_gain(sq, tau_q, airspeed, w) * wz;
    f[3][3] = amp(Component::P)?.into();
    Ok(f)
}

/// `n` samples of `[u, v, w, p, q, r]` and their predicted variances.
pub fn synthesize(
    spectra: &Spectra,
    airspeed: f64,
    dt: f64,
    signs: RateSigns,
    n: usize,
    rngs: &mut [Pcg64; 4],
) -> Result<(Vec<[f64; 6]>, [f64; 6])> {
    positive("dt", dt)?;
    positive("airspeed", airspeed)?;
    let nb = n / 2 + 1;
    let kmax = n.saturating_sub(1) / 2;
    let dw = 2.0 * PI / (n as f64 * dt);
    let (sq, sr) = signs.signs();
    let (tau_q, tau_r) = rate_time_constants(spectra.params().span(), airspeed);
    let gain = |sign: f64, tau: f64, w: f64| rate_gain(sign, tau, airspeed, w);
    let mut out = filled(n, [0.0; 6], "fft record (n_steps)")?;
    let mut spec0 = filled(nb, Complex::new(0.0, 0.0), "fft spectrum (n_steps)")?;
    let mut spec1 = filled(nb, Complex::new(0.0, 0.0), "fft spectrum (n_steps)")?;
    let mut buf = filled(n, 0.0, "fft buffer (n_steps)")?;
    let mut planner = RealFftPlanner::<f64>::new();
    let c2r = planner.plan_fft_inverse(n.max(1));
    let mut var = [0.0; 6];
    // (component, output index, rate filter (sign, tau, output index))
    type Channel = (Component, usize, Option<(f64, f64, usize)>);
    let channels: [Channel; 4] = [
        (Component::U, 0, None),
        (Component::V, 1, Some((sr, tau_r, 5))),
        (Component::W, 2, Some((sq, tau_q, 4))),
        (Component::P, 3, None),
    ];
    for (ch, (comp, idx, rate)) in channels.into_iter().enumerate() {
        spec0.fill(Complex::new(0.0, 0.0));
        spec1.fill(Complex::new(0.0, 0.0));
        for k in 1..=kmax {
            let w = k as f64 * dw;
            let amp = (2.0 * spectra.temporal(comp, w, airspeed)? * dw).sqrt();
            let phase = 2.0 * PI * rngs[ch].random::<f64>();
            let x = Complex::from_polar(amp / 2.0, phase);
            spec0[k] = x;
            var[idx] += amp * amp / 2.0;
            if let Some((sign, tau, ridx)) = rate {
                let g = gain(sign, tau, w);
                spec1[k] = x * g;
                var[ridx] += amp * amp / 2.0 * g.norm_sqr();
            }
        }
        let mut inverse = |spec: &mut Vec<Complex<f64>>, col: usize| -> Result<()> {
            if n == 0 {
                return Ok(());
            }
            c2r.process(spec, &mut buf).expect("lengths from the plan");
            for (o, v) in out.iter_mut().zip(&buf) {
                o[col] = *v;
            }
            Ok(())
        };
        inverse(&mut spec0, idx)?;
        if let Some((_, _, ridx)) = rate {
            inverse(&mut spec1, ridx)?;
        }
    }
    Ok((out, var))
}
