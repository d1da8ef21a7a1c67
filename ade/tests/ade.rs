//! Pseudo-inverse identities, diagnostics, the Iris checks of thesis section 2.2 and the
//! UH-60 CETI vs ADE comparison.

use proptest::prelude::*;
use turb_ade::{AdeMapping, BtVariant, gust_matrix, pseudo_inverse, vehicle_mapping};
use turb_lti_sim::{Interpolation, Matrix, StateSpace, c64, lsim};
use turb_vehicles::presets;

fn frob(m: &Matrix) -> f64 {
    let mut s = 0.0;
    for j in 0..m.ncols() {
        for i in 0..m.nrows() {
            s += m[(i, j)] * m[(i, j)];
        }
    }
    s.sqrt()
}

/// The four Penrose identities, each relative to the size of its terms.
fn penrose(a: &Matrix) -> [f64; 4] {
    let p = pseudo_inverse(a, None).unwrap().matrix;
    let apa = &(a * &p) * a;
    let pap = &(&p * a) * &p;
    let ap = a * &p;
    let pa = &p * a;
    [
        frob(&(&apa - a)) / frob(a).max(1e-300),
        frob(&(&pap - &p)) / frob(&p).max(1e-300),
        frob(&(&ap - ap.transpose())) / frob(&ap).max(1e-300),
        frob(&(&pa - pa.transpose())) / frob(&pa).max(1e-300),
    ]
}

#[test]
fn penrose_identities_on_the_vehicle_gust_matrices() {
    // Bound: max(1e-12, 10 eps kappa). The SVD is backward stable (~n eps ||A||), but the
    // identities multiply by A+ whose rounding is amplified by up to kappa = sigma_max /
    // sigma_min; 1e-12 holds up to kappa ~ 450, and the hover gust matrices reach kappa ~ 1e7
    // (weak speed derivatives X_u, Y_v against rate derivatives). Measured: <= 1e-13 for the
    // quadrotors and the UH-60 with kinematic rows; 6.8e-11 (physics, kappa 6.7e5) and
    // 6.3e-10 (no kinematic rows, kappa 6.6e6) for the UH-60, against bounds 1.5e-9, 1.5e-8.
    for name in ["uh60", "nasa-quad", "nasa-quad-rpm", "iris-plus"] {
        let v = presets::preset(name).unwrap().unwrap();
        for variant in [BtVariant::Columns, BtVariant::ColumnsNoKinematics, BtVariant::Physics] {
            let bt = gust_matrix(&v, variant);
            let p = pseudo_inverse(&bt, None).unwrap();
            let kappa = p.singular_values[0] / p.singular_values[p.rank - 1];
            let bound = (10.0 * f64::EPSILON * kappa).max(1e-12);
            let worst = penrose(&bt).iter().copied().fold(0.0, f64::max);
            assert!(worst < bound, "{name} {variant:?}: {worst:e} (kappa {kappa:e})");
            eprintln!(
                "{name:>14} {variant:?}: rank {}, kappa {kappa:.3e}, worst Penrose residual {worst:.2e}",
                p.rank
            );
        }
    }
}

proptest! {
    #![proptest_config(ProptestConfig {
        cases: 200,
        rng_seed: proptest::test_runner::RngSeed::Fixed(5),
        ..ProptestConfig::default()
    })]

    #[test]
    fn penrose_identities_on_random_rank_deficient_matrices(
        rows in 1usize..10, cols in 1usize..8, rank in 0usize..6,
        v in prop::collection::vec(-1.0f64..1.0, 200),
    ) {
        let r = rank.min(rows).min(cols);
        let left = Matrix::from_fn(rows, r, |i, j| v[i * 8 + j]);
        let right = Matrix::from_fn(r, cols, |i, j| v[100 + i * 10 + j]);
        let a = &left * &right;
        let p = pseudo_inverse(&a, None).unwrap();
        prop_assert!(p.rank <= r);
        if frob(&a) > 1e-9 {
            for (k, e) in penrose(&a).iter().enumerate() {
                prop_assert!(*e < 1e-10, "identity {k}: {e:e}, rank {}", p.rank);
            }
        }
    }
}

