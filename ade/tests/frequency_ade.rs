//! The frequency-domain ADE (`turb_ade::frequency`) against independent oracles: a
//! brute-force least squares at three frequencies (its own complex elimination for the
//! responses and the real normal equations for the fit), the optimality of the fit against
//! the static pseudo-inverse and against perturbed mappings, the invariance under a change
//! of velocity units, and the band-limited RMS of a one-state vehicle in closed form.

// the oracles index matrices as the formulas do
#![allow(clippy::needless_range_loop)]

use turb_ade::{
    BtVariant, FrequencyAdeOptions, frequency_ade, gust_matrix, response_fit, vehicle_mapping,
};
use turb_lti_sim::{Matrix, StateSpace, SystemNames, TransferFunction, c64};
use turb_names::Params;
use turb_vehicles::{Fidelity, LinearVehicle, Preset, stabilize_mirror};

/// The UH-60 preset at `level`, stabilized, with the thesis's CETI.
fn uh60_closed(level: Fidelity) -> (LinearVehicle, Vec<Option<TransferFunction>>) {
    let (_, closed) = stabilize_mirror(&Preset::Uh60.at(level).unwrap()).unwrap();
    let tfs = turb_ceti::Uh60Ceti::thesis().transfer_functions().unwrap().map(Some).to_vec();
    (closed, tfs)
}

/// `x = M^-1 y` by Gaussian elimination with partial pivoting (complex), column by column.
fn solve_complex(m: &[Vec<c64>], y: &[Vec<c64>]) -> Vec<Vec<c64>> {
    let n = m.len();
    let cols = y[0].len();
    let mut a: Vec<Vec<c64>> = (0..n).map(|i| [m[i].clone(), y[i].clone()].concat()).collect();
    for c in 0..n {
        let p = (c..n).max_by(|&i, &j| a[i][c].norm().total_cmp(&a[j][c].norm())).unwrap();
        a.swap(c, p);
        for r in 0..n {
            if r != c {
                let f = a[r][c] / a[c][c];
                for k in c..n + cols {
                    let v = a[c][k];
                    a[r][k] -= f * v;
                }
            }
        }
    }
    (0..n).map(|i| (0..cols).map(|k| a[i][n + k] / a[i][i]).collect()).collect()
}

/// `C (jw I - A)^-1 X + D` by [`solve_complex`].
fn response(v: &LinearVehicle, x: &Matrix, d: Option<&Matrix>, w: f64) -> Vec<Vec<c64>> {
    let n = v.n_states();
    let si_a: Vec<Vec<c64>> = (0..n)
        .map(|i| {
            (0..n)
                .map(|j| c64::new(0.0, if i == j { w } else { 0.0 }) - c64::new(v.a()[(i, j)], 0.0))
                .collect()
        })
        .collect();
    let rhs: Vec<Vec<c64>> =
        (0..n).map(|i| (0..x.ncols()).map(|j| c64::new(x[(i, j)], 0.0)).collect()).collect();
    let s = solve_complex(&si_a, &rhs);
    let c = v.c();
    (0..c.nrows())
        .map(|i| {
            (0..x.ncols())
                .map(|j| {
                    let direct = d.map_or(0.0, |d| d[(i, j)]);
                    (0..n).fold(c64::new(direct, 0.0), |acc, k| acc + s[k][j] * c[(i, k)])
                })
                .collect()
        })
        .collect()
}

/// The real symmetric system `N m = b` by Gaussian elimination.
fn solve_real(mut n: Vec<Vec<f64>>, mut b: Vec<f64>) -> Vec<f64> {
    let k = b.len();
    for c in 0..k {
        let p = (c..k).max_by(|&i, &j| n[i][c].abs().total_cmp(&n[j][c].abs())).unwrap();
        n.swap(c, p);
        b.swap(c, p);
        for r in 0..k {
            if r != c {
                let f = n[r][c] / n[c][c];
                for q in c..k {
                    n[r][q] -= f * n[c][q];
                }
                b[r] -= f * b[c];
            }
        }
    }
    (0..k).map(|i| b[i] / n[i][i]).collect()
}

