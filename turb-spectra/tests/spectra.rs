//! turb-spectra against the sheet's checks (turbulence.md sections 2, 4, 6).

use turb_spectra::altitude::{TABLE_ALTITUDE_FT, TABLE_SIGMA_FT_S, table_sigma_ft_s};
use turb_spectra::{
    Component, Exceedance, LengthUnit, Model, Severity, Specification, Spectra, SpectraError,
    TurbulenceParams, VonKarmanConstant,
};

const SPECS: [Specification; 2] = [Specification::MilF8785C, Specification::MilHdbk1797];
const MODELS: [Model; 2] = [Model::Dryden, Model::VonKarman];

fn table2(spec: Specification) -> TurbulenceParams {
    TurbulenceParams::low_altitude(spec, 20.0, 15.0, 26.0, LengthUnit::Feet).unwrap()
}

#[test]
fn thesis_table_2_parameters() {
    let p = table2(Specification::MilF8785C);
    let [su, sv, sw] = p.sigma();
    let [lu, lv, lw] = p.length();
    // published to 4 and 3 decimals in the sheet
    assert!((su - 2.8937).abs() < 5e-5 && (sv - 2.8937).abs() < 5e-5, "{su}");
    assert_eq!(sw, 1.5);
    assert!((lu - 143.589).abs() < 5e-4 && (lv - 143.589).abs() < 5e-4, "{lu}");
    assert_eq!(lw, 20.0);
    // 1797 convention halves L_v and L_w, keeps L_u
    let h = table2(Specification::MilHdbk1797);
    assert_eq!(h.length(), [lu, lv / 2.0, 10.0]);
    assert_eq!(h.sigma(), p.sigma());
}

#[test]
fn every_psd_integrates_to_its_variance() {
    // Dryden: exactly sigma^2 (1e-9; the integrator is good to ~1e-12).
    // von Karman: exactly sigma^2 with the exact constant, within 1e-4 with 1.339.
    // p: the closed form 0.954 sigma_w / (b^2/3 L_w^1/3) (to 1e-9 from its exact constant,
    // to 3 digits from 0.954).
    for spec in SPECS {
        let p = table2(spec);
        for model in MODELS {
            let s = Spectra::new(model, p);
            let exact = s.with_constant(VonKarmanConstant::Exact);
            for (i, c) in [Component::U, Component::V, Component::W].into_iter().enumerate() {
                let s2 = p.sigma()[i].powi(2);
                match model {
                    Model::Dryden => {
                        let v = s.variance(c);
                        assert!((v / s2 - 1.0).abs() < 1e-9, "{spec:?} {c:?}: {v} vs {s2}");
                    }
                    Model::VonKarman => {
                        assert!((exact.variance(c) / s2 - 1.0).abs() < 1e-9, "{spec:?} {c:?}");
                        assert!((s.variance(c) / s2 - 1.0).abs() < 1e-4, "{spec:?} {c:?}");
                    }
                }
            }
            let sp = s.sigma_p();
            assert!((s.variance(Component::P) / (sp * sp) - 1.0).abs() < 1e-9);
            let approx = 0.954 * p.sigma()[2] / (26f64.powf(2.0 / 3.0) * 20f64.powf(1.0 / 3.0));
            assert!((sp / approx - 1.0).abs() < 5e-4, "{sp} vs {approx}");
            // q and r: finite, positive, and equal across specifications (next test)
            assert!(s.variance(Component::Q) > 0.0 && s.variance(Component::R) > 0.0);
        }
    }
}

