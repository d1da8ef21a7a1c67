//! `turb ceti` and `turb ade`: the same seed gives the control history and exactly its map.

mod common;
use common::{assert_fails, parse_csv, turb};

#[test]
fn ade_maps_exactly_the_history_ceti_writes() {
    let dir = tempfile::tempdir().unwrap();
    let diag = dir.path().join("d.json");
    let base = ["--sigma", "3", "--u0", "15", "--dt", "0.01", "--duration", "5", "--seed", "9"];
    let mut c = vec!["ceti", "--model", "uh60"];
    c.extend(base);
    let (code, ceti_out, err) = turb(&c);
    assert_eq!(code, 0, "{err}");
    let (names, ceti) = parse_csv(&ceti_out);
    assert_eq!(names, ["time", "lat", "lon", "ped", "col"]);
    for bt in ["columns", "columns-no-kinematics", "physics"] {
        let mut a =
            vec!["ade", "--ceti", "uh60", "--bt", bt, "--diagnostics", diag.to_str().unwrap()];
        a.extend(base);
        let (code, ade_out, err) = turb(&a);
        assert_eq!(code, 0, "{err}");
        let (names, ade) = parse_csv(&ade_out);
        assert_eq!(names, ["time", "u", "v", "w", "p", "q", "r"]);
        let d: serde_json::Value =
            serde_json::from_str(&std::fs::read_to_string(&diag).unwrap()).unwrap();
        assert_eq!(d["rank"], 6);
        assert_eq!(d["singular_values"].as_array().unwrap().len(), 6);
        let m: Vec<Vec<f64>> = d["mapping"]
            .as_array()
            .unwrap()
            .iter()
            .map(|r| r.as_array().unwrap().iter().map(|v| v.as_f64().unwrap()).collect())
            .collect();
        for k in 0..ceti[0].len() {
            for i in 0..6 {
                let x: f64 = (0..4).map(|j| m[i][j] * ceti[j + 1][k]).sum();
                assert_eq!(ade[i + 1][k], x, "{bt} sample {k} component {i}");
            }
        }
        let residual = d["residual"].as_f64().unwrap();
        if bt == "columns" {
            assert!(residual > 1e-3, "variant a is a least-squares fit: {residual}");
        } else {
            // exact in exact arithmetic; the least-squares residual of a rank-6 solve is
            // round-off of relative size eps cond(Bt) (cond 1.8e8 for the exact-terms UH-60)
            let sv: Vec<f64> = d["singular_values"]
                .as_array()
                .unwrap()
                .iter()
                .map(|v| v.as_f64().unwrap())
                .collect();
            let cond = sv.iter().cloned().fold(0.0, f64::max)
                / sv.iter().cloned().fold(f64::INFINITY, f64::min);
            assert!(
                residual < 16.0 * f64::EPSILON * cond,
                "{bt}: B_CETI lies in the range of Bt for a 9-state model: {residual} (cond {cond:e})"
            );
        }
    }
}

#[test]
fn ceti_bad_input_exits_2() {
    let ok = ["--dt", "0.01", "--duration", "1"];
    for (extra, needle) in [
        (vec!["--sigma", "0", "--u0", "15"], "sigma"),
        (vec!["--sigma", "-3", "--u0", "15"], "sigma"),
        (vec!["--sigma", "3", "--u0", "0"], "u0"),
        (vec!["--sigma", "3", "--u0", "15", "--length", "-2"], "length"),
        (vec!["--sigma", "NaN", "--u0", "15"], "sigma"),
    ] {
        let mut args = vec!["ceti"];
        args.extend(extra.iter().copied());
        args.extend(ok);
        assert_fails(&args, needle);
    }
    assert_fails(
        &[
            "ade",
            "--vehicle",
            "nasa-quad",
            "--sigma",
            "3",
            "--u0",
            "15",
            "--dt",
            "0.01",
            "--duration",
            "1",
        ],
        "CETI channels",
    );
}

#[test]
fn iris_and_hybrid_sources() {
    let dir = tempfile::tempdir().unwrap();
    let diag = dir.path().join("h.json");
    let base = ["--sigma", "3", "--u0", "15", "--dt", "0.01", "--duration", "20", "--seed", "4"];
    let mut a = vec!["hybrid", "--diagnostics", diag.to_str().unwrap()];
    a.extend(base);
    let (code, out, err) = turb(&a);
    assert_eq!(code, 0, "{err}");
    let (names, cols) = parse_csv(&out);
    assert_eq!(names, ["time", "u", "v", "w", "p", "q", "r"]);
    assert!(
        cols[4..].iter().all(|c| c.iter().all(|v| *v == 0.0)),
        "p, q, r are zero in the Hybrid model"
    );
    assert!(cols[1..4].iter().all(|c| c.iter().any(|v| *v != 0.0)));
    let d: serde_json::Value =
        serde_json::from_str(&std::fs::read_to_string(&diag).unwrap()).unwrap();
    assert_eq!(d["lateral_scale"], 0.2);
    // same seed, same numbers
    let (_, again, _) = turb(&a);
    assert_eq!(again, out);
    // the Iris CETI input and the Iris ADE, whose diagnostics are the Iris mapping's
    let mut c = vec!["ceti", "--model", "iris-plus"];
    c.extend(base);
    let (code, out, err) = turb(&c);
    assert_eq!(code, 0, "{err}");
    assert!(out.starts_with("time,lon\n"));
    let mut i = vec!["ade", "--ceti", "iris-plus", "--diagnostics", diag.to_str().unwrap()];
    i.extend(base);
    let (code, out, err) = turb(&i);
    assert_eq!(code, 0, "{err}");
    let (_, cols) = parse_csv(&out);
    assert!(cols[2..].iter().all(|c| c.iter().all(|v| *v == 0.0)), "only u_t");
    let d: serde_json::Value =
        serde_json::from_str(&std::fs::read_to_string(&diag).unwrap()).unwrap();
    assert_eq!(d["rank"], 1, "Mq = 0: rank-1 Iris gust matrix");
    assert_eq!(d["q_per_delta"], 0.0, "q_t = 0");
    // the CETI models are the two the help lists: hybrid is its own command
    let mut h = vec!["ceti", "--model", "hybrid"];
    h.extend(base);
    assert_fails(&h, "possible values: uh60, iris-plus");
}