#[test]
fn the_fit_equals_a_brute_force_least_squares_at_three_frequencies() {
    // the A-column gust matrix (thesis variant a) at quasi-static: an inexact fit (residual
    // 0.005) with a condition number near 350, so the normal equations lose ~1e-11
    let (v, tfs) = uh60_closed(Fidelity::QuasiStatic);
    let v = v.with_gust_matrix(gust_matrix(&v, BtVariant::Columns)).unwrap();
    // one point per decade over 0.1-10 rad/s: 0.1, 1, 10 rad/s, trapezoid widths 0.45, 4.95, 4.5
    let opts = FrequencyAdeOptions { points_per_decade: 1, ..Default::default() };
    let band = opts.check().unwrap();
    assert_eq!(band.omega_rad_s.len(), 3);
    for (w, e) in band.omega_rad_s.iter().zip([0.1, 1.0, 10.0]) {
        assert!((w - e).abs() < 1e-12 * e);
    }
    let widths = [0.45, 4.95, 4.5];
    let ade = frequency_ade(&v, &tfs, &band).unwrap();
    let gd: Vec<_> =
        band.omega_rad_s.iter().map(|&w| response(&v, v.b(), Some(v.d()), w)).collect();
    let gg: Vec<_> = band.omega_rad_s.iter().map(|&w| response(&v, v.bt(), None, w)).collect();
    let psd: Vec<Vec<f64>> = tfs
        .iter()
        .map(|tf| {
            let tf = tf.as_ref().unwrap();
            band.omega_rad_s
                .iter()
                .map(|&w| {
                    let s = c64::new(0.0, w);
                    let num = tf.num().iter().fold(c64::new(0.0, 0.0), |acc, &c| acc * s + c);
                    let den = tf.den().iter().fold(c64::new(0.0, 0.0), |acc, &c| acc * s + c);
                    (num / den).norm_sqr()
                })
                .collect()
        })
        .collect();
    let (p, m) = (v.n_outputs(), v.n_inputs());
    let variance: Vec<f64> = (0..p)
        .map(|i| {
            (0..3)
                .map(|k| {
                    (0..m).map(|j| psd[j][k] * gd[k][i][j].norm_sqr()).sum::<f64>() * widths[k]
                })
                .sum()
        })
        .collect();
    let mut worst = 0.0f64;
    for j in 0..m {
        // normal equations sum_k sum_i Phi_j dw_k / s_i^2 Re(conj(G_g) G_g) m = Re(conj(G_g) G_d)
        let mut n = vec![vec![0.0; 6]; 6];
        let mut b = vec![0.0; 6];
        for k in 0..3 {
            for i in 0..p {
                let w = psd[j][k] * widths[k] / variance[i];
                for a in 0..6 {
                    for c in 0..6 {
                        n[a][c] += w * (gg[k][i][a].conj() * gg[k][i][c]).re;
                    }
                    b[a] += w * (gg[k][i][a].conj() * gd[k][i][j]).re;
                }
            }
        }
        let brute = solve_real(n, b);
        let scale = brute.iter().fold(0.0f64, |s, x| s.max(x.abs()));
        for g in 0..6 {
            let d = (ade.mapping[(g, j)] - brute[g]).abs() / scale;
            assert!(
                d < 1e-9,
                "column {j}, gust {g}: {} vs {} ({d:e})",
                ade.mapping[(g, j)],
                brute[g]
            );
            worst = worst.max(d);
        }
    }
    println!(
        "frequency ADE vs brute force at 0.1, 1, 10 rad/s: largest relative difference {worst:e}"
    );
}

