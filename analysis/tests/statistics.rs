//! Statistical checks with bounds derived from the number of averages, and the
//! time-domain statistics, band RMS and slope fit against closed forms.

use rand::SeedableRng;
use rand_distr::{Distribution, StandardNormal};
use rand_pcg::Pcg64Mcg;
use turb_analysis::{
    Spectrum, WelchParams, band_rms, coherence, mean, rms, spectral_slope, std, transfer_h1, units,
    variance, welch,
};
use turb_lti_sim::{DiscreteStepper, Discretization, TransferFunction, c2d};

fn white(seed: u64, n: usize, sigma: f64) -> Vec<f64> {
    let mut rng = Pcg64Mcg::seed_from_u64(seed);
    (0..n).map(|_| sigma * Distribution::<f64>::sample(&StandardNormal, &mut rng)).collect()
}

#[test]
fn white_noise_level_within_the_bound_from_the_number_of_averages() {
    // One-sided density of white noise of variance s2 at fs: 2 s2 / fs.
    // Welch with a Hann window and 50 % overlap over K segments: each bin is ~ level *
    // chi2(2 K_eff) / (2 K_eff), relative variance xi / K with xi = 1 + 2 rho^2 = 1.056
    // (rho = 1/6, the overlap correlation of Hann at 50 %; Welch 1967). Adjacent Hann bins
    // are correlated (|rho_f| = 2/3 then 1/6), so the mean over M interior bins has
    // relative variance <= 2 xi / (K M). Bounds: 5 sigma for the mean, 6 sigma per bin.
    let (fs, sigma, n, nperseg) = (100.0, 1.7, 200_000usize, 256usize);
    let x = white(42, n, sigma);
    let s = welch(&x, &WelchParams::new(fs).nperseg(nperseg)).unwrap();
    let level = 2.0 * sigma * sigma / fs;
    let k = s.n_segments as f64;
    let xi = 1.0 + 2.0 / 36.0;
    let interior = &s.values[1..s.values.len() - 1];
    let m = interior.len() as f64;
    let mean_level = interior.iter().sum::<f64>() / m;
    let mean_bound = 5.0 * (2.0 * xi / (k * m)).sqrt();
    assert!(
        (mean_level / level - 1.0).abs() < mean_bound,
        "mean level {mean_level} vs {level}, bound {mean_bound}"
    );
    let bin_bound = 6.0 * (xi / k).sqrt();
    for (i, v) in interior.iter().enumerate() {
        assert!((v / level - 1.0).abs() < bin_bound, "bin {}: {v} vs {level}", i + 1);
    }
}

fn filtered(x: &[f64], fs: f64) -> Vec<f64> {
    // 20 / (s + 20) (time constant 0.05 s), ZOH at fs
    let g = TransferFunction::new(&[20.0], &[1.0, 20.0]).unwrap().to_state_space().unwrap();
    let d = c2d(&g, 1.0 / fs, Discretization::Zoh).unwrap();
    let mut st = DiscreteStepper::new(&d).unwrap();
    let mut y = vec![0.0; x.len()];
    for (xi, yi) in x.iter().zip(y.iter_mut()) {
        st.step(std::slice::from_ref(xi), std::slice::from_mut(yi));
    }
    y
}

