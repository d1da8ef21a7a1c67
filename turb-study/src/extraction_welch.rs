//! The simulated check of a CETI extraction (`docs/ceti-ade.md` section 6b): the vehicle
//! flown by the turbulence (the FFT method: the exact spectra and the `w q`, `v r`
//! cross-spectra the extraction assumed), by the extracted CETI, by the published one, and
//! by the extracted controls with their cross-spectra (synthesized from `T_n`,
//! [`turb_filters::shaped`]), `R` independent realizations each, and the Welch PSDs of the
//! body outputs `u v w p q r` set against each other over the band.
//!
//! Each flight starts at rest and runs a warm-up of five of the vehicle's slowest time
//! constants before the record of the scenario's length is kept, so the PSDs are those of
//! the stationary response. The turbulence is the start of an FFT record eight times as long
//! ([`FFT_LENGTH_FACTOR`]), so that it lacks no power the lowest bins see. Over the `M` Welch bins of the band, per output, the dB
//! difference of the two realization-mean PSDs is `D_k = 10 log10(S_ceti / S_turb)`. Where
//! the spectra are equal, each mean is its density times `chi2(nu) / nu` with `nu = R nu_1`
//! (`nu_1` from the Welch settings, [`turb_analysis::ValidWelch::psd_degrees_of_freedom`]),
//! so `D_k` has the standard deviation `sigma_D = (10 / ln 10) sqrt(2 psi'(nu / 2))`
//! (`psi'` the trigamma function, the variance of `ln chi2`). The bound on the band RMS of
//! `D` is `sigma_D sqrt(1 + 3 sqrt(2 / M_eff))`: the mean of `M_eff` independent squares
//! lies within three of its standard deviations, `M_eff` the bins' worth as independent ones
//! ([`turb_analysis::ValidWelch::independent_bins`], from the window's bin correlation, which
//! for the squares is an overestimate: the bound is on the safe side). The systematic part
//! of the RMS, `sqrt(RMS^2 - sigma_D^2)`, is given beside the analytic distance on the same
//! bins.

use crate::error::{Result, StudyError};
use crate::series::{GUST_CHANNELS, Signals};
use crate::summary::{ExtractionWelchRecord, MeanSe, WelchDistanceRecord};
use rayon::prelude::*;
use std::collections::BTreeMap;
use std::f64::consts::{LN_10, PI};
use turb_ade::{ValidFrequencyAde, output_psd_distance};
use turb_analysis::ValidWelch;
use turb_ceti::{NoiseConvention, ValidCeti};
use turb_filters::ValidGustConfig;
use turb_lti_sim::{NoiseSource, TransferFunction};
use turb_vehicles::LinearVehicle;

/// What the check flies and how it judges.
pub(crate) struct Flights<'a> {
    /// The turbulence, FFT method.
    pub turbulence: &'a ValidGustConfig,
    /// The published CETI (its noise and convention).
    pub published: &'a ValidCeti,
    /// The noise of the extracted CETI (unit intensity).
    pub extracted_noise: NoiseSource,
    /// The noise of the extracted controls with their cross-spectra.
    pub correlated_noise: NoiseSource,
    /// The extraction's grid (its output weights make the correlated controls' map).
    pub extraction_band: &'a ValidFrequencyAde,
    /// Independent realizations of each flight.
    pub realizations: usize,
    /// Samples kept per record.
    pub samples: usize,
    /// The scenario's Welch settings, checked for `samples`.
    pub welch: &'a ValidWelch,
    /// The band, Hz.
    pub band_hz: [f64; 2],
}

/// The fitted extracted and the published CETI, each by vehicle input (`None` held at 0).
type CetiPair<'a> = (&'a [Option<TransferFunction>], &'a [Option<TransferFunction>]);

/// The PSDs of one realization: per flight (turbulence, extracted, published, correlated)
/// and output.
type RunPsd = [[Vec<f64>; 6]; 4];

/// The band of the correlated controls' synthesis, rad/s: from the FFT grid's first
/// frequency to three times the check's upper edge, so that the lowest and highest Welch bins
/// of the band, which the window's main lobe couples to their neighbours (two bins, 0.3
/// rad/s at 4096 points and 100 Hz), see the controls' power there too.
const SYNTHESIS_BAND_RAD_S: [f64; 2] = [0.0, 30.0];

