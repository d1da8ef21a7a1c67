//! Transfer functions, connections, poles, zeros, DC gain, frequency response, model files
//! and the validation of every constructor.

use turb_lti_sim::{LtiError, Matrix, StateSpace, TransferFunction, c64, matrix::from_rows};

fn m(rows: &[&[f64]]) -> Matrix {
    let v: Vec<Vec<f64>> = rows.iter().map(|r| r.to_vec()).collect();
    from_rows("test", &v, rows.first().map_or(0, |r| r.len())).unwrap()
}

fn sorted_re(mut v: Vec<c64>) -> Vec<c64> {
    v.sort_by(|a, b| a.re.total_cmp(&b.re).then(a.im.total_cmp(&b.im)));
    v
}

#[test]
fn tf_to_ss_matches_scipy_tf2ss_layout_and_response() {
    // scipy.signal.tf2ss([1, 3, 2], [1, 5, 6, 4]) gives A = [[-5, -6, -4], [1, 0, 0], [0, 1, 0]],
    // B = e1, C = [1, 3, 2], D = 0 (controller canonical form).
    let g = TransferFunction::new(&[1.0, 3.0, 2.0], &[2.0, 10.0, 12.0, 8.0]).unwrap();
    let ss = g.to_state_space().unwrap();
    assert_eq!(ss.a()[(0, 0)], -5.0);
    assert_eq!(ss.a()[(0, 2)], -4.0);
    assert_eq!(ss.a()[(1, 0)], 1.0);
    assert_eq!(ss.c()[(0, 0)], 0.5);
    let w = [0.0, 0.2, 1.0, 7.0];
    let h_tf = g.freq_response(&w);
    let h_ss = ss.freq_response(&w).unwrap();
    for (a, b) in h_tf.iter().zip(&h_ss) {
        assert!((a - b[(0, 0)]).norm() < 1e-14);
    }
    // biproper: D = b0 after padding
    let p = TransferFunction::new(&[2.0, 1.0], &[1.0, 3.0]).unwrap().to_state_space().unwrap();
    assert_eq!(p.d()[(0, 0)], 2.0);
    assert_eq!(p.c()[(0, 0)], 1.0 - 2.0 * 3.0);
    assert!(matches!(
        TransferFunction::new(&[1.0, 0.0, 0.0], &[1.0, 1.0]).unwrap().to_state_space(),
        Err(LtiError::Improper { num: 2, den: 1 })
    ));
}

#[test]
fn poles_zeros_dc_gain() {
    // (s + 2)(s + 3) / ((s + 1)(s + 4)(s + 5))
    let g = TransferFunction::new(&[1.0, 5.0, 6.0], &[1.0, 10.0, 29.0, 20.0]).unwrap();
    let poles = sorted_re(g.poles().unwrap());
    for (p, e) in poles.iter().zip([-5.0, -4.0, -1.0]) {
        assert!((p - c64::new(e, 0.0)).norm() < 1e-12);
    }
    let zeros = sorted_re(g.zeros().unwrap());
    for (z, e) in zeros.iter().zip([-3.0, -2.0]) {
        assert!((z - c64::new(e, 0.0)).norm() < 1e-12);
    }
    assert!((g.dc_gain().unwrap() - 6.0 / 20.0).abs() < 1e-15);
    let ss = g.to_state_space().unwrap();
    assert!((ss.dc_gain().unwrap()[(0, 0)] - 0.3).abs() < 1e-14);
    let ss_zeros = sorted_re(ss.zeros().unwrap());
    assert_eq!(ss_zeros.len(), 2);
    for (z, e) in ss_zeros.iter().zip([-3.0, -2.0]) {
        assert!((z - c64::new(e, 0.0)).norm() < 1e-10, "{ss_zeros:?}");
    }
    assert!(ss.is_stable().unwrap());
    // integrator has no DC gain
    let int = TransferFunction::new(&[1.0], &[1.0, 0.0]).unwrap();
    assert!(int.dc_gain().is_err());
    assert!(int.to_state_space().unwrap().dc_gain().is_err());
}

#[test]
fn connections_agree_between_tf_and_ss() {
    let g = TransferFunction::new(&[2.0, 1.0], &[1.0, 3.0, 2.0]).unwrap();
    let h = TransferFunction::new(&[1.0, 4.0], &[1.0, 5.0]).unwrap();
    let (gs, hs) = (g.to_state_space().unwrap(), h.to_state_space().unwrap());
    let w = [0.0, 0.3, 1.0, 10.0];
    let check = |tf: TransferFunction, ss: StateSpace| {
        let a = tf.freq_response(&w);
        let b = ss.freq_response(&w).unwrap();
        for (x, y) in a.iter().zip(&b) {
            assert!((x - y[(0, 0)]).norm() < 1e-12 * x.norm().max(1.0), "{x} vs {}", y[(0, 0)]);
        }
    };
    check(g.series(&h).unwrap(), gs.series(&hs).unwrap());
    check(g.parallel(&h).unwrap(), gs.parallel(&hs).unwrap());
    check(g.feedback(&h, -1.0).unwrap(), gs.feedback(&hs, -1.0).unwrap());
    check(g.feedback(&h, 1.0).unwrap(), gs.feedback(&hs, 1.0).unwrap());
    // closed form of unity negative feedback: G / (1 + G)
    let one = TransferFunction::new(&[1.0], &[1.0]).unwrap();
    let cl = g.feedback(&one, -1.0).unwrap();
    for (x, &wi) in cl.freq_response(&w).iter().zip(&w) {
        let gw = g.freq_response(&[wi])[0];
        assert!((x - gw / (gw + 1.0)).norm() < 1e-14);
    }
}

