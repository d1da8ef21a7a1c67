//! CETI models: closed forms, numerical integration, realizations with derived bounds,
//! extraction, validation.

use std::f64::consts::PI;
use turb_analysis::{WelchParams, variance, welch};
use turb_ceti::{
    CetiError, FirstOrderCeti, NoiseConvention, Uh60Ceti, Uh60Coefficients, ceti_from_states,
    fit_first_order, generate, predicted_variance,
};
use turb_lti_sim::{Matrix, TransferFunction};

/// The `turb ceti` stream of `seed`.
fn src(seed: u64) -> turb_ceti::NoiseSource {
    turb_ceti::NoiseSource::new(seed, turb_ceti::CETI_STREAM)
}

/// (1/pi) int_0^inf |G(j w)|^k dw by the trapezoid rule in ln w from 1e-6 to 1e6 rad/s plus
/// the flat part below (`g(x0) x0`) and the power-law tail `g(X) X / (k - 1)` above (these
/// G have relative degree 1, |G|^k ~ w^-k)
/// (k = 2: the unit-intensity variance; k = 4: int R^2 dtau, for the sample-variance bound).
fn integral(tf: &TransferFunction, k: i32) -> f64 {
    let (lo, hi, n) = ((1e-6f64).ln(), (1e6f64).ln(), 40_000);
    let h = (hi - lo) / n as f64;
    let g = |w: f64| tf.freq_response(&[w])[0].norm().powi(k);
    let body: f64 = (0..=n)
        .map(|i| {
            let w = (lo + i as f64 * h).exp();
            let wt = if i == 0 || i == n { 0.5 } else { 1.0 };
            wt * g(w) * w
        })
        .sum::<f64>()
        * h;
    let (x0, x) = (lo.exp(), hi.exp());
    // below 1e-6 rad/s |G| is flat: g(x0) x0
    (g(x0) * x0 + body + g(x) * x / (k as f64 - 1.0)) / PI
}

fn column(h: &[Vec<f64>], c: usize) -> Vec<f64> {
    h.iter().map(|r| r[c]).collect()
}

#[test]
fn cyclic_rms_closed_form_is_independent_of_u0_and_l() {
    // k sigma^(1-p) / (2 sqrt(pi)) for the cyclic channels; the covariance-exact predicted
    // variance and the spectral integral agree with it (1e-12 and 1e-9), for any U0, L.
    for (u0, l) in [(15.0, 26.83), (40.0, 10.0), (5.0, 100.0)] {
        let m = Uh60Ceti::new(Uh60Coefficients::default(), 3.0, u0, l).unwrap();
        let closed = m.cyclic_rms_closed_form();
        let want = 0.08192 * 3f64.powf(1.0 - 0.6265) / (2.0 * PI.sqrt());
        assert!((closed - want).abs() < 1e-15);
        let tfs = m.transfer_functions().unwrap();
        let pred = predicted_variance(&tfs, 0.01, NoiseConvention::UnitIntensity).unwrap();
        for c in 0..2 {
            assert!(
                (pred[c].sqrt() / closed - 1.0).abs() < 1e-12,
                "U0 {u0} L {l}: {}",
                pred[c].sqrt()
            );
            assert!((integral(&tfs[c], 2).sqrt() / closed - 1.0).abs() < 1e-9);
        }
    }
}

