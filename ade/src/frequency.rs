//! The frequency-domain ADE: the static gust mapping `x_t = M delta` whose body-output
//! responses best match those of the CETI controls over a band (`docs/ceti-ade.md`
//! section 4a), beside the static pseudo-inverse of [`crate::AdeMapping`].
//!
//! The static fit matches state derivatives, `Bt M ~ B_CETI`, row by row in mixed units;
//! rows of fast rotor states dominate it. This fit matches what the experiment compares: the
//! responses of the vehicle's outputs `y` (the body velocities and rates of a preset). With
//! `G_d(jw) = C (jw I - A)^-1 B + D` (controls to outputs) and `G_g(jw) = C (jw I - A)^-1 Bt`
//! (gusts to outputs) of the vehicle as given (closed loop in the experiment), the error of
//! output `i` driven by CETI channel `j` is `e_ij(w) = [G_g(jw) m_j - G_d(jw) e_j]_i`, and
//! `M` minimizes the CETI-weighted error variance of every output relative to its CETI
//! response variance:
//!
//! ```text
//! J(M) = sum_i  (1 / s_i^2)  sum_j  integral_band  Phi_j(w) |e_ij(w)|^2 dw,
//! s_i^2 = sum_j integral_band Phi_j(w) |G_d,ij(jw)|^2 dw,
//! ```
//!
//! `Phi_j(w) = |H_j(jw)|^2` the PSD of CETI channel `j` (its transfer function under
//! unit-intensity noise). The weighting makes units irrelevant: `Phi_j` carries control
//! unit^2, so each term is in output unit^2 and `1 / s_i^2` removes it; a change of gust
//! units rescales the rows of `M` and leaves the gust histories, the responses and `J`
//! unchanged. The integral is the trapezoid rule on a logarithmic grid of
//! [`FrequencyAdeOptions::points_per_decade`] points per decade (`dw` the linear widths).
//!
//! `J` separates by column: `m_j` is the real least-squares solution of the stacked real
//! and imaginary parts `sqrt(Phi_j dw_k) [Re; Im] (W G_g(jw_k)) m_j = sqrt(Phi_j dw_k) [Re;
//! Im] (W G_d(jw_k) e_j)`, `W = diag(1 / s_i)`, solved by [`crate::pseudo_inverse`] (SVD).
//! The per-output residual `r_i = sqrt(sum_j int Phi_j |e_ij|^2 dw) / s_i` and the total
//! `sqrt(J / p)` (p outputs the controls reach) are reported for any mapping by
//! [`response_fit`], so the static and the frequency-domain ADE are judged alike. An output
//! the CETI does not reach (`s_i` zero or round-off: at most [`REACHED_FRACTION`] of the
//! largest `s_k` in the same unit) gets weight 0 and no residual; weighting it by `1 / s_i`
//! would fit round-off.

use crate::{AdeError, PseudoInverse, Result, pseudo_inverse};
use turb_lti_sim::{Matrix, TransferFunction, c64};
use turb_names::{InvalidParameter, Params};
use turb_vehicles::LinearVehicle;

/// The band and grid of the frequency-domain ADE.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct FrequencyAdeOptions {
    /// Lowest frequency of the band, rad/s (finite, > 0; default 0.1).
    pub low_rad_s: f64,
    /// Highest frequency of the band, rad/s (finite, > `low_rad_s`; default 10).
    pub high_rad_s: f64,
    /// Grid points per decade, logarithmically spaced (1 to 10000; default 50); the grid
    /// holds both band edges.
    pub points_per_decade: usize,
}

impl Default for FrequencyAdeOptions {
    fn default() -> Self {
        Self { low_rad_s: 0.1, high_rad_s: 10.0, points_per_decade: 50 }
    }
}

/// A checked band: the grid `w_k` (rad/s) and the trapezoid widths `dw_k` (rad/s).
#[derive(Debug, Clone, PartialEq)]
pub struct ValidFrequencyAde {
    /// The grid frequencies, rad/s, ascending, first and last the band edges.
    pub omega_rad_s: Vec<f64>,
    /// The trapezoid weight of each grid point, rad/s (summing to the band width).
    pub width_rad_s: Vec<f64>,
}

impl Params for FrequencyAdeOptions {
    type Valid = ValidFrequencyAde;
    type Error = AdeError;

