//! Veers synthesis of the field in blocks, and the streaming record they cross-fade into.
//!
//! **One block** (Veers 1988, as TurbSim and PyConTurb): on the grid `w_k = k dw`,
//! `dw = 2 pi / (n_b dt)`, `k = 0 .. n_b / 2 - 1`, the channels' Fourier coefficients are
//! `X_k = sqrt(dw) H(w_k) xi_k`, `H H^H = conj(S(w_k))` ([`crate::cross`]), `xi_k` complex
//! standard normal per channel (real at `k = 0`), and each channel is one inverse real FFT
//! (realfft) of its coefficients. Then `E x_p(t) x_q(t + tau) = sum_k dw [S_pq(w_k)
//! e^{i w_k tau} + c.c.]` (the DC term once): the Riemann sum of the cross-covariance over
//! `|w| < pi / dt`, periodic in the block length `T_b = n_b dt`. `H` is the Cholesky factor;
//! where the matrix is only semi-definite (points that nearly coincide) the factor is
//! `U sqrt(max(lambda, 0))` of its eigendecomposition, and the bin is counted in
//! [`Diagnostics`]: coincident points then get the same signal, as they should. Factors
//! are computed per frequency in parallel (rayon) and shared by the realizations of a batch;
//! the noise is drawn first, in order, so the numbers do not depend on the thread count.
//!
//! **Streaming** (overlap-add of blocks, no periodic wrap): blocks `j = 0, 1, ...` of fresh
//! noise, hop `h = n_b / 2`, each weighted by `sin(pi u / n_b)`, `u` the time in the block,
//! and summed. Output sample `m = j h + p` is `cos(pi p / n_b) b_j(h + p) + sin(pi p / n_b)
//! b_(j+1)(p)`, so the weights' squares sum to one: the variance and the cross-covariances
//! at lag 0 are those of a block, exactly, at every sample. At lag `tau` the
//! covariance is the block's times a factor between `cos(pi tau / T_b)` and 1 (its error is
//! at most `1 - cos(pi tau / T_b)`, 0.5 % at `tau = T_b / 32`); the block's own wrap adds
//! `R(T_b - tau)`, negligible for `T_b` many correlation times. The default block
//! ([`default_block`]) is `T_b >= 32 (a_max + x_extent) / V`. Memory holds two blocks,
//! whatever the record's length.

use crate::cross::CrossSpectra;
use crate::error::{FieldError, Result, filled};
use faer::{Mat, Side, c64};
use rand_distr::{Distribution, StandardNormal};
use rand_pcg::Pcg64;
use rayon::prelude::*;
use realfft::RealFftPlanner;
use std::f64::consts::{FRAC_1_SQRT_2, PI};

/// What the factorizations of one block met.
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct Diagnostics {
    /// Frequency bins (of all blocks so far) whose cross-spectral matrix was not positive
    /// definite to Cholesky and was factored by eigendecomposition.
    pub semidefinite_bins: usize,
    /// The most negative eigenvalue met there, relative to that matrix's largest (0 if none;
    /// set to zero in the factor).
    pub most_negative: f64,
}

impl Diagnostics {
    fn merge(&mut self, other: Option<f64>) {
        if let Some(neg) = other {
            self.semidefinite_bins += 1;
            self.most_negative = self.most_negative.min(neg);
        }
    }
}

/// The default block length in samples: the power of two at least
/// `32 (a_max + x_extent) / (V dt)` and at least 64 (module docs).
pub fn default_block(correlation_time_s: f64, dt_s: f64) -> usize {
    let want = (32.0 * correlation_time_s / dt_s).ceil().max(64.0);
    if want >= (1u64 << 62) as f64 { usize::MAX } else { (want as usize).next_power_of_two() }
}

/// `n_b` samples of every channel of one block per realization (channel-major: channel `c`
/// at `[c n_b, (c + 1) n_b)`), realization `r` drawing channel `c` from `rngs[r][c]`.
pub fn blocks(
    spectra: &CrossSpectra,
    (n_b, dt): (usize, f64),
    rngs: &mut [Vec<Pcg64>],
    diag: &mut Diagnostics,
) -> Result<Vec<Vec<f64>>> {
    let c = spectra.channels();
    let lanes = rngs.len();
    let bins = n_b / 2;
    let width = lanes * c;
    // the noise first, in order: bin k, realization r, channel ch at xi[k width + r c + ch]
    let mut xi = filled(bins * width, c64::new(0.0, 0.0), "field noise (block x channels)")?;
    for (r, lane) in rngs.iter_mut().enumerate() {
        for (ch, rng) in lane.iter_mut().enumerate() {
            for k in 0..bins {
                let (a, b): (f64, f64) = (StandardNormal.sample(rng), StandardNormal.sample(rng));
                xi[k * width + r * c + ch] = c64::new(a, b) * FRAC_1_SQRT_2;
            }
        }
    }
    let dw = 2.0 * PI / (n_b as f64 * dt);
    let groups = spectra.groups();
    let notes: Vec<Result<Option<f64>>> = xi
        .par_chunks_mut(width.max(1))
        .enumerate()
        .map_init(
            || Workspace::new(&groups),
            |ws, (k, row)| ws.shape(spectra, &groups, (k as f64 * dw, dw.sqrt()), row, c),
        )
        .collect();
    for note in notes {
        diag.merge(note?);
    }
    (0..lanes).into_par_iter().map(|r| inverse(&xi, (r, c, width), n_b)).collect()
}

