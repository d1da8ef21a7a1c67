//! Agreement with SciPy itself: `fixtures/scipy_welch.json` holds a record and SciPy's
//! welch / csd / coherence outputs for six option sets (regenerate with
//! `fixtures/make_scipy_fixture.py`). Tolerance 1e-11 relative to the largest value: the
//! JSON stores 17 significant digits, and two FFT implementations differ by ~1e-14.

use turb_analysis::{Average, Detrend, Scaling, WelchParams, Window, coherence, csd, welch};

fn params(fs: f64, kw: &serde_json::Map<String, serde_json::Value>) -> WelchParams {
    let mut p = WelchParams::new(fs);
    for (k, v) in kw {
        match k.as_str() {
            "window" => p.window = v.as_str().unwrap().parse::<Window>().unwrap(),
            "nperseg" => p.nperseg = v.as_u64().unwrap() as usize,
            "noverlap" => p.noverlap = Some(v.as_u64().unwrap() as usize),
            "nfft" => p.nfft = Some(v.as_u64().unwrap() as usize),
            "detrend" => {
                p.detrend = match v.as_str() {
                    Some("linear") => Detrend::Linear,
                    Some("constant") => Detrend::Constant,
                    _ => Detrend::None,
                }
            }
            "scaling" => {
                p.scaling = if v == "spectrum" { Scaling::Spectrum } else { Scaling::Density }
            }
            "average" => p.average = if v == "median" { Average::Median } else { Average::Mean },
            "return_onesided" => p.onesided = v.as_bool().unwrap(),
            other => panic!("fixture option {other} not mapped"),
        }
    }
    p
}

fn vecf(v: &serde_json::Value) -> Vec<f64> {
    v.as_array().unwrap().iter().map(|x| x.as_f64().unwrap()).collect()
}

fn close(got: &[f64], want: &[f64], what: &str) {
    assert_eq!(got.len(), want.len(), "{what}");
    let scale = want.iter().map(|v| v.abs()).fold(0.0, f64::max);
    for (k, (g, w)) in got.iter().zip(want).enumerate() {
        assert!((g - w).abs() <= 1e-11 * scale, "{what} bin {k}: {g} vs {w}");
    }
}

#[test]
fn equals_scipy_signal() {
    let text = std::fs::read_to_string(concat!(
        env!("CARGO_MANIFEST_DIR"),
        "/tests/fixtures/scipy_welch.json"
    ))
    .unwrap();
    let fx: serde_json::Value = serde_json::from_str(&text).unwrap();
    let fs = fx["fs"].as_f64().unwrap();
    let (x, y) = (vecf(&fx["x"]), vecf(&fx["y"]));
    let cases = fx["cases"].as_array().unwrap();
    assert_eq!(cases.len(), 6);
    for c in cases {
        let name = c["name"].as_str().unwrap();
        let p = params(fs, c["kwargs"].as_object().unwrap());
        let pxx = welch(&x, &p).unwrap();
        close(&pxx.frequency_hz, &vecf(&c["f"]), &format!("{name} f"));
        close(&pxx.values, &vecf(&c["pxx"]), &format!("{name} pxx"));
        let pxy = csd(&x, &y, &p).unwrap();
        let re: Vec<f64> = pxy.values.iter().map(|v| v.re).collect();
        let im: Vec<f64> = pxy.values.iter().map(|v| v.im).collect();
        let (wre, wim) = (vecf(&c["pxy_re"]), vecf(&c["pxy_im"]));
        let mag = wre.iter().chain(&wim).map(|v| v.abs()).fold(0.0, f64::max);
        for k in 0..re.len() {
            assert!((re[k] - wre[k]).abs() <= 1e-11 * mag, "{name} pxy re {k}");
            assert!((im[k] - wim[k]).abs() <= 1e-11 * mag, "{name} pxy im {k}");
        }
        // scipy.signal.coherence always averages with the mean and is one-sided
        let cp =
            WelchParams { average: Average::Mean, scaling: Scaling::Density, onesided: true, ..p };
        let coh = coherence(&x, &y, &cp).unwrap();
        close(&coh.values, &vecf(&c["cxy"]), &format!("{name} coherence"));
    }
}
