//! The Hybrid model and the CETI equivalent of a gust history.

use turb_ade::hybrid::HybridModel;
use turb_ceti::{FirstOrderCeti, NoiseConvention, Uh60Ceti, generate, predicted_variance};
use turb_lti_sim::TransferFunction;
use turb_vehicles::presets;

fn model() -> (HybridModel, turb_vehicles::LinearVehicle) {
    let iris = presets::preset("iris-plus-longitudinal").unwrap().unwrap();
    let uh60 = presets::uh60().unwrap();
    let h =
        HybridModel::new(&iris, FirstOrderCeti::new(0.3, 1.2).unwrap(), &uh60, Uh60Ceti::thesis())
            .unwrap();
    (h, iris)
}

#[test]
fn hybrid_components_follow_their_definitions() {
    let (h, iris) = model();
    // Iris ADE with M_q = 0 (thesis eq. 25): u_t = m delta', m = (Bt . B) / (Bt . Bt) with
    // Bt = (-Xu, -Mu, 0), B = (0, M_delta, 0): m = -Mu M_delta / (Xu^2 + Mu^2)
    let (xu, mu, md) = (iris.a()[(0, 0)], iris.a()[(1, 0)], iris.a()[(1, 3)]);
    assert!((h.u_per_delta - (-mu * md / (xu * xu + mu * mu))).abs() < 1e-12 * h.u_per_delta.abs());
    // w_t = (Z_col / Z_w) delta_col, bit for bit against the collective channel of the same seed
    let uh60 = presets::uh60().unwrap();
    assert_eq!(h.w_per_col, uh60.b()[(2, 3)] / uh60.a()[(2, 2)]);
    let dt = 0.01;
    let n = 400_000;
    let noise = (turb_ceti::NoiseSource::new(77, turb_ade::hybrid::HYBRID_STREAM), 0);
    let g = h.generate(dt, n, noise).unwrap();
    let lag = TransferFunction::new(&[20.0], &[1.0, 20.0]).unwrap();
    let lagged =
        FirstOrderCeti::new(0.3, 1.2).unwrap().transfer_function().unwrap().series(&lag).unwrap();
    let col = Uh60Ceti::thesis().transfer_functions().unwrap()[3].clone();
    let tfs = [lagged.clone(), lagged, col];
    let raw = generate(&tfs, dt, n, noise, NoiseConvention::UnitIntensity).unwrap();
    assert_eq!(g.names(), ["u", "v", "w", "p", "q", "r"]);
    assert_eq!(g.units(), ["ft/s", "ft/s", "ft/s", "rad/s", "rad/s", "rad/s"]);
    let (gu, gv, gw) = (g.channel("u").unwrap(), g.channel("v").unwrap(), g.channel("w").unwrap());
    for (k, r) in raw.iter().enumerate() {
        assert_eq!(gw[k], h.w_per_col * r[2]);
        assert_eq!(gu[k], 0.2 * h.u_per_delta * r[0]);
        for rate in ["p", "q", "r"] {
            assert_eq!(g.channel(rate).unwrap()[k], 0.0);
        }
    }
    // u_t and v_t: the same variance (0.2 m)^2 var(delta'), independent noise. Sample
    // correlation of independent series over N_eff ~ N dt / (2 tau) (tau ~ 1 / 1.2 s)
    // samples has standard deviation 1 / sqrt(N_eff); allowed 5 of those.
    let var = predicted_variance(&tfs[..1], dt, NoiseConvention::UnitIntensity).unwrap()[0]
        * (0.2 * h.u_per_delta).powi(2);
    let mean_product =
        |a: &[f64], b: &[f64]| a.iter().zip(b).map(|(x, y)| x * y).sum::<f64>() / n as f64;
    let (su, sv) = (mean_product(gu, gu), mean_product(gv, gv));
    let cuv = mean_product(gu, gv) / (su * sv).sqrt();
    let n_eff = n as f64 * dt * 1.2 / 2.0;
    // sample variance of an OU-like process: relative sd sqrt(2 / N_eff)
    let rel = 5.0 * (2.0 / n_eff).sqrt();
    assert!((su / var - 1.0).abs() < rel && (sv / var - 1.0).abs() < rel, "{su} {sv} vs {var}");
    assert!(cuv.abs() < 5.0 / n_eff.sqrt(), "corr(u_t, v_t) = {cuv}");
}

