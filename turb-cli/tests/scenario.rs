//! Scenario files: the thesis set parses and runs; every PSD file is the Welch estimate of its
//! series file under the options recorded beside it; exact identities of the study hold in the
//! written files; malformed files fail with one line naming the file, the key and the problem.

mod common;

use common::{assert_fails, parse_csv, write_file as write};
use std::collections::BTreeMap;
use std::path::{Path, PathBuf};
use turb::analysis::{Average, Detrend, Scaling, WelchParams, Window};

fn thesis_dir() -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR")).join("../scenarios/thesis")
}

fn thesis_files() -> Vec<PathBuf> {
    let mut v: Vec<PathBuf> = std::fs::read_dir(thesis_dir())
        .unwrap()
        .map(|e| e.unwrap().path())
        .filter(|p| p.extension().is_some_and(|x| x == "toml"))
        .collect();
    v.sort();
    v
}

/// Resolves, executes and writes `s` into `dir`; its summary as JSON.
fn run(s: &turb::study::Scenario, dir: &Path) -> turb::study::Result<serde_json::Value> {
    let results = turb::study::Plan::resolve(s.clone(), &thesis_dir())?.execute(&mut |_| {})?;
    results.write(&turb::output::Destination::plain(dir))?;
    Ok(serde_json::to_value(&results.summary).unwrap())
}

/// Runs every thesis scenario, shortened to 60 s, into one temporary folder per scenario.
fn run_all(root: &Path) -> BTreeMap<String, (PathBuf, serde_json::Value)> {
    let mut out = BTreeMap::new();
    for f in thesis_files() {
        let s = turb::study::load(&f.to_string_lossy()).unwrap().quick(60.0);
        let name = s.scenario.name.clone();
        let dir = root.join(&name);
        let summary = run(&s, &dir).unwrap();
        out.insert(name, (dir, summary));
    }
    out
}

fn csv(path: &Path) -> BTreeMap<String, Vec<f64>> {
    let (names, cols) = parse_csv(&std::fs::read_to_string(path).unwrap());
    names.into_iter().zip(cols).collect()
}

fn max_rel_diff(a: &[f64], b: &[f64]) -> f64 {
    assert_eq!(a.len(), b.len());
    let scale = a.iter().map(|x| x.abs()).fold(0.0, f64::max).max(f64::MIN_POSITIVE);
    a.iter().zip(b).map(|(x, y)| (x - y).abs()).fold(0.0, f64::max) / scale
}

/// Welch parameters read from a `*_psd.json` record, independently of the runner.
fn params_from_record(r: &serde_json::Value) -> WelchParams {
    let mut p = WelchParams::new(r["fs_hz"].as_f64().unwrap())
        .nperseg(r["nperseg"].as_u64().unwrap() as usize)
        .window(match r["window"].as_str().unwrap() {
            "hann" => Window::Hann,
            "hamming" => Window::Hamming,
            "blackman" => Window::Blackman,
            "boxcar" => Window::Boxcar,
            w => panic!("window {w}"),
        })
        .detrend(match r["detrend"].as_str().unwrap() {
            "constant" => Detrend::Constant,
            "linear" => Detrend::Linear,
            "none" => Detrend::None,
            d => panic!("detrend {d}"),
        });
    if let Some(o) = r["noverlap"].as_u64() {
        p = p.noverlap(o as usize);
    }
    if let Some(n) = r["nfft"].as_u64() {
        p = p.nfft(n as usize);
    }
    assert_eq!(r["scaling"], "density");
    assert_eq!(r["average"], "mean");
    assert_eq!(r["onesided"], true);
    p.scaling(Scaling::Density).average(Average::Mean)
}

