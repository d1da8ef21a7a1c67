//! CETI extraction (ceti-ade.md section 6): from a linear model and state histories, the
//! control input that reproduces the motion, and a first-order fit of its spectrum.
//!
//! `delta_CETI(t) = B+ (x'(t) - A x(t)) - delta_pilot(t)`, with `x'` by the central
//! difference `(x[k+1] - x[k-1]) / (2 T)` (one-sided at the ends; its gain
//! `sin(omega T) / (omega T)` is within 1 % below `omega T = 0.24`) and `B+` the
//! pseudo-inverse (faer SVD).
//!
//! Fit: `G = K / (s + a)` to the one-sided Welch PSD per Hz of the input,
//! `P(f) = 2 K^2 / (omega^2 + a^2)` under unit-intensity noise, by weighted least squares on
//! `ln P` over a band (weights `1 / f`: each decade counts equally), closed form in `ln K`
//! and a golden-section search in `ln a`. Standard errors come from the linearized least
//! squares with the per-bin variance of `ln P_hat`, `2 xi / K_seg` (Hann, 50 % overlap:
//! `xi = 1.056`; factor 2 for correlated neighbour bins).

use crate::error::{CetiError, Result};
use turb_analysis::Spectrum;
use turb_lti_sim::Matrix;

/// `delta_CETI` history (time-major, `steps x m`) from states `x` (time-major, `steps x n`).
pub fn ceti_from_states(
    a: &Matrix,
    b: &Matrix,
    x: &[Vec<f64>],
    dt: f64,
    pilot: Option<&[Vec<f64>]>,
) -> Result<Vec<Vec<f64>>> {
    crate::error::positive("dt (s)", dt)?;
    let (n, m) = (a.nrows(), b.ncols());
    if x.len() < 3 || x.iter().any(|r| r.len() != n) {
        return Err(CetiError::Mismatch(format!("need >= 3 state samples of {n} states")));
    }
    if let Some(p) = pilot
        && (p.len() != x.len() || p.iter().any(|r| r.len() != m))
    {
        return Err(CetiError::Mismatch(format!("pilot inputs must be {} x {m}", x.len())));
    }
    let svd = b.thin_svd().map_err(|_| CetiError::Mismatch("SVD of B did not converge".into()))?;
    let b_pinv = svd.pseudoinverse();
    let steps = x.len();
    let mut out = vec![vec![0.0; m]; steps];
    for k in 0..steps {
        let (lo, hi, span) = match k {
            0 => (0, 1, dt),
            _ if k == steps - 1 => (k - 1, k, dt),
            _ => (k - 1, k + 1, 2.0 * dt),
        };
        let resid: Vec<f64> = (0..n)
            .map(|i| {
                (x[hi][i] - x[lo][i]) / span - (0..n).map(|j| a[(i, j)] * x[k][j]).sum::<f64>()
            })
            .collect();
        for j in 0..m {
            let mut v: f64 = (0..n).map(|i| b_pinv[(j, i)] * resid[i]).sum();
            if let Some(p) = pilot {
                v -= p[k][j];
            }
            out[k][j] = v;
        }
    }
    Ok(out)
}

/// `(omega, ln P, weight 1 / f)` of the positive bins in `[f_lo, f_hi]` Hz.
fn band_points(psd: &Spectrum, f_lo_hz: f64, f_hi_hz: f64) -> Vec<(f64, f64, f64)> {
    psd.frequency_hz
        .iter()
        .zip(&psd.values)
        .filter(|(f, p)| **f >= f_lo_hz && **f <= f_hi_hz && **f > 0.0 && **p > 0.0)
        .map(|(f, p)| (2.0 * std::f64::consts::PI * f, p.ln(), 1.0 / f))
        .collect()
}

/// A first-order fit `K / (s + a)` with its quality.
#[derive(Debug, Clone, Copy, PartialEq)]
#[cfg_attr(feature = "serde", derive(serde::Serialize))]
pub struct FirstOrderFit {
    /// Gain K.
    pub gain: f64,
    /// Break frequency a, rad/s.
    pub break_rad_s: f64,
    /// Standard error of K relative to K.
    pub gain_rel_std: f64,
    /// Standard error of a relative to a.
    pub break_rel_std: f64,
    /// Weighted RMS of the log residual, dB.
    pub rms_error_db: f64,
    /// Bins used.
    pub n_bins: usize,
}

