//! The ABI through its own entry points: a handle gives the library's wind bit for bit (JSON
//! and the C struct alike), a reset repeats it, every bad argument is an error code with a
//! message and never a panic, and random configurations and lengths never crash it.

use proptest::prelude::*;
use std::ffi::{CStr, CString};
use turb_capi::*;
use turb_wind::{FlightState, WIND_STREAM, WindOptions};

fn last_error() -> String {
    // SAFETY: turb_last_error never returns null.
    unsafe { CStr::from_ptr(turb_last_error()) }.to_string_lossy().into_owned()
}

fn new_json(text: &str) -> Result<*mut TurbWind, (i32, String)> {
    let c = CString::new(text).unwrap();
    let mut h = std::ptr::null_mut();
    match turb_wind_new_json(c.as_ptr(), &mut h) {
        TURB_OK => Ok(h),
        code => {
            assert!(h.is_null());
            Err((code, last_error()))
        }
    }
}

/// A climb from hover at 10 ft to 400 ft and 60 ft/s, banking and turning.
fn states(n: usize) -> Vec<TurbFlightState> {
    (0..n)
        .map(|k| {
            let x = k as f64 / n as f64;
            TurbFlightState {
                height_ft: 10.0 + 390.0 * x,
                airspeed_ft_s: 60.0 * x,
                phi_rad: 0.3 * (3.0 * x).sin(),
                theta_rad: -0.05 * x,
                psi_rad: 1.5 * x,
            }
        })
        .collect()
}

fn run(h: *mut TurbWind, states: &[TurbFlightState]) -> Vec<[f64; 6]> {
    states
        .iter()
        .map(|s| {
            let mut out = [0.0; 6];
            assert_eq!(
                turb_wind_step(h, s, out.as_mut_ptr(), out.len()),
                TURB_OK,
                "{}",
                last_error()
            );
            out
        })
        .collect()
}

const JSON: &str = r#"{"model": "von-karman", "w20_ft_s": 20.0, "span_ft": 30.0,
    "wind_from_deg": 45.0, "shear": "log", "method": "exact", "seed": 9, "dt_s": 0.02,
    "discrete_gusts": [{"axis": "w", "amplitude_ft_s": 5.0, "length_ft": 100.0, "start_s": 4.0}]}"#;

/// The library's wind for the same options: `WindOptions` -> config (the `wind` stream) ->
/// `record` of realization 0 along the states.
fn library(options: &WindOptions, dt: f64, st: &[TurbFlightState]) -> Vec<[f64; 6]> {
    let cfg = options.config(dt, WIND_STREAM).unwrap().check().unwrap();
    let states: Vec<FlightState> = st
        .iter()
        .map(|s| FlightState {
            height_ft: s.height_ft,
            airspeed_ft_s: s.airspeed_ft_s,
            phi_rad: s.phi_rad,
            theta_rad: s.theta_rad,
            psi_rad: s.psi_rad,
        })
        .collect();
    cfg.record(0, &states)
        .unwrap()
        .iter()
        .map(|w| {
            let ([u, v, ww], [p, q, r]) = (w.body_ft_s, w.rates_rad_s);
            [u, v, ww, p, q, r]
        })
        .collect()
}

#[test]
fn a_handle_gives_the_librarys_wind_and_a_reset_repeats_it() {
    let st = states(3000);
    let h = new_json(JSON).unwrap();
    let got = run(h, &st);
    let mut options = WindOptions::new(
        turb_spectra::Model::VonKarman,
        turb_spectra::IntensityOptions {
            spec: turb_spectra::Specification::MilF8785C,
            w20: Some(20.0),
            severity: None,
            exceedance: None,
            span: 30.0,
            units: turb_spectra::LengthUnit::Feet,
        },
    );
    options.wind_direction = 45.0;
    options.shear = turb_wind::ShearLaw::Log;
    options.method = turb_filters::Method::Exact;
    options.noise.seed = 9;
    options.discrete_gust = vec![turb_wind::DiscreteGust {
        axis: turb_wind::Axis::W,
        amplitude: 5.0,
        length: 100.0,
        start_s: 4.0,
    }];
    assert_eq!(got, library(&options, 0.02, &st));
    assert_eq!(turb_wind_reset(h, 9), TURB_OK);
    assert_eq!(run(h, &st), got, "a reset with the same seed repeats the record");
    assert_eq!(turb_wind_reset(h, 10), TURB_OK);
    assert_ne!(run(h, &st), got, "another seed, another record");
    turb_wind_free(h);
}