#[test]
fn realized_rms_within_derived_bounds() {
    // Sample variance of N samples: Var(s^2) ~ (2 / D) int R^2 dtau = (2 / D) (1/pi) int |G|^4
    // (unit intensity, two-sided PSD |G|^2). 5 sigma. Cyclic: against the closed form;
    // collective and pedal: against the spectral integral (numerical), which must equal
    // the covariance-exact prediction to 1e-9.
    let m = Uh60Ceti::thesis();
    let tfs = m.transfer_functions().unwrap();
    let dt = 0.01;
    let n = 2_000_000; // 20000 s at 100 Hz
    let h = generate(&tfs, dt, n, (src(7), 0), NoiseConvention::UnitIntensity).unwrap();
    let pred = predicted_variance(&tfs, dt, NoiseConvention::UnitIntensity).unwrap();
    for c in 0..4 {
        let target = if c < 2 { m.cyclic_rms_closed_form().powi(2) } else { integral(&tfs[c], 2) };
        assert!((pred[c] / target - 1.0).abs() < 1e-9, "channel {c}: {} vs {target}", pred[c]);
        let s2 = variance(&column(&h, c), 0).unwrap();
        let sd = (2.0 / (n as f64 * dt) * integral(&tfs[c], 4)).sqrt();
        assert!((s2 - target).abs() < 5.0 * sd, "channel {c}: {s2} vs {target} (sd {sd})");
        eprintln!(
            "{}: rms {:.5} in (predicted {:.5})",
            turb_ceti::UH60_CHANNELS[c],
            s2.sqrt(),
            target.sqrt()
        );
    }
    // the statistics do not depend on the step under unit intensity
    let coarse = predicted_variance(&tfs, 0.2, NoiseConvention::UnitIntensity).unwrap();
    for c in 0..4 {
        assert!((coarse[c] / pred[c] - 1.0).abs() < 1e-10);
    }
}

#[test]
fn unit_variance_samples_scale_with_the_step() {
    // ZOH of K / (s + a) with held N(0, 1) samples: x[k+1] = e^{-aT} x + K (1 - e^{-aT}) / a eta:
    // variance (K (1 - e^{-aT}) / a)^2 / (1 - e^{-2aT}), which is ~ T K^2 / (2 a) for aT << 1.
    let g = FirstOrderCeti::new(0.7, 1.3).unwrap();
    let tf = g.transfer_function().unwrap();
    for dt in [0.001, 0.01, 0.1] {
        let v =
            predicted_variance(std::slice::from_ref(&tf), dt, NoiseConvention::UnitVarianceSamples)
                .unwrap()[0];
        let e = (-1.3 * dt).exp();
        let closed = (0.7 * (1.0 - e) / 1.3).powi(2) / (1.0 - e * e);
        assert!((v / closed - 1.0).abs() < 1e-12, "dt {dt}");
        assert!((v / (dt * g.variance()) - 1.0).abs() < 1.3 * dt, "dt {dt}: the sqrt(T) scaling");
    }
}

#[test]
fn same_seed_same_history_and_channels_independent() {
    let tfs = Uh60Ceti::thesis().transfer_functions().unwrap();
    let a = generate(&tfs, 0.01, 1000, (src(3), 0), NoiseConvention::UnitIntensity).unwrap();
    let b = generate(&tfs, 0.01, 1000, (src(3), 0), NoiseConvention::UnitIntensity).unwrap();
    assert_eq!(a, b);
    let c = generate(&tfs, 0.01, 1000, (src(4), 0), NoiseConvention::UnitIntensity).unwrap();
    assert_ne!(a, c);
    // lat and lon share a transfer function but not their noise
    assert_ne!(column(&a, 0), column(&a, 1));
}

#[test]
fn first_order_extraction_recovers_k_and_a() {
    // Generate K / (s + a) under unit intensity, fit its Welch PSD over 0.01-2 Hz; the fit's
    // own standard errors (linearized least squares with the per-bin variance of ln P from
    // the number of segments) set the tolerance: 5 sigma.
    let truth = FirstOrderCeti::new(0.35, 2.0).unwrap();
    let tf = truth.transfer_function().unwrap();
    let dt = 0.01;
    let h = generate(
        std::slice::from_ref(&tf),
        dt,
        1_000_000,
        (src(11), 0),
        NoiseConvention::UnitIntensity,
    )
    .unwrap();
    let x = column(&h, 0);
    let psd = welch(&x, &WelchParams::new(1.0 / dt).nperseg(4096)).unwrap();
    let fit = fit_first_order(&psd, 0.01, 2.0).unwrap();
    assert!((fit.gain / truth.gain - 1.0).abs() < 5.0 * fit.gain_rel_std, "{fit:?}");
    assert!((fit.break_rad_s / truth.break_rad_s - 1.0).abs() < 5.0 * fit.break_rel_std, "{fit:?}");
    assert!(fit.gain_rel_std < 0.02 && fit.break_rel_std < 0.05, "{fit:?}");
    eprintln!("fit: {fit:?}");
}