#[test]
fn discrete_frequency_response_and_stability() {
    // y[k+1] = 0.5 y[k] + u[k]: H(z) = 1 / (z - 0.5)
    let d = StateSpace::new_discrete(m(&[&[0.5]]), m(&[&[1.0]]), m(&[&[1.0]]), m(&[&[0.0]]), 0.1)
        .unwrap();
    let w = 2.0;
    let z = c64::new((w * 0.1f64).cos(), (w * 0.1f64).sin());
    let h = d.freq_response(&[w]).unwrap()[0][(0, 0)];
    assert!((h - 1.0 / (z - 0.5)).norm() < 1e-15);
    assert!(d.is_stable().unwrap());
    assert!((d.dc_gain().unwrap()[(0, 0)] - 2.0).abs() < 1e-15);
}

#[test]
fn constructors_reject_bad_input() {
    let ok = || (m(&[&[-1.0]]), m(&[&[1.0]]), m(&[&[1.0]]), m(&[&[0.0]]));
    let (a, b, c, d) = ok();
    assert!(matches!(
        StateSpace::new(Matrix::zeros(2, 1), b.clone(), c.clone(), d.clone()),
        Err(LtiError::Dimension { name: "a", .. })
    ));
    assert!(matches!(
        StateSpace::new(a.clone(), Matrix::zeros(2, 1), c.clone(), d.clone()),
        Err(LtiError::Dimension { name: "b", .. })
    ));
    assert!(matches!(
        StateSpace::new(a.clone(), b.clone(), c.clone(), Matrix::zeros(2, 1)),
        Err(LtiError::Dimension { name: "d", .. })
    ));
    let mut bad = a.clone();
    bad[(0, 0)] = f64::INFINITY;
    assert!(matches!(
        StateSpace::new(bad, b.clone(), c.clone(), d.clone()),
        Err(LtiError::NonFinite { name: "a", .. })
    ));
    for dt in [0.0, -1.0, f64::NAN] {
        assert!(matches!(
            StateSpace::new_discrete(a.clone(), b.clone(), c.clone(), d.clone(), dt),
            Err(LtiError::InvalidParameter(p)) if p.name == "dt"
        ));
        assert!(TransferFunction::new_discrete(&[1.0], &[1.0, 0.5], dt).is_err());
    }
    assert!(matches!(
        TransferFunction::new(&[1.0], &[0.0, 0.0]),
        Err(LtiError::InvalidParameter(p)) if p.name == "den"
    ));
    assert!(matches!(
        TransferFunction::new(&[f64::NAN], &[1.0]),
        Err(LtiError::NonFinite { name: "num", .. })
    ));
    assert!(StateSpace::from_rows(&[vec![1.0, 2.0], vec![3.0]], &[], &[], &[], None).is_err());
}

/// Needs the `serde` feature (on in the workspace test run, which unifies features).
#[cfg(feature = "serde")]
#[test]
fn model_file_round_trip_and_unknown_fields() {
    use turb_lti_sim::ModelFile;
    let json = r#"{"a": [[0, 1], [-2, -3]], "b": [[0], [1]], "c": [[1, 0]], "d": [[0]],
        "dt": null, "state_names": ["x", "v"], "input_names": ["f"], "output_names": ["x"]}"#;
    let f: ModelFile = serde_json::from_str(json).unwrap();
    let sys = f.to_state_space().unwrap();
    assert_eq!(sys.n_states(), 2);
    let back = ModelFile::from_state_space(
        &sys,
        Some(f.state_names.clone()),
        Some(f.input_names.clone()),
        Some(f.output_names.clone()),
    )
    .unwrap();
    assert_eq!(back, f);
    let bad = json.replace("\"dt\"", "\"dtt\"");
    let err = serde_json::from_str::<ModelFile>(&bad).unwrap_err().to_string();
    assert!(err.contains("dtt"), "{err}");
    let wrong_names = ModelFile { state_names: vec!["x".into()], ..f };
    assert!(matches!(
        wrong_names.to_state_space(),
        Err(LtiError::Dimension { name: "state_names", .. })
    ));
}

#[test]
fn eigenvalue_set_distance_matches_greedily() {
    use turb_lti_sim::state_space::eigenvalue_set_distance as dist;
    let a = [c64::new(-1.0, 2.0), c64::new(-1.0, -2.0), c64::new(3.0, 0.0)];
    let b = [c64::new(3.0, 0.0), c64::new(-1.0, -2.0), c64::new(-1.0, 2.0 + 1e-6)];
    assert!((dist(&a, &b) - 1e-6 / 5f64.sqrt()).abs() < 1e-15);
    assert_eq!(dist(&a, &b[..2]), f64::INFINITY);
    assert_eq!(dist(&a, &a), 0.0);
}
