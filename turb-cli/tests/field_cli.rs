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
