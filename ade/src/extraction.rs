//! CETI extraction on the vehicle a CETI drives, in the frequency domain
//! (`docs/ceti-ade.md` section 6a): the control inputs whose body-output response best
//! matches the vehicle's response to a theoretical turbulence, as spectra, and the thesis's
//! CETI form fitted to them.
//!
//! With `G_d(jw)` (controls to outputs) and `G_g(jw)` (gusts to outputs) of the vehicle as
//! flown, the controls that best reproduce the gust response at each frequency are
//! `delta = T(jw) x_g`, `T = (W G_d)^+ (W G_g)` (complex least squares, `W = diag(1 / s_i)`,
//! `s_i` the RMS of output `i`'s turbulence response over the band, so units do not enter).
//! The turbulence is given by its shaping `x_g = F(jw) n`: `n` independent noises of unit
//! two-sided PSD, `F` (6 gust axes by the noises) their response, so the gusts' PSD matrix
//! is `F F^H`. Axes may share a noise: the MIL-F-8785C `q_g` and `r_g` are `w_g` and `v_g`
//! through the rate filters, so `w_g q_g` and `v_g r_g` are correlated, and their responses
//! add as complex numbers before squaring. With `T_n = T F` the controls have the PSD matrix
//! `T_n T_n^H`; its diagonal, `S_j(w) = sum_c |T_n,jc|^2`, is the extracted CETI spectrum of
//! channel `j` under the unit-intensity convention of `turb_ceti` (a channel `H_j` driven by
//! unit-intensity noise has `S_j = |H_j|^2`). The cross-spectra between channels are
//! dropped: the CETI form drives each channel by its own noise.
//!
//! [`output_psd_distance`] judges a CETI (published or extracted) by the distance of the
//! output PSDs it drives, `sum_j |G_d,ij|^2 |H_j|^2`, from the turbulence's, `sum_c
//! |(G_g F)_ic|^2`, over the band: in dB, per output.

use crate::frequency::ValidFrequencyAde;
use crate::{AdeError, Result};
use turb_lti_sim::{TransferFunction, c64};
use turb_vehicles::LinearVehicle;

/// The extracted control spectra of a vehicle.
#[derive(Debug, Clone, PartialEq)]
pub struct ExtractedSpectra {
    /// Frequencies, rad/s.
    pub omega_rad_s: Vec<f64>,
    /// Per vehicle input (in its order), the two-sided PSD `S_j(w)` at each frequency,
    /// (input unit)^2 per unit intensity.
    pub psd: Vec<Vec<f64>>,
}

impl ExtractedSpectra {
    /// Input `j`'s spectrum as a one-sided PSD per Hz (`2 S_j`), the form
    /// [`turb_ceti::fit_first_order`] and [`turb_ceti::fit_second_order`] fit.
    pub fn one_sided_per_hz(&self, j: usize) -> turb_analysis::Spectrum {
        turb_analysis::Spectrum {
            frequency_hz: self
                .omega_rad_s
                .iter()
                .map(|w| w / (2.0 * std::f64::consts::PI))
                .collect(),
            values: self.psd[j].iter().map(|s| 2.0 * s).collect(),
            n_segments: 0,
        }
    }
}

/// The turbulence's shaping at `w` rad/s: per independent noise of unit two-sided PSD, the
/// response of the six gust axes (`u v w p q r`, the vehicle's gust units) to it.
pub type GustShape<'a> = &'a dyn Fn(f64) -> Vec<[c64; 6]>;

/// The frequency responses and the output weights of the extraction.
struct Responses {
    controls: Vec<faer::Mat<c64>>,
    gusts: Vec<faer::Mat<c64>>,
    weight: Vec<f64>,
}

/// One complex matrix per frequency.
type FrequencyResponses = Vec<faer::Mat<c64>>;

/// The control and gust responses (`G_d` and `G_g F`) at the frequencies `w`, rad/s.
fn responses_at(
    v: &LinearVehicle,
    gust: GustShape,
    w: &[f64],
) -> Result<(FrequencyResponses, FrequencyResponses)> {
    let controls = v.system().freq_response(w)?;
    let axes = v.gust_system()?.freq_response(w)?;
    let p = v.n_outputs();
    // the outputs' response to each noise of the shaping: G_g F
    let gusts: Vec<faer::Mat<c64>> = axes
        .iter()
        .zip(w)
        .map(|(g, &wk)| {
            let shape = gust(wk);
            faer::Mat::from_fn(p, shape.len(), |i, c| {
                (0..6).map(|a| g[(i, a)] * shape[c][a]).sum::<c64>()
            })
        })
        .collect();
    Ok((controls, gusts))
}