#[test]
fn closed_loop_extraction_from_state_histories() {
    // A stable 3-state longitudinal model x' = A x + B delta driven by a known CETI input
    // delta = K / (s + a) W (unit intensity), integrated exactly (Van Loan on the augmented
    // state). delta is recovered from the states by B+ (x'_cd - A x) with the central
    // difference x'_cd. Its error is the window mean of delta minus delta: for an
    // Ornstein-Uhlenbeck delta (variance s2, rate a) over +-T, Var(e) = s2 (2 / (4 T^2))
    // a (4/3) T^3 / 2 = a s2 T / 3 (to first order in a T). With 50000 samples the RMS of
    // e is estimated to ~1 %; allowed: 1.1 x the theory.
    let (xu, mu, md, g) = (-0.3, 0.05, 8.0, 32.174); // Routh: stable for 0 < g mu < 2.97
    let a = Matrix::from_fn(3, 3, |i, j| match (i, j) {
        (0, 0) => xu,
        (0, 2) => -g,
        (1, 0) => mu,
        (1, 1) => -3.0,
        (2, 1) => 1.0,
        _ => 0.0,
    });
    assert!(turb_lti_sim::state_space::eigenvalues(&a).unwrap().iter().all(|l| l.re < 0.0));
    let b = Matrix::from_fn(3, 1, |i, _| if i == 1 { md } else { 0.0 });
    let (k, brk) = (0.2, 1.5);
    let aa = Matrix::from_fn(4, 4, |i, j| {
        if i < 3 && j < 3 {
            a[(i, j)]
        } else if i < 3 && j == 3 {
            b[(i, 0)]
        } else if i == 3 && j == 3 {
            -brk
        } else {
            0.0
        }
    });
    let ba = Matrix::from_fn(4, 1, |i, _| if i == 3 { k } else { 0.0 });
    let dt = 0.01;
    let w = Matrix::from_fn(1, 1, |_, _| 1.0);
    let (ad, qd) = turb_lti_sim::discretize_noise(&aa, &ba, &w, dt).unwrap();
    let l = turb_lti_sim::covariance_factor(&qd).unwrap();
    use rand::SeedableRng;
    use rand_distr::{Distribution, StandardNormal};
    let mut rng = rand_pcg::Pcg64Mcg::seed_from_u64(5);
    let n = 50_000;
    let mut xs = vec![vec![0.0; 4]; n];
    for t in 1..n {
        let eta: Vec<f64> = (0..4).map(|_| StandardNormal.sample(&mut rng)).collect();
        for i in 0..4 {
            xs[t][i] = (0..4).map(|j| ad[(i, j)] * xs[t - 1][j] + l[(i, j)] * eta[j]).sum();
        }
    }
    let states: Vec<Vec<f64>> = xs.iter().map(|r| r[..3].to_vec()).collect();
    let d = ceti_from_states(&a, &b, &states, dt, None).unwrap();
    let skip = 1000; // start-up from zero
    let err2 = d[skip..n - 1]
        .iter()
        .zip(&xs[skip..n - 1])
        .map(|(a, b)| (a[0] - b[3]).powi(2))
        .sum::<f64>()
        / (n - 1 - skip) as f64;
    let s2 = k * k / (2.0 * brk);
    let theory = brk * s2 * dt / 3.0;
    assert!(
        err2.sqrt() < 1.1 * theory.sqrt(),
        "recovery error {} vs theory {}",
        err2.sqrt(),
        theory.sqrt()
    );
    assert!(
        err2.sqrt() > 0.8 * theory.sqrt(),
        "the differentiator error model: {} vs {}",
        err2.sqrt(),
        theory.sqrt()
    );
    assert!(ceti_from_states(&a, &b, &states[..2], dt, None).is_err());
}