#[test]
fn coherence_of_noise_free_lti_output_is_one_and_h1_is_the_response() {
    // Without noise y = h * x exactly; the only loss of coherence is leakage of the
    // impulse response (time constant tau = 0.05 s) across segment edges, of relative
    // size ~ tau / T_seg = 0.05 / 10.24 s per segment edge -> coherence deficit and H1
    // error ~ 5e-3 at most; coherence must exceed 0.999 in every bin. No detrend: the
    // record is zero-mean, and a per-segment mean removal would act differently on x and
    // on y (whose segment mean lags through the filter), which costs ~2e-3 in bins 0-1.
    let fs = 100.0;
    let x = white(3, 100_000, 1.0);
    let y = filtered(&x, fs);
    let p = WelchParams::new(fs).nperseg(1024).detrend(turb_analysis::Detrend::None);
    let c: Spectrum = coherence(&x, &y, &p).unwrap();
    let worst = c.values.iter().copied().fold(1.0, f64::min);
    assert!(worst > 0.999, "minimum coherence {worst}");
    let h = transfer_h1(&x, &y, &p).unwrap();
    let g = TransferFunction::new(&[20.0], &[1.0, 20.0]).unwrap().to_state_space().unwrap();
    let d = c2d(&g, 1.0 / fs, Discretization::Zoh).unwrap();
    let omega: Vec<f64> = h.frequency_hz.iter().map(|&f| units::hz_to_rad_s(f)).collect();
    let exact = d.freq_response(&omega).unwrap();
    for (k, (est, ex)) in h.values.iter().zip(&exact).enumerate() {
        let e = ex[(0, 0)];
        assert!((est - e).norm() < 1e-2 * e.norm().max(0.05), "bin {k}: {est} vs {e}");
    }
    // With independent white noise n of the same variance as y added at the output, the
    // true coherence is g2 = |H|^2 S_x / (|H|^2 S_x + S_n) = |H|^2 / (|H|^2 + var(y)) for
    // unit-variance x. Carter (1973): the estimate over K_eff independent averages has
    // bias ~ (1 - g2)^2 / K_eff and variance ~ 2 g2 (1 - g2)^2 / K_eff; K_eff = K / 1.056
    // for Hann at 50 % overlap. Bound: bias + 6 sigma + the 1e-2 leakage allowance above.
    let noise = white(4, x.len(), 1.0);
    let var_y = variance(&y, 0).unwrap();
    let noisy: Vec<f64> = y.iter().zip(&noise).map(|(a, b)| a + b * var_y.sqrt()).collect();
    let cn = coherence(&x, &noisy, &p).unwrap();
    let k_eff = cn.n_segments as f64 / (1.0 + 2.0 / 36.0);
    for (k, (est, ex)) in cn.values.iter().zip(&exact).enumerate() {
        let h2 = ex[(0, 0)].norm_sqr();
        let g2 = h2 / (h2 + var_y);
        let bias = (1.0 - g2).powi(2) / k_eff;
        let sd = (2.0 * g2 * (1.0 - g2).powi(2) / k_eff).sqrt();
        assert!((est - g2 - bias).abs() < 6.0 * sd + 1e-2, "bin {k}: {est} vs {g2}");
    }
}

#[test]
fn time_domain_statistics() {
    let x = [1.0, 2.0, 3.0, 4.0];
    assert_eq!(mean(&x).unwrap(), 2.5);
    assert!((rms(&x).unwrap() - (30.0f64 / 4.0).sqrt()).abs() < 1e-15);
    assert!((variance(&x, 0).unwrap() - 1.25).abs() < 1e-15);
    assert!((std(&x, 1).unwrap() - (5.0f64 / 3.0).sqrt()).abs() < 1e-15);
    // a sinusoid over whole periods: RMS = A / sqrt(2)
    let s: Vec<f64> =
        (0..1000).map(|k| 3.0 * (2.0 * std::f64::consts::PI * k as f64 / 100.0).sin()).collect();
    assert!((rms(&s).unwrap() - 3.0 / 2f64.sqrt()).abs() < 1e-12);
    assert!(rms(&[]).is_err());
    assert!(variance(&[1.0], 1).is_err());
    assert!(mean(&[f64::NAN]).is_err());
}

#[test]
fn band_rms_and_slope_closed_forms() {
    // flat density 0.5 units^2/Hz over [0, 10] Hz: band [2, 6.5] has power 0.5 * 4.5
    let f: Vec<f64> = (0..=100).map(|k| k as f64 * 0.1).collect();
    let p = vec![0.5; f.len()];
    assert!((band_rms(&f, &p, 2.0, 6.55).unwrap() - (0.5f64 * 4.55).sqrt()).abs() < 1e-12);
    // linear density P = f: integral over [1, 3] = 4 (trapezoid is exact for linear)
    let lin: Vec<f64> = f.clone();
    assert!(
        (turb_analysis::band_power(&f, &lin, 1.05, 3.0).unwrap() - (9.0 - 1.05f64.powi(2)) / 2.0)
            .abs()
            < 1e-12
    );
    // a pure power law f^-5/3 has slope -5/3 exactly, r^2 = 1
    let fp: Vec<f64> = (1..200).map(|k| k as f64 * 0.05).collect();
    let pp: Vec<f64> = fp.iter().map(|f| 3.0 * f.powf(-5.0 / 3.0)).collect();
    let fit = spectral_slope(&fp, &pp, 0.1, 5.0).unwrap();
    assert!((fit.slope + 5.0 / 3.0).abs() < 1e-12);
    assert!((fit.intercept - 3f64.log10()).abs() < 1e-12);
    assert!((fit.r_squared - 1.0).abs() < 1e-12);
    assert!(spectral_slope(&fp, &pp, 20.0, 30.0).is_err());
    assert!(band_rms(&f, &p, 3.0, 2.0).is_err());
}