#[test]
fn thesis_scenarios_run_and_their_files_are_consistent() {
    let tmp = tempfile::tempdir().unwrap();
    let runs = run_all(tmp.path());
    assert_eq!(
        runs.keys().cloned().collect::<Vec<_>>(),
        [
            "blade_element",
            "iris",
            "nasa_quad",
            "rotor_field",
            "turbulence_components",
            "uam_climb",
            "uh60_ceti_ade"
        ]
    );
    // The UAM climb's conditions: the trajectory's waypoints interpolated by hand (t = 15 s
    // is half way from (10 s, 10 ft) to (20 s, 100 ft); t = 58 s half way from (56 s,
    // 560 ft) to (60 s, 600 ft)), and below 1000 ft L_w = h, sigma_w = 0.1 W20 (15 kt).
    let cond = csv(&runs["uam_climb"].0.join("uam_wind_conditions.csv"));
    let w20 = 15.0 * 1852.0 / 3600.0 / 0.3048;
    for (k, h) in [(1500, 55.0), (5800, 580.0)] {
        assert!((cond["height"][k] - h).abs() < 1e-9, "{k}: {}", cond["height"][k]);
        assert!((cond["length_w"][k] - h).abs() < 1e-9);
        assert!((cond["sigma_w"][k] - 0.1 * w20).abs() < 1e-9);
    }

    // Every PSD file is the Welch PSD of its series file, computed here from the CSV text
    // with the options of the record beside it (the CSV numbers round-trip exactly).
    let mut checked = 0;
    for (dir, _) in runs.values() {
        for e in std::fs::read_dir(dir).unwrap() {
            let p = e.unwrap().path();
            let name = p.file_name().unwrap().to_string_lossy().to_string();
            let Some(stem) = name.strip_suffix("_psd.json") else { continue };
            let rec: serde_json::Value =
                serde_json::from_str(&std::fs::read_to_string(&p).unwrap()).unwrap();
            assert_eq!(rec["series_file"], format!("{stem}.csv"));
            let series = csv(&dir.join(format!("{stem}.csv")));
            let psd = csv(&dir.join(format!("{stem}_psd.csv")));
            let t = &series["time"];
            assert!((rec["fs_hz"].as_f64().unwrap() * (t[1] - t[0]) - 1.0).abs() < 1e-12);
            let valid = params_from_record(&rec).check(t.len()).unwrap();
            for (ch, x) in series.iter().filter(|(k, _)| *k != "time") {
                let w = valid.psd(x).unwrap();
                assert_eq!(w.frequency_hz, psd["frequency_hz"], "{stem}.{ch}");
                assert!(max_rel_diff(&psd[ch], &w.values) <= 1e-14, "{stem}.{ch}");
                checked += 1;
            }
        }
    }
    assert!(checked >= 100, "only {checked} PSD channels checked");

    // Exact identities of the study, read from the written files.
    let (uh, s) = &runs["uh60_ceti_ade"];
    let ceti = csv(&uh.join("sim_ceti.csv"));
    for other in ["sim_ade_physics", "sim_ade_no_kinematics"] {
        // B_CETI is in the range of these gust matrices: the ADE drives the vehicle exactly as
        // the CETI does (both FOH-interpolated; a linear map of the same samples).
        let o = csv(&uh.join(format!("{other}.csv")));
        for ch in ["u", "v", "w", "p", "q", "r"] {
            assert!(max_rel_diff(&ceti[ch], &o[ch]) < 1e-7, "{other}.{ch}");
        }
    }
    let residual = s["sources"]["ade_columns"]["residual"].as_f64().unwrap();
    assert!(residual > 1e-3, "variant a leaves a residual: {residual}");
    // The ADE series is the mapping times the CETI series, sample by sample.
    let diag: serde_json::Value = serde_json::from_str(
        &std::fs::read_to_string(uh.join("ade_columns_diagnostics.json")).unwrap(),
    )
    .unwrap();
    let (c, g) = (csv(&uh.join("ceti.csv")), csv(&uh.join("ade_columns.csv")));
    for (i, gname) in ["u", "v", "w", "p", "q", "r"].iter().enumerate() {
        let row: Vec<f64> =
            diag["mapping"][i].as_array().unwrap().iter().map(|x| x.as_f64().unwrap()).collect();
        let naive: Vec<f64> = (0..c["time"].len())
            .map(|k| ["lat", "lon", "ped", "col"].iter().zip(&row).map(|(n, m)| m * c[*n][k]).sum())
            .collect();
        assert!(max_rel_diff(&g[*gname], &naive) < 1e-13, "{gname}");
    }

    // NASA quadrotor: the u v w columns of A are purely aerodynamic, so the physics Bt is
    // their negative there and the Hybrid (u v w only) response flips sign exactly.
    let (nq, _) = &runs["nasa_quad"];
    let (a, b) = (csv(&nq.join("quad_hybrid.csv")), csv(&nq.join("quad_hybrid_physics.csv")));
    for ch in ["u", "v", "w", "p", "q", "r"] {
        let neg: Vec<f64> = b[ch].iter().map(|x| -x).collect();
        assert!(max_rel_diff(&a[ch], &neg) < 1e-9, "{ch}");
    }

    // Iris (thesis fig. 12): with M_q != 0 the CETI and ADE paths W -> q are identical; with
    // M_q = 0 they are not.
    let fr = &runs["iris"].1["studies"]["fig12_iris_frequency_response"];
    assert!(fr["mq_hover"]["max_rel_diff"].as_f64().unwrap() < 1e-10);
    assert!(fr["mq_zero"]["max_rel_diff"].as_f64().unwrap() > 0.1);
    // UH-60 CETI: the realized cyclic RMS of this 60 s sample is within a loose band around
    // the closed form (first-order process with a = 2 U0 / L = 1.12 1/s: ~67 correlation
    // times, relative standard error of the RMS ~ sqrt(1 / (a T)) ~ 12 %; band 4 sigma).
    let tc = &runs["turbulence_components"].1;
    let cf = tc["sources"]["uh60_ceti"]["cyclic_rms_closed_form_in"].as_f64().unwrap();
    for ch in ["lat", "lon"] {
        let r = tc["rms"]["uh60_ceti"][ch].as_f64().unwrap();
        assert!((r / cf - 1.0).abs() < 0.5, "{ch}: {r} vs {cf}");
    }
    // Bar figures carry their values: the RMS bars are the summary's RMS.
    let (uh, s) = &runs["uh60_ceti_ade"];
    let text = std::fs::read_to_string(uh.join("fig05_uh60_rms_velocities.csv")).unwrap();
    let mut lines = text.lines();
    assert_eq!(lines.next(), Some("category,CETI,CETI-ADE"));
    for (line, ch) in lines.zip(["u", "v", "w"]) {
        let cells: Vec<&str> = line.split(',').collect();
        assert_eq!(cells[0], ch);
        for (cell, series) in cells[1..].iter().zip(["sim_ceti", "sim_ade_columns"]) {
            assert_eq!(cell.parse::<f64>().unwrap(), s["rms"][series][ch].as_f64().unwrap());
        }
    }
    // Figures exist as PNG (signature) and SVG (with the title text).
    for (dir, summary) in runs.values() {
        for (k, f) in summary["figures"].as_object().unwrap() {
            let png = std::fs::read(dir.join(format!("{k}.png"))).unwrap();
            assert_eq!(&png[..8], b"\x89PNG\r\n\x1a\n", "{k}");
            let svg = std::fs::read_to_string(dir.join(format!("{k}.svg"))).unwrap();
            let title = f["title"].as_str().unwrap();
            let first_word = title.split_whitespace().next().unwrap();
            assert!(svg.contains(first_word), "{k}: title not in the SVG");
        }
    }
}