/// A mean wind set through the ABI is the configuration's mean wind from that step on: a
/// handle set to 0 ft/s before its first step gives the record of a handle configured with
/// 0, and one set at step 1000 the same record until then; a negative mean wind is refused.
#[test]
fn a_mean_wind_set_through_the_abi_is_the_configured_one() {
    let st = states(2000);
    let zero =
        new_json(&JSON.replace("\"seed\": 9", "\"seed\": 9, \"mean_wind_ft_s\": 0.0")).unwrap();
    let expected = run(zero, &st);
    let set = new_json(JSON).unwrap();
    assert_eq!(turb_wind_set_mean_wind(set, 0.0), TURB_OK);
    assert_eq!(run(set, &st), expected);
    let late = new_json(JSON).unwrap();
    let default = new_json(JSON).unwrap();
    let first = run(late, &st[..1000]);
    assert_eq!(first, run(default, &st[..1000]));
    assert_eq!(turb_wind_set_mean_wind(late, 0.0), TURB_OK);
    let rest = run(late, &st[1000..]);
    assert_ne!(rest, run(default, &st[1000..]), "the mean wind changed the wind");
    assert_eq!(turb_wind_set_mean_wind(late, -1.0), TURB_ERR_CONFIG);
    assert!(last_error().contains("mean wind"), "{}", last_error());
    assert_eq!(turb_wind_set_mean_wind(std::ptr::null_mut(), 1.0), TURB_ERR_NULL);
    for h in [zero, set, late, default] {
        turb_wind_free(h);
    }
}

#[test]
fn the_c_struct_is_the_json_of_the_common_case() {
    let settings = TurbWindSettings {
        model: TURB_DRYDEN,
        w20_ft_s: 15.0,
        span_ft: 26.0,
        mean_wind_ft_s: f64::NAN,
        wind_from_deg: 90.0,
        dt_s: 0.01,
        seed: 3,
    };
    let mut h = std::ptr::null_mut();
    assert_eq!(turb_wind_new(&settings, &mut h), TURB_OK);
    let json = new_json(
        r#"{"model": "dryden", "w20_ft_s": 15.0, "span_ft": 26.0, "wind_from_deg": 90.0,
            "seed": 3, "dt_s": 0.01}"#,
    )
    .unwrap();
    let st = states(1000);
    assert_eq!(run(h, &st), run(json, &st));
    turb_wind_free(h);
    turb_wind_free(json);
}