/// The extracted controls with their cross-spectra on an FFT grid: `T_n` at `w_k = k dw`
/// for `k` from `first`.
struct CorrelatedControls {
    dw: f64,
    first: usize,
    maps: Vec<faer::Mat<turb_lti_sim::c64>>,
    n_fft: usize,
}

impl CorrelatedControls {
    /// The map on the grid of `n_fft` points at `dt` over [`SYNTHESIS_BAND_RAD_S`] (above
    /// 0 Hz, below Nyquist).
    fn new(
        flown: &LinearVehicle,
        gust: turb_ade::extraction::GustShape,
        band: &ValidFrequencyAde,
        (n_fft, dt): (usize, f64),
    ) -> Result<Self> {
        let dw = 2.0 * PI / (n_fft as f64 * dt);
        let [lo, hi] = SYNTHESIS_BAND_RAD_S;
        let first = ((lo / dw).ceil() as usize).max(1);
        let last = ((hi / dw).floor() as usize).min(n_fft.div_ceil(2) - 1);
        let omega: Vec<f64> = (first..=last).map(|k| k as f64 * dw).collect();
        let maps = turb_ade::extraction_maps(flown, gust, band, &omega)?;
        Ok(CorrelatedControls { dw, first, maps, n_fft })
    }

    /// Realization `r` of the controls (every input of `flown`, `n` samples at `dt`).
    fn record(
        &self,
        flown: &LinearVehicle,
        noise: NoiseSource,
        (n, dt, r): (usize, f64, u64),
    ) -> Result<Signals> {
        let noises = self.maps.first().map_or(0, |m| m.ncols());
        let mut rngs: Vec<_> = (0..noises as u64).map(|c| noise.channel(r, c)).collect();
        let shape = |w: f64| {
            let k = (w / self.dw).round() as usize;
            let t = self.maps.get(k.checked_sub(self.first)?)?;
            Some((0..t.nrows()).map(|i| (0..t.ncols()).map(|c| t[(i, c)]).collect()).collect())
        };
        let x = turb_filters::shaped::synthesize_shaped(
            &shape,
            flown.n_inputs(),
            (n, self.n_fft),
            dt,
            &mut rngs,
        )?;
        let (names, units): (Vec<String>, Vec<String>) = flown.inputs().iter().cloned().unzip();
        Ok(Signals::from_channels(dt, names, units, x)?)
    }
}

/// The check at one level; `gust` the shaping the extraction used (for the analytic
/// distances on the Welch bins).
pub(crate) fn welch_check(
    flown: &LinearVehicle,
    ceti: CetiPair,
    gust: turb_ade::extraction::GustShape,
    f: &Flights,
) -> Result<ExtractionWelchRecord> {
    let warmup_s = 5.0 * turb_vehicles::time_constants(flown)?.slowest_s;
    let dt = f.turbulence.config().dt;
    let warmup = (warmup_s / dt).ceil() as usize;
    let n_fft = (f.samples + warmup).next_power_of_two();
    let correlated = CorrelatedControls::new(flown, gust, f.extraction_band, (n_fft, dt))?;
    let runs: Vec<RunPsd> = (0..f.realizations as u64)
        .into_par_iter()
        .map(|r| flights(flown, (ceti, &correlated), f, (warmup, r)))
        .collect::<Result<_>>()?;
    let freq = f.welch.frequencies_hz();
    let bins: Vec<usize> =
        (1..freq.len()).filter(|&k| freq[k] >= f.band_hz[0] && freq[k] <= f.band_hz[1]).collect();
    if bins.len() < 2 {
        return Err(StudyError::Invalid(format!(
            "the band {:?} Hz holds {} Welch bins: a longer nperseg resolves it",
            f.band_hz,
            bins.len()
        )));
    }
    let per_record = f.welch.psd_degrees_of_freedom().ok_or_else(|| {
        StudyError::Invalid("the Welch bound needs the mean average of segments".into())
    })?;
    let nu = f.realizations as f64 * per_record;
    let sigma_db = 10.0 / LN_10 * (2.0 * turb_analysis::trigamma(nu / 2.0)).sqrt();
    let independent = f.welch.independent_bins(bins.len());
    let allowed = sigma_db * (1.0 + 3.0 * (2.0 / independent).sqrt()).sqrt();
    let grid = welch_grid(&freq, &bins);
    let limits = turb_ade::extraction_limits(flown, gust, &grid)?;
    let judge = |which: usize, analytic: &turb_ade::PsdDistance| -> Result<_> {
        let mut out = BTreeMap::new();
        for (a, axis) in GUST_CHANNELS.iter().enumerate() {
            let Some(i) = analytic.outputs.iter().position(|o| o == axis) else { continue };
            let d = distance(&runs, (which, a), &bins, (sigma_db, allowed))?;
            out.insert(
                axis.to_string(),
                WelchDistanceRecord {
                    analytic_rms_db: analytic.rms_db[i],
                    analytic_power_ratio_db: analytic.power_ratio_db[i],
                    correlated_rms_db: limits.correlated.rms_db[i],
                    independent_rms_db: limits.independent.rms_db[i],
                    ..d
                },
            );
        }
        Ok(out)
    };
    Ok(ExtractionWelchRecord {
        realizations: f.realizations,
        segments: f.welch.n_segments(),
        warmup_s: warmup as f64 * dt,
        bins: bins.len(),
        independent_bins: independent,
        degrees_of_freedom: nu,
        bin_sigma_db: sigma_db,
        allowed_rms_db: allowed,
        extracted: judge(1, &output_psd_distance(flown, ceti.0, gust, &grid)?)?,
        published: judge(2, &output_psd_distance(flown, ceti.1, gust, &grid)?)?,
        correlated: judge(3, &limits.correlated)?,
    })
}

