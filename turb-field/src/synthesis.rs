//! Veers synthesis of the field in blocks, and the streaming record they cross-fade into.
//!
//! **One block** (Veers 1988, as TurbSim and PyConTurb): on the grid `w_k = k dw`,
//! `dw = 2 pi / (n_b dt)`, `k = 0 .. n_b / 2 - 1`, the channels' Fourier coefficients are
//! `X_k = sqrt(dw) H(w_k) xi_k`, `H H^H = conj(S(w_k))` ([`crate::cross`]), `xi_k` complex
//! standard normal per channel (real at `k = 0`), and each channel is one inverse real FFT
//! (realfft) of its coefficients. Then `E x_p(t) x_q(t + tau) = sum_k dw [S_pq(w_k)
//! e^{i w_k tau} + c.c.]` (the DC term once): the Riemann sum of the cross-covariance over
//! `|w| < pi / dt`, periodic in the block length `T_b = n_b dt`. `H` is the Cholesky factor;
//! where the matrix is only semi-definite (points that coincide, or lie on one streamline)
//! the factor is its principal square root (see `factor`), and the bin is counted in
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
    /// Frequency bins of the block grid whose cross-spectral matrix was not positive
    /// definite to Cholesky and was factored by eigendecomposition (every block has the
    /// same grid, so the same bins).
    pub semidefinite_bins: usize,
    /// The most negative eigenvalue met there, relative to that matrix's largest (0 if none;
    /// set to zero in the factor).
    pub most_negative: f64,
}