#[test]
fn bad_arguments_are_error_codes_with_messages() {
    for (text, code, needle) in [
        (r#"{"model": "dryden", "span_ft": 26.0, "dt_s": 0.01, "w20": 3}"#, TURB_ERR_CONFIG, "w20"),
        (
            r#"{"model": "dryden", "w20_ft_s": -1.0, "span_ft": 26.0, "dt_s": 0.01}"#,
            TURB_ERR_CONFIG,
            "w20",
        ),
        (
            r#"{"model": "gusty", "w20_ft_s": 1.0, "span_ft": 26.0, "dt_s": 0.01}"#,
            TURB_ERR_CONFIG,
            "model",
        ),
        (
            r#"{"model": "dryden", "w20_ft_s": 1.0, "span_ft": 26.0, "dt_s": 0.0}"#,
            TURB_ERR_CONFIG,
            "dt",
        ),
        (
            r#"{"model": "dryden", "w20_ft_s": 1.0, "span_ft": 26.0, "dt_s": 0.01, "method": "fft"}"#,
            TURB_ERR_CONFIG,
            "method",
        ),
        (r#"not json"#, TURB_ERR_CONFIG, "expected"),
    ] {
        let (c, message) = new_json(text).unwrap_err();
        assert_eq!(c, code, "{text}: {message}");
        assert!(message.contains(needle), "{text}: {message}");
    }
    // null and invalid UTF-8
    let mut h = std::ptr::null_mut();
    assert_eq!(turb_wind_new_json(std::ptr::null(), &mut h), TURB_ERR_NULL);
    assert!(last_error().contains("json"));
    let bad = [0xff_u8, 0xfe, 0];
    assert_eq!(turb_wind_new_json(bad.as_ptr().cast(), &mut h), TURB_ERR_UTF8);
    assert_eq!(turb_wind_new(std::ptr::null(), &mut h), TURB_ERR_NULL);
    let good = TurbWindSettings {
        model: TURB_DRYDEN,
        w20_ft_s: 15.0,
        span_ft: 26.0,
        mean_wind_ft_s: f64::NAN,
        wind_from_deg: 0.0,
        dt_s: 0.01,
        seed: 0,
    };
    for (bad, needle) in [
        (TurbWindSettings { model: 7, ..good }, "model"),
        (TurbWindSettings { w20_ft_s: f64::NAN, ..good }, "w20"),
        (TurbWindSettings { span_ft: 0.0, ..good }, "span"),
        (TurbWindSettings { dt_s: f64::INFINITY, ..good }, "dt"),
        (TurbWindSettings { mean_wind_ft_s: -3.0, ..good }, "mean_wind"),
    ] {
        assert_eq!(turb_wind_new(&bad, &mut h), TURB_ERR_CONFIG, "{bad:?}");
        assert!(h.is_null());
        assert!(last_error().contains(needle), "{bad:?}: {}", last_error());
    }
    let c = CString::new(JSON).unwrap();
    assert_eq!(turb_wind_new_json(c.as_ptr(), std::ptr::null_mut()), TURB_ERR_NULL);

    let h = new_json(JSON).unwrap();
    let s = states(1)[0];
    let mut out = [0.0_f64; 8];
    assert_eq!(turb_wind_step(h, &s, out.as_mut_ptr(), 5), TURB_ERR_LENGTH);
    assert!(last_error().contains("5 values"));
    assert_eq!(turb_wind_step(h, std::ptr::null(), out.as_mut_ptr(), 6), TURB_ERR_NULL);
    assert_eq!(turb_wind_step(std::ptr::null_mut(), &s, out.as_mut_ptr(), 6), TURB_ERR_NULL);
    let mut bytes = [0_u8; 64];
    let misaligned = bytes.as_mut_ptr().wrapping_add(1).cast::<f64>();
    assert_eq!(turb_wind_step(h, &s, misaligned, 6), TURB_ERR_ALIGN);
    let below = TurbFlightState { height_ft: -5.0, ..s };
    assert_eq!(turb_wind_step(h, &below, out.as_mut_ptr(), 6), TURB_ERR_STATE);
    assert!(last_error().contains("height"), "{}", last_error());
    assert_eq!(out, [0.0; 8], "nothing written on error");
    let nan = TurbFlightState { airspeed_ft_s: f64::NAN, ..s };
    assert_eq!(turb_wind_step(h, &nan, out.as_mut_ptr(), 6), TURB_ERR_STATE);
    assert_eq!(turb_wind_step(h, &s, out.as_mut_ptr(), 6), TURB_OK);
    assert_eq!(turb_wind_reset(std::ptr::null_mut(), 1), TURB_ERR_NULL);
    turb_wind_free(h);
    turb_wind_free(std::ptr::null_mut());
}

fn value() -> impl Strategy<Value = String> {
    prop_oneof![
        any::<f64>().prop_map(|v| if v.is_finite() { format!("{v}") } else { "1e400".into() }),
        (-1.0e3..1.0e3_f64).prop_map(|v| format!("{v}")),
        "[a-z+-]{0,8}".prop_map(|s| format!("\"{s}\"")),
        Just("\"von-karman\"".to_string()),
        Just("\"dryden\"".to_string()),
        Just("null".to_string()),
        Just("[]".to_string()),
    ]
}

const KEYS: [&str; 12] = [
    "model",
    "w20_ft_s",
    "span_ft",
    "dt_s",
    "seed",
    "method",
    "shear",
    "severity",
    "mean_wind_ft_s",
    "airspeed_floor_ft_s",
    "signs",
    "nonsense",
];

proptest! {
    #![proptest_config(ProptestConfig { cases: 300, ..ProptestConfig::default() })]
    /// Random configurations, states and buffer lengths: every call returns a status from
    /// the documented codes and none is a caught panic.
    #[test]
    fn random_configurations_and_lengths_never_crash(
        pairs in proptest::collection::vec((0..KEYS.len(), value()), 0..10),
        heights in proptest::collection::vec(-10.0..2000.0_f64, 1..20),
        len in 0_usize..10,
    ) {
        let body: Vec<String> = pairs.iter().map(|(k, v)| format!("\"{}\": {v}", KEYS[*k])).collect();
        let text = format!("{{{}}}", body.join(", "));
        match new_json(&text) {
            Ok(h) => {
                let mut out = vec![0.0; len];
                for hgt in heights {
                    let s = TurbFlightState { height_ft: hgt, airspeed_ft_s: 20.0, phi_rad: 0.0, theta_rad: 0.0, psi_rad: 0.0 };
                    let code = turb_wind_step(h, &s, if len == 0 { std::ptr::null_mut() } else { out.as_mut_ptr() }, len);
                    prop_assert!([TURB_OK, TURB_ERR_NULL, TURB_ERR_LENGTH, TURB_ERR_STATE].contains(&code), "{code}: {}", last_error());
                }
                turb_wind_free(h);
            }
            Err((code, message)) => {
                prop_assert!(code == TURB_ERR_CONFIG, "{code}: {message}");
                prop_assert!(!message.is_empty());
            }
        }
    }
}
