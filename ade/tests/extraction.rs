//! The frequency-domain CETI extraction (`turb_ade::extraction`) on a vehicle built so that
//! the answer is known: its gust matrix is `Bt = B M`, one gust axis per control, so the
//! controls that reproduce the gust response are `delta = M x_g` exactly. Driven by
//! first-order gust spectra `K_g^2 / (w^2 + a_g^2)`, the extracted spectra are first order
//! with `K = |M_jg| K_g` and `a = a_g`, which the thesis's fit must give back, and the CETI
//! of those parameters must drive the outputs exactly as the turbulence does.

use turb_ade::{FrequencyAdeOptions, extract_control_spectra, output_psd_distance};
use turb_lti_sim::{Matrix, TransferFunction};
use turb_names::Params;
use turb_vehicles::{Fidelity, Preset, stabilize_mirror};

/// (control, gust axis, M_jg) for lat lon ped col.
const MAP: [(usize, usize, f64); 4] = [(0, 1, 1.5), (1, 0, -2.0), (2, 5, 0.7), (3, 2, 3.0)];
/// First-order gust spectra (K_g, a_g rad/s) of u v w p q r.
const GUSTS: [(f64, f64); 6] =
    [(2.0, 0.5), (1.5, 0.8), (1.0, 2.0), (0.1, 1.0), (0.1, 1.0), (0.3, 1.5)];

#[test]
fn a_known_model_gives_back_its_ceti() {
    let (_, v) = stabilize_mirror(&Preset::Uh60.at(Fidelity::QuasiStatic).unwrap()).unwrap();
    let mut m = Matrix::zeros(v.n_inputs(), 6);
    for (j, g, x) in MAP {
        m[(j, g)] = x;
    }
    let v = v.with_gust_matrix(v.b() * &m).unwrap();
    let gust = |g: usize, w: f64| GUSTS[g].0.powi(2) / (w * w + GUSTS[g].1.powi(2));
    let opts = FrequencyAdeOptions { low_rad_s: 0.05, high_rad_s: 20.0, points_per_decade: 40 };
    let band = opts.check().unwrap();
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
