//! Batch-means standard errors against the exact variance of time averages of a stationary
//! Gaussian AR(1) record, over independent realizations.
//!
//! `x_t = phi x_{t-1} + sqrt(1 - phi^2) e_t`, unit variance, `rho_k = phi^k`. Exact:
//! `Var(mean x) = (1/N) [(1+phi)/(1-phi) - 2 phi (1 - phi^N) / (N (1-phi)^2)]`, and with
//! `Cov(x_t^2, x_s^2) = 2 phi^(2|t-s|)`,
//! `Var(mean x^2) = (2/N) [(1+phi^2)/(1-phi^2) - 2 phi^2 (1 - phi^(2N)) / (N (1-phi^2)^2)]`.
//! `tau_int = (1 + phi) / (2 (1 - phi))` samples.
//!
//! Bounds (R realizations, b batches of m samples): each squared standard error is a scaled
//! chi-square with b - 1 degrees of freedom, so the mean over R has relative standard
//! deviation `sqrt(2 / ((b - 1) R))`; batch means are biased low by a relative amount of
//! order `2 tau_int / m`. The tests allow 4 standard deviations plus 3 times that order.
//! Coverage of the 95 % t interval is binomial: standard deviation `sqrt(0.95 0.05 / R)`.
//! With phi = 0.8 (tau_int = 4.5 samples), m = 1000 and R = 1000 the variance check resolves
//! about 7 %: it catches an estimate that ignores the correlation (a factor 9), a wrong power
//! of b or a lost square root, not a `b` / `b - 1` slip (5 %).

use rand::SeedableRng;
use rand_distr::{Distribution, StandardNormal};
use rand_pcg::Pcg64;
use turb_analysis::{AnalysisError, BatchMeans};

const PHI: f64 = 0.8;
const N: usize = 20_000;
const R: usize = 1000;
const B: usize = 20;
/// Student's t, 19 degrees of freedom, 97.5 % quantile.
const T19: f64 = 2.093_024;

fn record(seed: u64) -> Vec<f64> {
    let mut rng = Pcg64::seed_from_u64(seed);
    let mut x: f64 = StandardNormal.sample(&mut rng);
    let k = (1.0 - PHI * PHI).sqrt();
    (0..N)
        .map(|_| {
            let out = x;
            let e: f64 = StandardNormal.sample(&mut rng);
            x = PHI * x + k * e;
            out
        })
        .collect()
}

fn var_mean(phi: f64, n: f64) -> f64 {
    ((1.0 + phi) / (1.0 - phi) - 2.0 * phi * (1.0 - phi.powf(n)) / (n * (1.0 - phi).powi(2))) / n
}

#[test]
fn standard_errors_match_the_exact_variance_and_cover_the_truth() {
    let bm = BatchMeans { batches: B, dt_s: 0.01 }.check(N).unwrap();
    let m = bm.mean(&record(0)).unwrap().batch_length as f64;
    let tau = (1.0 + PHI) / (2.0 * (1.0 - PHI));
    let stat = 4.0 * (2.0 / ((B - 1) as f64 * R as f64)).sqrt();
    let bias = 3.0 * 2.0 * tau / m;
    let cover_lo = 0.95 - 4.0 * (0.95 * 0.05 / R as f64).sqrt() - bias;
    // exact variances of the estimates over the used B m samples
    let n_used = B as f64 * m;
    let exact_mean = var_mean(PHI, n_used);
    let exact_ms = 2.0 * var_mean(PHI * PHI, n_used);
    let (mut se2_mean, mut se2_ms, mut tau_sum) = (0.0, 0.0, 0.0);
    let (mut cover_mean, mut cover_ms, mut cover_rms) = (0, 0, 0);
    for r in 0..R {
        let x = record(1000 + r as u64);
        let mean = bm.mean(&x).unwrap();
        let ms = bm.mean_square(&x).unwrap();
        let rms = bm.rms(&x).unwrap();
        se2_mean += mean.standard_error.powi(2) / R as f64;
        se2_ms += ms.standard_error.powi(2) / R as f64;
        tau_sum += mean.correlation_time_s / 0.01 / R as f64;
        cover_mean += usize::from(mean.value.abs() <= T19 * mean.standard_error);
        cover_ms += usize::from((ms.value - 1.0).abs() <= T19 * ms.standard_error);
        cover_rms += usize::from((rms.value - 1.0).abs() <= T19 * rms.standard_error);
        assert!((rms.value - ms.value.sqrt()).abs() < 1e-15);
    }
    let tol = stat + bias;
    assert!((se2_mean / exact_mean - 1.0).abs() < tol, "mean: {} vs {exact_mean}", se2_mean);
    assert!((se2_ms / exact_ms - 1.0).abs() < tol, "mean square: {se2_ms} vs {exact_ms}");
    // the variance-of-x normalization adds the spread of var(x), small against stat
    assert!((tau_sum / tau - 1.0).abs() < tol + 0.02, "tau_int {tau_sum} vs {tau}");
    for (what, c) in [("mean", cover_mean), ("mean square", cover_ms), ("rms", cover_rms)] {
        let f = c as f64 / R as f64;
        assert!(f >= cover_lo && f <= 1.0, "{what}: coverage {f} below {cover_lo}");
    }
    // an estimate that ignored the correlation (sd(x)/sqrt(N)) would be 2 tau_int = 9 times
    // too small in variance: the bound above is far tighter than that
    assert!(exact_mean * N as f64 > 8.0);
}