#[test]
fn the_fit_beats_the_static_pseudo_inverse_and_every_perturbation() {
    // flapping: the static fit of the physics Bt is inexact (rotor rows), condition ~1e5
    let (v, tfs) = uh60_closed(Fidelity::Flapping);
    let band = FrequencyAdeOptions::default().check().unwrap();
    let ade = frequency_ade(&v, &tfs, &band).unwrap();
    let physics = vehicle_mapping(&v, BtVariant::Physics, None).unwrap();
    let fixed = response_fit(&v, &tfs, &physics.mapping, &band).unwrap();
    assert!(ade.fit.residual <= fixed.residual, "{} vs {}", ade.fit.residual, fixed.residual);
    let again = response_fit(&v, &tfs, &ade.mapping, &band).unwrap();
    assert_eq!(again, ade.fit);
    // J(M + h E) - J(M) = h^2 J(E) > 0 at the minimum, for every direction E
    for (g, j) in [(0, 0), (1, 1), (2, 3), (3, 0), (4, 1), (5, 2)] {
        let mut moved = ade.mapping.clone();
        moved[(g, j)] += 1e-3 * ade.mapping[(g, j)].abs().max(1e-6);
        let worse = response_fit(&v, &tfs, &moved, &band).unwrap();
        assert!(worse.residual > ade.fit.residual, "({g}, {j})");
    }
    println!(
        "UH-60 closed loop, 0.1-10 rad/s: frequency ADE residual {:.4} (rows {:?}), static physics-Bt {:.4} (rows {:?})",
        ade.fit.residual, ade.fit.row_residuals, fixed.residual, fixed.row_residuals
    );
}

#[test]
fn the_fit_does_not_depend_on_the_velocity_unit() {
    // the physics Bt takes its gusts in ft/s whatever the state units
    // (`with_velocities_in_m_s`), so the mapping itself must not move
    let (v, tfs) = uh60_closed(Fidelity::Flapping);
    let si = v.with_velocities_in_m_s().unwrap();
    let band = FrequencyAdeOptions::default().check().unwrap();
    let (ft, m) =
        (frequency_ade(&v, &tfs, &band).unwrap(), frequency_ade(&si, &tfs, &band).unwrap());
    for (a, b) in ft.fit.row_residuals.iter().zip(&m.fit.row_residuals) {
        assert!((a.unwrap() - b.unwrap()).abs() < 1e-9, "{a:?} vs {b:?}");
    }
    for j in 0..v.n_inputs() {
        let scale = (0..6).fold(0.0f64, |s, g| s.max(ft.mapping[(g, j)].abs()));
        for g in 0..6 {
            let (a, b) = (ft.mapping[(g, j)], m.mapping[(g, j)]);
            assert!((a - b).abs() < 1e-9 * scale, "({g}, {j}): {a} vs {b}");
        }
    }
}

#[test]
fn the_band_rms_of_a_one_state_vehicle_is_the_closed_form() {
    // x' = -a x + b delta + bt u_g, y = x, CETI K / (s + c): the band-limited variance
    // (1/pi) int_lo^hi b^2 K^2 / ((w^2 + a^2)(w^2 + c^2)) dw by partial fractions
    let (a, b, k, c) = (0.8, 2.5, 3.0, 4.0);
    let names = SystemNames {
        states: vec![("u".into(), "ft/s".into())],
        inputs: vec![("col".into(), "in".into())],
        outputs: vec![("u".into(), "ft/s".into())],
    };
    let one = |x: f64| Matrix::from_fn(1, 1, |_, _| x);
    let sys = StateSpace::new(one(-a), one(b), one(1.0), one(0.0)).unwrap().named(names).unwrap();
    let bt = Matrix::from_fn(1, 6, |_, j| if j == 0 { a } else { 0.0 });
    let v = LinearVehicle::new("one", sys, bt, Default::default(), "test").unwrap();
    let tf = TransferFunction::new(&[k], &[1.0, c]).unwrap();
    let opts = FrequencyAdeOptions { low_rad_s: 0.1, high_rad_s: 10.0, points_per_decade: 4000 };
    let band = opts.check().unwrap();
    let ade = frequency_ade(&v, &[Some(tf)], &band).unwrap();
    let atan = |w: f64, s: f64| (w / s).atan() / s;
    let integral = (b * k).powi(2) / (c * c - a * a)
        * ((atan(10.0, a) - atan(0.1, a)) - (atan(10.0, c) - atan(0.1, c)));
    let rms = (integral / std::f64::consts::PI).sqrt();
    // trapezoid error on a 4000-per-decade log grid: relative ~(dln w)^2 / 12 ~ 3e-8
    assert!((ade.fit.ceti_rms[0] - rms).abs() < 1e-6 * rms, "{} vs {rms}", ade.fit.ceti_rms[0]);
    // u_g = (b / a) delta reproduces the control response exactly
    assert!((ade.mapping[(0, 0)] - b / a).abs() < 1e-9 * b / a);
    assert!(ade.fit.residual < 1e-9);
}

