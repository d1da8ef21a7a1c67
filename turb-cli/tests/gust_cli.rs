//! `turb gust` and `turb spectrum` against the libraries (same seed: the same numbers).

mod common;
use common::{TABLE2, assert_fails, parse_csv, turb};
use turb::filters::{GustConfig, Method};
use turb::spectra::{Component, Model, Spectra};

#[test]
fn gust_equals_the_library_for_every_method() {
    let p = common::table2_params();
    for (name, m) in [
        ("zoh", Method::Zoh),
        ("exact", Method::Exact),
        ("fft", Method::Fft),
        ("tustin", Method::Tustin),
    ] {
        let mut args = TABLE2.to_vec();
        args.extend(["--dt", "0.01", "--duration", "2", "--seed", "42", "--method", name]);
        let mut full = vec!["gust"];
        full.extend(args);
        let (code, out, err) = turb(&full);
        assert_eq!(code, 0, "{err}");
        let (names, cols) = parse_csv(&out);
        assert_eq!(names, ["time", "u", "v", "w", "p", "q", "r"]);
        let lib = GustConfig::new(Model::VonKarman, p, 15.0, 0.01)
            .method(m)
            .seed(42)
            .check()
            .unwrap()
            .generate(201, 0)
            .unwrap();
        assert_eq!(cols[0].len(), 201);
        for i in 0..6 {
            assert_eq!(cols[i + 1], lib.component(i), "{name} column {i}");
        }
        assert_eq!(cols[0][200], 2.0);
    }
}

#[test]
fn gust_npy_and_units() {
    let dir = tempfile::tempdir().unwrap();
    let f = dir.path().join("g.npy");
    let (code, _, err) = turb(&[
        "gust",
        "--model",
        "dryden",
        "--sigma",
        "1",
        "--length",
        "100",
        "--airspeed",
        "10",
        "--span",
        "8",
        "--units",
        "m",
        "--dt",
        "0.1",
        "--duration",
        "10",
        "-o",
        f.to_str().unwrap(),
    ]);
    assert_eq!(code, 0, "{err}");
    let bytes = std::fs::read(&f).unwrap();
    let arr = npyz::NpyFile::new(&bytes[..]).unwrap();
    assert_eq!(arr.shape(), &[101, 7]);
}

#[test]
fn spectrum_equals_the_library() {
    let mut args = vec![
        "spectrum",
        "--component",
        "q",
        "--points",
        "5",
        "--omega-min",
        "0.1",
        "--omega-max",
        "10",
    ];
    args.extend(TABLE2);
    let (code, out, err) = turb(&args);
    assert_eq!(code, 0, "{err}");
    let (names, cols) = parse_csv(&out);
    assert_eq!(names, ["omega_rad_s", "psd"]);
    let p = common::table2_params();
    let s = Spectra::new(Model::VonKarman, p);
    for (w, v) in cols[0].iter().zip(&cols[1]) {
        assert_eq!(*v, s.temporal(Component::Q, *w, 15.0).unwrap());
    }
    assert!((cols[0][4] - 10.0).abs() < 1e-12);
}

#[test]
fn gust_bad_input_exits_2() {
    let base = [
        "gust",
        "--model",
        "dryden",
        "--altitude",
        "20",
        "--w20",
        "15",
        "--span",
        "26",
        "--duration",
        "10",
    ];
    let cases: Vec<(Vec<&str>, &str)> = vec![
        (vec!["--airspeed", "0", "--dt", "0.01"], "airspeed"),
        (vec!["--airspeed", "-3", "--dt", "0.01"], "airspeed"),
        (vec!["--airspeed", "15", "--dt", "0"], "dt"),
        (vec!["--airspeed", "15", "--dt", "1.5", "--method", "recursive"], "length_w"),
        (vec!["--airspeed", "15", "--dt", "0.01", "--signs", "+q"], "+q"),
        (vec!["--airspeed", "15", "--dt", "0.01", "--exceedance", "0.5"], "exceedance"),
    ];
    for (extra, needle) in cases {
        let mut args = base.to_vec();
        args.extend(extra);
        assert_fails(&args, needle);
    }
    let (code, _, err) = turb(&[
        "gust",
        "--model",
        "dryden",
        "--sigma",
        "-1",
        "--length",
        "100",
        "--airspeed",
        "10",
        "--span",
        "8",
        "--dt",
        "0.1",
        "--duration",
        "1",
    ]);
    assert_eq!(code, 2);
    assert!(err.contains("sigma"), "{err}");
    let mut args = vec!["gust", "--method", "recursive", "--dt", "0.01", "--duration", "1"];
    args.extend(TABLE2);
    let (code, _, err) = turb(&args);
    assert_eq!(code, 2);
    assert!(err.contains("Dryden turbulence only"), "{err}");
}
