//! Provenance of the shipped Iris+ CETI parameters (`FirstOrderCeti::iris_plus_derived`):
//! the CETI input the physics Iris+ model needs to reproduce its response to von Karman
//! turbulence (delta = B+ Bt x_g, the extraction of docs/ceti-ade.md section 6 with exact state
//! derivatives), fitted with K / (s + a). This test recomputes the fit and requires the
//! shipped values to lie within 5 of its standard errors.

use turb::prelude::*;

#[test]
fn iris_plus_ceti_parameters_are_reproducible() {
    let iris = turb::vehicles::presets::iris_plus().unwrap();
    let r = turb::vehicles::presets::iris_plus_params().rotors[0].radius_ft;
    let p = TurbulenceParams::low_altitude(
        Specification::MilF8785C,
        20.0,
        15.0,
        4.0 * r,
        LengthUnit::Feet,
    )
    .unwrap();
    let dt = 0.01;
    let g = GustConfig::new(Model::VonKarman, p, 15.0, dt)
        .method(Method::Fft)
        .seed(1)
        .check()
        .unwrap()
        .record(1 << 20, 0)
        .unwrap();
    let d = turb::ade::ceti_equivalent(&iris, &g).unwrap();
    assert_eq!(d.unit("lon").unwrap(), iris.inputs()[0].1, "named and in units as the input");
    let lon = d.channel("lon").unwrap();
    let psd = turb::analysis::welch(lon, &WelchParams::new(1.0 / dt).nperseg(4096)).unwrap();
    let fit = turb::ceti::fit_first_order(&psd, 0.01, 5.0).unwrap();
    eprintln!("Iris+ CETI from physics: {fit:?}");
    let shipped = FirstOrderCeti::iris_plus_derived();
    assert!(
        (shipped.gain / fit.gain - 1.0).abs() < 5.0 * fit.gain_rel_std,
        "{shipped:?} vs {fit:?}"
    );
    assert!(
        (shipped.break_rad_s / fit.break_rad_s - 1.0).abs() < 5.0 * fit.break_rel_std,
        "{shipped:?} vs {fit:?}"
    );
}
