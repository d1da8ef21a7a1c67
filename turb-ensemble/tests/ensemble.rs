//! The ensemble against scalar oracles: per-realization values bit for bit against the
//! scalar generator, stepper and Welch; independence of lanes and threads; the standard
//! error against its exact value for an AR(1) process; refusals.

use turb_analysis::{WelchParams, mean as time_mean};
use turb_ensemble::{EnsembleConfig, EnsembleError};
use turb_filters::{GustConfig, Method, SinusoidOptions, ValidGustConfig};
use turb_lti_sim::{DiscreteStepper, Discretization, StateSpace, c2d};
use turb_spectra::{LengthUnit, Model, Specification, TurbulenceParams};
use turb_vehicles::presets::nasa_quad_params;
use turb_vehicles::{Fidelity, RotorControl, stabilize_mirror};

const DT: f64 = 0.01;

fn gusts(method: Method, units: LengthUnit) -> ValidGustConfig {
    let (h, w20) = match units {
        LengthUnit::Feet => (20.0, 15.0),
        LengthUnit::Meters => (6.096, 4.572),
    };
    let p = TurbulenceParams::low_altitude(Specification::MilF8785C, h, w20, 26.0, units).unwrap();
    GustConfig::new(Model::Dryden, p, w20, DT).method(method).seed(77).check().unwrap()
}

fn quad() -> StateSpace {
    let v = nasa_quad_params(RotorControl::Rpm).linearize_at(Fidelity::Full).unwrap();
    let (_, closed) = stabilize_mirror(&v).unwrap();
    c2d(&closed.gust_system().unwrap(), DT, Discretization::Zoh).unwrap()
}

#[test]
fn realizations_equal_the_scalar_simulation_bit_for_bit() {
    let (g, sys) = (gusts(Method::Zoh, LengthUnit::Feet), quad());
    let (n_steps, discard, r) = (1100, 100, 5);
    let welch = WelchParams::new(1.0 / DT).nperseg(200);
    let stats = EnsembleConfig::new(g.clone(), n_steps, r)
        .system(sys.clone())
        .first_realization(3)
        .discard_steps(discard)
        .lanes(2)
        .welch(welch.clone())
        .check()
        .unwrap()
        .run()
        .unwrap();
    let w = welch.check(n_steps - discard).unwrap();
    let p = sys.n_outputs();
    let mut psds = vec![Vec::new(); p];
    for k in 0..r {
        let record = g.generate(n_steps, 3 + k as u64).unwrap();
        let mut st = DiscreteStepper::new(&sys).unwrap();
        let mut y = vec![0.0; p];
        let (mut sum, mut sq) = (vec![0.0; p], vec![0.0; p]);
        let mut hist = vec![Vec::new(); p];
        for (s, u) in record.samples.iter().enumerate() {
            st.step(u, &mut y);
            if s >= discard {
                for c in 0..p {
                    sum[c] += y[c];
                    sq[c] += y[c] * y[c];
                    hist[c].push(y[c]);
                }
            }
        }
        let n = (n_steps - discard) as f64;
        for c in 0..p {
            let ch = &stats.channels[c];
            assert_eq!(ch.realization_means[k].to_bits(), (sum[c] / n).to_bits(), "{}", ch.name);
            assert_eq!(ch.realization_mean_squares[k].to_bits(), (sq[c] / n).to_bits());
            psds[c].push(w.psd(&hist[c]).unwrap().values);
        }
    }
    // the ensemble PSD is the realization-order mean of the scalar Welch PSDs
    for (c, per) in psds.iter().enumerate() {
        let psd = stats.channels[c].psd.as_ref().unwrap();
        for k in 0..psd.mean.len() {
            let col: Vec<f64> = per.iter().map(|v| v[k]).collect();
            let m = col.iter().sum::<f64>() / r as f64;
            let sd = (col.iter().map(|v| (v - m).powi(2)).sum::<f64>() / (r - 1) as f64).sqrt();
            assert!((psd.mean[k] - m).abs() <= 1e-12 * m.abs(), "bin {k}");
            assert!(
                (psd.standard_error[k] - sd / (r as f64).sqrt()).abs() <= 1e-9 * sd.max(1e-300)
            );
        }
    }
}

#[test]
fn results_do_not_depend_on_lanes_or_threads() {
    for method in [Method::Zoh, Method::Exact] {
        let g = gusts(method, LengthUnit::Feet);
        let run = |lanes: usize, threads: usize| {
            EnsembleConfig::new(g.clone(), 600, 11)
                .lanes(lanes)
                .threads(threads)
                .welch(WelchParams::new(1.0 / DT).nperseg(128))
                .check()
                .unwrap()
                .run()
                .unwrap()
        };
        let base = run(1, 1);
        for (lanes, threads) in [(3, 1), (3, 2), (64, 2), (11, 1)] {
            assert_eq!(run(lanes, threads), base, "{method:?} lanes {lanes} threads {threads}");
        }
    }
}

