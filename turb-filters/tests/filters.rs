//! Forming filters against the spectra, predicted variances against closed forms,
//! determinism, sign conventions and validation.

use turb_filters::forming::{NoiseChannel, channel_system};
use turb_filters::{FilterError, GustConfig, Method, RateSigns, SinusoidOptions};
use turb_spectra::{Component, LengthUnit, Model, Specification, Spectra, TurbulenceParams};

const V: f64 = 15.0;

fn table2(spec: Specification) -> TurbulenceParams {
    TurbulenceParams::low_altitude(spec, 20.0, 15.0, 26.0, LengthUnit::Feet).unwrap()
}

/// |H(j w)|^2 of each component from the channel systems, at w.
fn filter_power(model: Model, p: &TurbulenceParams, w: f64, signs: RateSigns) -> [f64; 6] {
    let mut out = [0.0; 6];
    for nc in NoiseChannel::ALL {
        let sys = channel_system(model, p, nc, V, signs).unwrap();
        let h = sys.freq_response(&[w]).unwrap();
        for (k, &i) in nc.outputs().iter().enumerate() {
            out[i] = h[0][(k, 0)].norm_sqr();
        }
    }
    out
}

#[test]
fn dryden_filters_are_exact_spectral_factors() {
    for spec in [Specification::MilF8785C, Specification::MilHdbk1797] {
        let p = table2(spec);
        let s = Spectra::new(Model::Dryden, p);
        for k in -30..=30 {
            let w = 10f64.powf(k as f64 / 10.0);
            let h2 = filter_power(Model::Dryden, &p, w, RateSigns::default());
            for c in Component::ALL {
                let phi = s.temporal(c, w, V).unwrap();
                assert!(
                    (h2[c.index()] / phi - 1.0).abs() < 1e-12,
                    "{spec:?} {c:?} w {w}: {} vs {phi}",
                    h2[c.index()]
                );
            }
        }
    }
}

#[test]
fn von_karman_rational_filters_within_a_quarter_db() {
    // turbulence.md: within 0.25 dB of the exact spectrum for L omega / V <= 10.
    let p = table2(Specification::MilF8785C);
    let s = Spectra::new(Model::VonKarman, p);
    let mut worst = 0.0f64;
    for c in Component::ALL {
        let l = p.length()[match c {
            Component::U => 0,
            Component::V | Component::R => 1,
            _ => 2,
        }];
        for k in 0..=200 {
            let w = 10f64.powf(-3.0 + 4.0 * k as f64 / 200.0) * V / l; // L w / V from 1e-3 to 10
            let h2 = filter_power(Model::VonKarman, &p, w, RateSigns::default())[c.index()];
            let db = 10.0 * (h2 / s.temporal(c, w, V).unwrap()).log10();
            worst = worst.max(db.abs());
            assert!(db.abs() <= 0.25, "{c:?} at L w / V = {}: {db} dB", l * w / V);
        }
    }
    eprintln!("von Karman rational filters: worst {worst:.3} dB for L w / V <= 10");
}

