//! End-to-end tests of the `turb` binary: outputs equal the library's numbers exactly (the
//! CSV holds shortest round-trip decimals), bad input exits 2 with one stderr line and
//! leaves no output file.

mod common;
use common::{assert_fails, parse_csv, turb};
use std::path::Path;
use turb::analysis::WelchParams;
use turb::lti::{Interpolation, ModelFile, lsim};

fn signal_csv(dir: &Path) -> (String, Vec<f64>, Vec<f64>) {
    let n = 2000;
    let dt = 0.01;
    let x: Vec<f64> = (0..n)
        .map(|k| ((k * 7919 % 1009) as f64 / 1009.0 - 0.5) + (0.3 * k as f64).sin())
        .collect();
    let y: Vec<f64> =
        (0..n).map(|k| if k == 0 { 0.0 } else { 0.5 * x[k] + 0.4 * x[k - 1] }).collect();
    let mut s = String::from("time,u,w\n");
    for k in 0..n {
        s.push_str(&format!("{},{},{}\n", k as f64 * dt, x[k], y[k]));
    }
    let path = dir.join("sig.csv");
    std::fs::write(&path, s).unwrap();
    (path.to_string_lossy().into_owned(), x, y)
}

#[test]
fn psd_equals_the_library_and_takes_fs_from_time() {
    let dir = tempfile::tempdir().unwrap();
    let (path, x, y) = signal_csv(dir.path());
    let (code, out, err) =
        turb(&["psd", "--input", &path, "--nperseg", "512", "--window", "hamming"]);
    assert_eq!(code, 0, "{err}");
    let (names, cols) = parse_csv(&out);
    assert_eq!(names, ["frequency_hz", "u", "w"]);
    let p = WelchParams::new(100.0).nperseg(512).window(turb::analysis::Window::Hamming);
    let fs_check = turb::analysis::welch(&x, &p).unwrap();
    // fs from the time column is 1 / 0.01 up to the rounding of 0.01 * k: compare frequencies
    // to 1e-9 and values to 1e-9 relative (fs enters the density scale).
    for (a, b) in cols[0].iter().zip(&fs_check.frequency_hz) {
        assert!((a - b).abs() < 1e-9);
    }
    for (a, b) in cols[1].iter().zip(&fs_check.values) {
        assert!((a - b).abs() <= 1e-9 * b.abs().max(1e-12), "{a} vs {b}");
    }
    let wy = turb::analysis::welch(&y, &p).unwrap();
    assert!((cols[2][10] - wy.values[10]).abs() <= 1e-9 * wy.values[10]);
    // with --fs given, exactly the library's numbers
    let (_, out, _) = turb(&["psd", "--input", &path, "--fs", "100", "--columns", "u"]);
    let (names, cols) = parse_csv(&out);
    assert_eq!(names, ["frequency_hz", "u"]);
    let lib = turb::analysis::welch(&x, &WelchParams::new(100.0)).unwrap();
    assert_eq!(cols[1], lib.values);
}

#[test]
fn coherence_and_output_formats() {
    let dir = tempfile::tempdir().unwrap();
    let (path, x, y) = signal_csv(dir.path());
    let npy = dir.path().join("c.npy");
    let json = dir.path().join("c.json");
    for o in [&npy, &json] {
        let (code, out, err) = turb(&[
            "coherence",
            "--input",
            &path,
            "--x",
            "u",
            "--y",
            "w",
            "--fs",
            "100",
            "-o",
            o.to_str().unwrap(),
        ]);
        assert_eq!(code, 0, "{err}");
        assert!(out.is_empty());
    }
    let lib = turb::analysis::coherence(&x, &y, &WelchParams::new(100.0)).unwrap();
    let bytes = std::fs::read(&npy).unwrap();
    let arr = npyz::NpyFile::new(&bytes[..]).unwrap();
    assert_eq!(arr.shape(), &[lib.values.len() as u64, 2]);
    let data: Vec<f64> = arr.into_vec().unwrap();
    for (k, v) in lib.values.iter().enumerate() {
        assert_eq!(data[2 * k + 1], *v);
        assert_eq!(data[2 * k], lib.frequency_hz[k]);
    }
    let j: serde_json::Value =
        serde_json::from_str(&std::fs::read_to_string(&json).unwrap()).unwrap();
    assert_eq!(j["coherence"].as_array().unwrap().len(), lib.values.len());
    assert_eq!(j["coherence"][5].as_f64().unwrap(), lib.values[5]);
}

fn write_model(dir: &Path, name: &str, text: &str) -> String {
    let p = dir.join(name);
    std::fs::write(&p, text).unwrap();
    p.to_string_lossy().into_owned()
}