/// The Welch bins as a frequency grid, each of the bin width (rad/s).
fn welch_grid(freq: &[f64], bins: &[usize]) -> ValidFrequencyAde {
    let width = 2.0 * PI * (freq[1] - freq[0]);
    ValidFrequencyAde {
        omega_rad_s: bins.iter().map(|&k| 2.0 * PI * freq[k]).collect(),
        width_rad_s: vec![width; bins.len()],
    }
}

/// Flight `which` (1 extracted, 2 published) against the turbulence's (0), output `a`.
fn distance(
    runs: &[RunPsd],
    (which, a): (usize, usize),
    bins: &[usize],
    (sigma_db, allowed_rms_db): (f64, f64),
) -> Result<WelchDistanceRecord> {
    let mean_at = |flight: usize, k: usize| {
        runs.iter().map(|r| r[flight][a][k]).sum::<f64>() / runs.len() as f64
    };
    let squares: f64 =
        bins.iter().map(|&k| (10.0 * (mean_at(which, k) / mean_at(0, k)).log10()).powi(2)).sum();
    let rms_db = (squares / bins.len() as f64).sqrt();
    // the band power: the ratio of the realization means, its standard error by the delta
    // method (the two flights independent): var ln(mean X / mean Y) = cv_X^2 + cv_Y^2, cv the
    // relative standard error of each mean (the mean of per-realization log ratios would be
    // biased by half the difference of their relative variances)
    let band = |flight: usize| -> Result<(f64, f64)> {
        let x: Vec<f64> =
            runs.iter().map(|r| bins.iter().map(|&k| r[flight][a][k]).sum()).collect();
        let m = MeanSe::of(&x)?;
        Ok((m.mean, (m.standard_error / m.mean).powi(2)))
    };
    let ((x, cv2_x), (y, cv2_y)) = (band(which)?, band(0)?);
    let db = 10.0 / LN_10;
    let power_ratio_db = MeanSe {
        mean: db * (x / y).ln(),
        standard_error: db * (cv2_x + cv2_y).sqrt(),
        standard_deviation: db * ((cv2_x + cv2_y) * runs.len() as f64).sqrt(),
    };
    if !(rms_db.is_finite() && power_ratio_db.mean.is_finite()) {
        return Err(StudyError::Invalid(format!(
            "output '{}': a flight drives no power into a Welch bin of the band",
            GUST_CHANNELS[a]
        )));
    }
    Ok(WelchDistanceRecord {
        rms_db,
        systematic_rms_db: (rms_db * rms_db - sigma_db * sigma_db).max(0.0).sqrt(),
        within: rms_db <= allowed_rms_db,
        power_ratio_db,
        analytic_rms_db: f64::NAN,
        analytic_power_ratio_db: f64::NAN,
        correlated_rms_db: f64::NAN,
        independent_rms_db: f64::NAN,
    })
}