#[test]
fn malformed_scenarios_fail_with_one_line_naming_file_and_key() {
    let tmp = tempfile::tempdir().unwrap();
    let good = std::fs::read_to_string(thesis_dir().join("uh60_ceti_ade.toml")).unwrap();
    let cases = [
        (
            "unknown_key.toml",
            good.replace("sigma_ft_s = 3.0", "sigma_ftt = 3.0"),
            "unknown field `sigma_ftt`",
        ),
        (
            "bad_type.toml",
            good.replace("nperseg = 4096", "nperseg = \"many\""),
            "analysis.welch.nperseg",
        ),
        (
            "bad_ref.toml",
            good.replace(
                "vehicle = \"uh60\"\nbt = \"columns\"",
                "vehicle = \"uh61\"\nbt = \"columns\"",
            ),
            "no vehicle named 'uh61'",
        ),
        ("bad_dt.toml", good.replace("dt_s = 0.01", "dt_s = -0.01"), "scenario.dt_s"),
        (
            "bad_kind.toml",
            good.replace("kind = \"ade\"", "kind = \"adx\""),
            "key 'sources.ade_columns.kind': 'adx' is not one of",
        ),
        ("bad_syntax.toml", good.replace("[scenario]", "[scenario"), "line 3"),
        ("bad_sigma.toml", good.replace("sigma_ft_s = 3.0", "sigma_ft_s = -3.0"), "sources.ceti"),
        (
            "name_clash.toml",
            good.replace("[figures.fig02_uh60_u]", "[figures.sim_ceti]"),
            "files would collide",
        ),
        (
            "bad_series.toml",
            good.replace("series = [\"sim_ceti\", \"sim_ade_columns\"]", "series = [\"sim_nope\"]"),
            "no series named 'sim_nope'",
        ),
        (
            "bad_fidelity.toml",
            good.replace(
                "preset = \"uh60\"\nstabilize",
                "preset = \"uh60\"\nfidelity = \"extreme\"\nstabilize",
            ),
            "unknown variant `extreme`",
        ),
        (
            "fidelity_with_file.toml",
            good.replace(
                "preset = \"uh60\"\nstabilize",
                "file = \"uh60.json\"\nfidelity = \"full\"\nstabilize",
            ),
            "vehicles.uh60.fidelity",
        ),
        (
            "bad_weighting.toml",
            good.replacen(
                "vehicle = \"uh60\"\nbt = \"columns\"",
                "vehicle = \"uh60\"\nbt = \"columns\"\nweighting = \"heavy\"",
                1,
            ),
            "unknown variant `heavy`",
        ),
    ];
    for (name, text, needle) in cases {
        assert_ne!(text, good, "{name}: the replacement did not apply");
        let path = write(tmp.path(), name, &text);
        let out = tmp.path().join("out").to_string_lossy().to_string();
        assert_fails(&["run", &path, "-o", &out], needle);
        assert_fails(&["run", &path, "-o", &out], name);
        assert!(!tmp.path().join("out").exists(), "{name}: nothing is written");
    }
    assert_fails(&["run", "/nonexistent/s.toml"], "/nonexistent/s.toml");
}