#[test]
fn bad_bands_are_errors_that_name_the_parameter() {
    let bad = [
        (FrequencyAdeOptions { low_rad_s: 0.0, ..Default::default() }, "band_low_rad_s"),
        (FrequencyAdeOptions { high_rad_s: f64::NAN, ..Default::default() }, "band_high_rad_s"),
        (FrequencyAdeOptions { high_rad_s: 0.05, ..Default::default() }, "band_high_rad_s"),
        (FrequencyAdeOptions { points_per_decade: 0, ..Default::default() }, "points_per_decade"),
    ];
    for (o, name) in bad {
        let e = o.check().unwrap_err().to_string();
        assert!(e.starts_with(name), "{e}");
    }
    let (v, tfs) = uh60_closed(Fidelity::QuasiStatic);
    let band = FrequencyAdeOptions::default().check().unwrap();
    let e = frequency_ade(&v, &tfs[..3], &band).unwrap_err().to_string();
    assert!(e.contains("3 CETI channels"), "{e}");
    // a control held at zero gets a zero column (its problem has rank 0)
    let mut held = tfs.clone();
    held[2] = None;
    let part = frequency_ade(&v, &held, &band).unwrap();
    assert_eq!(part.columns[2].rank, 0);
    assert!((0..6).all(|g| part.mapping[(g, 2)] == 0.0));
}

#[test]
fn outputs_the_ceti_does_not_reach_are_neither_weighted_nor_judged() {
    // The Iris+ preset flown on lon alone: its lateral outputs respond at round-off. The fit
    // must ignore them (a weight 1 / s_i on round-off would decide the fit) and be exact, as
    // the static physics-Bt fit is at quasi-static (q_t parallel to the lon column of B).
    let (_, v) = stabilize_mirror(&Preset::IrisPlus.at(Fidelity::QuasiStatic).unwrap()).unwrap();
    let lon = v.input_index("lon").unwrap();
    let ceti = turb_ceti::FirstOrderCeti::iris_plus_derived().transfer_function().unwrap();
    let drive: Vec<_> = (0..v.n_inputs()).map(|i| (i == lon).then(|| ceti.clone())).collect();
    let band = FrequencyAdeOptions::default().check().unwrap();
    let ade = frequency_ade(&v, &drive, &band).unwrap();
    let judged: Vec<&str> = ade
        .fit
        .outputs
        .iter()
        .zip(&ade.fit.row_residuals)
        .filter(|(_, r)| r.is_some())
        .map(|(n, _)| n.as_str())
        .collect();
    assert_eq!(judged, ["u", "q"]);
    assert!(ade.fit.residual < 1e-12, "{:?}", ade.fit);
    let lateral = ["v", "p", "r"].map(|n| ade.fit.outputs.iter().position(|o| o == n).unwrap());
    let (u, q) = (0, 4);
    for i in lateral {
        assert!(ade.fit.ceti_rms[i] < 1e-9 * ade.fit.ceti_rms[u].min(ade.fit.ceti_rms[q]));
    }
}
