//! `turb vehicle` and `turb simulate` against the libraries.

mod common;
use common::{assert_fails, turb};
use turb::lti::{Interpolation, lsim};
use turb::vehicles::{LinearVehicle, presets, stabilize_mirror};

#[test]
fn vehicle_files_equal_the_presets() {
    let dir = tempfile::tempdir().unwrap();
    for name in ["uh60", "nasa-quad", "nasa-quad-rpm"] {
        let lib = presets::preset(name).unwrap().unwrap();
        let (code, out, err) = turb(&["vehicle", "--preset", name]);
        assert_eq!(code, 0, "{err}");
        assert_eq!(LinearVehicle::from_json(&out).unwrap(), lib);
        let t = dir.path().join(format!("{name}.toml"));
        let (code, _, err) = turb(&["vehicle", "--preset", name, "-o", t.to_str().unwrap()]);
        assert_eq!(code, 0, "{err}");
        let back = LinearVehicle::from_toml(&std::fs::read_to_string(&t).unwrap()).unwrap();
        assert_eq!(back, lib);
        // --from reads it back, --describe names the modes
        let (code, out, _) = turb(&["vehicle", "--from", t.to_str().unwrap(), "--describe"]);
        assert_eq!(code, 0);
        assert!(
            out.contains("heave subsidence") && out.contains("hover pitch oscillation"),
            "{out}"
        );
    }
}

#[test]
fn fidelity_levels_describe_and_reduce() {
    use turb::vehicles::Fidelity;
    let dir = tempfile::tempdir().unwrap();
    for &level in Fidelity::VARIANTS {
        let lib = presets::preset_at("uh60", level).unwrap().unwrap();
        let (code, out, err) = turb(&["vehicle", "--preset", "uh60", "--fidelity", level.name()]);
        assert_eq!(code, 0, "{err}");
        assert_eq!(LinearVehicle::from_json(&out).unwrap(), lib, "{level}");
    }
    // --describe: the level, the state count and the rotor modes by kind
    let (code, out, err) =
        turb(&["vehicle", "--preset", "uh60", "--fidelity", "full", "--describe"]);
    assert_eq!(code, 0, "{err}");
    // 9 body + 2 x 8 flap (4 blades each) + 2 uniform inflow + 4 servos
    assert!(out.contains("fidelity: full (31 states)"), "{out}");
    for kind in
        ["regressing flap:", "advancing flap:", "coning:", "inflow:", "servo:", "closed loop"]
    {
        assert!(out.contains(kind), "{kind} missing:\n{out}");
    }
    // --reduce of a preset: the exact residualization equals the quasi-static preset
    let qs = presets::uh60().unwrap();
    let (code, out, err) = turb(&["vehicle", "--preset", "uh60", "--fidelity", "full", "--reduce"]);
    assert_eq!(code, 0, "{err}");
    let r = LinearVehicle::from_json(&out).unwrap();
    let close = |x: &turb::lti::Matrix, y: &turb::lti::Matrix| {
        let m = y.norm_max();
        x.nrows() == y.nrows() && x.ncols() == y.ncols() && (x - y).norm_max() <= 1e-9 * m
    };
    assert!(close(r.a(), qs.a()) && close(r.b(), qs.b()) && close(r.bt(), qs.bt()));
    // --reduce of a file: 9 body states, the same static response to the controls (the
    // acceleration coupling of the rotor equations stays in the explicit model)
    let f = dir.path().join("full.json");
    let (code, _, err) =
        turb(&["vehicle", "--preset", "uh60", "--fidelity", "full", "-o", f.to_str().unwrap()]);
    assert_eq!(code, 0, "{err}");
    let (code, out, err) = turb(&["vehicle", "--from", f.to_str().unwrap(), "--reduce"]);
    assert_eq!(code, 0, "{err}");
    let rf = LinearVehicle::from_json(&out).unwrap();
    assert_eq!(rf.state_names(), qs.state_names());
    // a model file does not take a level
    assert_fails(&["vehicle", "--from", f.to_str().unwrap(), "--fidelity", "full"], "fidelity");
}