    fn check(&self) -> Result<ValidFrequencyAde> {
        let low = turb_names::positive("band_low_rad_s", self.low_rad_s)?;
        let high = turb_names::finite("band_high_rad_s", self.high_rad_s)?;
        if high <= low {
            return Err(InvalidParameter::new("band_high_rad_s", format!("> {low}"), high).into());
        }
        let ppd = self.points_per_decade;
        if !(1..=10_000).contains(&ppd) {
            return Err(InvalidParameter::new("points_per_decade", "1 to 10000", ppd).into());
        }
        let decades = (high / low).log10();
        let intervals = ((decades * ppd as f64).ceil() as usize).max(1);
        let omega: Vec<f64> = (0..=intervals)
            .map(|k| low * 10f64.powf(decades * k as f64 / intervals as f64))
            .collect();
        let last = omega.len() - 1;
        let width = (0..=last)
            .map(|k| (omega[(k + 1).min(last)] - omega[k.saturating_sub(1)]) / 2.0)
            .collect();
        Ok(ValidFrequencyAde { omega_rad_s: omega, width_rad_s: width })
    }
}

/// How well a gust mapping reproduces the CETI's output responses over the band.
#[derive(Debug, Clone, PartialEq)]
pub struct ResponseFit {
    /// The vehicle's output names (`u v w p q r` for a preset).
    pub outputs: Vec<String>,
    /// The RMS of output `i` under the CETI from the band's frequencies alone, in the
    /// output's unit: `s_i / sqrt(pi)` (a two-sided unit-intensity PSD integrated over
    /// `+-band` and divided by `2 pi`).
    pub ceti_rms: Vec<f64>,
    /// `r_i`: the RMS error of output `i` relative to `s_i` (`None` for an output the CETI
    /// does not reach, [`REACHED_FRACTION`]).
    pub row_residuals: Vec<Option<f64>>,
    /// `sqrt(J / p)`: the relative error over the outputs the CETI reaches.
    pub residual: f64,
}

/// The frequency-domain ADE mapping with its fit.
#[derive(Debug, Clone, PartialEq)]
pub struct FrequencyAde {
    /// `M` (6 x m): gusts `u v w p q r` per control channel, in the vehicle's gust units per
    /// control unit.
    pub mapping: Matrix,
    /// The least-squares problem of each control column (rank, singular values, tolerance).
    pub columns: Vec<PseudoInverse>,
    /// The fit of `M` over the band.
    pub fit: ResponseFit,
}

/// The output responses of a vehicle over the grid: `G_d` (p x m) and `G_g` (p x 6) per
/// frequency, and the CETI PSD `Phi_j(w_k)` of every channel.
struct Responses {
    controls: Vec<faer::Mat<c64>>,
    gusts: Vec<faer::Mat<c64>>,
    psd: Vec<Vec<f64>>,
    /// `s_i^2` of every output ([`ceti_variance`]).
    variance: Vec<f64>,
}

fn responses(
    vehicle: &LinearVehicle,
    ceti: &[Option<TransferFunction>],
    band: &ValidFrequencyAde,
) -> Result<Responses> {
    let m = vehicle.n_inputs();
    if ceti.len() != m {
        return Err(AdeError::Mismatch(format!(
            "{} CETI channels for a vehicle with {m} controls ({})",
            ceti.len(),
            vehicle.input_names().join(", ")
        )));
    }
    let w = &band.omega_rad_s;
    let controls = vehicle.system().freq_response(w)?;
    let gusts = vehicle.gust_system()?.freq_response(w)?;
    let psd = ceti.iter().map(|tf| match tf {
        Some(tf) => tf.freq_response(w).iter().map(|h| h.norm_sqr()).collect(),
        None => vec![0.0; w.len()],
    });
    let mut r = Responses { controls, gusts, psd: psd.collect(), variance: Vec::new() };
    r.variance = ceti_variance(&r, band);
    Ok(r)
}

/// The share of the largest CETI response among the outputs of the same unit below which an
/// output counts as not reached (its response is round-off: the lateral axes of a
/// longitudinal-only CETI on a symmetric vehicle), as the fidelity study's excited axes.
pub const REACHED_FRACTION: f64 = 1e-6;

/// Whether the CETI reaches each output: `s_i > REACHED_FRACTION * max s_k` over the
/// outputs `k` in the same unit as `i` (so no two units are compared).
pub(crate) fn reached(variance: &[f64], vehicle: &LinearVehicle) -> Vec<bool> {
    let units: Vec<&str> = vehicle.outputs().iter().map(|(_, u)| u.as_str()).collect();
    (0..variance.len())
        .map(|i| {
            let largest = (0..variance.len())
                .filter(|&k| units[k] == units[i])
                .map(|k| variance[k].sqrt())
                .fold(0.0, f64::max);
            variance[i] > 0.0 && variance[i].sqrt() > REACHED_FRACTION * largest
        })
        .collect()
}

/// `s_i^2` of every output: `sum_j int Phi_j |G_d,ij|^2 dw`.
fn ceti_variance(r: &Responses, band: &ValidFrequencyAde) -> Vec<f64> {
    let (p, m) = (r.controls[0].nrows(), r.controls[0].ncols());
    (0..p)
        .map(|i| {
            (0..band.omega_rad_s.len())
                .map(|k| {
                    let g = &r.controls[k];
                    (0..m).map(|j| r.psd[j][k] * g[(i, j)].norm_sqr()).sum::<f64>()
                        * band.width_rad_s[k]
                })
                .sum()
        })
        .collect()
}