#[test]
fn invalid_conditions_are_typed_errors() {
    let name = |r: Result<Uh60Ceti, CetiError>| match r {
        Err(CetiError::InvalidParameter(p)) => p.name,
        other => panic!("{other:?}"),
    };
    assert_eq!(name(Uh60Ceti::new(Uh60Coefficients::default(), 0.0, 15.0, 26.83)), "sigma (ft/s)");
    assert_eq!(name(Uh60Ceti::new(Uh60Coefficients::default(), -3.0, 15.0, 26.83)), "sigma (ft/s)");
    assert_eq!(name(Uh60Ceti::new(Uh60Coefficients::default(), 3.0, 0.0, 26.83)), "u0 (ft/s)");
    assert_eq!(name(Uh60Ceti::new(Uh60Coefficients::default(), 3.0, 15.0, -1.0)), "length (ft)");
    assert_eq!(
        name(Uh60Ceti::new(Uh60Coefficients::default(), f64::NAN, 15.0, 26.83)),
        "sigma (ft/s)"
    );
    assert!(FirstOrderCeti::new(0.0, 1.0).is_err());
    assert!(FirstOrderCeti::new(1.0, -1.0).is_err());
    let tfs = Uh60Ceti::thesis().transfer_functions().unwrap();
    assert!(generate(&tfs, 0.0, 10, (src(1), 0), NoiseConvention::UnitIntensity).is_err());
    // the alternative coefficient set is a value, not a code change
    let alt = Uh60Ceti::new(Uh60Coefficients::alternative(), 3.0, 15.0, 26.83).unwrap();
    let p = alt.transfer_functions().unwrap()[3].poles().unwrap();
    assert!(p.iter().any(|z| (z.re + 9.45 * 15.0 / 26.83).abs() < 1e-9), "{p:?}");
}

#[test]
fn second_order_extraction_recovers_the_collective_form() {
    // The UH-60 collective channel K (s + z) / ((s + p1)(s + p2)) with z = 33.91 U0/L = 18.96,
    // p1 = 1.46 U0/L = 0.816, p2 = 9.42 U0/L = 5.27 rad/s: generate 3e6 samples at 200 Hz, fit
    // over 0.01-20 Hz from a start a factor 2 off, and compare within 5 of the fit's standard
    // errors (linearized least squares, per-bin variance from the number of segments).
    let m = Uh60Ceti::thesis();
    let tf = m.transfer_functions().unwrap()[3].clone();
    let dt = 0.005;
    let h = generate(
        std::slice::from_ref(&tf),
        dt,
        3_000_000,
        (src(21), 0),
        NoiseConvention::UnitIntensity,
    )
    .unwrap();
    let x = column(&h, 0);
    let psd = welch(&x, &WelchParams::new(1.0 / dt).nperseg(8192)).unwrap();
    let r = 15.0 / 26.83;
    let (z, p1, p2) = (33.91 * r, 1.46 * r, 9.42 * r);
    let fit = turb_ceti::fit_second_order(&psd, 0.01, 20.0, (2.0 * z, 0.5 * p1, 2.0 * p2)).unwrap();
    eprintln!("second-order fit: {fit:?}");
    assert!((fit.gain / tf.num()[0] - 1.0).abs() < 5.0 * fit.rel_std.0, "{fit:?}");
    assert!((fit.zero_rad_s / z - 1.0).abs() < 5.0 * fit.rel_std.1, "{fit:?}");
    assert!((fit.poles_rad_s.0 / p1 - 1.0).abs() < 5.0 * fit.rel_std.2, "{fit:?}");
    assert!((fit.poles_rad_s.1 / p2 - 1.0).abs() < 5.0 * fit.rel_std.3, "{fit:?}");
    // the generic second-order form reproduces the UH-60 collective transfer function
    let generic = turb_ceti::SecondOrderCeti::new(tf.num()[0], z, (p1, p2))
        .unwrap()
        .transfer_function()
        .unwrap();
    let w = [0.1, 1.0, 10.0];
    for (a, b) in generic.freq_response(&w).iter().zip(tf.freq_response(&w)) {
        assert!((a - b).norm() < 1e-12 * b.norm());
    }
    assert!(turb_ceti::SecondOrderCeti::new(1.0, -1.0, (1.0, 2.0)).is_err());
}