/// A scenario changed in code is validated by `run` itself: an error, not a panic.
#[test]
fn run_validates_a_scenario_built_in_code() {
    let mut s = turb::study::load(&thesis_dir().join("iris.toml").to_string_lossy()).unwrap();
    s.vehicles.get_mut("iris_long").unwrap().preset = None;
    let tmp = tempfile::tempdir().unwrap();
    let e = run(&s, tmp.path()).unwrap_err();
    assert!(e.to_string().contains("vehicles.iris_long"), "{e}");
    let mut s = turb::study::load(&thesis_dir().join("iris.toml").to_string_lossy()).unwrap();
    s.scenario.dt_s = f64::NAN;
    let e = run(&s, tmp.path()).unwrap_err();
    assert!(e.to_string().contains("scenario.dt_s"), "{e}");
}

#[test]
fn turb_run_writes_the_study_and_quick_caps_durations() {
    let tmp = tempfile::tempdir().unwrap();
    let out = tmp.path().join("iris").to_string_lossy().to_string();
    let path = thesis_dir().join("iris.toml").to_string_lossy().to_string();
    let (code, stdout, err) = common::turb(&["run", &path, "-o", &out, "--quick", "20"]);
    assert_eq!(code, 0, "{err}");
    assert!(stdout.is_empty() && err.is_empty(), "quiet when stderr is not a terminal: {err}");
    let s: serde_json::Value = serde_json::from_str(
        &std::fs::read_to_string(tmp.path().join("iris/summary.json")).unwrap(),
    )
    .unwrap();
    assert_eq!(s["duration_s"], 20.0);
    assert_eq!(s["samples"], 2001);
    assert_eq!(csv(&tmp.path().join("iris/sim_ceti.csv"))["time"].len(), 2001);
    assert_fails(&["run", &path, "--quick", "0"], "--quick");
}