#[test]
fn both_specifications_give_the_same_physical_spectra() {
    let a = table2(Specification::MilF8785C);
    let b = a.to_spec(Specification::MilHdbk1797);
    for model in MODELS {
        let (sa, sb) = (Spectra::new(model, a), Spectra::new(model, b));
        for c in Component::ALL {
            for k in -60..=40 {
                let o = 10f64.powf(k as f64 / 10.0);
                let (x, y) = (sa.spatial(c, o), sb.spatial(c, o));
                assert!((x - y).abs() <= 1e-13 * x.abs(), "{model:?} {c:?} at {o}: {x} vs {y}");
            }
        }
    }
    // and mixing them is visible: 8785C formulas with 1797 lengths differ by far more
    let mixed = TurbulenceParams::new(
        Specification::MilF8785C,
        b.sigma(),
        b.length(),
        26.0,
        LengthUnit::Feet,
    )
    .unwrap();
    let w_a = Spectra::new(Model::Dryden, a).spatial(Component::W, 0.0);
    let w_m = Spectra::new(Model::Dryden, mixed).spatial(Component::W, 0.0);
    assert!((w_a / w_m - 2.0).abs() < 1e-12);
}

#[test]
fn temporal_form_and_units() {
    let p = table2(Specification::MilF8785C);
    let s = Spectra::new(Model::VonKarman, p);
    let v = 15.0;
    for c in Component::ALL {
        let w = 0.7;
        assert_eq!(s.temporal(c, w, v).unwrap(), s.spatial(c, w / v) / v);
    }
    // SI: velocities scale by 0.3048 (PSD of u per rad/s by 0.3048^2), rate PSDs are unit-free
    let si = p.in_units(LengthUnit::Meters);
    let ssi = Spectra::new(Model::VonKarman, si);
    let v_si = v * 0.3048;
    for c in Component::ALL {
        let ft = s.temporal(c, 2.0, v).unwrap();
        let m = ssi.temporal(c, 2.0, v_si).unwrap();
        let factor = if c.is_rate() { 1.0 } else { 0.3048f64.powi(2) };
        assert!((m / (ft * factor) - 1.0).abs() < 1e-12, "{c:?}");
    }
    // constructing in metres from metres gives the same as converting
    let direct = TurbulenceParams::low_altitude(
        Specification::MilF8785C,
        20.0 * 0.3048,
        15.0 * 0.3048,
        26.0 * 0.3048,
        LengthUnit::Meters,
    )
    .unwrap();
    for i in 0..3 {
        assert!((direct.sigma()[i] / si.sigma()[i] - 1.0).abs() < 1e-12);
        assert!((direct.length()[i] / si.length()[i] - 1.0).abs() < 1e-12);
    }
}

#[test]
fn high_frequency_slopes() {
    // Dryden -2, von Karman -5/3 (Kolmogorov): log-log slope over L Omega in [1e4, 1e5];
    // the next term of the expansion is O((L Omega)^-2) = 1e-8 there.
    let p = table2(Specification::MilF8785C);
    for (model, slope) in [(Model::Dryden, -2.0), (Model::VonKarman, -5.0 / 3.0)] {
        let s = Spectra::new(model, p);
        for c in [Component::U, Component::V, Component::W] {
            let (o1, o2) = (1e4 / p.length()[c.index()], 1e5 / p.length()[c.index()]);
            let m = (s.spatial(c, o2) / s.spatial(c, o1)).log10();
            assert!((m - slope).abs() < 1e-6, "{model:?} {c:?}: {m}");
        }
    }
}

