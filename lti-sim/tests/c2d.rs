//! c2d against closed forms. Tolerances: 1e-13 absolute on O(1) entries (a handful of
//! ulps after one matrix exponential of norm < 1) unless stated.

use turb_lti_sim::{
    Discretization, Interpolation, LtiError, Matrix, StateSpace, TransferFunction, c2d,
    c2d_with_input_delay, c64, discretize_noise, lsim, matrix::from_rows,
    solve_continuous_lyapunov,
};

fn m(rows: &[&[f64]]) -> Matrix {
    let v: Vec<Vec<f64>> = rows.iter().map(|r| r.to_vec()).collect();
    from_rows("test", &v, rows.first().map_or(0, |r| r.len())).unwrap()
}

fn first_order(a: f64, b: f64) -> StateSpace {
    StateSpace::new(m(&[&[-a]]), m(&[&[b]]), m(&[&[1.0]]), m(&[&[0.0]])).unwrap()
}

#[test]
fn zoh_first_order() {
    let (a, b, t) = (2.5, 3.0, 0.07);
    let d = c2d(&first_order(a, b), t, Discretization::Zoh).unwrap();
    let phi = (-a * t).exp();
    assert!((d.a()[(0, 0)] - phi).abs() < 1e-15);
    assert!((d.b()[(0, 0)] - b * (1.0 - phi) / a).abs() < 1e-14);
    assert_eq!(d.dt(), Some(t));
}

#[test]
fn zoh_second_order_oscillator() {
    // x'' = -w^2 x + u: Ad = [[c, s/w], [-w s, c]], Bd = [(1 - c)/w^2, s/w].
    let (w, t) = (3.0, 0.2);
    let sys = StateSpace::new(
        m(&[&[0.0, 1.0], &[-w * w, 0.0]]),
        m(&[&[0.0], &[1.0]]),
        m(&[&[1.0, 0.0]]),
        m(&[&[0.0]]),
    )
    .unwrap();
    let d = c2d(&sys, t, Discretization::Zoh).unwrap();
    let (c, s) = ((w * t).cos(), (w * t).sin());
    let ad = m(&[&[c, s / w], &[-w * s, c]]);
    let bd = m(&[&[(1.0 - c) / (w * w)], &[s / w]]);
    for i in 0..2 {
        for j in 0..2 {
            assert!((d.a()[(i, j)] - ad[(i, j)]).abs() < 1e-14);
        }
        assert!((d.b()[(i, 0)] - bd[(i, 0)]).abs() < 1e-14);
    }
}

#[test]
fn foh_first_order_closed_form() {
    // G = 1/(s + a): G1 = (1 - phi)/a, G2 = (T - (1 - phi)/a) / (a T).
    let (a, t) = (1.7, 0.3);
    let d = c2d(&first_order(a, 1.0), t, Discretization::Foh).unwrap();
    let phi = (-a * t).exp();
    let g1 = (1.0 - phi) / a;
    let g2 = (t - g1) / (a * t);
    assert!((d.a()[(0, 0)] - phi).abs() < 1e-15);
    assert!((d.b()[(0, 0)] - (g1 - g2 + phi * g2)).abs() < 1e-14);
    assert!((d.d()[(0, 0)] - g2).abs() < 1e-14);
}

#[test]
fn foh_is_exact_for_a_ramp_second_order() {
    // G = w^2 / (s^2 + 2 z w s + w^2) driven by u = t: exact response
    // y = t - 2z/w + e^{-z w t} (2z/w cos(wd t) + (2z^2 - 1)/wd sin(wd t)).
    let (w, z, t) = (2.0, 0.3, 0.05);
    let sys = TransferFunction::new(&[w * w], &[1.0, 2.0 * z * w, w * w])
        .unwrap()
        .to_state_space()
        .unwrap();
    let wd = w * (1.0 - z * z).sqrt();
    let time: Vec<f64> = (0..200).map(|k| k as f64 * t).collect();
    let r = lsim(&sys, &time, &time, None, Interpolation::Foh).unwrap();
    for (k, &tk) in time.iter().enumerate() {
        let exact = tk - 2.0 * z / w
            + (-z * w * tk).exp()
                * (2.0 * z / w * (wd * tk).cos() + (2.0 * z * z - 1.0) / wd * (wd * tk).sin());
        assert!((r.output(k, 0) - exact).abs() < 1e-12, "k {k}: {} vs {exact}", r.output(k, 0));
    }
}

fn tustin_substitution(g: &TransferFunction, t: f64, w: f64) -> c64 {
    // s = (2/T)(z - 1)/(z + 1) at z = exp(j w T)
    let z = c64::new((w * t).cos(), (w * t).sin());
    let s = (z - 1.0) / (z + 1.0) * (2.0 / t);
    let num = g.num().iter().fold(c64::new(0.0, 0.0), |acc, &c| acc * s + c);
    let den = g.den().iter().fold(c64::new(0.0, 0.0), |acc, &c| acc * s + c);
    num / den
}

#[test]
fn tustin_first_and_second_order_equal_the_bilinear_substitution() {
    let t = 0.1;
    let g1 = TransferFunction::new(&[3.0], &[1.0, 2.0]).unwrap();
    let g2 = TransferFunction::new(&[1.0, 0.5, 4.0], &[1.0, 0.8, 4.0]).unwrap();
    for g in [&g1, &g2] {
        let d =
            c2d(&g.to_state_space().unwrap(), t, Discretization::Tustin { prewarp_rad_s: None })
                .unwrap();
        let omegas = [0.01, 0.3, 1.0, 5.0, 20.0];
        let h = d.freq_response(&omegas).unwrap();
        for (hw, &w) in h.iter().zip(&omegas) {
            let exact = tustin_substitution(g, t, w);
            assert!((hw[(0, 0)] - exact).norm() < 1e-12 * exact.norm().max(1.0), "w {w}");
        }
    }
    // first order closed form: Ad = (2 - aT)/(2 + aT)
    let d = c2d(&g1.to_state_space().unwrap(), t, Discretization::Tustin { prewarp_rad_s: None })
        .unwrap();
    assert!((d.a()[(0, 0)] - (2.0 - 2.0 * t) / (2.0 + 2.0 * t)).abs() < 1e-15);
}