/// A vehicle from a model file (relative to the scenario) gives the same study as the preset
/// it was written from, and non-default Welch options reach the PSD files and their records.
#[test]
fn vehicle_files_and_welch_options_flow_through() {
    let tmp = tempfile::tempdir().unwrap();
    let (code, _, err) = common::turb(&[
        "vehicle",
        "--preset",
        "nasa-quad",
        "-o",
        &tmp.path().join("quad.json").to_string_lossy(),
    ]);
    assert_eq!(code, 0, "{err}");
    let scenario = |vehicle: &str| {
        format!(
            r#"
[scenario]
name = "file_vehicle"
title = "file vehicle"
dt_s = 0.02
duration_s = 120.0
seed = 7

[sources.dryden]
kind = "theoretical"
model = "dryden"
method = "exact"
sigma_ft_s = 3.0
length_ft = 500.0
airspeed_ft_s = 30.0
span_ft = 26.0

[vehicles.quad]
{vehicle}

[simulations.sim]
vehicle = "quad"
source = "dryden"

[analysis.welch]
nperseg = 1024
noverlap = 700
nfft = 2048
window = "hamming"
detrend = "linear"

[figures.f]
kind = "psd"
title = "PSD"
series = ["sim"]
channels = ["u", "w"]
"#
        )
    };
    let mut dirs = Vec::new();
    for (name, v) in [("file", "file = \"quad.json\""), ("preset", "preset = \"nasa-quad\"")] {
        let path = write(tmp.path(), &format!("{name}.toml"), &scenario(v));
        let out = tmp.path().join(format!("out_{name}"));
        let (code, _, err) = common::turb(&["run", &path, "-o", &out.to_string_lossy()]);
        assert_eq!(code, 0, "{name}: {err}");
        dirs.push(out);
    }
    for f in ["sim.csv", "sim_psd.csv", "dryden.csv", "summary.json"] {
        assert!(
            std::fs::read(dirs[0].join(f)).unwrap() == std::fs::read(dirs[1].join(f)).unwrap(),
            "{f}: file vehicle and preset differ"
        );
    }
    let rec: serde_json::Value =
        serde_json::from_str(&std::fs::read_to_string(dirs[0].join("sim_psd.json")).unwrap())
            .unwrap();
    assert_eq!(
        (rec["nperseg"].as_u64(), rec["noverlap"].as_u64(), rec["nfft"].as_u64()),
        (Some(1024), Some(700), Some(2048))
    );
    assert_eq!(
        (rec["window"].as_str(), rec["detrend"].as_str()),
        (Some("hamming"), Some("linear"))
    );
    let series = csv(&dirs[0].join("sim.csv"));
    let psd = csv(&dirs[0].join("sim_psd.csv"));
    let w =
        params_from_record(&rec).check(series["time"].len()).unwrap().psd(&series["w"]).unwrap();
    assert_eq!(w.frequency_hz.len(), 1025, "nfft 2048 gives 1025 one-sided bins");
    assert!(max_rel_diff(&psd["w"], &w.values) <= 1e-14);
    // a missing model file names itself
    let bad = write(tmp.path(), "bad.toml", &scenario("file = \"nope.json\""));
    assert_fails(&["run", &bad, "-o", &tmp.path().join("x").to_string_lossy()], "nope.json");
    // a failed run leaves no output folder behind, nor a staging folder or lock beside it
    let names: Vec<String> = std::fs::read_dir(tmp.path())
        .unwrap()
        .map(|e| e.unwrap().file_name().to_string_lossy().into_owned())
        .collect();
    assert!(!names.iter().any(|n| n.starts_with("x")), "{names:?}");
    // a file of the user's in an earlier output: refused, nothing changed
    let mine = dirs[0].join("mine.csv");
    std::fs::write(&mine, "mine").unwrap();
    let path = tmp.path().join("file.toml").to_string_lossy().to_string();
    let before = std::fs::read(dirs[0].join("sim.csv")).unwrap();
    assert_fails(&["run", &path, "-o", &dirs[0].to_string_lossy()], "mine.csv");
    assert!(mine.is_file() && std::fs::read(dirs[0].join("sim.csv")).unwrap() == before);
    // without it, a run replaces the earlier output whole: the figure it no longer makes goes
    std::fs::remove_file(&mine).unwrap();
    let no_figure = scenario("file = \"quad.json\"");
    let no_figure = &no_figure[..no_figure.find("[figures.f]").unwrap()];
    let path = write(tmp.path(), "file.toml", no_figure);
    let (code, _, err) = common::turb(&["run", &path, "-o", &format!("{}/", dirs[0].display())]);
    assert_eq!(code, 0, "{err}");
    assert!(!dirs[0].join("f.png").exists() && dirs[0].join("sim.csv").is_file());
}