/// The fit of any gust mapping `mapping` (6 x m; `ceti` as for [`frequency_ade`]) over the band, in the metric the
/// frequency-domain ADE minimizes (module docs): the static pseudo-inverse and
/// [`frequency_ade`] judged alike.
pub fn response_fit(
    vehicle: &LinearVehicle,
    ceti: &[Option<TransferFunction>],
    mapping: &Matrix,
    band: &ValidFrequencyAde,
) -> Result<ResponseFit> {
    if (mapping.nrows(), mapping.ncols()) != (6, vehicle.n_inputs()) {
        return Err(AdeError::Mismatch(format!(
            "the gust mapping is {} x {}, the vehicle needs 6 x {}",
            mapping.nrows(),
            mapping.ncols(),
            vehicle.n_inputs()
        )));
    }
    let r = responses(vehicle, ceti, band)?;
    Ok(fit_of(&r, mapping, band, vehicle))
}

fn fit_of(
    r: &Responses,
    mapping: &Matrix,
    band: &ValidFrequencyAde,
    vehicle: &LinearVehicle,
) -> ResponseFit {
    let variance = &r.variance;
    let (p, m) = (variance.len(), mapping.ncols());
    let error: Vec<f64> = (0..p)
        .map(|i| {
            let mut sum = 0.0;
            for (k, dw) in band.width_rad_s.iter().enumerate() {
                let (gd, gg) = (&r.controls[k], &r.gusts[k]);
                for j in 0..m {
                    let mut e = -gd[(i, j)];
                    for g in 0..6 {
                        e += gg[(i, g)] * mapping[(g, j)];
                    }
                    sum += r.psd[j][k] * e.norm_sqr() * dw;
                }
            }
            sum
        })
        .collect();
    let on = reached(variance, vehicle);
    let reached: Vec<usize> = (0..p).filter(|&i| on[i]).collect();
    let j: f64 = reached.iter().map(|&i| error[i] / variance[i]).sum();
    ResponseFit {
        outputs: vehicle.output_names().iter().map(|s| s.to_string()).collect(),
        ceti_rms: variance.iter().map(|v| (v / std::f64::consts::PI).sqrt()).collect(),
        row_residuals: (0..p).map(|i| on[i].then(|| (error[i] / variance[i]).sqrt())).collect(),
        residual: if reached.is_empty() { 0.0 } else { (j / reached.len() as f64).sqrt() },
    }
}

/// The frequency-domain ADE of a vehicle (as given: closed loop in the experiment) driven
/// by the CETI channels `ceti` (one per vehicle control: the channel's transfer function
/// under unit-intensity noise, or `None` for a control held at zero, whose column of `M` is
/// then zero), over `band` (module docs).
pub fn frequency_ade(
    vehicle: &LinearVehicle,
    ceti: &[Option<TransferFunction>],
    band: &ValidFrequencyAde,
) -> Result<FrequencyAde> {
    let r = responses(vehicle, ceti, band)?;
    let variance = &r.variance;
    let on = reached(variance, vehicle);
    let weight: Vec<f64> =
        (0..variance.len()).map(|i| if on[i] { 1.0 / variance[i].sqrt() } else { 0.0 }).collect();
    let (p, m, nk) = (variance.len(), vehicle.n_inputs(), band.omega_rad_s.len());
    let mut mapping = Matrix::zeros(6, m);
    let mut columns = Vec::with_capacity(m);
    for j in 0..m {
        // row (k p + i) 2 + part: frequency k, output i, real (0) or imaginary (1) part
        let scale = |k: usize, i: usize| (r.psd[j][k] * band.width_rad_s[k]).sqrt() * weight[i];
        let split = |z: c64, part: usize| if part == 0 { z.re } else { z.im };
        let lhs = Matrix::from_fn(2 * p * nk, 6, |row_index, g| {
            let (part, ki) = (row_index % 2, row_index / 2);
            let (k, i) = (ki / p, ki % p);
            scale(k, i) * split(r.gusts[k][(i, g)], part)
        });
        let rhs: Vec<f64> = (0..2 * p * nk)
            .map(|row_index| {
                let (part, ki) = (row_index % 2, row_index / 2);
                let (k, i) = (ki / p, ki % p);
                scale(k, i) * split(r.controls[k][(i, j)], part)
            })
            .collect();
        let pinv = pseudo_inverse(&lhs, None)?;
        for g in 0..6 {
            mapping[(g, j)] = (0..rhs.len()).map(|q| pinv.matrix[(g, q)] * rhs[q]).sum();
        }
        columns.push(pinv);
    }
    let fit = fit_of(&r, &mapping, band, vehicle);
    Ok(FrequencyAde { mapping, columns, fit })
}