#[test]
fn rank_deficiency_is_reported_not_fatal() {
    let v = presets::uh60().unwrap();
    let mut bt = gust_matrix(&v, BtVariant::Physics);
    for i in 0..9 {
        bt[(i, 3)] = 0.0; // no roll-rate gust: rank 5
    }
    let b = Matrix::from_fn(9, 4, |i, j| v.b()[(i, j)]);
    let m = AdeMapping::new(&bt, &b, None).unwrap();
    assert_eq!(m.pinv.rank, 5);
    assert!(m.warnings.iter().any(|w| w.contains("rank deficient")), "{:?}", m.warnings);
    assert!(m.mapping.col_iter().all(|c| c.iter().all(|x| x.is_finite())));
    assert!(AdeMapping::new(&Matrix::zeros(8, 6), &b, None).is_err(), "row mismatch");
    let mapping = vehicle_mapping(&v, BtVariant::Columns, None).unwrap();
    assert!(mapping.map(&[vec![1.0, 2.0]]).is_err(), "wrong channel count");
}

/// The thesis's 3-state Iris system (eq. 22): states u, q, theta; CETI input through
/// M_delta on q; Bt for [u_t, q_t] = [[-Xu, 0], [-Mu, -Mq], [0, 0]].
fn iris3(mq: f64) -> (Matrix, Matrix, Matrix) {
    let l = turb_vehicles::presets::iris_longitudinal(
        &presets::iris_plus().unwrap(),
        Some(mq),
        20.0,
        0.0,
    )
    .unwrap();
    let a = Matrix::from_fn(3, 3, |i, j| l.a()[(i, j)]);
    let b = Matrix::from_fn(3, 1, |i, _| l.a()[(i, 3)]); // M_delta column of the lag state
    let bt = Matrix::from_fn(3, 2, |i, j| match (i, j) {
        (0, 0) => -l.a()[(0, 0)],
        (1, 0) => -l.a()[(1, 0)],
        (1, 1) => -l.a()[(1, 1)],
        _ => 0.0,
    });
    (a, b, bt)
}

#[test]
fn iris_mq_zero_gives_no_pitch_gust_and_mq_nonzero_no_surge_gust() {
    // Mq = 0: Bt has rank 1, q_t = 0 identically. Mq != 0: B_CETI = [0, M_d, 0]' lies in
    // range(Bt), so u_t = 0 identically and the mapping is exact (residual 0), which makes
    // the W_noise -> q frequency response of ADE equal to CETI's (thesis fig. 12).
    let (_, b, bt) = iris3(0.0);
    let m = AdeMapping::new(&bt, &b, None).unwrap();
    assert_eq!(m.pinv.rank, 1);
    assert_eq!(m.mapping[(1, 0)], 0.0, "q_t = 0");
    assert!(m.mapping[(0, 0)] != 0.0);
    let mq = -2.5;
    let (a, b, bt) = iris3(mq);
    let m = AdeMapping::new(&bt, &b, None).unwrap();
    assert!(m.mapping[(0, 0)].abs() < 1e-14, "u_t = 0: {}", m.mapping[(0, 0)]);
    assert!(m.residual < 1e-14, "{}", m.residual);
    let c = Matrix::from_fn(1, 3, |_, j| f64::from(j == 1));
    let ceti = StateSpace::new(a.clone(), b.clone(), c.clone(), Matrix::zeros(1, 1)).unwrap();
    let ade = StateSpace::new(a, &bt * &m.mapping, c, Matrix::zeros(1, 1)).unwrap();
    // the CETI filter and actuator lag multiply both paths alike
    let g = turb_ceti::FirstOrderCeti::new(0.3, 1.2).unwrap().transfer_function().unwrap();
    let lag = turb_lti_sim::TransferFunction::new(&[20.0], &[1.0, 20.0]).unwrap();
    let omega: Vec<f64> = (0..60).map(|k| 10f64.powf(-2.0 + k as f64 / 15.0)).collect();
    let (hc, ha) = (ceti.freq_response(&omega).unwrap(), ade.freq_response(&omega).unwrap());
    let (gc, gl) = (g.freq_response(&omega), lag.freq_response(&omega));
    for k in 0..omega.len() {
        let x: c64 = hc[k][(0, 0)] * gc[k] * gl[k];
        let y: c64 = ha[k][(0, 0)] * gc[k] * gl[k];
        assert!((x - y).norm() <= 1e-9 * x.norm(), "w {}: {x} vs {y}", omega[k]);
    }
}

fn rms(x: &[f64]) -> f64 {
    (x.iter().map(|v| v * v).sum::<f64>() / x.len() as f64).sqrt()
}