#[test]
fn simulate_equals_an_independent_lsim_of_the_closed_loop() {
    let dir = tempfile::tempdir().unwrap();
    let gusts = dir.path().join("g.csv");
    let mut args = vec!["gust", "--dt", "0.01", "--duration", "20", "--seed", "3", "-o"];
    args.push(gusts.to_str().unwrap());
    args.extend(common::TABLE2);
    let (code, _, err) = turb(&args);
    assert_eq!(code, 0, "{err}");
    let (code, out, err) = turb(&[
        "simulate",
        "--vehicle",
        "nasa-quad",
        "--gusts",
        gusts.to_str().unwrap(),
        "--stabilize",
        "mirror",
    ]);
    assert_eq!(code, 0, "{err}");
    let mut lines = out.lines();
    assert_eq!(lines.next().unwrap(), "time,u,v,w,p,q,r");
    let rows: Vec<Vec<f64>> =
        lines.map(|l| l.split(',').map(|v| v.parse().unwrap()).collect()).collect();
    // independent path: read the gust file, close the loop, lsim (A_cl, Bt, C, 0)
    let text = std::fs::read_to_string(&gusts).unwrap();
    let g: Vec<Vec<f64>> =
        text.lines().skip(1).map(|l| l.split(',').map(|v| v.parse().unwrap()).collect()).collect();
    let time: Vec<f64> = g.iter().map(|r| r[0]).collect();
    let u: Vec<f64> = g.iter().flat_map(|r| r[1..7].to_vec()).collect();
    let (_, closed) = stabilize_mirror(&presets::nasa_quad().unwrap()).unwrap();
    let r = lsim(&closed.gust_system().unwrap(), &u, &time, None, Interpolation::Foh).unwrap();
    assert_eq!(rows.len(), time.len());
    for (k, row) in rows.iter().enumerate() {
        for j in 0..6 {
            assert_eq!(row[j + 1], r.output(k, j), "sample {k} output {j}");
        }
    }
}

#[test]
fn vehicle_bad_input_exits_2() {
    let dir = tempfile::tempdir().unwrap();
    let bad = dir.path().join("bad.json");
    let mut v: serde_json::Value =
        serde_json::from_str(&presets::uh60().unwrap().to_json()).unwrap();
    v["bt"][2] = serde_json::json!([1.0, 2.0]);
    std::fs::write(&bad, v.to_string()).unwrap();
    let unknown = dir.path().join("unknown.json");
    let mut w: serde_json::Value =
        serde_json::from_str(&presets::uh60().unwrap().to_json()).unwrap();
    w["mass"] = serde_json::json!(3);
    std::fs::write(&unknown, w.to_string()).unwrap();
    for (args, needle) in [
        (vec!["vehicle", "--preset", "blimp"], "blimp"),
        (vec!["vehicle", "--from", bad.to_str().unwrap()], "bt"),
        (vec!["vehicle", "--from", unknown.to_str().unwrap()], "mass"),
        (vec!["simulate", "--vehicle", "uh60", "--gusts", "/nonexistent.csv"], "nonexistent"),
        (vec!["vehicle", "--preset", "uh60", "--fidelity", "extreme"], "extreme"),
        (
            vec!["vehicle", "--preset", "iris-plus-longitudinal", "--fidelity", "full"],
            "quasi-static only",
        ),
        (vec!["vehicle", "--preset", "iris-plus-longitudinal", "--reduce"], "no rotor model"),
    ] {
        assert_fails(&args, needle);
    }
}

#[test]
fn stabilize_acah_writes_the_attitude_hold_loop_or_refuses_in_one_line() {
    // the command line's loop is the library's, gains in the provenance
    let (code, out, err) = turb(&["vehicle", "--preset", "uh60", "--stabilize", "acah"]);
    assert_eq!(code, 0, "{err}");
    let v = LinearVehicle::from_json(&out).unwrap();
    let (lib, _) =
        turb::vehicles::Stabilization::AttitudeHold.apply(&presets::uh60().unwrap()).unwrap();
    assert_eq!(v, lib);
    assert!(v.provenance().contains("attitude command / attitude hold"));
    // a model without the body states or the four controls: exit 2, nothing written
    let dir = tempfile::tempdir().unwrap();
    let target = dir.path().join("closed.json");
    let t = target.to_str().unwrap();
    assert_fails(
        &["vehicle", "--preset", "iris-plus-longitudinal", "--stabilize", "acah", "-o", t],
        "no state 'v'",
    );
    assert!(!target.exists());
}