#[test]
fn unit_conversions_round_trip() {
    let f = 2.5;
    assert!((units::rad_s_to_hz(units::hz_to_rad_s(f)) - f).abs() < 1e-15);
    // the same power in the same band: S_w dw = S_f df
    let s_f = 4.0;
    let s_w = units::psd_per_hz_to_per_rad_s(s_f);
    assert!((s_w * units::hz_to_rad_s(1.0) - s_f * 1.0).abs() < 1e-15);
    assert_eq!(units::two_sided_to_one_sided(units::one_sided_to_two_sided(3.0)), 3.0);
}

#[test]
fn welch_sampling_error_from_the_settings_has_hanns_closed_forms() {
    // periodic Hann at 50 % overlap: c(1) = 1/6, so var / P^2 = (1 + 2 (1 - 1/K) / 36) / K;
    // bins one and two apart correlate by (2/3)^2 and (1/6)^2, then not at all
    let w = WelchParams::new(100.0).nperseg(256).check(256 * 20).unwrap();
    let k = w.n_segments() as f64;
    assert_eq!(w.n_segments(), 39);
    let expected = (1.0 + 2.0 * (1.0 - 1.0 / k) / 36.0) / k;
    assert!((w.psd_relative_variance().unwrap() / expected - 1.0).abs() < 1e-12);
    assert!((w.psd_degrees_of_freedom().unwrap() - 2.0 / expected).abs() < 1e-9);
    assert!((w.bin_correlation(0) - 1.0).abs() < 1e-12);
    assert!((w.bin_correlation(1) - 4.0 / 9.0).abs() < 1e-12);
    assert!((w.bin_correlation(2) - 1.0 / 36.0).abs() < 1e-12);
    assert!(w.bin_correlation(3) < 1e-20);
    let m = 100.0;
    assert!((w.independent_bins(100) - m / (1.0 + 2.0 * (4.0 / 9.0 + 1.0 / 36.0))).abs() < 1e-9);
}

#[test]
fn welch_sampling_error_from_the_settings_matches_a_monte_carlo() {
    // R records of white noise: per bin, the sample variance of the R estimates over their
    // mean squared estimates var / P^2. Its relative error: ~ sqrt(2 / (R - 1)) per bin,
    // averaged over M bins worth M_eff independent ones (bin correlations here are of
    // the values, so their squares enter: >= M / (1 + 2 (r1^2 + r2^2)) = 0.72 M, taken as M/2).
    let (fs, n, nperseg, records) = (100.0, 256 * 16, 256usize, 400usize);
    let params = WelchParams::new(fs).nperseg(nperseg);
    let w = params.check(n).unwrap();
    let runs: Vec<Vec<f64>> =
        (0..records).map(|r| w.psd(&white(1000 + r as u64, n, 1.0)).unwrap().values).collect();
    let bins = 5..nperseg / 2 - 5;
    let m = bins.len() as f64;
    let measured = bins
        .clone()
        .map(|k| {
            let x: Vec<f64> = runs.iter().map(|s| s[k]).collect();
            variance(&x, 1).unwrap() / mean(&x).unwrap().powi(2)
        })
        .sum::<f64>()
        / m;
    let predicted = w.psd_relative_variance().unwrap();
    let bound = 5.0 * (2.0 / (records as f64 - 1.0) / (m / 2.0)).sqrt();
    assert!(
        (measured / predicted - 1.0).abs() < bound,
        "measured {measured}, predicted {predicted}, bound {bound}"
    );
}

#[test]
fn trigamma_has_its_closed_forms() {
    use std::f64::consts::PI;
    // psi'(1) = pi^2 / 6, psi'(1/2) = pi^2 / 2, psi'(n + 1) = psi'(n) - 1 / n^2
    assert!((turb_analysis::trigamma(1.0) - PI * PI / 6.0).abs() < 1e-12);
    assert!((turb_analysis::trigamma(0.5) - PI * PI / 2.0).abs() < 1e-12);
    for n in [1.0, 3.0, 7.5, 40.0] {
        let step = turb_analysis::trigamma(n) - turb_analysis::trigamma(n + 1.0);
        assert!((step - 1.0 / (n * n)).abs() < 1e-12, "{n}");
    }
    assert!(turb_analysis::trigamma(0.0).is_nan() && turb_analysis::trigamma(f64::NAN).is_nan());
}
