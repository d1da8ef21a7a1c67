//! Bad input for every subcommand: each case exits 2 with one stderr line that names the
//! option, key or file, never panics, and leaves the working folder exactly as it was (no
//! output, no temporary file, no lock or staging folder, nothing of the user's changed).

mod common;
use common::TABLE2;
use std::collections::BTreeMap;
use std::path::Path;
use std::process::Command;

/// Every entry below `dir` with its content (FIFOs and other special files by name only).
fn snapshot(dir: &Path) -> BTreeMap<String, Option<Vec<u8>>> {
    fn walk(d: &Path, prefix: &str, out: &mut BTreeMap<String, Option<Vec<u8>>>) {
        for e in std::fs::read_dir(d).unwrap() {
            let e = e.unwrap();
            let rel = format!("{prefix}{}", e.file_name().to_string_lossy());
            let t = e.file_type().unwrap();
            if t.is_dir() {
                out.insert(format!("{rel}/"), None);
                walk(&e.path(), &format!("{rel}/"), out);
            } else if t.is_file() {
                out.insert(rel, Some(std::fs::read(e.path()).unwrap()));
            } else {
                out.insert(rel, None);
            }
        }
    }
    let mut out = BTreeMap::new();
    walk(dir, "", &mut out);
    out
}

fn turb_in(dir: &Path, args: &[&str]) -> (i32, String, String) {
    let out =
        Command::new(env!("CARGO_BIN_EXE_turb")).args(args).current_dir(dir).output().unwrap();
    (
        out.status.code().unwrap_or(-1),
        String::from_utf8_lossy(&out.stdout).into_owned(),
        String::from_utf8_lossy(&out.stderr).into_owned(),
    )
}

/// Runs every case in `dir` and asserts the contract of a refused command.
fn assert_refused(dir: &Path, cases: &[(Vec<&str>, &str)]) {
    for (args, needle) in cases {
        let before = snapshot(dir);
        let (code, out, err) = turb_in(dir, args);
        assert!(!err.contains("panicked"), "{args:?} panicked: {err}");
        assert_eq!(code, 2, "{args:?}: exit {code}, stderr {err}");
        assert!(out.is_empty(), "{args:?} wrote to stdout: {}", &out[..out.len().min(200)]);
        assert_eq!(err.trim_end().lines().count(), 1, "{args:?}: {err}");
        assert!(err.starts_with("turb: "), "{args:?}: {err}");
        assert!(err.contains(needle), "{args:?}: '{}' lacks '{needle}'", err.trim_end());
        assert!(snapshot(dir) == before, "{args:?} changed the folder");
    }
}

const GOOD_MODEL: &str = r#"{"a": [[-1]], "b": [[1]], "c": [[1]], "d": [[0]]}"#;