#[test]
fn predicted_variances_equal_the_closed_forms() {
    // u is first order, tau = L_u / V. Closed forms (turbulence.md section 5 and the
    // discretize module): zoh (2 tau / T) tanh(T / 2 tau), tustin 1 / (1 + T / 2 tau),
    // recursive 1 / (1 - V T / 2 L), exact 1; all times sigma_u^2. Tolerance 1e-12: these
    // go through a discrete Lyapunov solve of size 1.
    let p = table2(Specification::MilF8785C);
    let (s2, l) = (p.sigma()[0].powi(2), p.length()[0]);
    let tau = l / V;
    for dt in [0.01, 0.5, 1.2] {
        let pred = |m: Method| {
            GustConfig::new(Model::Dryden, p, V, dt)
                .method(m)
                .check()
                .unwrap()
                .predicted_variance(0)
                .unwrap()[0]
                / s2
        };
        let x = dt / (2.0 * tau);
        assert!((pred(Method::Zoh) - x.tanh() / x).abs() < 1e-12, "zoh dt {dt}");
        assert!((pred(Method::Tustin) - 1.0 / (1.0 + x)).abs() < 1e-12, "tustin dt {dt}");
        assert!(
            (pred(Method::Recursive) - 1.0 / (1.0 - V * dt / (2.0 * l))).abs() < 1e-12,
            "recursive dt {dt}"
        );
        assert!((pred(Method::Exact) - 1.0).abs() < 1e-12, "exact dt {dt}");
    }
    // exact reproduces every Dryden component's variance (sigma^2 for u v w, the spectrum
    // integral for p q r) at any step; the filters' variance equals the spectrum's
    let cfg = GustConfig::new(Model::Dryden, p, V, 0.7).method(Method::Exact).check().unwrap();
    let (pred, filt) = (cfg.predicted_variance(0).unwrap(), cfg.filter_variance().unwrap());
    let s = Spectra::new(Model::Dryden, p);
    for c in Component::ALL {
        let target = s.variance(c);
        assert!(
            (pred[c.index()] / target - 1.0).abs() < 1e-9,
            "{c:?}: {} vs {target}",
            pred[c.index()]
        );
        assert!((filt[c.index()] / target - 1.0).abs() < 1e-9, "{c:?}");
    }
    // the von Karman rational filters carry 96-97 % of sigma^2 for u, v, w
    let vk =
        GustConfig::new(Model::VonKarman, p, V, 0.01).check().unwrap().filter_variance().unwrap();
    for (i, (var, sigma)) in vk.iter().zip(p.sigma()).enumerate() {
        let ratio = var / sigma.powi(2);
        assert!((0.955..0.975).contains(&ratio), "axis {i}: {ratio}");
    }
}

#[test]
fn specifications_give_identical_realizations() {
    let a = table2(Specification::MilF8785C);
    let b = a.to_spec(Specification::MilHdbk1797);
    for model in [Model::Dryden, Model::VonKarman] {
        for m in [Method::Zoh, Method::Exact, Method::Fft] {
            let ga = GustConfig::new(model, a, V, 0.05)
                .method(m)
                .seed(3)
                .check()
                .unwrap()
                .generate(500, 0)
                .unwrap();
            let gb = GustConfig::new(model, b, V, 0.05)
                .method(m)
                .seed(3)
                .check()
                .unwrap()
                .generate(500, 0)
                .unwrap();
            assert_eq!(ga, gb, "{model:?} {m:?}");
        }
    }
}

#[test]
fn determinism_streaming_block_and_threads() {
    let p = table2(Specification::MilF8785C);
    let methods = [
        Method::Zoh,
        Method::Tustin,
        Method::Recursive,
        Method::Exact,
        Method::Sinusoids(SinusoidOptions { n_terms: 64, ..Default::default() }),
    ];
    // The block fill (the batch kernel with one lane) equals the step, bit for bit, for the
    // Dryden and the higher-order von Karman filters.
    for (model, m) in
        [Model::Dryden, Model::VonKarman].into_iter().flat_map(|x| methods.map(|m| (x, m)))
    {
        let Ok(cfg) = GustConfig::new(model, p, V, 0.01).method(m).seed(11).check() else {
            continue; // the recursion is Dryden's only
        };
        let block = cfg.generate(2000, 0).unwrap();
        let mut g = cfg.generator(0).unwrap();
        let streamed: Vec<[f64; 6]> = (0..2000).map(|_| g.step()).collect();
        assert_eq!(block.samples, streamed, "{m:?}");
        let mut g2 = cfg.generator(0).unwrap();
        let mut buf = vec![[0.0; 6]; 700];
        g2.fill(&mut buf);
        assert_eq!(&buf[..], &streamed[..700]);
        assert_ne!(
            cfg.generate(10, 1).unwrap().samples,
            block.samples[..10].to_vec(),
            "realizations differ"
        );
        let other = GustConfig::new(model, p, V, 0.01).method(m).seed(12).check().unwrap();
        assert_ne!(
            other.generate(10, 0).unwrap().samples,
            block.samples[..10].to_vec(),
            "seeds differ"
        );
    }
    let cfg =
        GustConfig::new(Model::VonKarman, p, V, 0.01).method(Method::Zoh).seed(5).check().unwrap();
    let one = rayon::ThreadPoolBuilder::new().num_threads(1).build().unwrap();
    let two = rayon::ThreadPoolBuilder::new().num_threads(2).build().unwrap();
    let e1 = one.install(|| cfg.ensemble(1000, 6).unwrap());
    let e2 = two.install(|| cfg.ensemble(1000, 6).unwrap());
    assert_eq!(e1, e2);
    assert_eq!(e1[4], cfg.generate(1000, 4).unwrap());
}