/// Per-thread matrices and scratch of [`blocks`].
struct Workspace {
    mats: Vec<Mat<c64>>,
    noise: Vec<c64>,
}

impl Workspace {
    fn new(groups: &[Vec<usize>]) -> Self {
        let big = groups.iter().map(Vec::len).max().unwrap_or(0);
        let mats = groups.iter().map(|g| Mat::<c64>::zeros(g.len(), g.len())).collect();
        Self { mats, noise: vec![c64::new(0.0, 0.0); big] }
    }

    /// One bin at `w` rad/s: each group's factor `H` applied to every realization's noise
    /// in `row` (`[r c + ch]`), in place, times `sqrt(dw)`; real at `w = 0`. Returns the most
    /// negative relative eigenvalue where a factor needed the eigendecomposition.
    fn shape(
        &mut self,
        spectra: &CrossSpectra,
        groups: &[Vec<usize>],
        (w, sqrt_dw): (f64, f64),
        row: &mut [c64],
        c: usize,
    ) -> Result<Option<f64>> {
        let mut note: Option<f64> = None;
        for (group, m) in groups.iter().zip(self.mats.iter_mut()) {
            spectra.fill(group, w, m);
            let (h, neg) = factor(m, w)?;
            if let Some(n) = neg {
                note = Some(note.map_or(n, |o| o.min(n)));
            }
            for lane in row.chunks_mut(c) {
                for (x, &ch) in self.noise.iter_mut().zip(group) {
                    // at DC one real normal of unit variance
                    *x = if w == 0.0 { c64::new(lane[ch].re * 2f64.sqrt(), 0.0) } else { lane[ch] };
                }
                // the Cholesky factor is lower triangular; the eigen factor full
                let lower = neg.is_none();
                for (p, &ch) in group.iter().enumerate() {
                    let last = if lower { p + 1 } else { h.ncols() };
                    let mut z = c64::new(0.0, 0.0);
                    for q in 0..last {
                        z += h[(p, q)] * self.noise[q];
                    }
                    lane[ch] = if w == 0.0 { c64::new(z.re * sqrt_dw, 0.0) } else { z * sqrt_dw };
                }
            }
        }
        Ok(note)
    }
}

/// `H` with `H H^H = m`: the Cholesky factor, or where `m` is not positive definite to it
/// `U sqrt(max(lambda, 0))` and the most negative eigenvalue relative to the largest.
fn factor(m: &Mat<c64>, w: f64) -> Result<(Mat<c64>, Option<f64>)> {
    if let Ok(llt) = m.llt(Side::Lower) {
        return Ok((llt.L().to_owned(), None));
    }
    let evd = m.self_adjoint_eigen(Side::Lower).map_err(|_| FieldError::NoConvergence(w))?;
    let (u, s) = (evd.U(), evd.S());
    let n = m.nrows();
    let big = (0..n).map(|i| s[i].re.abs()).fold(0.0, f64::max);
    let most_negative = (0..n).map(|i| s[i].re).fold(0.0, f64::min) / big.max(f64::MIN_POSITIVE);
    let h = Mat::from_fn(n, n, |i, j| u[(i, j)] * s[j].re.max(0.0).sqrt());
    Ok((h, Some(most_negative)))
}

/// Realization `r`'s channels from the bin-major coefficients: one inverse real FFT each.
fn inverse(xi: &[c64], (r, c, width): (usize, usize, usize), n_b: usize) -> Result<Vec<f64>> {
    let c2r = RealFftPlanner::<f64>::new().plan_fft_inverse(n_b);
    let mut spectrum = c2r.make_input_vec();
    let mut out = filled(c * n_b, 0.0, "field block (channels x block)")?;
    for (ch, samples) in out.chunks_mut(n_b).enumerate() {
        for (k, s) in spectrum.iter_mut().enumerate() {
            *s = if k < n_b / 2 { xi[k * width + r * c + ch] } else { c64::new(0.0, 0.0) };
        }
        c2r.process(&mut spectrum, samples).map_err(|e| FieldError::Fft(e.to_string()))?;
    }
    Ok(out)
}