#[test]
fn altitude_models() {
    let ft = LengthUnit::Feet;
    // at 1000 ft the bracket is 1: everything coincides
    let p =
        TurbulenceParams::low_altitude(Specification::MilF8785C, 1000.0, 30.0, 30.0, ft).unwrap();
    for i in 0..3 {
        assert!((p.sigma()[i] - 3.0).abs() < 1e-12);
        assert!((p.length()[i] - 1000.0).abs() < 1e-9);
    }
    // table values at the table altitudes, linear between
    for (r, e) in [Exceedance::P1e2, Exceedance::P1e3, Exceedance::P1e5].into_iter().enumerate() {
        let row = [2, 3, 5][r];
        for (j, &h) in TABLE_ALTITUDE_FT.iter().enumerate() {
            assert_eq!(table_sigma_ft_s(h, e).unwrap(), TABLE_SIGMA_FT_S[row][j]);
        }
        let mid = 0.5 * (TABLE_ALTITUDE_FT[3] + TABLE_ALTITUDE_FT[4]);
        let want = 0.5 * (TABLE_SIGMA_FT_S[row][3] + TABLE_SIGMA_FT_S[row][4]);
        assert!((table_sigma_ft_s(mid, e).unwrap() - want).abs() < 1e-12);
    }
    // medium/high: isotropic, L = 1750 / 2500
    let d = TurbulenceParams::medium_high(
        Specification::MilF8785C,
        Model::Dryden,
        7500.0,
        Exceedance::P1e3,
        30.0,
        ft,
    )
    .unwrap();
    assert_eq!(d.length(), [1750.0; 3]);
    assert_eq!(d.sigma(), [10.1; 3]);
    let k = TurbulenceParams::medium_high(
        Specification::MilHdbk1797,
        Model::VonKarman,
        7500.0,
        Exceedance::P1e3,
        30.0,
        ft,
    )
    .unwrap();
    assert_eq!(k.length(), [2500.0, 1250.0, 1250.0]);
    // transition is continuous at both ends and linear in between
    let w20 = Severity::Moderate.w20_ft_s();
    let e = Severity::Moderate.exceedance();
    let at = |h: f64| {
        TurbulenceParams::from_altitude(
            Specification::MilF8785C,
            Model::VonKarman,
            h,
            w20,
            e,
            30.0,
            ft,
        )
        .unwrap()
    };
    let (a, b, m) = (at(1000.0), at(2000.0), at(1500.0));
    let lo = at(999.999);
    let hi = at(2000.001);
    for i in 0..3 {
        assert!((lo.sigma()[i] - a.sigma()[i]).abs() < 1e-4);
        assert!((hi.sigma()[i] - b.sigma()[i]).abs() < 1e-4);
        assert!((m.sigma()[i] - 0.5 * (a.sigma()[i] + b.sigma()[i])).abs() < 1e-12);
        assert!((m.length()[i] - 0.5 * (a.length()[i] + b.length()[i])).abs() < 1e-9);
    }
    assert!((Severity::Light.w20_ft_s() - 15.0 * 1.6878098571011957).abs() < 1e-12);
}

#[test]
fn invalid_parameters_are_typed_errors() {
    let ft = LengthUnit::Feet;
    let spec = Specification::MilF8785C;
    let name = |r: Result<TurbulenceParams, SpectraError>| match r {
        Err(SpectraError::InvalidParameter(p)) => p.name,
        other => panic!("expected an error, got {other:?}"),
    };
    assert_eq!(name(TurbulenceParams::low_altitude(spec, 0.0, 15.0, 26.0, ft)), "altitude");
    assert_eq!(name(TurbulenceParams::low_altitude(spec, -5.0, 15.0, 26.0, ft)), "altitude");
    assert_eq!(name(TurbulenceParams::low_altitude(spec, 20.0, f64::NAN, 26.0, ft)), "w20");
    assert_eq!(name(TurbulenceParams::low_altitude(spec, 20.0, 15.0, 0.0, ft)), "span");
    assert_eq!(name(TurbulenceParams::new(spec, [1.0, -1.0, 1.0], [1.0; 3], 1.0, ft)), "sigma_v");
    assert_eq!(
        name(TurbulenceParams::new(spec, [1.0; 3], [1.0, 1.0, f64::INFINITY], 1.0, ft)),
        "length_w"
    );
    assert!(TurbulenceParams::low_altitude(spec, 1500.0, 15.0, 26.0, ft).is_err());
    assert!(
        TurbulenceParams::medium_high(spec, Model::Dryden, 50000.0, Exceedance::P1e2, 26.0, ft)
            .is_err(),
        "sigma 0 there"
    );
    let s = Spectra::new(Model::Dryden, table2(spec));
    for v in [0.0, -15.0, f64::NAN] {
        assert!(matches!(
            s.temporal(Component::U, 1.0, v),
            Err(SpectraError::InvalidParameter(p)) if p.name == "airspeed"
        ));
    }
    assert!("kolmogorov".parse::<Model>().is_err());
    assert_eq!("MIL-HDBK-1797".parse::<Specification>().unwrap(), Specification::MilHdbk1797);
}