/// Realization `r` of the three flights, each `warmup` steps longer than the record kept.
fn flights(
    flown: &LinearVehicle,
    ((extracted, published), correlated): (CetiPair, &CorrelatedControls),
    f: &Flights,
    (warmup, r): (usize, u64),
) -> Result<RunPsd> {
    let n = f.samples + warmup;
    let dt = f.turbulence.config().dt;
    let gusts = leading(&f.turbulence.record(FFT_LENGTH_FACTOR * n, r)?, n)?;
    let turbulence = flown.gust_response(&gusts)?;
    let ceti = |tfs: &[Option<TransferFunction>], noise: (NoiseSource, u64), conv| {
        let inputs = controls(flown, tfs, (dt, n), (noise, conv))?;
        Ok::<_, StudyError>(flown.control_response(&inputs)?)
    };
    let ours = ceti(extracted, (f.extracted_noise, r), NoiseConvention::UnitIntensity)?;
    let theirs = ceti(published, (f.published.noise, r), f.published.convention)?;
    let psd = |resp: &Signals| -> Result<[Vec<f64>; 6]> {
        let mut out: [Vec<f64>; 6] = Default::default();
        for (a, axis) in GUST_CHANNELS.iter().enumerate() {
            out[a] = f.welch.psd(&resp.channel(axis)?[warmup..])?.values;
        }
        Ok(out)
    };
    let paired =
        flown.control_response(&correlated.record(flown, f.correlated_noise, (n, dt, r))?)?;
    Ok([psd(&turbulence)?, psd(&ours)?, psd(&theirs)?, psd(&paired)?])
}

/// The FFT record is made this many times longer than the flight and its start flown: a
/// record of `N` samples holds no power below its first frequency `1 / (N dt)`, which the
/// lowest Welch bins of the flights would otherwise miss through the window's main lobe (a
/// Dryden u of `V / L = 0.1` rad/s loses 9 % of its variance on a 220 s record, 1 % on eight
/// times that).
const FFT_LENGTH_FACTOR: usize = 8;

/// The first `n` samples of `s`.
fn leading(s: &Signals, n: usize) -> Result<Signals> {
    let channels = (0..s.n_channels()).map(|j| s.channel_at(j)[..n].to_vec()).collect();
    Ok(Signals::from_channels(s.dt_s(), s.names().to_vec(), s.units().to_vec(), channels)?)
}

/// Every input of `flown`: the CETI channel `tfs[j]` driven by its noise where one is given,
/// zero elsewhere; `n` samples at `dt` s.
fn controls(
    flown: &LinearVehicle,
    tfs: &[Option<TransferFunction>],
    (dt, n): (f64, usize),
    (noise, conv): ((NoiseSource, u64), NoiseConvention),
) -> Result<Signals> {
    let driven: Vec<(usize, TransferFunction)> =
        tfs.iter().enumerate().filter_map(|(j, tf)| tf.clone().map(|tf| (j, tf))).collect();
    let names: Vec<(&str, &str)> = driven
        .iter()
        .map(|(j, _)| &flown.inputs()[*j])
        .map(|(n, u)| (n.as_str(), u.as_str()))
        .collect();
    let only: Vec<TransferFunction> = driven.iter().map(|(_, tf)| tf.clone()).collect();
    let record = turb_ceti::record(&only, &names, dt, n, noise, conv)?;
    let (names, units): (Vec<String>, Vec<String>) = flown.inputs().iter().cloned().unzip();
    let channels = (0..names.len())
        .map(|j| match driven.iter().position(|(d, _)| *d == j) {
            Some(c) => record.channel_at(c).to_vec(),
            None => vec![0.0; n],
        })
        .collect();
    Ok(Signals::from_channels(dt, names, units, channels)?)
}

#[cfg(test)]
mod tests {
    use super::*;
    use turb_ceti::{CetiKind, CetiOptions, Uh60Condition};
    use turb_filters::{Method, RealizationOptions};
    use turb_lti_sim::NoiseOptions;
    use turb_lti_sim::{Matrix, c64};
    use turb_output::RecordOptions;
    use turb_spectra::{
        LengthUnit, Model, Specification, Spectra, TurbulenceParams, ValidTurbulence,
    };
    use turb_vehicles::{Fidelity, Preset, Stabilization};

