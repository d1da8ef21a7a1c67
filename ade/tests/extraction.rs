//! The frequency-domain CETI extraction (`turb_ade::extraction`) on a vehicle built so that
//! the answer is known: its gust matrix is `Bt = B M`, one gust axis per control, so the
//! controls that reproduce the gust response are `delta = M x_g` exactly. Driven by
//! first-order gust spectra `K_g^2 / (w^2 + a_g^2)`, the extracted spectra are first order
//! with `K = |M_jg| K_g` and `a = a_g`, which the thesis's fit must give back, and the CETI
//! of those parameters must drive the outputs exactly as the turbulence does.

use turb_ade::{FrequencyAdeOptions, extract_control_spectra, output_psd_distance};
use turb_lti_sim::{Matrix, TransferFunction, c64};
use turb_names::Params;
use turb_vehicles::{Fidelity, Preset, stabilize_mirror};

/// (control, gust axis, M_jg) for lat lon ped col.
const MAP: [(usize, usize, f64); 4] = [(0, 1, 1.5), (1, 0, -2.0), (2, 5, 0.7), (3, 2, 3.0)];
/// First-order gust spectra (K_g, a_g rad/s) of u v w p q r.
const GUSTS: [(f64, f64); 6] =
    [(2.0, 0.5), (1.5, 0.8), (1.0, 2.0), (0.1, 1.0), (0.1, 1.0), (0.3, 1.5)];

/// The quasi-static UH-60 closed by mirroring with `Bt = B M`, `M` from `(control, gust
/// axis, M_jg)`.
fn vehicle_with(map: &[(usize, usize, f64)]) -> turb_vehicles::LinearVehicle {
    let (_, v) = stabilize_mirror(&Preset::Uh60.at(Fidelity::QuasiStatic).unwrap()).unwrap();
    let mut m = Matrix::zeros(v.n_inputs(), 6);
    for &(j, g, x) in map {
        m[(j, g)] = x;
    }
    v.with_gust_matrix(v.b() * &m).unwrap()
}

/// Six independent axes of the spectra [`GUSTS`]: noise g reaches axis g alone, by the
/// square root of its PSD.
fn independent_gusts(w: f64) -> Vec<[c64; 6]> {
    (0..6)
        .map(|g| {
            let mut f = [c64::new(0.0, 0.0); 6];
            f[g] = c64::new(GUSTS[g].0 / (w * w + GUSTS[g].1.powi(2)).sqrt(), 0.0);
            f
        })
        .collect()
}

/// The band of both tests.
fn band() -> turb_ade::ValidFrequencyAde {
    FrequencyAdeOptions { low_rad_s: 0.05, high_rad_s: 20.0, points_per_decade: 40 }
        .check()
        .unwrap()
}

#[test]
fn a_known_model_gives_back_its_ceti() {
    let v = vehicle_with(&MAP);
    let gust = independent_gusts;
    let band = band();
    let spectra = extract_control_spectra(&v, &gust, &band).unwrap();
    let mut ceti = Vec::new();
    for (j, g, x) in MAP {
        let fit = turb_ceti::fit_first_order(&spectra.one_sided_per_hz(j), 0.01, 3.0).unwrap();
        let (k, a) = (x.abs() * GUSTS[g].0, GUSTS[g].1);
        assert!((fit.gain / k - 1.0).abs() < 1e-6, "{j}: K {} vs {k}", fit.gain);
        assert!((fit.break_rad_s / a - 1.0).abs() < 1e-6, "{j}: a {} vs {a}", fit.break_rad_s);
        assert!(fit.rms_error_db < 1e-6, "{j}: {} dB", fit.rms_error_db);
        ceti.push(Some(TransferFunction::new(&[fit.gain], &[1.0, fit.break_rad_s]).unwrap()));
    }
    let d = output_psd_distance(&v, &ceti, &gust, &band).unwrap();
    assert_eq!(d.outputs.len(), 6);
    for (i, name) in d.outputs.iter().enumerate() {
        assert!(d.power_ratio_db[i].abs() < 1e-4 && d.rms_db[i] < 1e-4, "{name}: {d:?}");
    }
    // a CETI at twice the gain drives 6 dB more power everywhere
    let doubled: Vec<_> = MAP
        .iter()
        .map(|&(_, g, x)| {
            Some(TransferFunction::new(&[2.0 * x.abs() * GUSTS[g].0], &[1.0, GUSTS[g].1]).unwrap())
        })
        .collect();
    let d2 = output_psd_distance(&v, &doubled, &gust, &band).unwrap();
    for r in d2.power_ratio_db {
        assert!((r - 20.0 * 2f64.log10()).abs() < 1e-4, "{r}");
    }
    // a CETI that drives nothing has no distance in dB: an error naming the output, not -inf
    let silent = vec![None; v.n_inputs()];
    let e = output_psd_distance(&v, &silent, &gust, &band).unwrap_err().to_string();
    assert!(e.contains("drives no power into output 'u'"), "{e}");
}

/// With two controls driven by one gust axis (`lat` and `ped` both from `v`), the extracted
/// controls are correlated: with their cross-spectra they reproduce the gust response
/// exactly, as independent channels they do not, and independent channels of the extracted
/// spectra are the CETI of the exact first-order forms.
#[test]
fn the_limits_separate_the_dropped_cross_spectra_from_the_form() {
    let shared: [(usize, usize, f64); 4] = [(0, 1, 1.5), (1, 0, -2.0), (2, 1, 0.7), (3, 2, 3.0)];
    let v = vehicle_with(&shared);
    let (gust, band) = (independent_gusts, band());
    let limits = turb_ade::extraction_limits(&v, &gust, &band).unwrap();
    for (i, name) in limits.correlated.outputs.iter().enumerate() {
        let (p, r) = (limits.correlated.power_ratio_db[i], limits.correlated.rms_db[i]);
        assert!(p.abs() < 1e-6 && r < 1e-6, "{name}: correlated {p} / {r} dB");
    }
    let exact: Vec<_> = shared
        .iter()
        .map(|&(_, g, x)| {
            Some(TransferFunction::new(&[x.abs() * GUSTS[g].0], &[1.0, GUSTS[g].1]).unwrap())
        })
        .collect();
    let forms = output_psd_distance(&v, &exact, &gust, &band).unwrap();
    assert_eq!(forms.outputs, limits.independent.outputs);
    for i in 0..forms.outputs.len() {
        assert!((forms.power_ratio_db[i] - limits.independent.power_ratio_db[i]).abs() < 1e-9);
        assert!((forms.rms_db[i] - limits.independent.rms_db[i]).abs() < 1e-9);
    }
    // lat and ped share v, so the independent channels miss where both act
    let worst = limits.independent.rms_db.iter().copied().fold(0.0, f64::max);
    assert!(worst > 0.5, "independent channels reproduce a correlated pair: {worst} dB");
}