/// `turb ceti` streams its rows: CSV, NPY and JSON all equal `turb::ceti::generate` exactly,
/// over more samples than any buffer.
#[test]
fn streamed_ceti_equals_the_library_in_every_format() {
    use turb::ceti::{NoiseConvention, Uh60Ceti, Uh60Coefficients, generate};
    let dir = tempfile::tempdir().unwrap();
    let tfs = Uh60Ceti::new(Uh60Coefficients::default(), 3.0, 15.0, 26.83)
        .unwrap()
        .transfer_functions()
        .unwrap()
        .to_vec();
    let n = 100_001;
    let noise = (turb::ceti::NoiseSource::new(9, turb::ceti::CETI_STREAM), 0);
    let lib = generate(&tfs, 0.01, n, noise, NoiseConvention::UnitIntensity).unwrap();
    let base = ["ceti", "--sigma", "3", "--u0", "15", "--dt", "0.01", "--duration", "1000"];
    for ext in ["csv", "npy", "json"] {
        let out = dir.path().join(format!("c.{ext}"));
        let mut args = base.to_vec();
        args.extend(["--seed", "9", "-o", out.to_str().unwrap()]);
        let (code, _, err) = turb(&args);
        assert_eq!(code, 0, "{err}");
        let cols: Vec<Vec<f64>> = match ext {
            "csv" => parse_csv(&std::fs::read_to_string(&out).unwrap()).1,
            "npy" => {
                let bytes = std::fs::read(&out).unwrap();
                let flat: Vec<f64> = npyz::NpyFile::new(&bytes[..]).unwrap().into_vec().unwrap();
                (0..5).map(|c| flat.iter().skip(c).step_by(5).copied().collect()).collect()
            }
            _ => {
                let v: serde_json::Value =
                    serde_json::from_str(&std::fs::read_to_string(&out).unwrap()).unwrap();
                ["time", "lat", "lon", "ped", "col"]
                    .iter()
                    .map(|k| v[k].as_array().unwrap().iter().map(|x| x.as_f64().unwrap()).collect())
                    .collect()
            }
        };
        assert_eq!(cols[0].len(), n, "{ext}");
        for k in 0..n {
            assert_eq!(cols[0][k], k as f64 * 0.01, "{ext} time {k}");
            for c in 0..4 {
                assert_eq!(cols[c + 1][k], lib[k][c], "{ext} sample {k} channel {c}");
            }
        }
    }
}

#[test]
fn ade_row_norm_weighting_is_the_library_mapping() {
    // `--weighting row-norm`: the diagnostics carry the weighting, the row weights and the
    // library's weighted mapping (bit for bit through JSON's shortest round trip)
    let dir = tempfile::tempdir().unwrap();
    let diag = dir.path().join("d.json");
    let base = ["--sigma", "3", "--u0", "15", "--dt", "0.01", "--duration", "1", "--seed", "9"];
    let mut a = vec!["ade", "--ceti", "uh60", "--bt", "columns", "--weighting", "row-norm"];
    a.extend(["--diagnostics", diag.to_str().unwrap()]);
    a.extend(base);
    let (code, _, err) = turb(&a);
    assert_eq!(code, 0, "{err}");
    let d: serde_json::Value =
        serde_json::from_str(&std::fs::read_to_string(&diag).unwrap()).unwrap();
    assert_eq!(d["weighting"], "row-norm");
    let v = turb::vehicles::presets::uh60().unwrap();
    let lib = turb::ade::vehicle_mapping_weighted(
        &v,
        turb::ade::BtVariant::Columns,
        turb::ade::Weighting::RowNorm,
        None,
    )
    .unwrap();
    for i in 0..6 {
        for j in 0..4 {
            assert_eq!(d["mapping"][i][j].as_f64().unwrap(), lib.mapping[(i, j)]);
        }
    }
    assert_eq!(d["row_weights"].as_array().unwrap().len(), 9);
    assert_fails(&["ade", "--weighting", "heavy", "--sigma", "3", "--u0", "15"], "heavy");
}
