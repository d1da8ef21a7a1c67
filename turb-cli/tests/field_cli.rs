//! `turb field`: refused inputs exit 2 with one line and write nothing; one point draws
//! noise independent of `turb gust`'s for the same seed; the columns and the streamed
//! record are those of the library.

mod common;

use common::{assert_fails, band_coherence, parse_csv, turb, write_file};

const TURB: [&str; 12] = [
    "--model",
    "von-karman",
    "--altitude",
    "100",
    "--w20",
    "25",
    "--airspeed",
    "40",
    "--span",
    "10",
    "--dt",
    "0.01",
];

fn args<'a>(points: &'a str, extra: &[&'a str]) -> Vec<&'a str> {
    let mut a = vec!["field", "--points", points];
    a.extend(TURB);
    a.extend(extra);
    a
}

#[test]
fn bad_points_exit_2_with_one_line_and_write_nothing() {
    let dir = tempfile::tempdir().unwrap();
    let out = dir.path().join("f.csv");
    let o = out.to_str().unwrap();
    let cases = [
        ("dup.csv", "name,x,y,z\na,0,0,0\na,1,0,0\n", "points[1].name 'a' appears twice"),
        ("nan.csv", "name,x,y,z\na,0,NaN,0\n", "points[0].y must be finite, got NaN"),
        ("empty.csv", "name,x,y,z\n", "points must be at least one point, got none"),
        ("text.csv", "name,x,y,z\na,0,one,0\n", "line 2, column 'y': 'one' is not a number"),
        ("nocol.csv", "name,x,y\na,0,0\n", "no 'z' column (need name,x,y,z)"),
        ("ragged.csv", "name,x,y,z\na,0,0\n", "ragged.csv"),
        (
            "far.csv",
            "name,x,y,z\na,0,0,0\nb,0,1e200,0\n",
            "points[1].y must be at most 1e9 in magnitude, got 1e200",
        ),
    ];
    for (file, text, needle) in cases {
        let p = write_file(dir.path(), file, text);
        assert_fails(&args(&p, &["--duration", "10", "-o", o]), needle);
        assert!(!out.exists(), "{file}: a failed command wrote {o}");
    }
    let good = write_file(dir.path(), "ok.csv", "name,x,y,z\na,0,0,0\n");
    let mut hover = args(&good, &["--duration", "10", "-o", o]);
    hover[10] = "0"; // --airspeed 0
    assert_fails(&hover, "--airspeed must be finite and > 0, got 0");
    assert_fails(&args(&good, &["--duration", "10", "--coherence", "kaimal"]), "kaimal");
    assert_fails(
        &args(&good, &["--duration", "10", "--block", "0.02"]),
        "--block must be between 8 steps",
    );
    // a default block beyond 2^40 steps (a correlation time of 17 s at dt 1e-10 s)
    let mut tiny = args(&good, &["--duration", "1e-9"]);
    tiny[14] = "1e-10"; // --dt
    let need = "block (default: 32 correlation times (a_max + x extent) / V) must be at most 2^40 steps of dt 1e-10 s";
    assert_fails(&tiny, need);
    assert!(!out.exists());
    // an output that exists is left as it was by a failed run
    std::fs::write(&out, "precious\n").unwrap();
    let dup = write_file(dir.path(), "dup2.csv", "name,x,y,z\na,0,0,0\na,1,0,0\n");
    assert_fails(&args(&dup, &["--duration", "10", "-o", o]), "appears twice");
    assert_eq!(std::fs::read_to_string(&out).unwrap(), "precious\n");
}

#[test]
fn a_points_file_over_the_memory_cap_is_refused_before_the_work() {
    let dir = tempfile::tempdir().unwrap();
    let mut text = String::from("name,x,y,z\n");
    for k in 0..2000 {
        text.push_str(&format!("p{k},0,{k},0\n"));
    }
    let p = write_file(dir.path(), "many.csv", &text);
    let out = dir.path().join("f.csv");
    let mut a = args(&p, &["--duration", "10", "-o", out.to_str().unwrap()]);
    a.splice(0..0, ["--max-memory", "200MB"]);
    assert_fails(&a, "2000 points at block");
    assert!(!out.exists());
    // the file itself over the fifth of the cap the reader allows
    let mut b = args(&p, &["--duration", "10"]);
    b.splice(0..0, ["--max-memory", "100kB"]);
    assert_fails(&b, "a fifth of the memory cap");
}

#[test]
fn one_point_is_independent_of_turb_gust_for_one_seed_and_names_its_columns() {
    let dir = tempfile::tempdir().unwrap();
    let p = write_file(dir.path(), "hub.csv", "name,x,y,z\nhub,0,0,0\n");
    let (code, out, err) = turb(&args(&p, &["--duration", "300", "--seed", "7"]));
    assert_eq!(code, 0, "{err}");
    let field = parse_csv(&out);
    assert_eq!(field.0, ["time", "u_hub", "v_hub", "w_hub"]);
    let mut g = vec!["gust", "--method", "fft", "--seed", "7", "--duration", "300"];
    g.extend(TURB);
    let (code, out, err) = turb(&g);
    assert_eq!(code, 0, "{err}");
    let gust = parse_csv(&out);
    for (i, name) in ["u", "v", "w"].iter().enumerate() {
        let (coh, bound) = band_coherence(&field.1[1 + i], &gust.1[1 + i]);
        assert!(coh < bound, "{name}: field and gust coherent at {coh} (independent: < {bound})");
    }
}

/// The modal field's options as `turb field` parses them (clap), for the library side.
#[derive(clap::Parser)]
struct Parsed {
    #[command(flatten)]
    field: turb::field::FieldOptions,
}

#[test]
fn blade_stations_are_the_librarys_modal_field_with_their_columns() {
    use clap::Parser;
    use turb::field::{ModalSettings, Point, Rotor, Station};
    let dir = tempfile::tempdir().unwrap();
    let hubs = write_file(dir.path(), "hubs.csv", "name,x,y,z\nfr,8,8,0\nrl,-8,-8,-1\n");
    let turb_keys = [
        "--model",
        "von-karman",
        "--sigma",
        "1",
        "--length",
        "40",
        "--airspeed",
        "0",
        "--span",
        "10",
        "--dt",
        "0.005",
        "--duration",
        "1",
        "--seed",
        "4",
    ];
    let rotor_keys =
        ["--rotor-radius", "20", "--blades", "3", "--rpm", "-300", "--stations", "0.5,1"];
    let modal_keys = ["--sweep-velocity", "2", "--modes", "64"];
    let options = Parsed::parse_from([&["x"][..], &turb_keys].concat()).field;
    let settings = ModalSettings { modes: 64, sweep: 2.0 };
    let rotor = |name: Option<&str>, hub| Rotor {
        name: name.map(String::from),
        hub,
        normal: [0.0, 0.0, 1.0],
        radius: 20.0,
        blades: 3,
        rpm: -300.0,
        stations: vec![0.5, 1.0],
    };
    let alone = rotor(None, [0.0; 3]).blade_stations().unwrap();
    let mut at_hubs = rotor(Some("fr"), [8.0, 8.0, 0.0]).blade_stations().unwrap();
    at_hubs.extend(rotor(Some("rl"), [-8.0, -8.0, -1.0]).blade_stations().unwrap());
    let fixed = Station::fixed(vec![
        Point::new("fr", [8.0, 8.0, 0.0]),
        Point::new("rl", [-8.0, -8.0, -1.0]),
    ])
    .unwrap();
    let cases: [(Vec<&str>, Vec<Station>); 3] = [
        ([&rotor_keys[..], &modal_keys].concat(), alone),
        ([&["--points", hubs.as_str()][..], &rotor_keys, &modal_keys].concat(), at_hubs),
        ([&["--points", hubs.as_str()][..], &modal_keys].concat(), fixed),
    ];
    for (keys, stations) in cases {
        let (code, out, err) = turb(&[&["field"][..], &turb_keys, &keys].concat());
        assert_eq!(code, 0, "{err}");
        let (names, cols) = parse_csv(&out);
        let want: Vec<String> = std::iter::once("time".to_string())
            .chain(stations.iter().flat_map(|s| ["u", "v", "w"].map(|c| format!("{c}_{}", s.name))))
            .collect();
        assert_eq!(names, want);
        let field = options.check_modal(stations, settings).unwrap();
        let rec = field.record(0).unwrap();
        let c = field.channels();
        for (ch, col) in cols[1..].iter().enumerate() {
            let lib: Vec<f64> = rec.iter().skip(ch).step_by(c).copied().collect();
            assert_eq!(col, &lib, "{}", names[ch + 1]);
        }
    }
}

#[test]
fn bad_modal_options_exit_2_with_one_line_and_write_nothing() {
    let dir = tempfile::tempdir().unwrap();
    let out = dir.path().join("f.csv");
    let o = out.to_str().unwrap();
    let p = write_file(dir.path(), "p.csv", "name,x,y,z\na,0,0,0\n");
    let rotor = ["--rotor-radius", "20", "--blades", "2", "--rpm", "300", "--stations", "0.5,1"];
    let cases: [(&[&str], &str); 9] = [
        (&["--stations", "0.5,1.5"], "stations[1] must be a fraction r / R in (0, 1], got 1.5"),
        (&["--blades", "0"], "--blades must be between 1 and 64, got 0"),
        (&["--rpm", "inf"], "--rpm must be finite, got inf"),
        (&["--rotor-radius", "-1"], "--rotor-radius must be finite and > 0, got -1"),
        (&["--modes", "0"], "--modes must be between 1 and 1048576, got 0"),
        (&["--sweep-velocity", "-2"], "--sweep-velocity must be finite and >= 0, got -2"),
        (&["--coherence", "iec"], "--coherence must be isotropic with blade stations"),
        (&["--block", "10"], "--block must be absent with blade stations or sweeping"),
        (&["--airspeed", "-1"], "--airspeed must be finite and >= 0, got -1"),
    ];
    for (extra, needle) in cases {
        let mut a = args(&p, &["--duration", "1", "-o", o]);
        // the rotor's keys, each the case's value where it gives one
        for pair in rotor.chunks(2) {
            if !extra.contains(&pair[0]) {
                a.extend(pair);
            }
        }
        if let Some(i) = a.iter().position(|k| *k == extra[0]) {
            a[i + 1] = extra[1];
        } else {
            a.extend(extra);
        }
        assert_fails(&a, needle);
        assert!(!out.exists(), "{extra:?}: a failed command wrote {o}");
    }
    // fixed points in hover without sweeping: nothing moves through a frozen field
    let mut hover = args(&p, &["--duration", "1", "--modes", "16", "-o", o]);
    hover[10] = "0"; // --airspeed 0
    assert_fails(&hover, "--airspeed must be > 0, or a sweep_velocity > 0, or rotating blade");
    assert!(!out.exists());
}