fn corr(a: &[f64], b: &[f64]) -> f64 {
    let n = a.len() as f64;
    let (ma, mb) = (a.iter().sum::<f64>() / n, b.iter().sum::<f64>() / n);
    let cov: f64 = a.iter().zip(b).map(|(x, y)| (x - ma) * (y - mb)).sum();
    let va: f64 = a.iter().map(|x| (x - ma).powi(2)).sum();
    let vb: f64 = b.iter().map(|y| (y - mb).powi(2)).sum();
    cov / (va * vb).sqrt()
}

#[test]
fn rate_signs_follow_the_convention() {
    // q is +-(1/V) dw/dt low-passed with tau_q = 4 b / (pi V) (2.2 s here), r likewise from v
    // with tau_r: correlate q[k] with the increment w[k] - w[k - d] over d = tau / dt
    // samples, the time scale q responds on. With N = 200000 samples (4000 s, ~1000
    // correlation times) the standard error of a correlation is below 0.05, and the
    // measured magnitudes are ~0.8 (exact and fft agree), so the sign is certain.
    let p = table2(Specification::MilF8785C);
    for signs in [RateSigns::PlusQMinusR, RateSigns::PlusQPlusR, RateSigns::MinusQPlusR] {
        let (sq, sr) = signs.signs();
        for m in [Method::Exact, Method::Fft] {
            let g = GustConfig::new(Model::Dryden, p, V, 0.02)
                .method(m)
                .signs(signs)
                .seed(1)
                .check()
                .unwrap()
                .generate(200_000, 0)
                .unwrap();
            let (v, w, q, r) = (g.component(1), g.component(2), g.component(4), g.component(5));
            let (tq, tr) = turb_filters::forming::rate_time_constants(26.0, V);
            let (dq, dr) = ((tq / 0.02) as usize, (tr / 0.02) as usize);
            let dw: Vec<f64> = (dq..w.len()).map(|k| w[k] - w[k - dq]).collect();
            let dv: Vec<f64> = (dr..v.len()).map(|k| v[k] - v[k - dr]).collect();
            let cq = corr(&q[dq..], &dw);
            let cr = corr(&r[dr..], &dv);
            eprintln!("{signs:?} {m:?}: corr(q, dw) {cq:.3}, corr(r, dv) {cr:.3}");
            assert!(cq * sq > 0.2, "{signs:?} {m:?}: corr(q, dw) = {cq}");
            assert!(cr * sr > 0.2, "{signs:?} {m:?}: corr(r, dv) = {cr}");
        }
    }
}