#[test]
fn bad_settings_are_errors() {
    let x = vec![0.5; 100];
    for (bm, n, needle) in [
        (BatchMeans { batches: 1, dt_s: 0.01 }, 100, "batches"),
        (BatchMeans { batches: 20, dt_s: 0.0 }, 100, "dt_s"),
        (BatchMeans { batches: 20, dt_s: f64::NAN }, 100, "dt_s"),
        (BatchMeans { batches: 60, dt_s: 0.01 }, 100, "x"),
    ] {
        let e = bm.check(n).unwrap_err();
        assert!(e.to_string().contains(needle), "{e}");
    }
    let bm = BatchMeans::new(0.01).check(100).unwrap();
    let mut y = x.clone();
    y[7] = f64::INFINITY;
    assert!(matches!(bm.mean(&y).unwrap_err(), AnalysisError::NonFinite { index: 7, .. }));
    assert!(matches!(bm.mean(&x[..50]).unwrap_err(), AnalysisError::TooShort { .. }));
    // a constant record: zero standard error, zero correlation time
    let e = bm.mean(&x).unwrap();
    assert_eq!((e.value, e.standard_error, e.correlation_time_s), (0.5, 0.0, 0.0));
}

/// `y = k (rho x + sqrt(1 - rho^2) x')`, x and x' independent unit AR(1) records: the RMS
/// ratio is k, and to first order `Var(R) = (k^2 / 4) Var(mean x~^2 - mean x^2)`
/// `= k^2 (1 - rho^2) Var(mean x^2) / 2` (`x~ = y / k`), because
/// `Cov(x_t^2, x~_s^2) = 2 rho^2 phi^(2|t-s|)` removes the shared part of the two mean
/// squares. Same bounds as above (the delta method adds relative errors of order 1/N).
#[test]
fn the_rms_ratio_of_correlated_records_has_the_delta_method_variance_and_covers_the_truth() {
    const RHO: f64 = 0.9;
    const K: f64 = 1.7;
    let bm = BatchMeans { batches: B, dt_s: 0.01 }.check(N).unwrap();
    let m = (N / B) as f64;
    let tau = (1.0 + PHI) / (2.0 * (1.0 - PHI));
    let tol = 4.0 * (2.0 / ((B - 1) as f64 * R as f64)).sqrt() + 3.0 * 2.0 * tau / m;
    let cover_lo = 0.95 - 4.0 * (0.95 * 0.05 / R as f64).sqrt() - 3.0 * 2.0 * tau / m;
    let exact = K * K * (1.0 - RHO * RHO) * var_mean(PHI * PHI, B as f64 * m);
    let (mut se2, mut cover) = (0.0, 0);
    for r in 0..R {
        let (x, x2) = (record(5000 + 2 * r as u64), record(5001 + 2 * r as u64));
        let y: Vec<f64> =
            x.iter().zip(&x2).map(|(a, b)| K * (RHO * a + (1.0 - RHO * RHO).sqrt() * b)).collect();
        let e = bm.rms_ratio(&x, &y).unwrap();
        se2 += e.standard_error.powi(2) / R as f64;
        cover += usize::from((e.value - K).abs() <= T19 * e.standard_error);
    }
    assert!((se2 / exact - 1.0).abs() < tol, "ratio: {se2} vs {exact}");
    let f = cover as f64 / R as f64;
    assert!(f >= cover_lo, "coverage {f} below {cover_lo}");
    // exact identities: a scaled copy has the ratio |k| and no error; a zero reference fails
    let x = record(1);
    let y: Vec<f64> = x.iter().map(|v| -2.5 * v).collect();
    let e = bm.rms_ratio(&x, &y).unwrap();
    assert!((e.value - 2.5).abs() < 1e-14 && e.standard_error < 1e-14);
    assert!(bm.rms_ratio(&vec![0.0; N], &x).is_err());
    let zero = bm.rms_ratio(&x, &vec![0.0; N]).unwrap();
    assert_eq!((zero.value, zero.standard_error), (0.0, 0.0));
    assert!(bm.rms_ratio(&x[..N - 1], &x).is_err());
}