/// Rate-gust signs: `+q+r` flips r against the default `+q-r` and leaves the rest, sample for
/// sample (the same noise, by `common_noise`); an unknown sign convention is a one-line error
/// naming the key.
#[test]
fn rate_sign_conventions() {
    let tmp = tempfile::tempdir().unwrap();
    let source = |name: &str, signs: &str| {
        format!(
            "[sources.{name}]\nkind = \"theoretical\"\nmodel = \"dryden\"\nmethod = \"exact\"\n\
             sigma_ft_s = 3.0\nlength_ft = 500.0\nairspeed_ft_s = 30.0\nspan_ft = 26.0\n{signs}\n"
        )
    };
    let text = format!(
        "[scenario]\nname = \"signs\"\ntitle = \"signs\"\ndt_s = 0.05\nduration_s = 100.0\nseed = 3\n\n{}\n{}",
        source("mil", ""),
        // drawing the noise of `mil` (common_noise): the same record but for the sign of r
        source("jsbsim", "signs = \"+q+r\"\ncommon_noise = \"mil\"")
    );
    let path = write(tmp.path(), "signs.toml", &text);
    let out = tmp.path().join("out");
    let (code, _, err) = common::turb(&["run", &path, "-o", &out.to_string_lossy()]);
    assert_eq!(code, 0, "{err}");
    let (a, b) = (csv(&out.join("mil.csv")), csv(&out.join("jsbsim.csv")));
    for ch in ["u", "v", "w", "p", "q"] {
        assert_eq!(a[ch], b[ch], "{ch}");
    }
    assert!(a["r"].iter().zip(&b["r"]).all(|(x, y)| *x == -*y));
    assert!(a["r"].iter().any(|x| *x != 0.0));
    let bad = write(tmp.path(), "bad.toml", &text.replace("\"+q+r\"", "\"+r+q\""));
    assert_fails(
        &["run", &bad, "-o", &tmp.path().join("x").to_string_lossy()],
        "sources.jsbsim.signs",
    );
}