#[test]
fn bad_configurations_are_typed_errors() {
    let p = table2(Specification::MilF8785C);
    let name = |r: Result<turb_filters::ValidGustConfig, FilterError>| match r {
        Err(FilterError::InvalidParameter(p)) => p.name.to_string(),
        Err(FilterError::Spectra(turb_spectra::SpectraError::InvalidParameter(p))) => {
            p.name.to_string()
        }
        Err(e) => format!("other: {e}"),
        Ok(_) => "ok".into(),
    };
    for v in [0.0, -15.0, f64::NAN] {
        assert_eq!(name(GustConfig::new(Model::Dryden, p, v, 0.01).check()), "airspeed");
    }
    for dt in [0.0, -0.01, f64::INFINITY] {
        assert_eq!(name(GustConfig::new(Model::Dryden, p, V, dt).check()), "dt");
    }
    // recursive: V T / L >= 2 with the 1797 length of w (10 ft): V = 15, dt = 1.5 -> 2.25
    let e = name(GustConfig::new(Model::Dryden, p, V, 1.5).method(Method::Recursive).check());
    assert!(e.contains("length_w"), "{e}");
    let e = GustConfig::new(Model::VonKarman, p, V, 0.01)
        .method(Method::Recursive)
        .check()
        .unwrap_err();
    assert!(matches!(e, FilterError::NotApplicable(_)), "{e}");
    let bad = SinusoidOptions { n_terms: 0, ..Default::default() };
    assert_eq!(
        name(GustConfig::new(Model::Dryden, p, V, 0.01).method(Method::Sinusoids(bad)).check()),
        "n_terms"
    );
    let bad = SinusoidOptions { omega_min_rad_s: 500.0, ..Default::default() };
    assert_eq!(
        name(GustConfig::new(Model::Dryden, p, V, 0.01).method(Method::Sinusoids(bad)).check()),
        "omega_min_rad_s"
    );
    let fft = GustConfig::new(Model::Dryden, p, V, 0.01).method(Method::Fft).check().unwrap();
    assert!(matches!(fft.generator(0), Err(FilterError::NotApplicable(_))));
    let sin = GustConfig::new(Model::Dryden, p, V, 0.01)
        .method(Method::Sinusoids(SinusoidOptions { n_terms: 8, ..Default::default() }))
        .check()
        .unwrap();
    assert!(sin.generator(0).unwrap().set_airspeed(20.0).is_err());
    let mut g = GustConfig::new(Model::Dryden, p, V, 0.01).check().unwrap().generator(0).unwrap();
    assert!(g.set_airspeed(-1.0).is_err());
}

/// The fft method's predicted variance is that of an `n_steps` record: with no record (0 or
/// 1 steps) it is an error naming `n_steps`, never an empty sum of zeros; with a record, the
/// variance of u is positive and below sigma^2 (the grid drops the band above Nyquist).
#[test]
fn fft_predicted_variance_needs_a_record_length() {
    let p = table2(Specification::MilF8785C);
    let cfg = GustConfig::new(Model::VonKarman, p, V, 0.01).method(Method::Fft).check().unwrap();
    for n in [0, 1] {
        match cfg.predicted_variance(n) {
            Err(FilterError::InvalidParameter(p)) if p.name == "n_steps" => {
                assert_eq!(p.value, n.to_string())
            }
            other => panic!("n_steps {n}: {other:?}"),
        }
    }
    let v = cfg.predicted_variance(4096).unwrap()[0];
    assert!(v > 0.0 && v < p.sigma()[0].powi(2), "{v}");
}