#[test]
fn tustin_prewarp_matches_at_the_prewarp_frequency() {
    let t = 0.2;
    let w0 = 6.0;
    let g = TransferFunction::new(&[36.0], &[1.0, 1.2, 36.0]).unwrap();
    let d =
        c2d(&g.to_state_space().unwrap(), t, Discretization::Tustin { prewarp_rad_s: Some(w0) })
            .unwrap();
    let hd = d.freq_response(&[w0]).unwrap()[0][(0, 0)];
    let hc = g.freq_response(&[w0])[0];
    assert!((hd - hc).norm() < 1e-12 * hc.norm(), "{hd} vs {hc}");
    // without prewarp the resonance is shifted: the responses differ visibly
    let plain =
        c2d(&g.to_state_space().unwrap(), t, Discretization::Tustin { prewarp_rad_s: None })
            .unwrap();
    let hp = plain.freq_response(&[w0]).unwrap()[0][(0, 0)];
    assert!((hp - hc).norm() > 0.1 * hc.norm());
    assert!(matches!(
        c2d(&g.to_state_space().unwrap(), t, Discretization::Tustin { prewarp_rad_s: Some(20.0) }),
        Err(LtiError::InvalidParameter(p)) if p.name == "prewarp_rad_s"
    ));
}

#[test]
fn fractional_input_delay_is_exact() {
    let t = 0.1;
    // G = 1/(s + 1) and G = (s + 2)/(s + 1) = 1 + 1/(s+1) (feedthrough delayed too)
    for (num, dgain) in [(vec![1.0], 0.0), (vec![1.0, 2.0], 1.0)] {
        let g = TransferFunction::new(&num, &[1.0, 1.0]).unwrap().to_state_space().unwrap();
        for &tau in &[0.0, 0.03, 0.1, 0.35, 0.3, 1.234] {
            let d = c2d_with_input_delay(&g, t, tau).unwrap();
            let time: Vec<f64> = (0..60).map(|k| k as f64 * t).collect();
            let u = vec![1.0; time.len()];
            let r = lsim(&d, &u, &time, None, Interpolation::Zoh).unwrap();
            for (k, &tk) in time.iter().enumerate() {
                // G = D + 1/(s + 1): y = D u(t - tau) + 1 - e^{-(t - tau)} once t >= tau
                let exact = if tk < tau - 1e-12 { 0.0 } else { dgain + 1.0 - (-(tk - tau)).exp() };
                assert!(
                    (r.output(k, 0) - exact).abs() < 1e-13,
                    "tau {tau} k {k}: {} vs {exact}",
                    r.output(k, 0)
                );
            }
        }
    }
}

#[test]
fn covariance_exact_first_order() {
    // x' = -a x + w, intensity q: stationary variance s2 = q/(2a), Qd = s2 (1 - e^{-2aT}).
    let (a, q, t) = (0.8, 2.0, 0.37);
    let (ad, qd) = discretize_noise(&m(&[&[-a]]), &m(&[&[1.0]]), &m(&[&[q]]), t).unwrap();
    let phi = (-a * t).exp();
    assert!((ad[(0, 0)] - phi).abs() < 1e-15);
    let s2 = q / (2.0 * a);
    assert!((qd[(0, 0)] - s2 * (1.0 - phi * phi)).abs() < 1e-14);
}

#[test]
fn covariance_exact_is_stationary_second_order() {
    // P from the Lyapunov equation A P + P A' = -G W G' must satisfy P = Ad P Ad' + Qd.
    let a = m(&[&[0.0, 1.0], &[-4.0, -0.6]]);
    let g = m(&[&[0.3], &[1.0]]);
    let w = m(&[&[std::f64::consts::PI]]);
    let q = &(&g * &w) * g.transpose();
    let p = solve_continuous_lyapunov(&a, &(&q * faer::Scale(-1.0))).unwrap();
    let (ad, qd) = discretize_noise(&a, &g, &w, 0.25).unwrap();
    let rhs = &(&(&ad * &p) * ad.transpose()) + &qd;
    for i in 0..2 {
        for j in 0..2 {
            assert!((rhs[(i, j)] - p[(i, j)]).abs() < 1e-13, "{rhs:?} vs {p:?}");
        }
    }
}

#[test]
fn c2d_rejects_bad_steps_and_discrete_input() {
    let g = first_order(1.0, 1.0);
    for dt in [0.0, -0.1, f64::NAN, f64::INFINITY] {
        assert!(matches!(
            c2d(&g, dt, Discretization::Zoh),
            Err(LtiError::InvalidParameter(p)) if p.name == "dt"
        ));
    }
    let d = c2d(&g, 0.1, Discretization::Zoh).unwrap();
    assert!(matches!(c2d(&d, 0.1, Discretization::Zoh), Err(LtiError::WrongDomain { .. })));
    assert!(matches!(
        c2d_with_input_delay(&g, 0.1, -0.2),
        Err(LtiError::InvalidParameter(p)) if p.name == "delay_s"
    ));
}