#[test]
fn ceti_equivalent_is_the_least_squares_control() {
    // delta = B+ Bt x_g minimizes ||B delta - Bt x_g||: the residual is orthogonal to range(B)
    let v = presets::nasa_quad().unwrap();
    let gusts: Vec<[f64; 6]> = (0..50)
        .map(|k| {
            let t = k as f64 * 0.1;
            [
                t.sin(),
                (1.3 * t).cos(),
                0.5 * (0.7 * t).sin(),
                0.01 * t.cos(),
                0.02 * (2.0 * t).sin(),
                0.005,
            ]
        })
        .collect();
    let names = turb_vehicles::GUST_SIGNALS.map(String::from).to_vec();
    let units = v.gust_units().map(String::from).to_vec();
    let signals = turb_lti_sim::Signals::from_frames(0.1, names, units, &gusts).unwrap();
    let d = turb_ade::ceti_equivalent(&v, &signals).unwrap();
    assert_eq!(d.names(), v.input_names());
    let mut dk = vec![0.0; 4];
    for (k, g) in gusts.iter().enumerate() {
        d.frame(k, &mut dk);
        let r: Vec<f64> = (0..9)
            .map(|i| {
                (0..4).map(|j| v.b()[(i, j)] * dk[j]).sum::<f64>()
                    - (0..6).map(|j| v.bt()[(i, j)] * g[j]).sum::<f64>()
            })
            .collect();
        for j in 0..4 {
            let dot: f64 = (0..9).map(|i| v.b()[(i, j)] * r[i]).sum();
            let scale: f64 = (0..9).map(|i| v.b()[(i, j)].abs()).sum::<f64>()
                * r.iter().map(|x| x.abs()).sum::<f64>().max(1e-300);
            assert!(dot.abs() <= 1e-12 * scale.max(1e-12), "B' r != 0: {dot}");
        }
    }
    // gusts in other units are refused, naming the channel
    let metres = turb_lti_sim::Signals::from_frames(
        0.1,
        turb_vehicles::GUST_SIGNALS.map(String::from).to_vec(),
        ["m/s", "m/s", "m/s", "rad/s", "rad/s", "rad/s"].map(String::from).to_vec(),
        &gusts,
    )
    .unwrap();
    let e = turb_ade::ceti_equivalent(&v, &metres).unwrap_err().to_string();
    assert!(e.contains("'u'") && e.contains("m/s"), "{e}");
}

#[test]
fn the_closed_form_u_rms_is_the_lyapunov_variance_and_the_calibration_hits_its_sigma() {
    let (h, _) = model();
    // oracle: the covariance-exact variance of the lagged input (Lyapunov, turb-ceti)
    let lag = TransferFunction::new(&[h.lag_per_s], &[1.0, h.lag_per_s]).unwrap();
    let lagged = h.iris.transfer_function().unwrap().series(&lag).unwrap();
    let var = predicted_variance(&[lagged], 0.01, NoiseConvention::UnitIntensity).unwrap()[0];
    let expected = HybridModel::THESIS_LATERAL_SCALE * h.u_per_delta.abs() * var.sqrt();
    assert!((h.u_rms_closed_form() / expected - 1.0).abs() < 1e-12);
    let sigma = 2.06;
    let scale = h.calibrated_scale(sigma).unwrap();
    let calibrated = h.clone().with_lateral_scale(scale).unwrap();
    assert!((calibrated.u_rms_closed_form() / sigma - 1.0).abs() < 1e-12);
    assert_eq!(calibrated.lateral_scale, scale);
    for bad in [0.0, -1.0, f64::NAN, f64::INFINITY] {
        assert!(h.calibrated_scale(bad).is_err(), "{bad}");
        assert!(h.clone().with_lateral_scale(bad).is_err(), "{bad}");
    }
}
