//! The disk moments of a rotor's blade stations (`turb_field::stations::DiskMoments`): exact
//! for a field uniform over the disk plus a linear gradient, at any time, blade count from
//! 3, station layout and direction of rotation; their variances in the modal field against
//! the double sum of the closed-form transverse correlation over the stations; refusals.

use turb_field::isotropic::Isotropic;
use turb_field::{ModalSettings, Motion, Rotor, ValidModalField};
use turb_lti_sim::NoiseSource;
use turb_spectra::{LengthUnit, Model, Specification, TurbulenceParams, ValidTurbulence};

fn rotor(blades: usize, rpm: f64, stations: Vec<f64>) -> Rotor {
    Rotor {
        name: None,
        hub: [3.0, -2.0, -1.0],
        normal: [0.0, 0.0, 1.0],
        radius: 12.0,
        blades,
        rpm,
        stations,
    }
}

#[test]
fn a_uniform_field_plus_a_linear_gradient_gives_its_mean_and_gradient_exactly() {
    let (wc, gx, gy) = (1.7, -0.23, 0.41);
    for (blades, rpm, stations, normal) in [
        (3, 662.0, vec![0.25, 0.5, 0.75, 1.0], [0.0, 0.0, 1.0]),
        (4, -258.0, vec![0.9, 0.3, 0.6], [0.0, 0.0, 1.0]),
        (5, 1000.0, vec![1.0], [0.0, 0.0, 1.0]),
        // a tilted disk and a tail rotor's (x-z plane)
        (4, 300.0, vec![0.4, 0.9], [0.3, -0.1, 2.0]),
        (4, -1190.0, vec![0.5, 1.0], [0.0, 1.0, 0.0]),
    ] {
        let r = Rotor { normal, ..rotor(blades, rpm, stations) };
        let moments = r.disk_moments().unwrap();
        let [e1, e2, n] = moments.axes();
        let dot = |a: [f64; 3], b: [f64; 3]| a[0] * b[0] + a[1] * b[1] + a[2] * b[2];
        // the axes are orthonormal and right-handed, n along the normal given
        let len = dot(normal, normal).sqrt();
        assert!((dot(e1, e2).abs() + dot(e1, n).abs() + dot(e2, n).abs()) < 1e-15);
        assert!((dot(n, normal.map(|c| c / len)) - 1.0).abs() < 1e-15);
        let cross = [
            e1[1] * e2[2] - e1[2] * e2[1],
            e1[2] * e2[0] - e1[0] * e2[2],
            e1[0] * e2[1] - e1[1] * e2[0],
        ];
        assert!((dot(cross, n) - 1.0).abs() < 1e-15);
        let st = r.blade_stations().unwrap();
        for t in [0.0, 0.013, 1.7, 123.4] {
            // w at each station of the linear field about the hub (along e_1, e_2); the
            // stations lie on the disk
            let w: Vec<f64> = st
                .iter()
                .map(|s| {
                    let p = s.motion.position(t);
                    let d = [p[0] - r.hub[0], p[1] - r.hub[1], p[2] - r.hub[2]];
                    assert!(dot(d, n).abs() < 1e-12);
                    wc + gx * dot(d, e1) + gy * dot(d, e2)
                })
                .collect();
            let [w0, p, q] = moments.equivalent(t, &w).unwrap();
            let err = [(w0 - wc).abs(), (p - gy).abs(), (q + gx).abs()];
            assert!(err.iter().all(|e| *e < 1e-12), "{blades} blades, t {t}: {err:?}");
        }
    }
}

#[test]
fn the_moments_variances_in_the_modal_field_are_the_stations_correlations_summed() {
    // E w0^2 = sum a_j a_k sigma^2 g(|X_j - X_k|) / N^2 and the same for p with its weights:
    // computed here from the linear functionals of the moments (unit vectors of w), so the
    // oracle uses only g and the geometry
    let r = rotor(3, 400.0, vec![0.4, 0.8, 1.0]);
    let st = r.blade_stations().unwrap();
    let moments = r.disk_moments().unwrap();
    let iso = Isotropic::new(Model::VonKarman, 2.0, 30.0);
    let params =
        TurbulenceParams::isotropic(Specification::MilF8785C, 2.0, 30.0, 10.0, LengthUnit::Feet)
            .unwrap();
    let turbulence = ValidTurbulence { model: Model::VonKarman, params, airspeed: 10.0 };
    let (dt, n) = (0.01, 200);
    let settings = ModalSettings::default();
    let noise = NoiseSource::new(2, "disk-test");
    let f = ValidModalField::new(turbulence, st.clone(), (dt, n), noise, settings).unwrap();
    let m = st.len();
    // coefficient vectors of w0, p, q at t = 0 (the configuration's distances do not change)
    let basis = |i: usize| -> [f64; 3] {
        let mut w = vec![0.0; m];
        w[i] = 1.0;
        moments.equivalent(0.0, &w).unwrap()
    };
    let coef: Vec<[f64; 3]> = (0..m).map(basis).collect();
    let pos = |s: &Motion| s.position(0.0);
    // per realization the mean squares over the record, then means and standard errors
    let reals = 300;
    let per: Vec<[f64; 3]> = (0..reals)
        .map(|real| {
            let rec = f.record(real).unwrap();
            let mut sum = [0.0; 3];
            for t in 0..n {
                let w: Vec<f64> = (0..m).map(|i| rec[t * 3 * m + 3 * i + 2]).collect();
                let e = moments.equivalent(t as f64 * dt, &w).unwrap();
                (0..3).for_each(|k| sum[k] += e[k] * e[k] / n as f64);
            }
            sum
        })
        .collect();
    for (k, name) in ["w0", "p", "q"].iter().enumerate() {
        let mut oracle = 0.0;
        for i in 0..m {
            for j in 0..m {
                let (a, b) = (pos(&st[i].motion), pos(&st[j].motion));
                let d = ((a[0] - b[0]).powi(2) + (a[1] - b[1]).powi(2)).sqrt();
                oracle += coef[i][k] * coef[j][k] * iso.variance() * iso.f_g(d).1;
            }
        }
        let mean = per.iter().map(|v| v[k]).sum::<f64>() / reals as f64;
        let ss: f64 = per.iter().map(|v| (v[k] - mean).powi(2)).sum();
        let se = (ss / ((reals - 1) * reals) as f64).sqrt();
        let z = (mean - oracle) / se;
        println!("E {name}^2: {mean:.5e} +- {se:.1e}, oracle {oracle:.5e}, z {z:+.2}");
        // t_299 at a two-sided family-wise 1e-3 over 3 checks: 3.63
        assert!(z.abs() < 3.7, "{name}: z = {z}");
    }
}

#[test]
fn two_blades_and_a_wrong_length_are_refused_by_name() {
    let e = rotor(2, 300.0, vec![0.5]).disk_moments().unwrap_err().to_string();
    assert!(e.starts_with("blades must be at least 3 for disk moments"), "{e}");
    let m = rotor(3, 300.0, vec![0.5, 1.0]).disk_moments().unwrap();
    let e = m.equivalent(0.0, &[0.0; 5]).unwrap_err().to_string();
    assert!(e.starts_with("w.len() must be 6 values (3 blades x 2 stations), got 5"), "{e}");
}