#[test]
fn uh60_response_to_ceti_and_to_its_ade() {
    // The stabilized UH-60 driven by the thesis's CETI inputs (sigma 3 ft/s, U0 15 ft/s,
    // L 26.83 ft, 100 Hz) and by their ADE (Bt = A columns, variant a). Exact identity: the
    // ADE response equals the response to the projected input Bt Bt+ B_CETI delta (to
    // round-off, 1e-12 relative); the numbers are printed for the issue note.
    let v = presets::uh60().unwrap();
    let (_, closed) = turb_vehicles::stabilize_mirror(&v).unwrap();
    let ceti = turb_ceti::Uh60Ceti::thesis();
    let tfs = ceti.transfer_functions().unwrap();
    let dt = 0.01;
    let n = 60_000;
    let deltas = turb_ceti::generate(
        &tfs,
        dt,
        n,
        (turb_ceti::NoiseSource::new(2020, turb_ceti::CETI_STREAM), 0),
        turb_ceti::NoiseConvention::UnitIntensity,
    )
    .unwrap();
    let time: Vec<f64> = (0..n).map(|k| k as f64 * dt).collect();
    let a = Matrix::from_fn(9, 9, |i, j| closed.a()[(i, j)]);
    let b = Matrix::from_fn(9, 4, |i, j| closed.b()[(i, j)]);
    let c = Matrix::from_fn(6, 9, |i, j| closed.c()[(i, j)]);
    let u_ceti: Vec<f64> = deltas.iter().flatten().copied().collect();
    let y_ceti = lsim(
        &StateSpace::new(a.clone(), b.clone(), c.clone(), Matrix::zeros(6, 4)).unwrap(),
        &u_ceti,
        &time,
        None,
        Interpolation::Zoh,
    )
    .unwrap();
    for variant in [BtVariant::Columns, BtVariant::ColumnsNoKinematics, BtVariant::Physics] {
        let map = vehicle_mapping(&v, variant, None).unwrap();
        let bt = gust_matrix(&v, variant);
        let gusts = map.map(&deltas).unwrap();
        let u_ade: Vec<f64> = gusts.iter().flatten().copied().collect();
        let y_ade = lsim(
            &StateSpace::new(a.clone(), bt.clone(), c.clone(), Matrix::zeros(6, 6)).unwrap(),
            &u_ade,
            &time,
            None,
            Interpolation::Zoh,
        )
        .unwrap();
        let proj = &bt * &map.mapping;
        let y_proj = lsim(
            &StateSpace::new(a.clone(), proj, c.clone(), Matrix::zeros(6, 4)).unwrap(),
            &u_ceti,
            &time,
            None,
            Interpolation::Zoh,
        )
        .unwrap();
        // The two differ only by the association of Bt (Bt+ B_CETI delta) against
        // (Bt Bt+ B_CETI) delta: round-off of relative size eps cond(Bt) at worst (the
        // mapping's entries grow with cond(Bt) while the product does not). The bound is
        // 16 eps cond(Bt) of the largest output. (A fixed 1e-12 held for the earlier UH-60;
        // the exact-terms UH-60's physics Bt has cond 2.8e7 and a measured relative
        // difference of 1.0e-12, against a bound of 1e-7.)
        let scale = y_ade.outputs.iter().map(|x| x.abs()).fold(0.0, f64::max);
        let tol = 16.0 * f64::EPSILON * map.condition_number.max(1.0) * scale;
        for (x, y) in y_ade.outputs.iter().zip(&y_proj.outputs) {
            assert!(
                (x - y).abs() <= tol,
                "{variant:?}: {x} vs {y}, scale {scale}, cond {}",
                map.condition_number
            );
        }
        let mut line = format!(
            "{variant:?}: residual {:.4}, rank {}, cond {:.3e}; RMS CETI/ADE",
            map.residual, map.pinv.rank, map.condition_number
        );
        let p = turb_analysis::WelchParams::new(1.0 / dt).nperseg(1024);
        for (j, name) in ["u", "v", "w", "p", "q", "r"].iter().enumerate() {
            let (yc, ya) = (y_ceti.output_column(j), y_ade.output_column(j));
            let coh = turb_analysis::coherence(&yc, &ya, &p).unwrap();
            let band: Vec<f64> = coh
                .frequency_hz
                .iter()
                .zip(&coh.values)
                .filter(|(f, _)| (0.1..=1.0).contains(*f))
                .map(|(_, c)| *c)
                .collect();
            let mean_coh = band.iter().sum::<f64>() / band.len() as f64;
            line += &format!(" {name} {:.4}/{:.4} (coh {:.2})", rms(&yc), rms(&ya), mean_coh);
        }
        eprintln!("{line}");
        let gust_rms: Vec<String> = (0..6)
            .map(|i| format!("{:.4}", rms(&gusts.iter().map(|g| g[i]).collect::<Vec<_>>())))
            .collect();
        eprintln!("   gust RMS u v w p q r: {}", gust_rms.join(" "));
    }
}