fn responses(v: &LinearVehicle, gust: GustShape, band: &ValidFrequencyAde) -> Result<Responses> {
    let w = &band.omega_rad_s;
    let (controls, gusts) = responses_at(v, gust, w)?;
    let p = v.n_outputs();
    let variance: Vec<f64> = (0..p)
        .map(|i| {
            (0..w.len())
                .map(|k| {
                    (0..gusts[k].ncols()).map(|c| gusts[k][(i, c)].norm_sqr()).sum::<f64>()
                        * band.width_rad_s[k]
                })
                .sum()
        })
        .collect();
    // outputs the turbulence does not reach (round-off, the rule of the frequency-domain
    // ADE: compared within a unit) get no weight
    let on = crate::frequency::reached(&variance, v);
    if !on.iter().any(|&x| x) || variance.iter().any(|s| !s.is_finite()) {
        return Err(AdeError::Mismatch("the turbulence reaches no output in the band".into()));
    }
    let weight = (0..p).map(|i| if on[i] { 1.0 / variance[i].sqrt() } else { 0.0 }).collect();
    Ok(Responses { controls, gusts, weight })
}

/// The controls that best reproduce the gust response at grid point `k` (`w` rad/s), per
/// noise of the shaping: `T_n = (W G_d)^+ (W G_g F)`, inputs by noises.
fn control_map(r: &Responses, k: usize, w: f64) -> Result<faer::Mat<c64>> {
    use faer::linalg::solvers::Solve;
    let (p, m) = (r.controls[k].nrows(), r.controls[k].ncols());
    let wd = faer::Mat::from_fn(p, m, |i, j| r.controls[k][(i, j)] * r.weight[i]);
    let noises = r.gusts[k].ncols();
    let wg = faer::Mat::from_fn(p, noises, |i, c| r.gusts[k][(i, c)] * r.weight[i]);
    // normal equations of the complex least squares: (Wd^H Wd) T = Wd^H Wg
    let normal = wd.adjoint() * &wd;
    let rhs = wd.adjoint() * &wg;
    let t = normal.partial_piv_lu().solve(&rhs);
    if t.col_iter().any(|c| c.iter().any(|z| !(z.re.is_finite() && z.im.is_finite()))) {
        return Err(AdeError::Mismatch(format!(
            "the control response is singular at {w} rad/s: the controls cannot be told apart"
        )));
    }
    Ok(t)
}

/// The extracted control spectra of `vehicle` (as flown) in the turbulence of shaping
/// `gust` over `band` (module docs). An error when the weighted control response is
/// singular at a frequency (the controls cannot be told apart there).
pub fn extract_control_spectra(
    vehicle: &LinearVehicle,
    gust: GustShape,
    band: &ValidFrequencyAde,
) -> Result<ExtractedSpectra> {
    let r = responses(vehicle, gust, band)?;
    let mut psd = vec![vec![0.0; band.omega_rad_s.len()]; vehicle.n_inputs()];
    for (k, &w) in band.omega_rad_s.iter().enumerate() {
        let t = control_map(&r, k, w)?;
        for (j, row) in psd.iter_mut().enumerate() {
            row[k] = (0..t.ncols()).map(|c| t[(j, c)].norm_sqr()).sum();
        }
    }
    Ok(ExtractedSpectra { omega_rad_s: band.omega_rad_s.clone(), psd })
}

/// The extracted controls per noise of the shaping, `T_n(jw) = (W G_d)^+ (W G_g F)`
/// (inputs by noises), at each frequency of `omega_rad_s`, with the output weights `W` of
/// `band` (so that a finer or wider grid gives the same map where the two meet): the
/// controls with their cross-spectra, `T_n T_n^H`, that [`ExtractionLimits::correlated`]
/// judges, ready for a synthesis (`turb_filters::shaped`).
pub fn extraction_maps(
    vehicle: &LinearVehicle,
    gust: GustShape,
    band: &ValidFrequencyAde,
    omega_rad_s: &[f64],
) -> Result<Vec<faer::Mat<c64>>> {
    let weight = responses(vehicle, gust, band)?.weight;
    let (controls, gusts) = responses_at(vehicle, gust, omega_rad_s)?;
    let r = Responses { controls, gusts, weight };
    omega_rad_s.iter().enumerate().map(|(k, &w)| control_map(&r, k, w)).collect()
}

/// How far the output PSDs a CETI drives lie from the turbulence's, per output, dB.
#[derive(Debug, Clone, PartialEq)]
pub struct PsdDistance {
    /// The vehicle's output names.
    pub outputs: Vec<String>,
    /// `10 log10(int S_ceti / int S_turbulence)` over the band: the power ratio.
    pub power_ratio_db: Vec<f64>,
    /// The RMS over the grid points of `10 log10(S_ceti / S_turbulence)`: the shape error.
    pub rms_db: Vec<f64>,
}