/// Fits `P(f) = 2 K^2 / (omega^2 + a^2)` over `[f_lo, f_hi]` Hz (see the module docs).
pub fn fit_first_order(psd: &Spectrum, f_lo_hz: f64, f_hi_hz: f64) -> Result<FirstOrderFit> {
    let pts = band_points(psd, f_lo_hz, f_hi_hz);
    if pts.len() < 3 {
        return Err(CetiError::Mismatch(format!("only {} PSD bins in the band", pts.len())));
    }
    let wsum: f64 = pts.iter().map(|p| p.2).sum();
    // for a given ln a, the optimal c = ln(2 K^2) and the weighted residual sum
    let eval = |ln_a: f64| -> (f64, f64) {
        let a2 = (2.0 * ln_a).exp();
        let c = pts.iter().map(|(w, lp, wt)| wt * (lp + (w * w + a2).ln())).sum::<f64>() / wsum;
        let ss =
            pts.iter().map(|(w, lp, wt)| wt * (lp - c + (w * w + a2).ln()).powi(2)).sum::<f64>();
        (c, ss)
    };
    let (w_lo, w_hi) = (pts[0].0, pts[pts.len() - 1].0);
    let (lo, hi) = ((w_lo / 100.0).ln(), (w_hi * 100.0).ln());
    // coarse grid, then golden section around the best point
    let grid = 200;
    let mut best = (f64::INFINITY, lo);
    for i in 0..=grid {
        let x = lo + (hi - lo) * i as f64 / grid as f64;
        let ss = eval(x).1;
        if ss < best.0 {
            best = (ss, x);
        }
    }
    let step = (hi - lo) / grid as f64;
    let (mut a, mut b) = (best.1 - step, best.1 + step);
    let g = (5f64.sqrt() - 1.0) / 2.0;
    for _ in 0..100 {
        let (x1, x2) = (b - g * (b - a), a + g * (b - a));
        if eval(x1).1 < eval(x2).1 { b = x2 } else { a = x1 }
    }
    let ln_a = 0.5 * (a + b);
    let (c, ss) = eval(ln_a);
    let a_fit = ln_a.exp();
    // linearized covariance of (c, b = ln a): J = [-1, 2 a^2 / (w^2 + a^2)]
    let var_bin = 2.0 * 1.056 / psd.n_segments as f64;
    let (mut jwj, mut jw2j) = ([[0.0; 2]; 2], [[0.0; 2]; 2]);
    for (w, _, wt) in &pts {
        let j = [-1.0, 2.0 * a_fit * a_fit / (w * w + a_fit * a_fit)];
        for r in 0..2 {
            for s in 0..2 {
                jwj[r][s] += wt * j[r] * j[s];
                jw2j[r][s] += wt * wt * j[r] * j[s] * var_bin;
            }
        }
    }
    let det = jwj[0][0] * jwj[1][1] - jwj[0][1] * jwj[1][0];
    let inv = [[jwj[1][1] / det, -jwj[0][1] / det], [-jwj[1][0] / det, jwj[0][0] / det]];
    let mut cov = [[0.0; 2]; 2];
    for r in 0..2 {
        for s in 0..2 {
            cov[r][s] = (0..2)
                .map(|i| (0..2).map(|k| inv[r][i] * jw2j[i][k] * inv[k][s]).sum::<f64>())
                .sum();
        }
    }
    Ok(FirstOrderFit {
        gain: (c.exp() / 2.0).sqrt(),
        break_rad_s: a_fit,
        gain_rel_std: cov[0][0].sqrt() / 2.0,
        break_rel_std: cov[1][1].sqrt(),
        rms_error_db: 10.0 / std::f64::consts::LN_10 * (ss / wsum).sqrt(),
        n_bins: pts.len(),
    })
}

/// A second-order fit `K (s + z) / ((s + p1)(s + p2))` (the UH-60 collective form).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct SecondOrderFit {
    /// Gain K.
    pub gain: f64,
    /// Zero z, rad/s.
    pub zero_rad_s: f64,
    /// Poles p1 <= p2, rad/s.
    pub poles_rad_s: (f64, f64),
    /// Relative standard errors of (K, z, p1, p2) from the linearized least squares.
    pub rel_std: (f64, f64, f64, f64),
    /// Weighted RMS of the log residual, dB.
    pub rms_error_db: f64,
    /// Bins used.
    pub n_bins: usize,
}