/// The exact variance of the mean of x^2 over n samples of a zero-mean Gaussian AR(1)
/// sequence with variance s2 and coefficient phi: (2 / n^2) sum_k (n - |k|) R_k^2,
/// R_k = s2 phi^|k|.
fn ar1_mean_square_variance(s2: f64, phi: f64, n: usize) -> f64 {
    let mut total = n as f64 * s2 * s2;
    let mut rk = s2;
    for k in 1..n {
        rk *= phi;
        total += 2.0 * (n - k) as f64 * rk * rk;
    }
    2.0 * total / (n as f64 * n as f64)
}

#[test]
fn standard_errors_match_the_exact_ar1_values() {
    // Dryden u under ZOH is the AR(1) sequence phi = exp(-dt V / L_u) with the predicted
    // variance; 400 realizations of 4000 steps (40 s, about 4 correlation times).
    let g = gusts(Method::Zoh, LengthUnit::Feet);
    let (r, n) = (400usize, 4000usize);
    let s2 = g.predicted_variance(0).unwrap()[0];
    let lu = g.config().params.length()[0];
    let phi = (-DT * g.config().airspeed / lu).exp();
    let stats = EnsembleConfig::new(g, n, r).check().unwrap().run().unwrap();
    let u = &stats.channels[0];
    let se_ms = (ar1_mean_square_variance(s2, phi, n) / r as f64).sqrt();
    let ms = u.rms.value * u.rms.value;
    // the mean square is unbiased: within 5 exact standard errors (false alarm ~6e-7)
    assert!((ms - s2).abs() < 5.0 * se_ms, "ms {ms} vs {s2} (se {se_ms})");
    // the estimated standard error of the mean square against the exact one: its relative
    // sd is about sqrt((kappa - 1) / (4 R)) with kurtosis kappa of the per-realization mean
    // squares (chi-square-like with about D / tau = 40 s / 9.6 s = 4.2 effective degrees of
    // freedom: kappa ~ 3 + 12 / 4.2 = 5.9), 0.055 for R = 400; allow 5 of them
    let se_est = 2.0 * u.rms.value * u.rms.standard_error;
    assert!((se_est / se_ms - 1.0).abs() < 0.28, "se {se_est} vs exact {se_ms}");
    // the time mean: variance s2 (1 + phi) / (n (1 - phi)) asymptotically
    let se_mean = (s2 * (1.0 + phi) / (1.0 - phi) / n as f64 / r as f64).sqrt();
    assert!(u.mean.value.abs() < 5.0 * se_mean, "mean {} (se {se_mean})", u.mean.value);
    assert!((u.mean.standard_error / se_mean - 1.0).abs() < 0.28);
    // the reported mean is the mean of the exposed per-realization means
    let m = time_mean(&u.realization_means).unwrap();
    assert!((u.mean.value - m).abs() <= 1e-12 * m.abs().max(1e-12));
}

#[test]
fn bad_ensembles_are_refused_with_the_parameter_named() {
    let g = gusts(Method::Zoh, LengthUnit::Feet);
    let name = |r: Result<turb_ensemble::ValidEnsemble, EnsembleError>| match r {
        Err(EnsembleError::InvalidParameter(p)) => p.name,
        Err(e) => panic!("unexpected error {e}"),
        Ok(_) => panic!("accepted"),
    };
    let base = || EnsembleConfig::new(g.clone(), 1000, 8);
    assert_eq!(name(EnsembleConfig::new(g.clone(), 1000, 1).check()), "realizations");
    assert_eq!(name(base().discard_steps(999).check()), "n_steps");
    assert_eq!(name(base().lanes(0).check()), "lanes");
    assert_eq!(name(base().threads(0).check()), "threads");
    assert_eq!(name(base().first_realization(u64::MAX - 3).check()), "first_realization");
    assert_eq!(name(base().welch(WelchParams::new(50.0)).check()), "welch fs_hz");
    let sys = quad();
    let other_dt = c2d(
        &nasa_quad_params(RotorControl::Rpm)
            .linearize_at(Fidelity::QuasiStatic)
            .unwrap()
            .gust_system()
            .unwrap(),
        0.02,
        Discretization::Zoh,
    )
    .unwrap();
    assert_eq!(name(base().system(other_dt).check()), "system dt (s)");
    let five = sys.select(&[0, 1, 2, 3, 4], &[0]).unwrap();
    assert_eq!(name(base().system(five).check()), "system inputs");
    // a vehicle in ft/s refuses gusts in m/s
    let metric = EnsembleConfig::new(gusts(Method::Zoh, LengthUnit::Meters), 1000, 8);
    assert_eq!(name(metric.system(sys).check()), "system inputs");
    let median = WelchParams::new(1.0 / DT).average(turb_analysis::Average::Median);
    assert!(matches!(base().welch(median).check(), Err(EnsembleError::Analysis(_))));
    for method in [Method::Fft, Method::Sinusoids(SinusoidOptions::DEFAULT)] {
        let cfg = EnsembleConfig::new(gusts(method, LengthUnit::Feet), 1000, 8).check();
        assert!(matches!(cfg, Err(EnsembleError::Filters(_))), "{method:?}");
    }
}