/// A folder as a user has it: inputs of every kind, good and bad, a folder, a FIFO.
fn fixture() -> tempfile::TempDir {
    let dir = tempfile::tempdir().unwrap();
    let d = dir.path();
    let w = |name: &str, text: &[u8]| std::fs::write(d.join(name), text).unwrap();
    let mut sig = String::from("time,u,w\n");
    for k in 0..400 {
        sig.push_str(&format!("{},{},{}\n", k as f64 * 0.01, (k as f64 * 0.3).sin(), k % 7));
    }
    w("sig.csv", sig.as_bytes());
    let mut gusts = String::from("time,u,v,w,p,q,r\n");
    for k in 0..400 {
        gusts.push_str(&format!("{},1,0,0,0,0,0\n", k as f64 * 0.01));
    }
    w("gusts.csv", gusts.as_bytes());
    w("dup.csv", b"time,u,u\n0,1,1\n0.01,2,2\n");
    w("noname.csv", b"time,,u\n0,1,1\n0.01,2,2\n");
    w("empty.csv", b"");
    w("header.csv", b"time,u\n");
    w("garbage.csv", b"\x00\xff\xfe binary \x01\x02");
    w("ragged.csv", b"time,u\n0,1\n0.01\n");
    w("nan.csv", b"time,u\n0,1\n0.01,nan\n");
    w("words.csv", b"time,u\n0,one\n");
    w("uneven.csv", b"time,u\n0,1\n0.01,1\n0.05,1\n");
    w("backwards.csv", b"time,u\n0.02,1\n0.01,1\n0,1\n");
    w("model.json", GOOD_MODEL.as_bytes());
    w("unstable.json", br#"{"a": [[1]], "b": [[1]], "c": [[1]], "d": [[0]]}"#);
    w("nooutputs.json", br#"{"a": [[-1]], "b": [[1]], "c": [], "d": []}"#);
    w("nanmodel.json", br#"{"a": [[NaN]], "b": [[1]], "c": [[1]], "d": [[0]]}"#);
    w("shape.json", br#"{"a": [[1, 2]], "b": [[1]], "c": [[1]], "d": [[0]]}"#);
    w("extra.json", br#"{"a": [[1]], "b": [[1]], "c": [[1]], "d": [[0]], "colour": 3}"#);
    w("broken.json", b"{\"a\": [[1]");
    w("model.toml", b"a = [[-1.0]]\nb = [[1.0]]\nc = [[1.0]]\nd = [[0.0]]\n[oops\n");
    w("discrete.json", br#"{"a": [[0.5]], "b": [[1]], "c": [[1]], "d": [[0]], "dt": 0.1}"#);
    w("vehicle.json", b"{\"name\": 1}");
    w("notes.txt", b"the user's notes");
    std::fs::create_dir(d.join("afolder")).unwrap();
    std::fs::create_dir(d.join("data")).unwrap();
    w("data/keep.csv", b"1\n");
    w("big.csv", &b"0,1\n".repeat(750_000));
    w("big.json", &b" ".repeat(3_000_000));
    for fifo in ["fifo.csv", "fifo.toml", "fifo.json"] {
        assert!(Command::new("mkfifo").arg(d.join(fifo)).status().unwrap().success());
    }
    dir
}

fn with<'a>(base: &[&'a str], extra: &[&'a str]) -> Vec<&'a str> {
    base.iter().chain(extra).copied().collect()
}

#[test]
fn gust_and_spectrum_refuse_bad_numbers_sizes_and_targets() {
    let dir = fixture();
    let gust = |extra: &[&'static str]| {
        let mut v = vec!["gust"];
        v.extend(TABLE2);
        v.extend(extra);
        v
    };
    let ok = ["--dt", "0.01", "--duration", "1"];
    let cases: Vec<(Vec<&str>, &str)> = vec![
        (gust(&["--dt", "NaN", "--duration", "1"]), "--dt"),
        (gust(&["--dt", "0", "--duration", "1"]), "--dt"),
        (gust(&["--dt", "-0.01", "--duration", "1"]), "--dt"),
        (gust(&["--dt", "inf", "--duration", "1"]), "--dt"),
        (gust(&["--dt", "0.01", "--duration", "0"]), "--duration"),
        (gust(&["--dt", "0.01", "--duration", "NaN"]), "--duration"),
        (gust(&["--dt", "0.01", "--duration", "1e308"]), "--duration"),
        (gust(&["--dt", "1e-300", "--duration", "1"]), "2^53"),
        (gust(&["--dt", "0.01", "--duration", "1e9", "-o", "g.csv"]), "free"),
        (gust(&["--dt", "0.01", "--duration", "1e9", "--method", "fft"]), "--max-memory"),
        // JSON is built whole: the memory it would need is judged before the disk
        (gust(&["--dt", "0.01", "--duration", "1e9", "-o", "g.json"]), "needs about"),
        (
            with(&gust(&ok), &["--method", "sinusoids", "--terms", "18446744073709551615"]),
            "--terms",
        ),
        (with(&gust(&ok), &["--method", "sinusoids", "--terms", "0"]), "n_terms"),
        (with(&gust(&ok), &["--terms", "-1"]), "--terms"),
        (with(&gust(&ok), &["--terms", "99999999999999999999999"]), "--terms"),
        (with(&gust(&ok), &["--method", "recursive"]), "recursive"),
        (with(&gust(&ok), &["--airspeed", "NaN"]), "--airspeed"),
        (with(&gust(&ok), &["--seed", "-1"]), "--seed"),
        (vec!["gust", "--model", "dryden"], "--airspeed"),
        (with(&gust(&ok), &["-o", "g.txt"]), "extension"),
        (with(&gust(&ok), &["-o", "afolder"]), "afolder"),
        (with(&gust(&ok), &["-o", "afolder/"]), "afolder"),
        (with(&gust(&ok), &["-o", "missing/g.csv"]), "missing"),
        (with(&gust(&ok), &["-o", "fifo.csv"]), "fifo.csv"),
        (with(&gust(&ok), &["-o", "/dev/null"]), "/dev/null"),
        (with(&gust(&ok), &["--max-memory", "0"]), "--max-memory"),
        (with(&gust(&ok), &["--max-memory", "lots"]), "--max-memory"),
        (with(&gust(&ok), &["--max-memory", "1kB", "--method", "fft"]), "--max-memory"),
    ];
    assert_refused(dir.path(), &cases);
    let spectrum = |extra: &[&'static str]| {
        let mut v = vec!["spectrum", "--component", "u"];
        v.extend(TABLE2);
        v.extend(extra);
        v
    };
    let cases: Vec<(Vec<&str>, &str)> = vec![
        (spectrum(&["--points", "18446744073709551615"]), "--points"),
        (spectrum(&["--points", "1"]), "--points"),
        (spectrum(&["--omega-min", "0"]), "--omega-min"),
        (spectrum(&["--omega-max", "inf"]), "--omega-max"),
        (spectrum(&["--omega-min", "NaN"]), "--omega-min"),
        (spectrum(&["--omega-min", "10", "--omega-max", "1"]), "--omega-max"),
        (spectrum(&["--span", "0"]), "span"),
        (spectrum(&["--altitude", "-5"]), "altitude"),
        (spectrum(&["-o", "s.npz"]), "extension"),
    ];
    assert_refused(dir.path(), &cases);
}

#[test]
fn file_readers_refuse_malformed_and_mismatched_files() {
    let dir = fixture();
    let psd = |input: &'static str| vec!["psd", "--input", input, "-o", "p.csv"];
    let cases: Vec<(Vec<&str>, &str)> = vec![
        (psd("absent.csv"), "absent.csv"),
        (psd("dup.csv"), "dup.csv"),
        (psd("noname.csv"), "noname.csv"),
        (psd("empty.csv"), "empty.csv"),
        (psd("header.csv"), "header.csv"),
        (psd("garbage.csv"), "garbage.csv"),
        (psd("ragged.csv"), "ragged.csv"),
        (psd("nan.csv"), "nan.csv"),
        (psd("words.csv"), "words.csv"),
        (psd("uneven.csv"), "uneven.csv"),
        (psd("backwards.csv"), "backwards.csv"),
        (psd("afolder"), "afolder"),
        (vec!["psd", "--input", "/dev/zero"], "/dev/zero: is not a regular file"),
        (vec!["psd", "--input", "big.csv", "--max-memory", "10MB"], "big.csv: more than 2.00 MB"),
        (vec!["psd", "--input", "fifo.csv", "--max-memory", "10MB", "-o", "fifo.csv"], "fifo.csv"),
        (vec!["psd", "--input", "fifo.csv"], "fifo.csv: is not a regular file"),
        (
            vec!["lsim", "--model", "fifo.json", "--input", "sig.csv"],
            "fifo.json: is not a regular file",
        ),
        (
            vec!["simulate", "--vehicle", "fifo.json", "--gusts", "gusts.csv"],
            "fifo.json: is not a regular file",
        ),
        (vec!["run", "fifo.toml", "-o", "out"], "fifo.toml: is not a regular file"),
        (vec!["c2d", "--model", "/dev/zero", "--dt", "0.1"], "/dev/zero: is not a regular file"),
        (
            vec!["c2d", "--model", "big.json", "--dt", "0.1", "--max-memory", "10MB"],
            "big.json: more than 1.00 MB",
        ),
        (vec!["run", "/dev/zero", "-o", "out"], "/dev/zero"),
        (vec!["psd", "--input", "sig.csv", "--nperseg", "0"], "nperseg"),
        (vec!["psd", "--input", "sig.csv", "--nperseg", "-3"], "--nperseg"),
        (vec!["psd", "--input", "sig.csv", "--noverlap", "300"], "noverlap"),
        (vec!["psd", "--input", "sig.csv", "--nfft", "18446744073709551615"], "nfft"),
        (vec!["psd", "--input", "sig.csv", "--nfft", "10"], "nfft"),
        (vec!["psd", "--input", "sig.csv", "--fs", "NaN"], "fs"),
        (vec!["psd", "--input", "sig.csv", "--fs", "0"], "fs"),
        (vec!["psd", "--input", "sig.csv", "--columns", "zz"], "zz"),
        (vec!["psd", "--input", "sig.csv", "--max-memory", "100B"], "--max-memory"),
        (vec!["coherence", "--input", "sig.csv", "--x", "u", "--y", "q"], "'q'"),
        (vec!["coherence", "--input", "dup.csv", "--x", "u", "--y", "u"], "dup.csv"),
        (vec!["c2d", "--model", "absent.json", "--dt", "0.1"], "absent.json"),
        (vec!["c2d", "--model", "broken.json", "--dt", "0.1"], "broken.json"),
        (vec!["c2d", "--model", "model.toml", "--dt", "0.1"], "model.toml"),
        (vec!["c2d", "--model", "nanmodel.json", "--dt", "0.1"], "nanmodel.json"),
        (vec!["c2d", "--model", "shape.json", "--dt", "0.1"], "shape.json"),
        (vec!["c2d", "--model", "extra.json", "--dt", "0.1"], "colour"),
        (vec!["c2d", "--model", "garbage.csv", "--dt", "0.1"], "garbage.csv"),
        (vec!["c2d", "--model", "discrete.json", "--dt", "0.1"], "discrete"),
        (vec!["c2d", "--model", "model.json", "--dt", "NaN"], "dt"),
        (vec!["c2d", "--model", "model.json", "--dt", "1e308"], "dt"),
        (vec!["c2d", "--model", "model.json", "--dt", "0.1", "-o", "m.csv"], "extension"),
        (vec!["lsim", "--model", "model.json", "--input", "sig.csv"], "inputs"),
        (vec!["lsim", "--model", "nooutputs.json", "--input", "gusts.csv"], "no outputs"),
        (vec!["lsim", "--model", "model.json", "--input", "nan.csv"], "nan.csv"),
        (vec!["lsim", "--model", "model.json", "--input", "uneven.csv"], "uniformly"),
        (vec!["lsim", "--model", "model.json", "--input", "dup.csv"], "dup.csv"),
        (vec!["lsim", "--model", "model.json", "--input", "header.csv"], "header.csv"),
        (vec!["lsim", "--model", "model.json", "--input", "words.csv", "--x0", "NaN"], "words"),
        (vec!["lsim", "--model", "discrete.json", "--input", "uneven.csv"], "uniformly"),
        (vec!["simulate", "--vehicle", "nasa-quadd", "--gusts", "gusts.csv"], "nasa-quadd"),
        (vec!["simulate", "--vehicle", "vehicle.json", "--gusts", "gusts.csv"], "vehicle.json"),
        (vec!["simulate", "--vehicle", "uh60", "--gusts", "sig.csv"], "'v'"),
        (vec!["simulate", "--vehicle", "uh60", "--gusts", "absent.csv"], "absent.csv"),
        (vec!["vehicle", "--preset", "uh61"], "uh61"),
        (vec!["vehicle", "--from", "absent.json"], "absent.json"),
        (vec!["vehicle", "--from", "vehicle.json"], "vehicle.json"),
        (vec!["vehicle", "--preset", "uh60", "-o", "v.csv"], "extension"),
        (vec!["vehicle", "--preset", "uh60", "--describe", "-o", "v.json"], "--describe"),
    ];
    assert_refused(dir.path(), &cases);
}

#[test]
fn unstable_simulations_name_the_time_and_the_pole() {
    let dir = fixture();
    let mut long = String::from("time,u1\n");
    for k in 0..8000 {
        long.push_str(&format!("{},1\n", k as f64 * 0.1));
    }
    std::fs::write(dir.path().join("long.csv"), long).unwrap();
    // x' = x + u: e^t overflows at t = 709.8 s.
    assert_refused(
        dir.path(),
        &[(
            vec!["lsim", "--model", "unstable.json", "--input", "long.csv", "-o", "y.csv"],
            "the output overflowed at t = 709.8",
        )],
    );
}

#[test]
fn ceti_and_ade_refuse_bad_options_and_write_nothing_on_failure() {
    let dir = fixture();
    let ceti = |extra: &[&'static str]| {
        let mut v = vec!["ceti", "--sigma", "3", "--u0", "15"];
        v.extend(extra);
        v
    };
    let ok = ["--dt", "0.01", "--duration", "1"];
    let ade_ok = ["ade", "--sigma", "3", "--u0", "15", "--dt", "0.01", "--duration", "1"];
    let cases: Vec<(Vec<&str>, &str)> = vec![
        (ceti(&["--dt", "0", "--duration", "1"]), "--dt"),
        (ceti(&["--dt", "0.01", "--duration", "1e308"]), "--duration"),
        (ceti(&["--dt", "0.01", "--duration", "1e9", "-o", "c.csv"]), "free in its folder"),
        // JSON is built whole: the memory it would need is judged before the disk
        (ceti(&["--dt", "0.01", "--duration", "1e9", "-o", "c.json"]), "needs about"),
        (
            ceti(&["--dt", "0.01", "--duration", "1000", "-o", "c.json", "--max-memory", "1MB"]),
            "--max-memory",
        ),
        (with(&ceti(&ok), &["--sigma", "NaN"]), "sigma"),
        (with(&ceti(&ok), &["--u0", "-1"]), "u0"),
        (with(&ceti(&ok), &["--length", "0"]), "length"),
        (with(&ceti(&ok), &["--model", "hybrid"]), "hybrid"),
        (with(&ceti(&ok), &["-o", "c.xlsx"]), "extension"),
        (with(&ade_ok, &["--vehicle", "nasa-quad"]), "nasa-quad"),
        (with(&ade_ok, &["--vehicle", "absent.json"]), "absent.json"),
        // both outputs are checked before any work: nothing is written when one is bad
        (with(&ade_ok, &["--diagnostics", "d.json", "-o", "nope/ade.csv"]), "nope"),
        (with(&ade_ok, &["--diagnostics", "nope/d.json", "-o", "ade.csv"]), "nope"),
        (with(&ade_ok, &["--diagnostics", "d.csv", "-o", "ade.csv"]), "--diagnostics"),
        (with(&ade_ok, &["--diagnostics", "afolder", "-o", "ade.csv"]), "afolder"),
        (with(&ade_ok, &["--diagnostics", "d.json", "-o", "d.json"]), "same file"),
    ];
    assert_refused(dir.path(), &cases);
}

const SCENARIO: &str = r#"
[scenario]
name = "small"
title = "a small study"
dt_s = 0.05
duration_s = 20.0
seed = 3

[sources.gust]
kind = "theoretical"
model = "dryden"
method = "exact"
sigma_ft_s = 3.0
length_ft = 500.0
airspeed_ft_s = 30.0
span_ft = 26.0

[vehicles.quad]
preset = "nasa-quad"

[simulations.sim]
vehicle = "quad"
source = "gust"

[analysis.welch]
nperseg = 128

[studies.var]
kind = "variance-vs-dt"
source = "gust"
methods = ["zoh"]
dt_s = [0.05, 0.1]
duration_s = 20.0
realizations = 1

[figures.f]
kind = "time"
title = "gusts"
series = ["gust"]
"#;

#[test]
fn scenario_keys_are_checked_before_any_work() {
    let dir = fixture();
    let d = dir.path();
    let cases: Vec<(&str, &str, &str)> = vec![
        ("dt_s = 0.05", "dt_s = nan", "scenario.dt_s"),
        ("duration_s = 20.0\nseed", "duration_s = 1e308\nseed", "scenario.duration_s"),
        ("dt_s = 0.05", "dt_s = 1e-300", "2^53"),
        ("dt_s = [0.05, 0.1]", "dt_s = [0.05, 0.0]", "studies.var"),
        ("dt_s = [0.05, 0.1]", "dt_s = [0.05, 1e-300]", "studies.var"),
        ("realizations = 1", "realizations = 0", "studies.var.realizations"),
        ("realizations = 1", "realizations = 18446744073709551615", "studies.var.realizations"),
        ("realizations = 1", "realizations = -1", "studies.var"),
        ("airspeed_ft_s = 30.0", "airspeed_ft_s = nan", "sources.gust"),
        ("airspeed_ft_s = 30.0", "airspeed_ft_s = inf", "sources.gust"),
        ("span_ft = 26.0", "span_ft = -1.0", "sources.gust"),
        ("method = \"exact\"", "method = \"best\"", "sources.gust.method"),
        ("preset = \"nasa-quad\"", "preset = \"nasa-quadd\"", "vehicles.quad.preset"),
        ("preset = \"nasa-quad\"", "file = \"absent.json\"", "vehicles.quad.file"),
        ("preset = \"nasa-quad\"", "file = \"notes.txt\"", "vehicles.quad.file"),
        ("nperseg = 128", "nperseg = 128\nnfft = 18446744073709551615", "analysis.welch"),
        ("nperseg = 128", "nperseg = 128\nnoverlap = 128", "analysis.welch"),
        ("nperseg = 128", "nperseg = 1", "analysis.welch.nperseg"),
        ("series = [\"gust\"]", "series = [\"gust\"]\nt_max_s = 0.0", "figures.f.t_max_s"),
        ("series = [\"gust\"]", "series = [\"gust\"]\nt_max_s = nan", "figures.f.t_max_s"),
        ("series = [\"gust\"]", "series = [\"gust\"]\nchannels = []", "figures.f.channels"),
        (
            "series = [\"gust\"]",
            "series = [\"gust\"]\nchannels = [\"u\", \"u\"]",
            "figures.f.channels",
        ),
        ("series = [\"gust\"]", "series = []", "figures.f.series"),
        ("[simulations.sim]", "[simulations.gust_psd]", "gust_psd.csv"),
        ("[figures.f]", "[figures.var]", "var"),
        ("kind = \"time\"", "kind = \"pie\"", "figures.f.kind"),
        ("seed = 3", "seed = 3\nsed = 4", "sed"),
        ("seed = 3", "seed = -3", "seed"),
        ("[scenario]", "[scenario", "line"),
    ];
    for (from, to, needle) in cases {
        assert!(SCENARIO.contains(from), "{from}");
        std::fs::write(d.join("bad.toml"), SCENARIO.replacen(from, to, 1)).unwrap();
        assert_refused(d, &[(vec!["run", "bad.toml", "-o", "out"], needle)]);
        std::fs::remove_file(d.join("bad.toml")).unwrap();
    }
    std::fs::write(d.join("small.toml"), SCENARIO).unwrap();
    let cases: Vec<(Vec<&str>, &str)> = vec![
        (vec!["run", "absent.toml", "-o", "out"], "absent.toml"),
        (vec!["run", "garbage.csv", "-o", "out"], "garbage.csv"),
        (vec!["run", "small.toml", "-o", "out", "--quick", "0"], "--quick"),
        (vec!["run", "small.toml", "-o", "out", "--quick", "NaN"], "--quick"),
        (vec!["run", "small.toml", "-o", "out", "--max-memory", "1kB"], "small.toml"),
        // output folders that are not turb's to replace
        (vec!["run", "small.toml", "-o", "."], "current folder"),
        (vec!["run", "small.toml", "-o", "./"], "current folder"),
        (vec!["run", "small.toml", "-o", ".."], "holds the current folder"),
        (vec!["run", "small.toml", "-o", "data"], "not an output of turb"),
        (vec!["run", "small.toml", "-o", "data/"], "not an output of turb"),
        (vec!["run", "small.toml", "-o", "notes.txt"], "not a folder"),
        (vec!["run", "small.toml", "-o", "fifo.csv"], "not a folder"),
        (vec!["run", "small.toml", "-o", "/"], "root"),
    ];
    assert_refused(d, &cases);
}

#[test]
fn a_run_writes_its_own_folder_and_never_touches_the_users() {
    let dir = fixture();
    let d = dir.path();
    std::fs::write(d.join("small.toml"), SCENARIO).unwrap();
    let before = snapshot(d);
    // `-o DIR/` and `-o DIR` are one folder, written beside the user's files.
    let (code, _, err) = turb_in(d, &["run", "small.toml", "-o", "res/"]);
    assert_eq!(code, 0, "{err}");
    let first = snapshot(&d.join("res"));
    assert!(first.contains_key(".turb-output") && first.contains_key("sim.csv"));
    let (code, _, err) = turb_in(d, &["run", "small.toml", "-o", "res"]);
    assert_eq!(code, 0, "{err}");
    assert!(snapshot(&d.join("res")) == first, "same scenario, same bytes");
    let mut after = snapshot(d);
    after.retain(|k, _| !k.starts_with("res/"));
    assert!(after == before, "nothing but res/ was added, nothing of the user's changed");
    // A scenario file inside the output folder is an input: the folder is not replaced.
    std::fs::copy(d.join("small.toml"), d.join("res/inner.toml")).unwrap();
    assert_refused(d, &[(vec!["run", "res/inner.toml", "-o", "res"], "holds the input")]);
}