/// Fits `P(f) = 2 K^2 (omega^2 + z^2) / ((omega^2 + p1^2)(omega^2 + p2^2))` over
/// `[f_lo, f_hi]` Hz by weighted least squares on `ln P` (weights `1 / f`), `ln K` in closed
/// form and Nelder-Mead in `(ln z, ln p1, ln p2)` from `start` (rad/s). Standard errors as
/// for [`fit_first_order`] (numerical Jacobian).
pub fn fit_second_order(
    psd: &Spectrum,
    f_lo_hz: f64,
    f_hi_hz: f64,
    start: (f64, f64, f64),
) -> Result<SecondOrderFit> {
    let pts = band_points(psd, f_lo_hz, f_hi_hz);
    if pts.len() < 5 {
        return Err(CetiError::Mismatch(format!("only {} PSD bins in the band", pts.len())));
    }
    for v in [start.0, start.1, start.2] {
        crate::error::positive("start (rad/s)", v)?;
    }
    let wsum: f64 = pts.iter().map(|p| p.2).sum();
    let shape = |th: &[f64; 3], w: f64| {
        let (z2, a2, b2) = ((2.0 * th[0]).exp(), (2.0 * th[1]).exp(), (2.0 * th[2]).exp());
        (w * w + z2).ln() - (w * w + a2).ln() - (w * w + b2).ln()
    };
    let eval = |th: &[f64; 3]| -> (f64, f64) {
        let c = pts.iter().map(|(w, lp, wt)| wt * (lp - shape(th, *w))).sum::<f64>() / wsum;
        let ss = pts.iter().map(|(w, lp, wt)| wt * (lp - c - shape(th, *w)).powi(2)).sum::<f64>();
        (c, ss)
    };
    // Nelder-Mead on 3 parameters
    let x0 = [start.0.ln(), start.1.ln(), start.2.ln()];
    let mut simplex: Vec<[f64; 3]> = vec![x0];
    for i in 0..3 {
        let mut x = x0;
        x[i] += 0.3;
        simplex.push(x);
    }
    let mut f: Vec<f64> = simplex.iter().map(|x| eval(x).1).collect();
    for _ in 0..4000 {
        let mut idx: Vec<usize> = (0..4).collect();
        idx.sort_by(|&a, &b| f[a].total_cmp(&f[b]));
        simplex = idx.iter().map(|&i| simplex[i]).collect();
        f = idx.iter().map(|&i| f[i]).collect();
        if (f[3] - f[0]).abs() <= 1e-14 * f[0].abs().max(1e-300) {
            break;
        }
        let centroid: [f64; 3] =
            std::array::from_fn(|k| (simplex[0][k] + simplex[1][k] + simplex[2][k]) / 3.0);
        let along = |t: f64| -> [f64; 3] {
            std::array::from_fn(|k| centroid[k] + t * (simplex[3][k] - centroid[k]))
        };
        let xr = along(-1.0);
        let fr = eval(&xr).1;
        if fr < f[0] {
            let xe = along(-2.0);
            let fe = eval(&xe).1;
            if fe < fr { (simplex[3], f[3]) = (xe, fe) } else { (simplex[3], f[3]) = (xr, fr) }
        } else if fr < f[2] {
            (simplex[3], f[3]) = (xr, fr);
        } else {
            let xc = along(0.5);
            let fc = eval(&xc).1;
            if fc < f[3] {
                (simplex[3], f[3]) = (xc, fc);
            } else {
                for i in 1..4 {
                    simplex[i] = std::array::from_fn(|k| {
                        simplex[0][k] + 0.5 * (simplex[i][k] - simplex[0][k])
                    });
                    f[i] = eval(&simplex[i]).1;
                }
            }
        }
    }
    let best = (0..4).min_by(|&a, &b| f[a].total_cmp(&f[b])).unwrap();
    let th = simplex[best];
    let (c, ss) = eval(&th);
    // linearized covariance of (c, th0, th1, th2), numerical Jacobian of the residual
    let var_bin = 2.0 * 1.056 / psd.n_segments as f64;
    let h = 1e-6;
    let mut jwj = [[0.0; 4]; 4];
    let mut jw2j = [[0.0; 4]; 4];
    for (w, _, wt) in &pts {
        let mut j = [-1.0, 0.0, 0.0, 0.0];
        for k in 0..3 {
            let mut tp = th;
            tp[k] += h;
            let mut tm = th;
            tm[k] -= h;
            j[k + 1] = -(shape(&tp, *w) - shape(&tm, *w)) / (2.0 * h);
        }
        for r in 0..4 {
            for s in 0..4 {
                jwj[r][s] += wt * j[r] * j[s];
                jw2j[r][s] += wt * wt * j[r] * j[s] * var_bin;
            }
        }
    }
    let jm = turb_lti_sim::Matrix::from_fn(4, 4, |r, s| jwj[r][s]);
    let inv = turb_lti_sim::matrix::solve(
        &jm,
        &turb_lti_sim::Matrix::identity(4, 4),
        "normal matrix of the fit",
    )?;
    let mid = turb_lti_sim::Matrix::from_fn(4, 4, |r, s| jw2j[r][s]);
    let cov = &(&inv * &mid) * &inv;
    let (p1, p2) = (th[1].exp(), th[2].exp());
    let ((p1, s1), (p2, s2)) = if p1 <= p2 {
        ((p1, cov[(2, 2)]), (p2, cov[(3, 3)]))
    } else {
        ((p2, cov[(3, 3)]), (p1, cov[(2, 2)]))
    };
    Ok(SecondOrderFit {
        gain: (c.exp() / 2.0).sqrt(),
        zero_rad_s: th[0].exp(),
        poles_rad_s: (p1, p2),
        rel_std: (cov[(0, 0)].sqrt() / 2.0, cov[(1, 1)].sqrt(), s1.sqrt(), s2.sqrt()),
        rms_error_db: 10.0 / std::f64::consts::LN_10 * (ss / wsum).sqrt(),
        n_bins: pts.len(),
    })
}