/// The FFT method's shaping carries each axis's MIL spectrum (`sum_n |F_na|^2 = pi Phi_a`,
/// q and r through the rate filters from w and v: an identity of MIL-F-8785C's rate spectra)
/// and makes q and r coherent with w and v and with nothing else.
#[test]
fn the_shaping_carries_every_axis_spectrum_and_the_rate_cross_spectra() {
    use turb_filters::RateSigns;
    use turb_filters::fft::shaping;
    let axes = [Component::U, Component::V, Component::W, Component::P, Component::Q, Component::R];
    for model in [Model::Dryden, Model::VonKarman] {
        let sp = Spectra::new(model, table2(Specification::MilF8785C));
        for w in [0.05, 0.3, 1.0, 4.0, 30.0] {
            let f = shaping(&sp, V, RateSigns::default(), w).unwrap();
            for (a, c) in axes.iter().enumerate() {
                let power: f64 = f.iter().map(|n| n[a].norm_sqr()).sum();
                let expected = std::f64::consts::PI * sp.temporal(*c, w, V).unwrap();
                assert!(
                    (power / expected - 1.0).abs() < 1e-12,
                    "{model:?} {c:?} at {w}: {power} vs {expected}"
                );
            }
            // q shares w's noise alone, r v's alone: coherence 1 with them, 0 with the rest
            let noise_of = |a: usize| (0..4).filter(|&n| f[n][a].norm() > 0.0).collect::<Vec<_>>();
            assert_eq!(noise_of(4), noise_of(2));
            assert_eq!(noise_of(5), noise_of(1));
            assert_eq!(noise_of(0), vec![0]);
            assert_eq!(noise_of(3), vec![3]);
        }
    }
}

/// The shaped synthesis: an output whose shaping is `g` times another's is `g` times it,
/// sample for sample; and the mean square of a record (a whole period, so Parseval holds)
/// has the expectation `sum_k (dw / pi) |F(w_k)|^2`, each term exponentially distributed
/// (Rayleigh amplitudes), so the mean over R records has the standard error
/// `sqrt(sum_k m_k^2 / R)`.
#[test]
fn the_shaped_synthesis_has_its_covariance_and_its_identities() {
    use num_complex::Complex;
    use turb_filters::shaped::synthesize_shaped;
    use turb_lti_sim::NoiseSource;
    let (k, a, g, dt, n) = (2.0, 1.5, -2.5, 0.01, 4096usize);
    let h = |w: f64| Complex::new(k, 0.0) / Complex::new(a, w);
    let shape = |w: f64| Some(vec![vec![h(w)], vec![h(w) * g]]);
    let noise = NoiseSource::new(3, "test.shaped");
    let records = 200u64;
    let mut squares = Vec::new();
    for r in 0..records {
        let mut rngs = [noise.channel(r, 0)];
        let x = synthesize_shaped(&shape, 2, (n, n), dt, &mut rngs).unwrap();
        for (x0, x1) in x[0].iter().zip(&x[1]) {
            assert!((x1 - g * x0).abs() <= 1e-12 * (1.0 + x0.abs()), "{x0} {x1}");
        }
        squares.push(x[0].iter().map(|v| v * v).sum::<f64>() / n as f64);
    }
    let dw = 2.0 * std::f64::consts::PI / (n as f64 * dt);
    let terms: Vec<f64> =
        (1..n / 2).map(|j| dw / std::f64::consts::PI * h(j as f64 * dw).norm_sqr()).collect();
    let expected: f64 = terms.iter().sum();
    let se = (terms.iter().map(|m| m * m).sum::<f64>() / records as f64).sqrt();
    let mean = squares.iter().sum::<f64>() / records as f64;
    assert!((mean - expected).abs() < 5.0 * se, "{mean} vs {expected} (se {se})");
    // the same streams give the same record; a shaping of the wrong size is an error
    let mut again = [noise.channel(0, 0)];
    let first = synthesize_shaped(&shape, 2, (n, n), dt, &mut again).unwrap();
    let mut rngs = [noise.channel(0, 0)];
    assert_eq!(first, synthesize_shaped(&shape, 2, (n, n), dt, &mut rngs).unwrap());
    let e = synthesize_shaped(&shape, 3, (n, n), dt, &mut rngs).unwrap_err().to_string();
    assert!(e.contains("not 3 outputs by 1 noises"), "{e}");
    assert!(synthesize_shaped(&shape, 2, (n, n - 1), dt, &mut rngs).is_err());
}