/// The distance of the outputs driven by the CETI channels `ceti` (one per vehicle input,
/// `None` for a held input) from the outputs driven by the turbulence `gust`, over `band`.
/// Outputs the turbulence does not reach are left out.
pub fn output_psd_distance(
    vehicle: &LinearVehicle,
    ceti: &[Option<TransferFunction>],
    gust: GustShape,
    band: &ValidFrequencyAde,
) -> Result<PsdDistance> {
    if ceti.len() != vehicle.n_inputs() {
        return Err(AdeError::Mismatch(format!(
            "{} CETI channels for a vehicle with {} controls",
            ceti.len(),
            vehicle.n_inputs()
        )));
    }
    let r = responses(vehicle, gust, band)?;
    let w = &band.omega_rad_s;
    let h: Vec<Vec<f64>> = ceti
        .iter()
        .map(|tf| match tf {
            Some(tf) => tf.freq_response(w).iter().map(|z| z.norm_sqr()).collect(),
            None => vec![0.0; w.len()],
        })
        .collect();
    distance(vehicle, &r, band, |i, k| {
        (0..ceti.len()).map(|j| r.controls[k][(i, j)].norm_sqr() * h[j][k]).sum()
    })
}

/// What no CETI of independent channels, and no CETI at all, can do better than: the
/// distances from the turbulence's outputs of the outputs driven by
#[derive(Debug, Clone, PartialEq)]
pub struct ExtractionLimits {
    /// the extracted controls with their cross-spectra, `delta = T_n n` (the least squares'
    /// own residual: what any control input misses);
    pub correlated: PsdDistance,
    /// independent channels of the extracted spectra `S_j` themselves (the cross-spectra
    /// dropped, no fitted form: what a perfect fit of any independent-channel form gives).
    pub independent: PsdDistance,
}

/// The [`ExtractionLimits`] of `vehicle` in the turbulence `gust` over `band`.
pub fn extraction_limits(
    vehicle: &LinearVehicle,
    gust: GustShape,
    band: &ValidFrequencyAde,
) -> Result<ExtractionLimits> {
    let r = responses(vehicle, gust, band)?;
    let maps: Vec<faer::Mat<c64>> = band
        .omega_rad_s
        .iter()
        .enumerate()
        .map(|(k, &w)| control_map(&r, k, w))
        .collect::<Result<_>>()?;
    let m = vehicle.n_inputs();
    let spectra = |j: usize, k: usize| -> f64 {
        (0..maps[k].ncols()).map(|c| maps[k][(j, c)].norm_sqr()).sum()
    };
    let correlated = distance(vehicle, &r, band, |i, k| {
        (0..maps[k].ncols())
            .map(|c| {
                (0..m).map(|j| r.controls[k][(i, j)] * maps[k][(j, c)]).sum::<c64>().norm_sqr()
            })
            .sum()
    })?;
    let independent = distance(vehicle, &r, band, |i, k| {
        (0..m).map(|j| r.controls[k][(i, j)].norm_sqr() * spectra(j, k)).sum()
    })?;
    Ok(ExtractionLimits { correlated, independent })
}

/// The distance of the outputs of PSD `driven(i, k)` (output `i`, grid point `k`) from the
/// turbulence's, over the outputs the turbulence reaches.
fn distance(
    vehicle: &LinearVehicle,
    r: &Responses,
    band: &ValidFrequencyAde,
    driven: impl Fn(usize, usize) -> f64,
) -> Result<PsdDistance> {
    let w = &band.omega_rad_s;
    let mut out =
        PsdDistance { outputs: Vec::new(), power_ratio_db: Vec::new(), rms_db: Vec::new() };
    for (i, (name, _)) in vehicle.outputs().iter().enumerate().filter(|(i, _)| r.weight[*i] > 0.0) {
        let (mut sc, mut st, mut sq) = (0.0, 0.0, 0.0);
        for k in 0..w.len() {
            let c = driven(i, k);
            let t: f64 = (0..r.gusts[k].ncols()).map(|c| r.gusts[k][(i, c)].norm_sqr()).sum();
            sc += c * band.width_rad_s[k];
            st += t * band.width_rad_s[k];
            sq += (10.0 * (c / t).log10()).powi(2);
        }
        let (power, rms) = (10.0 * (sc / st).log10(), (sq / w.len() as f64).sqrt());
        if !(power.is_finite() && rms.is_finite()) {
            return Err(AdeError::Mismatch(format!(
                "the CETI drives no power into output '{name}' at some frequency of the band, \
                 where the turbulence does: no distance in dB"
            )));
        }
        out.outputs.push(name.clone());
        out.power_ratio_db.push(power);
        out.rms_db.push(rms);
    }
    Ok(out)
}