#[test]
fn c2d_and_lsim_equal_the_library() {
    let dir = tempfile::tempdir().unwrap();
    let model = write_model(
        dir.path(),
        "m.json",
        r#"{"a": [[0, 1], [-4, -0.8]], "b": [[0], [4]], "c": [[1, 0]], "d": [[0]], "dt": null,
            "state_names": ["x", "v"], "input_names": ["f"], "output_names": ["pos"]}"#,
    );
    let (code, out, err) = turb(&["c2d", "--model", &model, "--dt", "0.05", "--method", "zoh"]);
    assert_eq!(code, 0, "{err}");
    let d: ModelFile = serde_json::from_str(&out).unwrap();
    assert_eq!(d.dt, Some(0.05));
    let f: ModelFile = serde_json::from_str(&std::fs::read_to_string(&model).unwrap()).unwrap();
    let lib =
        turb::lti::c2d(&f.to_state_space().unwrap(), 0.05, turb::lti::Discretization::Zoh).unwrap();
    assert_eq!(d.to_state_space().unwrap(), lib);
    assert_eq!(d.state_names, ["x", "v"]);
    // TOML output reads back to the same model
    let toml_path = dir.path().join("d.toml");
    let (code, _, err) =
        turb(&["c2d", "--model", &model, "--dt", "0.05", "-o", toml_path.to_str().unwrap()]);
    assert_eq!(code, 0, "{err}");
    let t: ModelFile = toml::from_str(&std::fs::read_to_string(&toml_path).unwrap()).unwrap();
    assert_eq!(t, d);

    // lsim: input by name, with x0
    let n = 300;
    let mut s = String::from("time,f\n");
    let mut u = Vec::new();
    let time: Vec<f64> = (0..n).map(|k| k as f64 * 0.05).collect();
    for (k, t) in time.iter().enumerate() {
        let v = if k > 20 { 1.0 } else { 0.0 } + 0.1 * t.sin();
        u.push(v);
        s.push_str(&format!("{t},{v}\n"));
    }
    let input = dir.path().join("u.csv");
    std::fs::write(&input, s).unwrap();
    for interp in ["zoh", "foh"] {
        let (code, out, err) = turb(&[
            "lsim",
            "--model",
            &model,
            "--input",
            input.to_str().unwrap(),
            "--x0",
            "0.5,-1",
            "--interp",
            interp,
        ]);
        assert_eq!(code, 0, "{err}");
        let (names, cols) = parse_csv(&out);
        assert_eq!(names, ["time", "pos"]);
        let mode = if interp == "zoh" { Interpolation::Zoh } else { Interpolation::Foh };
        let r = lsim(&f.to_state_space().unwrap(), &u, &time, Some(&[0.5, -1.0]), mode).unwrap();
        assert_eq!(cols[1], r.output_column(0));
    }
    // a discrete model file is stepped directly
    let dpath = write_model(dir.path(), "d.json", &out_json(&d));
    let (code, out, err) = turb(&["lsim", "--model", &dpath, "--input", input.to_str().unwrap()]);
    assert_eq!(code, 0, "{err}");
    let (_, cols) = parse_csv(&out);
    let r = lsim(&lib, &u, &time, None, Interpolation::Zoh).unwrap();
    assert_eq!(cols[1], r.output_column(0));
}

fn out_json(m: &ModelFile) -> String {
    serde_json::to_string(m).unwrap()
}