impl Diagnostics {
    /// Counts a bin whose factor needed the eigendecomposition (`Some` most negative
    /// relative eigenvalue).
    pub fn merge(&mut self, other: Option<f64>) {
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

/// A factor `H` of one matrix: real where the matrix is ([`CrossSpectra::real`]; a quarter
/// of the complex work), lower triangular (Cholesky) or full (eigendecomposition).
#[derive(Debug, Clone)]
enum Factor {
    Real(Mat<f64>, bool),
    Complex(Mat<c64>, bool),
}

/// The factors of one frequency bin: the matrices factored, each group's factor and the
/// scale it takes (the shared coherence's `sqrt(Phi_i / 2)`, else 1), and the most
/// negative relative eigenvalue met.
#[derive(Debug, Clone)]
pub struct BinFactors {
    factors: Vec<Factor>,
    uses: Vec<(usize, f64)>,
    note: Option<f64>,
}

/// Bytes the factors of every bin of a block of `n_b` take (8 B per real entry, 16 per
/// complex one).
pub fn factor_bytes(spectra: &CrossSpectra, n_b: usize) -> f64 {
    let n = spectra.channels() / 3;
    let entries = if spectra.shared_coherence() {
        n * n
    } else {
        spectra.groups().iter().map(|g| g.len() * g.len()).sum()
    };
    let per = if spectra.real() { 8.0 } else { 16.0 };
    (n_b / 2) as f64 * entries as f64 * per
}

/// The factors of every bin of the block grid (`n_b` samples at `dt` s), in parallel; the
/// stream keeps them when they fit its budget, so later blocks only apply them.
pub fn factors(spectra: &CrossSpectra, (n_b, dt): (usize, f64)) -> Result<Vec<BinFactors>> {
    let dw = 2.0 * PI / (n_b as f64 * dt);
    let groups = spectra.groups();
    (0..n_b / 2)
        .into_par_iter()
        .with_min_len(64)
        .map_init(|| mats(&groups), |m, k| factor_bin(spectra, &groups, k as f64 * dw, m))
        .collect()
}

fn mats(groups: &[Vec<usize>]) -> Vec<Mat<c64>> {
    groups.iter().map(|g| Mat::<c64>::zeros(g.len(), g.len())).collect()
}

/// The factors of the bin at `w` rad/s: the shared coherence once, or each group's matrix.
fn factor_bin(
    spectra: &CrossSpectra,
    groups: &[Vec<usize>],
    w: f64,
    mats: &mut [Mat<c64>],
) -> Result<BinFactors> {
    let real = spectra.real();
    if spectra.shared_coherence() {
        spectra.fill_coherence(w, &mut mats[0]);
        let (f, note) = factor(&mats[0], real, w)?;
        let uses = (0..3).map(|i| (0, spectra.one_point(i, w).sqrt())).collect();
        return Ok(BinFactors { factors: vec![f], uses, note });
    }
    let mut note: Option<f64> = None;
    let mut factors = Vec::with_capacity(groups.len());
    for (group, m) in groups.iter().zip(mats.iter_mut()) {
        spectra.fill(group, w, m);
        let (f, neg) = factor(m, real, w)?;
        if let Some(n) = neg {
            note = Some(note.map_or(n, |o| o.min(n)));
        }
        factors.push(f);
    }
    Ok(BinFactors { uses: (0..groups.len()).map(|g| (g, 1.0)).collect(), factors, note })
}

/// `n_b` samples of every channel of one block per realization (channel-major: channel `c`
/// at `[c n_b, (c + 1) n_b)`), realization `r` drawing channel `c` from `rngs[r][c]`; the
/// factors from `cached` when given, else computed per bin. Also returns what the
/// factorizations met (over the block's grid).
pub fn blocks(
    spectra: &CrossSpectra,
    (n_b, dt): (usize, f64),
    rngs: &mut [Vec<Pcg64>],
    cached: Option<&[BinFactors]>,
) -> Result<(Vec<Vec<f64>>, Diagnostics)> {
    let c = spectra.channels();
    let lanes = rngs.len();
    let bins = n_b / 2;
    let width = lanes * c;
    // the noise first, in order: bin k, realization r, channel ch at xi[k width + r c + ch]
    let what = "field noise (block x channels)";
    let mut xi = filled(product(bins, width, what)?, c64::new(0.0, 0.0), what)?;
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
    let big = groups.iter().map(Vec::len).max().unwrap_or(0);
    let notes: Vec<Result<Option<f64>>> = xi
        .par_chunks_mut(width.max(1))
        .enumerate()
        .with_min_len(64)
        .map_init(
            || (mats(&groups), vec![c64::new(0.0, 0.0); big]),
            |(m, scratch), (k, row)| {
                let w = k as f64 * dw;
                let owned;
                let f = match cached {
                    Some(all) => &all[k],
                    None => {
                        owned = factor_bin(spectra, &groups, w, m)?;
                        &owned
                    }
                };
                apply(f, &groups, (w == 0.0, dw.sqrt()), (row, c), scratch);
                Ok(f.note)
            },
        )
        .collect();
    let mut diag = Diagnostics::default();
    for note in notes {
        diag.merge(note?);
    }
    let out = (0..lanes)
        .into_par_iter()
        .map(|r| inverse(&xi, (r, c, width), n_b))
        .collect::<Result<_>>()?;
    Ok((out, diag))
}

/// `a b`, or [`FieldError::Allocation`] where the count overflows.
fn product(a: usize, b: usize, what: &'static str) -> Result<usize> {
    a.checked_mul(b).ok_or(FieldError::Allocation {
        what,
        count: usize::MAX,
        bytes: a as u128 * b as u128,
    })
}

/// One bin: each group's `H` applied to every realization's noise in `row` (`[r c + ch]`),
/// in place, times its scale and `sqrt(dw)`; real at DC (one real normal of unit variance).
fn apply(
    f: &BinFactors,
    groups: &[Vec<usize>],
    (dc, sqrt_dw): (bool, f64),
    (row, c): (&mut [c64], usize),
    noise: &mut [c64],
) {
    for (group, &(which, scale)) in groups.iter().zip(&f.uses) {
        let gain = scale * sqrt_dw;
        for lane in row.chunks_mut(c) {
            for (x, &ch) in noise.iter_mut().zip(group) {
                *x = if dc { c64::new(lane[ch].re * 2f64.sqrt(), 0.0) } else { lane[ch] };
            }
            for (p, &ch) in group.iter().enumerate() {
                let z = match &f.factors[which] {
                    Factor::Real(h, lower) => {
                        let last = if *lower { p + 1 } else { h.ncols() };
                        noise
                            .iter()
                            .take(last)
                            .enumerate()
                            .fold(c64::new(0.0, 0.0), |z, (q, x)| z + x * h[(p, q)])
                    }
                    Factor::Complex(h, lower) => {
                        let last = if *lower { p + 1 } else { h.ncols() };
                        noise
                            .iter()
                            .take(last)
                            .enumerate()
                            .fold(c64::new(0.0, 0.0), |z, (q, x)| z + h[(p, q)] * x)
                    }
                };
                lane[ch] = if dc { c64::new(z.re * gain, 0.0) } else { z * gain };
            }
        }
    }
}

/// A Cholesky pivot below this fraction of the largest diagonal entry (squared factor
/// diagonal against the matrix's) sends the matrix to the square root: a decision that a
/// rescaling of the matrix (another length unit) or roundoff does not flip.
pub const PIVOT_FLOOR: f64 = 1e-10;

/// `H` with `H H^H = m` (real when `real`: the real part of `m`, whose imaginary part is
/// then zero): the Cholesky factor where every pivot is above [`PIVOT_FLOOR`], else the
/// principal square root `U sqrt(lambda) U^H` of the eigendecomposition (eigenvalues below
/// [`EIGEN_FLOOR`] of the largest set to zero), with the
/// most negative eigenvalue relative to the largest. The square root is unique, whatever
/// eigenvectors the solver returns, so points on one streamline (fully coherent with a delay)
/// or coincident get the same numbers for the same matrix up to scale.
fn factor(m: &Mat<c64>, real: bool, w: f64) -> Result<(Factor, Option<f64>)> {
    let n = m.nrows();
    let floor = PIVOT_FLOOR * (0..n).map(|i| m[(i, i)].re).fold(0.0, f64::max);
    let firm = |diag: &dyn Fn(usize) -> f64| (0..n).all(|i| diag(i).powi(2) > floor);
    if real {
        let re = Mat::from_fn(n, n, |i, j| m[(i, j)].re);
        let l = if n <= SMALL {
            small_cholesky(&re)
        } else {
            re.llt(Side::Lower).ok().map(|f| f.L().to_owned())
        };
        if let Some(l) = l.filter(|l| firm(&|i| l[(i, i)])) {
            return Ok((Factor::Real(l, true), None));
        }
        let evd = re.self_adjoint_eigen(Side::Lower).map_err(|_| FieldError::NoConvergence(w))?;
        let (u, s) = (evd.U(), evd.S());
        let lambda: Vec<f64> = (0..n).map(|i| s[i]).collect();
        let root = kept_roots(&lambda);
        let us = Mat::from_fn(n, n, |i, j| u[(i, j)] * root[j]);
        return Ok((Factor::Real(&us * u.transpose(), false), Some(most_negative(&lambda))));
    }
    if let Ok(llt) = m.llt(Side::Lower) {
        let l = llt.L().to_owned();
        if firm(&|i| l[(i, i)].re) {
            return Ok((Factor::Complex(l, true), None));
        }
    }
    let evd = m.self_adjoint_eigen(Side::Lower).map_err(|_| FieldError::NoConvergence(w))?;
    let (u, s) = (evd.U(), evd.S());
    let lambda: Vec<f64> = (0..n).map(|i| s[i].re).collect();
    let root = kept_roots(&lambda);
    let us = Mat::from_fn(n, n, |i, j| u[(i, j)] * root[j]);
    Ok((Factor::Complex(&us * u.adjoint(), false), Some(most_negative(&lambda))))
}

/// Eigenvalues below this fraction of the largest are roundoff of a null direction and set
/// to zero (the covariance changes by at most that fraction per direction), so their
/// square roots (1e-8 of the largest for a roundoff of 1e-16) do not carry roundoff into the
/// record.
pub const EIGEN_FLOOR: f64 = 1e-12;

/// `sqrt(lambda)` where `lambda > EIGEN_FLOOR max lambda`, else 0.
fn kept_roots(lambda: &[f64]) -> Vec<f64> {
    let big = lambda.iter().fold(0.0f64, |m, &l| m.max(l));
    lambda.iter().map(|&l| if l > EIGEN_FLOOR * big { l.sqrt() } else { 0.0 }).collect()
}

/// Up to this size a real matrix is factored by [`small_cholesky`].
const SMALL: usize = 32;

/// The lower Cholesky factor of a small real symmetric matrix, `None` where a pivot is not
/// positive. By hand: for the `N <= 32` matrices of a few rotors, factored at every
/// frequency, faer's general (blocked, dispatched) Cholesky spends more in its set-up than
/// in the `N^3 / 6` multiply-adds; the test below checks the two agree.
fn small_cholesky(a: &Mat<f64>) -> Option<Mat<f64>> {
    let n = a.nrows();
    let mut l = Mat::<f64>::zeros(n, n);
    for j in 0..n {
        let mut d = a[(j, j)];
        for k in 0..j {
            d -= l[(j, k)] * l[(j, k)];
        }
        if d.is_nan() || d <= 0.0 {
            return None;
        }
        let djj = d.sqrt();
        l[(j, j)] = djj;
        for i in j + 1..n {
            let mut s = a[(i, j)];
            for k in 0..j {
                s -= l[(i, k)] * l[(j, k)];
            }
            l[(i, j)] = s / djj;
        }
    }
    Some(l)
}

/// The most negative eigenvalue relative to the largest magnitude (0 if none is negative).
fn most_negative(lambda: &[f64]) -> f64 {
    let big = lambda.iter().fold(0.0f64, |m, l| m.max(l.abs()));
    lambda.iter().fold(0.0f64, |m, &l| m.min(l)) / big.max(f64::MIN_POSITIVE)
}

/// Realization `r`'s channels from the bin-major coefficients: one inverse real FFT each.
fn inverse(xi: &[c64], (r, c, width): (usize, usize, usize), n_b: usize) -> Result<Vec<f64>> {
    let c2r = RealFftPlanner::<f64>::new().plan_fft_inverse(n_b);
    let mut spectrum = c2r.make_input_vec();
    let what = "field block (channels x block)";
    let mut out = filled(product(c, n_b, what)?, 0.0, what)?;
    for (ch, samples) in out.chunks_mut(n_b).enumerate() {
        for (k, s) in spectrum.iter_mut().enumerate() {
            *s = if k < n_b / 2 { xi[k * width + r * c + ch] } else { c64::new(0.0, 0.0) };
        }
        c2r.process(&mut spectrum, samples).map_err(|e| FieldError::Fft(e.to_string()))?;
    }
    Ok(out)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn small_cholesky_is_faers() {
        let n = 12;
        let b = Mat::from_fn(n, n, |i, j| ((i * 7 + j * 3) % 11) as f64 / 11.0 - 0.4);
        let a = &b * b.transpose() + Mat::<f64>::identity(n, n) * 0.1;
        let ours = small_cholesky(&a).unwrap();
        let theirs = a.llt(Side::Lower).unwrap().L().to_owned();
        for i in 0..n {
            for j in 0..n {
                assert!((ours[(i, j)] - theirs[(i, j)]).abs() < 1e-12, "({i}, {j})");
            }
        }
        let mut singular = a.clone();
        singular[(3, 3)] = -1.0;
        assert!(small_cholesky(&singular).is_none());
    }
}