    /// A vehicle whose turbulence response is its `lat` control driven by `1.5 u_g` (`Bt = B
    /// M`, Dryden u: `pi Phi_u = 2 sigma^2 (V / L) / (w^2 + (V / L)^2)`), flown by the exact
    /// CETI of that, `lat = 1.5 sqrt(2 sigma^2 V / L) / (s + V / L)`, and by the extracted
    /// controls with their cross-spectra (here `lat = 1.5 u_g` itself, synthesized): the
    /// flights are one process, so every output lies within the bound, the analytic distance
    /// is zero and the band power ratio is zero within its standard error.
    #[test]
    fn the_exact_ceti_of_a_known_vehicle_flies_within_the_bound() {
        let open = Preset::Uh60.at(Fidelity::QuasiStatic).unwrap();
        let (closed, _) = Stabilization::AttitudeHold.apply(&open).unwrap();
        let lat = closed.input_index("lat").unwrap();
        let mut m = Matrix::zeros(closed.n_inputs(), 6);
        m[(lat, 0)] = 1.5;
        let flown = closed.with_gust_matrix(closed.b() * &m).unwrap();
        let (dt, duration, airspeed) = (0.01, 200.0, 15.0);
        let params = TurbulenceParams::low_altitude(
            Specification::MilF8785C,
            20.0,
            15.0,
            26.0,
            LengthUnit::Feet,
        )
        .unwrap();
        let (sigma, length) = (params.sigma()[0], params.length()[0]);
        let turbulence = ValidTurbulence { model: Model::Dryden, params, airspeed };
        let gusts = RealizationOptions { method: Method::Fft, ..RealizationOptions::default() }
            .config_drawing(&turbulence, dt, NoiseSource::new(1, "test.turbulence"))
            .unwrap();
        let published = CetiOptions {
            condition: Uh60Condition { sigma: Some(3.0), u0: Some(15.0), length: 26.83 },
            alternative: false,
            record: RecordOptions::new(dt, duration),
            noise: NoiseOptions::default(),
            convention: NoiseConvention::UnitIntensity,
        }
        .check(CetiKind::Uh60, "test.published")
        .unwrap();
        let a = airspeed / length;
        let k = 1.5 * (2.0 * sigma * sigma * a).sqrt();
        let mut exact = vec![None; flown.n_inputs()];
        exact[lat] = Some(TransferFunction::new(&[k], &[1.0, a]).unwrap());
        use turb_names::Params;
        let band = turb_ade::FrequencyAdeOptions::default().check().unwrap();
        let welch = turb_analysis::WelchParams::new(1.0 / dt)
            .nperseg(2048)
            .check(published.samples)
            .unwrap();
        let flights = Flights {
            turbulence: &gusts,
            published: &published,
            extracted_noise: NoiseSource::new(1, "test.extracted"),
            correlated_noise: NoiseSource::new(1, "test.correlated"),
            extraction_band: &band,
            realizations: 8,
            samples: published.samples,
            welch: &welch,
            band_hz: [0.1 / (2.0 * PI), 10.0 / (2.0 * PI)],
        };
        let sp = Spectra::new(Model::Dryden, params);
        let gust = |w: f64| -> Vec<[c64; 6]> {
            turb_filters::fft::shaping(&sp, airspeed, Default::default(), w).unwrap().to_vec()
        };
        let rec = welch_check(&flown, (&exact, &exact), &gust, &flights).unwrap();
        assert_eq!(rec.extracted.len(), 6);
        assert_eq!(rec.correlated.len(), 6);
        for (axis, d) in rec.extracted.iter().chain(&rec.published).chain(&rec.correlated) {
            assert!(
                d.within,
                "{axis}: {} dB against the bound {} dB",
                d.rms_db, rec.allowed_rms_db
            );
            assert!(d.analytic_rms_db < 1e-9 && d.analytic_power_ratio_db.abs() < 1e-9, "{axis}");
            let z = d.power_ratio_db.mean / d.power_ratio_db.standard_error;
            assert!(z.abs() < 4.0, "{axis}: band power ratio {:?}", d.power_ratio_db);
        }
    }
}
