//! The field through the ABI: its frames are the library's overlap-add stream for the same
//! configuration, points and seed, whatever the chunks they are asked in; a reset repeats
//! it; bad arguments are error codes with messages; random lengths never crash it.

use proptest::prelude::*;
use std::ffi::{CStr, CString};
use turb_capi::*;
use turb_names::Params;

const JSON: &str = r#"{"model": "von-karman", "altitude_ft": 50.0, "w20_ft_s": 20.0,
    "airspeed_ft_s": 30.0, "span_ft": 20.0, "seed": 4, "dt_s": 0.02}"#;
const POINTS: [f64; 9] = [5.0, 5.0, 0.0, 5.0, -5.0, 0.0, -5.0, 0.0, -1.0];

fn last_error() -> String {
    // SAFETY: never null.
    unsafe { CStr::from_ptr(turb_last_error()) }.to_string_lossy().into_owned()
}

fn new_field(text: &str, points: &[f64]) -> Result<*mut TurbField, (i32, String)> {
    let c = CString::new(text).unwrap();
    let mut h = std::ptr::null_mut();
    match turb_field_new_json(c.as_ptr(), points.as_ptr(), points.len() / 3, &mut h) {
        TURB_OK => Ok(h),
        code => {
            assert!(h.is_null());
            Err((code, last_error()))
        }
    }
}

fn fill(h: *mut TurbField, chunks: &[usize]) -> Vec<f64> {
    let c = turb_field_channels(h);
    let mut all = Vec::new();
    for &frames in chunks {
        let mut out = vec![0.0; frames * c];
        assert_eq!(
            turb_field_fill(h, out.as_mut_ptr(), frames, out.len()),
            TURB_OK,
            "{}",
            last_error()
        );
        all.extend(out);
    }
    all
}

/// The library's stream: the same options built here, the `field` stream of seed 4.
fn library(frames: usize) -> Vec<f64> {
    let turbulence = turb_spectra::TurbulenceOptions {
        model: turb_spectra::Model::VonKarman,
        intensity: turb_spectra::IntensityOptions {
            spec: turb_spectra::Specification::MilF8785C,
            w20: Some(20.0),
            severity: None,
            exceedance: None,
            span: 20.0,
            units: turb_spectra::LengthUnit::Feet,
        },
        altitude: Some(50.0),
        sigma: None,
        length: None,
        airspeed: 30.0,
    };
    let points = POINTS
        .chunks(3)
        .enumerate()
        .map(|(i, p)| turb_field::Point::new(format!("p{i}"), [p[0], p[1], p[2]]))
        .collect();
    let field = turb_field::ValidField::new(
        turbulence.check().unwrap(),
        turb_field::Points::new(points).unwrap(),
        (0.02, u32::MAX as usize),
        turb_lti_sim::NoiseSource::new(4, turb_field::FIELD_STREAM),
        &turb_field::FieldSettings::default(),
    )
    .unwrap();
    let mut out = vec![0.0; frames * 9];
    field.stream(0).unwrap().fill(&mut out).unwrap();
    out
}

#[test]
fn the_frames_are_the_librarys_stream_in_any_chunks_and_a_reset_repeats_them() {
    let h = new_field(JSON, &POINTS).unwrap();
    assert_eq!(turb_field_channels(h), 9);
    let chunks = [1, 7, 500, 4000, 2492];
    let got = fill(h, &chunks);
    assert_eq!(got, library(7000));
    assert_eq!(turb_field_reset(h, 4), TURB_OK);
    assert_eq!(fill(h, &[7000]), got);
    assert_eq!(turb_field_reset(h, 5), TURB_OK);
    assert_ne!(fill(h, &[100]), got[..900].to_vec());
    turb_field_free(h);
}

#[test]
fn bad_field_arguments_are_error_codes_with_messages() {
    for (text, points, code, needle) in [
        (JSON.replace("\"seed\"", "\"seeds\""), POINTS.to_vec(), TURB_ERR_CONFIG, "seeds"),
        (JSON.replace("30.0", "0.0"), POINTS.to_vec(), TURB_ERR_CONFIG, "airspeed"),
        (JSON.to_string(), vec![0.0, f64::NAN, 0.0], TURB_ERR_CONFIG, "NaN"),
        (JSON.to_string(), vec![], TURB_ERR_LENGTH, "n_points"),
        (
            JSON.replace("\"dt_s\"", "\"block_s\": 0.01, \"dt_s\""),
            POINTS.to_vec(),
            TURB_ERR_CONFIG,
            "block",
        ),
    ] {
        let (c, message) = new_field(&text, &points).unwrap_err();
        assert_eq!(c, code, "{text}: {message}");
        assert!(message.contains(needle), "{text}: {message}");
    }
    let c = CString::new(JSON).unwrap();
    let mut h = std::ptr::null_mut();
    assert_eq!(turb_field_new_json(c.as_ptr(), std::ptr::null(), 3, &mut h), TURB_ERR_NULL);
    assert_eq!(turb_field_new_json(std::ptr::null(), POINTS.as_ptr(), 3, &mut h), TURB_ERR_NULL);
    assert_eq!(
        turb_field_new_json(c.as_ptr(), POINTS.as_ptr(), 3, std::ptr::null_mut()),
        TURB_ERR_NULL
    );
    let h = new_field(JSON, &POINTS).unwrap();
    let mut out = vec![0.0; 18];
    assert_eq!(turb_field_fill(h, out.as_mut_ptr(), 3, 18), TURB_ERR_LENGTH);
    assert!(last_error().contains("27"), "{}", last_error());
    assert_eq!(turb_field_fill(h, std::ptr::null_mut(), 1, 9), TURB_ERR_NULL);
    assert_eq!(turb_field_fill(h, out.as_mut_ptr(), usize::MAX, usize::MAX), TURB_ERR_LENGTH);
    assert_eq!(turb_field_fill(h, out.as_mut_ptr(), 0, 0), TURB_OK);
    assert_eq!(turb_field_channels(std::ptr::null()), 0);
    assert_eq!(turb_field_reset(std::ptr::null_mut(), 1), TURB_ERR_NULL);
    turb_field_free(h);
    turb_field_free(std::ptr::null_mut());
}

proptest! {
    #![proptest_config(ProptestConfig { cases: 64, ..ProptestConfig::default() })]
    /// Random frame counts and buffer lengths: OK exactly when the buffer holds the frames.
    #[test]
    fn random_lengths_never_crash(requests in proptest::collection::vec((0_usize..50, 0_usize..500), 1..8)) {
        let h = new_field(JSON, &POINTS).unwrap();
        for (frames, len) in requests {
            let mut out = vec![0.0; len.max(1)];
            let code = turb_field_fill(h, out.as_mut_ptr(), frames, len);
            let fits = frames * 9 <= len;
            prop_assert_eq!(code == TURB_OK, fits, "{} frames, {} values: {}", frames, len, code);
            prop_assert!(code == TURB_OK || code == TURB_ERR_LENGTH);
        }
        turb_field_free(h);
    }
}