#[test]
fn bad_input_exits_2_with_one_line_and_no_output_file() {
    let dir = tempfile::tempdir().unwrap();
    let (path, _, _) = signal_csv(dir.path());
    let out = dir.path().join("never.csv");
    let o = out.to_str().unwrap();
    let out_json = dir.path().join("never.json");
    let oj = out_json.to_str().unwrap();
    let nan_csv = dir.path().join("nan.csv");
    std::fs::write(&nan_csv, "time,u\n0,1\n0.1,nan\n0.2,3\n").unwrap();
    let bad_model = write_model(
        dir.path(),
        "bad.json",
        r#"{"a": [[1]], "b": [[1]], "c": [[1]], "d": [[0]], "colour": 3}"#,
    );
    let wrong_shape = write_model(
        dir.path(),
        "shape.json",
        r#"{"a": [[1, 2]], "b": [[1]], "c": [[1]], "d": [[0]]}"#,
    );
    let txt = dir.path().join("x.txt");
    let good_model =
        write_model(dir.path(), "g.json", r#"{"a": [[-1]], "b": [[1]], "c": [[1]], "d": [[0]]}"#);
    let cases: Vec<(Vec<&str>, &str)> = vec![
        (vec!["psd", "--input", "/nonexistent.csv", "-o", o], "nonexistent"),
        (vec!["psd", "--input", nan_csv.to_str().unwrap(), "-o", o], "line 3"),
        (
            vec!["psd", "--input", &path, "--nperseg", "100", "--noverlap", "100", "-o", o],
            "noverlap",
        ),
        (vec!["psd", "--input", &path, "--fs", "-3", "-o", o], "fs"),
        (vec!["psd", "--input", &path, "--columns", "zz", "-o", o], "zz"),
        (vec!["psd", "--input", &path, "--bogus"], "--bogus"),
        (vec!["psd", "--input", &path, "-o", txt.to_str().unwrap()], "extension"),
        (vec!["coherence", "--input", &path, "--x", "u", "--y", "nope", "-o", o], "nope"),
        (vec!["c2d", "--model", &bad_model, "--dt", "0.1"], "colour"),
        (vec!["c2d", "--model", &wrong_shape, "--dt", "0.1"], "columns"),
        (vec!["c2d", "--model", &good_model, "--dt", "0", "-o", oj], "dt"),
        // the output is checked before any work: a table extension for a model is refused
        (vec!["c2d", "--model", &good_model, "--dt", "0", "-o", o], "extension must be .json"),
        (
            vec!["c2d", "--model", &good_model, "--dt", "0.1", "--method", "zoh", "--prewarp", "3"],
            "prewarp",
        ),
        (vec!["lsim", "--model", &good_model, "--input", &path, "-o", o], "inputs"),
        (
            vec!["lsim", "--model", &good_model, "--input", nan_csv.to_str().unwrap(), "-o", o],
            "not finite",
        ),
    ];
    for (args, needle) in cases {
        assert_fails(&args, needle);
        assert!(!out.exists() && !out_json.exists(), "{args:?} left an output file");
    }
    // no temporary files left behind either
    let leftovers: Vec<_> = std::fs::read_dir(dir.path())
        .unwrap()
        .filter_map(|e| e.ok())
        .filter(|e| e.file_name().to_string_lossy().ends_with(".tmp"))
        .collect();
    assert!(leftovers.is_empty());
}

/// The command line takes the library enums' own names and aliases (no mirror enums): an
/// alias gives the same bytes as the name, and a wrong name is refused with the names.
#[test]
fn options_take_the_library_names_and_aliases() {
    let dir = tempfile::tempdir().unwrap();
    let (path, _, _) = signal_csv(dir.path());
    let by_name = turb(&["psd", "--input", &path, "--fs", "100", "--window", "boxcar"]);
    let by_alias = turb(&["psd", "--input", &path, "--fs", "100", "--window", "rect"]);
    assert_eq!(by_name.0, 0, "{}", by_name.2);
    assert_eq!(by_name, by_alias);
    let hann = turb(&["psd", "--input", &path, "--fs", "100"]);
    assert_ne!(hann.1, by_name.1, "the window is applied");
    assert_fails(&["psd", "--input", &path, "--window", "kaiser"], "hamming");
    let gust = |model: &str| {
        turb(&[
            "gust",
            "--model",
            model,
            "--altitude",
            "1500",
            "--severity",
            "light",
            "--airspeed",
            "60",
            "--span",
            "26",
            "--dt",
            "0.05",
            "--duration",
            "5",
            "--method",
            "exact",
            // the stream of the scenario source `gust` below (by default turb gust draws its
            // own, `gust`, independent of every scenario source)
            "--common-noise",
            "sources.gust",
        ])
    };
    // the transition band (1000-2000 ft), as scenarios take it too
    let (code, vk, err) = gust("von-karman");
    assert_eq!(code, 0, "{err}");
    assert_eq!(gust("karman").1, vk);
    let scenario = "[scenario]\nname = \"s\"\ntitle = \"t\"\ndt_s = 0.05\nduration_s = 5.0\nseed = 0\n\n\
        [sources.gust]\nkind = \"theoretical\"\nmodel = \"von-karman\"\nmethod = \"exact\"\n\
        altitude_ft = 1500.0\nseverity = \"light\"\nairspeed_ft_s = 60.0\nspan_ft = 26.0\n\n\
        [analysis.welch]\nnperseg = 64\n";
    let s = turb::study::parse(scenario, "s.toml").unwrap();
    let r = turb::study::Plan::resolve(s, Path::new(".")).unwrap().execute(&mut |_| {}).unwrap();
    let series = turb::study::series::table(&r.series["gust"]).to_csv();
    assert_eq!(series, vk, "turb gust and a scenario: one description, the same record");
}
